//! The hot loop: the generalized internal and drag forces by quadrature, with no allocation, no
//! trigonometric function and no branch inside the loop.
//!
//! The quadrature points are grouped in blocks of four (`[f64; 4]` lanes, padded with zero-weight
//! copies of the last point) so the compiler vectorises the per-point arithmetic and the
//! reductions. Per block, one sweep computes u1, u1', u2, u2', u̇1, u̇2, then the strain, the axial
//! force N and the drag; a second sweep per mode projects on U_k and U_k'.

use super::operators::PointData;

/// Which drag law the kernel is compiled for.
pub const LAW_PAPER: u8 = 1;
/// Eq (7) with θ0.
pub const LAW_REFERENCE: u8 = 2;
/// Morison drag normal to the deformed cable.
pub const LAW_EXACT: u8 = 3;

/// The quadrature data as flat arrays padded to a multiple of four points (padding: zero-weight
/// copies of the last point).
#[derive(Debug, Clone, PartialEq)]
pub struct Blocks {
    /// Padded number of points.
    pub np: usize,
    /// Modes per direction.
    pub n: usize,
    w: Vec<f64>,
    p: Vec<f64>,
    k: Vec<f64>,
    s0: Vec<f64>,
    c0: Vec<f64>,
    /// Static height y0 of each point (m), where the wind field is evaluated (docs/model.md §14.2).
    pub y0: Vec<f64>,
    /// U_k at point i: `u[k * np + i]`.
    u: Vec<f64>,
    us: Vec<f64>,
}

fn padded(v: &[f64], np: usize) -> Vec<f64> {
    let last = *v.last().unwrap_or(&0.0);
    (0..np).map(|i| *v.get(i).unwrap_or(&last)).collect()
}

impl Blocks {
    /// Regroups the quadrature points `pd` (n modes).
    pub fn new(pd: &PointData, n: usize) -> Self {
        let nq = pd.len;
        let np = nq.div_ceil(4) * 4;
        let mut w = padded(&pd.w, np);
        w[nq..].iter_mut().for_each(|v| *v = 0.0);
        let mut u = Vec::with_capacity(n * np);
        let mut us = Vec::with_capacity(n * np);
        for k in 0..n {
            u.extend(padded(&pd.u[k * nq..(k + 1) * nq], np));
            us.extend(padded(&pd.us[k * nq..(k + 1) * nq], np));
        }
        Blocks {
            np,
            n,
            w,
            p: padded(&pd.p, np),
            k: padded(&pd.k, np),
            s0: padded(&pd.sin0, np),
            c0: padded(&pd.cos0, np),
            y0: padded(&pd.y0, np),
            u,
            us,
        }
    }
}

/// Per-point work arrays: the modal sums, the coefficients of U_k' and U_k in the two force
/// components, and the drag per unit length in the reference basis (kept for the global momentum
/// balance of the outputs).
#[derive(Debug, Clone, PartialEq)]
pub struct KernelScratch {
    sums: [Vec<f64>; 6],
    coef: [Vec<f64>; 4],
    /// Tangential drag per unit length at each point (N/m).
    pub drag_t: Vec<f64>,
    /// Normal drag per unit length at each point (N/m).
    pub drag_n: Vec<f64>,
    /// The wind (horizontal, vertical) at each point (m/s), set before [`run`].
    pub wind_x: Vec<f64>,
    /// See `wind_x`.
    pub wind_y: Vec<f64>,
}

impl KernelScratch {
    /// Scratch for `np` (padded) points.
    pub fn new(np: usize) -> Self {
        KernelScratch {
            sums: std::array::from_fn(|_| vec![0.0; np]),
            coef: std::array::from_fn(|_| vec![0.0; np]),
            drag_t: vec![0.0; np],
            drag_n: vec![0.0; np],
            wind_x: vec![0.0; np],
            wind_y: vec![0.0; np],
        }
    }

    /// The drag (tangential, normal) at quadrature point `i` from the last evaluation.
    pub fn drag_at(&self, i: usize) -> (f64, f64) {
        (self.drag_t[i], self.drag_n[i])
    }
}

/// The scalar constants of one evaluation.
#[derive(Debug, Clone, Copy)]
pub struct Constants {
    /// EA (N).
    pub ea: f64,
    /// ½ ρ_f C_dn d.
    pub kn: f64,
    /// ½ ρ_f C_dt d.
    pub kt: f64,
}

