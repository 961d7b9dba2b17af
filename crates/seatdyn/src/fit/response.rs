//! A model's biodynamic curve and its exact Jacobian with respect to parameters.
//!
//! The DOF response to vertical floor motion solves `Z q = b`, `Z = K − ω²M + iωC`,
//! `b = (f_k + iω f_c) u`. Every matrix is linear in each stiffness, damping and mass, so
//! `dq/dp = −Z⁻¹ (dZ/dp q − db/dp)` is exact; for an element with stiffness `k` (damping
//! `c`), `dZ/dk q − db/dk = r Δ` (`iω r Δ`), `r` its DOF row and `Δ = r·q + s·u` its
//! deflection, and for a mass `dZ/dm q = −ω² dM/dm q`. One LU per frequency serves the
//! response and every parameter's sensitivity. The quantities are those of
//! [`crate::power::biodynamic::biodynamics`] (the tests hold them equal), for the rigid floor
//! moving vertically.

use super::Quantity;
use crate::error::{Error, Result};
use crate::power::small_lu::SmallLu;
use crate::system::{LinearSystem, C64};
use nalgebra::DMatrix;
use seatdyn_core::{ElementKind, ModelDescription, PartRole, Site, SiteTag};
use std::f64::consts::PI;

/// A linear functional of the DOF response: `row · q + constant`.
#[derive(Clone, Debug)]
struct Lin {
    row: Vec<(usize, f64)>,
    constant: C64,
}

impl Lin {
    fn at(&self, q: &[C64]) -> C64 {
        self.row.iter().map(|&(i, c)| q[i] * c).sum::<C64>() + self.constant
    }
    fn slope(&self, dq: &[C64]) -> C64 {
        self.row.iter().map(|&(i, c)| dq[i] * c).sum()
    }
}

/// Vertical (`axis = 1`) or fore-aft motion of a site under unit vertical floor motion.
fn site_lin(site: &Site, axis: usize) -> Lin {
    if site.on_ground() {
        let r = if axis == 0 {
            &site.input_x
        } else {
            &site.input_z
        };
        let c = if r.is_empty() {
            if axis == 1 {
                1.0
            } else {
                0.0
            }
        } else {
            r.get(1).copied().unwrap_or(0.0)
        };
        return Lin {
            row: Vec::new(),
            constant: C64::new(c, 0.0),
        };
    }
    let row = if axis == 0 { &site.x_row } else { &site.z_row };
    Lin {
        row: row.clone(),
        constant: C64::new(0.0, 0.0),
    }
}

/// How one parameter enters the matrices.
#[derive(Clone, Debug)]
struct Link {
    /// Elements whose stiffness (`false`) or damping (`true`) it is.
    elements: Vec<(usize, bool)>,
    /// `dM/dp` for a mass or inertia.
    dm: Option<DMatrix<f64>>,
    /// An occupant mass carried rigidly by the seat pan (it adds to the seat-pan force).
    carried: bool,
}

/// A model's curve of one [`Quantity`]: what it measures, resolved from the spec's sites.
#[derive(Clone, Debug)]
pub struct Probe {
    desc: ModelDescription,
    quantity: Quantity,
    seat: Lin,
    head: Option<Lin>,
    /// The seat-pan contacts (element indices).
    contacts: Vec<usize>,
    /// Parameters of occupant masses the seat pan carries rigidly.
    carried: Vec<usize>,
}

/// The response and its derivatives at each frequency: `jac[j][k] = dH_j / dp_k`.
#[derive(Clone, Debug)]
pub struct Sensitive {
    pub value: Vec<C64>,
    pub jac: Vec<Vec<C64>>,
}

