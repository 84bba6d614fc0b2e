//! The bounding sphere of slides 59–60: "use bounding sphere to eliminate easy cases". A ray
//! that misses it misses everything inside, so the faces inside need no test at all.

use super::ray::Ray64;
use super::sphere::{roots, Method};
use glam::DVec3;
use serde::Serialize;

/// A sphere that contains a set of points.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BoundingSphere {
    pub center: DVec3,
    pub radius: f64,
}

/// The unit roundoff of f64.
const U: f64 = f64::EPSILON / 2.0;

impl BoundingSphere {
    /// A sphere around `points`: centred on their bounding box, with the largest distance from
    /// that centre as radius (slightly enlarged so rounding never leaves a point outside). Not
    /// the smallest sphere, but never more than √3 times its radius, and found in one pass.
    /// `None` for no points or a non-finite one.
    pub fn from_points(points: &[DVec3]) -> Option<BoundingSphere> {
        if points.is_empty() || points.iter().any(|p| !p.is_finite()) {
            return None;
        }
        let (lo, hi) = points.iter().fold((points[0], points[0]), |(lo, hi), p| {
            (lo.min(*p), hi.max(*p))
        });
        let center = (lo + hi) * 0.5;
        let r = points
            .iter()
            .map(|p| p.distance(center))
            .fold(0.0, f64::max);
        Some(BoundingSphere {
            center,
            radius: r * (1.0 + 8.0 * U) + 8.0 * U * center.abs().max_element(),
        })
    }

    /// Whether the ray may meet the sphere inside `(t_min, t_max)`. Conservative: the stable
    /// discriminant `r² − |ΔP − (u·ΔP)u|²` is accepted down to the rounding it can carry
    /// (relative to `|ΔP|`), and the root interval is widened likewise, so a ray grazing the
    /// contents is never rejected by rounding. A ray whose origin is inside always passes.
    pub fn hits(&self, ray: &Ray64, t_min: f64, t_max: f64) -> bool {
        let dp = self.center - ray.origin;
        let reach = dp.length() + self.radius;
        // Rounding of the foot of the perpendicular is below a few u·|ΔP|: test a sphere that
        // much larger.
        let grown = self.radius + 16.0 * U * reach;
        let Some([t0, t1]) = roots(self.center, grown, ray, Method::Stable).t else {
            return false;
        };
        let slack = 16.0 * U * (t0.abs() + t1.abs());
        t1 + slack > t_min && t0 - slack < t_max
    }

    pub fn contains(&self, p: DVec3) -> bool {
        p.distance(self.center) <= self.radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contains_its_points_and_rejects_far_rays() {
        let pts = [
            DVec3::ZERO,
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
        ];
        let s = BoundingSphere::from_points(&pts).unwrap();
        assert!(pts.iter().all(|&p| s.contains(p)));
        assert_eq!(s.center, DVec3::new(1.0, 0.5, 0.0));
        let miss = Ray64::new(DVec3::new(0.0, 5.0, 0.0), DVec3::X).unwrap();
        assert!(!s.hits(&miss, 0.0, f64::INFINITY));
        let hit = Ray64::new(DVec3::new(-5.0, 0.5, 0.0), DVec3::X).unwrap();
        assert!(s.hits(&hit, 0.0, f64::INFINITY));
        assert!(!s.hits(&hit, 0.0, 1.0), "the sphere lies beyond t = 1");
        assert!(!s.hits(&hit, 20.0, f64::INFINITY), "… and before t = 20");
        assert!(BoundingSphere::from_points(&[]).is_none());
    }
}
