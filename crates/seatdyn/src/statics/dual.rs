//! Hyper-dual numbers `a + b ε₁ + c ε₂ + d ε₁ε₂` (ε₁² = ε₂² = 0): forward-mode
//! differentiation that gives a function's value, its two directional first derivatives and
//! the mixed second derivative exactly (to rounding), with no step size to choose.

use std::ops::{Add, Mul, Neg, Sub};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hd {
    pub a: f64,
    pub b: f64,
    pub c: f64,
    pub d: f64,
}

impl Hd {
    /// A constant.
    pub const fn k(a: f64) -> Hd {
        Hd {
            a,
            b: 0.0,
            c: 0.0,
            d: 0.0,
        }
    }

    /// The variable `a` seeded in direction ε₁ (`e1`) and/or ε₂ (`e2`).
    pub fn var(a: f64, e1: bool, e2: bool) -> Hd {
        Hd {
            a,
            b: if e1 { 1.0 } else { 0.0 },
            c: if e2 { 1.0 } else { 0.0 },
            d: 0.0,
        }
    }

    /// Apply a scalar function with value `f`, first derivative `f1` and second `f2` at `a`.
    fn chain(self, f: f64, f1: f64, f2: f64) -> Hd {
        Hd {
            a: f,
            b: f1 * self.b,
            c: f1 * self.c,
            d: f1 * self.d + f2 * self.b * self.c,
        }
    }

    pub fn sin(self) -> Hd {
        let (s, c) = self.a.sin_cos();
        self.chain(s, c, -s)
    }

    pub fn cos(self) -> Hd {
        let (s, c) = self.a.sin_cos();
        self.chain(c, -s, -c)
    }

    pub fn recip(self) -> Hd {
        let r = 1.0 / self.a;
        self.chain(r, -r * r, 2.0 * r * r * r)
    }

    pub fn sqrt(self) -> Hd {
        let r = self.a.sqrt();
        self.chain(r, 0.5 / r, -0.25 / (r * self.a))
    }
}

impl Add for Hd {
    type Output = Hd;
    fn add(self, o: Hd) -> Hd {
        Hd {
            a: self.a + o.a,
            b: self.b + o.b,
            c: self.c + o.c,
            d: self.d + o.d,
        }
    }
}

impl Sub for Hd {
    type Output = Hd;
    fn sub(self, o: Hd) -> Hd {
        Hd {
            a: self.a - o.a,
            b: self.b - o.b,
            c: self.c - o.c,
            d: self.d - o.d,
        }
    }
}

impl Neg for Hd {
    type Output = Hd;
    fn neg(self) -> Hd {
        Hd {
            a: -self.a,
            b: -self.b,
            c: -self.c,
            d: -self.d,
        }
    }
}

impl Mul for Hd {
    type Output = Hd;
    fn mul(self, o: Hd) -> Hd {
        Hd {
            a: self.a * o.a,
            b: self.a * o.b + self.b * o.a,
            c: self.a * o.c + self.c * o.a,
            d: self.a * o.d + self.b * o.c + self.c * o.b + self.d * o.a,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_of_a_composite_match_the_closed_form() {
        // f(x, y) = sin(x y) + sqrt(x): ∂f/∂x = y cos(xy) + 1/(2√x), ∂²f/∂x∂y = cos(xy) − xy sin(xy).
        let (x0, y0) = (0.7, 1.3);
        let (x, y) = (Hd::var(x0, true, false), Hd::var(y0, false, true));
        let f = (x * y).sin() + x.sqrt();
        let xy = x0 * y0;
        assert!((f.a - (xy.sin() + x0.sqrt())).abs() < 1e-15);
        assert!((f.b - (y0 * xy.cos() + 0.5 / x0.sqrt())).abs() < 1e-15);
        assert!((f.c - x0 * xy.cos()).abs() < 1e-15);
        assert!((f.d - (xy.cos() - xy * xy.sin())).abs() < 1e-15);
        // Second derivative in one direction: ∂²√x/∂x² = −1/(4 x^1.5).
        let x = Hd::var(x0, true, true);
        assert!((x.sqrt().d + 0.25 / x0.powf(1.5)).abs() < 1e-15);
    }
}
