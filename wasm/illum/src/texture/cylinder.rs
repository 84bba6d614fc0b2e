//! The quarter cylinder of the two "Texture-Mapping: Cylindrical Surface" slides, exactly:
//! the surface `x² + y² = r², x, y ≥ 0, 0 ≤ z ≤ h` with parameters `u = θ ∈ [0, π/2]`,
//! `v = z ∈ [0, h]`, so `x = r·cos u`, `y = r·sin u`, `z = v` (`M_VP`'s surface part), and the
//! texture-surface transformation `M_T: u = s·π/2, v = t·h` with inverse
//! `M_T⁻¹: s = 2u/π, t = v/h`.
//!
//! Numerics over the whole surface, edges included:
//! - The slide recovers `u = cos⁻¹(x/r)`. Near `θ = 0` that loses half the digits: `x/r` is
//!   `1 − θ²/2` and carries a rounding of about 10⁻¹⁶, and `cos⁻¹` stretches an error ε near 1
//!   into about `√(2ε)`, so `θ = 10⁻⁹` comes back as 0 (`cos 10⁻⁹` rounds to exactly 1), and a
//!   point whose `x/r` rounds above 1 gives NaN. `u = atan2(y, x)` uses both coordinates and is
//!   accurate to a rounding or so everywhere on the quarter circle; [`QuarterCylinder::u_acos`]
//!   keeps the slide's form for comparison.
//! - The other way, `cos(π/2)` in floating point is 6·10⁻¹⁷, not 0: the edge `s = 1` would sit
//!   off the plane `x = 0`. The point is computed from the complementary angle instead,
//!   `x = r·sin((1 − s)·π/2)`, `y = r·sin(s·π/2)`; `1 − s` is exact for `s ∈ [½, 1]`, so both
//!   edges come out exactly (`x = 0` at `s = 1`, `y = 0` at `s = 0`) and the small coordinate
//!   keeps its relative precision near either edge.

use super::mapping::TextureSurface;
use crate::error::{check_range, Error};
use glam::DVec3;
use serde::Serialize;
use std::f64::consts::FRAC_PI_2;

/// Largest accepted radius or height.
pub const MAX_SIZE: f64 = 1e12;
/// How far (relative to r, or to h along z) a point may lie off the surface and still count as
/// on it: 10⁻⁶, which admits coordinates printed with six significant digits and rejects any
/// visible offset. Such a point is mapped as its radial projection onto the surface.
pub const ON_SURFACE_TOLERANCE: f64 = 1e-6;

/// The quarter cylinder of radius `r` and height `h`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct QuarterCylinder {
    pub radius: f64,
    pub height: f64,
}

/// A point of the surface with its parameters and texture coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct CylinderMapping {
    pub u: f64,
    pub v: f64,
    pub s: f64,
    pub t: f64,
    pub point: [f64; 3],
}

impl QuarterCylinder {
    /// The cylinder; `radius` and `height` must be finite and in (0, 10¹²].
    pub fn new(radius: f64, height: f64) -> Result<QuarterCylinder, Error> {
        for (name, v) in [("radius", radius), ("height", height)] {
            check_range(name, v, 0.0, MAX_SIZE)?;
            if v <= 0.0 {
                return Err(Error::param(name, format!("must be > 0, got {v}")));
            }
        }
        Ok(QuarterCylinder { radius, height })
    }

    /// `M_T` of the slide: `u = s·π/2`, `v = t·h`.
    pub fn m_t(&self) -> TextureSurface {
        TextureSurface {
            a_u: FRAC_PI_2,
            b_u: 0.0,
            c_u: 0.0,
            a_v: 0.0,
            b_v: self.height,
            c_v: 0.0,
        }
    }

