//! The Nusselt analog ("Projection of a Polygon"): seen from a point `x` on patch `i`, patch `j`
//! is projected onto the unit hemisphere centred at `x` and from there straight down onto the
//! hemisphere's base, the unit circle in the tangent plane. The fraction of the circle's area
//! that the projection covers is the form factor from `x` to `j`: the first projection weighs
//! `j` by `cos φ_j / r²` (its solid angle), the second by `cos φ_i`, and the circle's area `π`
//! is the normalisation.
//!
//! [`project`] gives both projections of the polygon's outline (each edge sampled, so the
//! outline is a polyline on the sphere and on the disc) and the covered fraction of the disc by
//! the shoelace formula, beside the exact contour integral of [`analytic::point_to_polygon`]:
//! the sampled fraction converges to it like `1/per_edge²` (chords under-cut the projected arcs).

use super::super::patch::Patch;
use super::analytic::{self, Polygon};
use glam::DVec3;
use serde::Serialize;
use std::f64::consts::PI;

/// Most samples per edge.
pub const MAX_PER_EDGE: usize = 1024;

/// Both projections of a polygon seen from one point, in the point's frame (tangent `t₁`,
/// `t₂ = n × t₁`, normal `n`).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Nusselt {
    /// The outline on the unit hemisphere: unit vectors `(t₁, t₂, n)` components, in order.
    pub hemisphere: Vec<[f64; 3]>,
    /// The outline projected down onto the unit circle: `(t₁, t₂)` components.
    pub disc: Vec<[f64; 2]>,
    /// The disc's covered area over `π` (shoelace formula on the sampled outline).
    pub covered_fraction: f64,
    /// The exact point-to-polygon form factor (Lambert's contour integral) of the same outline.
    pub exact: f64,
    /// The target's front faces away from the point: it is projected all the same, but a patch
    /// seen from behind receives nothing (its form factor is 0).
    pub faces_away: bool,
}

/// Projects `to` as seen from `x` with unit normal `n` (`tangent` fixes the frame's first axis;
/// it is orthonormalised against `n`, and any tangent is used when it is parallel to `n`). The
/// part of `to` below the tangent plane cannot be seen and is clipped off first; each edge is
/// sampled at `per_edge` points (1 ..= [`MAX_PER_EDGE`], clamped). A target entirely below the
/// horizon gives empty outlines and 0.
pub fn project(x: DVec3, n: DVec3, tangent: DVec3, to: &Patch, per_edge: usize) -> Nusselt {
    let n = n.normalize_or_zero();
    let t1 = (tangent - tangent.dot(n) * n)
        .try_normalize()
        .unwrap_or_else(|| n.any_orthonormal_vector());
    let t2 = n.cross(t1);
    let per_edge = per_edge.clamp(1, MAX_PER_EDGE);
    let visible = Polygon::of(to).clip(x, n);
    let poly = visible.as_slice();
    let mut hemisphere = Vec::with_capacity(poly.len() * per_edge);
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        for s in 0..per_edge {
            let p = a + (b - a) * (s as f64 / per_edge as f64);
            let Some(d) = (p - x).try_normalize() else {
                continue;
            };
            hemisphere.push([d.dot(t1), d.dot(t2), d.dot(n).max(0.0)]);
        }
    }
    let disc: Vec<[f64; 2]> = hemisphere.iter().map(|d| [d[0], d[1]]).collect();
    let mut twice_area = 0.0;
    for k in 0..disc.len() {
        let (p, q) = (disc[k], disc[(k + 1) % disc.len()]);
        twice_area += p[0] * q[1] - q[0] * p[1];
    }
    Nusselt {
        covered_fraction: if disc.len() >= 3 {
            (0.5 * twice_area.abs() / PI).min(1.0)
        } else {
            0.0
        },
        exact: analytic::point_to_polygon(x, n, poly),
        faces_away: to.cross().dot(x - to.origin) <= 0.0,
        hemisphere,
        disc,
    }
}

#[cfg(test)]
mod tests {
    use super::super::closed_form;
    use super::*;

    #[test]
    fn the_covered_fraction_is_the_form_factor() {
        // A rectangle 1.3 × 0.7 parallel to the tangent plane at height 1, one corner over the
        // point: Howell B-3 in closed form. Its front faces down, towards the point.
        let (a, b, c) = (1.3, 0.7, 1.0);
        let to = Patch::parallelogram(DVec3::new(0.0, 0.0, c), DVec3::Y * b, DVec3::X * a);
        let want = closed_form::point_to_parallel_rectangle_corner(a, b, c);
        let coarse = project(DVec3::ZERO, DVec3::Z, DVec3::X, &to, 8);
        let fine = project(DVec3::ZERO, DVec3::Z, DVec3::X, &to, 256);
        assert!((fine.exact - want).abs() < 1e-12, "{} {want}", fine.exact);
        let (e8, e256) = (
            (coarse.covered_fraction - want).abs(),
            (fine.covered_fraction - want).abs(),
        );
        assert!(e256 < 1e-5 && e256 < e8 / 100.0, "{e8} {e256}");
        assert!(!fine.faces_away);
        // Every outline point lies on the unit hemisphere, and on the disc below it.
        for (h, d) in fine.hemisphere.iter().zip(&fine.disc) {
            assert!((DVec3::from_array(*h).length() - 1.0).abs() < 1e-12);
            assert!(h[2] >= 0.0 && d[0] == h[0] && d[1] == h[1]);
        }
    }

    #[test]
    fn hidden_and_backward_patches() {
        // Below the horizon: nothing to project.
        let below = Patch::parallelogram(DVec3::new(-1.0, -1.0, -1.0), DVec3::X, DVec3::Y);
        let p = project(DVec3::ZERO, DVec3::Z, DVec3::X, &below, 16);
        assert!(p.disc.is_empty() && p.covered_fraction == 0.0 && p.exact == 0.0);
        // Half above the horizon: the clipped half only, never more than the whole disc.
        let half =
            Patch::parallelogram(DVec3::new(1.0, -1.0, -1.0), DVec3::Y * 2.0, DVec3::Z * 2.0);
        let p = project(DVec3::ZERO, DVec3::Z, DVec3::Y, &half, 64);
        assert!(p.hemisphere.iter().all(|h| h[2] >= 0.0));
        assert!(p.covered_fraction > 0.0 && p.covered_fraction < 0.5);
        assert!(p.faces_away, "u × v = +x points away from the origin");
        // A degenerate tangent (parallel to n) still gives a frame.
        let q = project(DVec3::ZERO, DVec3::Z, DVec3::Z, &half, 64);
        assert!((q.covered_fraction - p.covered_fraction).abs() < 1e-12);
    }
}