impl Probe {
    /// The probe of `quantity` on `desc`: refused, naming the missing site, when the spec
    /// tags no seat pan (or no head, for a transmissibility to the head).
    pub fn new(desc: &ModelDescription, quantity: Quantity) -> Result<Probe> {
        if desc.operating_point.is_some() {
            return Err(Error::Invalid(format!(
                "model `{}` is linearised about its loaded equilibrium, whose stiffness \
                 moves with the parameters; compare and fit it about the drawn reference \
                 (without --gravity or `gravity: true`)",
                desc.name
            )));
        }
        let desc = desc.rigid_axes();
        let seat = desc
            .site(SiteTag::SeatPan)
            .filter(|s| !s.groups.is_empty())
            .ok_or_else(|| crate::power::biodynamic::no_seat_pan(&desc.name))?;
        let head = match quantity {
            Quantity::Stht { head_axis } => Some(
                desc.site(SiteTag::Head)
                    .map(|h| site_lin(h, head_axis))
                    .ok_or_else(|| crate::power::biodynamic::no_head(&desc.name))?,
            ),
            _ => None,
        };
        let contacts = (0..desc.elements.len())
            .filter(|&i| {
                let e = &desc.elements[i];
                e.kind == ElementKind::Translational && seat.groups.contains(&e.group)
            })
            .collect();
        let carrier = desc.bodies.iter().position(|b| b.name == seat.body);
        let carried = desc
            .carried
            .iter()
            .filter(|c| c.part_role == PartRole::Occupant && c.carrier == carrier)
            .map(|c| c.mass)
            .collect();
        Ok(Probe {
            seat: site_lin(seat, 1),
            head,
            contacts,
            carried,
            quantity,
            desc,
        })
    }

    pub fn quantity(&self) -> Quantity {
        self.quantity
    }

    fn link(&self, k: usize) -> Link {
        let d = &self.desc;
        let mut elements = Vec::new();
        for (i, e) in d.elements.iter().enumerate() {
            if e.stiffness() == Some(k) {
                elements.push((i, false));
            }
            if e.damping() == Some(k) {
                elements.push((i, true));
            }
        }
        let role = d.params[k].role;
        let dm = (!(role.is_stiffness() || role.is_damping())).then(|| {
            let mut unit = vec![0.0; d.params.len()];
            unit[k] = 1.0;
            d.mass_matrix(&unit)
        });
        Link {
            elements,
            dm,
            carried: self.carried.contains(&k),
        }
    }

    /// The curve at parameters `p` on `freq_hz`.
    pub fn response(&self, p: &[f64], freq_hz: &[f64]) -> Result<Vec<C64>> {
        Ok(self.evaluate(p, freq_hz, &[])?.value)
    }

    /// The curve and its exact derivatives with respect to the parameters `vary`
    /// (indices into the model's parameters).
    pub fn sensitive(&self, p: &[f64], freq_hz: &[f64], vary: &[usize]) -> Result<Sensitive> {
        self.evaluate(p, freq_hz, vary)
    }

    fn evaluate(&self, p: &[f64], freq_hz: &[f64], vary: &[usize]) -> Result<Sensitive> {
        let sys = LinearSystem::new(&self.desc, p);
        let links: Vec<Link> = vary.iter().map(|&k| self.link(k)).collect();
        let n = sys.n;
        let u = [C64::new(0.0, 0.0), C64::new(1.0, 0.0)];
        let mut out = Sensitive {
            value: Vec::with_capacity(freq_hz.len()),
            jac: Vec::with_capacity(freq_hz.len()),
        };
        for &f in freq_hz {
            let w = 2.0 * PI * f;
            let mut z = Vec::with_capacity(n * n);
            for i in 0..n {
                for j in 0..n {
                    z.push(C64::new(
                        sys.k[(i, j)] - w * w * sys.m[(i, j)],
                        w * sys.c[(i, j)],
                    ));
                }
            }
            let lu = SmallLu::new(z, n);
            let b = sys.load(w, &u);
            let q = lu.solve(b.as_slice());
            let dq: Vec<Vec<C64>> = links
                .iter()
                .map(|l| lu.solve(&self.rhs(l, &q, w)))
                .collect();
            let (h, dh) = self.quantity_at(p, w, &q, &dq, &links, vary);
            if !(h.re.is_finite() && h.im.is_finite()) || dh.iter().any(|d| !d.norm().is_finite()) {
                return Err(Error::Numerical(format!(
                    "model `{}`: the response at {f} Hz is not defined at these parameters \
                     (singular dynamic stiffness, or no seat-pan motion to divide by)",
                    self.desc.name
                )));
            }
            out.value.push(h);
            out.jac.push(dh);
        }
        Ok(out)
    }