    /// The surface point at parameters `(u, v)`: `(r cos u, r sin u, v)`, with the cosine taken
    /// as the sine of the complement `π/2 − u` above `π/4` so that `u = π/2` gives `x = 0`
    /// exactly. Parameters outside the domain give points of the full cylinder; non-finite ones
    /// read as 0.
    pub fn point(&self, u: f64, v: f64) -> DVec3 {
        // Non-finite parameters read as 0, so the point is always defined.
        let (u, v) = (finite_or_zero(u), finite_or_zero(v));
        let (x, y) = if u > FRAC_PI_2 / 2.0 {
            let c = FRAC_PI_2 - u;
            (c.sin(), c.cos())
        } else {
            (u.cos(), u.sin())
        };
        DVec3::new(self.radius * x, self.radius * y, v)
    }

    /// The outward unit normal at angle `u`: `(cos u, sin u, 0)`.
    pub fn normal(&self, u: f64) -> DVec3 {
        self.point(u, 0.0) / self.radius
    }

    /// Checks that `p` lies on the quarter cylinder (within [`ON_SURFACE_TOLERANCE`]),
    /// naming the violated condition.
    pub fn check_on_surface(&self, p: DVec3) -> Result<(), Error> {
        for (i, c) in p.to_array().iter().enumerate() {
            check_range(&format!("point[{i}]"), *c, -1e300, 1e300)?;
        }
        let (r, h) = (self.radius, self.height);
        let tol_r = ON_SURFACE_TOLERANCE * r;
        let rho = p.x.hypot(p.y);
        if (rho - r).abs() > tol_r {
            return Err(Error::param(
                "point",
                format!(
                    "is not on the cylinder: x² + y² must be r² = {}, but √(x² + y²) = {rho}",
                    r * r
                ),
            ));
        }
        if p.x < -tol_r || p.y < -tol_r {
            return Err(Error::param(
                "point",
                format!(
                    "is not on the quarter cylinder: x, y ≥ 0 is required, got x = {}, y = {}",
                    p.x, p.y
                ),
            ));
        }
        let tol_h = ON_SURFACE_TOLERANCE * h;
        if p.z < -tol_h || p.z > h + tol_h {
            return Err(Error::param(
                "point",
                format!(
                    "is not on the cylinder: 0 ≤ z ≤ h = {h} is required, got z = {}",
                    p.z
                ),
            ));
        }
        Ok(())
    }

    /// `(x, y, z) → (u, v)` of the slide with `u = atan2(y, x)` (see the module comment) and
    /// `v = z`, after [`QuarterCylinder::check_on_surface`]; a point within the tolerance but
    /// off the surface maps as its projection (u clamped to [0, π/2], v to [0, h]).
    pub fn params(&self, p: DVec3) -> Result<(f64, f64), Error> {
        self.check_on_surface(p)?;
        Ok(self.params_unchecked(p))
    }

    fn params_unchecked(&self, p: DVec3) -> (f64, f64) {
        let u = p.y.max(0.0).atan2(p.x.max(0.0)).clamp(0.0, FRAC_PI_2);
        (u, p.z.clamp(0.0, self.height))
    }

    /// The slide's `u = cos⁻¹(x/r)`, naive, for comparison with the atan2 form (the ratio is
    /// clamped into [−1, 1], so rounding above 1 gives 0 rather than NaN).
    pub fn u_acos(&self, p: DVec3) -> f64 {
        (p.x / self.radius).clamp(-1.0, 1.0).acos()
    }

    /// The surface point to texture space: `M_VP⁻¹`'s last step, then `M_T⁻¹`:
    /// `s = 2u/π`, `t = v/h`. `p` is a `DVec3` or an `[x, y, z]` array.
    pub fn to_texture(&self, p: impl Into<DVec3>) -> Result<CylinderMapping, Error> {
        let p = p.into();
        let (u, v) = self.params(p)?;
        Ok(CylinderMapping {
            u,
            v,
            s: (u / FRAC_PI_2).clamp(0.0, 1.0),
            t: (v / self.height).clamp(0.0, 1.0),
            point: p.to_array(),
        })
    }

