//! The modal sweep over a frequency grid: modal coefficients of every frequency and input,
//! then the responses as real matrix products `[Re φ | Im φ] × coef`.
//!
//! Why the fast layout keeps every bit of the reference (the report's figure CSVs are
//! printed at full precision): the coefficients are the same IEEE operations per
//! frequency, only evaluated [`LANES`] frequencies at a time; and matrixmultiply computes
//! each product entry as one fused multiply-add chain over the inner dimension in order
//! (the inner dimension, the number of modal rows, is below its `kc` block), whatever the
//! strides of B and C and however many columns one call gets, because it packs B and C
//! tiles before its kernel runs. So coefficients can be stored frequency-contiguous, the
//! products can write straight into the complex outputs (real part and imaginary part as
//! two strided products), and halves of the grid could run on two threads (tested; off in
//! `FrfSolver::sweep_many`, where it lost beside other work).

use super::{dot, dot_conj, Modal};
use crate::system::C64;
use nalgebra::{DMatrix, DMatrixView, DMatrixViewMut};
use std::f64::consts::PI;

/// Frequencies per lane: one AVX-512 register of `f64`.
const LANES: usize = 8;

type Lane = [f64; LANES];

#[inline(always)]
fn each(f: impl Fn(usize) -> f64) -> Lane {
    std::array::from_fn(f)
}

/// From this many frequencies on, the two halves of the grid run on two threads (below,
/// a thread costs more than it saves).
const THREAD_FREQS: usize = 600;

/// Frequencies per cache block of [`ModalSweep::run`].
const BLOCK_FREQS: usize = 64;

/// nalgebra hands a product to matrixmultiply only when every dimension exceeds this
/// (else column by column); the fast layout is used only where both layouts multiply
/// through matrixmultiply, so that they agree bit for bit.
const GEMM_MIN_DIM: usize = 5;

/// What every frequency block of one sweep shares.
pub(super) struct ModalSweep<'a> {
    m: &'a Modal,
    n: usize,
    ni: usize,
    /// Modal rows: Re φ of every term, then Im φ of every complex pair.
    rows: usize,
    /// `[Re φ | Im φ]`, n × rows.
    v: DMatrix<f64>,
    /// Per (term, input): `g·u, h·u` and their partners' `ḡ·u, h̄·u`.
    pre: Vec<[C64; 4]>,
}

impl<'a> ModalSweep<'a> {
    pub(super) fn new(m: &'a Modal, n: usize, inputs: &[super::Input]) -> Self {
        let pairs: Vec<usize> = (0..m.terms.len()).filter(|&t| !m.terms[t].real).collect();
        let rows = m.terms.len() + pairs.len();
        let mut v = DMatrix::<f64>::zeros(n, rows);
        for (t, term) in m.terms.iter().enumerate() {
            v.column_mut(t).copy_from_slice(&term.vr);
        }
        for (r, &t) in pairs.iter().enumerate() {
            v.column_mut(m.terms.len() + r)
                .copy_from_slice(&m.terms[t].vi);
        }
        let pre = m
            .terms
            .iter()
            .flat_map(|term| {
                inputs.iter().map(move |u| {
                    [
                        dot(&term.g, &u.u),
                        dot(&term.h, &u.u),
                        dot_conj(&term.g, &u.u),
                        dot_conj(&term.h, &u.u),
                    ]
                })
            })
            .collect();
        ModalSweep {
            m,
            n,
            ni: inputs.len(),
            rows,
            v,
            pre,
        }
    }

    /// Whether the fast layout reproduces the reference here (see [`GEMM_MIN_DIM`]).
    pub(super) fn fast_layout_applies(&self, nf: usize) -> bool {
        self.n > GEMM_MIN_DIM && self.rows > GEMM_MIN_DIM && nf > GEMM_MIN_DIM
    }

