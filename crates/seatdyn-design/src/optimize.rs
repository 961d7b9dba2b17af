//! Bounded global optimisation: differential evolution with a gradient polish.
//!
//! No maintained Rust crate offers a seeded, parallel, constraint-aware differential
//! evolution (see docs/decisions.md), so this is a documented implementation of
//! JADE-style DE/current-to-pbest/1/bin (Zhang & Sanderson 2009) with fixed F and CR,
//! Deb's feasibility rules for constraints (Deb 2000), and a projected BFGS polish on a
//! quadratic-penalty objective using the caller's exact gradient.
//!
//! Reproducibility: all random numbers are drawn sequentially from one seeded generator
//! before each generation's evaluations, which run in parallel on pure functions and are
//! collected in order — the result is bit-for-bit the same for a seed, whatever the number
//! of threads ([`crate::parallel::Workers`]).

use crate::parallel::Workers;

/// What the optimiser minimises, in its own search coordinates (the caller maps them).
pub trait Problem: Sync {
    fn dim(&self) -> usize;
    /// Box bounds in search coordinates.
    fn bounds(&self) -> (Vec<f64>, Vec<f64>);
    /// Objective and total constraint violation (0 when feasible).
    fn eval(&self, y: &[f64]) -> (f64, f64);
    /// Objective gradient in search coordinates, if available.
    fn gradient(&self, y: &[f64]) -> Option<Vec<f64>>;
    /// Violation gradient (default: central differences of `eval`'s violation).
    fn violation_gradient(&self, y: &[f64]) -> Vec<f64> {
        let (lo, hi) = self.bounds();
        (0..y.len())
            .map(|k| {
                let h = 1e-6 * (hi[k] - lo[k]).max(1e-12);
                let mut a = y.to_vec();
                let mut b = y.to_vec();
                a[k] = (a[k] + h).min(hi[k]);
                b[k] = (b[k] - h).max(lo[k]);
                (self.eval(&a).1 - self.eval(&b).1) / (a[k] - b[k])
            })
            .collect()
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// Population size (0: 8 × dimension, at least 24; values below 4 are raised to 4).
    pub population: usize,
    pub max_generations: usize,
    /// Mutation scale F and crossover rate CR.
    pub f: f64,
    pub cr: f64,
    /// Fraction of the population the "pbest" is drawn from.
    pub p_best: f64,
    pub seed: u64,
    /// Worker threads for evaluations (0: all available cores).
    pub threads: usize,
    /// Stop when the population's objective spread is below this (relative).
    pub tol: f64,
    /// Run the gradient polish after DE.
    pub polish: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            population: 0,
            max_generations: 300,
            f: 0.5,
            cr: 0.9,
            p_best: 0.15,
            seed: 1,
            threads: 0,
            tol: 1e-7,
            polish: true,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// Best point in search coordinates.
    pub y: Vec<f64>,
    pub objective: f64,
    pub violation: f64,
    pub evaluations: usize,
    pub generations: usize,
    /// Objective at the end of DE, before the polish.
    pub de_objective: f64,
}

/// Constraint violations below this count as feasible (relative measure, see callers).
pub const FEASIBLE: f64 = 1e-6;

/// Deb's rules: feasible beats infeasible; feasible by objective; infeasible by violation.
pub fn better(a: (f64, f64), b: (f64, f64)) -> bool {
    let (fa, va) = a;
    let (fb, vb) = b;
    let (ok_a, ok_b) = (va <= FEASIBLE, vb <= FEASIBLE);
    match (ok_a, ok_b) {
        (true, true) => fa < fb || (fb.is_nan() && !fa.is_nan()),
        (true, false) => true,
        (false, true) => false,
        (false, false) => va < vb,
    }
}

/// The optimiser's generator (re-exported: `seatdyn::optimize::Rng` is the one seeded
/// generator of the workspace).
pub use seatdyn_rng::Rng;

/// Minimise `problem`; `progress(generation, max_generations, best_objective)` is called
/// once per generation.
pub fn minimize(
    problem: &dyn Problem,
    s: &Settings,
    progress: &mut dyn FnMut(usize, usize, f64),
) -> Outcome {
    let d = problem.dim();
    let (lo, hi) = problem.bounds();
    // Below 4 the mutation cannot draw i, r1 and r2 distinct and its loops never end.
    let np = if s.population > 0 {
        s.population.max(4)
    } else {
        (8 * d).max(24)
    };
    let workers = Workers::new(s.threads);
    let mut rng = Rng::new(s.seed);
    let mut pop: Vec<Vec<f64>> = (0..np)
        .map(|_| {
            (0..d)
                .map(|k| lo[k] + rng.uniform() * (hi[k] - lo[k]))
                .collect()
        })
        .collect();
    let mut fit = workers.map(&pop, |y| problem.eval(y));
    let mut evals = np;
    let mut gens = 0;
    let best_of = |fit: &[(f64, f64)]| {
        let mut b = 0;
        for i in 1..fit.len() {
            if better(fit[i], fit[b]) {
                b = i;
            }
        }
        b
    };
    for g in 0..s.max_generations {
        gens = g + 1;
        // Rank for pbest selection (Deb order).
        let mut order: Vec<usize> = (0..np).collect();
        order.sort_by(|&a, &b| {
            if better(fit[a], fit[b]) {
                std::cmp::Ordering::Less
            } else if better(fit[b], fit[a]) {
                std::cmp::Ordering::Greater
            } else {
                a.cmp(&b)
            }
        });
        let top = ((s.p_best * np as f64).ceil() as usize).clamp(1, np);
        let trials = trials(&pop, &order[..top], (&lo, &hi), s, &mut rng);
        let tf = workers.map(&trials, |y| problem.eval(y));
        evals += np;
        for (i, (t, f)) in trials.into_iter().zip(tf).enumerate() {
            if !better(fit[i], f) {
                pop[i] = t;
                fit[i] = f;
            }
        }
        let b = best_of(&fit);
        progress(gens, s.max_generations, fit[b].0);
        let all_feasible = fit.iter().all(|f| f.1 <= FEASIBLE);
        let (mn, mx) = fit
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), f| {
                (a.min(f.0), b.max(f.0))
            });
        if all_feasible && (mx - mn) <= s.tol * mn.abs().max(1e-300) {
            break;
        }
    }
    let b = best_of(&fit);
    let mut out = Outcome {
        y: pop[b].clone(),
        objective: fit[b].0,
        violation: fit[b].1,
        evaluations: evals,
        generations: gens,
        de_objective: fit[b].0,
    };
    if s.polish {
        let (y, f, v, n) = polish(problem, &out.y, (out.objective, out.violation));
        out.evaluations += n;
        if better((f, v), (out.objective, out.violation)) {
            out.y = y;
            out.objective = f;
            out.violation = v;
        }
    }
    out
}

