//! The evaluator's small-system kernel over frequencies in lanes: [`LANES`] frequencies at a
//! time, struct-of-arrays (the real parts of one matrix entry at every lane side by side,
//! then the imaginary parts), so that each arithmetic step is one vector instruction.
//!
//! Each lane performs the IEEE operations of the general path (`solve_dynamic`) in its
//! order — num-complex's `Mul` (`ac − bd`, `ad + bc`) and `Div` (by `c² + d²`) spelled
//! out, the partial-pivoting choice made per lane with the same strict `>` and the row swap
//! applied per lane — and the total is summed afterwards frequency by frequency, input by
//! input, and no `fma` feature is enabled, so every instruction set gives the same result
//! (the optimiser's runs do not depend on the processor). Since issue 21 no copy is kept
//! for bits: the tests hold this kernel to direct solves of the whole model.

use super::{FreqData, PowerEvaluator};
use crate::system::C64;

/// Frequencies per lane block: one AVX-512 register of `f64` (measured: 8 lanes beat 4
/// with AVX-512 on the 20-frequency thesis grid, and tie with AVX2).
pub(super) const LANES: usize = 8;

type Lane = [f64; LANES];

/// Largest condensed system the lane kernel takes (larger ones take the general path).
/// The size is a run-time loop bound, not a const generic: one copy of the kernel per
/// instruction set instead of one per size keeps the build short, and each step is a
/// whole lane vector anyway, so the loops cost little (2.64 µs against 2.56 µs for
/// const-generic sizes on the thesis problem).
pub(super) const MAX_DOFS: usize = 8;

/// One complex number per lane.
#[derive(Clone, Copy)]
pub(super) struct CLane {
    re: Lane,
    im: Lane,
}

const ZERO: CLane = CLane {
    re: [0.0; LANES],
    im: [0.0; LANES],
};

#[inline(always)]
fn each(f: impl Fn(usize) -> f64) -> Lane {
    std::array::from_fn(f)
}

impl CLane {
    #[inline(always)]
    fn splat(c: C64) -> Self {
        CLane {
            re: [c.re; LANES],
            im: [c.im; LANES],
        }
    }

    #[inline(always)]
    fn gather(vals: impl Fn(usize) -> C64) -> Self {
        let v: [C64; LANES] = std::array::from_fn(vals);
        CLane {
            re: each(|l| v[l].re),
            im: each(|l| v[l].im),
        }
    }

    #[inline(always)]
    fn add(self, o: Self) -> Self {
        CLane {
            re: each(|l| self.re[l] + o.re[l]),
            im: each(|l| self.im[l] + o.im[l]),
        }
    }

    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        CLane {
            re: each(|l| self.re[l] - o.re[l]),
            im: each(|l| self.im[l] - o.im[l]),
        }
    }

    /// num-complex `Mul`: `(a + ib)(c + id) = (ac − bd) + i(ad + bc)`.
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        CLane {
            re: each(|l| self.re[l] * o.re[l] - self.im[l] * o.im[l]),
            im: each(|l| self.re[l] * o.im[l] + self.im[l] * o.re[l]),
        }
    }

    /// `Complex<f64> * f64`: both parts times the real.
    #[inline(always)]
    fn scale(self, r: f64) -> Self {
        CLane {
            re: each(|l| self.re[l] * r),
            im: each(|l| self.im[l] * r),
        }
    }

    #[inline(always)]
    fn norm_sqr(self) -> Lane {
        each(|l| self.re[l] * self.re[l] + self.im[l] * self.im[l])
    }

    /// num-complex `Div` of `1 + 0i` by `self`, operation for operation.
    #[inline(always)]
    fn recip(self) -> Self {
        let n = self.norm_sqr();
        CLane {
            re: each(|l| (1.0 * self.re[l] + 0.0 * self.im[l]) / n[l]),
            im: each(|l| (0.0 * self.re[l] - 1.0 * self.im[l]) / n[l]),
        }
    }

    /// Real part of `conj(self) * o` as num-complex computes it.
    #[inline(always)]
    fn conj_mul_re(self, o: Self) -> Lane {
        each(|l| self.re[l] * o.re[l] - (-self.im[l]) * o.im[l])
    }

    /// Swap `self` and `o` on the lanes where `m` holds.
    #[inline(always)]
    fn swap_where(&mut self, o: &mut Self, m: [bool; LANES]) {
        for l in 0..LANES {
            let (x, y) = (self.re[l], o.re[l]);
            self.re[l] = if m[l] { y } else { x };
            o.re[l] = if m[l] { x } else { y };
            let (x, y) = (self.im[l], o.im[l]);
            self.im[l] = if m[l] { y } else { x };
            o.im[l] = if m[l] { x } else { y };
        }
    }
}