    /// Responses on the grid, one `n × nf` matrix per input; the grid's halves on two
    /// threads when it is long and the machine has two cores.
    pub(super) fn run(&self, freqs_hz: &[f64], threads: bool) -> Vec<DMatrix<C64>> {
        let (n, nf) = (self.n, freqs_hz.len());
        let mut outs = vec![DMatrix::<C64>::zeros(n, nf); self.ni];
        let two = threads
            && nf >= THREAD_FREQS
            && std::thread::available_parallelism().is_ok_and(|p| p.get() >= 2);
        if !two {
            let mut slices: Vec<&mut [C64]> = outs.iter_mut().map(|o| o.as_mut_slice()).collect();
            self.block(freqs_hz, &mut slices);
            return outs;
        }
        let mid = nf / 2;
        let (mut first, mut second): (Vec<&mut [C64]>, Vec<&mut [C64]>) = outs
            .iter_mut()
            .map(|o| o.as_mut_slice().split_at_mut(n * mid))
            .unzip();
        std::thread::scope(|s| {
            s.spawn(|| self.block(&freqs_hz[mid..], &mut second));
            self.block(&freqs_hz[..mid], &mut first);
        });
        outs
    }

    /// One contiguous range of frequencies: `outs[b]` holds its `n × len` responses to
    /// input `b` (column-major). Worked through in blocks of about [`BLOCK_FREQS`] so that
    /// the coefficients stay in cache between their fill and their product.
    fn block(&self, freqs_hz: &[f64], outs: &mut [&mut [C64]]) {
        let (n, nf, rows) = (self.n, freqs_hz.len(), self.rows);
        // Equal blocks, each longer than GEMM_MIN_DIM whenever the range is.
        let count = (nf / BLOCK_FREQS).max(1);
        let mut coef = vec![0.0f64; 2 * self.ni * rows * nf.div_ceil(count)];
        for k in 0..count {
            let (j0, j1) = (k * nf / count, (k + 1) * nf / count);
            let len = j1 - j0;
            // Per input, the real and the imaginary coefficients, rows × len,
            // frequency-contiguous.
            let coef = &mut coef[..2 * self.ni * rows * len];
            self.fill(&freqs_hz[j0..j1], coef);
            for (b, out) in outs.iter_mut().enumerate() {
                let out = &mut out[n * j0..n * j1];
                // SAFETY: `Complex<f64>` is `#[repr(C)]` `{ re, im }`, so a slice of them
                // is a slice of twice as many `f64` with the same alignment; `out` is
                // borrowed mutably for the lifetime of `flat` only.
                let flat: &mut [f64] = unsafe {
                    std::slice::from_raw_parts_mut(out.as_mut_ptr().cast(), 2 * out.len())
                };
                for part in 0..2 {
                    let at = (2 * b + part) * rows * len;
                    let bmat = DMatrixView::from_slice_with_strides(
                        &coef[at..at + rows * len],
                        rows,
                        len,
                        len,
                        1,
                    );
                    let mut cmat = DMatrixViewMut::from_slice_with_strides_mut(
                        &mut flat[part..],
                        n,
                        len,
                        2,
                        2 * n,
                    );
                    cmat.gemm(1.0, &self.v, &bmat, 0.0);
                }
            }
        }
    }

