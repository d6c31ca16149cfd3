//! Golden trajectories: a hash of every output and every state value at every communication point
//! of a set of cases that covers both tether models, every drag law and projection, the gust modes,
//! ground contact on and off, the tunnel preset and linearly interpolated inputs.
//!
//! `tests/golden/trajectories.txt` holds the hashes of the trajectories as they were when the file
//! was last written. A change that is meant to leave the physics bit for bit unchanged (a refactor,
//! a new option whose default is "off") must leave every line unchanged; a change that is meant to
//! alter a trajectory rewrites the file with `UPDATE_GENERATED=1 cargo test --release -p
//! tether-model --test golden_trajectories` and says why in its commit.
//!
//! `GOLDEN_DUMP=<dir>` writes, besides, every hashed value of each case to `<dir>/<case>.f64`
//! (little-endian, one row per communication point, all rows of one case the same length), so a
//! commit that rewrites the file can say by how much each trajectory moved (dump before and after,
//! compare the rows).

use tether_model::{
    build_simulation, output_array, InputSignal, Inputs, IntegratorKind, OperatingPoint,
    Parameters, Preset,
};

const GOLDEN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/trajectories.txt");

/// The outputs the cases of the paper's uniform wind hash: the first 15 of `OUTPUTS`, the table
/// the file was first written with, so that an output appended later (`uav_vertical_wind`, 0 in
/// those cases) leaves their lines as they were. The wind cases hash the first 16
/// (`WIND_OUTPUTS`, up to `uav_vertical_wind`), for the same reason.
const FIRST_OUTPUTS: usize = 15;
/// The outputs the wind cases hash (see `FIRST_OUTPUTS`).
const WIND_OUTPUTS: usize = 16;

/// FNV-1a over the bits of `v`.
fn hash_into(h: &mut u64, v: f64) {
    for b in v.to_bits().to_le_bytes() {
        *h ^= u64::from(b);
        *h = h.wrapping_mul(0x0100_0000_01b3);
    }
}

/// One case: a name, its parameters (a preset changed by `name=value` pairs), the operating point,
/// the end time and the communication step.
struct Case {
    name: &'static str,
    preset: Preset,
    changes: &'static str,
    rotor_speed: Option<f64>,
    t_end: f64,
    step: f64,
}

#[rustfmt::skip]
const CASES: &[Case] = &[
    Case { name: "lumped_base", preset: Preset::PaperBase, changes: "", rotor_speed: None, t_end: 40.0, step: 0.01 },
    Case { name: "lumped_suspended_n50", preset: Preset::Suspended, changes: "lumped_segments=50", rotor_speed: None, t_end: 20.0, step: 0.05 },
    Case { name: "lumped_no_ground_n10", preset: Preset::Suspended, changes: "ground_contact=0,lumped_segments=10", rotor_speed: None, t_end: 10.0, step: 0.1 },
    Case { name: "lumped_periodic_gust", preset: Preset::Suspended, changes: "gust_mode=2,gust_period=3,gust_start=1", rotor_speed: None, t_end: 20.0, step: 0.02 },
    Case { name: "lumped_tunnel", preset: Preset::PaperTunnel, changes: "", rotor_speed: None, t_end: 10.0, step: 0.01 },
    Case { name: "galerkin2_suspended", preset: Preset::Suspended, changes: "tether_model=2", rotor_speed: None, t_end: 60.0, step: 0.01 },
    Case { name: "galerkin8_exact", preset: Preset::Suspended, changes: "tether_model=2,galerkin_modes=8,cable_drag_law=3", rotor_speed: None, t_end: 20.0, step: 0.01 },
    Case { name: "galerkin2_reference_paper_projection", preset: Preset::Suspended, changes: "tether_model=2,cable_drag_law=2,uav_drag_projection=2", rotor_speed: None, t_end: 20.0, step: 0.01 },
    Case { name: "galerkin2_unphysical_table1", preset: Preset::PaperBase, changes: "tether_model=2,allow_unphysical_statics=1", rotor_speed: None, t_end: 30.0, step: 0.01 },
    Case { name: "galerkin4_tunnel", preset: Preset::PaperTunnel, changes: "tether_model=2,galerkin_modes=4", rotor_speed: None, t_end: 10.0, step: 0.01 },
    Case { name: "lumped_600rad_cdt", preset: Preset::PaperBase, changes: "cable_tangential_drag_coefficient=0.1,lumped_segments=30", rotor_speed: Some(600.0), t_end: 15.0, step: 0.01 },
    Case { name: "wind_lumped_power_shear", preset: Preset::Suspended, changes: "wind_shear_exponent=0.14", rotor_speed: None, t_end: 20.0, step: 0.01 },
    Case { name: "wind_lumped_log_shear_turbulent", preset: Preset::Suspended, changes: "wind_profile=2,turbulence_intensity=0.15,turbulence_seed=7,gust_amplitude=0", rotor_speed: None, t_end: 20.0, step: 0.02 },
    Case { name: "wind_galerkin4_shear_turbulent", preset: Preset::Suspended, changes: "tether_model=2,galerkin_modes=4,wind_shear_exponent=0.2,turbulence_intensity=0.1,turbulence_length_scale=80", rotor_speed: None, t_end: 20.0, step: 0.01 },
    Case { name: "galerkin2_dopri5", preset: Preset::Suspended, changes: "tether_model=2,integrator=2,relative_tolerance=1e-6", rotor_speed: None, t_end: 60.0, step: 0.5 },
    Case { name: "lumped_trbdf2_n40", preset: Preset::Suspended, changes: "lumped_segments=40,integrator=3,relative_tolerance=1e-6", rotor_speed: None, t_end: 30.0, step: 0.1 },
    Case { name: "galerkin2_esdirk", preset: Preset::Suspended, changes: "tether_model=2,integrator=4,relative_tolerance=1e-6", rotor_speed: None, t_end: 60.0, step: 0.5 },
    Case { name: "lumped_bdf2_n40", preset: Preset::Suspended, changes: "lumped_segments=40,integrator=5", rotor_speed: None, t_end: 30.0, step: 0.1 },
    Case { name: "lumped_esdirk_n40", preset: Preset::Suspended, changes: "lumped_segments=40,integrator=4,relative_tolerance=1e-6", rotor_speed: None, t_end: 30.0, step: 0.1 },
];

