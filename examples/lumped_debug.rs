use tethered_uav_fmu::model::lumped::LumpedSystem;
use tethered_uav_fmu::model::{OperatingPoint, Parameters, TetherSystem};
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().unwrap())
        .unwrap_or(80);
    let p = Parameters {
        pitch_angle: 0.0,
        lumped_segments: n,
        ..Parameters::default()
    };
    let need = p.uav_weight() + p.cable_weight() + 0.3;
    let omega = (need / (4.0 * p.lift_coefficient)).sqrt();
    let op = OperatingPoint {
        wind_speed: 0.5,
        rotor_speeds: [omega; 4],
    };
    match LumpedSystem::new(&p, &op) {
        Ok(s) => println!("{:?}", s.statics()),
        Err(e) => println!("{e}"),
    }
}
