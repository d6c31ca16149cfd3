//! Checks C12–C18, C20, C21 and C23 of `docs/model.md` (Appendix A) for the Galerkin model.

use tether_model::galerkin::GalerkinSystem;
use tether_model::loads::total_wind;
use tether_model::numerics::math;
use tether_model::{
    output_array, InputSignal, Inputs, IntegratorKind, OperatingPoint, Outputs, Parameters, Preset,
    Simulation, TetherSystem,
};

fn case(preset: Preset, modes: usize) -> (Parameters, OperatingPoint) {
    let (mut p, op) = preset.build();
    p.allow_unphysical_statics = true;
    p.galerkin_modes = modes;
    (p, op)
}

fn inputs(op: &OperatingPoint) -> InputSignal {
    InputSignal::constant(Inputs {
        wind_speed: op.wind_speed,
        rotor_speeds: op.rotor_speeds,
        ..Default::default()
    })
}

fn sim(p: &Parameters, op: &OperatingPoint) -> Simulation<GalerkinSystem> {
    Simulation::new(GalerkinSystem::new(p, op).unwrap(), 0.0)
}

/// Outputs every `every` seconds up to `t_end` (the first at `every`).
fn history(p: &Parameters, op: &OperatingPoint, t_end: f64, every: f64) -> Vec<Outputs> {
    let mut s = sim(p, op);
    let u = inputs(op);
    let steps = (t_end / every).round() as usize;
    (1..=steps)
        .map(|i| {
            s.advance(i as f64 * every, &u).unwrap();
            s.outputs(&u)
        })
        .collect()
}

fn drag_off(p: &mut Parameters) {
    p.cable_normal_drag_coefficient = 0.0;
    p.uav_drag_area = 0.0;
    p.gust_amplitude = 0.0;
}

/// Max |H(t) − H(0)| and max KE over `t_end` from the displaced state `x0`, drag off.
fn energy_drift(p: &Parameters, op: &OperatingPoint, x0: &[f64], t_end: f64) -> (f64, f64) {
    let mut s = sim(p, op);
    s.set_state(0.0, x0).unwrap();
    let u = inputs(op);
    let ui = u.at(0.0);
    let h0 = s.system_mut().energy(0.0, x0, &ui);
    let (mut drift, mut ke_max): (f64, f64) = (0.0, 0.0);
    let n = (t_end / 0.05).round() as usize;
    for i in 1..=n {
        let t = i as f64 * 0.05;
        s.advance(t, &u).unwrap();
        let x = s.state().to_vec();
        let h = s.system_mut().energy(t, &x, &ui);
        drift = drift.max((h - h0).abs());
        ke_max = ke_max.max(s.system().kinetic_energy(&x));
    }
    (drift, ke_max)
}

#[test]
fn c12_energy_is_conserved_without_drag() {
    for (preset, x_normal) in [(Preset::PaperBase, 5.0), (Preset::PaperTunnel, 0.3)] {
        let (mut p, op) = case(preset, 2);
        drag_off(&mut p);
        // the fixed-step RK4 this bound was set for (the adaptive integrators' drift is set by
        // relative_tolerance instead)
        p.integrator = IntegratorKind::Rk4;
        // displaced along the lowest structural mode (tip amplitude `x_normal`): a large, slow,
        // nonlinear swing that still resolves the stiff axial mode it couples to
        let modal = GalerkinSystem::new(&p, &op).unwrap().modal_analysis();
        let shape = &modal.shapes[0];
        let tip = shape.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        let mut x0 = vec![0.0; 8];
        for (x, s) in x0.iter_mut().zip(shape) {
            *x = s * x_normal / tip;
        }
        let (drift, ke) = energy_drift(&p, &op, &x0, 20.0);
        eprintln!("{preset:?}: drift {drift:.3e}, KE_max {ke:.3e}");
        assert!(ke > 0.0);
        assert!(
            drift < 1e-5 * ke,
            "{preset:?}: drift {drift:.3e} against KE_max {ke:.3e}"
        );
        p.solver_step /= 2.0;
        let (drift2, _) = energy_drift(&p, &op, &x0, 20.0);
        let ratio = drift / drift2;
        eprintln!("{preset:?}: ratio {ratio:.2}");
        assert!(
            (10.0..=70.0).contains(&ratio),
            "{preset:?}: halving dt reduced the drift by {ratio:.1}"
        );
    }
}

