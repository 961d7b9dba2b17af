//! Space-filling designs on the unit cube: Sobol (Joe & Kuo direction numbers), seeded
//! Latin hypercube and full-factorial grids. Every design maps an index to a point, so a
//! sweep can be split across threads and still stream its designs in order.

use crate::error::{Error, Result};
use seatdyn_rng::Rng;

/// Primitive polynomials and initial direction numbers of Sobol dimensions 2, 3, …:
/// `(s, a, m_1..m_s)` exactly as published by S. Joe and F. Y. Kuo, "Constructing Sobol
/// sequences with better two-dimensional projections", SIAM J. Sci. Comput. 30 (2008)
/// 2635–2654, file `new-joe-kuo-6.21201` (dimension 1 is the van der Corput sequence).
const JOE_KUO: &[(u32, u32, &[u32])] = &[
    (1, 0, &[1]),
    (2, 1, &[1, 3]),
    (3, 1, &[1, 3, 1]),
    (3, 2, &[1, 1, 1]),
    (4, 1, &[1, 1, 3, 3]),
    (4, 4, &[1, 3, 5, 13]),
    (5, 2, &[1, 1, 5, 5, 17]),
    (5, 4, &[1, 1, 5, 5, 5]),
    (5, 7, &[1, 1, 7, 11, 19]),
    (5, 11, &[1, 1, 5, 1, 1]),
    (5, 13, &[1, 1, 1, 3, 11]),
    (5, 14, &[1, 3, 5, 5, 31]),
    (6, 1, &[1, 3, 3, 9, 7, 49]),
    (6, 13, &[1, 1, 1, 15, 21, 21]),
    (6, 16, &[1, 3, 1, 13, 27, 49]),
    (6, 19, &[1, 1, 1, 15, 7, 5]),
    (6, 22, &[1, 3, 1, 15, 13, 25]),
    (6, 25, &[1, 1, 5, 5, 19, 61]),
    (7, 1, &[1, 3, 7, 11, 23, 15, 103]),
    (7, 4, &[1, 3, 7, 13, 13, 15, 69]),
    (7, 7, &[1, 1, 3, 13, 7, 35, 63]),
    (7, 8, &[1, 3, 5, 9, 1, 25, 53]),
    (7, 14, &[1, 3, 1, 13, 9, 35, 107]),
    (7, 19, &[1, 3, 1, 5, 27, 61, 31]),
    (7, 21, &[1, 1, 5, 11, 19, 41, 61]),
    (7, 28, &[1, 3, 5, 3, 3, 13, 69]),
    (7, 31, &[1, 1, 7, 13, 1, 19, 1]),
    (7, 32, &[1, 3, 7, 5, 13, 19, 59]),
    (7, 37, &[1, 1, 3, 9, 25, 29, 41]),
    (7, 41, &[1, 3, 5, 13, 23, 1, 55]),
    (7, 42, &[1, 3, 7, 3, 13, 59, 17]),
];

/// Largest number of dimensions the Sobol table covers.
pub const SOBOL_MAX_DIM: usize = JOE_KUO.len() + 1;

const BITS: usize = 32;

/// Which design a sweep draws.
#[derive(Clone, Debug, PartialEq)]
pub enum Plan {
    /// Latin hypercube, `n` points, seeded.
    Lhs { n: usize, seed: u64 },
    /// The first `n` points of the unscrambled Sobol sequence (index 0 is the origin).
    Sobol { n: usize },
    /// Full factorial: `levels[k]` equally spaced levels per dimension, ends included (one
    /// level: the midpoint).
    Grid { levels: Vec<usize> },
}

/// A design on `[0, 1)^d` (grid: `[0, 1]^d`), point by index.
pub struct Design {
    dim: usize,
    kind: Kind,
}

enum Kind {
    /// Direction numbers `v[dim][bit]`.
    Sobol {
        n: usize,
        v: Vec<[u32; BITS]>,
    },
    /// Per dimension, the stratum of each point and its jitter.
    Lhs {
        n: usize,
        seed: u64,
        strata: Vec<Vec<u32>>,
    },
    Grid {
        levels: Vec<usize>,
    },
}

