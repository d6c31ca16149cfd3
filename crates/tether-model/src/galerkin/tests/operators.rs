//! Checks C8–C10 of docs/model.md (§5.2–5.4): the internal force against its quadrature and
//! its energy, the mass matrix, and the fast path against an independent slow M⁻¹·Q; the portable
//! and AVX2 kernels bit for bit.

use super::*;
use crate::numerics::math;

#[test]
fn c8_internal_force_polynomial_gradient_and_symmetry() {
    for (mut p, op) in [base(), tunnel()] {
        for n in [1, 2, 3] {
            p.galerkin_modes = n;
            let g = GalerkinSystem::new(&p, &op).unwrap();
            let cubic = g.cubic_operators();
            let d = 2 * n;
            for i in 0..d {
                for j in 0..d {
                    assert_eq!(
                        g.operators().stiffness[i * d + j],
                        g.operators().stiffness[j * d + i]
                    );
                    assert!(
                        (cubic.k1[i * d + j] - cubic.k1[j * d + i]).abs()
                            <= 1e-12 * cubic.k1[i * d + j].abs().max(1.0)
                    );
                    assert!(
                        (g.operators().stiffness[i * d + j] - cubic.k1[i * d + j]).abs()
                            <= 1e-12 * cubic.k1[i * d + j].abs().max(1.0)
                    );
                }
            }
            for seed in 0..4 {
                let x = state(n, seed, 0.05, 2.0, 0.0);
                let q = &x[..d];
                let poly = cubic.internal_force(q);
                let quad = g.internal_force(q);
                let scale = norm(&quad).max(1.0);
                for (a, b) in poly.iter().zip(&quad) {
                    assert!((a - b).abs() < 1e-10 * scale, "n = {n}: {a} vs {b}");
                }
                // the gradient of W by central differences
                for a in 0..d {
                    let h = 1e-6;
                    let mut qp = q.to_vec();
                    let mut qm = q.to_vec();
                    qp[a] += h;
                    qm[a] -= h;
                    let fd = (g.strain_energy(&qp) - g.strain_energy(&qm)) / (2.0 * h);
                    assert!(
                        (fd - quad[a]).abs() < 1e-5 * scale,
                        "n = {n}, dof {a}: {fd} vs {}",
                        quad[a]
                    );
                }
            }
            // c0 is the prestress part: F_int(0)
            let f0 = g.internal_force(&vec![0.0; d]);
            for (a, b) in f0.iter().zip(&cubic.c0) {
                assert!((a - b).abs() < 1e-12 * b.abs().max(1.0));
            }
        }
    }
}

#[test]
fn c9_mass_matrix() {
    for (mut p, op) in [base(), tunnel()] {
        p.galerkin_modes = 4;
        let g = GalerkinSystem::new(&p, &op).unwrap();
        let d = 8;
        let m = nalgebra::DMatrix::from_row_slice(d, d, &g.mass_matrix());
        assert!((&m - m.transpose()).amax() == 0.0);
        assert!(
            nalgebra::Cholesky::new(m.clone()).is_some(),
            "positive definite"
        );
        // ρ → 0: M → m U(l) U(l)ᵀ per block
        p.cable_linear_density = 1e-12;
        p.solver_step = 1e-9; // the massless cable is stiff
        let g0 = GalerkinSystem::new(&p, &op).unwrap();
        let tip = &g0.operators().tip;
        let mb = &g0.operators().mass_block;
        for j in 0..4 {
            for k in 0..4 {
                let expect = p.uav_mass * tip[j] * tip[k];
                assert!((mb[j * 4 + k] - expect).abs() < 1e-9 * p.uav_mass, "{j}{k}");
            }
        }
    }
}