/// One generation's trial points, DE/current-to-pbest/1/bin: for each member `x_i`,
/// `v = x_i + F (x_pbest − x_i) + F (x_r1 − x_r2)` with `pbest` from the `top` ranked
/// members and `r1 ≠ r2 ≠ i`, crossed with `x_i` at rate CR (one coordinate always
/// taken from `v`); a coordinate beyond a bound is put halfway between `x_i` and the bound.
/// Every random number is drawn here, in member order, before any evaluation.
fn trials(
    pop: &[Vec<f64>],
    top: &[usize],
    (lo, hi): (&[f64], &[f64]),
    s: &Settings,
    rng: &mut Rng,
) -> Vec<Vec<f64>> {
    let np = pop.len();
    let d = lo.len();
    (0..np)
        .map(|i| {
            let pb = top[rng.below(top.len())];
            let mut r1 = rng.below(np);
            while r1 == i {
                r1 = rng.below(np);
            }
            let mut r2 = rng.below(np);
            while r2 == i || r2 == r1 {
                r2 = rng.below(np);
            }
            let jrand = rng.below(d);
            (0..d)
                .map(|k| {
                    let x = pop[i][k];
                    if k == jrand || rng.uniform() < s.cr {
                        let v = x + s.f * (pop[pb][k] - x) + s.f * (pop[r1][k] - pop[r2][k]);
                        if v < lo[k] {
                            0.5 * (lo[k] + x)
                        } else if v > hi[k] {
                            0.5 * (hi[k] + x)
                        } else {
                            v
                        }
                    } else {
                        x
                    }
                })
                .collect()
        })
        .collect()
}

