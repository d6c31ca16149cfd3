//! C204: lagging motors on the planar point mass through the FMU (docs/model.md §16.8): an FMU
//! state saved mid-lag, restored in the same instance and deserialized into a fresh one, replays
//! the continued run bit for bit (FMI 2.0 and 3.0, lumped and Galerkin tether); the suspended
//! case with 30 ms motors runs through the paper's gust end to end through the FMI 2.0 API with
//! both tethers and stays within the physics; the rotor outputs follow the motor states, not the
//! command (the directional derivatives see no feed-through).

use crate::common;

use common::uav::{guid, inputs, real_outputs, vr, Case};
use common::OK;
use fmi_host::fmi3::Fmu3;
use fmi_host::{Fmu, Front, Host};
use std::sync::Arc;
use tether_model::numerics::math;
use tether_model::{OperatingPoint, Parameters, TetherKind};

/// The suspended case (Table 1 at 555 rad/s) on `tether` with motors of time constant `tau`.
fn lagging(tether: TetherKind, tau: f64) -> Case {
    Case {
        params: Parameters {
            tether_model: tether,
            motor_time_constant: tau,
            ..Parameters::default()
        },
        op: OperatingPoint {
            wind_speed: 5.0,
            rotor_speeds: [555.0; 4],
            wind_direction: 0.0,
        },
    }
}

fn token<F: Front>() -> String {
    if F::STANDARD == "FMI 2.0" {
        guid().to_owned()
    } else {
        fmi_shell::fmi3::lifecycle::description::<tethered_uav_fmu::TetheredUav>().guid
    }
}

fn initialized<F: Front>(fmu: &Arc<F>, case: &Case, name: &str) -> F::Instance {
    let inst = F::instantiate(fmu, name, &token::<F>());
    case.apply(&inst);
    assert_eq!(inst.enter_init_at(0.0, None), OK);
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.take_log());
    inst
}

fn real_values<H: Host>(inst: &H) -> Vec<f64> {
    let vrs: Vec<u32> = real_outputs().iter().map(|(v, _)| *v).collect();
    let (s, y) = inst.get_real(&vrs);
    assert_eq!(s, OK, "{:?}", inst.take_log());
    y
}

fn actual_speeds<H: Host>(inst: &H) -> Vec<f64> {
    let vrs: Vec<u32> = (1..=4)
        .map(|i| vr(&format!("rotor_speed_actual_{i}")))
        .collect();
    inst.get_real(&vrs).1
}

/// `steps` communication steps of `h` from `from`, every output after each.
fn run<H: Host>(inst: &H, from: f64, steps: usize, h: f64) -> Vec<Vec<f64>> {
    (0..steps)
        .map(|k| {
            let t = from + k as f64 * h;
            assert_eq!(inst.do_step(t, h), OK, "{:?}", inst.take_log());
            real_values(inst)
        })
        .collect()
}

fn assert_same_run(a: &[Vec<f64>], b: &[Vec<f64>], context: &str) {
    for (k, (ra, rb)) in a.iter().zip(b).enumerate() {
        common::uav::assert_bits_equal(ra, rb, &format!("{context}, step {k}"));
    }
}

