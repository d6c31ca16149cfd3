//! How every message of the tethered-UAV FMUs prints a number, so that a user can paste it back.
//!
//! * [`number`]: the shortest text that parses back to the same `f64`, in plain notation for
//!   1e-4 ≤ |x| < 1e6 and in short scientific notation otherwise, past 1e6 and below 1e-4
//!   (`1e308`, not 309 digits; `2.5e-6`, not `0.0000025`; docs/model.md Appendix A.18).
//! * [`approx`]: a computed quantity to 4 significant digits, in the same notation.
//! * [`upper_limit`] / [`lower_limit`]: a bound rounded to [`LIMIT_DIGITS`] significant digits
//!   *toward the allowed side*, so that the printed largest (smallest) allowed value is itself
//!   accepted by the check it came from (`x <= limit`, `x >= limit`).

#![deny(missing_docs)]

/// Significant digits of a printed limit: enough to be close to the real bound, few enough to read.
pub const LIMIT_DIGITS: usize = 4;

/// The shortest text that parses back to `x` (see the crate documentation for the notation).
pub fn number(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-4..1e6).contains(&magnitude) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A computed quantity (a tension, a height, a rate) for reading: rounded to the nearest value of
/// [`LIMIT_DIGITS`] significant digits and printed as [`number`] prints it.
pub fn approx(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return number(x);
    }
    number(
        format!("{:.*e}", LIMIT_DIGITS - 1, x)
            .parse()
            .expect("a decimal number parses"),
    )
}

/// `x` rounded down to [`LIMIT_DIGITS`] significant digits, as text: a largest allowed value that
/// is itself allowed (its value is ≤ `x`).
pub fn upper_limit(x: f64) -> String {
    number(round_to_limit(x, Direction::Down))
}

/// `x` rounded up to [`LIMIT_DIGITS`] significant digits, as text: a smallest allowed value that is
/// itself allowed (its value is ≥ `x`).
pub fn lower_limit(x: f64) -> String {
    number(round_to_limit(x, Direction::Up))
}

#[derive(Clone, Copy, PartialEq)]
enum Direction {
    Down,
    Up,
}

/// `x` rounded to [`LIMIT_DIGITS`] significant digits in `direction`; the result, parsed from its
/// decimal text, is on the requested side of `x` (decimal rounding of the text alone can land on
/// the wrong side of a bound by one unit in the last digit, which is what this corrects).
fn round_to_limit(x: f64, direction: Direction) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let text = format!("{:.*e}", LIMIT_DIGITS - 1, x);
    let (mantissa, exponent) = text.split_once('e').expect("{:e} always has an exponent");
    let exponent: i32 = exponent.parse().expect("an integer exponent");
    let digits: i64 = mantissa.replace('.', "").parse().expect("decimal digits");
    let scale = exponent - (LIMIT_DIGITS as i32 - 1);
    let value = |d: i64| -> f64 {
        format!("{d}e{scale}")
            .parse()
            .expect("a decimal number parses")
    };
    let mut d = digits;
    match direction {
        Direction::Down => {
            while value(d) > x {
                d -= 1;
            }
        }
        Direction::Up => {
            while value(d) < x {
                d += 1;
            }
        }
    }
    value(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_in_the_middle_scientific_outside() {
        assert_eq!(number(0.0025), "0.0025");
        assert_eq!(number(2.5e-4), "0.00025");
        assert_eq!(number(1e-4), "0.0001");
        assert_eq!(number(9.9e-5), "9.9e-5");
        assert_eq!(number(999999.5), "999999.5");
        assert_eq!(number(200.0), "200");
        assert_eq!(number(-3.0), "-3");
        assert_eq!(number(1e308), "1e308");
        assert_eq!(number(1e5), "100000");
        assert_eq!(number(1e6), "1e6");
        assert_eq!(number(2.188e-6), "2.188e-6");
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(number(0.0), "0");
        assert_eq!(approx(2144.5689412600777), "2145");
        assert_eq!(approx(1.2799999999999998e6), "1.28e6");
        assert_eq!(approx(-2.5664234219761404e-5), "-2.566e-5");
    }

    #[test]
    fn number_round_trips() {
        for x in [
            1e308,
            5e-324,
            0.1 + 0.2,
            1.0 / 3.0,
            -2.45e6,
            123456.789,
            6.134e-5,
        ] {
            assert_eq!(number(x).parse::<f64>().unwrap(), x, "{x}");
        }
    }

    #[test]
    fn limits_are_on_the_allowed_side() {
        // The solver-step limits were printed rounded up (3.500e-3 for a bound just below).
        for bound in [
            0.0035 - 1e-12,
            0.0035,
            2.1875e-6,
            5.46875e-5,
            2.4289e-3,
            1.0 / 3.0,
            9.99951,
            -0.00123456,
            1e308,
        ] {
            let up: f64 = upper_limit(bound).parse().unwrap();
            assert!(
                up <= bound && up > bound - bound.abs() * 1e-3,
                "{bound}: {up}"
            );
            let low: f64 = lower_limit(bound).parse().unwrap();
            assert!(
                low >= bound && low < bound + bound.abs() * 1e-3,
                "{bound}: {low}"
            );
        }
        assert_eq!(upper_limit(0.0035 - 1e-12), "0.003499");
        assert_eq!(upper_limit(0.0035), "0.0035");
        assert_eq!(lower_limit(548.2), "548.2");
        assert_eq!(upper_limit(2.1875e-6), "2.187e-6");
    }
}