impl Design {
    /// The design of `plan` in `dim` dimensions.
    pub fn new(plan: &Plan, dim: usize) -> Result<Self> {
        let kind = match plan {
            Plan::Sobol { n } => {
                if dim > SOBOL_MAX_DIM {
                    return Err(Error::Invalid(format!(
                        "the Sobol table covers {SOBOL_MAX_DIM} dimensions, not {dim}; use --design lhs"
                    )));
                }
                if *n as u64 > 1u64 << BITS {
                    return Err(Error::Invalid(format!("at most 2^{BITS} Sobol points")));
                }
                Kind::Sobol {
                    n: *n,
                    v: (0..dim).map(direction_numbers).collect(),
                }
            }
            Plan::Lhs { n, seed } => {
                if *n as u64 > u32::MAX as u64 {
                    return Err(Error::Invalid(
                        "at most 2^32 - 1 Latin-hypercube points".into(),
                    ));
                }
                let mut rng = Rng::new(*seed);
                let mut strata = Vec::with_capacity(dim);
                for _ in 0..dim {
                    let mut p: Vec<u32> = (0..*n as u32).collect();
                    for i in (1..p.len()).rev() {
                        p.swap(i, rng.below(i + 1));
                    }
                    strata.push(p);
                }
                Kind::Lhs {
                    n: *n,
                    seed: *seed,
                    strata,
                }
            }
            Plan::Grid { levels } => {
                if levels.len() != dim || levels.contains(&0) {
                    return Err(Error::Invalid(format!(
                        "a grid needs a level count of at least 1 for each of the {dim} variables"
                    )));
                }
                levels
                    .iter()
                    .try_fold(1usize, |a, &l| a.checked_mul(l))
                    .filter(|&t| t <= 1 << 40)
                    .ok_or_else(|| Error::Invalid("the grid has more than 2^40 points".into()))?;
                Kind::Grid {
                    levels: levels.clone(),
                }
            }
        };
        Ok(Design { dim, kind })
    }

    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        match &self.kind {
            Kind::Sobol { n, .. } | Kind::Lhs { n, .. } => *n,
            Kind::Grid { levels } => levels.iter().product(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Point `i` (`i < len()`), written into `out` (length `dim`).
    pub fn point(&self, i: usize, out: &mut [f64]) {
        match &self.kind {
            Kind::Sobol { v, .. } => {
                let g = (i ^ (i >> 1)) as u64;
                for (o, vd) in out.iter_mut().zip(v) {
                    let mut x = 0u32;
                    let mut bits = g;
                    let mut b = 0;
                    while bits != 0 {
                        if bits & 1 == 1 {
                            x ^= vd[b];
                        }
                        bits >>= 1;
                        b += 1;
                    }
                    *o = f64::from(x) / 4_294_967_296.0;
                }
            }
            Kind::Lhs { n, seed, strata } => {
                for (k, o) in out.iter_mut().enumerate() {
                    // The position inside the stratum: a hash of (seed, dimension, index),
                    // so no table of n × d jitters is kept.
                    let key =
                        seed ^ ((k as u64) << 40) ^ (i as u64).wrapping_mul(0x2545_F491_4F6C_DD1D);
                    let jitter = Rng::new(key).uniform();
                    *o = (f64::from(strata[k][i]) + jitter) / *n as f64;
                }
            }
            Kind::Grid { levels } => {
                let mut rest = i;
                for (o, &l) in out.iter_mut().zip(levels) {
                    let k = rest % l;
                    rest /= l;
                    *o = if l == 1 {
                        0.5
                    } else {
                        k as f64 / (l - 1) as f64
                    };
                }
            }
        }
    }
}

/// Direction numbers `V_b = v_b · 2^(32−b)` of Sobol dimension `d` (0-based).
fn direction_numbers(d: usize) -> [u32; BITS] {
    let mut v = [0u32; BITS];
    if d == 0 {
        for (b, x) in v.iter_mut().enumerate() {
            *x = 1 << (BITS - 1 - b);
        }
        return v;
    }
    let (s, a, m) = JOE_KUO[d - 1];
    let s = s as usize;
    for b in 0..s.min(BITS) {
        v[b] = m[b] << (BITS - 1 - b);
    }
    for b in s..BITS {
        let mut x = v[b - s] ^ (v[b - s] >> s);
        for k in 1..s {
            if (a >> (s - 1 - k)) & 1 == 1 {
                x ^= v[b - k];
            }
        }
        v[b] = x;
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(plan: &Plan, dim: usize) -> Vec<Vec<f64>> {
        let d = Design::new(plan, dim).unwrap();
        (0..d.len())
            .map(|i| {
                let mut p = vec![0.0; dim];
                d.point(i, &mut p);
                p
            })
            .collect()
    }

    /// Points of the unscrambled 12-dimensional Sobol sequence as printed by SciPy 1.17
    /// (`scipy.stats.qmc.Sobol(12, scramble=False)`, an independent implementation of the
    /// same Joe & Kuo table).
    #[test]
    fn sobol_matches_an_independent_implementation() {
        let p = points(&Plan::Sobol { n: 12346 }, 12);
        let expect: [(usize, [f64; 12]); 3] = [
            (
                5,
                [
                    0.875, 0.875, 0.125, 0.375, 0.875, 0.625, 0.875, 0.375, 0.375, 0.125, 0.375,
                    0.875,
                ],
            ),
            (
                1000,
                [
                    0.2197265625,
                    0.0966796875,
                    0.5185546875,
                    0.6767578125,
                    0.2802734375,
                    0.9072265625,
                    0.0458984375,
                    0.8994140625,
                    0.5009765625,
                    0.0693359375,
                    0.0849609375,
                    0.2548828125,
                ],
            ),
            (
                12345,
                [
                    0.64093017578125,
                    0.81341552734375,
                    0.16033935546875,
                    0.52679443359375,
                    0.88848876953125,
                    0.05889892578125,
                    0.12725830078125,
                    0.11334228515625,
                    0.80181884765625,
                    0.42962646484375,
                    0.07427978515625,
                    0.59881591796875,
                ],
            ),
        ];
        for (i, x) in expect {
            assert_eq!(p[i], x.to_vec(), "point {i}");
        }
    }

    /// Any 2^m consecutive-from-zero Sobol points put exactly one point in each interval
    /// [k/2^m, (k+1)/2^m) of every coordinate (a (0, m, 1)-net in each dimension), and
    /// the first 2^(2m) points one in each of the 2^m × 2^m boxes of dimensions 1 and 2.
    #[test]
    fn sobol_is_a_net() {
        let n = 1 << 10;
        let p = points(&Plan::Sobol { n }, SOBOL_MAX_DIM);
        for k in 0..SOBOL_MAX_DIM {
            let mut seen = vec![false; n];
            for x in &p {
                let cell = (x[k] * n as f64) as usize;
                assert!(!seen[cell], "dimension {k}: two points in cell {cell}");
                seen[cell] = true;
            }
        }
        let mut seen = vec![false; n];
        for x in &p {
            let cell = (x[0] * 32.0) as usize * 32 + (x[1] * 32.0) as usize;
            assert!(!seen[cell]);
            seen[cell] = true;
        }
    }

    /// One point per stratum in every dimension; a seed gives the same design, another
    /// seed a different one.
    #[test]
    fn lhs_stratifies_and_is_seeded() {
        let n = 500;
        let a = points(&Plan::Lhs { n, seed: 3 }, 4);
        for k in 0..4 {
            let mut seen = vec![false; n];
            for x in &a {
                assert!((0.0..1.0).contains(&x[k]));
                let cell = (x[k] * n as f64) as usize;
                assert!(!seen[cell]);
                seen[cell] = true;
            }
        }
        assert_eq!(a, points(&Plan::Lhs { n, seed: 3 }, 4));
        assert_ne!(a, points(&Plan::Lhs { n, seed: 4 }, 4));
    }

    #[test]
    fn grid_is_full_factorial_with_ends() {
        let p = points(
            &Plan::Grid {
                levels: vec![3, 2, 1],
            },
            3,
        );
        assert_eq!(p.len(), 6);
        assert_eq!(p[0], vec![0.0, 0.0, 0.5]);
        assert_eq!(p[5], vec![1.0, 1.0, 0.5]);
        let mut firsts: Vec<f64> = p.iter().map(|x| x[0]).collect();
        firsts.dedup();
        assert_eq!(firsts.len(), 6, "first coordinate cycles fastest");
        assert!(Design::new(&Plan::Sobol { n: 4 }, SOBOL_MAX_DIM + 1).is_err());
        assert!(Design::new(&Plan::Grid { levels: vec![2, 0] }, 2).is_err());
    }
}
