//! Tests of the fixed-size evaluator kernels against the general path.

use super::*;
use crate::power::{thesis_grid, Amplitude};
use crate::system::C64;

/// The fixed-size kernel's travel and power agree with the general path (the
/// reference: one dense factorisation per frequency) on a Case 3 seat away from the
/// defaults.
#[test]
fn fast_evaluation_matches_the_general_path() {
    let d = seatdyn_models::case3_21::description();
    let opts = PowerOptions {
        amplitude: Amplitude::Acceleration(1.0),
        weighted: true,
        ..Default::default()
    };
    let vars: Vec<usize> = d
        .design
        .iter()
        .map(|b| d.param_index(&b.param).unwrap())
        .collect();
    let ev = PowerEvaluator::new(&d, &d.defaults(), &vars, &thesis_grid(), &opts);
    assert!(ev.condensed_dofs() <= 8, "the fixed-size kernel applies");
    let x: Vec<f64> = d
        .design
        .iter()
        .map(|b| (b.lower * b.upper).sqrt())
        .collect();
    let (a, b) = (ev.evaluate(&x), ev.evaluate_fast(&x));
    assert!((a.power - b.power).abs() <= 1e-12 * a.power);
    for (s, t) in a.static_deflection.iter().zip(&b.static_deflection) {
        assert!((s - t).abs() <= 1e-12 * s.abs().max(1e-12), "{s} vs {t}");
    }
    for (s, t) in a.peak_travel.iter().zip(&b.peak_travel) {
        assert!((s - t).abs() <= 1e-12 * s.abs().max(1e-12), "{s} vs {t}");
    }
}

/// The scalar fixed-size kernel the lane kernel replaced, kept as its reference: one
/// frequency at a time, the operations the lane kernel must reproduce bit for bit.
impl PowerEvaluator {
    pub(super) fn total_fixed<const N: usize>(
        &self,
        p: &[f64],
        mut travel: Option<&mut [f64]>,
    ) -> f64 {
        let ni = self.inputs.len();
        let zero = C64::new(0.0, 0.0);
        let mut total = 0.0;
        for fd in &self.freqs {
            let w = fd.w;
            let mut a = [[zero; N]; N];
            for i in 0..N {
                a[i].copy_from_slice(&fd.zred[i * N..(i + 1) * N]);
            }
            // Right-hand sides, one column per input (at most 2).
            let mut b = [[zero; 2]; N];
            for (r, u) in self.inputs.iter().enumerate() {
                for i in 0..N {
                    b[i][r] = fd.fred[2 * i] * u[0] + fd.fred[2 * i + 1] * u[1];
                }
            }
            for ve in &self.var_elems {
                let z = C64::new(ve.k.map_or(0.0, |i| p[i]), w * ve.c.map_or(0.0, |i| p[i]));
                let grounded = ve.s[0] != 0.0 || ve.s[1] != 0.0;
                for &(i, ri) in &ve.rs {
                    let zi = z * ri;
                    for &(j, rj) in &ve.rs {
                        a[i][j] += zi * rj;
                    }
                    if grounded {
                        for (r, u) in self.inputs.iter().enumerate() {
                            b[i][r] -= zi * (u[0] * ve.s[0] + u[1] * ve.s[1]);
                        }
                    }
                }
            }
            for &(d, pm) in &self.var_masses {
                a[d][d] -= C64::new(w * w * p[pm], 0.0);
            }
            // LU with partial pivoting, both right-hand sides at once.
            let mut inv = [zero; N];
            for col in 0..N {
                let mut piv = col;
                let mut best = a[col][col].norm_sqr();
                for r in col + 1..N {
                    let v = a[r][col].norm_sqr();
                    if v > best {
                        best = v;
                        piv = r;
                    }
                }
                if piv != col {
                    a.swap(col, piv);
                    b.swap(col, piv);
                }
                let iv = C64::new(1.0, 0.0) / a[col][col];
                inv[col] = iv;
                for r in col + 1..N {
                    let f = a[r][col] * iv;
                    for j in col + 1..N {
                        let t = a[col][j];
                        a[r][j] -= f * t;
                    }
                    let (b0, b1) = (b[col][0], b[col][1]);
                    b[r][0] -= f * b0;
                    b[r][1] -= f * b1;
                }
            }
            for col in (0..N).rev() {
                let (mut s0, mut s1) = (b[col][0], b[col][1]);
                for j in col + 1..N {
                    s0 -= a[col][j] * b[j][0];
                    s1 -= a[col][j] * b[j][1];
                }
                b[col][0] = s0 * inv[col];
                b[col][1] = s1 * inv[col];
            }
            let scale = 0.5 * w * w * fd.amp * fd.amp;
            let nv = N + 2;
            for (r, u) in self.inputs.iter().enumerate().take(ni) {
                let mut v = [zero; 10];
                for i in 0..N {
                    v[i] = b[i][r];
                }
                v[N] = u[0];
                v[N + 1] = u[1];
                let mut acc = 0.0;
                for i in 0..nv {
                    let row = &fd.quad[i * nv..(i + 1) * nv];
                    let vi = v[i];
                    let mut s = zero;
                    for j in i + 1..nv {
                        s += row[j] * v[j];
                    }
                    acc += row[i].re * vi.norm_sqr() + 2.0 * (vi.conj() * s).re;
                }
                total += scale * acc;
                for (k, cnt) in self.counted.iter().enumerate() {
                    if !cnt.varying {
                        continue;
                    }
                    let mut d = fd.d0[k][0] * u[0] + fd.d0[k][1] * u[1];
                    let row = &fd.d1[k * N..(k + 1) * N];
                    for l in 0..N {
                        d += row[l] * v[l];
                    }
                    total += scale * p[cnt.c] * fd.wsq[k] * d.norm_sqr();
                }
                if let Some(t) = travel.as_deref_mut() {
                    for (slot, ve) in t.iter_mut().zip(&self.var_elems) {
                        let mut d = u[0] * ve.s[0] + u[1] * ve.s[1];
                        for &(i, r) in &ve.rs {
                            d += v[i] * r;
                        }
                        *slot = slot.max(d.norm() * fd.amp);
                    }
                }
            }
        }
        total
    }
}