/// One point: (coefficient of U' in Q1, of U in Q1, of U' in Q2, of U in Q2, drag_t, drag_n).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn point<const LAW: u8, const TANGENTIAL: bool>(
    c: &Constants,
    wind: [f64; 2],
    w: f64,
    p: f64,
    kk: f64,
    s0: f64,
    c0: f64,
    u1: f64,
    u1s: f64,
    u2: f64,
    u2s: f64,
    v1: f64,
    v2: f64,
) -> [f64; 6] {
    let e1 = u1s - kk * u2;
    let e2 = u2s + kk * u1;
    let a = 1.0 + e1;
    let b = e2;
    let eps = e1 + 0.5 * (e1 * e1 + e2 * e2);
    let nn = p + c.ea * eps;
    let f1 = nn * a;
    let f2 = nn * b;
    // the air velocity (V, W) in the global frame; W = 0 leaves the paper's expressions' values
    let [wind, vertical] = wind;
    let (d1, d2) = match LAW {
        LAW_PAPER => {
            // θ = θ0 + atan2(b, a), so sin θ = (sin θ0 a + cos θ0 b)/r
            let inv_r = 1.0 / (a * a + b * b).sqrt();
            let sin_t = (s0 * a + c0 * b) * inv_r;
            let cos_t = (c0 * a - s0 * b) * inv_r;
            let wn = -wind * sin_t + vertical * cos_t - v2;
            let fnn = c.kn * wn * wn.abs();
            let ft = if TANGENTIAL {
                let wt = wind * cos_t + vertical * sin_t - v1;
                c.kt * wt * wt.abs()
            } else {
                0.0
            };
            (ft, fnn)
        }
        LAW_REFERENCE => {
            let wn = -wind * s0 + vertical * c0 - v2;
            let fnn = c.kn * wn * wn.abs();
            let ft = if TANGENTIAL {
                let wt = wind * c0 + vertical * s0 - v1;
                c.kt * wt * wt.abs()
            } else {
                0.0
            };
            (ft, fnn)
        }
        _ => {
            // tangent (a, b)/r and normal (−b, a)/r in the reference basis; relative velocity
            // (V cos θ0 − u̇1, −V sin θ0 − u̇2)
            let inv_r = 1.0 / (a * a + b * b).sqrt();
            let w1 = wind * c0 + vertical * s0 - v1;
            let w2 = -wind * s0 + vertical * c0 - v2;
            let wn = (-b * w1 + a * w2) * inv_r;
            let fnn = c.kn * wn * wn.abs() * inv_r;
            let (mut d1, mut d2) = (-fnn * b, fnn * a);
            if TANGENTIAL {
                let wt = (a * w1 + b * w2) * inv_r;
                let ft = c.kt * wt * wt.abs() * inv_r;
                d1 += ft * a;
                d2 += ft * b;
            }
            (d1, d2)
        }
    };
    [
        -w * f1,
        w * (d1 - f2 * kk),
        -w * f2,
        w * (d2 + f1 * kk),
        d1,
        d2,
    ]
}