/// Runs a case: constant inputs over the first half, then wind and rotor 2 ramping with their
/// derivatives passed (FMI input interpolation). Returns its golden line.
fn run(case: &Case) -> String {
    let mut dump = std::env::var_os("GOLDEN_DUMP").map(|_| Vec::<u8>::new());
    let (mut params, mut op): (Parameters, OperatingPoint) = case.preset.build();
    // today's fixed-step RK4, which these hashes were written with (a case may choose another)
    params.integrator = IntegratorKind::Rk4;
    for change in case.changes.split(',').filter(|c| !c.is_empty()) {
        let (name, value) = change.split_once('=').unwrap();
        params.set_by_name(name, value.parse().unwrap()).unwrap();
    }
    if let Some(omega) = case.rotor_speed {
        op.rotor_speeds = [omega; 4];
    }
    let mut sim = build_simulation(&params, &op, 0.0).unwrap();
    let at_rest = Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    };
    let steps = (case.t_end / case.step).round() as usize;
    let t_ramp = case.t_end / 2.0;
    let mut hash = 0xcbf2_9ce4_8422_2325_u64;
    let mut last = [0.0; 2];
    for k in 0..steps {
        let t = k as f64 * case.step;
        let signal = if k >= steps / 2 {
            let rate = Inputs {
                wind_speed: 0.1,
                rotor_speeds: [0.0, 0.5, 0.0, 0.0],
                ..Default::default()
            };
            let mut value = at_rest;
            value.wind_speed += 0.1 * (t - t_ramp);
            value.rotor_speeds[1] += 0.5 * (t - t_ramp);
            InputSignal { t0: t, value, rate }
        } else {
            InputSignal::constant(at_rest)
        };
        sim.advance((k + 1) as f64 * case.step, &signal)
            .unwrap_or_else(|e| panic!("{}: {e}", case.name));
        let outputs = output_array(&sim.outputs(&signal));
        let hashed = if case.name.starts_with("wind_") {
            &outputs[..WIND_OUTPUTS]
        } else {
            &outputs[..FIRST_OUTPUTS]
        };
        hashed.iter().chain(sim.state()).for_each(|&v| {
            hash_into(&mut hash, v);
            if let Some(d) = dump.as_mut() {
                d.extend(v.to_le_bytes());
            }
        });
        last = [outputs[0], outputs[5]];
    }
    if let (Some(d), Some(dir)) = (dump, std::env::var_os("GOLDEN_DUMP")) {
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            std::path::Path::new(&dir).join(format!("{}.f64", case.name)),
            d,
        )
        .unwrap();
    }
    format!(
        "{} {hash:016x} top_tension={:.17e} uav_y={:.17e}",
        case.name, last[0], last[1]
    )
}

#[test]
fn trajectories_are_unchanged_bit_for_bit() {
    let lines: Vec<String> = CASES.iter().map(run).collect();
    let got = lines.join("\n") + "\n";
    if std::env::var_os("UPDATE_GENERATED").is_some() {
        std::fs::write(GOLDEN, &got).unwrap();
        return;
    }
    let want = std::fs::read_to_string(GOLDEN).unwrap_or_default();
    let changed: Vec<String> = got
        .lines()
        .zip(want.lines().chain(std::iter::repeat("(missing)")))
        .filter(|(g, w)| g != w)
        .map(|(g, w)| format!("  now  {g}\n  was  {w}"))
        .collect();
    assert!(
        changed.is_empty() && got.lines().count() == want.lines().count(),
        "trajectories changed (rewrite {GOLDEN} with UPDATE_GENERATED=1 only if that is intended):\n{}",
        changed.join("\n")
    );
}
