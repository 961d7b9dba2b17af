//! The steps of the exact kinematics: Newton's method on the whole trapezoidal residual,
//! the stick/slip active set, the velocity projection and the output samples.

use super::{energy, log_events, project, stored, Body, Fric, Row, MAX_NEWTON, MAX_PASSES};
use crate::simulate::step::debounce;
use crate::simulate::step::record::{ground_coefficients, input_derivatives};
use crate::simulate::{Event, Outcome, Request};
use crate::Error;
use nalgebra::{DMatrix, DVector};

/// The state between steps.
struct State {
    y: Vec<f64>,
    v: Vec<f64>,
    /// Element deflections and their rows at `(y, u)`.
    d: Vec<f64>,
    rows: Vec<Row>,
    fric: Vec<Option<Fric>>,
    /// Holding force of each stuck element; the joints' multipliers (warm starts).
    lambda: Vec<f64>,
    mu: Vec<f64>,
    input_j: f64,
    dissipated_j: f64,
}

/// The output samples over the body coordinates.
#[derive(Default)]
struct Samples {
    y: Vec<Vec<f64>>,
    v: Vec<Vec<f64>>,
    /// Body accelerations at the samples' instants.
    a: Vec<Vec<f64>>,
    deflection: Vec<Vec<f64>>,
    force: Vec<Vec<f64>>,
}

/// One element's discrete step force `ḡ` and its slope `∂ḡ/∂Δ⁺` (friction included; a
/// stuck element's holding force `λ`), and its dissipative part.
fn step_force(body: &Body, s: &State, e: usize, d1: f64, h: f64) -> (f64, f64, f64) {
    let l = &body.laws[e];
    let d0 = s.d[e];
    let sf = l.law_step(d0, d1, h);
    let mut fd = sf.dissipative + l.c * (d1 - d0) / h;
    let mut slope = sf.slope + 0.5 * l.k + l.c / h;
    match (s.fric[e], l.friction) {
        (Some(Fric::Stick), _) => fd += s.lambda[e],
        (Some(Fric::Slip(sign)), Some(f)) => {
            let (fv, dfv) = f.sliding((d1 - d0) / h);
            fd += sign * fv;
            slope += sign * dfv / h;
        }
        _ => {}
    }
    (sf.conservative + 0.5 * l.k * (d0 + d1) + fd, slope, fd)
}

/// Newton's method for the step to inputs `u1` on the current active set: `dy` (the
/// displacement over the step, its predictor on entry), the joints' multipliers and the
/// stuck elements' forces; the element rows at the new state.
fn newton(
    body: &Body,
    s: &mut State,
    h: f64,
    u1: &[f64; 2],
    dy: &mut [f64],
) -> Result<Vec<Row>, Error> {
    let n = body.n();
    let nj = s.mu.len();
    let stuck: Vec<usize> = (0..body.laws.len())
        .filter(|&e| s.fric[e] == Some(Fric::Stick))
        .collect();
    let size = n + nj + stuck.len();
    let mut last = f64::INFINITY;
    let y1 = |dy: &[f64]| -> Vec<f64> { s.y.iter().zip(dy).map(|(a, b)| a + b).collect() };
    for _ in 0..MAX_NEWTON {
        let y = y1(dy);
        let er = body.element_rows(&y, u1, true);
        let jr = body.joint_rows(&y, u1, true);
        let mut r = DVector::zeros(size);
        let mut jac = DMatrix::zeros(size, size);
        for i in 0..n {
            r[i] = 2.0 * body.m[i] * (dy[i] - h * s.v[i]) / (h * h) - body.w[i];
            jac[(i, i)] = 2.0 * body.m[i] / (h * h);
        }
        for (e, row) in er.iter().enumerate() {
            let (g, slope, _) = step_force(body, s, e, row.value, h);
            let hold = stuck.iter().position(|&x| x == e).map(|c| n + nj + c);
            for &(i, gi) in s.rows[e].grad.iter().chain(&row.grad) {
                r[i] += 0.5 * gi * g;
                for &(j, gj) in &row.grad {
                    jac[(i, j)] += 0.5 * gi * slope * gj;
                }
                if let Some(c) = hold {
                    jac[(i, c)] += 0.5 * gi;
                }
            }
            for &(i, j, hh) in &row.hess {
                jac[(i, j)] += 0.5 * hh * g;
            }
            if let Some(c) = hold {
                r[c] = row.value - s.d[e];
                for &(j, gj) in &row.grad {
                    jac[(c, j)] += gj;
                }
            }
        }
        for (j, row) in jr.iter().enumerate() {
            r[n + j] = row.value;
            for &(i, gi) in &row.grad {
                r[i] += gi * s.mu[j];
                jac[(i, n + j)] += gi;
                jac[(n + j, i)] += gi;
            }
            for &(a, b, hh) in &row.hess {
                jac[(a, b)] += s.mu[j] * hh;
            }
        }
        let delta = jac.lu().solve(&(-r)).ok_or_else(|| {
            Error::Numerical(format!(
                "the large-motion step equations are singular (time step {h:e} s): the joints \
                 are at a dead point, or stuck friction elements hold the same motion"
            ))
        })?;
        let (mut change, mut span, mut scale) = (0.0f64, 0.0f64, 1e-3f64);
        for i in 0..n {
            dy[i] += delta[i];
            change = change.max(delta[i].abs());
            span = span.max(dy[i].abs());
            scale = scale.max(s.y[i].abs());
        }
        for j in 0..nj {
            s.mu[j] += delta[n + j];
        }
        for (c, &e) in stuck.iter().enumerate() {
            s.lambda[e] += delta[n + nj + c];
        }
        if !change.is_finite() {
            break;
        }
        let floor = 1e-15 * scale;
        let stalled = change >= last && change <= 1e3 * floor;
        last = change;
        if change <= 1e-12 * span + floor || stalled {
            return Ok(body.element_rows(&y1(dy), u1, false));
        }
    }
    Err(Error::Numerical(format!(
        "the large-motion step did not converge in {MAX_NEWTON} Newton iterations (time step \
         {h:e} s)"
    )))
}

