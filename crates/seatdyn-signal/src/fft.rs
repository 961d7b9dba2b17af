//! The one FFT of the signal work: an iterative radix-2 transform, for synthesising records
//! from spectra (ISO 8608 roads, seat-test input classes).

use std::f64::consts::PI;

/// Iterative radix-2 FFT of `re + j im` (length a power of two), in place. `inverse`
/// selects `e^{+j2πkn/N}` without the `1/N` factor, i.e. a plain sum of phasors.
pub fn fft_in_place(re: &mut [f64], im: &mut [f64], inverse: bool) {
    let n = re.len();
    debug_assert!(n.is_power_of_two() && im.len() == n);
    if n < 2 {
        return;
    }
    // Bit-reversal permutation.
    let bits = n.trailing_zeros();
    for i in 0..n {
        let j = i.reverse_bits() >> (usize::BITS - bits);
        if j > i {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let sign = if inverse { 1.0 } else { -1.0 };
    let mut len = 2;
    while len <= n {
        let half = len / 2;
        let theta = sign * 2.0 * PI / len as f64;
        for start in (0..n).step_by(len) {
            for j in 0..half {
                // Twiddles computed directly (not by recurrence) to keep rounding O(ε).
                let (s, c) = (theta * j as f64).sin_cos();
                let (a, b) = (start + j, start + j + half);
                let (xr, xi) = (re[b] * c - im[b] * s, re[b] * s + im[b] * c);
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
        }
        len <<= 1;
    }
}
