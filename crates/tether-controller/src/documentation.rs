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
<p>At each sample <i>t<sub>k</sub></i> = start + <i>k</i>&middot;<code>sample_period</code> the
controller reads the held measurement <i>y<sub>k</sub></i> (<code>uav_height</code>, or
<code>top_tension</code> when <code>controlled_variable = tension</code>) and its setpoint, and computes
<i>u<sub>k</sub></i> = <code>hover_rotor_speed</code> + <i>K<sub>p</sub> e<sub>k</sub></i> +
<i>I<sub>k</sub></i> &minus; <i>K<sub>d</sub></i> (<i>y<sub>k</sub></i> &minus;
<i>y<sub>k&minus;1</sub></i>)/<i>T<sub>s</sub></i>, with <i>e<sub>k</sub></i> = setpoint &minus;
<i>y<sub>k</sub></i>. Each rotor gets <i>u<sub>k</sub></i> plus its offset, clamped to
[<code>rotor_speed_min</code>, <code>rotor_speed_max</code>]. The integral
<i>I<sub>k+1</sub></i> = <i>I<sub>k</sub></i> + <i>K<sub>i</sub> T<sub>s</sub> e<sub>k</sub></i> is
frozen while a clamped rotor would be driven further by the error (anti-windup).</p>
<p>The command computed at <i>t<sub>k</sub></i> is applied from <i>t<sub>k+1</sub></i> on: the
outputs never depend directly on the inputs, so Jacobi and Gauss&ndash;Seidel masters exchange the
same values and the coupled result does not depend on the master's ordering.</p>
<h2>Connecting it to TetheredUAV</h2>
<p><code>TetheredUAV.uav_y</code> &rarr; <code>uav_height</code>, <code>TetheredUAV.top_tension</code>
&rarr; <code>top_tension</code>, <code>rotor_speed_1..4</code> &rarr;
<code>TetheredUAV.rotor_speed_1..4</code>; use a communication step equal to
<code>sample_period</code> (a shorter step holds the command, a longer one samples a held input
several times).</p>
"#;