/// Stick/slip changes the converged step asks for; whether any was made.
fn update_set(body: &Body, s: &mut State, rows: &[Row], h: f64) -> bool {
    let mut changed = false;
    for (e, l) in body.laws.iter().enumerate() {
        let Some(f) = l.friction else { continue };
        let rate = (rows[e].value - s.d[e]) / h;
        match s.fric[e] {
            Some(Fric::Stick) if s.lambda[e].abs() > f.breakaway => {
                s.fric[e] = Some(Fric::Slip(s.lambda[e].signum()));
                s.lambda[e] = 0.0;
                changed = true;
            }
            Some(Fric::Slip(sign)) if rate * sign < 0.0 => {
                s.fric[e] = Some(Fric::Stick);
                s.lambda[e] = sign * f.sliding(0.0).0;
                changed = true;
            }
            _ => {}
        }
    }
    changed
}

/// Advance from inputs `u0` to `u1`, starting at `t0`.
fn step(
    body: &Body,
    s: &mut State,
    h: f64,
    (u0, u1): ([f64; 2], [f64; 2]),
    t0: f64,
    events: &mut Vec<Event>,
) -> Result<(), Error> {
    let n = body.n();
    let before = s.fric.clone();
    let mut dy: Vec<f64> = s.v.iter().map(|v| h * v).collect();
    let mut rows = newton(body, s, h, &u1, &mut dy)?;
    for _ in 0..MAX_PASSES {
        if !update_set(body, s, &rows, h) {
            break;
        }
        rows = newton(body, s, h, &u1, &mut dy)?;
    }
    // The work of the element forces on the deflection change the bodies' motion along the
    // mean direction does not make (the inputs'), and of the joints' reactions.
    for (e, row) in rows.iter().enumerate() {
        let (g, _, fd) = step_force(body, s, e, row.value, h);
        let along: f64 = s.rows[e]
            .grad
            .iter()
            .chain(&row.grad)
            .map(|&(i, gi)| 0.5 * gi * dy[i])
            .sum();
        s.input_j += g * (row.value - s.d[e] - along);
        s.dissipated_j += fd * (row.value - s.d[e]);
    }
    let y_new: Vec<f64> = s.y.iter().zip(&dy).map(|(a, b)| a + b).collect();
    let jr = body.joint_rows(&y_new, &u1, false);
    for (j, row) in jr.iter().enumerate() {
        let jdy: f64 = row.grad.iter().map(|&(i, g)| g * dy[i]).sum();
        s.input_j -= s.mu[j] * jdy;
    }
    for i in 0..n {
        s.v[i] = 2.0 * dy[i] / h - s.v[i];
    }
    s.y = y_new;
    // The velocities onto the joints' and the stuck elements' conditions.
    let du = [(u1[0] - u0[0]) / h, (u1[1] - u0[1]) / h];
    let target = |r: &Row| -(r.grad_u[0] * du[0] + r.grad_u[1] * du[1]);
    let mut conds: Vec<(&[(usize, f64)], f64)> =
        jr.iter().map(|r| (r.grad.as_slice(), target(r))).collect();
    for (e, r) in rows.iter().enumerate() {
        if s.fric[e] == Some(Fric::Stick) {
            conds.push((r.grad.as_slice(), target(r)));
        }
    }
    if let Some(lost) = project(&body.m, &conds, &mut s.v) {
        s.dissipated_j += lost;
    }
    let d1: Vec<f64> = rows.iter().map(|r| r.value).collect();
    log_events(&body.laws, &s.d, &d1, (&before, &s.fric), t0, h, events);
    s.d = d1;
    s.rows = rows;
    Ok(())
}