/// Projected BFGS on `f + ρ f₀ v²` (v the violation) inside the box, from `y0`.
/// Returns the best Deb-ranked point met, its objective, violation and evaluations used.
pub fn polish(p: &dyn Problem, y0: &[f64], start: (f64, f64)) -> (Vec<f64>, f64, f64, usize) {
    let d = p.dim();
    let (lo, hi) = p.bounds();
    let f0 = start.0.abs().max(1e-300);
    let rho = 1e6;
    let mut evals = 0;
    let phi = |y: &[f64], evals: &mut usize| -> (f64, (f64, f64)) {
        *evals += 1;
        let (f, v) = p.eval(y);
        (f + rho * f0 * v * v, (f, v))
    };
    let grad = |y: &[f64], v: f64, evals: &mut usize| -> Option<Vec<f64>> {
        let mut g = p.gradient(y)?;
        *evals += 1;
        if v > 0.0 {
            let gv = p.violation_gradient(y);
            *evals += 2 * d;
            for k in 0..d {
                g[k] += 2.0 * rho * f0 * v * gv[k];
            }
        }
        Some(g)
    };
    let mut y = y0.to_vec();
    let (mut fy, raw) = phi(&y, &mut evals);
    let mut best = (y.clone(), raw);
    let Some(mut g) = grad(&y, raw.1, &mut evals) else {
        return (best.0, best.1 .0, best.1 .1, evals);
    };
    let mut h = vec![vec![0.0; d]; d];
    reset(&mut h);
    let span: Vec<f64> = (0..d).map(|k| hi[k] - lo[k]).collect();
    for _iter in 0..200 {
        // Free variables: not at a bound with the gradient pushing out of the box.
        let free: Vec<bool> = (0..d)
            .map(|k| !((y[k] <= lo[k] && g[k] > 0.0) || (y[k] >= hi[k] && g[k] < 0.0)))
            .collect();
        let Some(dir) = descent_direction(&mut h, &g, &free) else {
            break;
        };
        let accepted = line_search(
            |y: &[f64]| phi(y, &mut evals),
            (&y, fy, &g),
            &dir,
            first_step(&dir, &span),
            (&lo, &hi),
        );
        let Some((yn, fnew, rn)) = accepted else {
            break;
        };
        if better(rn, best.1) {
            best = (yn.clone(), rn);
        }
        let Some(gn) = grad(&yn, rn.1, &mut evals) else {
            break;
        };
        let sv: Vec<f64> = (0..d).map(|k| yn[k] - y[k]).collect();
        let yv: Vec<f64> = (0..d).map(|k| gn[k] - g[k]).collect();
        let sy: f64 = sv.iter().zip(&yv).map(|(a, b)| a * b).sum();
        let rel = (fy - fnew).abs() / fy.abs().max(1e-300);
        y = yn;
        fy = fnew;
        g = gn;
        if sy > 1e-300 {
            bfgs_update(&mut h, &sv, &yv, sy);
        } else {
            reset(&mut h);
        }
        if rel < 1e-13 {
            break;
        }
    }
    (best.0, best.1 .0, best.1 .1, evals)
}

/// `H` back to the identity (the steepest-descent metric).
fn reset(h: &mut [Vec<f64>]) {
    for (i, r) in h.iter_mut().enumerate() {
        r.iter_mut().for_each(|x| *x = 0.0);
        r[i] = 1.0;
    }
}

