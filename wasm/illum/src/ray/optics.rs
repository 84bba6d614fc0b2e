//! The geometric optics of the secondary rays (slides "Ray-Tracing: Reflection Ray" and
//! "Ray-Tracing: Transparency Ray"), for a ray travelling along `u` that meets a surface with
//! unit normal `N`:
//!
//! - reflection `R = u − 2(u·N)N` (the book's form of `R = (2N·V)N − V` with `V = −u`);
//! - refraction by Snell's law `sin θ_r = (η_i/η_r) sin θ_i`, with
//!   `T = −(η_i/η_r)V − (cos θ_r − (η_i/η_r) cos θ_i)N`, `N` on the side of `V`;
//! - total internal reflection when `(η_i/η_r)² (1 − cos² θ_i) > 1`: there is no `T`.
//!
//! Degenerate input: `u` and `N` are normalised here; a zero or non-finite `u` or `N` has no
//! direction to reflect or refract and returns `u`'s normalised self (or +z); `N` on the far
//! side is flipped to face `V`, so either facing of a surface's normal works.

use glam::DVec3;
use serde::Serialize;

/// `R = u − 2(u·N)N` for unit `u` and `N` (either facing): the mirror direction, unit length.
pub fn reflect(u: DVec3, n: DVec3) -> DVec3 {
    let Some((u, n)) = unit_pair(u, n) else {
        return u.normalize_or(DVec3::Z);
    };
    (u - 2.0 * u.dot(n) * n).normalize_or(u)
}

/// What happens to a ray at the interface from a medium of index `η_i` into one of `η_r`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Refraction {
    /// The transmitted ray `T` (unit) with the cosines of incidence and refraction.
    Transmitted {
        #[ts(as = "[f64; 3]")]
        t: DVec3,
        cos_i: f64,
        cos_r: f64,
    },
    /// `sin θ_r` would exceed 1: all the light is reflected (`R` is the only ray).
    TotalInternalReflection {
        #[ts(as = "[f64; 3]")]
        r: DVec3,
        cos_i: f64,
    },
}

/// Refraction of the ray along `u` at a surface with normal `n` (either facing) from index
/// `eta_i` into `eta_r` (both `> 0`; others are taken as 1).
pub fn refract(u: DVec3, n: DVec3, eta_i: f64, eta_r: f64) -> Refraction {
    let Some((u, n)) = unit_pair(u, n) else {
        let u = u.normalize_or(DVec3::Z);
        return Refraction::Transmitted {
            t: u,
            cos_i: 1.0,
            cos_r: 1.0,
        };
    };
    let index = |e: f64| if e > 0.0 && e.is_finite() { e } else { 1.0 };
    let eta = index(eta_i) / index(eta_r);
    let v = -u;
    // N on the side of V, so that cos θ_i = N·V ≥ 0.
    let n = if n.dot(v) < 0.0 { -n } else { n };
    let cos_i = n.dot(v).clamp(0.0, 1.0);
    // 1 − cos²θ_i as (1 − c)(1 + c): no cancellation near normal incidence.
    let radicand = 1.0 - eta * eta * ((1.0 - cos_i) * (1.0 + cos_i));
    if radicand < 0.0 {
        return Refraction::TotalInternalReflection {
            r: reflect(u, n),
            cos_i,
        };
    }
    let cos_r = radicand.sqrt();
    let t = -eta * v - (cos_r - eta * cos_i) * n;
    Refraction::Transmitted {
        t: t.normalize_or(u),
        cos_i,
        cos_r,
    }
}

/// The critical angle `θ_c = asin(η_r/η_i)` in radians, beyond which light going from `η_i`
/// into the optically thinner `η_r < η_i` is totally reflected; `None` when `η_r ≥ η_i`.
pub fn critical_angle(eta_i: f64, eta_r: f64) -> Option<f64> {
    (eta_r < eta_i && eta_r > 0.0).then(|| (eta_r / eta_i).asin())
}

fn unit_pair(u: DVec3, n: DVec3) -> Option<(DVec3, DVec3)> {
    Some((u.try_normalize()?, n.try_normalize()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflection_mirrors_about_the_normal() {
        let u = DVec3::new(1.0, 0.0, -1.0);
        let r = reflect(u, DVec3::Z);
        assert!((r - DVec3::new(1.0, 0.0, 1.0).normalize()).length() < 1e-15);
        // Either facing of N, and the slide's first form R = (2N·V)N − V.
        assert_eq!(reflect(u, -DVec3::Z), r);
        let v = -u.normalize();
        let slide = (2.0 * DVec3::Z.dot(v)) * DVec3::Z - v;
        assert!((slide - r).length() < 1e-15);
        assert_eq!(reflect(DVec3::ZERO, DVec3::Z), DVec3::Z);
        assert_eq!(reflect(DVec3::X, DVec3::ZERO), DVec3::X);
        // Grazing: unchanged.
        assert_eq!(reflect(DVec3::X, DVec3::Z), DVec3::X);
    }

    #[test]
    fn snell_and_total_internal_reflection() {
        for deg in [0.0f64, 10.0, 30.0, 45.0, 60.0, 89.0] {
            let a = deg.to_radians();
            let u = DVec3::new(a.sin(), 0.0, -a.cos());
            let Refraction::Transmitted { t, cos_i, cos_r } = refract(u, DVec3::Z, 1.0, 1.5) else {
                panic!("air to glass always transmits")
            };
            let sin_r = t.x.hypot(t.y);
            assert!((1.0 * a.sin() - 1.5 * sin_r).abs() < 1e-14, "{deg}°");
            assert!((t.length() - 1.0).abs() < 1e-15);
            assert!(t.z < 0.0 && t.y == 0.0, "goes on through, in the plane");
            assert!((cos_i - a.cos()).abs() < 1e-15 && (cos_r - (-t.z)).abs() < 1e-14);
        }
        // Glass to air: past θ_c = asin(1/1.5) ≈ 41.8° all light is reflected.
        let c = critical_angle(1.5, 1.0).unwrap();
        assert!((c.to_degrees() - 41.810_314_895_778_6).abs() < 1e-9);
        let at = |deg: f64| {
            let a = deg.to_radians();
            refract(DVec3::new(a.sin(), 0.0, -a.cos()), DVec3::Z, 1.5, 1.0)
        };
        assert!(matches!(at(41.7), Refraction::Transmitted { .. }));
        let Refraction::TotalInternalReflection { r, .. } = at(41.9) else {
            panic!("past the critical angle")
        };
        assert!(r.z > 0.0);
        assert_eq!(critical_angle(1.0, 1.5), None);
        // Equal indices: straight on.
        let u = DVec3::new(0.3, 0.4, -0.8).normalize();
        let Refraction::Transmitted { t, .. } = refract(u, -DVec3::Z, 1.3, 1.3) else {
            panic!()
        };
        assert!((t - u).length() < 1e-15);
        assert!(matches!(
            refract(DVec3::ZERO, DVec3::Z, 1.0, 1.5),
            Refraction::Transmitted { .. }
        ));
    }
}