/// |X(f)| of the Hann-windowed samples `y` (spacing `h`).
fn dft_magnitude(y: &[f64], h: f64, f: f64) -> f64 {
    let n = y.len() as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for (i, v) in y.iter().enumerate() {
        let w = 0.5 - 0.5 * math::cos(2.0 * std::f64::consts::PI * i as f64 / (n - 1.0));
        let ph = 2.0 * std::f64::consts::PI * f * i as f64 * h;
        re += w * v * math::cos(ph);
        im -= w * v * math::sin(ph);
    }
    math::hypot(re, im)
}

#[test]
fn c13_small_amplitude_frequency_matches_the_eigenvalue() {
    let (mut p, op) = case(Preset::PaperTunnel, 2);
    drag_off(&mut p);
    let g = GalerkinSystem::new(&p, &op).unwrap();
    let modal = g.modal_analysis();
    let f1 = modal.frequencies_hz[0];
    let shape = &modal.shapes[0];
    let scale = 1e-4 / shape.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    let mut x0 = vec![0.0; 8];
    for (x, s) in x0.iter_mut().zip(shape) {
        *x = s * scale;
    }
    let mut s = Simulation::new(g, 0.0);
    s.set_state(0.0, &x0).unwrap();
    let u = inputs(&op);
    let h = 0.05;
    let t_rec = 30.0 / f1;
    let n = (t_rec / h).round() as usize;
    let y: Vec<f64> = (1..=n)
        .map(|i| {
            s.advance(i as f64 * h, &u).unwrap();
            s.outputs(&u).uav_normal_displacement
        })
        .collect();
    // coarse scan over 0.01..5 Hz, then golden-section refinement around the largest value
    let df = 0.25 / t_rec;
    let mut best = (0.0, 0.0);
    let mut f = 0.01;
    while f < 5.0 {
        let m = dft_magnitude(&y, h, f);
        if m > best.1 {
            best = (f, m);
        }
        f += df;
    }
    let (mut a, mut b) = (best.0 - df, best.0 + df);
    let gr = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..60 {
        let c = b - gr * (b - a);
        let d = a + gr * (b - a);
        if dft_magnitude(&y, h, c) > dft_magnitude(&y, h, d) {
            b = d;
        } else {
            a = c;
        }
    }
    let peak = 0.5 * (a + b);
    assert!(
        ((peak - f1) / f1).abs() < 5e-3,
        "FFT peak {peak} Hz against eig {f1} Hz"
    );
}

#[test]
fn c14_dt_convergence_is_fourth_order() {
    let finals: Vec<Vec<f64>> = [0.01, 0.005, 0.0025]
        .iter()
        .map(|&dt| {
            let (mut p, op) = case(Preset::PaperBase, 2);
            p.integrator = IntegratorKind::Rk4;
            p.solver_step = dt;
            let mut s = sim(&p, &op);
            s.advance(20.0, &inputs(&op)).unwrap();
            s.state().to_vec()
        })
        .collect();
    let dist = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| math::powi(x - y, 2))
            .sum::<f64>()
            .sqrt()
    };
    let e12 = dist(&finals[0], &finals[1]);
    let e23 = dist(&finals[1], &finals[2]);
    let order = math::log2(e12 / e23);
    assert!(
        (3.3..=4.7).contains(&order),
        "observed order {order:.2} ({e12:.3e}, {e23:.3e})"
    );
}

