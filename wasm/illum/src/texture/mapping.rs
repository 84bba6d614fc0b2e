//! The texture-surface transformation `M_T` of "Texture Mapping: Transformation":
//! `u = a_u·s + b_u·t + c_u`, `v = a_v·s + b_v·t + c_v`, and its inverse `M_T⁻¹`, which inverse
//! scanning applies after `M_VP⁻¹` has taken a pixel back to the surface.

use crate::error::{check_range, Error};
use serde::{Deserialize, Serialize};

/// Largest accepted |coefficient| of `M_T`.
pub const MAX_COEFFICIENT: f64 = 1e12;

/// `M_T` by its six coefficients, named as on the slide.
/// Missing coefficients in JSON take the identity's values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct TextureSurface {
    pub a_u: f64,
    pub b_u: f64,
    pub c_u: f64,
    pub a_v: f64,
    pub b_v: f64,
    pub c_v: f64,
}

impl Default for TextureSurface {
    /// The identity `u = s`, `v = t`.
    fn default() -> Self {
        TextureSurface {
            a_u: 1.0,
            b_u: 0.0,
            c_u: 0.0,
            a_v: 0.0,
            b_v: 1.0,
            c_v: 0.0,
        }
    }
}

impl TextureSurface {
    /// Checks that every coefficient is finite and at most [`MAX_COEFFICIENT`] in magnitude,
    /// naming it (`m_t.b_v`) otherwise.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, v) in [
            ("a_u", self.a_u),
            ("b_u", self.b_u),
            ("c_u", self.c_u),
            ("a_v", self.a_v),
            ("b_v", self.b_v),
            ("c_v", self.c_v),
        ] {
            check_range(&format!("m_t.{name}"), v, -MAX_COEFFICIENT, MAX_COEFFICIENT)?;
        }
        Ok(())
    }

    /// `(u, v) = M_T(s, t)`.
    pub fn apply(&self, s: f64, t: f64) -> (f64, f64) {
        (
            self.a_u * s + self.b_u * t + self.c_u,
            self.a_v * s + self.b_v * t + self.c_v,
        )
    }

    /// `det = a_u·b_v − b_u·a_v`, as a difference of products with one rounding (Kahan's
    /// algorithm with a fused multiply-add), so a nearly singular map keeps the digits the naive
    /// form cancels away.
    pub fn determinant(&self) -> f64 {
        difference_of_products(self.a_u, self.b_v, self.b_u, self.a_v)
    }

    /// The naive determinant `a_u·b_v − b_u·a_v` (two roundings, then a cancelling
    /// subtraction), kept beside the stable one for comparison.
    pub fn determinant_naive(&self) -> f64 {
        self.a_u * self.b_v - self.b_u * self.a_v
    }

    /// `M_T⁻¹` as a map of the same form: `s = a'_u·u + b'_u·v + c'_u`, `t = …`. A singular map
    /// (determinant zero, or below 10⁻¹⁴ of `|a_u·b_v| + |b_u·a_v|`, where it is rounding
    /// noise) has no inverse: an error naming `m_t`.
    pub fn inverse(&self) -> Result<TextureSurface, Error> {
        self.validate()?;
        let det = self.determinant();
        let scale = (self.a_u * self.b_v).abs() + (self.b_u * self.a_v).abs();
        if det == 0.0 || det.abs() <= 1e-14 * scale || !det.is_finite() {
            return Err(Error::param(
                "m_t",
                format!("is singular (a_u·b_v − b_u·a_v = {det:e}): (s, t) cannot be recovered"),
            ));
        }
        let inv = 1.0 / det;
        // Cramer's rule on [a_u b_u; a_v b_v]·(s, t) = (u − c_u, v − c_v).
        Ok(TextureSurface {
            a_u: self.b_v * inv,
            b_u: -self.b_u * inv,
            c_u: -difference_of_products(self.b_v, self.c_u, self.b_u, self.c_v) * inv,
            a_v: -self.a_v * inv,
            b_v: self.a_u * inv,
            c_v: difference_of_products(self.a_v, self.c_u, self.a_u, self.c_v) * inv,
        })
    }
}

/// `a·b − c·d` with about one rounding: `w = c·d` is rounded, its rounding error recovered
/// exactly by a fused multiply-add and added back (Kahan's difference of products).
pub fn difference_of_products(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let w = c * d;
    let e = (-c).mul_add(d, w); // w − c·d exactly: the rounding error of w
    let f = a.mul_add(b, -w);
    f + e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_by_hand() {
        // u = 2s + t + 3, v = s − t: det = −3; s = (u + v − 3)/3, t = (u − 2v − 3)/3.
        let m = TextureSurface {
            a_u: 2.0,
            b_u: 1.0,
            c_u: 3.0,
            a_v: 1.0,
            b_v: -1.0,
            c_v: 0.0,
        };
        let i = m.inverse().unwrap();
        for (u, v) in [(0.0, 0.0), (3.0, 0.0), (1.5, -2.25)] {
            let (s, t) = i.apply(u, v);
            assert!((s - (u + v - 3.0) / 3.0).abs() < 1e-15);
            assert!((t - (u - 2.0 * v - 3.0) / 3.0).abs() < 1e-15);
        }
    }

    #[test]
    fn near_singular_determinant_keeps_its_digits() {
        // a_u b_v = (1 + 2⁻²⁷)², b_u a_v = 1 + 2⁻²⁶: the exact difference is 2⁻⁵⁴, which the
        // naive form loses entirely (the product rounds to 1 + 2⁻²⁶).
        let e = 2f64.powi(-27);
        let m = TextureSurface {
            a_u: 1.0 + e,
            b_u: 1.0 + 2.0 * e,
            c_u: 0.0,
            a_v: 1.0,
            b_v: 1.0 + e,
            c_v: 0.0,
        };
        assert_eq!(m.determinant(), 2f64.powi(-54));
        assert_eq!(m.determinant_naive(), 0.0);
        // Relative to its terms it is rounding noise: no inverse.
        assert!(m.inverse().unwrap_err().to_string().starts_with("m_t: "));
        let z = TextureSurface {
            a_u: 1.0,
            b_u: 2.0,
            c_u: 0.0,
            a_v: 2.0,
            b_v: 4.0,
            c_v: 1.0,
        };
        assert!(z.inverse().is_err());
        let bad = TextureSurface {
            c_v: f64::NAN,
            ..TextureSurface::default()
        };
        assert!(bad
            .inverse()
            .unwrap_err()
            .to_string()
            .starts_with("m_t.c_v"));
    }
}
