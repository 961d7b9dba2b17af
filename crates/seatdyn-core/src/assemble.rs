//! Numeric assembly of the element table: M, C, K, f_c and the gravity load for a parameter
//! vector (the dense matrices; `sparse` has the sparse K and C of large models).

use crate::{Matrices, ModelDescription};
use nalgebra::DMatrix;

impl ModelDescription {
    /// Translational mass on each body's x and z DOFs: its own plus what it carries.
    pub(crate) fn translational_mass(&self, bi: usize, p: &[f64]) -> f64 {
        let own = p[self.bodies[bi].mass];
        self.carried
            .iter()
            .filter(|c| c.carrier == Some(bi))
            .fold(own, |m, c| m + p[c.mass])
    }

    /// Mass matrix for parameter vector `p`: diagonal (DOFs sit at the CGs), or `Tᵀ M T`
    /// of the bodies' diagonal mass matrix for a model with ideal joints.
    pub fn mass_matrix(&self, p: &[f64]) -> DMatrix<f64> {
        let full = self.body_masses(p);
        match &self.reduction {
            None => DMatrix::from_diagonal(&nalgebra::DVector::from_vec(full)),
            Some(r) => {
                let n = self.n_dof();
                let mut m = DMatrix::zeros(n, n);
                for (i, row) in r.t.iter().enumerate() {
                    for &(a, ta) in row {
                        for &(b, tb) in row {
                            m[(a, b)] += full[i] * (ta * tb);
                        }
                    }
                }
                m
            }
        }
    }

    /// The diagonal of the bodies' mass matrix, over the body coordinates (the DOFs, or
    /// the reduction's `full_dofs`).
    pub(crate) fn body_masses(&self, p: &[f64]) -> Vec<f64> {
        let n = self
            .reduction
            .as_ref()
            .map_or(self.n_dof(), |r| r.full_dofs.len());
        let mut m = vec![0.0; n];
        for (bi, b) in self.bodies.iter().enumerate() {
            for (slot, dof) in b.dofs.iter().enumerate() {
                if let Some(i) = dof {
                    m[*i] = if slot < 2 {
                        self.translational_mass(bi, p)
                    } else {
                        b.inertia.map_or(0.0, |j| p[j])
                    };
                }
            }
        }
        m
    }

    /// Assemble M, C, K, f_c from the element table for parameter vector `p`.
    ///
    /// One element between two point masses assembles `k r rᵀ` with `r = [1, −1]`:
    ///
    /// ```
    /// use seatdyn_core::*;
    /// let param = |name: &str, role, default| Param {
    ///     name: name.into(), field: name.into(), role, default, part: "p".into(),
    ///     part_role: PartRole::Occupant, description: String::new() };
    /// let body = |name: &str, dofs| Body { name: name.into(), part: "p".into(),
    ///     part_role: PartRole::Occupant, cg: [0.0; 2], mass: 0, inertia: None, dofs };
    /// let dof = |name: &str, body: &str| Dof { name: name.into(), body: body.into(),
    ///     kind: DofKind::Z };
    /// let d = ModelDescription {
    ///     name: "two".into(), description: String::new(), source: String::new(),
    ///     dofs: vec![dof("z1", "a"), dof("z2", "b")],
    ///     params: vec![param("m", ParamRole::Mass, 2.0),
    ///                  param("k", ParamRole::TranslationalStiffness, 100.0)],
    ///     bodies: vec![body("a", [None, Some(0), None]), body("b", [None, Some(1), None])],
    ///     elements: vec![Element { name: "s".into(), group: "s".into(), part: "p".into(),
    ///         part_role: PartRole::Occupant, kind: ElementKind::Translational,
    ///         axis: [0.0, 1.0], weighting: WeightingClass::Wk,
    ///         dof_row: vec![(0, 1.0), (1, -1.0)], input_row: vec![0.0, 0.0],
    ///         bodies: ["a".into(), "b".into()], ends: [[0.0; 2]; 2], line: Line::World,
    ///         normal: false, law: Law::linear(Some(1), None) }],
    ///     points: vec![], sites: vec![], limits: vec![], design: vec![], carried: vec![],
    ///     gravity: false, operating_point: None, reduction: None,
    ///     inputs: ModelInput::defaults() };
    /// let m = d.matrices(&d.defaults());
    /// assert_eq!((m.k[(0, 0)], m.k[(0, 1)], m.k[(1, 1)]), (100.0, -100.0, 100.0));
    /// assert_eq!(m.m[(1, 1)], 2.0);
    /// assert_eq!(m.f_c.ncols(), 4); // x0, z0, ẋ0, ż0
    /// ```
    pub fn matrices(&self, p: &[f64]) -> Matrices {
        let n = self.n_dof();
        let mut k = DMatrix::zeros(n, n);
        let mut c = DMatrix::zeros(n, n);
        for e in &self.elements {
            let ke = e.stiffness().map_or(0.0, |i| p[i]);
            let ce = e.damping().map_or(0.0, |i| p[i]);
            for &(i, ri) in &e.dof_row {
                for &(j, rj) in &e.dof_row {
                    // ke * (ri * rj): the same rounding for (i, j) and (j, i), so K and C
                    // are exactly symmetric.
                    let rr = ri * rj;
                    k[(i, j)] += ke * rr;
                    c[(i, j)] += ce * rr;
                }
            }
        }
        if let Some(op) = &self.operating_point {
            k += &op.k_geo;
        }
        Matrices {
            m: self.mass_matrix(p),
            c,
            k,
            f_c: self.input_matrix(p),
        }
    }