/// The quasi-Newton direction of [`polish`] if it descends, else (with `H` reset) projected
/// steepest descent if that does; `None` when neither does (a stationary point of the box).
fn descent_direction(h: &mut [Vec<f64>], g: &[f64], free: &[bool]) -> Option<Vec<f64>> {
    let dir = quasi_newton_direction(h, g, free);
    let slope: f64 = dir.iter().zip(g).map(|(a, b)| a * b).sum();
    if slope < 0.0 {
        return Some(dir);
    }
    reset(h);
    let dir: Vec<f64> = (0..g.len())
        .map(|i| if free[i] { -g[i] } else { 0.0 })
        .collect();
    let slope: f64 = dir.iter().zip(g).map(|(a, b)| a * b).sum();
    (slope < 0.0).then_some(dir)
}

/// The first trial step along `dir`: at most a tenth of the box along any coordinate.
fn first_step(dir: &[f64], span: &[f64]) -> f64 {
    let dn = dir
        .iter()
        .zip(span)
        .map(|(a, s)| (a / s).abs())
        .fold(0.0, f64::max);
    if dn > 0.1 {
        0.1 / dn
    } else {
        1.0
    }
}

/// Backtracking (halving, at most 30 trials) along `dir` from `y` (penalised objective `fy`,
/// gradient `g`), each trial clamped into the box, to the first point meeting Armijo's
/// condition on the projected step that also lowers `fy`: `(point, its objective, its raw
/// (f, v))`, or `None`.
fn line_search(
    mut phi: impl FnMut(&[f64]) -> (f64, (f64, f64)),
    (y, fy, g): (&[f64], f64, &[f64]),
    dir: &[f64],
    mut t: f64,
    (lo, hi): (&[f64], &[f64]),
) -> Option<(Vec<f64>, f64, (f64, f64))> {
    for _ in 0..30 {
        let yn: Vec<f64> = (0..y.len())
            .map(|k| (y[k] + t * dir[k]).clamp(lo[k], hi[k]))
            .collect();
        let (fn_, rn) = phi(&yn);
        let moved: f64 = yn
            .iter()
            .zip(y)
            .zip(g)
            .map(|((a, b), gg)| (a - b) * gg)
            .sum();
        if fn_ <= fy + 1e-4 * moved.min(0.0) && fn_ < fy {
            return Some((yn, fn_, rn));
        }
        t *= 0.5;
    }
    None
}

/// `−H g` over the free variables (zero along the others): the projected quasi-Newton
/// step of [`polish`].
fn quasi_newton_direction(h: &[Vec<f64>], g: &[f64], free: &[bool]) -> Vec<f64> {
    let d = g.len();
    (0..d)
        .map(|i| {
            if free[i] {
                -(0..d)
                    .filter(|&j| free[j])
                    .map(|j| h[i][j] * g[j])
                    .sum::<f64>()
            } else {
                0.0
            }
        })
        .collect()
}

/// BFGS update of the inverse Hessian `h` by the step `s` and gradient change `y`
/// (`sy = sᵀy > 0`): `H += (sᵀy + yᵀHy) s sᵀ / (sᵀy)² − (H y sᵀ + s yᵀ H) / sᵀy`.
fn bfgs_update(h: &mut [Vec<f64>], sv: &[f64], yv: &[f64], sy: f64) {
    let d = sv.len();
    let hy: Vec<f64> = (0..d)
        .map(|i| (0..d).map(|j| h[i][j] * yv[j]).sum())
        .collect();
    let yhy: f64 = yv.iter().zip(&hy).map(|(a, b)| a * b).sum();
    for i in 0..d {
        for j in 0..d {
            h[i][j] +=
                (sy + yhy) * sv[i] * sv[j] / (sy * sy) - (hy[i] * sv[j] + sv[i] * hy[j]) / sy;
        }
    }
}
