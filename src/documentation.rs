//! `documentation/index.html` inside the `.fmu`: what the model is, its limits, and the variable
//! list generated from the variable table.

use crate::variables::build_table;
use crate::INFO;
use fmi_shell::documentation::documentation_page;

/// The complete HTML page (the shell's layout).
pub fn documentation_html() -> String {
    documentation_page(&INFO, SECTIONS, &build_table())
}

/// The model's own sections of the page.
const SECTIONS: &str = r#"<h2>The model</h2>
<p>A quadrotor UAV tethered to a ground anchor by an elastic cable, in a horizontal wind
<code>wind_speed</code> plus a built-in 1&minus;cos gust of amplitude <code>gust_amplitude</code> and
period <code>gust_period</code> starting at <code>gust_start</code> (eq 26 of <i>Vibration Response
Analysis of a Tethered Unmanned Aerial Vehicle System under Transient Wind Field</i>, 2024). The UAV is a
point mass under rotor lift (eq 16, four rotor speeds as inputs), drag (eq 14), weight and the cable
force. The cable is either the lumped-mass model with ground contact (<code>tether_model = lumped</code>,
the default) or the paper's Galerkin model (<code>tether_model = galerkin</code>,
<code>galerkin_modes</code> modes per direction). The simulation starts from the static equilibrium at the
inputs given by the end of initialization and is integrated by <code>integrator</code>: automatic (the
default: Dormand&ndash;Prince 5(4) for the Galerkin model, the implicit TR-BDF2 for the lumped one, both
choosing their step from <code>relative_tolerance</code>) or fixed-step RK4 at <code>solver_step</code>,
landing exactly on every communication point.</p>
<h2>Interface</h2>
<ul>
<li>Any positive communication step; the input derivatives of <code>fmi2SetRealInputDerivatives</code>
(order 1) interpolate the inputs linearly within a step.</li>
<li><code>fmi2GetRealOutputDerivatives</code> (order 1) from the model's state derivative;
<code>fmi2GetDirectionalDerivative</code>: &part;outputs/&part;inputs at the current state by a
Richardson-extrapolated central difference of the output map.</li>
<li>FMU states can be saved, restored and serialized (versioned little-endian format with the GUID).</li>
</ul>
<h2>Limits</h2>
<ul>
<li>The Galerkin model has no ground and no slack: with Table 1's 482 rad/s its static cable would hang below
the anchor, and initialization is refused unless <code>allow_unphysical_statics</code> is set (use the
lumped model, or rotor speeds of about 550 rad/s and more).</li>
<li>A step whose state becomes non-finite or leaves the model's validity domain returns
<code>fmi2Discard</code>; the state of the last good communication point is kept
(<code>fmi2LastSuccessfulTime</code>, <code>fmi2Terminated</code>).</li>
<li>Fixed parameters can be set only before <code>fmi2ExitInitializationMode</code>; the gust parameters are
tunable. Values outside the ranges below are refused with <code>fmi2Error</code>.</li>
<li>Co-Simulation only; Linux x86-64 binary.</li>
</ul>
"#;
