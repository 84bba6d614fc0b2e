//! Ray-sphere intersection, both ways the slides write it (slides 57 and 58), in f32 and f64.
//!
//! Inserting the ray `P_0 + s·u` into `|P − P_c|² − r² = 0` with `ΔP = P_c − P_0` gives
//! `a·s² − 2b·s + c = 0` with `a = u·u`, `b = u·ΔP`, `c = |ΔP|² − r²` (the slide has `a = 1`).
//!
//! - **Naive** (slide 57): `s = (b ± √(b² − a·c))/a`. When the sphere is small and far away,
//!   `r² ≪ |ΔP|²`, the discriminant is the difference of two nearly equal large numbers and
//!   loses most of its digits — in f32 a unit sphere at distance 10⁴ is hit or missed at random.
//! - **Stable** (slide 58): the same discriminant rewritten as `b² − a·c = a·Δ` with
//!   `Δ = r² − |ΔP − (b/a)·u|²`, the squared distance from the centre to the ray subtracted from
//!   r² — no large numbers cancel. The roots then come from `q = b + sign(b)·√(a·Δ)`: `s₁ = q/a`
//!   and `s₂ = c/q` (the product of the roots is `c/a`), so the root near the origin is not the
//!   difference `b − √(a·Δ)` either.
//!
//! `u` may have any non-zero length; `s` is in units of `u`. Both forms first rescale `u` and
//! `(ΔP, r)` by powers of two (exact: every rounding stays the same, so the naive form keeps its
//! flaws bit for bit), which keeps `a`, `b²` and `|ΔP|²` inside the precision's range for tiny and
//! huge inputs alike.

use super::hit::Hit;
use super::ray::{Ray, Ray64};
use super::real::{Real, Vector};
use crate::error::Error;
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// Which form of the slides computes the roots.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Slide 57: `s = u·ΔP ± √((u·ΔP)² − |ΔP|² + r²)`.
    Naive,
    /// Slide 58: `s = u·ΔP ± √(r² − |ΔP − (u·ΔP)u|²)` with the stable choice of roots.
    #[default]
    Stable,
}

/// The two intersections of the ray's line with the sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereRoots<T> {
    /// The discriminant as the method computes it, in units of length² (`r² − d²` with `d` the
    /// distance from the centre to the line; the naive form gets it by cancellation). Negative:
    /// the line misses. It is `±∞` only where it exceeds the precision's range.
    pub discriminant: T,
    /// Both roots in ascending order (equal for a tangent), `None` when the discriminant is
    /// negative. The line is `P_0 + s·u` for all real `s`, so roots may be negative. A root whose
    /// magnitude exceeds the precision's range is `±∞`.
    pub t: Option<[T; 2]>,
}

/// The roots of the ray's line with the sphere `|P − center| = radius`, by `method`, computed
/// entirely in the precision of `V`.
///
/// Degenerate inputs: a zero direction or a non-positive radius (a point or nothing) has no
/// roots (use [`Sphere::new`] and [`Ray::new`] to reject them with a named error); an origin on
/// the sphere gives a root at (or within rounding of) 0; a tangent ray gives two equal roots;
/// non-finite inputs give no roots.
pub fn roots<V: Vector>(
    center: V,
    radius: V::R,
    ray: &Ray<V>,
    method: Method,
) -> SphereRoots<V::R> {
    let none = SphereRoots {
        discriminant: -<V::R as Real>::INFINITY,
        t: None,
    };
    let zero = <V::R as Real>::ZERO;
    if !(radius > zero && radius.is_finite() && ray.direction.is_finite())
        || ray.direction.max_abs() == zero
    {
        return none;
    }
    let delta_p = center - ray.origin;
    if !delta_p.is_finite() {
        return none;
    }
    // Exact rescaling: û = μ·u and (ΔP̂, r̂) = λ·(ΔP, r), so ŝ = λ·s/μ.
    let mu = V::R::pow2_normalizer(ray.direction.max_abs());
    let lambda = V::R::pow2_normalizer(delta_p.max_abs().max(radius));
    let u = ray.direction * mu;
    let dp = delta_p * lambda;
    let r = radius * lambda;
    let a = u.dot(u);
    let b = u.dot(dp);
    let c = dp.dot(dp) - r * r;
    let (discriminant, s) = match method {
        Method::Naive => {
            // The slide's s = u·ΔP ± √((u·ΔP)² − |ΔP|² + r²), divided through by u·u.
            let disc = b * b - a * c;
            let s = (disc >= zero).then(|| {
                let root = disc.sqrt();
                [(b - root) / a, (b + root) / a]
            });
            (disc / a, s)
        }
        Method::Stable => {
            // Δ = r² − |ΔP − (u·ΔP / u·u)·u|²: the foot of the perpendicular from the centre.
            let foot = dp - u * (b / a);
            let disc = r * r - foot.dot(foot);
            let s = (disc >= zero).then(|| {
                let q = b + b.sign_bit_signum() * (a * disc).sqrt();
                if q == zero {
                    // b = 0 and Δ = 0 make c = 0: a tangent at the origin itself.
                    [zero, zero]
                } else {
                    let (s1, s2) = (q / a, c / q);
                    if s1 <= s2 {
                        [s1, s2]
                    } else {
                        [s2, s1]
                    }
                }
            });
            (disc, s)
        }
    };
    // Undo the rescaling: s = ŝ·μ/λ, Δ = Δ̂/λ².
    SphereRoots {
        discriminant: discriminant / lambda / lambda,
        t: s.map(|[s0, s1]| [s0 * mu / lambda, s1 * mu / lambda]),
    }
}

