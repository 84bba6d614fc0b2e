//! The ray of slide 56: `P = P_0 + s·u`, in f32 ([`Ray32`]) and f64 ([`Ray64`]).
//!
//! The slide takes `u` of unit length; here `u` may have any non-zero length and every `t` (the
//! slide's `s`) is measured in units of the given `u`, so a shadow feeler `P + s·(L − P)` keeps its
//! meaning "0 < s < 1 is between P and L" without normalising.

use super::real::Vector;
use crate::error::Error;
use glam::{DVec3, Vec3};

/// A ray `origin + t·direction`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray<V> {
    /// `P_0`.
    pub origin: V,
    /// `u`, of any non-zero length.
    pub direction: V,
}

/// A ray in f32, for interactive hot loops.
pub type Ray32 = Ray<Vec3>;
/// A ray in f64, for [`super::Shape`], solvers and references.
pub type Ray64 = Ray<DVec3>;

impl<V: Vector> Ray<V> {
    /// A ray from finite `origin` along a finite, non-zero `direction`; anything else is an error
    /// naming `origin` or `direction`.
    pub fn new(origin: V, direction: V) -> Result<Self, Error> {
        if !origin.is_finite() {
            return Err(Error::param("origin", "must be finite"));
        }
        if !direction.is_finite() {
            return Err(Error::param("direction", "must be finite"));
        }
        if direction.max_abs() == <V::R as super::real::Real>::ZERO {
            return Err(Error::param("direction", "must be a non-zero vector"));
        }
        Ok(Ray { origin, direction })
    }

    /// The point `P_0 + t·u`.
    pub fn at(&self, t: V::R) -> V {
        self.origin + self.direction * t
    }
}

impl Ray64 {
    /// The same ray rounded to f32 (components beyond the f32 range become infinite, which the
    /// f32 routines treat as no hit).
    pub fn to_f32(&self) -> Ray32 {
        Ray {
            origin: self.origin.as_vec3(),
            direction: self.direction.as_vec3(),
        }
    }
}

impl Ray32 {
    /// The same ray in f64 (exact).
    pub fn to_f64(&self) -> Ray64 {
        Ray {
            origin: self.origin.as_dvec3(),
            direction: self.direction.as_dvec3(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_names_the_bad_field() {
        let e = Ray64::new(DVec3::ZERO, DVec3::ZERO).unwrap_err();
        assert_eq!(e.to_string(), "direction: must be a non-zero vector");
        let e = Ray32::new(Vec3::NAN, Vec3::X).unwrap_err();
        assert!(e.to_string().starts_with("origin"));
        assert!(Ray64::new(DVec3::ZERO, DVec3::new(0.0, f64::INFINITY, 0.0)).is_err());
        // Tiny but non-zero directions are rays.
        let r = Ray64::new(DVec3::ONE, DVec3::new(0.0, 0.0, 1e-300)).unwrap();
        assert_eq!(r.at(1e300), DVec3::new(1.0, 1.0, 2.0));
    }
}