/// A small deterministic generator (xorshift64*) for random designs.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Every lane kernel this processor can run, by name, for condensed size `N`.
fn lane_kernels<const N: usize>(
    ev: &PowerEvaluator,
    p: &[f64],
) -> Vec<(&'static str, f64, Vec<f64>)> {
    let nt = ev.var_elems.len();
    let mut out = Vec::new();
    let mut t = vec![0.0; nt];
    out.push(("portable", ev.total_lanes_portable(p, Some(&mut t)), t));
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx512f") {
        let mut t = vec![0.0; nt];
        // SAFETY: AVX-512F is present (checked just above).
        let pw = unsafe { ev.total_lanes_avx512(p, Some(&mut t)) };
        out.push(("avx512", pw, t));
    }
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") {
        let mut t = vec![0.0; nt];
        // SAFETY: AVX2 is present (checked just above).
        let pw = unsafe { ev.total_lanes_avx2(p, Some(&mut t)) };
        out.push(("avx2", pw, t));
    }
    let mut t = vec![0.0; nt];
    out.push(("dispatch", ev.dispatch(p, Some(&mut t)), t));
    out
}

/// Asserts that every lane kernel gives the scalar reference's power and travel, bit for
/// bit (NaN matching NaN); returns how many designs were compared.
fn check_lanes<const N: usize>(ev: &PowerEvaluator, p: &[f64], what: &str) {
    let mut t_ref = vec![0.0; ev.var_elems.len()];
    let reference = ev.total_fixed::<N>(p, Some(&mut t_ref));
    let no_travel = ev.total_lanes(p, None);
    let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
    assert!(
        same(no_travel, reference),
        "{what}: {no_travel} vs {reference}"
    );
    for (name, pw, t) in lane_kernels::<N>(ev, p) {
        assert!(
            same(pw, reference),
            "{what} {name}: {pw:e} vs {reference:e}"
        );
        for (a, b) in t.iter().zip(&t_ref) {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "{what} {name} travel: {a:e} vs {b:e}"
            );
        }
    }
}