/// A sphere with centre `P_c` and radius `r`, in f64.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sphere {
    pub center: DVec3,
    pub radius: f64,
}

impl Sphere {
    /// A sphere with a finite centre and a finite radius `> 0`; errors name `center` or
    /// `radius`.
    pub fn new(center: DVec3, radius: f64) -> Result<Sphere, Error> {
        let s = Sphere { center, radius };
        s.validate()?;
        Ok(s)
    }

    /// Checks the fields of a deserialized sphere.
    pub fn validate(&self) -> Result<(), Error> {
        if !self.center.is_finite() {
            return Err(Error::param("center", "must be finite"));
        }
        if !(self.radius > 0.0 && self.radius.is_finite()) {
            return Err(Error::param(
                "radius",
                format!("must be > 0 and finite, got {}", self.radius),
            ));
        }
        Ok(())
    }

    /// The nearest intersection in `(t_min, t_max)` by the stable form, with the outward normal
    /// `(P − P_c)/r` and `uv` = (longitude/2π, colatitude/π) as [`crate::geometry::uv_sphere`]
    /// parametrises the sphere (z is the pole). From inside, the far root is the hit (`front`
    /// false).
    pub fn intersect(&self, ray: &Ray64, t_min: f64, t_max: f64) -> Option<Hit> {
        let [t0, t1] = roots(self.center, self.radius, ray, Method::Stable).t?;
        let t = [t0, t1]
            .into_iter()
            .find(|&t| t > t_min && t < t_max && t.is_finite())?;
        let n = (ray.at(t) - self.center)
            .try_normalize()
            .unwrap_or(-ray.direction.normalize());
        // The point reprojected onto the sphere: accurate to ulps of |P| however far P_0 is.
        let p = self.center + n * self.radius;
        Some(Hit::at_point(ray, t, p, n, 0, Some(sphere_uv(n))))
    }

    /// The interval of the line `P_0 + t·u` inside the solid ball (for CSG): `[t0, t1]` or none.
    pub fn interval(&self, ray: &Ray64) -> Option<[f64; 2]> {
        roots(self.center, self.radius, ray, Method::Stable).t
    }

    /// The outward unit normal at a point on (or near) the surface; at the centre itself,
    /// +z.
    pub fn normal_at(&self, p: DVec3) -> DVec3 {
        (p - self.center).normalize_or(DVec3::Z)
    }

    /// Whether a point lies inside or on the sphere.
    pub fn contains(&self, p: DVec3) -> bool {
        (p - self.center).length_squared() <= self.radius * self.radius
    }
}

/// (longitude/2π ∈ [0, 1), colatitude/π ∈ [0, 1]) of a unit vector, z being the pole. Finite
/// for any finite input (z is clamped to [−1, 1]; the poles and the zero vector get longitude 0).
pub fn sphere_uv(n: DVec3) -> DVec2 {
    let phi = n.y.atan2(n.x);
    let u = (if phi < 0.0 { phi + TAU } else { phi }) / TAU;
    DVec2::new(
        u.min(1.0 - f64::EPSILON / 2.0),
        n.z.clamp(-1.0, 1.0).acos() / PI,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn unit_sphere_from_the_slide() {
        let ray = Ray64::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z).unwrap();
        for m in [Method::Naive, Method::Stable] {
            let r = roots(DVec3::ZERO, 1.0, &ray, m);
            assert_eq!(r.t, Some([4.0, 6.0]));
            assert_eq!(r.discriminant, 1.0);
        }
        // Direction of length 4: t in units of it.
        let ray = Ray64::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z * 4.0).unwrap();
        assert_eq!(
            roots(DVec3::ZERO, 1.0, &ray, Method::Stable).t,
            Some([1.0, 1.5])
        );
        let ray32 = Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z * 0.25).unwrap();
        assert_eq!(
            roots(Vec3::ZERO, 1.0, &ray32, Method::Naive).t,
            Some([16.0, 24.0])
        );
    }

    #[test]
    fn hit_from_outside_and_inside() {
        let s = Sphere::new(DVec3::ZERO, 2.0).unwrap();
        let ray = Ray64::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z).unwrap();
        let h = s.intersect(&ray, 0.0, f64::INFINITY).unwrap();
        assert_eq!(h.t, 3.0);
        assert_eq!(h.normal, -DVec3::Z);
        assert!(h.front);
        assert_eq!(h.uv.unwrap().y, 1.0);
        let inside = Ray64::new(DVec3::ZERO, DVec3::X).unwrap();
        let h = s.intersect(&inside, 0.0, f64::INFINITY).unwrap();
        assert_eq!(h.t, 2.0);
        assert!(!h.front);
        assert!(s.intersect(&ray, 0.0, 3.0).is_none(), "open interval");
        assert!(Sphere::new(DVec3::ZERO, -1.0).is_err());
        assert!(Sphere::new(DVec3::NAN, 1.0).is_err());
    }
}
