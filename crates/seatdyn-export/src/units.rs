//! SI units of the exported quantities and of every matrix entry, as text (`N/m`,
//! `N m s/rad`, `1/s^2`). An entry's unit is its row quantity over its column quantity; the
//! spelling follows the core's parameter units (`kg m^2`, `N m/rad`).

use seatdyn_core::DofKind;

/// Exponents of kg, m, s and rad.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Dim([i8; 4]);

const FORCE: Dim = Dim([1, 1, -2, 0]);

impl Dim {
    pub fn over(self, o: Dim) -> Dim {
        let mut d = self.0;
        for (a, b) in d.iter_mut().zip(o.0) {
            *a -= b;
        }
        Dim(d)
    }

    pub fn per_second(self, k: i8) -> Dim {
        let mut d = self.0;
        d[2] -= k;
        Dim(d)
    }

    /// Rendered with `N` where a force is in it (`N s/m` rather than `kg/s`).
    pub fn render(self) -> String {
        let mut d = self.0;
        let mut num: Vec<String> = Vec::new();
        let mut den: Vec<String> = Vec::new();
        if d[0] >= 1 && d[2] <= -1 {
            num.push("N".into());
            d = Dim(d).over(FORCE).0;
        }
        for (e, sym) in d.iter().zip(["kg", "m", "s", "rad"]) {
            let token = |k: i8| {
                if k == 1 {
                    sym.to_string()
                } else {
                    format!("{sym}^{k}")
                }
            };
            match e.cmp(&0) {
                std::cmp::Ordering::Greater => num.push(token(*e)),
                std::cmp::Ordering::Less => den.push(token(-e)),
                std::cmp::Ordering::Equal => {}
            }
        }
        let top = if num.is_empty() {
            "1".to_string()
        } else {
            num.join(" ")
        };
        match den.len() {
            0 => top,
            1 => format!("{top}/{}", den[0]),
            _ => format!("{top}/({})", den.join(" ")),
        }
    }
}

/// A DOF's displacement: m or rad.
pub fn dof_dim(kind: DofKind) -> Dim {
    match kind {
        DofKind::Theta => Dim([0, 0, 0, 1]),
        _ => Dim([0, 1, 0, 0]),
    }
}

/// The generalised force of a DOF's equation: N or N m.
fn force_dim(kind: DofKind) -> Dim {
    match kind {
        DofKind::Theta => Dim([1, 2, -2, 0]),
        _ => FORCE,
    }
}

pub fn dof(kind: DofKind) -> &'static str {
    match kind {
        DofKind::Theta => "rad",
        _ => "m",
    }
}

pub fn dof_rate(kind: DofKind) -> &'static str {
    match kind {
        DofKind::Theta => "rad/s",
        _ => "m/s",
    }
}

/// The four inputs x0, z0 (m) and their rates (m/s).
pub fn input_dim(col: usize) -> Dim {
    Dim([0, 1, -(col as i8 / 2), 0])
}

/// A state: DOF displacement (index < n) or rate.
pub fn state_dim(kinds: &[DofKind], i: usize) -> Dim {
    let n = kinds.len();
    dof_dim(kinds[i % n]).per_second((i / n) as i8)
}

/// Unit of an entry of M, C, K (`col` a DOF) or f_c (`col` an input) in row `row`.
pub fn matrix_entry(matrix: &str, row: DofKind, col: Option<DofKind>, input: usize) -> String {
    let f = force_dim(row);
    match (matrix, col) {
        // Rotations count as plain numbers in inertia, as in `kg m^2`.
        ("M", Some(c)) => {
            let mut d = f.over(dof_dim(c).per_second(2)).0;
            d[3] = 0;
            Dim(d).render()
        }
        ("C", Some(c)) => f.over(dof_dim(c).per_second(1)).render(),
        (_, Some(c)) => f.over(dof_dim(c)).render(),
        (_, None) => f.over(input_dim(input)).render(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use DofKind::{Theta, X, Z};

    #[test]
    fn entry_units_read_as_engineers_write_them() {
        assert_eq!(matrix_entry("K", X, Some(Z), 0), "N/m");
        assert_eq!(matrix_entry("K", Theta, Some(Theta), 0), "N m/rad");
        assert_eq!(matrix_entry("K", Theta, Some(X), 0), "N");
        assert_eq!(matrix_entry("C", Z, Some(Z), 0), "N s/m");
        assert_eq!(matrix_entry("C", Theta, Some(Theta), 0), "N m s/rad");
        assert_eq!(matrix_entry("M", Theta, Some(Theta), 0), "kg m^2");
        assert_eq!(matrix_entry("M", Z, Some(Z), 0), "kg");
        assert_eq!(matrix_entry("f_c", Z, None, 1), "N/m");
        assert_eq!(matrix_entry("f_c", Theta, None, 3), "N s");
        let k = [X, Theta];
        // A = d(state)/dt over state: upper block 1/s, lower 1/s^2 or mixed.
        assert_eq!(
            state_dim(&k, 2)
                .per_second(1)
                .over(state_dim(&k, 0))
                .render(),
            "1/s^2"
        );
        assert_eq!(
            state_dim(&k, 3)
                .per_second(1)
                .over(state_dim(&k, 0))
                .render(),
            "rad/(m s^2)"
        );
        assert_eq!(state_dim(&k, 0).over(state_dim(&k, 0)).render(), "1");
    }
}
