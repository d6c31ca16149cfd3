//! The model's transcendental functions, the same bits on every platform (docs/model.md §12.6,
//! docs/platforms.md "The comparison with Linux, and libm").
//!
//! **Why not `f64::exp` and friends.** Rust's `f64::exp`, `ln`, `powf`, `sin`, `cos`, `tan`,
//! `asin`, `acos`, `atan2`, `hypot`, … call the C library of the platform the FMU is built for:
//! glibc on Linux, mingw-w64 and `msvcrt.dll` on Windows, Apple's libm on macOS. Those agree to
//! about an ulp but not to the last bit, and one last bit is enough to tip a discrete decision of
//! an adaptive integrator (accept or reject a step, the next step size): the lumped base case under
//! its default integrator then differed between the Windows and the Linux library by 1.6e-5 of the
//! top tension from 60 s on (issue 28). Every function here is the pure-Rust `libm` crate (a port
//! of musl's, itself of FreeBSD's msun), compiled from the same source for every target, using
//! only IEEE-exact operations (`+ − × ÷`, `sqrt`, `fma`, rounding) whose results the standard
//! fixes to the bit; so the model computes the same bits on Linux, Windows, macOS, x86-64 and
//! arm64.
//!
//! **What stays native.** `f64::sqrt`, `abs`, `floor`, `ceil`, `round`, `trunc`, `min`, `max`,
//! `clamp`, `rem_euclid`, `to_radians` and the arithmetic operators are exactly rounded by IEEE
//! 754 (or exact) on every platform. [`powi`] is routed as well, although LLVM lowers
//! `f64::powi` the same on every target (products by repeated squaring, inline or compiler-rt's
//! `__powidf2`): its documented precision is "unspecified", so an LLVM change could move it; the
//! loop here is that repeated squaring, written down, and gives today's bits.
//!
//! `clippy.toml` forbids the platform's versions (`disallowed-methods`, with a reason pointing
//! here) in the crates that make up the FMUs, so `cargo clippy -D warnings` fails on a new call
//! site; code that never runs inside an FMU (the command line, the analyses of tests and
//! benches) may allow them.

use nalgebra::{Quaternion, Unit, UnitQuaternion, Vector3};

/// eˣ.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// The natural logarithm ln x.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// log₁₀ x.
#[inline]
pub fn log10(x: f64) -> f64 {
    libm::log10(x)
}

/// log₂ x.
#[inline]
pub fn log2(x: f64) -> f64 {
    libm::log2(x)
}

/// The logarithm of `x` to `base`, ln x / ln base (as `f64::log` computes it).
#[inline]
pub fn log(x: f64, base: f64) -> f64 {
    ln(x) / ln(base)
}

/// xʸ.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// xⁿ by repeated squaring: the products of compiler-rt's `__powidf2` (and of LLVM's inline
/// expansion of `llvm.powi`) in the same order, so the bits are those of `f64::powi` today.
#[inline]
pub fn powi(x: f64, n: i32) -> f64 {
    let mut m = n.unsigned_abs();
    let mut square = x;
    let mut r = if m & 1 == 1 { x } else { 1.0 };
    m >>= 1;
    while m != 0 {
        square *= square;
        if m & 1 == 1 {
            r *= square;
        }
        m >>= 1;
    }
    if n < 0 {
        1.0 / r
    } else {
        r
    }
}

/// sin x.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos x.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// (sin x, cos x), each exactly [`sin`] and [`cos`] (as `f64::sin_cos` is the pair of its own).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    (sin(x), cos(x))
}

/// tan x.
#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

/// arcsin x (rad).
#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// arccos x (rad).
#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// arctan x (rad).
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

