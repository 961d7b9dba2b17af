//! The modal sweep over a frequency grid: for each block of [`LANES`] frequencies, the
//! modal coefficients of every frequency and input, then the responses as the real product
//! `[Re φ | Im φ] × coef`, both in vector registers, written straight into the complex
//! outputs.
//!
//! Why a kernel of its own instead of a BLAS-like product: the product is small (n DOFs ×
//! 2n modal rows) and the coefficients of one block fit in L1, so fusing their fill with
//! the product saves the round trip through memory, and a register tile of 4 DOFs × real
//! and imaginary part of one input × 8 frequencies keeps 8 independent fused multiply-add
//! chains in flight. The coefficients take one true division per pole pair and frequency
//! (`1/(iω − λ)` and `1/(iω − λ̄)` from the reciprocal of the product of their squared
//! moduli) instead of four. Results agree with direct solves to rounding (tests), not bit
//! for bit with any other ordering (docs/decisions.md, issue 21).

use super::{dot, dot_conj, Modal};
use crate::system::C64;
use std::f64::consts::PI;

/// Frequencies per lane: one AVX-512 register of `f64`.
const LANES: usize = 8;

type Lane = [f64; LANES];

/// DOFs per register tile of the product.
const TILE: usize = 4;

#[inline(always)]
fn each(f: impl Fn(usize) -> f64) -> Lane {
    std::array::from_fn(f)
}