fn check_any(ev: &PowerEvaluator, p: &[f64], what: &str) {
    match ev.condensed_dofs() {
        1 => check_lanes::<1>(ev, p, what),
        2 => check_lanes::<2>(ev, p, what),
        3 => check_lanes::<3>(ev, p, what),
        4 => check_lanes::<4>(ev, p, what),
        5 => check_lanes::<5>(ev, p, what),
        6 => check_lanes::<6>(ev, p, what),
        7 => check_lanes::<7>(ev, p, what),
        8 => check_lanes::<8>(ev, p, what),
        n => panic!("{what}: {n} condensed DOFs is beyond the fixed-size kernels"),
    }
}

/// The lane kernel reproduces the scalar kernel bit for bit over many random designs
/// (parameters log-uniform over two decades either side of the defaults, so the pivots
/// differ between frequencies), several condensed sizes (prefixes of the seat parameters
/// of several models), grids whose length is not a multiple of the lane count, one and
/// two inputs, weighted and unweighted.
#[test]
fn lane_kernel_is_bit_identical_to_the_scalar_kernel() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut sizes = std::collections::BTreeSet::new();
    let grids: [Vec<f64>; 3] = [
        thesis_grid(),
        (1..=7).map(|i| 0.7 * f64::from(i)).collect(),
        (0..23).map(|i| 0.5 + 1.3 * f64::from(i)).collect(),
    ];
    let options = [
        PowerOptions {
            amplitude: Amplitude::Acceleration(1.0),
            weighted: true,
            ..Default::default()
        },
        PowerOptions {
            combination: crate::power::Combination::Coherent { phase_rad: 0.3 },
            ..Default::default()
        },
    ];
    use seatdyn_models as models;
    let shipped = [
        models::case3_21::description(),
        models::case2_0::description(),
        models::allen2_suspension::description(),
        models::suggs3_cushions::description(),
    ];
    for (name, d) in shipped.into_iter().enumerate() {
        let base = d.defaults();
        let seat = crate::design::seat_parameters(&d);
        for len in 1..=seat.len() {
            let vars = &seat[..len];
            for (g, grid) in grids.iter().enumerate() {
                let opts = &options[(len + g) % 2];
                let ev = PowerEvaluator::new(&d, &base, vars, grid, opts);
                sizes.insert(ev.condensed_dofs());
                for trial in 0..8 {
                    let mut p = base.clone();
                    for &i in vars {
                        p[i] = base[i] * 10f64.powf(4.0 * rng.unit() - 2.0);
                    }
                    check_any(
                        &ev,
                        &p,
                        &format!("{name} {len} vars grid {g} trial {trial}"),
                    );
                }
            }
        }
    }
    assert!(sizes.len() >= 4, "condensed sizes covered: {sizes:?}");
}

/// A singular system at one frequency (a zero pivot) gives NaN power as the scalar
/// kernel does, without spoiling the peak travel of the other lanes (`max` skips NaN).
#[test]
fn lane_kernel_keeps_the_scalar_nan_path() {
    let d = seatdyn_models::case2_0::description();
    let base = d.defaults();
    let seat = crate::design::seat_parameters(&d);
    let opts = PowerOptions::default();
    let mut ev = PowerEvaluator::new(&d, &base, &seat, &thesis_grid(), &opts);
    // With the varying parameters at zero, frequency 6 Hz (lane 1 of block 1) sees only
    // its condensed fixed part, now zero: every pivot of its column 0 vanishes.
    for z in &mut ev.freqs[5].zred {
        *z = C64::new(0.0, 0.0);
    }
    ev.blocks = lanes::blocks(&ev.freqs);
    let mut p = base.clone();
    for &i in &seat {
        p[i] = 0.0;
    }
    let mut t_ref = vec![0.0; ev.var_elems.len()];
    assert!(ev.total_fixed::<4>(&p, Some(&mut t_ref)).is_nan());
    assert!(t_ref.iter().all(|t| t.is_finite() && *t > 0.0), "{t_ref:?}");
    check_any(&ev, &p, "singular at 6 Hz");
}