/// One front and one tether: a command step to (575, 545, 565, 555) rad/s at t = 0, the state
/// saved at 0.03 s (one τ: the speeds mid-way), 0.5 s continued; restored, the same 0.5 s again;
/// serialized into a fresh instance, the same 0.5 s a third time.
fn round_trip<F: Front>(tether: TetherKind) {
    let fmu = F::load(&common::library_path()).unwrap();
    let case = lagging(tether, 0.03);
    let inst = initialized(&fmu, &case, "lag");
    let command = [575.0, 545.0, 565.0, 555.0];
    assert_eq!(inst.set_real(&inputs()[1..5], &command), OK);
    run(&inst, 0.0, 3, 0.01);
    let mid = actual_speeds(&inst);
    for i in 0..3 {
        let reached = (mid[i] - 555.0) / (command[i] - 555.0);
        assert!(
            (0.5..0.75).contains(&reached),
            "{} {tether:?}: rotor {} at {reached} of its step after one τ",
            F::STANDARD,
            i + 1
        );
    }
    let mut saved = std::ptr::null_mut();
    assert_eq!(inst.get_fmu_state(&mut saved), OK);
    let (status, bytes) = inst.serialize(saved);
    assert_eq!(status, OK);
    let first = run(&inst, 0.03, 50, 0.01);
    assert_eq!(inst.set_fmu_state(saved), OK);
    assert_eq!(actual_speeds(&inst), mid, "restored mid-lag speeds");
    let again = run(&inst, 0.03, 50, 0.01);
    let context = format!("{} {tether:?} restored", F::STANDARD);
    assert_same_run(&again, &first, &context);
    let fresh = F::instantiate(&fmu, "fresh", &token::<F>());
    let mut state = std::ptr::null_mut();
    assert_eq!(
        fresh.deserialize(&bytes, &mut state),
        OK,
        "{:?}",
        fresh.take_log()
    );
    assert_eq!(fresh.set_fmu_state(state), OK, "{:?}", fresh.take_log());
    let third = run(&fresh, 0.03, 50, 0.01);
    let context = format!("{} {tether:?} deserialized", F::STANDARD);
    assert_same_run(&third, &first, &context);
    // by then the motors have caught up with their commands (0.53 s = 18 τ: e^-18 = 1.5e-8)
    let last = actual_speeds(&fresh);
    for (w, c) in last.iter().zip(command) {
        assert!((w - c).abs() < 1e-3, "{w} vs {c}");
    }
    assert_eq!(inst.free_fmu_state(&mut saved), OK);
    assert_eq!(fresh.free_fmu_state(&mut state), OK);
}

/// C204 (state): mid-lag FMU states replay bit for bit on both fronts and both tethers.
#[test]
fn c204_a_state_saved_mid_lag_replays_bit_for_bit() {
    for tether in [TetherKind::Lumped, TetherKind::Galerkin] {
        round_trip::<Fmu>(tether);
        round_trip::<Fmu3>(tether);
    }
}

/// The outputs of `case` through the FMI 2.0 API every 0.05 s for `end` s, the rotor commands
/// raised by 10 rad/s at 8 s (after the gust) and held.
fn gust_run(case: &Case, end: f64) -> Vec<Vec<f64>> {
    let fmu: Arc<Fmu> = common::uav_fmu();
    let inst = initialized(&fmu, case, "gust");
    let h = 0.05;
    let steps = (end / h).round() as usize;
    let mut rows = Vec::with_capacity(steps);
    for k in 0..steps {
        let t = k as f64 * h;
        if k == (8.0 / h) as usize {
            assert_eq!(inst.set_real(&inputs()[1..5], &[565.0; 4]), OK);
        }
        assert_eq!(inst.do_step(t, h), OK, "{:?}", inst.take_log());
        rows.push(real_values(&inst));
    }
    rows
}

fn column(name: &str) -> usize {
    real_outputs()
        .iter()
        .position(|(_, n)| *n == name)
        .unwrap_or_else(|| panic!("{name}"))
}