/// `a·b + c`, fused where the instruction set has it (`F`); the unfused form elsewhere
/// (`mul_add` without hardware FMA is a slow library call).
#[inline(always)]
fn madd<const F: bool>(a: f64, b: f64, c: f64) -> f64 {
    if F {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// What every frequency block of one sweep shares.
pub(super) struct ModalSweep<'a> {
    m: &'a Modal,
    n: usize,
    ni: usize,
    /// Modal rows: Re φ of every term, then Im φ of every complex pair.
    rows: usize,
    /// `[Re φ | Im φ]` in register tiles: DOFs `TILE·q .. TILE·(q+1)` of modal row `r` at
    /// `vt[(q · rows + r) · TILE ..]`, so that one tile's pass over the modal rows reads one
    /// contiguous stream; the DOFs padded with zeros to a multiple of [`TILE`].
    vt: Vec<f64>,
    /// Per (term, input): `g·u, h·u` and their partners' `ḡ·u, h̄·u`.
    pre: Vec<[C64; 4]>,
}

impl<'a> ModalSweep<'a> {
    pub(super) fn new(m: &'a Modal, n: usize, inputs: &[super::Input]) -> Self {
        let pairs: Vec<usize> = (0..m.terms.len()).filter(|&t| !m.terms[t].real).collect();
        let rows = m.terms.len() + pairs.len();
        let tiles = n.div_ceil(TILE);
        let mut vt = vec![0.0; rows * tiles * TILE];
        let row_values =
            (m.terms.iter().map(|t| &t.vr)).chain(pairs.iter().map(|&t| &m.terms[t].vi));
        for (r, values) in row_values.enumerate() {
            for (i, x) in values.iter().enumerate() {
                vt[((i / TILE) * rows + r) * TILE + i % TILE] = *x;
            }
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
            vt,
            pre,
        }
    }

    /// Responses on the grid into `outs`, one `n × nf` column-major block per input (every
    /// entry overwritten), in the widest instruction set this processor has.
    pub(super) fn run_into(&self, freqs_hz: &[f64], outs: &mut [&mut [C64]]) {
        debug_assert!(outs.len() == self.ni);
        debug_assert!(outs.iter().all(|o| o.len() == self.n * freqs_hz.len()));
        #[cfg(target_arch = "x86_64")]
        {
            let fma = std::is_x86_feature_detected!("fma");
            if fma && std::is_x86_feature_detected!("avx512f") {
                // SAFETY: the processor supports AVX-512F and FMA (checked just above).
                unsafe { self.run_avx512(freqs_hz, outs) };
                return;
            }
            if fma && std::is_x86_feature_detected!("avx2") {
                // SAFETY: the processor supports AVX2 and FMA (checked just above).
                unsafe { self.run_avx2(freqs_hz, outs) };
                return;
            }
        }
        self.blocks::<false, false>(freqs_hz, outs);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma,avx512f")]
    fn run_avx512(&self, freqs_hz: &[f64], outs: &mut [&mut [C64]]) {
        self.blocks::<true, true>(freqs_hz, outs)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn run_avx2(&self, freqs_hz: &[f64], outs: &mut [&mut [C64]]) {
        self.blocks::<true, false>(freqs_hz, outs)
    }

    /// Every block of [`LANES`] frequencies: coefficients into `coef`, then the product
    /// (`W`: AVX-512 is available for the transposing stores).
    #[inline(always)]
    fn blocks<const F: bool, const W: bool>(&self, freqs_hz: &[f64], outs: &mut [&mut [C64]]) {
        let nf = freqs_hz.len();
        // coef[(r · 2 ni + c) · LANES + l]: column c = 2b (real part) or 2b + 1 (imaginary
        // part) of input b, modal row r, lane l.
        let mut coef = vec![[0.0; LANES]; self.rows * 2 * self.ni];
        for j0 in (0..nf).step_by(LANES) {
            let valid = LANES.min(nf - j0);
            let w = each(|l| 2.0 * PI * freqs_hz[j0 + l.min(valid - 1)]);
            self.fill::<F>(&w, &mut coef);
            // Inputs two at a time (the second shares every DOF value's load), an odd
            // one alone.
            let mut b = 0;
            while b + 2 <= self.ni {
                self.product::<F, W, 2>(&coef, b, outs, j0, valid);
                b += 2;
            }
            if b < self.ni {
                self.product::<F, W, 1>(&coef, b, outs, j0, valid);
            }
        }
    }

    /// The block's coefficients: per real pole `(g + iω h) / (iω − λ)`, per conjugate pair
    /// `c1 + c2` (row of Re φ) and `i (c1 − c2)` (row of Im φ), with
    /// `c1 = (g·u + iω h·u) / (iω − λ)` and `c2` its partner's.
    #[inline(always)]
    fn fill<const F: bool>(&self, w: &Lane, coef: &mut [Lane]) {
        let (ni, nt) = (self.ni, self.m.terms.len());
        let put = |coef: &mut [Lane], row: usize, c: usize, x: Lane| coef[row * 2 * ni + c] = x;
        let mut pr = nt;
        for (t, term) in self.m.terms.iter().enumerate() {
            let (lr, li) = (term.lam.re, term.lam.im);
            // iω − λ = a + i b1, iω − λ̄ = a + i b2.
            let a = -lr;
            let b1 = each(|l| w[l] - li);
            let b2 = each(|l| w[l] + li);
            let n1 = each(|l| madd::<F>(b1[l], b1[l], a * a));
            let (i1, i2) = if term.real {
                (each(|l| 1.0 / n1[l]), [0.0; LANES])
            } else {
                let n2 = each(|l| madd::<F>(b2[l], b2[l], a * a));
                let r = each(|l| 1.0 / (n1[l] * n2[l]));
                (each(|l| n2[l] * r[l]), each(|l| n1[l] * r[l]))
            };
            // 1/(a + ib) = (a − ib)/|.|²
            let (d1r, d1i) = (each(|l| a * i1[l]), each(|l| -b1[l] * i1[l]));
            let (d2r, d2i) = (each(|l| a * i2[l]), each(|l| -b2[l] * i2[l]));
            for b in 0..ni {
                let [gu, hu, gc, hc] = self.pre[t * ni + b];
                // x1 = g·u + iω h·u
                let x1r = each(|l| madd::<F>(-w[l], hu.im, gu.re));
                let x1i = each(|l| madd::<F>(w[l], hu.re, gu.im));
                let c1r = each(|l| madd::<F>(x1r[l], d1r[l], -x1i[l] * d1i[l]));
                let c1i = each(|l| madd::<F>(x1r[l], d1i[l], x1i[l] * d1r[l]));
                if term.real {
                    put(coef, t, 2 * b, c1r);
                    put(coef, t, 2 * b + 1, c1i);
                    continue;
                }
                let x2r = each(|l| madd::<F>(-w[l], hc.im, gc.re));
                let x2i = each(|l| madd::<F>(w[l], hc.re, gc.im));
                let c2r = each(|l| madd::<F>(x2r[l], d2r[l], -x2i[l] * d2i[l]));
                let c2i = each(|l| madd::<F>(x2r[l], d2i[l], x2i[l] * d2r[l]));
                put(coef, t, 2 * b, each(|l| c1r[l] + c2r[l]));
                put(coef, t, 2 * b + 1, each(|l| c1i[l] + c2i[l]));
                put(coef, pr, 2 * b, each(|l| c2i[l] - c1i[l]));
                put(coef, pr, 2 * b + 1, each(|l| c1r[l] - c2r[l]));
            }
            if !term.real {
                pr += 1;
            }
        }
    }

    /// `out` (the block's `n × valid` responses to inputs `b0 .. b0 + NB`, column-major)
    /// from the coefficients, [`TILE`] DOFs at a time, real and imaginary part of each
    /// input together: `TILE × 2·NB` accumulators, each DOF value loaded once for all of
    /// them.
    #[inline(always)]
    fn product<const F: bool, const W: bool, const NB: usize>(
        &self,
        coef: &[Lane],
        b0: usize,
        outs: &mut [&mut [C64]],
        j0: usize,
        valid: usize,
    ) {
        let (n, ni, rows) = (self.n, self.ni, self.rows);
        if rows == 0 {
            return;
        }
        for (q, vt) in self.vt.chunks_exact(rows * TILE).enumerate() {
            let mut acc = [[[[0.0; LANES]; 2]; NB]; TILE];
            for (v, c) in vt.chunks_exact(TILE).zip(coef.chunks_exact(2 * ni)) {
                let c = &c[2 * b0..2 * (b0 + NB)];
                for d in 0..TILE {
                    for k in 0..NB {
                        for p in 0..2 {
                            let (x, a) = (&c[2 * k + p], &mut acc[d][k][p]);
                            *a = each(|l| madd::<F>(v[d], x[l], a[l]));
                        }
                    }
                }
            }
            let i0 = q * TILE;
            for (k, acc_k) in (0..NB).map(|k| (k, acc.map(|a| a[k]))) {
                let out = &mut outs[b0 + k][n * j0..n * (j0 + valid)];
                #[cfg(target_arch = "x86_64")]
                if W && i0 + TILE <= n {
                    // SAFETY: W is set only on the path that checked AVX-512F; the tile's
                    // DOFs i0..i0 + TILE of every valid lane lie inside `out`.
                    unsafe { store_tile_avx512(&acc_k, out, n, i0, valid) };
                    continue;
                }
                for (d, [re, im]) in acc_k.iter().enumerate().take(n - i0) {
                    for l in 0..valid {
                        out[l * n + i0 + d] = C64::new(re[l], im[l]);
                    }
                }
            }
        }
    }
}

/// Stores one register tile (`acc[d] = [Re, Im]` of DOF `i0 + d` over the block's lanes)
/// into the column-major complex block `out`: an 8 × 8 transpose of the rows
/// `Re₀, Im₀, …, Re₃, Im₃` in registers, whose column `l` is DOFs `i0 .. i0 + 4` of lane
/// `l`, complex interleaved, stored whole (instead of 64 scalar extracts and stores).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn store_tile_avx512(
    acc: &[[Lane; 2]; TILE],
    out: &mut [C64],
    n: usize,
    i0: usize,
    valid: usize,
) {
    use std::arch::x86_64::*;
    const _: () = assert!(TILE == 4 && LANES == 8);
    assert!(i0 + TILE <= n && out.len() >= n * valid && valid <= LANES);
    let r = |d: usize, p: usize| _mm512_loadu_pd(acc[d][p].as_ptr());
    let (r0, r1, r2, r3) = (r(0, 0), r(0, 1), r(1, 0), r(1, 1));
    let (r4, r5, r6, r7) = (r(2, 0), r(2, 1), r(3, 0), r(3, 1));
    let (t0, t1) = (_mm512_unpacklo_pd(r0, r1), _mm512_unpackhi_pd(r0, r1));
    let (t2, t3) = (_mm512_unpacklo_pd(r2, r3), _mm512_unpackhi_pd(r2, r3));
    let (t4, t5) = (_mm512_unpacklo_pd(r4, r5), _mm512_unpackhi_pd(r4, r5));
    let (t6, t7) = (_mm512_unpacklo_pd(r6, r7), _mm512_unpackhi_pd(r6, r7));
    // 128-bit lanes 0, 2 of a then of b (0x88); 1, 3 of each (0xDD).
    let (u0, u1) = (
        _mm512_shuffle_f64x2::<0x88>(t0, t2),
        _mm512_shuffle_f64x2::<0xDD>(t0, t2),
    );
    let (u2, u3) = (
        _mm512_shuffle_f64x2::<0x88>(t4, t6),
        _mm512_shuffle_f64x2::<0xDD>(t4, t6),
    );
    let (u4, u5) = (
        _mm512_shuffle_f64x2::<0x88>(t1, t3),
        _mm512_shuffle_f64x2::<0xDD>(t1, t3),
    );
    let (u6, u7) = (
        _mm512_shuffle_f64x2::<0x88>(t5, t7),
        _mm512_shuffle_f64x2::<0xDD>(t5, t7),
    );
    let cols = [
        _mm512_shuffle_f64x2::<0x88>(u0, u2),
        _mm512_shuffle_f64x2::<0x88>(u4, u6),
        _mm512_shuffle_f64x2::<0x88>(u1, u3),
        _mm512_shuffle_f64x2::<0x88>(u5, u7),
        _mm512_shuffle_f64x2::<0xDD>(u0, u2),
        _mm512_shuffle_f64x2::<0xDD>(u4, u6),
        _mm512_shuffle_f64x2::<0xDD>(u1, u3),
        _mm512_shuffle_f64x2::<0xDD>(u5, u7),
    ];
    for (l, c) in cols.iter().enumerate().take(valid) {
        // Four complex values = eight f64 (C64 is `repr(C)` {re, im}), inside `out` by the
        // assertion above.
        let dst = out[l * n + i0..l * n + i0 + TILE]
            .as_mut_ptr()
            .cast::<f64>();
        _mm512_storeu_pd(dst, *c);
    }
}

#[cfg(test)]
mod tests {
    use crate::frf::{grid, FrfSolver, Input};
    use crate::system::LinearSystem;

    /// The modal sweep agrees with the direct solve `(K − ω²M + iωC) q = (f_k + iω f_c) u`
    /// (an independent computation: one dense complex LU per frequency, no modes) to
    /// 2e-10 of the response's norm at every frequency (5e-10 for the other models, see
    /// below), on models of several sizes, grids whose length is not a multiple of the lane
    /// count (including a single frequency), one to three inputs and a complex two-input
    /// excitation.
    #[test]
    fn modal_sweep_agrees_with_direct_solves() {
        let grids = [
            grid(0.02, 20.0, 0.02),
            grid(0.5, 30.0, 0.05),
            (0..9).map(|i| 0.3 + 2.1 * f64::from(i)).collect::<Vec<_>>(),
            vec![3.3],
        ];
        let inputs = [Input::x0(), Input::z0(), Input::both(0.3, 1.2, 0.4)];
        use seatdyn_models as models;
        let shipped = [
            models::case3_21::description(),
            models::case2_0::description(),
            models::allen2_suspension::description(),
            models::wei_griffin2_cushions::description(),
        ];
        let mut worst = 0.0f64;
        for (name, d) in shipped.into_iter().enumerate() {
            let sys = LinearSystem::new(&d, &d.defaults());
            let modal = FrfSolver::new(&sys);
            assert!(modal.is_modal(), "{name}");
            let direct = FrfSolver::direct(&sys);
            for g in &grids {
                for k in 1..=inputs.len() {
                    let got = modal.sweep_many(g, &inputs[..k]);
                    let want = direct.sweep_many(g, &inputs[..k]);
                    for (a, b) in got.iter().zip(&want) {
                        assert_eq!(a.shape(), (sys.n, g.len()));
                        for j in 0..g.len() {
                            let err = (a.column(j) - b.column(j)).norm() / b.column(j).norm();
                            worst = worst.max(err);
                            // What the modes carry, not the sweep (the one-frequency
                            // kernel has the same error): case3-21, the benchmark's
                            // model, 1.0e-10 at most; allen2-suspension 2.0e-10.
                            let tol = if name == 0 { 2e-10 } else { 5e-10 };
                            assert!(err <= tol, "{name}, {} Hz: {err:e}", g[j]);
                        }
                    }
                }
            }
        }
        assert!(worst > 0.0, "the comparison compared something");
    }
}
