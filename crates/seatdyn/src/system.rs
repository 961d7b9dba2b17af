//! The linear system `M q̈ + C q̇ + K q = f_c X0` at given parameters, and its state space
//! (thesis eq. 3.5–3.7).

use nalgebra::{Complex, DMatrix, DVector};
use seatdyn_core::ModelDescription;

pub type C64 = Complex<f64>;

/// Numeric matrices of one model at one parameter vector (SI).
#[derive(Clone, Debug)]
pub struct LinearSystem {
    pub n: usize,
    pub m: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub k: DMatrix<f64>,
    /// Columns of `f_c` multiplying the inputs (x0, z0 by default).
    pub fk: DMatrix<f64>,
    /// Columns of `f_c` multiplying their rates (ẋ0, ż0 by default).
    pub fc: DMatrix<f64>,
}

impl LinearSystem {
    pub fn new(desc: &ModelDescription, p: &[f64]) -> Self {
        let mats = desc.matrices(p);
        let ni = desc.n_inputs();
        LinearSystem {
            n: desc.n_dof(),
            fk: mats.f_c.columns(0, ni).into_owned(),
            fc: mats.f_c.columns(ni, ni).into_owned(),
            m: mats.m,
            c: mats.c,
            k: mats.k,
        }
    }

    /// Dynamic stiffness `Z(ω) = K − ω² M + iω C`.
    pub fn dynamic_stiffness(&self, w: f64) -> DMatrix<C64> {
        DMatrix::from_fn(self.n, self.n, |i, j| {
            C64::new(self.k[(i, j)] - w * w * self.m[(i, j)], w * self.c[(i, j)])
        })
    }

    /// Number of inputs `m`.
    pub fn n_inputs(&self) -> usize {
        self.fk.ncols()
    }

    /// Generalised force for input amplitudes `u` (complex; `[x0, z0]` by default; missing
    /// ones are zero): `(f_k + iω f_c) u`.
    pub fn load(&self, w: f64, u: &[C64]) -> DVector<C64> {
        let m = self.n_inputs().min(u.len());
        DVector::from_fn(self.n, |i, _| {
            (0..m)
                .map(|j| C64::new(self.fk[(i, j)], w * self.fc[(i, j)]) * u[j])
                .sum()
        })
    }

    /// Steady-state complex DOF amplitudes by a direct solve at `ω` (robust reference path).
    pub fn solve(&self, w: f64, u: &[C64]) -> Option<DVector<C64>> {
        self.dynamic_stiffness(w).lu().solve(&self.load(w, u))
    }

    /// State space of eq. 3.5: `A = [[0, I], [−M⁻¹K, −M⁻¹C]]`, `B = [[0], [M⁻¹ f_c]]`.
    pub fn state_space(&self) -> StateSpace {
        let n = self.n;
        let (a, minv) = self.state_matrix_and_minv();
        let ni = self.n_inputs();
        let mut b = DMatrix::zeros(2 * n, 2 * ni);
        b.view_mut((n, 0), (n, ni)).copy_from(&(&minv * &self.fk));
        b.view_mut((n, ni), (n, ni)).copy_from(&(&minv * &self.fc));
        StateSpace { n, a, b, minv }
    }

    /// The state matrix `A` of [`Self::state_space`] alone (the modal set-up needs no `B`).
    pub fn state_matrix(&self) -> DMatrix<f64> {
        self.state_matrix_and_minv().0
    }

    fn state_matrix_and_minv(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = self.n;
        let diagonal = (0..n).all(|j| (0..n).all(|i| i == j || self.m[(i, j)] == 0.0));
        // A diagonal M (DOFs at the CGs) inverts entry by entry: the bits of the LU inverse
        // (pivots m_ii, one division each) without its 2n triangular solves. Up to 4 × 4
        // nalgebra inverts by cofactors (other bits), so those keep its path.
        let minv = if n > 4 && diagonal && (0..n).all(|i| self.m[(i, i)] != 0.0) {
            DMatrix::from_fn(n, n, |i, j| if i == j { 1.0 / self.m[(i, i)] } else { 0.0 })
        } else {
            self.m
                .clone()
                .try_inverse()
                .expect("M is positive definite: the loader and validation refuse non-positive masses and inertias, and a reduction Tᵀ M T keeps it so")
        };
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n)).copy_from(&(-&minv * &self.k));
        a.view_mut((n, n), (n, n)).copy_from(&(-&minv * &self.c));
        (a, minv)
    }

    /// The state space with the floor displacements as its only inputs (what FMI tools,
    /// `control.ss` and Simulink expect to drive): `x = [q; v]`, `v = q̇ − G u`,
    /// `G = M⁻¹ f_c,rate`, so that `ẋ = A x + B u` with the same `A` as
    /// [`LinearSystem::state_space`] and `B = [[G], [M⁻¹ (f_c,disp − C G)]]`. The floor's
    /// velocity, which eq. 3.5 takes as a separate input, is absorbed into the state:
    /// driving `u` alone gives the frequency response exactly, where eq. 3.5 driven by
    /// `z0` alone (its rate left at zero) is silently wrong. `v = q̇` whenever the floor
    /// is still.
    pub fn floor_state_space(&self) -> FloorStateSpace {
        let ss = self.state_space();
        let n = self.n;
        let g = &ss.minv * &self.fc;
        let lower = &ss.minv * (&self.fk - &self.c * &g);
        let ni = self.n_inputs();
        let mut b = DMatrix::zeros(2 * n, ni);
        b.view_mut((0, 0), (n, ni)).copy_from(&g);
        b.view_mut((n, 0), (n, ni)).copy_from(&lower);
        FloorStateSpace {
            n,
            a: ss.a,
            b,
            rate_gain: g,
        }
    }
}