/// [`LANES`] frequencies' [`FreqData`] side by side. A last, partly filled block repeats
/// its last frequency in the spare lanes, whose results are never read.
pub(super) struct LaneBlock {
    /// Lanes that hold a real frequency.
    valid: usize,
    w: Lane,
    amp: Lane,
    zred: Vec<CLane>,
    fred: Vec<CLane>,
    d0: Vec<[CLane; 2]>,
    d1: Vec<CLane>,
    wsq: Vec<Lane>,
    quad: Vec<CLane>,
}

/// The evaluator's frequencies in blocks of [`LANES`].
pub(super) fn blocks(freqs: &[FreqData]) -> Vec<LaneBlock> {
    freqs
        .chunks(LANES)
        .map(|chunk| {
            let fd = |l: usize| &chunk[l.min(chunk.len() - 1)];
            let side = |len: usize, at: &dyn Fn(&FreqData, usize) -> C64| -> Vec<CLane> {
                (0..len).map(|i| CLane::gather(|l| at(fd(l), i))).collect()
            };
            let f0 = &chunk[0];
            LaneBlock {
                valid: chunk.len(),
                w: each(|l| fd(l).w),
                amp: each(|l| fd(l).amp),
                zred: side(f0.zred.len(), &|f, i| f.zred[i]),
                fred: side(f0.fred.len(), &|f, i| f.fred[i]),
                d0: (0..f0.d0.len())
                    .map(|k| [0, 1].map(|c| CLane::gather(|l| fd(l).d0[k][c])))
                    .collect(),
                d1: side(f0.d1.len(), &|f, i| f.d1[i]),
                wsq: (0..f0.wsq.len()).map(|k| each(|l| fd(l).wsq[k])).collect(),
                quad: side(f0.quad.len(), &|f, i| f.quad[i]),
            }
        })
        .collect()
}

impl PowerEvaluator {
    /// Power (and, if asked, peak travel) by the lane kernel (at most [`MAX_DOFS`]
    /// condensed DOFs), in the widest instruction set this processor has (all copies give
    /// the same bits).
    pub(super) fn total_lanes(&self, p: &[f64], travel: Option<&mut [f64]>) -> f64 {
        #[cfg(target_arch = "x86_64")]
        {
            if std::is_x86_feature_detected!("avx512f") {
                // SAFETY: the processor supports AVX-512F (checked just above).
                return unsafe { self.total_lanes_avx512(p, travel) };
            }
            if std::is_x86_feature_detected!("avx2") {
                // SAFETY: the processor supports AVX2 (checked just above).
                return unsafe { self.total_lanes_avx2(p, travel) };
            }
        }
        self.total_lanes_portable(p, travel)
    }

    /// The lane kernel with one AVX-512 register per lane vector (and without FMA, which
    /// would change rounding).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,avx512f")]
    pub(super) fn total_lanes_avx512(&self, p: &[f64], travel: Option<&mut [f64]>) -> f64 {
        self.lane_kernel(p, travel)
    }