/// An independent, slow evaluation of Q(q, q̇, t): the cubic polynomial for F_int, atan2 for the
/// deformed angle, `loads::cable_drag_per_length` in the global frame for the exact law.
fn slow_generalized_force(g: &GalerkinSystem, t: f64, x: &[f64], u: &Inputs) -> Vec<f64> {
    let p = g.parameters().clone();
    let n = g.mode_count();
    let d = 2 * n;
    let wind = total_wind(&p, u.wind_speed, t);
    let mut q = g.gravity_force().to_vec();
    let fint = g.cubic_operators().internal_force(&x[..d]);
    for i in 0..d {
        q[i] -= fint[i];
    }
    let quad = g.quadrature();
    let sol = g.static_solution();
    let kn = 0.5 * p.air_density * p.cable_normal_drag_coefficient * p.cable_diameter;
    let kt = 0.5 * p.air_density * p.cable_tangential_drag_coefficient * p.cable_diameter;
    for i in 0..quad.len {
        let s = quad.s[i];
        let pt = sol.at(s);
        let th0 = pt.angle;
        let (mut u1, mut u1s, mut u2, mut u2s, mut v1, mut v2) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for k in 0..n {
            let (uk, usk) = (g.modes().value(k, s), g.modes().slope(k, s));
            u1 += x[k] * uk;
            u1s += x[k] * usk;
            u2 += x[n + k] * uk;
            u2s += x[n + k] * usk;
            v1 += x[d + k] * uk;
            v2 += x[d + n + k] * uk;
        }
        let a = 1.0 + u1s - pt.curvature * u2;
        let b = u2s + pt.curvature * u1;
        let theta = th0 + math::atan2(b, a);
        let (f1, f2) = match p.cable_drag_law {
            CableDragLaw::Paper | CableDragLaw::Reference => {
                let ang = if p.cable_drag_law == CableDragLaw::Paper {
                    theta
                } else {
                    th0
                };
                let wn = -wind * math::sin(ang) - v2;
                let wt = wind * math::cos(ang) - v1;
                (kt * wt * wt.abs(), kn * wn * wn.abs())
            }
            CableDragLaw::Exact => {
                let (e1, e2) = (
                    [math::cos(th0), math::sin(th0)],
                    [-math::sin(th0), math::cos(th0)],
                );
                let tangent = [math::cos(theta), math::sin(theta)];
                let vel = [v1 * e1[0] + v2 * e2[0], v1 * e1[1] + v2 * e2[1]];
                let f = cable_drag_per_length(&p, tangent, [wind - vel[0], -vel[1]]);
                (f[0] * e1[0] + f[1] * e1[1], f[0] * e2[0] + f[1] * e2[1])
            }
        };
        for k in 0..n {
            let uk = g.modes().value(k, s);
            q[k] += quad.w[i] * f1 * uk;
            q[n + k] += quad.w[i] * f2 * uk;
        }
    }
    let th_l = g.statics().top_angle;
    let phi = p.pitch_angle;
    let (v1l, v2l) = (0..n).fold((0.0, 0.0), |acc, k| {
        (
            acc.0 + x[d + k] * g.modes().tip(k),
            acc.1 + x[d + n + k] * g.modes().tip(k),
        )
    });
    let vel = [
        v1l * math::cos(th_l) - v2l * math::sin(th_l),
        v1l * math::sin(th_l) + v2l * math::cos(th_l),
    ];
    let loads = uav_loads(&p, wind, &u.rotor_speeds, vel);
    for k in 0..n {
        let tip = g.modes().tip(k);
        q[k] += tip * (loads.lift * math::sin(th_l + phi) + loads.drag * math::cos(th_l + phi));
        q[n + k] += tip * (loads.lift * math::cos(th_l + phi) - loads.drag * math::sin(th_l + phi));
    }
    q
}

#[test]
fn c10_fast_path_equals_m_inverse_q() {
    for law in [
        CableDragLaw::Paper,
        CableDragLaw::Reference,
        CableDragLaw::Exact,
    ] {
        for cdt in [0.0, 0.1] {
            for (mut p, op) in [base(), tunnel()] {
                p.cable_drag_law = law;
                p.cable_tangential_drag_coefficient = cdt;
                p.galerkin_modes = 3;
                let mut g = GalerkinSystem::new(&p, &op).unwrap();
                let n = 3;
                let d = 2 * n;
                let m = nalgebra::DMatrix::from_row_slice(d, d, &g.mass_matrix());
                for seed in 0..3 {
                    let x = state(n, 10 + seed, 0.02, 3.0, 2.0);
                    let u = Inputs {
                        wind_speed: op.wind_speed,
                        rotor_speeds: [op.rotor_speeds[0], 470.0, 500.0, op.rotor_speeds[3]],
                        ..Default::default()
                    };
                    let t = 1.3;
                    let fast = g.generalized_force(t, &x, &u);
                    let slow = slow_generalized_force(&g, t, &x, &u);
                    let scale = norm(g.gravity_force());
                    for (a, b) in fast.iter().zip(&slow) {
                        assert!(
                            (a - b).abs() < 1e-10 * scale,
                            "{law:?} C_dt {cdt}: {a} vs {b}"
                        );
                    }
                    let mut dx = vec![0.0; 4 * n];
                    g.derivative(t, &x, &u, &mut dx);
                    let acc = m
                        .clone()
                        .lu()
                        .solve(&nalgebra::DVector::from_vec(slow))
                        .unwrap();
                    assert_eq!(&dx[..d], &x[d..]);
                    for i in 0..d {
                        assert!(
                            (dx[d + i] - acc[i]).abs() < 1e-10 * acc.amax().max(1.0),
                            "{law:?}: {i}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn portable_and_avx2_kernels_agree_bit_for_bit() {
    let (mut p, op) = base();
    p.galerkin_modes = 5;
    let mut g = GalerkinSystem::new(&p, &op).unwrap();
    let x = state(5, 3, 0.02, 3.0, 2.0);
    let u = Inputs {
        wind_speed: 5.0,
        rotor_speeds: [482.0; 4],
        ..Default::default()
    };
    let a = g.generalized_force(0.7, &x, &u);
    let avx2 = g.avx2;
    g.avx2 = !avx2 && kernel::avx2_available();
    let b = g.generalized_force(0.7, &x, &u);
    assert_eq!(a, b);
}