    /// Texture space to the surface: `M_T` (`u = s·π/2`, `v = t·h`), then the point, computed
    /// from `s` directly as `(r sin((1−s)π/2), r sin(sπ/2), t·h)` (see the module comment).
    /// `s` and `t` must be in [0, 1] (the texture covers the quarter cylinder once).
    pub fn from_texture(&self, s: f64, t: f64) -> Result<CylinderMapping, Error> {
        check_range("st[0]", s, 0.0, 1.0)?;
        check_range("st[1]", t, 0.0, 1.0)?;
        let (u, v) = self.m_t().apply(s, t);
        let x = self.radius * ((1.0 - s) * FRAC_PI_2).sin();
        let y = self.radius * (s * FRAC_PI_2).sin();
        Ok(CylinderMapping {
            u,
            v,
            s,
            t,
            point: [x, y, v],
        })
    }

    /// The nearest intersection of the ray `origin + λ·dir` (λ > 0) with the quarter cylinder,
    /// as `(λ, (u, v))`; `None` when it misses, runs parallel to the axis, or `dir` is zero.
    /// The quadratic `a λ² + b λ + c = 0` in the ray's xy-components is solved in the stable
    /// form `q = −(b + sign(b)·√(b² − 4ac))/2`, `λ = q/a` and `c/q`, so neither root is a
    /// difference of nearly equal numbers; both roots are tried (the inside of the quarter is
    /// visible from some viewpoints).
    pub fn intersect(&self, origin: DVec3, dir: DVec3) -> Option<(f64, (f64, f64))> {
        let a = dir.x * dir.x + dir.y * dir.y;
        if a.is_nan() || a <= 0.0 || !origin.is_finite() || !dir.is_finite() {
            return None;
        }
        let b = 2.0 * (origin.x * dir.x + origin.y * dir.y);
        let c = origin.x * origin.x + origin.y * origin.y - self.radius * self.radius;
        let disc = b * b - 4.0 * a * c;
        if disc < 0.0 {
            return None;
        }
        let q = -0.5 * (b + disc.sqrt().copysign(b));
        let mut roots = [q / a, if q != 0.0 { c / q } else { q / a }];
        roots.sort_by(f64::total_cmp);
        roots.into_iter().find_map(|lambda| {
            if !(lambda > 0.0 && lambda.is_finite()) {
                return None;
            }
            let p = origin + lambda * dir;
            let tol = ON_SURFACE_TOLERANCE * self.radius;
            let inside = p.x >= -tol
                && p.y >= -tol
                && p.z >= -ON_SURFACE_TOLERANCE * self.height
                && p.z <= self.height * (1.0 + ON_SURFACE_TOLERANCE);
            inside.then(|| (lambda, self.params_unchecked(p)))
        })
    }
}

fn finite_or_zero(v: f64) -> f64 {
    if v.is_finite() {
        v
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corners_are_exact() {
        let c = QuarterCylinder::new(2.0, 3.0).unwrap();
        let m = c.from_texture(1.0, 1.0).unwrap();
        assert_eq!(m.point, [0.0, 2.0, 3.0]);
        assert_eq!(m.u, FRAC_PI_2);
        let m = c.from_texture(0.0, 0.0).unwrap();
        assert_eq!(m.point, [2.0, 0.0, 0.0]);
        assert_eq!(c.point(FRAC_PI_2, 1.0), DVec3::new(0.0, 2.0, 1.0));
        let back = c.to_texture(DVec3::new(0.0, 2.0, 3.0)).unwrap();
        assert_eq!((back.s, back.t), (1.0, 1.0));
    }

    #[test]
    fn off_surface_points_are_refused_by_name() {
        let c = QuarterCylinder::new(1.0, 1.0).unwrap();
        for p in [
            DVec3::new(2.0, 0.0, 0.5),
            DVec3::new(-1.0, 0.0, 0.5),
            DVec3::new(0.0, -1.0, 0.5),
            DVec3::new(1.0, 0.0, 1.5),
            DVec3::new(1.0, 0.0, -0.1),
            DVec3::new(f64::NAN, 0.0, 0.0),
        ] {
            let e = c.to_texture(p).unwrap_err().to_string();
            assert!(e.starts_with("point"), "{e}");
        }
        assert!(QuarterCylinder::new(0.0, 1.0).is_err());
        assert!(QuarterCylinder::new(1.0, -1.0).is_err());
        assert!(c.from_texture(1.5, 0.0).is_err());
    }
}
