//! The one seeded random generator of seatdyn: differential evolution and the Latin
//! hypercube (`seatdyn-design`) and the random phases of a synthetic road
//! (`seatdyn-signal`) all draw from [`Rng`], so "the same seed gives the same result" has
//! one meaning and one implementation.
//!
//! SplitMix64 (Steele, Lea & Flood 2014; Vigna's reference `splitmix64.c`): a 64-bit
//! state advanced by the golden-ratio increment and a two-multiply finaliser. Small, fast
//! and equidistributed enough for sampling; not for cryptography. No `rand` dependency:
//! a stream fixed here cannot change under a dependency update.
//!
//! ```
//! use seatdyn_rng::Rng;
//!
//! let mut a = Rng::new(7);
//! let mut b = Rng::new(7);
//! assert_eq!(a.next_u64(), b.next_u64()); // the same seed, the same stream
//! let u = a.uniform();
//! assert!((0.0..1.0).contains(&u));
//! assert!(a.below(6) < 6);
//! ```

/// The golden-ratio increment of SplitMix64, `⌊2⁶⁴/φ⌋` (odd).
const GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64: small, fast, well-distributed; enough for DE's sampling and random phases.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// The generator for `seed`. The seed is mixed with the increment so that seed 0 does
    /// not start from the all-zero state (the optimiser's default seeds are small).
    pub fn new(seed: u64) -> Self {
        Rng(seed ^ GAMMA)
    }

    /// Next 64 uniformly distributed bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(GAMMA);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)` with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `0..n` (`0` when `n` is 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.uniform() * n as f64) as usize % n.max(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Vigna's `splitmix64.c` started from state 0 gives e220a8397b1dcdaf,
    /// 6e789e6aa1b965f4, 06c45d188009454f (the published reference sequence); our seed is
    /// xored with the increment, so seed `GAMMA` is state 0.
    #[test]
    fn matches_the_reference_sequence() {
        let mut g = Rng::new(GAMMA);
        assert_eq!(g.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(g.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(g.next_u64(), 0x06c4_5d18_8009_454f);
    }

    #[test]
    fn uniform_has_the_mean_and_variance_of_u01() {
        let mut g = Rng::new(1);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| g.uniform()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        // Standard errors: 1/√(12 n) ≈ 6.5e-4 for the mean, about 1.5e-4 for the variance.
        assert!((mean - 0.5).abs() < 3e-3, "{mean}");
        assert!((var - 1.0 / 12.0).abs() < 1e-3, "{var}");
        assert!(xs.iter().all(|x| (0.0..1.0).contains(x)));
    }

    #[test]
    fn below_covers_every_value_and_survives_zero() {
        let mut g = Rng::new(3);
        let mut seen = [false; 5];
        for _ in 0..1000 {
            seen[g.below(5)] = true;
        }
        assert!(seen.iter().all(|s| *s));
        assert_eq!(g.below(0), 0);
    }
}