/// C204 (physics): the suspended case with τ = 30 ms under the paper's gust (6 m/s, 6 s), the
/// commands raised by 10 rad/s at 8 s, 30 s through the FMI 2.0 API on both tethers. Through the
/// gust at held commands the actual speeds stay the commands to 1e-9 (the implicit stages' rounding) and
/// the UAV's course is the instantaneous motors' to 1e-3 of its excursion (the integrators' own
/// error); after the command step the lift trails the instantaneous one, 1 − e^{−t/τ} of its rise
/// 0.1 s later (to 0.01), the actual speeds reach the command, and from the step on the lag acts
/// as about a delay of τ: lift, top tension, height and vertical velocity each stay within 2 τ
/// times the instantaneous run's fastest sampled rate of it.
#[test]
fn c204_the_suspended_case_with_lagging_motors_runs_through_a_gust() {
    for tether in [TetherKind::Lumped, TetherKind::Galerkin] {
        let end = 30.0;
        let lag = gust_run(&lagging(tether, 0.03), end);
        let instant = gust_run(&lagging(tether, 0.0), end);
        let (y, lift, speed) = (
            column("uav_y"),
            column("lift"),
            column("rotor_speed_actual_1"),
        );
        let (top, vy) = (column("top_tension"), column("uav_vy"));
        let y0 = instant[0][y];
        let excursion = instant.iter().fold(0.0f64, |m, r| m.max((r[y] - y0).abs()));
        let before_step = (8.0 / 0.05) as usize - 1;
        let mut worst = 0.0f64;
        for k in 0..=before_step {
            let held = lag[k][speed];
            assert!(
                (held - 555.0).abs() < 1e-9,
                "{tether:?}: the held speed at step {k}: {held}"
            );
            worst = worst.max((lag[k][y] - instant[k][y]).abs());
        }
        eprintln!(
            "C204 {tether:?}: excursion {excursion:.3} m, gust course differs by {worst:.2e} m"
        );
        assert!(
            excursion > 0.5,
            "{tether:?}: the gust moves the UAV: {excursion}"
        );
        assert!(
            worst < 1e-3 * excursion,
            "{tether:?}: {worst} of {excursion}"
        );
        // the step at 8 s: two communication steps later (0.1 s = 3.3 τ) the lagged lift has
        // risen by less than the instantaneous one, and by more than 63 % of it
        let (k0, k1) = (before_step, before_step + 2);
        let (rise_lag, rise_instant) = (
            lag[k1][lift] - lag[k0][lift],
            instant[k1][lift] - instant[k0][lift],
        );
        eprintln!("C204 {tether:?}: lift rise in 0.1 s {rise_lag:.4} N vs {rise_instant:.4} N");
        // eq (16)'s lift depends on the speeds and the wind alone: it rises as 1 − e^{−t/τ}
        let expected = 1.0 - math::exp(-0.1f64 / 0.03);
        assert!(
            (rise_lag / rise_instant - expected).abs() < 0.01,
            "{tether:?}: {rise_lag} vs {rise_instant}, expected {expected} of it"
        );
        let (a, b) = (lag.last().unwrap(), instant.last().unwrap());
        assert!((a[speed] - 565.0).abs() < 1e-3, "{tether:?}: {}", a[speed]);
        // after the step a lag of τ is about a delay of τ: each output stays within τ times the
        // fastest rate of the instantaneous run of it, here 2 τ times the rate its 0.05 s samples
        // show (their differences average the rate over a step; measured up to 1.35 τ, the same
        // with relative_tolerance 1e-6, so the integrators' error is not what is measured)
        for (i, name) in [
            (lift, "lift"),
            (top, "top_tension"),
            (y, "uav_y"),
            (vy, "uav_vy"),
        ] {
            let rate = instant
                .windows(2)
                .skip(before_step)
                .fold(0.0f64, |m, w| m.max((w[1][i] - w[0][i]).abs() / 0.05));
            let bound = 2.0 * 0.03 * rate + 1e-6 * b[i].abs();
            let worst = (before_step..lag.len())
                .map(|k| (lag[k][i] - instant[k][i]).abs())
                .fold(0.0f64, f64::max);
            eprintln!(
                "C204 {tether:?} {name}: at most {worst:.3e} from the instantaneous run after \
                 the step (bound {bound:.3e}); at {end} s {:.5} vs {:.5}",
                a[i], b[i]
            );
            assert!(worst <= bound, "{tether:?} {name}: {worst} > {bound}");
        }
    }
}

/// C204 (derivatives): with lagging motors the rotor outputs depend on the motor states, not on
/// the commands: ∂rotor_speed_actual_1/∂rotor_speed_1 and ∂lift/∂rotor_speed_1 are 0 at a fixed
/// state (1 and a positive slope without the lag), while ∂lift/∂wind_speed is the same
/// feed-through with or without it.
#[test]
fn c204_the_directional_derivatives_see_the_motor_states() {
    let fmu = common::uav_fmu();
    let unknowns = [vr("rotor_speed_actual_1"), vr("lift")];
    let mut by_wind = Vec::new();
    for tau in [0.03, 0.0] {
        let inst = initialized(&fmu, &lagging(TetherKind::Lumped, tau), "derivatives");
        run(&inst, 0.0, 4, 0.05);
        let (s, d) = inst.directional_derivative(&unknowns, &[inputs()[1]], &[1.0]);
        assert_eq!(s, OK);
        if tau > 0.0 {
            assert_eq!(d, vec![0.0, 0.0], "no feed-through from the command");
        } else {
            assert!((d[0] - 1.0).abs() < 1e-9, "{d:?}");
            assert!(d[1] > 0.0, "the lift rises with the rotor speed: {d:?}");
        }
        let (s, w) = inst.directional_derivative(&[vr("lift")], &[inputs()[0]], &[1.0]);
        assert_eq!(s, OK);
        by_wind.push(w[0]);
    }
    assert!(by_wind[0] > 0.0, "{by_wind:?}");
    assert!((by_wind[0] / by_wind[1] - 1.0).abs() < 1e-2, "{by_wind:?}");
}