/// Σ a·x + b·y over slices whose length is a multiple of 4, in four lanes.
#[inline(always)]
fn dot2(a: &[f64], b: &[f64], x: &[f64], y: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    for (((a, b), x), y) in a
        .chunks_exact(4)
        .zip(b.chunks_exact(4))
        .zip(x.chunks_exact(4))
        .zip(y.chunks_exact(4))
    {
        for l in 0..4 {
            acc[l] += a[l] * x[l] + b[l] * y[l];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

/// Pass 1: u1, u1', u2, u2', (u̇1,) u̇2 at every point.
#[inline(always)]
fn pass1<const NEED_V1: bool>(blk: &Blocks, sc: &mut KernelScratch, x: &[f64]) {
    let (np, n) = (blk.np, blk.n);
    let d = 2 * n;
    let [s1, s1s, s2, s2s, t1, t2] = &mut sc.sums;
    for k in 0..n {
        let (a1, a2, b1, b2) = (x[k], x[n + k], x[d + k], x[d + n + k]);
        let uk = &blk.u[k * np..(k + 1) * np];
        let usk = &blk.us[k * np..(k + 1) * np];
        let it = s1
            .iter_mut()
            .zip(s1s.iter_mut())
            .zip(s2.iter_mut())
            .zip(s2s.iter_mut())
            .zip(t1.iter_mut())
            .zip(t2.iter_mut())
            .zip(uk.iter().zip(usk));
        if k == 0 {
            for ((((((o1, o1s), o2), o2s), v1), v2), (&u, &us)) in it {
                *o1 = a1 * u;
                *o1s = a1 * us;
                *o2 = a2 * u;
                *o2s = a2 * us;
                *v1 = b1 * u;
                *v2 = b2 * u;
            }
        } else {
            for ((((((o1, o1s), o2), o2s), v1), v2), (&u, &us)) in it {
                *o1 += a1 * u;
                *o1s += a1 * us;
                *o2 += a2 * u;
                *o2s += a2 * us;
                *v1 += b1 * u;
                *v2 += b2 * u;
            }
        }
    }
}

#[inline(always)]
fn run_impl<const LAW: u8, const TANGENTIAL: bool>(
    blk: &Blocks,
    sc: &mut KernelScratch,
    x: &[f64],
    c: &Constants,
    force: &mut [f64],
) {
    // u̇1 enters only the tangential drag and the exact law's relative velocity
    let need_v1 = TANGENTIAL || LAW == LAW_EXACT;
    if need_v1 {
        pass1::<true>(blk, sc, x);
    } else {
        pass1::<false>(blk, sc, x);
    }
    let np = blk.np;
    let n = blk.n;
    let [s1, s1s, s2, s2s, t1, t2] = &mut sc.sums;
    // pass 2: per point
    let (s1, s1s, s2, s2s, t1, t2) = (
        &s1[..np],
        &s1s[..np],
        &s2[..np],
        &s2s[..np],
        &t1[..np],
        &t2[..np],
    );
    let (w, p, kv, s0, c0) = (
        &blk.w[..np],
        &blk.p[..np],
        &blk.k[..np],
        &blk.s0[..np],
        &blk.c0[..np],
    );
    let [ca, cb, cc, cd] = &mut sc.coef;
    let (ca, cb, cc, cd) = (&mut ca[..np], &mut cb[..np], &mut cc[..np], &mut cd[..np]);
    let (dt, dn) = (&mut sc.drag_t[..np], &mut sc.drag_n[..np]);
    let (wx, wy) = (&sc.wind_x[..np], &sc.wind_y[..np]);
    for i in 0..np {
        let r = point::<LAW, TANGENTIAL>(
            c,
            [wx[i], wy[i]],
            w[i],
            p[i],
            kv[i],
            s0[i],
            c0[i],
            s1[i],
            s1s[i],
            s2[i],
            s2s[i],
            t1[i],
            t2[i],
        );
        ca[i] = r[0];
        cb[i] = r[1];
        cc[i] = r[2];
        cd[i] = r[3];
        dt[i] = r[4];
        dn[i] = r[5];
    }
    // pass 3: project on the modes
    for k in 0..n {
        let uk = &blk.u[k * np..(k + 1) * np];
        let usk = &blk.us[k * np..(k + 1) * np];
        force[k] = dot2(ca, cb, usk, uk);
        force[n + k] = dot2(cc, cd, usk, uk);
    }
}

#[inline(always)]
fn dispatch(
    law: u8,
    blk: &Blocks,
    sc: &mut KernelScratch,
    x: &[f64],
    c: &Constants,
    force: &mut [f64],
) {
    match (law, c.kt > 0.0) {
        (LAW_PAPER, false) => run_impl::<LAW_PAPER, false>(blk, sc, x, c, force),
        (LAW_PAPER, true) => run_impl::<LAW_PAPER, true>(blk, sc, x, c, force),
        (LAW_REFERENCE, false) => run_impl::<LAW_REFERENCE, false>(blk, sc, x, c, force),
        (LAW_REFERENCE, true) => run_impl::<LAW_REFERENCE, true>(blk, sc, x, c, force),
        (_, false) => run_impl::<LAW_EXACT, false>(blk, sc, x, c, force),
        (_, true) => run_impl::<LAW_EXACT, true>(blk, sc, x, c, force),
    }
}

/// The same kernel compiled portable and for AVX2 (4-wide), the build chosen for this CPU at run
/// time by `multiversion`'s dispatch (which checks the CPU itself).
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn dispatch_best(
    law: u8,
    blk: &Blocks,
    sc: &mut KernelScratch,
    x: &[f64],
    c: &Constants,
    force: &mut [f64],
) {
    dispatch(law, blk, sc, x, c, force)
}

/// Whether this CPU runs the AVX2 build of the kernel (the tests compare it with the portable
/// build only where it exists).
pub fn avx2_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Writes Σ_points (−F_int + Q_drag) projected on the modes into `force` (2n) for the state `x`
/// (4n), with the drag law `law` (one of the `LAW_*`) and the tangential drag if `kt > 0`.
/// `best` runs the build chosen for this CPU (AVX2 where it has it), `false` the portable build
/// (for the tests that compare the two). Both builds perform the same operations in the same
/// order (no fused multiply-add), so they agree bit for bit.
pub fn run(
    law: u8,
    best: bool,
    blk: &Blocks,
    sc: &mut KernelScratch,
    x: &[f64],
    c: &Constants,
    force: &mut [f64],
) {
    if best {
        dispatch_best(law, blk, sc, x, c, force)
    } else {
        dispatch(law, blk, sc, x, c, force)
    }
}