/// The angle of the point (x, y), atan2(y, x) ∈ [−π, π], called as `atan2(y, x)` like
/// `y.atan2(x)`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// √(x² + y²) without overflow or underflow in the squares.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// nalgebra's `UnitQuaternion::from_euler_angles` (the same products in the same order) on
/// [`sin_cos`]: the rotation by yaw about z, then pitch about y, then roll about x.
pub fn from_euler_angles(roll: f64, pitch: f64, yaw: f64) -> UnitQuaternion<f64> {
    let (sr, cr) = sin_cos(roll * 0.5);
    let (sp, cp) = sin_cos(pitch * 0.5);
    let (sy, cy) = sin_cos(yaw * 0.5);
    UnitQuaternion::new_unchecked(Quaternion::new(
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ))
}

/// nalgebra's `UnitQuaternion::euler_angles` (roll, pitch, yaw; through the rotation matrix, as
/// Slabaugh's "Computing Euler angles from a rotation matrix") on [`asin`], [`cos`], [`atan2`].
pub fn euler_angles(q: &UnitQuaternion<f64>) -> (f64, f64, f64) {
    let r = q.to_rotation_matrix();
    let m = r.matrix();
    if m[(2, 0)].abs() < 1.0 {
        let pitch = -asin(m[(2, 0)]);
        let c = cos(pitch);
        let roll = atan2(m[(2, 1)] / c, m[(2, 2)] / c);
        let yaw = atan2(m[(1, 0)] / c, m[(0, 0)] / c);
        (roll, pitch, yaw)
    } else if m[(2, 0)] <= -1.0 {
        (
            atan2(m[(0, 1)], m[(0, 2)]),
            std::f64::consts::FRAC_PI_2,
            0.0,
        )
    } else {
        (
            -atan2(-m[(0, 1)], -m[(0, 2)]),
            -std::f64::consts::FRAC_PI_2,
            0.0,
        )
    }
}

/// nalgebra's `UnitQuaternion::from_axis_angle` on [`sin_cos`]: the rotation by `angle` (rad)
/// about `axis`.
pub fn from_axis_angle(axis: &Unit<Vector3<f64>>, angle: f64) -> UnitQuaternion<f64> {
    let (s, c) = sin_cos(angle / 2.0);
    UnitQuaternion::new_unchecked(Quaternion::from_parts(c, axis.as_ref() * s))
}