/// Integrate the whole record from the exact equilibrium `y0` (deflections `d0`).
pub(super) fn run(
    body: &Body,
    req: &Request,
    y0: Vec<f64>,
    q_static: Vec<f64>,
    d_static: Vec<f64>,
) -> Result<Outcome, Error> {
    let h = req.dt / req.substeps as f64;
    let samples = req.inputs[0].len();
    let u_at = |k: usize, frac: f64| -> [f64; 2] {
        let at = |j: usize| {
            let a = req.inputs[j][k];
            let b = req.inputs[j][(k + 1).min(samples - 1)];
            a + (b - a) * frac
        };
        [at(0), at(1)]
    };
    let u = u_at(0, 0.0);
    let nj = body.joints.as_ref().map_or(0, |g| g.desc.elements.len());
    let mut s = State {
        rows: body.element_rows(&y0, &u, false),
        v: vec![0.0; y0.len()],
        y: y0,
        d: d_static.clone(),
        fric: body
            .laws
            .iter()
            .map(|l| l.friction.map(|_| Fric::Stick))
            .collect(),
        lambda: vec![0.0; body.laws.len()],
        mu: vec![0.0; nj],
        input_j: 0.0,
        dissipated_j: 0.0,
    };
    let start = stored(body, &s.y, &s.v, &s.d);
    let mut out = Samples::default();
    let mut events = Vec::new();
    for k in 0..samples {
        record(body, &s, req, k, &mut out)?;
        if k + 1 == samples {
            break;
        }
        for sub in 0..req.substeps {
            let f = |i: usize| i as f64 / req.substeps as f64;
            let t0 = (k as f64 + f(sub)) * req.dt;
            step(
                body,
                &mut s,
                h,
                (u_at(k, f(sub)), u_at(k, f(sub + 1))),
                t0,
                &mut events,
            )
            .map_err(|e| {
                Error::Numerical(format!(
                    "at t = {t0:.4} s: {e}; the motion may carry the mechanism through a dead \
                     point or beyond what its elements hold (a smaller input?)"
                ))
            })?;
        }
    }
    debounce(&mut events, req.dt);
    let stored_j = stored(body, &s.y, &s.v, &s.d) - start;
    Ok(finish(
        body,
        req,
        out,
        q_static,
        d_static,
        events,
        energy(s.input_j, s.dissipated_j, stored_j),
    ))
}

/// Sample `k`: the state and every element's force at its instant. Fails where the joints'
/// constraint rows are dependent at this configuration (a dead point of the linkage): the
/// accelerations are not defined there, and zeros in their place would be a silent wrong
/// answer.
fn record(body: &Body, s: &State, req: &Request, k: usize, out: &mut Samples) -> Result<(), Error> {
    let (_, ud, _) = input_derivatives(req, k);
    let n = body.n();
    let mut gf = body.w.clone();
    if out.deflection.is_empty() {
        out.deflection = vec![Vec::new(); body.laws.len()];
        out.force = vec![Vec::new(); body.laws.len()];
    }
    for (e, (l, row)) in body.laws.iter().zip(&s.rows).enumerate() {
        let rate: f64 = row.grad.iter().map(|&(i, g)| g * s.v[i]).sum::<f64>()
            + row.grad_u[0] * ud[0]
            + row.grad_u[1] * ud[1];
        let d = s.d[e];
        let mut f = l.elastic(d).0 + l.viscous(d, rate);
        match (s.fric[e], l.friction) {
            (Some(Fric::Stick), _) => f += s.lambda[e],
            (Some(Fric::Slip(sign)), Some(fr)) => f += sign * fr.sliding(rate).0,
            _ => {}
        }
        for &(i, g) in &row.grad {
            gf[i] -= g * f;
        }
        out.deflection[e].push(d);
        out.force[e].push(f);
    }
    // The accelerations the forces give with the joints held: `M a + ∇cᵀ μ = f`,
    // `∇c a = −ẏᵀ ∇²c ẏ` (the joints join bodies, never the ground, so no input terms).
    let jr = body.joint_rows(&s.y, &[0.0, 0.0], true);
    let nj = jr.len();
    let mut kkt = DMatrix::zeros(n + nj, n + nj);
    let mut rhs = DVector::zeros(n + nj);
    for i in 0..n {
        kkt[(i, i)] = body.m[i];
        rhs[i] = gf[i];
    }
    for (j, r) in jr.iter().enumerate() {
        for &(i, g) in &r.grad {
            kkt[(i, n + j)] += g;
            kkt[(n + j, i)] += g;
        }
        rhs[n + j] = -r
            .hess
            .iter()
            .map(|&(a, b, h)| s.v[a] * h * s.v[b])
            .sum::<f64>();
    }
    let undefined = |why: &str| {
        Error::Numerical(format!(
            "at t = {:.4} s: {why}; the motion may carry the mechanism through a dead point \
             (a smaller input?)",
            k as f64 * req.dt
        ))
    };
    let x = kkt.lu().solve(&rhs).ok_or_else(|| {
        undefined("the joints' constraints are dependent, so the accelerations are not defined")
    })?;
    if x.iter().any(|v| !v.is_finite()) {
        return Err(undefined("the accelerations are not finite numbers"));
    }
    out.a.push(x.rows(0, n).iter().copied().collect());
    out.y.push(s.y.clone());
    out.v.push(s.v.clone());
    Ok(())
}