#[test]
fn c15_quadrature_convergence() {
    let runs: Vec<Vec<Outputs>> = [64, 128]
        .iter()
        .map(|&nq| {
            let (mut p, op) = case(Preset::PaperBase, 2);
            p.galerkin_quadrature_points = nq;
            history(&p, &op, 20.0, 0.1)
        })
        .collect();
    let mut max_u: f64 = 0.0;
    let mut max_d: f64 = 0.0;
    for (a, b) in runs[0].iter().zip(&runs[1]) {
        for (x, y) in [
            (a.uav_tangential_displacement, b.uav_tangential_displacement),
            (a.uav_normal_displacement, b.uav_normal_displacement),
        ] {
            max_u = max_u.max(y.abs());
            max_d = max_d.max((x - y).abs());
        }
    }
    assert!(max_u > 1.0, "the gust moves the UAV");
    assert!(
        max_d < 1e-3 * max_u,
        "64 vs 128 points: {max_d:.3e} against {max_u:.3e}"
    );
}

#[test]
fn c16_mirror_symmetry() {
    for preset in [Preset::PaperBase, Preset::PaperTunnel] {
        for law in [1.0, 3.0] {
            let (mut p, op) = case(preset, 3);
            p.set_by_name("cable_drag_law", law).unwrap();
            let mut pm = p.clone();
            pm.gust_amplitude = -p.gust_amplitude;
            pm.pitch_angle = -p.pitch_angle;
            let opm = OperatingPoint {
                wind_speed: -op.wind_speed,
                ..op
            };
            let a = history(&p, &op, 10.0, 0.25);
            let b = history(&pm, &opm, 10.0, 0.25);
            for (o, m) in a.iter().zip(&b) {
                let tol = 1e-8 * (1.0 + o.uav_x.abs());
                assert!(
                    (o.uav_x + m.uav_x).abs() < tol,
                    "{preset:?}: x {} vs {}",
                    o.uav_x,
                    m.uav_x
                );
                assert!(
                    (o.uav_y - m.uav_y).abs() < tol,
                    "{preset:?}: y {} vs {}",
                    o.uav_y,
                    m.uav_y
                );
                assert!((o.top_tension - m.top_tension).abs() < 1e-8 * o.top_tension);
                assert!((o.bottom_tension - m.bottom_tension).abs() < 1e-8 * o.bottom_tension);
                assert!((o.lift - m.lift).abs() < 1e-8 * o.lift);
                assert!((o.uav_drag + m.uav_drag).abs() < 1e-8 * (1.0 + o.uav_drag.abs()));
            }
        }
    }
}

#[test]
fn c17_small_gusts_respond_linearly() {
    let peak = |va: f64| {
        let (mut p, op) = case(Preset::PaperBase, 2);
        p.gust_amplitude = va;
        history(&p, &op, 20.0, 0.05).iter().fold(0.0_f64, |a, o| {
            a.max(o.uav_normal_displacement.abs())
                .max(o.uav_tangential_displacement.abs())
        })
    };
    let (a, b) = (peak(0.01), peak(0.02));
    assert!(a > 0.0);
    let ratio = b / a;
    assert!((ratio - 2.0).abs() < 0.02, "response ratio {ratio}");
}

#[test]
fn c18_ritz_monotonicity() {
    for preset in [Preset::PaperBase, Preset::PaperTunnel] {
        let freqs: Vec<Vec<f64>> = [1, 2, 4, 8, 12]
            .iter()
            .map(|&n| {
                let (mut p, op) = case(preset, n);
                p.solver_step = 1e-5; // modal analysis only: any N must build
                GalerkinSystem::new(&p, &op)
                    .unwrap()
                    .structural_frequencies()
            })
            .collect();
        for w in freqs.windows(2) {
            for (i, (coarse, fine)) in w[0].iter().zip(&w[1]).enumerate() {
                assert!(
                    *fine <= coarse * (1.0 + 1e-9),
                    "{preset:?}: mode {i}: {fine} > {coarse}"
                );
            }
        }
        let (f8, f12) = (freqs[3][0], freqs[4][0]);
        assert!(
            (f8 - f12).abs() < 0.05 * f12,
            "{preset:?}: N = 8 {f8} vs N = 12 {f12}"
        );
        // and 2+2 is not converged: its lowest mode is far above N = 12's
        if preset == Preset::PaperBase {
            assert!(freqs[1][0] > 2.5 * f12, "{} vs {f12}", freqs[1][0]);
        }
    }
}