    /// `−(dZ/dp q − db/dp)` for one parameter.
    fn rhs(&self, l: &Link, q: &[C64], w: f64) -> Vec<C64> {
        let n = q.len();
        let mut r = vec![C64::new(0.0, 0.0); n];
        let u = [0.0, 1.0];
        for &(ei, damping) in &l.elements {
            let e = &self.desc.elements[ei];
            let mut delta: C64 = e.dof_row.iter().map(|&(i, c)| q[i] * c).sum();
            delta += e.input_row.iter().zip(&u).map(|(s, u)| s * u).sum::<f64>();
            let scale = if damping {
                C64::new(0.0, w) * delta
            } else {
                delta
            };
            for &(i, c) in &e.dof_row {
                r[i] -= scale * c;
            }
        }
        if let Some(dm) = &l.dm {
            for i in 0..n {
                let s: C64 = (0..n).map(|j| q[j] * dm[(i, j)]).sum();
                r[i] += s * (w * w);
            }
        }
        r
    }

    /// The seat-pan force on the occupant (vertical) and its derivatives.
    fn force(
        &self,
        p: &[f64],
        w: f64,
        q: &[C64],
        dq: &[Vec<C64>],
        links: &[Link],
        vary: &[usize],
    ) -> (C64, Vec<C64>) {
        let acc = -w * w;
        let s = self.seat.at(q);
        let carried: f64 = self.carried.iter().map(|&k| p[k]).sum();
        let mut f = s * (carried * acc);
        let mut df: Vec<C64> = dq
            .iter()
            .zip(links)
            .map(|(d, l)| {
                let own = if l.carried {
                    s * acc
                } else {
                    C64::new(0.0, 0.0)
                };
                own + self.seat.slope(d) * (carried * acc)
            })
            .collect();
        for &ci in &self.contacts {
            let e = &self.desc.elements[ci];
            let ax = e.axis[1];
            let z = C64::new(
                e.stiffness().map_or(0.0, |i| p[i]),
                w * e.damping().map_or(0.0, |i| p[i]),
            );
            let delta: C64 = e.dof_row.iter().map(|&(i, c)| q[i] * c).sum::<C64>() + e.input_row[1];
            f -= z * delta * ax;
            for (k, d) in dq.iter().enumerate() {
                let dd: C64 = e.dof_row.iter().map(|&(i, c)| d[i] * c).sum();
                let mut dz = C64::new(0.0, 0.0);
                if e.stiffness() == Some(vary[k]) {
                    dz += 1.0;
                }
                if e.damping() == Some(vary[k]) {
                    dz += C64::new(0.0, w);
                }
                df[k] -= (dz * delta + z * dd) * ax;
            }
        }
        (f, df)
    }

