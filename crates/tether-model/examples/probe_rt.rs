use tether_model::system::Inputs;
use tether_model::{build_simulation, InputSignal, Preset};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rtol: f64 = args[1].parse().unwrap();
    let (mut p, op) = Preset::PaperBase.build();
    p.relative_tolerance = rtol;
    let mut sim = build_simulation(&p, &op, 0.0).unwrap();
    let inputs = Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    };
    let sig = InputSignal::constant(inputs);
    let n = p.lumped_segments;
    let mut prev: Vec<f64> = sim.state().to_vec();
    let mut t = 0.0;
    let dt = 0.001;
    while t < 10.0 {
        t += dt;
        if let Err(e) = sim.advance(t, &sig) {
            println!("t={t}: {e}");
            break;
        }
        let x = sim.state();
        for i in 0..n {
            let (y0, y1) = (prev[2 * i + 1], x[2 * i + 1]);
            if (y0 < 0.0) != (y1 < 0.0) {
                println!(
                    "t={t:.4} node {} ground {} -> {} vy {}",
                    i + 1,
                    y0,
                    y1,
                    x[2 * n + 2 * i + 1]
                );
            }
        }
        prev = x.to_vec();
    }
    println!("{:?}", sim.stats());
}
