//! The random numbers of the turbulence (docs/model.md §14.3): a counter-based generator built on
//! SplitMix64's output function, so that the standard normal number of (seed, stream, index) is a
//! pure function of its three integers, and Box–Muller with the pure-Rust `libm` (a port of musl):
//! the same bits on every platform and with every compiler, whatever the platform's own libm does.

/// SplitMix64's increment (the golden ratio in 64 bits).
const GOLDEN_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's output function (Steele, Lea & Flood 2014, "mix13" of Stafford): a bijection of
/// `u64` whose outputs for consecutive inputs pass BigCrush.
#[inline]
pub fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The `index`-th 64-bit number of stream `stream` of seed `seed`: SplitMix64 started at a state
/// that mixes the seed and the stream, read at position `index`.
#[inline]
pub fn random_u64(seed: u64, stream: u64, index: u64) -> u64 {
    let start = mix64(seed.wrapping_mul(GOLDEN_GAMMA) ^ mix64(stream.wrapping_add(GOLDEN_GAMMA)));
    mix64(start.wrapping_add(index.wrapping_add(1).wrapping_mul(GOLDEN_GAMMA)))
}

/// A uniform number in (0, 1]: the top 53 bits, shifted by one ulp so that 0 never occurs (the
/// logarithm of Box–Muller needs it).
#[inline]
fn unit_open_closed(bits: u64) -> f64 {
    ((bits >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// The standard normal number of (seed, stream, index): Box–Muller's cosine branch on two uniforms
/// of positions 2·index and 2·index + 1.
#[inline]
pub fn standard_normal(seed: u64, stream: u64, index: u64) -> f64 {
    let u1 = unit_open_closed(random_u64(seed, stream, 2 * index));
    let u2 = unit_open_closed(random_u64(seed, stream, 2 * index + 1));
    libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(2.0 * std::f64::consts::PI * u2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fixed bits: the generator is part of the documented model, so a change of it must show.
    #[test]
    fn generator_bits_are_fixed() {
        // SplitMix64 of seed 0 starts 0xE220A8397B1DCDAF (the reference implementation's first
        // output); the mixer is that function.
        assert_eq!(mix64(GOLDEN_GAMMA), 0xE220_A839_7B1D_CDAF);
        assert_ne!(random_u64(1, 0, 0), random_u64(2, 0, 0));
        assert_ne!(random_u64(1, 0, 0), random_u64(1, 1, 0));
        assert_ne!(random_u64(1, 0, 0), random_u64(1, 0, 1));
    }

    /// Mean 0, variance 1, fourth moment 3 of 200 000 numbers within 5 standard errors.
    #[test]
    fn normal_numbers_have_the_normal_moments() {
        let n = 200_000u64;
        let (mut m1, mut m2, mut m4) = (0.0, 0.0, 0.0);
        for i in 0..n {
            let x = standard_normal(7, 3, i);
            m1 += x;
            m2 += x * x;
            m4 += x * x * x * x;
        }
        let nf = n as f64;
        let (m1, m2, m4) = (m1 / nf, m2 / nf, m4 / nf);
        assert!(m1.abs() < 5.0 / nf.sqrt(), "mean {m1}");
        assert!(
            (m2 - 1.0).abs() < 5.0 * 2f64.sqrt() / nf.sqrt(),
            "variance {m2}"
        );
        assert!(
            (m4 - 3.0).abs() < 5.0 * 96f64.sqrt() / nf.sqrt(),
            "fourth moment {m4}"
        );
        // neighbouring indices are uncorrelated
        let lag: f64 = (0..n)
            .map(|i| standard_normal(7, 3, i) * standard_normal(7, 3, i + 1))
            .sum::<f64>()
            / nf;
        assert!(lag.abs() < 5.0 / nf.sqrt(), "lag-1 correlation {lag}");
    }
}