#[test]
fn c20_gust_profile_in_the_outputs() {
    let (mut p, op) = case(Preset::PaperTunnel, 2);
    p.gust_start = 2.0;
    let t_len = p.gust_period;
    let va = p.gust_amplitude;
    let v = |t: f64| total_wind(&p, op.wind_speed, t);
    assert_eq!(v(1.999), op.wind_speed);
    assert_eq!(v(2.0 + t_len + 1e-9), op.wind_speed);
    assert!((v(2.0 + t_len / 2.0) - (op.wind_speed + va)).abs() < 1e-12);
    let n = 4000;
    let h = t_len / n as f64;
    let integral: f64 = (0..n)
        .map(|i| (v(2.0 + (i as f64 + 0.5) * h) - op.wind_speed) * h)
        .sum();
    assert!((integral - va * t_len / 2.0).abs() < 1e-9);
    // the model sees the same wind
    let o = history(&p, &op, 2.5, 2.5);
    assert!((o[0].total_wind_speed - v(2.5)).abs() < 1e-12);
}

#[test]
fn c21_outputs_stay_finite() {
    for (preset, modes) in [
        (Preset::PaperBase, 2),
        (Preset::PaperBase, 16),
        (Preset::PaperTunnel, 2),
        (Preset::PaperTunnel, 8),
    ] {
        let (p, op) = case(preset, modes);
        let outs = history(&p, &op, 10.0, 0.05);
        for o in &outs {
            assert!(
                output_array(o).iter().all(|v| v.is_finite()),
                "{preset:?} N = {modes}: {o:?}"
            );
        }
        // the gust moves the system
        let moved = outs.iter().any(|o| o.uav_normal_displacement.abs() > 1e-3);
        assert!(moved, "{preset:?} N = {modes}");
    }
}

#[test]
fn c23_locking_signature() {
    // EA × 100: the 1+1 truncation's lowest frequency grows like √EA (× 10); a converged N = 8
    // keeps its slow pendulum/sag frequency.
    let lowest = |modes: usize, factor: f64| {
        let (mut p, op) = case(Preset::PaperBase, modes);
        p.cable_elastic_modulus *= factor;
        p.solver_step = 1e-6;
        GalerkinSystem::new(&p, &op)
            .unwrap()
            .structural_frequencies()[0]
    };
    let r1 = lowest(1, 100.0) / lowest(1, 1.0);
    let r8 = lowest(8, 100.0) / lowest(8, 1.0);
    assert!(r1 > 7.0, "N = 1: × {r1}");
    assert!(r8 < 1.5, "N = 8: × {r8}");
    println!("locking: N = 1 grows × {r1:.2}, N = 8 × {r8:.2} for EA × 100");
}

#[test]
fn galerkin_2_plus_2_gust_kinematics() {
    // docs/model.md §5.6: 2+2 gives UAV y −41..+6 m for the Table 1 gust (the converged answer is
    // −51..+41 m)
    let (p, op) = case(Preset::PaperBase, 2);
    let outs = history(&p, &op, 100.0, 0.1);
    let (lo, hi) = outs.iter().fold((f64::MAX, f64::MIN), |a, o| {
        (a.0.min(o.uav_y), a.1.max(o.uav_y))
    });
    assert!(
        (lo + 41.4).abs() < 1.0 && (hi - 6.1).abs() < 1.0,
        "{lo}..{hi}"
    );
    let _ = outs[0].cable_slack;
    let sys = GalerkinSystem::new(&p, &op).unwrap();
    assert_eq!(sys.state_len(), 8);
}
