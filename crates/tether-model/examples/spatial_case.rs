//! Runs one scenario of the rigid-body UAV on the 3-D lumped tether (`uav_dynamics` = rigid_body,
//! docs/model.md §15, §17) under RK4 at a fixed dt and writes its time series as CSV and its
//! parameters, operating point and static state as JSON (read by
//! `validation/moordyn/compare3d.py`, the 3-D comparison with MoorDyn).
//!
//! ```text
//! cargo run --release -p tether-model --example spatial_case -- --preset suspended --segments 20 \
//!     --dt 0.0025 --t-end 120 --sample 0.0025 --csv out.csv --json out.json [--set name=value ...]
//! ```

use std::fmt::Write as _;
use tether_model::spatial::SpatialSystem;
use tether_model::{
    InputSignal, Inputs, Preset, Simulation, TetherSystem, UavDynamics, PARAMETERS,
};

fn main() {
    if let Err(e) = run() {
        eprintln!("spatial_case: {e}");
        std::process::exit(1);
    }
}

fn value<'a>(args: &'a [String], i: &mut usize, name: &str) -> Result<&'a str, String> {
    *i += 1;
    args.get(*i)
        .map(String::as_str)
        .ok_or_else(|| format!("{name} needs a value"))
}

fn number(text: &str, name: &str) -> Result<f64, String> {
    text.parse::<f64>()
        .map_err(|_| format!("{name}: '{text}' is not a number"))
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut preset, mut segments, mut dt) = (Preset::Suspended, None, None);
    let (mut t_end, mut sample) = (120.0, 0.05);
    let (mut csv_path, mut json_path) = (None, None);
    let mut settings: Vec<(String, f64)> = Vec::new();
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--preset" => {
                let name = value(&args, &mut i, "--preset")?;
                preset = Preset::from_name(name).ok_or(format!("unknown preset '{name}'"))?;
            }
            "--segments" => {
                segments = Some(number(value(&args, &mut i, "--segments")?, "--segments")?)
            }
            "--dt" => dt = Some(number(value(&args, &mut i, "--dt")?, "--dt")?),
            "--t-end" => t_end = number(value(&args, &mut i, "--t-end")?, "--t-end")?,
            "--sample" => sample = number(value(&args, &mut i, "--sample")?, "--sample")?,
            "--csv" => csv_path = Some(value(&args, &mut i, "--csv")?.to_string()),
            "--json" => json_path = Some(value(&args, &mut i, "--json")?.to_string()),
            "--set" => {
                let kv = value(&args, &mut i, "--set")?;
                let (k, v) = kv
                    .split_once('=')
                    .ok_or(format!("--set {kv}: expected name=value"))?;
                settings.push((k.to_string(), number(v, k)?));
            }
            other => return Err(format!("unknown argument '{other}'")),
        }
        i += 1;
    }
    let (mut p, op) = preset.build();
    // RK4 at a fixed dt, as MoorDyn integrates
    p.integrator = tether_model::IntegratorKind::Rk4;
    p.uav_dynamics = UavDynamics::RigidBody;
    if let Some(n) = segments {
        p.set_by_name("lumped_segments", n)?;
    }
    if let Some(dt) = dt {
        p.set_by_name("solver_step", dt)?;
    }
    for (k, v) in &settings {
        p.set_by_name(k, *v)?;
    }
    let system = SpatialSystem::new(&p, &op).map_err(|e| e.to_string())?;
    let statics = *system.statics();
    let nodes = system.static_positions().to_vec();
    let input = InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        wind_direction: op.wind_direction,
        ..Default::default()
    });
    let mut sim = Simulation::new(system, 0.0);
    let mut csv = String::from(
        "t,top_tension,bottom_tension,uav_x,uav_y,uav_z,uav_roll,uav_pitch,uav_yaw,wind_x,wind_y,wind_z\n",
    );
    let samples = (t_end / sample).round() as usize;
    for k in 0..=samples {
        if k > 0 {
            sim.advance(k as f64 * sample, &input)
                .map_err(|e| e.to_string())?;
        }
        let o = sim.outputs(&input);
        let _ = writeln!(
            csv,
            "{:.6},{:.12},{:.12},{:.12},{:.12},{:.12},{:.12},{:.12},{:.12},{:.10},{:.10},{:.10}",
            sim.time(),
            o.top_tension,
            o.bottom_tension,
            o.uav_x,
            o.uav_y,
            o.uav_z,
            o.uav_roll,
            o.uav_pitch,
            o.uav_yaw,
            o.wind_x,
            o.wind_y,
            o.wind_z
        );
    }
    if let Some(path) = csv_path {
        std::fs::write(&path, csv).map_err(|e| format!("{path}: {e}"))?;
    }
    if let Some(path) = json_path {
        let mut j = String::from("{\n  \"parameters\": {\n");
        let entries: Vec<String> = PARAMETERS
            .iter()
            .map(|s| format!("    \"{}\": {:e}", s.name, (s.get)(&p)))
            .collect();
        j += &entries.join(",\n");
        let w = op.rotor_speeds;
        let _ = write!(
            j,
            "\n  }},\n  \"wind_speed\": {:e},\n  \"wind_direction\": {:e},\n  \"rotor_speeds\": [{:e}, {:e}, {:e}, {:e}],\n",
            op.wind_speed, op.wind_direction, w[0], w[1], w[2], w[3]
        );
        let _ = writeln!(
            j,
            "  \"statics\": {{\"top_tension\": {:e}, \"bottom_tension\": {:e}, \"uav_x\": {:e}, \"uav_y\": {:e}, \"uav_z\": {:e}, \"on_ground_length\": {:e}}},",
            statics.top_tension,
            statics.bottom_tension,
            statics.uav_x,
            statics.uav_y,
            statics.uav_z,
            statics.on_ground_length
        );
        let pts: Vec<String> = nodes
            .iter()
            .map(|r| format!("[{:e}, {:e}, {:e}]", r[0], r[1], r[2]))
            .collect();
        let _ = writeln!(j, "  \"static_nodes\": [{}]\n}}", pts.join(", "));
        std::fs::write(&path, j).map_err(|e| format!("{path}: {e}"))?;
    }
    Ok(())
}
