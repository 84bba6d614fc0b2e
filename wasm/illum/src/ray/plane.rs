//! The plane `A·x + B·y + C·z + D = 0` of slide 60, with `N = (A, B, C)`: inserting the ray
//! gives `N·(P_0 + s·u) = −D`, so `s = −(D + N·P_0)/(N·u)`.

use super::hit::Hit;
use super::ray::Ray64;
use crate::error::Error;
use glam::{DVec2, DVec3};
use serde::Serialize;

/// A plane `N·P + D = 0` with unit normal `N`; its front side is the one `N` points to.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Plane {
    pub normal: DVec3,
    pub d: f64,
}

/// The numbers of the slide's plane solution for one ray.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PlaneSolution {
    /// `N·u`: negative for a front face, zero for a ray parallel to the plane.
    pub n_dot_u: f64,
    /// `D + N·P_0`: the signed distance of the origin from the plane (times |N| = 1).
    pub numerator: f64,
    /// `s = −(D + N·P_0)/(N·u)`; `None` when the ray is parallel to the plane (`N·u = 0`),
    /// including a ray lying in the plane, which has no isolated intersection point.
    pub s: Option<f64>,
}

impl Plane {
    /// The plane `A·x + B·y + C·z + D = 0`, normalised so `|N| = 1`. A zero or non-finite
    /// `(A, B, C)` or a non-finite `D` is an error naming `normal` or `d`.
    pub fn from_equation(a: f64, b: f64, c: f64, d: f64) -> Result<Plane, Error> {
        let n = DVec3::new(a, b, c);
        if !n.is_finite() {
            return Err(Error::param("normal", "must be finite"));
        }
        if !d.is_finite() {
            return Err(Error::param("d", "must be finite"));
        }
        let len = n.length();
        if !(len > 0.0 && len.is_finite()) {
            return Err(Error::param("normal", "must be a non-zero vector"));
        }
        Ok(Plane {
            normal: n / len,
            d: d / len,
        })
    }

    /// The plane through `point` with front normal `normal` (any non-zero length).
    pub fn from_point_normal(point: DVec3, normal: DVec3) -> Result<Plane, Error> {
        if !point.is_finite() {
            return Err(Error::param("point", "must be finite"));
        }
        let n = normal
            .try_normalize()
            .ok_or_else(|| Error::param("normal", "must be a finite non-zero vector"))?;
        Ok(Plane {
            normal: n,
            d: -n.dot(point),
        })
    }

    /// The slide's solution for `ray`, every intermediate kept for a step trace.
    pub fn solve(&self, ray: &Ray64) -> PlaneSolution {
        let n_dot_u = self.normal.dot(ray.direction);
        let numerator = self.d + self.normal.dot(ray.origin);
        let s = -numerator / n_dot_u;
        PlaneSolution {
            n_dot_u,
            numerator,
            s: (n_dot_u != 0.0 && s.is_finite()).then_some(s),
        }
    }

    /// The hit in `(t_min, t_max)` from either side (`front` tells which); `uv` are the
    /// coordinates along [`Plane::tangents`] from the plane's point nearest the world origin.
    pub fn intersect(&self, ray: &Ray64, t_min: f64, t_max: f64) -> Option<Hit> {
        let s = self.solve(ray).s?;
        if !(s > t_min && s < t_max) {
            return None;
        }
        let p = self.project(ray.at(s));
        let (t1, t2) = self.tangents();
        let q = p + self.normal * self.d;
        Some(Hit::at_point(
            ray,
            s,
            p,
            self.normal,
            0,
            Some(DVec2::new(q.dot(t1), q.dot(t2))),
        ))
    }

    /// The point of the plane nearest to `p`: `p − (N·p + D)·N`.
    pub fn project(&self, p: DVec3) -> DVec3 {
        p - self.normal * (self.normal.dot(p) + self.d)
    }

    /// Two unit tangents with `t1 × t2 = N`.
    pub fn tangents(&self) -> (DVec3, DVec3) {
        let (t1, t2) = self.normal.any_orthonormal_pair();
        if t1.cross(t2).dot(self.normal) > 0.0 {
            (t1, t2)
        } else {
            (t2, t1)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slide_formula_and_parallel_rays() {
        // z = 2, i.e. 0x + 0y + 1z − 2 = 0, scaled by 3 to check the normalisation.
        let p = Plane::from_equation(0.0, 0.0, 3.0, -6.0).unwrap();
        let ray = Ray64::new(DVec3::new(1.0, 1.0, 0.0), DVec3::new(0.0, 0.0, 0.5)).unwrap();
        let sol = p.solve(&ray);
        assert_eq!(sol.s, Some(4.0));
        assert_eq!(sol.numerator, -2.0);
        let h = p.intersect(&ray, 0.0, f64::INFINITY).unwrap();
        assert_eq!(h.point, DVec3::new(1.0, 1.0, 2.0));
        assert!(!h.front, "the ray comes from below, N points up");
        // Parallel, in the plane or not: no hit.
        let par = Ray64::new(DVec3::new(0.0, 0.0, 2.0), DVec3::X).unwrap();
        assert_eq!(p.solve(&par).s, None);
        assert!(p
            .intersect(&par, f64::NEG_INFINITY, f64::INFINITY)
            .is_none());
        assert!(Plane::from_equation(0.0, 0.0, 0.0, 1.0).is_err());
        assert!(Plane::from_point_normal(DVec3::ZERO, DVec3::ZERO).is_err());
        let (t1, t2) = p.tangents();
        assert!((t1.cross(t2) - p.normal).length() < 1e-15);
    }
}