    /// Modal coefficients, in the widest instruction set this processor has (every copy
    /// performs the same operations, so all give the same bits).
    fn fill(&self, freqs_hz: &[f64], coef: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        {
            if std::is_x86_feature_detected!("avx512f") {
                // SAFETY: the processor supports AVX-512F (checked just above).
                return unsafe { self.fill_avx512(freqs_hz, coef) };
            }
            if std::is_x86_feature_detected!("avx2") {
                // SAFETY: the processor supports AVX2 (checked just above).
                return unsafe { self.fill_avx2(freqs_hz, coef) };
            }
        }
        self.fill_lanes(freqs_hz, coef)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,avx512f")]
    fn fill_avx512(&self, freqs_hz: &[f64], coef: &mut [f64]) {
        self.fill_lanes(freqs_hz, coef)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn fill_avx2(&self, freqs_hz: &[f64], coef: &mut [f64]) {
        self.fill_lanes(freqs_hz, coef)
    }

    /// `coef[((2b + part) · rows + row) · nf + j]`: for frequency `j` and input `b`, the
    /// reference's `(g + iω h) / (iω − λ)` per real pole, and `c1 + c2`, `i (c1 − c2)` per
    /// conjugate pair, operation for operation.
    #[inline(always)]
    fn fill_lanes(&self, freqs_hz: &[f64], coef: &mut [f64]) {
        let (nf, rows, ni) = (freqs_hz.len(), self.rows, self.ni);
        // 1 / (re + i im) in real arithmetic, as the reference spells it.
        let recip = |re: Lane, im: Lane| -> (Lane, Lane) {
            let d = each(|l| re[l] * re[l] + im[l] * im[l]);
            (each(|l| re[l] / d[l]), each(|l| -im[l] / d[l]))
        };
        let mul = |(ar, ai): (Lane, Lane), (br, bi): (Lane, Lane)| -> (Lane, Lane) {
            (
                each(|l| ar[l] * br[l] - ai[l] * bi[l]),
                each(|l| ar[l] * bi[l] + ai[l] * br[l]),
            )
        };
        let mut put = |b: usize, part: usize, row: usize, j0: usize, x: &Lane| {
            let at = ((2 * b + part) * rows + row) * nf + j0;
            let len = LANES.min(nf - j0);
            coef[at..at + len].copy_from_slice(&x[..len]);
        };
        for j0 in (0..nf).step_by(LANES) {
            let w = each(|l| 2.0 * PI * freqs_hz[(j0 + l).min(nf - 1)]);
            let mut pr = self.m.terms.len();
            for (t, term) in self.m.terms.iter().enumerate() {
                let lam = term.lam;
                let d1 = recip([-lam.re; LANES], each(|l| w[l] - lam.im));
                let d2 = recip([-lam.re; LANES], each(|l| w[l] + lam.im));
                for b in 0..ni {
                    let [gu, hu, gc, hc] = self.pre[t * ni + b];
                    let x1 = (
                        each(|l| gu.re - w[l] * hu.im),
                        each(|l| gu.im + w[l] * hu.re),
                    );
                    let c1 = mul(x1, d1);
                    if term.real {
                        put(b, 0, t, j0, &c1.0);
                        put(b, 1, t, j0, &c1.1);
                    } else {
                        let x2 = (
                            each(|l| gc.re - w[l] * hc.im),
                            each(|l| gc.im + w[l] * hc.re),
                        );
                        let c2 = mul(x2, d2);
                        put(b, 0, t, j0, &each(|l| c1.0[l] + c2.0[l]));
                        put(b, 1, t, j0, &each(|l| c1.1[l] + c2.1[l]));
                        put(b, 0, pr, j0, &each(|l| c2.1[l] - c1.1[l]));
                        put(b, 1, pr, j0, &each(|l| c1.0[l] - c2.0[l]));
                    }
                }
                if !term.real {
                    pr += 1;
                }
            }
        }
    }

    /// The reference layout, for grids too small for [`run`](Self::run)'s: coefficients
    /// column by column, one product `[Re φ | Im φ] × coef`, then the complex outputs
    /// assembled from its real and imaginary columns.
    pub(super) fn general(&self, freqs_hz: &[f64]) -> Vec<DMatrix<C64>> {
        let (n, ni, nf, rows) = (self.n, self.ni, freqs_hz.len(), self.rows);
        let cols = 2 * ni * nf;
        // Column-major coefficient storage, filled in one pass per frequency.
        let mut coef = vec![0.0f64; rows * cols];
        let recip = |re: f64, im: f64| {
            let d = re * re + im * im;
            C64::new(re / d, -im / d)
        };
        for (j, f) in freqs_hz.iter().enumerate() {
            let w = 2.0 * PI * f;
            let mut pr = self.m.terms.len();
            for (t, term) in self.m.terms.iter().enumerate() {
                // 1 / (iω − λ) and 1 / (iω − λ̄) in real arithmetic.
                let d1 = recip(-term.lam.re, w - term.lam.im);
                let d2 = recip(-term.lam.re, w + term.lam.im);
                for b in 0..ni {
                    let [gu, hu, gc, hc] = self.pre[t * ni + b];
                    let col = 2 * (j * ni + b);
                    let (c_re, c_im) = (col * rows, (col + 1) * rows);
                    // (g + iω h) / (iω − λ)
                    let c1 = C64::new(gu.re - w * hu.im, gu.im + w * hu.re) * d1;
                    if term.real {
                        coef[c_re + t] = c1.re;
                        coef[c_im + t] = c1.im;
                    } else {
                        let c2 = C64::new(gc.re - w * hc.im, gc.im + w * hc.re) * d2;
                        coef[c_re + t] = c1.re + c2.re;
                        coef[c_im + t] = c1.im + c2.im;
                        // i (c1 − c2)
                        coef[c_re + pr] = c2.im - c1.im;
                        coef[c_im + pr] = c1.re - c2.re;
                    }
                }
                if !term.real {
                    pr += 1;
                }
            }
        }
        let coef = DMatrix::from_vec(rows, cols, coef);
        let out = &self.v * coef;
        (0..ni)
            .map(|b| {
                DMatrix::from_fn(n, nf, |i, j| {
                    let col = 2 * (j * ni + b);
                    C64::new(out[(i, col)], out[(i, col + 1)])
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frf::{grid, FrfSolver, Input};
    use crate::system::LinearSystem;

    fn same_bits(a: &[DMatrix<C64>], b: &[DMatrix<C64>]) -> bool {
        a.len() == b.len()
            && a.iter().zip(b).all(|(x, y)| {
                x.shape() == y.shape()
                    && x.iter().zip(y.iter()).all(|(p, q)| {
                        p.re.to_bits() == q.re.to_bits() && p.im.to_bits() == q.im.to_bits()
                    })
            })
    }

    /// The fast layout (lanes, frequency-contiguous coefficients, strided products into
    /// the outputs, one or two threads) gives the reference layout's bits, on models of
    /// several sizes, grids whose length is not a multiple of the lane count, the thesis's
    /// 1000-point grid (threaded) and a complex two-input excitation.
    #[test]
    fn fast_sweep_is_bit_identical_to_the_reference_layout() {
        let grids = [
            grid(0.02, 20.0, 0.02),
            grid(0.5, 30.0, 0.05),
            (0..9).map(|i| 0.3 + 2.1 * f64::from(i)).collect::<Vec<_>>(),
            vec![0.7, 1.1, 2.9, 4.0, 5.5, 8.0, 13.0],
        ];
        let inputs = [Input::x0(), Input::z0(), Input::both(0.3, 1.2, 0.4)];
        let mut compared = 0;
        use seatdyn_models as models;
        let shipped = [
            models::case3_21::description(),
            models::case2_0::description(),
            models::allen2_suspension::description(),
            models::wei_griffin2_cushions::description(),
        ];
        for (name, d) in shipped.into_iter().enumerate() {
            let sys = LinearSystem::new(&d, &d.defaults());
            let solver = FrfSolver::new(&sys);
            let m = solver.modal.as_ref().expect("modal path");
            for g in &grids {
                for k in 1..=inputs.len() {
                    let s = ModalSweep::new(m, sys.n, &inputs[..k]);
                    if !s.fast_layout_applies(g.len()) {
                        continue;
                    }
                    let reference = s.general(g);
                    assert!(
                        same_bits(&s.run(g, false), &reference),
                        "{name} {}",
                        g.len()
                    );
                    assert!(same_bits(&s.run(g, true), &reference), "{name} {}", g.len());
                    compared += 1;
                }
            }
        }
        assert!(compared >= 20, "{compared}");
    }
}