    /// The lane kernel with two AVX2 registers per lane vector (no FMA either).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub(super) fn total_lanes_avx2(&self, p: &[f64], travel: Option<&mut [f64]>) -> f64 {
        self.lane_kernel(p, travel)
    }

    /// The lane kernel for the baseline instruction set.
    pub(super) fn total_lanes_portable(&self, p: &[f64], travel: Option<&mut [f64]>) -> f64 {
        self.lane_kernel(p, travel)
    }

    #[inline(always)]
    fn lane_kernel(&self, p: &[f64], mut travel: Option<&mut [f64]>) -> f64 {
        let ni = self.inputs.len();
        let varying_counted: Vec<(usize, usize)> = (self.counted.iter().enumerate())
            .filter(|(_, c)| c.varying)
            .map(|(k, c)| (k, c.c))
            .collect();
        let nk = varying_counted.len();
        // Per input, the quadratic form's power then each varying damper's, per lane.
        let mut terms = vec![[0.0; LANES]; 2 * (1 + nk)];
        let n = self.ns;
        assert!(
            n <= MAX_DOFS,
            "the lane kernel takes at most {MAX_DOFS} condensed DOFs"
        );
        // Scratch reused by every block: each block writes what it reads.
        let mut a = [ZERO; MAX_DOFS * MAX_DOFS];
        let mut inv = [ZERO; MAX_DOFS];
        let mut b = [[ZERO; 2]; MAX_DOFS];
        let mut total = 0.0;
        for blk in &self.blocks {
            self.lane_solve(blk, p, &mut a, &mut inv, &mut b);
            let w = blk.w;
            let scale = each(|l| 0.5 * w[l] * w[l] * blk.amp[l] * blk.amp[l]);
            let nv = n + 2;
            for (r, u) in self.inputs.iter().enumerate() {
                let mut v = [ZERO; MAX_DOFS + 2];
                for i in 0..n {
                    v[i] = b[i][r];
                }
                v[n] = CLane::splat(u[0]);
                v[n + 1] = CLane::splat(u[1]);
                let mut acc = [0.0; LANES];
                for i in 0..nv {
                    let row = &blk.quad[i * nv..(i + 1) * nv];
                    let vi = v[i];
                    let mut s = ZERO;
                    for j in i + 1..nv {
                        s = s.add(row[j].mul(v[j]));
                    }
                    let (nsq, cs) = (vi.norm_sqr(), vi.conj_mul_re(s));
                    acc = each(|l| acc[l] + (row[i].re[l] * nsq[l] + 2.0 * cs[l]));
                }
                let out = &mut terms[r * (1 + nk)..(r + 1) * (1 + nk)];
                out[0] = each(|l| scale[l] * acc[l]);
                for (slot, &(k, c)) in out[1..].iter_mut().zip(&varying_counted) {
                    let u0 = CLane::splat(u[0]);
                    let u1 = CLane::splat(u[1]);
                    let mut d = blk.d0[k][0].mul(u0).add(blk.d0[k][1].mul(u1));
                    let row = &blk.d1[k * n..(k + 1) * n];
                    for l in 0..n {
                        d = d.add(row[l].mul(v[l]));
                    }
                    let (nsq, wsq) = (d.norm_sqr(), blk.wsq[k]);
                    *slot = each(|l| scale[l] * p[c] * wsq[l] * nsq[l]);
                }
                if let Some(t) = travel.as_deref_mut() {
                    self.lane_travel(blk, u, &v, t);
                }
            }
            for l in 0..blk.valid {
                for out in terms.chunks(1 + nk).take(ni) {
                    for term in out {
                        total += term[l];
                    }
                }
            }
        }
        total
    }

    /// Peak travel update: `max |Δ| · amp` per varying element, over the block's lanes.
    /// The maximum is exact and order-free here (`slot` starts at 0 and never holds NaN,
    /// which `f64::max` skips), so the lane order matches the scalar kernel's result, and
    /// skipping a value that is provably below it changes nothing.
    #[inline(always)]
    fn lane_travel(&self, blk: &LaneBlock, u: &[C64; 2], v: &[CLane; MAX_DOFS + 2], t: &mut [f64]) {
        for (slot, ve) in t.iter_mut().zip(&self.var_elems) {
            let mut d = CLane::splat(u[0] * ve.s[0] + u[1] * ve.s[1]);
            for &(i, r) in &ve.rs {
                d = d.add(v[i].scale(r));
            }
            let nsq = d.norm_sqr();
            let root = each(|l| nsq[l].sqrt());
            for l in 0..blk.valid {
                let amp = blk.amp[l];
                // `hypot` is slow; `√(re² + im²)` is within a few ulps of it unless the
                // squares overflow (then not finite) or underflow (covered by the 1e-150).
                // A lane clearly below the running maximum cannot change it.
                let bound = (root[l] * (1.0 + 1e-9) + 1e-150) * amp;
                if root[l].is_finite() && amp > 0.0 && bound < *slot {
                    continue;
                }
                *slot = slot.max(d.re[l].hypot(d.im[l]) * amp);
            }
        }
    }

    /// The block's condensed systems with the varying parameters added, solved for both
    /// inputs' right-hand sides by LU with per-lane partial pivoting.
    #[inline(always)]
    fn lane_solve(
        &self,
        blk: &LaneBlock,
        p: &[f64],
        a: &mut [CLane; MAX_DOFS * MAX_DOFS],
        inv: &mut [CLane; MAX_DOFS],
        b: &mut [[CLane; 2]; MAX_DOFS],
    ) {
        let w = blk.w;
        let n = self.ns;
        a[..n * n].copy_from_slice(&blk.zred[..n * n]);
        // Right-hand sides, one column per input (at most 2; an unused one stays zero).
        b[..n].fill([ZERO; 2]);
        for (r, u) in self.inputs.iter().enumerate() {
            let (u0, u1) = (CLane::splat(u[0]), CLane::splat(u[1]));
            for i in 0..n {
                b[i][r] = blk.fred[2 * i].mul(u0).add(blk.fred[2 * i + 1].mul(u1));
            }
        }
        for ve in &self.var_elems {
            let (k, c) = (ve.k.map_or(0.0, |i| p[i]), ve.c.map_or(0.0, |i| p[i]));
            let z = CLane {
                re: [k; LANES],
                im: each(|l| w[l] * c),
            };
            let grounded = ve.s[0] != 0.0 || ve.s[1] != 0.0;
            for &(i, ri) in &ve.rs {
                let zi = z.scale(ri);
                for &(j, rj) in &ve.rs {
                    a[i * n + j] = a[i * n + j].add(zi.scale(rj));
                }
                if grounded {
                    for (r, u) in self.inputs.iter().enumerate() {
                        let su = CLane::splat(u[0] * ve.s[0] + u[1] * ve.s[1]);
                        b[i][r] = b[i][r].sub(zi.mul(su));
                    }
                }
            }
        }
        for &(d, pm) in &self.var_masses {
            let m = CLane {
                re: each(|l| w[l] * w[l] * p[pm]),
                im: [0.0; LANES],
            };
            a[d * n + d] = a[d * n + d].sub(m);
        }
        for col in 0..n {
            let mut best = a[col * n + col].norm_sqr();
            let mut piv = [col; LANES];
            for r in col + 1..n {
                let v = a[r * n + col].norm_sqr();
                for l in 0..LANES {
                    if v[l] > best[l] {
                        best[l] = v[l];
                        piv[l] = r;
                    }
                }
            }
            // Columns left of `col` are never read again, so only the rest is swapped.
            // A lane that keeps its diagonal pivot swaps nothing.
            for r in col + 1..n {
                let m = piv.map(|x| x == r);
                // Usually no lane picks row `r`: nothing to swap.
                if !m.contains(&true) {
                    continue;
                }
                let (top, rest) = a.split_at_mut(r * n);
                for j in col..n {
                    top[col * n + j].swap_where(&mut rest[j], m);
                }
                let (top, rest) = b.split_at_mut(r);
                for c in 0..2 {
                    top[col][c].swap_where(&mut rest[0][c], m);
                }
            }
            let iv = a[col * n + col].recip();
            inv[col] = iv;
            for r in col + 1..n {
                let f = a[r * n + col].mul(iv);
                for j in col + 1..n {
                    let t = a[col * n + j];
                    a[r * n + j] = a[r * n + j].sub(f.mul(t));
                }
                let (b0, b1) = (b[col][0], b[col][1]);
                b[r][0] = b[r][0].sub(f.mul(b0));
                b[r][1] = b[r][1].sub(f.mul(b1));
            }
        }
        for col in (0..n).rev() {
            let (mut s0, mut s1) = (b[col][0], b[col][1]);
            for j in col + 1..n {
                s0 = s0.sub(a[col * n + j].mul(b[j][0]));
                s1 = s1.sub(a[col * n + j].mul(b[j][1]));
            }
            b[col][0] = s0.mul(inv[col]);
            b[col][1] = s1.mul(inv[col]);
        }
    }
}