/// The outcome: the model's DOFs from the body coordinates, each site's exact point
/// acceleration from its body's.
fn finish(
    body: &Body,
    req: &Request,
    out: Samples,
    q_static: Vec<f64>,
    d_static: Vec<f64>,
    events: Vec<Event>,
    energy: crate::simulate::Energy,
) -> Outcome {
    let ns = out.y.len();
    let dt = req.dt;
    let acc = &out.a;
    let desc = body.full;
    let mut site_accel: Vec<[Vec<f64>; 2]> = vec![[Vec::new(), Vec::new()]; desc.sites.len()];
    let mut ground: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    for k in 0..ns {
        let (_, _, udd) = input_derivatives(req, k);
        for (axis, g) in ground.iter_mut().enumerate() {
            g.push(udd[axis]);
        }
        for (si, site) in desc.sites.iter().enumerate() {
            let a = site_acceleration(body, site, &out.y[k], &out.v[k], &acc[k], &udd);
            for (axis, v) in a.into_iter().enumerate() {
                site_accel[si][axis].push(v);
            }
        }
    }
    let kept = |series: &[Vec<f64>], minus: &[f64]| -> Vec<Vec<f64>> {
        body.kept
            .iter()
            .enumerate()
            .map(|(c, &i)| series.iter().map(|y| y[i] - minus[c]).collect())
            .collect()
    };
    let zero = vec![0.0; body.kept.len()];
    let deflection = out
        .deflection
        .iter()
        .zip(&d_static)
        .map(|(h, d0)| h.iter().map(|d| d - d0).collect())
        .collect();
    Outcome {
        dt,
        q: kept(&out.y, &q_static),
        qd: kept(&out.v, &zero),
        deflection,
        force: out.force,
        site_accel,
        ground_accel: ground,
        q_static,
        deflection_static: d_static,
        events,
        energy,
    }
}

/// The absolute acceleration of a site: `[ẍ, z̈] + θ̈ R'(θ) d − θ̇² R(θ) d` of its body
/// (`d` its offset from the CG), or the ground's.
fn site_acceleration(
    body: &Body,
    site: &seatdyn_core::Site,
    y: &[f64],
    v: &[f64],
    a: &[f64],
    udd: &[f64],
) -> [f64; 2] {
    let desc = body.full;
    let ground = |axis: usize| -> f64 {
        let c = ground_coefficients(site, axis, udd.len());
        c.iter().zip(udd).map(|(c, a)| c * a).sum()
    };
    let Some(b) = desc.bodies.iter().find(|b| b.name == site.body) else {
        return [ground(0), ground(1)];
    };
    if site.on_ground() {
        return [ground(0), ground(1)];
    }
    let get = |slot: usize, x: &[f64]| b.dofs[slot].map_or(0.0, |i| x[i]);
    let mut out = [get(0, a), get(1, a)];
    if b.dofs[2].is_some() {
        let (sn, cs) = get(2, y).sin_cos();
        let (dx, dz) = (site.position[0] - b.cg[0], site.position[1] - b.cg[1]);
        let (w, al) = (get(2, v), get(2, a));
        out[0] += al * (-sn * dx - cs * dz) - w * w * (cs * dx - sn * dz);
        out[1] += al * (cs * dx - sn * dz) - w * w * (sn * dx + cs * dz);
    }
    out
}
