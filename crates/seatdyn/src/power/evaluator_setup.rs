//! The evaluator's set-up, once per problem: which DOFs the varying parameters touch, the
//! statics condensed onto them, and the per-frequency condensed systems.

use super::*;

/// The DOFs the varying parameters touch (`s`, kept) and the others (`h`, condensed).
pub(super) struct Partition<'a> {
    pub(super) s_dofs: &'a [usize],
    pub(super) h_dofs: &'a [usize],
}

impl Partition<'_> {
    pub(super) fn local(&self, i: usize) -> Option<usize> {
        self.s_dofs.iter().position(|x| *x == i)
    }
}

/// The DOFs touched by what changes (`s`, condensed onto) and the rest (`h`, condensed
/// out), with every varying mass as `(local s DOF, parameter)`: a body's mass on its
/// translations, its inertia on its rotation, a carried mass on its carrier's translations.
pub(super) fn touched_dofs(
    desc: &ModelDescription,
    varying: &[usize],
) -> (Vec<usize>, Vec<usize>, Vec<(usize, usize)>) {
    let n = desc.n_dof();
    let is_var = |i: Option<usize>| i.is_some_and(|i| varying.contains(&i));
    let mut in_s = vec![false; n];
    for e in &desc.elements {
        if is_var(e.stiffness()) || is_var(e.damping()) {
            for (i, _) in &e.dof_row {
                in_s[*i] = true;
            }
        }
    }
    let mut var_masses = Vec::new();
    for b in &desc.bodies {
        for (slot, d) in b.dofs.iter().enumerate() {
            let param = if slot < 2 { Some(b.mass) } else { b.inertia };
            if let (Some(d), true) = (d, is_var(param)) {
                in_s[*d] = true;
                var_masses.push((*d, param.unwrap()));
            }
        }
    }
    // A varying carried mass acts on its carrier's translations.
    for c in desc.carried.iter().filter(|c| is_var(Some(c.mass))) {
        let Some(bi) = c.carrier else { continue };
        for d in desc.bodies[bi].dofs[..2].iter().flatten() {
            in_s[*d] = true;
            var_masses.push((*d, c.mass));
        }
    }
    let s_dofs: Vec<usize> = (0..n).filter(|i| in_s[*i]).collect();
    let h_dofs: Vec<usize> = (0..n).filter(|i| !in_s[*i]).collect();
    let local = |i: usize| s_dofs.iter().position(|x| *x == i).unwrap();
    let var_masses = var_masses.into_iter().map(|(d, p)| (local(d), p)).collect();
    (s_dofs, h_dofs, var_masses)
}

/// The elements whose stiffness or damping varies, with their rows on the local `s` DOFs.
pub(super) fn var_elements(
    desc: &ModelDescription,
    varying: &[usize],
    s_dofs: &[usize],
) -> Vec<VarElement> {
    let is_var = |i: Option<usize>| i.is_some_and(|i| varying.contains(&i));
    let local = |i: usize| s_dofs.iter().position(|x| *x == i).unwrap();
    desc.elements
        .iter()
        .filter(|e| is_var(e.stiffness()) || is_var(e.damping()))
        .map(|e| VarElement {
            name: e.name.clone(),
            k: e.stiffness(),
            c: e.damping(),
            rs: e.dof_row.iter().map(|(i, c)| (local(*i), *c)).collect(),
            s: [e.input_row[0], e.input_row[1]],
        })
        .collect()
}

/// The static problem `K q = F_gravity` of the fixed part, condensed on the kept DOFs.
pub(super) fn condensed_statics(
    desc: &ModelDescription,
    fixed: &ModelDescription,
    sys: &LinearSystem,
    pfix: &[f64],
    part: &Partition,
    var_masses: &[(usize, usize)],
) -> Statics {
    let (s_dofs, h_dofs) = (part.s_dofs, part.h_dofs);
    let (ns, nh) = (s_dofs.len(), h_dofs.len());
    let kf = &sys.k;
    // Varying masses were zeroed in `pfix`; their weight is added per evaluation.
    let grav = fixed.gravity_load(pfix, G);
    let pick = |rows: &[usize], cols: &[usize]| {
        DMatrix::from_fn(rows.len(), cols.len(), |i, j| kf[(rows[i], cols[j])])
    };
    let (kss, ksh, khs, khh) = (
        pick(s_dofs, s_dofs),
        pick(s_dofs, h_dofs),
        pick(h_dofs, s_dofs),
        pick(h_dofs, h_dofs),
    );
    let fs = nalgebra::DVector::from_fn(ns, |i, _| grav[s_dofs[i]]);
    let fh = nalgebra::DVector::from_fn(nh, |i, _| grav[h_dofs[i]]);
    let (t, g) = if nh > 0 {
        let lu = khh.lu();
        (
            lu.solve(&khs)
                .unwrap_or_else(|| DMatrix::from_element(nh, ns, f64::NAN)),
            lu.solve(&fh)
                .unwrap_or_else(|| nalgebra::DVector::from_element(nh, f64::NAN)),
        )
    } else {
        (DMatrix::zeros(0, ns), nalgebra::DVector::zeros(0))
    };
    let kred = &kss - &ksh * &t;
    let fred = &fs - &ksh * &g;
    let mass_z = var_masses
        .iter()
        .map(|&(d, _)| (desc.dofs[s_dofs[d]].kind == seatdyn_core::DofKind::Z).then_some(d))
        .collect();
    Statics {
        kred: kred.transpose().iter().copied().collect(),
        fred: fred.iter().copied().collect(),
        mass_z,
    }
}