/// nalgebra's `UnitQuaternion::rotation_between` on [`acos`] and [`from_axis_angle`]: the
/// smallest rotation taking the direction of `a` onto that of `b`; `None` when they are opposite
/// (the axis is undefined), the identity when either is zero or they are parallel.
pub fn rotation_between(a: &Vector3<f64>, b: &Vector3<f64>) -> Option<UnitQuaternion<f64>> {
    let (Some(na), Some(nb)) = (Unit::try_new(*a, 0.0), Unit::try_new(*b, 0.0)) else {
        return Some(UnitQuaternion::identity());
    };
    if let Some(axis) = Unit::try_new(na.cross(&nb), f64::EPSILON) {
        let cos = na.dot(&nb);
        // The cosine may leave [−1, 1] by rounding.
        if cos <= -1.0 {
            None
        } else if cos >= 1.0 {
            Some(UnitQuaternion::identity())
        } else {
            Some(from_axis_angle(&axis, acos(cos)))
        }
    } else if na.dot(&nb) < 0.0 {
        None
    } else {
        Some(UnitQuaternion::identity())
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // the platform's functions are the reference here
mod tests {
    use super::*;

    /// Arguments over the ranges the model uses and beyond (angles of several turns, tiny and
    /// large magnitudes, the signs).
    fn arguments() -> Vec<f64> {
        let mut xs: Vec<f64> = (0..2000)
            .map(|k| -20.0 + 40.0 * k as f64 / 1999.0)
            .collect();
        xs.extend([1e-300, 1e-12, 0.5, 1.0, 2.0, 700.0, -700.0, 1e10]);
        xs
    }

    type Pair = (&'static str, fn(f64) -> f64, fn(f64) -> f64);

    /// Units in the last place between `a` and `b` (0 when both are NaN, whatever their payload).
    fn ulps(a: f64, b: f64) -> u64 {
        if a.is_nan() && b.is_nan() {
            return 0;
        }
        (a.to_bits() as i64).abs_diff(b.to_bits() as i64)
    }

    /// Each function agrees with the platform's within 1 ulp (both are faithfully rounded; the
    /// routing changes last bits only, never a formula), and NaN and the infinities pass alike.
    #[test]
    fn c196_portable_functions_agree_with_the_platform_to_an_ulp() {
        let pairs: [Pair; 9] = [
            ("exp", exp, f64::exp),
            ("sin", sin, f64::sin),
            ("cos", cos, f64::cos),
            ("tan", tan, f64::tan),
            ("atan", atan, f64::atan),
            ("ln", |x| ln(x.abs()), |x| x.abs().ln()),
            ("log10", |x| log10(x.abs()), |x| x.abs().log10()),
            ("asin", |x| asin(x / 20.0), |x| (x / 20.0).asin()),
            ("acos", |x| acos(x / 20.0), |x| (x / 20.0).acos()),
        ];
        for (name, ours, platform) in pairs {
            for x in arguments() {
                let (a, b) = (ours(x), platform(x));
                assert!(ulps(a, b) <= 1, "{name}({x:e}) = {a:e}, platform {b:e}");
            }
            for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let (a, b) = (ours(x), platform(x));
                assert!(
                    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                    "{name}({x})"
                );
            }
        }
        for x in arguments() {
            for y in [-3.5, -1.0, 1e-9, 0.3, 2.0, 11.0 / 6.0] {
                let p = (powf(x.abs(), y), x.abs().powf(y));
                assert!(ulps(p.0, p.1) <= 1, "powf({x}, {y}) {p:?}");
                let a = (atan2(y, x), y.atan2(x));
                assert!(ulps(a.0, a.1) <= 1, "atan2({y}, {x}) {a:?}");
                let h = (hypot(x, y), x.hypot(y));
                assert!(ulps(h.0, h.1) <= 1, "hypot({x}, {y}) {h:?}");
            }
        }
    }

    /// [`powi`] gives `f64::powi`'s bits, and xⁿ⁺¹ = xⁿ·x where both are exact (small integers).
    #[test]
    fn c196_powi_reproduces_the_platform_bit_for_bit() {
        for x in arguments() {
            for n in -9..=9 {
                assert_eq!(powi(x, n).to_bits(), x.powi(n).to_bits(), "{x:e}^{n}");
            }
        }
        for n in 0..20 {
            assert_eq!(powi(3.0, n + 1), powi(3.0, n) * 3.0);
        }
        assert_eq!(powi(0.0, -1), f64::INFINITY);
    }

    /// The attitude helpers reproduce nalgebra's to rounding and invert each other.
    #[test]
    fn c196_attitude_helpers_match_nalgebra() {
        for &(r, p, y) in &[
            (0.0, 0.0, 0.0),
            (0.3, -0.2, 2.9),
            (-1.2, 1.0, -3.0),
            (0.1, 1.5, 0.4),
        ] {
            let q = from_euler_angles(r, p, y);
            assert!(q.angle_to(&UnitQuaternion::from_euler_angles(r, p, y)) < 1e-15);
            let (r2, p2, y2) = euler_angles(&q);
            assert!((r2 - r).abs() < 1e-12 && (p2 - p).abs() < 1e-12 && (y2 - y).abs() < 1e-12);
        }
        let (a, b) = (Vector3::new(0.0, 0.0, 1.0), Vector3::new(0.3, -0.4, 0.8));
        let q = rotation_between(&a, &b).unwrap();
        let reference = UnitQuaternion::rotation_between(&a, &b).unwrap();
        assert!(q.angle_to(&reference) < 1e-15);
        assert!((q * a - b.normalize()).norm() < 1e-15);
        assert!(rotation_between(&a, &-a).is_none());
        assert_eq!(
            rotation_between(&a, &(2.0 * a)),
            Some(UnitQuaternion::identity())
        );
    }
}
