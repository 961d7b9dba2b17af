//! The statistics of a nonlinear least-squares fit at its optimum (Bates & Watts 1988):
//! the covariance `s² (JᵀJ)⁻¹` of the log-parameters, the directions the data leave free,
//! 95 % intervals, correlations, and what to warn about.

use crate::design::Variable;
use nalgebra::DMatrix;

/// What the data say about one parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    pub name: String,
    pub value: f64,
    /// 95 % confidence interval; for a parameter the data do not determine, cut to the
    /// search bounds (the bounds themselves when the data leave it free).
    pub ci95: [f64; 2],
    /// Standard error of `ln value`.
    pub log_sd: f64,
    pub determined: bool,
    pub at_bound: bool,
}

/// Student's t quantile `t₀.₉₇₅,ν` (Abramowitz & Stegun 26.7.5, to 1e-4 for ν ≥ 3).
pub fn t975(nu: usize) -> f64 {
    let z: f64 = 1.959_963_984_540_054;
    let n = nu.max(1) as f64;
    let g1 = (z.powi(3) + z) / 4.0;
    let g2 = (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / 96.0;
    let g3 = (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / 384.0;
    let g4 = (79.0 * z.powi(9) + 776.0 * z.powi(7) + 1482.0 * z.powi(5)
        - 1920.0 * z.powi(3)
        - 945.0 * z)
        / 92160.0;
    z + g1 / n + g2 / n.powi(2) + g3 / n.powi(3) + g4 / n.powi(4)
}

/// The covariance of the log-parameters and each one's weight in the null space of `JᵀJ`.
pub(super) struct Covariance {
    cov: DMatrix<f64>,
    null_weight: Vec<f64>,
}

impl Covariance {
    /// From the Jacobian and `s² = Σr²/(m − n)`: eigen-directions with an eigenvalue below
    /// 1e-10 of the largest count as null (the data do not see them).
    pub(super) fn new(jac: &DMatrix<f64>, s2: f64) -> Self {
        let d = jac.ncols();
        let eig = (jac.transpose() * jac).symmetric_eigen();
        let lmax = eig.eigenvalues.iter().copied().fold(0.0, f64::max);
        let mut cov = DMatrix::zeros(d, d);
        let mut null_weight = vec![0.0; d];
        for (i, &l) in eig.eigenvalues.iter().enumerate() {
            let v = eig.eigenvectors.column(i);
            if l > 1e-10 * lmax && lmax > 0.0 {
                cov += (v * v.transpose()) * (s2 / l);
            } else {
                for k in 0..d {
                    null_weight[k] += v[k] * v[k];
                }
            }
        }
        Covariance { cov, null_weight }
    }

    /// The correlation matrix (zero where a variance is).
    pub(super) fn correlation(&self) -> Vec<Vec<f64>> {
        let c = &self.cov;
        let d = c.nrows();
        (0..d)
            .map(|i| {
                (0..d)
                    .map(|j| {
                        let den = (c[(i, i)] * c[(j, j)]).sqrt();
                        if i == j {
                            1.0
                        } else if den > 0.0 {
                            (c[(i, j)] / den).clamp(-1.0, 1.0)
                        } else {
                            0.0
                        }
                    })
                    .collect()
            })
            .collect()
    }
}

/// Parameter `k`'s estimate at `value` and the warnings it calls for: free (in the null
/// space: interval = the bounds), undetermined (σ > 0.5 in log: interval cut to the bounds),
/// on a bound.
pub(super) fn estimate(
    v: &Variable,
    value: f64,
    cov: &Covariance,
    k: usize,
    t: f64,
    at_bound: bool,
) -> (Estimate, Vec<String>) {
    let sd = cov.cov[(k, k)].max(0.0).sqrt();
    let free = cov.null_weight[k] > 1e-2;
    let determined = !free && sd <= 0.5;
    let (lo, hi) = (value * (-t * sd).exp(), value * (t * sd).exp());
    let ci95 = match (free, determined) {
        (true, _) => [v.lower, v.upper],
        // Beyond the search range the linearisation says nothing: the range bounds it.
        (false, false) => [lo.max(v.lower), hi.min(v.upper)],
        (false, true) => [lo, hi],
    };
    let mut warnings = Vec::new();
    if !determined {
        warnings.push(format!(
            "`{}` is not determined by the data (its 95 % interval spans {}); fix it, or add \
             a target it affects",
            v.param,
            match (free, (2.0 * t * sd).exp()) {
                (true, _) => "the whole bound range".to_string(),
                (false, x) if x > 1e3 => "more than a factor 1000".to_string(),
                (false, x) => format!("a factor {x:.1}"),
            }
        ));
    }
    if at_bound {
        warnings.push(format!(
            "`{}` = {value} is at a bound of its range [{}, {}]: widen it with --vary {}=LO:HI",
            v.param, v.lower, v.upper, v.param
        ));
    }
    let e = Estimate {
        name: v.param.clone(),
        value,
        ci95,
        log_sd: sd,
        determined,
        at_bound,
    };
    (e, warnings)
}
