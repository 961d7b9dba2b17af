//! A random excitation (a road, a measured floor spectrum) in the optimiser's loop.
//!
//! The mean power of a one-sided displacement PSD `S(f)` is `Σ_e c ∫ ω² |Δ|² S |W|² df`.
//! On a quadrature grid with weights `w_k` that is the tone sum of the evaluator with
//! amplitudes `A_k² = 2 S(f_k) w_k` (a tone of amplitude A absorbs `½ c ω² |Δ|² A²`), so
//! the same kernels serve: only the amplitudes and the travel statistic change. Travel of
//! a random input is not the largest tone (that depends on how fine the grid is) but a
//! statistical peak, `3σ` with `σ² = Σ_k ½ |Δ_k|² A_k²` — the level a Gaussian response
//! exceeds 0.27 % of the time.

use super::PowerEvaluator;

/// How an evaluation summarises each varying element's travel over the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TravelStatistic {
    /// The largest displacement amplitude of any tone (deterministic tones).
    Peak,
    /// Three standard deviations of the relative displacement (a random input).
    ThreeSigma,
}

impl TravelStatistic {
    /// Fold one tone's amplitude `x = |Δ_k| A_k` into the running statistic.
    pub(super) fn add(self, slot: &mut f64, x: f64) {
        match self {
            TravelStatistic::Peak => *slot = slot.max(x),
            TravelStatistic::ThreeSigma => *slot += 0.5 * x * x,
        }
    }

    /// The statistic from the running values.
    pub(super) fn finish(self, slots: &mut [f64]) {
        if self == TravelStatistic::ThreeSigma {
            for s in slots {
                *s = 3.0 * s.sqrt();
            }
        }
    }
}

impl PowerEvaluator {
    /// Excite with a random input instead of tones: `amplitudes[k]` is the displacement
    /// amplitude standing for grid frequency k's share of the spectrum (`A² = 2 S Δf`, see
    /// [`crate::spectral_power::equivalent_tones`]), and travel becomes 3σ.
    ///
    /// # Panics
    /// If `amplitudes` does not have one value per grid frequency (a programming error).
    pub fn set_random_excitation(&mut self, amplitudes: &[f64]) {
        assert_eq!(
            amplitudes.len(),
            self.freqs.len(),
            "one amplitude per frequency"
        );
        for (fd, a) in self.freqs.iter_mut().zip(amplitudes) {
            fd.amp = *a;
        }
        // The lane kernel keeps its own copy of the grid, amplitudes included.
        self.blocks = super::lanes::blocks(&self.freqs);
        self.travel_stat = TravelStatistic::ThreeSigma;
    }

    /// How this evaluator summarises travel.
    pub fn travel_statistic(&self) -> TravelStatistic {
        self.travel_stat
    }
}
