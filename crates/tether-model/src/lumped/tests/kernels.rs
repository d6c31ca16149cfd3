//! The force kernels (docs/model.md §6.3): the structure-of-arrays kernel against the
//! node-at-a-time reference assembly, and the AVX2 and portable builds, bit for bit.

use super::*;
use crate::numerics::math;

/// A small deterministic generator of uniform numbers in [-1, 1) (xorshift64*).
struct Uniform(u64);

impl Uniform {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        bits as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// The structure-of-arrays kernel (portable and AVX2 builds) reproduces the node-at-a-time force
/// assembly it replaced bit for bit: taut, slack, grounded and zero-length segments, with and
/// without ground, tangential drag and the bilateral law of the static solver.
#[test]
fn kernel_matches_reference_assembly_bit_for_bit() {
    use forces::{avx2_available, node_forces, CableConstants, ForceScratch};
    use reference::RefScratch;
    let mut rng = Uniform(0x9e37_79b9_7f4a_7c15);
    let (p_base, _) = Preset::PaperBase.build();
    let (p_susp, _) = Preset::Suspended.build();
    let p_tangential = Parameters {
        cable_tangential_drag_coefficient: 0.05,
        ..p_base.clone()
    };
    let p_off = Parameters {
        ground_contact: false,
        ..p_susp.clone()
    };
    let mut compared = 0;
    for p in [p_base, p_susp, p_tangential, p_off] {
        for n in [2, 3, 7, 20, 50] {
            let p = Parameters {
                lumped_segments: n,
                ..p.clone()
            };
            for bilateral in [false, true] {
                let mut c = CableConstants::new(&p);
                c.bilateral = bilateral;
                let l0 = c.segment_length;
                for trial in 0..20 {
                    // a cable rising at 30° with random stretch/slack, some nodes below ground
                    let mut pos = vec![[0.0; 2]; n + 1];
                    let mut vel = vec![[0.0; 2]; n + 1];
                    for i in 1..=n {
                        let stretch = 1.0 + 0.02 * rng.next();
                        let angle = 0.5 + 0.8 * rng.next();
                        pos[i] = [
                            pos[i - 1][0] + l0 * stretch * math::cos(angle),
                            pos[i - 1][1] + l0 * stretch * math::sin(angle) - 0.3 * l0,
                        ];
                        vel[i] = [3.0 * rng.next(), 3.0 * rng.next()];
                    }
                    if trial % 5 == 0 && n > 2 {
                        // a zero-length segment and coincident neighbours of a node
                        pos[2] = pos[1];
                        pos[3] = pos[1];
                    }
                    let wind = 5.0 + 6.0 * rng.next();
                    let uav_force = [10.0 * rng.next(), 20.0 * rng.next()];
                    let mut want = RefScratch::new(n);
                    reference::node_forces(&c, &p, &pos, &vel, wind, uav_force, &mut want);
                    for avx2 in [false, true] {
                        if avx2 && !avx2_available() {
                            continue;
                        }
                        let mut s = ForceScratch::new(n);
                        s.set_avx2(avx2);
                        for i in 1..=n {
                            s.set_node(i, pos[i], vel[i]);
                        }
                        s.set_uniform_wind([wind, 0.0]);
                        node_forces(&c, &p, uav_force, &mut s);
                        for i in 0..=n {
                            let f = want.forces[i];
                            assert_eq!(
                                [f[0].to_bits(), f[1].to_bits()],
                                s.node_force(i).map(f64::to_bits),
                                "n = {n}, node {i}, avx2 = {avx2}: {f:?} vs {:?}",
                                s.node_force(i)
                            );
                        }
                        for (j, seg) in want.segments.iter().enumerate() {
                            assert_eq!(seg.direction, s.direction(j));
                            assert_eq!(seg.length.to_bits(), s.lengths()[j].to_bits());
                            assert_eq!(seg.force.to_bits(), s.axial_forces()[j].to_bits());
                            assert_eq!(seg.slack, s.lengths()[j] <= l0);
                        }
                        compared += 1;
                    }
                }
            }
        }
    }
    assert!(compared >= 800, "{compared}");
}

/// The state derivative is the same bit for bit in the AVX2 and the portable build, and equals
/// the reference assembly's forces divided by the node masses.
#[test]
fn state_derivative_builds_agree_bit_for_bit() {
    let (p, op) = Preset::PaperBase.build();
    for n in [2, 5, 20, 50] {
        let p = Parameters {
            lumped_segments: n,
            ..p.clone()
        };
        let mut sys = build(&p, &op);
        let mut x = vec![0.0; sys.state_len()];
        sys.initial_state(&mut x);
        let mut rng = Uniform(0x0123_4567_89ab_cdef ^ n as u64);
        for v in x.iter_mut() {
            *v += 0.05 * rng.next();
        }
        let u = inputs(&op).value;
        let mut derivatives = Vec::new();
        for avx2 in [false, true] {
            sys.cable.scratch.set_avx2(avx2);
            let mut dx = vec![0.0; x.len()];
            sys.derivative(0.7, &x, &u, &mut dx);
            derivatives.push(dx);
        }
        let bits = |d: &[f64]| d.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&derivatives[0]), bits(&derivatives[1]), "n = {n}");
        let forces = sys.node_forces(0.7, &x, &u);
        for (i, f) in forces.iter().enumerate() {
            let inv = 1.0 / sys.node_mass(i + 1);
            let a = &derivatives[0][2 * n + 2 * i..2 * n + 2 * i + 2];
            assert_eq!(
                [a[0].to_bits(), a[1].to_bits()],
                [(f[0] * inv).to_bits(), (f[1] * inv).to_bits()]
            );
        }
        assert_eq!(derivatives[0][..2 * n], x[2 * n..]);
    }
}