    /// The quantity and its derivatives from the DOF response and its sensitivities.
    fn quantity_at(
        &self,
        p: &[f64],
        w: f64,
        q: &[C64],
        dq: &[Vec<C64>],
        links: &[Link],
        vary: &[usize],
    ) -> (C64, Vec<C64>) {
        let s = self.seat.at(q);
        let ds: Vec<C64> = dq.iter().map(|d| self.seat.slope(d)).collect();
        // H = N / (scale · s): dH = (dN − H scale ds) / (scale s).
        let ratio = |num: C64, dnum: Vec<C64>, scale: C64| {
            let h = num / (scale * s);
            let dh = dnum
                .iter()
                .zip(&ds)
                .map(|(dn, dsk)| (dn - h * scale * dsk) / (scale * s))
                .collect();
            (h, dh)
        };
        match self.quantity {
            Quantity::SeatTransmissibility => (s, ds),
            Quantity::Stht { .. } => {
                let head = self.head.as_ref().expect("checked in Probe::new");
                let dn = dq.iter().map(|d| head.slope(d)).collect();
                ratio(head.at(q), dn, C64::new(1.0, 0.0))
            }
            Quantity::ApparentMass => {
                let (f, df) = self.force(p, w, q, dq, links, vary);
                ratio(f, df, C64::new(-w * w, 0.0))
            }
            Quantity::Impedance => {
                let (f, df) = self.force(p, w, q, dq, links, vary);
                ratio(f, df, C64::new(0.0, w))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::power::biodynamic::biodynamics;

    fn grid() -> Vec<f64> {
        (1..=40).map(|i| 0.5 * i as f64).collect()
    }

    /// The probe's curves are `seatdyn bio`'s (computed there by another formulation:
    /// motion relative to the quasi-static response, nalgebra's LU).
    #[test]
    fn curves_equal_the_biodynamics_module() {
        for d in [
            seatdyn_models::case1_21::description(),
            seatdyn_models::case3_21::description(),
            seatdyn_models::boileau_rakheja4_cushions::description(),
        ] {
            let p = d.defaults();
            let f = grid();
            let b = biodynamics(&d, &p, &f).unwrap();
            let st = b.stht.as_ref().unwrap();
            let cases = [
                (Quantity::ApparentMass, &b.apparent_mass_seat[1]),
                (Quantity::Impedance, &b.impedance_seat[1]),
                (Quantity::Stht { head_axis: 1 }, &st[1][1]),
                (Quantity::Stht { head_axis: 0 }, &st[0][1]),
            ];
            for (qty, want) in cases {
                let got = Probe::new(&d, qty).unwrap().response(&p, &f).unwrap();
                for (g, w) in got.iter().zip(want.iter()) {
                    assert!(
                        (g - w).norm() <= 1e-9 * w.norm().max(1e-3),
                        "{qty:?} {g} {w}"
                    );
                }
            }
            // Seat transmissibility: apparent mass over floor / at seat.
            let t = Probe::new(&d, Quantity::SeatTransmissibility)
                .unwrap()
                .response(&p, &f)
                .unwrap();
            for j in 0..f.len() {
                let want = b.apparent_mass[1][j] / b.apparent_mass_seat[1][j];
                assert!((t[j] - want).norm() < 1e-9, "{} {want}", t[j]);
            }
        }
    }

    /// The exact Jacobian against central differences, for stiffness, damping and mass
    /// parameters of occupant and seat, on every quantity.
    #[test]
    fn jacobian_matches_central_differences() {
        let d = seatdyn_models::case2_21::description();
        let p = d.defaults();
        let names = ["K_v1", "C_v2", "K_4", "C_r3", "m4", "K_cv1", "C_cv2", "m1"];
        let vary: Vec<usize> = names.iter().map(|n| d.param_index(n).unwrap()).collect();
        let f = [0.7, 3.1, 5.0, 11.0];
        for (qty, _) in Quantity::ALL {
            let probe = Probe::new(&d, qty).unwrap();
            let s = probe.sensitive(&p, &f, &vary).unwrap();
            for (k, &pk) in vary.iter().enumerate() {
                let h = 1e-5 * p[pk];
                let (mut a, mut b) = (p.clone(), p.clone());
                a[pk] += h;
                b[pk] -= h;
                let ra = probe.response(&a, &f).unwrap();
                let rb = probe.response(&b, &f).unwrap();
                for j in 0..f.len() {
                    let fd = (ra[j] - rb[j]) / (2.0 * h);
                    let ex = s.jac[j][k];
                    let scale = s.value[j].norm() / p[pk];
                    assert!(
                        (fd - ex).norm() <= 1e-6 * scale + 1e-7 * fd.norm(),
                        "{qty:?} {} at {} Hz: exact {ex}, differences {fd}",
                        names[k],
                        f[j]
                    );
                }
            }
        }
    }

    #[test]
    fn a_model_without_a_head_is_refused_for_stht() {
        let mut d = seatdyn_models::case1_21::description();
        d.sites.retain(|s| s.tag != SiteTag::Head);
        let e = Probe::new(&d, Quantity::Stht { head_axis: 1 }).unwrap_err();
        assert!(e.to_string().contains("tags no head"), "{e}");
        assert!(Probe::new(&d, Quantity::ApparentMass).is_ok());
    }
}