/// The condensed dynamic stiffness, load and counted-damper rows at one frequency.
pub(super) fn freq_data(
    sys: &LinearSystem,
    f: f64,
    part: &Partition,
    chosen: &[&Element],
    counted: &[Counted],
    base: &[f64],
    opts: &PowerOptions,
) -> FreqData {
    let (s_dofs, h_dofs) = (part.s_dofs, part.h_dofs);
    let (ns, nh, n) = (s_dofs.len(), h_dofs.len(), sys.n);
    let local = |i: usize| part.local(i);
    let w = 2.0 * PI * f;
    let z = sys.dynamic_stiffness(w);
    let fl = DMatrix::from_fn(n, 2, |i, j| C64::new(sys.fk[(i, j)], w * sys.fc[(i, j)]));
    let pick = |rows: &[usize], cols: &[usize], m: &DMatrix<C64>| {
        DMatrix::from_fn(rows.len(), cols.len(), |i, j| m[(rows[i], cols[j])])
    };
    let zss = pick(s_dofs, s_dofs, &z);
    let zsh = pick(s_dofs, h_dofs, &z);
    let zhs = pick(h_dofs, s_dofs, &z);
    let zhh = pick(h_dofs, h_dofs, &z);
    let fs = pick(s_dofs, &[0, 1], &fl);
    let fh = pick(h_dofs, &[0, 1], &fl);
    let (t, g) = if nh > 0 {
        let lu = zhh.lu();
        (
            lu.solve(&zhs)
                .unwrap_or_else(|| DMatrix::from_element(nh, ns, C64::new(f64::NAN, f64::NAN))),
            lu.solve(&fh)
                .unwrap_or_else(|| DMatrix::from_element(nh, 2, C64::new(f64::NAN, f64::NAN))),
        )
    } else {
        (DMatrix::zeros(0, ns), DMatrix::zeros(0, 2))
    };
    let zred = &zss - &zsh * &t;
    let fred = &fs - &zsh * &g;
    let mut d0 = Vec::new();
    let mut d1 = Vec::new();
    let mut wsq = Vec::new();
    for (e, cnt) in chosen.iter().zip(counted) {
        let mut rh = vec![0.0; nh];
        let mut rsv = vec![C64::new(0.0, 0.0); ns];
        for (i, c) in &e.dof_row {
            match local(*i) {
                Some(l) => rsv[l] += C64::new(*c, 0.0),
                None => rh[h_dofs.iter().position(|x| x == i).unwrap()] += *c,
            }
        }
        let s = &e.input_row;
        let mut a0 = [C64::new(s[0], 0.0), C64::new(s[1], 0.0)];
        for (hi, r) in rh.iter().enumerate() {
            if *r != 0.0 {
                a0[0] += g[(hi, 0)] * *r;
                a0[1] += g[(hi, 1)] * *r;
                for l in 0..ns {
                    rsv[l] -= t[(hi, l)] * *r;
                }
            }
        }
        d0.push(a0);
        d1.extend(rsv);
        wsq.push(weight_squared(cnt.class, f));
    }
    let nv = ns + 2;
    let mut quad = vec![C64::new(0.0, 0.0); nv * nv];
    for (k, cnt) in counted.iter().enumerate() {
        if cnt.varying {
            continue;
        }
        let weight = base[cnt.c] * wsq[k];
        let dt: Vec<C64> = d1[k * ns..(k + 1) * ns]
            .iter()
            .copied()
            .chain(d0[k])
            .collect();
        for i in 0..nv {
            let ci = dt[i].conj() * weight;
            for j in 0..nv {
                quad[i * nv + j] += ci * dt[j];
            }
        }
    }
    FreqData {
        w,
        amp: opts.amplitude.displacement(w),
        zred: zred.transpose().iter().copied().collect(), // row-major
        fred: fred.transpose().iter().copied().collect(),
        d0,
        d1,
        wsq,
        quad,
    }
}
