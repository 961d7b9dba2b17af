//! The eigen kernels compiled for the widest vector instructions this processor has, chosen
//! at run time (the crate is built for the x86-64 baseline, SSE2: two `f64` per
//! instruction, no FMA).
//!
//! Every pass of the Hessenberg reduction, the QR sweeps and the eigenvector stage over a
//! column segment is an axpy or a dot product; compiled with AVX-512 they take 8 `f64` per
//! instruction. The kernels below are the same source (`#[inline(always)]` down to the
//! loops, so the code is generated again under each feature set) and give the same bits on
//! every path: Rust never contracts `a·b + c` into an FMA nor reorders a sum, so the
//! instruction set changes only how many lanes each instruction takes (tested).

use super::hessenberg::{self, Square};
use super::{francis, vectors};
use crate::system::C64;
use nalgebra::DMatrix;

/// Hessenberg reduction, Schur form with vectors, eigenvectors (see [`super::large`]).
#[inline(always)]
fn schur_eigenvectors_kernel(a: &DMatrix<f64>) -> Option<(Vec<C64>, DMatrix<C64>)> {
    let mut h = Square {
        n: a.nrows(),
        a: a.as_slice().to_vec(),
    };
    let q = hessenberg::reduce(&mut h, true)?;
    let s = francis::schur(h, q)?;
    vectors::eigenvectors(&s.t, &s.z)
}

/// Hessenberg reduction and QR without vectors: the eigenvalues in Schur-block order.
#[inline(always)]
fn eigenvalues_kernel(a: &DMatrix<f64>) -> Option<Vec<C64>> {
    let mut h = Square {
        n: a.nrows(),
        a: a.as_slice().to_vec(),
    };
    hessenberg::reduce(&mut h, false);
    francis::eigenvalues(h)
}

/// Which instruction set the kernels take on this processor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Isa {
    Baseline,
    #[cfg(target_arch = "x86_64")]
    Avx2,
    #[cfg(target_arch = "x86_64")]
    Avx512,
}

pub(super) fn best_isa() -> Isa {
    #[cfg(target_arch = "x86_64")]
    {
        if has(Isa::Avx512) {
            return Isa::Avx512;
        }
        if has(Isa::Avx2) {
            return Isa::Avx2;
        }
    }
    Isa::Baseline
}

/// Whether this processor has the features of `isa`.
fn has(isa: Isa) -> bool {
    match isa {
        Isa::Baseline => true,
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => std::is_x86_feature_detected!("fma") && std::is_x86_feature_detected!("avx2"),
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => {
            std::is_x86_feature_detected!("fma")
                && std::is_x86_feature_detected!("avx2")
                && std::is_x86_feature_detected!("avx512f")
        }
    }
}

/// Per kernel, one copy compiled for each instruction set and a run-time choice among them.
macro_rules! dispatched {
    ($(#[$doc:meta])* $name:ident => $kernel:ident -> $out:ty) => {
        $(#[$doc])*
        pub(super) fn $name(a: &DMatrix<f64>, isa: Isa) -> $out {
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx2,fma")]
                unsafe fn avx2(a: &DMatrix<f64>) -> $out {
                    $kernel(a)
                }
                #[target_feature(enable = "avx2,fma,avx512f")]
                unsafe fn avx512(a: &DMatrix<f64>) -> $out {
                    $kernel(a)
                }
                // An `isa` the processor lacks falls back to the baseline copy: the check is
                // here, not left to the callers, so this safe function stays sound whatever
                // it is passed (the detection is cached by std: one atomic load).
                match isa {
                    // SAFETY: the processor has avx2, fma and avx512f (checked in the guard).
                    Isa::Avx512 if has(Isa::Avx512) => return unsafe { avx512(a) },
                    // SAFETY: the processor has avx2 and fma (checked in the guard).
                    Isa::Avx2 if has(Isa::Avx2) => return unsafe { avx2(a) },
                    _ => {}
                }
            }
            let _ = isa;
            $kernel(a)
        }
    };
}

dispatched! {
    /// [`super::schur_eigenvectors`] on the instruction set `isa` (`best_isa()` or, for
    /// the tests, a narrower one).
    schur_eigenvectors => schur_eigenvectors_kernel -> Option<(Vec<C64>, DMatrix<C64>)>
}

dispatched! {
    /// [`super::unsorted_eigenvalues`] on the instruction set `isa`.
    eigenvalues => eigenvalues_kernel -> Option<Vec<C64>>
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every instruction set gives the baseline's bits (values and vectors), on seeded
    /// random matrices of several sizes (odd ones force a real eigenvalue).
    #[test]
    fn every_instruction_set_gives_the_same_bits() {
        let mut s = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            s = s
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut isas = vec![Isa::Baseline];
        #[cfg(target_arch = "x86_64")]
        {
            if std::is_x86_feature_detected!("fma") && std::is_x86_feature_detected!("avx2") {
                isas.push(Isa::Avx2);
            }
            if best_isa() == Isa::Avx512 {
                isas.push(Isa::Avx512);
            }
        }
        let bits = |z: &C64| (z.re.to_bits(), z.im.to_bits());
        for n in [7, 40, 121] {
            let a = DMatrix::from_fn(n, n, |_, _| next());
            let (v0, x0) = schur_eigenvectors(&a, Isa::Baseline).unwrap();
            let e0 = eigenvalues(&a, Isa::Baseline).unwrap();
            for &isa in &isas[1..] {
                let (v, x) = schur_eigenvectors(&a, isa).unwrap();
                assert!(
                    v.iter().zip(&v0).all(|(p, q)| bits(p) == bits(q)),
                    "{isa:?}, n = {n}"
                );
                assert!(
                    x.iter().zip(x0.iter()).all(|(p, q)| bits(p) == bits(q)),
                    "{isa:?}"
                );
                let e = eigenvalues(&a, isa).unwrap();
                assert!(
                    e.iter().zip(&e0).all(|(p, q)| bits(p) == bits(q)),
                    "{isa:?}"
                );
            }
        }
    }
}