/// `ẋ = A x + B u`, `x = [q; q̇ − G u]`, `u` = the floor displacements (`x0, z0` or the
/// model's named inputs): [`LinearSystem::floor_state_space`].
#[derive(Clone, Debug)]
pub struct FloorStateSpace {
    pub n: usize,
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    /// `G = M⁻¹ f_c,rate` (n × inputs): `q̇ = v + G u`.
    pub rate_gain: DMatrix<f64>,
}

impl FloorStateSpace {
    /// Output matrices `(C, D)` so that `out = C x + D u` for outputs given as rows over the
    /// DOFs: displacements read `q` (`D = 0`), velocities `v + G u` (`D = r G`).
    /// Accelerations need `u̇` and are not a proper output of displacement inputs: `None`.
    pub fn outputs(
        &self,
        rows: &[DVector<f64>],
        q: Quantity,
    ) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
        let n = self.n;
        let ni = self.b.ncols();
        let mut c = DMatrix::zeros(rows.len(), 2 * n);
        let mut d = DMatrix::zeros(rows.len(), ni);
        for (i, r) in rows.iter().enumerate() {
            match q {
                Quantity::Displacement => c.view_mut((i, 0), (1, n)).copy_from(&r.transpose()),
                Quantity::Velocity => {
                    c.view_mut((i, n), (1, n)).copy_from(&r.transpose());
                    d.row_mut(i).copy_from(&(r.transpose() * &self.rate_gain));
                }
                Quantity::Acceleration => return None,
            }
        }
        Some((c, d))
    }
}

/// What a state-space output measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Displacement,
    Velocity,
    Acceleration,
}

/// `ẏ = A y + B X0`, `y = [q, q̇]`, `X0 = [x0, z0, ẋ0, ż0]`.
#[derive(Clone, Debug)]
pub struct StateSpace {
    pub n: usize,
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    minv: DMatrix<f64>,
}

impl StateSpace {
    /// Output matrices `(C, D)` so that `out = C y + D X0` for outputs given as rows over
    /// the DOFs (a DOF is a unit row; a point is its `x_row`/`z_row`).
    pub fn outputs(
        &self,
        sys: &LinearSystem,
        rows: &[DVector<f64>],
        q: Quantity,
    ) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = self.n;
        let mut c = DMatrix::zeros(rows.len(), 2 * n);
        let ni = sys.n_inputs();
        let mut d = DMatrix::zeros(rows.len(), 2 * ni);
        for (i, r) in rows.iter().enumerate() {
            match q {
                Quantity::Displacement => c.view_mut((i, 0), (1, n)).copy_from(&r.transpose()),
                Quantity::Velocity => c.view_mut((i, n), (1, n)).copy_from(&r.transpose()),
                Quantity::Acceleration => {
                    // q̈ = −M⁻¹K q − M⁻¹C q̇ + M⁻¹ f_c X0
                    let lower = self.a.rows(n, n);
                    c.row_mut(i).copy_from(&(r.transpose() * lower));
                    let fk = r.transpose() * &self.minv * &sys.fk;
                    let fc = r.transpose() * &self.minv * &sys.fc;
                    d.view_mut((i, 0), (1, ni)).copy_from(&fk);
                    d.view_mut((i, ni), (1, ni)).copy_from(&fc);
                }
            }
        }
        (c, d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The entry-by-entry inverse of a diagonal M gives the bits of nalgebra's LU inverse,
    /// and so the same state matrix (case3-21's M is diagonal).
    #[test]
    fn diagonal_mass_inverts_to_the_lu_bits() {
        let d = seatdyn_models::case3_21::description();
        let sys = LinearSystem::new(&d, &d.defaults());
        let n = sys.n;
        assert!((0..n).all(|j| (0..n).all(|i| i == j || sys.m[(i, j)] == 0.0)));
        let (_, minv) = sys.state_matrix_and_minv();
        let lu = sys.m.clone().try_inverse().unwrap();
        assert!(minv
            .iter()
            .zip(lu.iter())
            .all(|(a, b)| a.to_bits() == b.to_bits()));
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n)).copy_from(&(-&lu * &sys.k));
        a.view_mut((n, n), (n, n)).copy_from(&(-&lu * &sys.c));
        assert!(sys
            .state_matrix()
            .iter()
            .zip(a.iter())
            .all(|(p, q)| p.to_bits() == q.to_bits()));
    }
}