    /// `f_c` at `p` alone (`n × 2m`, [`Matrices::f_c`]), without the `n²` K and C: the
    /// element rows' input coefficients, the force inputs' rows and, at a linearised
    /// operating point, the geometric input terms.
    pub fn input_matrix(&self, p: &[f64]) -> DMatrix<f64> {
        let n = self.n_dof();
        let ni = self.n_inputs();
        let mut f_c = DMatrix::zeros(n, 2 * ni);
        for e in &self.elements {
            let ke = e.stiffness().map_or(0.0, |i| p[i]);
            let ce = e.damping().map_or(0.0, |i| p[i]);
            for &(i, ri) in &e.dof_row {
                for (col, s) in e.input_row.iter().enumerate() {
                    f_c[(i, col)] -= ke * ri * s;
                    f_c[(i, col + ni)] -= ce * ri * s;
                }
            }
        }
        for (j, u) in self.inputs.iter().enumerate() {
            for &(i, v) in &u.force_row {
                f_c[(i, j)] += v;
            }
        }
        if let Some(op) = &self.operating_point {
            // The geometric input terms are solved for the displacement columns the
            // operating point was linearised with.
            for i in 0..n {
                for col in 0..op.f_geo.ncols().min(f_c.ncols()) {
                    f_c[(i, col)] += op.f_geo[(i, col)];
                }
            }
        }
        f_c
    }

    /// Generalised gravity load (N, N m) for gravitational acceleration `g` acting in −z
    /// (`Tᵀ` of the bodies' weights for a model with ideal joints).
    pub fn gravity_load(&self, p: &[f64], g: f64) -> Vec<f64> {
        let n = self
            .reduction
            .as_ref()
            .map_or(self.n_dof(), |r| r.full_dofs.len());
        let mut f = vec![0.0; n];
        for (bi, b) in self.bodies.iter().enumerate() {
            if let Some(iz) = b.dofs[1] {
                f[iz] -= self.translational_mass(bi, p) * g;
            }
        }
        match &self.reduction {
            None => f,
            Some(r) => {
                let mut out = vec![0.0; self.n_dof()];
                for (i, row) in r.t.iter().enumerate() {
                    for &(a, ta) in row {
                        out[a] += ta * f[i];
                    }
                }
                out
            }
        }
    }
}
