//! `documentation/index.html` inside the `.fmu`: what the controller does, how to connect it, and
//! the variable list generated from the variable table.

use crate::fmu::INFO;
use crate::variables::build_table;
use fmi_shell::documentation::documentation_page;

/// The complete HTML page (the shell's layout).
pub fn documentation_html() -> String {
    documentation_page(&INFO, SECTIONS, &build_table())
}

/// The model's own sections of the page.
const SECTIONS: &str = r#"<h2>The law</h2>
<p>A cascade as multirotor flight stacks use it, in the navigation frame NED = (x, z, &minus;y) of
the world: position P &rarr; velocity PID &rarr; thrust vector (the weight, the velocity loop's
acceleration and <code>force_feedforward_*</code>; the vertical part served first, the tilt limited
to <code>tilt_max</code>) &rarr; attitude setpoint (thrust axis and <code>setpoint_yaw</code>)
&rarr; P law on the quaternion error, tilt before yaw &rarr; body-rate PID (derivative on the
measurement, low-passed; integrators limited and held under saturation) &rarr; the inverse of the
quad-X thrust/torque map with T<sub>i</sub> = k<sub>T</sub>&Omega;<sub>i</sub><sup>2</sup>,
Q<sub>i</sub> = k<sub>Q</sub>&Omega;<sub>i</sub><sup>2</sup>. At the rotor limits the mixer keeps
roll and pitch first, then the collective thrust, then yaw.</p>
<p>Sampled at t<sub>k</sub> = start + k&middot;<code>sample_period</code>; the command computed at
t<sub>k</sub> is applied from t<sub>k+1</sub> on, so the outputs never depend directly on the
inputs. Until t<sub>1</sub> every rotor turns at <code>initial_rotor_speed</code>.</p>
<h2>Bad input</h2>
<p>An input or parameter that is not finite or outside its declared range is refused by
<code>fmi2SetReal</code> (fmi2Error, naming the variable, the value and the range). An attitude
whose norm differs from 1 by more than 1e-3 is refused by <code>fmi2DoStep</code> (fmi2Error;
nothing changes, the step can be retried with a corrected input). The rotor speeds are never
NaN.</p>
<h2>Connecting it to TetheredUAV</h2>
<p>The inputs carry the names of the rigid-body TetheredUAV's outputs (<code>uav_dynamics</code> =
2) and the outputs those of its inputs: connect name to name. Use a communication step equal to
<code>sample_period</code>.</p>
"#;
