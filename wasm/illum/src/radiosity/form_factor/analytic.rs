//! The analytic form factor: Lambert's exact point-to-polygon form factor (the contour integral,
//! Nusselt's projection of the polygon onto the unit hemisphere and down to the unit circle),
//! integrated over the source patch by Gauss–Legendre quadrature.
//!
//! Point to polygon: `F_{dA→P} = 1/(2π) Σ_k γ_k · n·(r_k × r_{k+1}) / |r_k × r_{k+1}|`, where
//! `r_k` runs from the point to vertex `k` and `γ_k` is the angle between `r_k` and `r_{k+1}`.
//! The polygon is first clipped to the half-space above the point's tangent plane (the part
//! below cannot be seen), and a polygon whose back faces the point gives 0.
//!
//! Patch to patch: `F_ij = 1/A_i ∫_{A_i} F_{dA_x→P_j} dA_x` ("form factor is sum over contributions
//! from P_j averaged over area A_i"). The integrand is bounded (≤ 1) but not smooth where the
//! patches touch: for patches sharing an edge its derivative has a logarithmic singularity at
//! the edge, so a fixed Gauss rule converges only slowly there. [`patch_to_patch`] therefore
//! integrates adaptively: each cell is compared with its four children and split where they
//! disagree, which refines only along the singular edge.

use super::super::patch::Patch;
use crate::error::{check_range, Error};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Most vertices a clipped polygon can have here: a quadrilateral cut by two planes.
const MAX_VERTICES: usize = 8;

/// A small convex polygon on the stack.
#[derive(Debug, Clone, Copy)]
pub struct Polygon {
    pub points: [DVec3; MAX_VERTICES],
    pub len: usize,
}

impl Polygon {
    pub fn of(patch: &Patch) -> Polygon {
        let v = patch.vertices();
        let mut points = [DVec3::ZERO; MAX_VERTICES];
        points[..v.len].copy_from_slice(v.as_slice());
        Polygon { points, len: v.len }
    }

    pub fn as_slice(&self) -> &[DVec3] {
        &self.points[..self.len]
    }

    /// The part with `n·(x − p) ≥ 0` (Sutherland–Hodgman against one plane); vertices on the
    /// plane are kept. Fewer than three vertices left means empty (`len = 0`).
    pub fn clip(&self, p: DVec3, n: DVec3) -> Polygon {
        let mut out = Polygon {
            points: [DVec3::ZERO; MAX_VERTICES],
            len: 0,
        };
        out.len = clip_into(self.as_slice(), p, n, &mut out.points);
        out
    }

    /// The area by the fan of cross products.
    pub fn area(&self) -> f64 {
        let mut s = DVec3::ZERO;
        for k in 1..self.len.saturating_sub(1) {
            s += (self.points[k] - self.points[0]).cross(self.points[k + 1] - self.points[0]);
        }
        0.5 * s.length()
    }
}

/// Clips the convex polygon `poly` to `n·(x − p) ≥ 0` into `out` (which must hold
/// `poly.len() + 1` points; a convex polygon gains at most one vertex) and returns the vertex
/// count, 0 when fewer than three remain. Each new vertex is computed from the edge's inside
/// endpoint, so neighbours sharing an edge get the same point.
fn clip_into(poly: &[DVec3], p: DVec3, n: DVec3, out: &mut [DVec3]) -> usize {
    let m = poly.len();
    let mut len = 0;
    for k in 0..m {
        let (a, b) = (poly[k], poly[(k + 1) % m]);
        let (da, db) = (n.dot(a - p), n.dot(b - p));
        if da >= 0.0 && len < out.len() {
            out[len] = a;
            len += 1;
        }
        if (da >= 0.0) != (db >= 0.0) && len < out.len() {
            let (i, o, di, dout) = if da >= 0.0 {
                (a, b, da, db)
            } else {
                (b, a, db, da)
            };
            out[len] = i + (di / (di - dout)) * (o - i);
            len += 1;
        }
    }
    if len < 3 {
        0
    } else {
        len
    }
}

/// The angle between `a` and `b` as `atan2(|a × b|, a·b)`: accurate for every angle, where the
/// textbook `acos(a·b / (|a||b|))` loses half its digits near 0 and π (the case of a point
/// close to a shared edge).
pub fn angle_between(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b))
}

/// Lambert's form factor from the differential area at `x` with unit normal `n` to the polygon
/// `poly` (any orientation), clipped to the hemisphere above `x`.
///
/// Degenerate cases, all finite: an empty polygon or one entirely below the tangent plane gives
/// 0; an edge whose vertices are collinear with `x` (`x` on the edge's line, `r_k × r_{k+1} = 0`)
/// or a vertex at `x` contributes nothing (that set of points has measure zero in every
/// integral over `x`); the result is clamped to `[0, 1]`.
pub fn point_to_polygon(x: DVec3, n: DVec3, poly: &[DVec3]) -> f64 {
    if poly.iter().all(|v| n.dot(*v - x) >= 0.0) {
        return contour_sum(x, n, poly);
    }
    if poly.len() < MAX_VERTICES {
        let mut buf = [DVec3::ZERO; MAX_VERTICES];
        let len = clip_into(poly, x, n, &mut buf);
        contour_sum(x, n, &buf[..len])
    } else {
        let mut buf = vec![DVec3::ZERO; poly.len() + 1];
        let len = clip_into(poly, x, n, &mut buf);
        contour_sum(x, n, &buf[..len])
    }
}

/// The contour sum of a polygon already above the tangent plane.
fn contour_sum(x: DVec3, n: DVec3, poly: &[DVec3]) -> f64 {
    let m = poly.len();
    if m < 3 {
        return 0.0;
    }
    let mut s = 0.0;
    for k in 0..m {
        let (rk, rk1) = (poly[k] - x, poly[(k + 1) % m] - x);
        let c = rk.cross(rk1);
        let len = c.length();
        if len > 0.0 && len.is_finite() {
            s += angle_between(rk, rk1) * n.dot(c) / len;
        }
    }
    // The sign only says which way round the polygon runs as seen from x.
    (s.abs() / (2.0 * PI)).clamp(0.0, 1.0)
}

/// From the differential area at `x` (on a patch with unit normal `n`) to patch `to`: 0 when `x`
/// lies behind or in the plane of `to` (its front faces away: "a patch facing away, F = 0").
pub fn point_to_patch(x: DVec3, n: DVec3, to: &Patch) -> f64 {
    if to.cross().dot(x - to.origin) <= 0.0 {
        return 0.0;
    }
    point_to_polygon(x, n, Polygon::of(to).as_slice())
}

/// Nodes and weights of the `q`-point Gauss–Legendre rule on `[0, 1]` (`q` in 1 ..= 64), from
/// Newton's iteration on the Legendre polynomial started at Chebyshev-like guesses.
pub fn gauss_legendre(q: usize) -> Vec<(f64, f64)> {
    let q = q.clamp(1, 64);
    let mut out = Vec::with_capacity(q);
    for i in 0..q {
        let mut z = (PI * (i as f64 + 0.75) / (q as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            // P_q(z) and its derivative by the three-term recurrence.
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=q {
                let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let p = if q == 1 { z } else { p1 };
            let pm1 = if q == 1 { 1.0 } else { p0 };
            dp = q as f64 * (z * p - pm1) / (z * z - 1.0);
            let dz = p / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - z * z) * dp * dp);
        out.push((0.5 * (1.0 - z), 0.5 * w));
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// Quadrature points on a patch with weights summing to 1: the tensor `q × q` Gauss–Legendre
/// rule on a parallelogram; on a triangle the same rule on the Duffy square
/// `(s, t) → a = s(1 − t), b = s t` with Jacobian `2s`. `q = 1` gives the centroid alone.
pub fn quadrature_points(patch: &Patch, q: usize) -> Vec<(DVec3, f64)> {
    if q <= 1 {
        return vec![(patch.centroid(), 1.0)];
    }
    let g = gauss_legendre(q);
    let mut out = Vec::with_capacity(q * q);
    for &(s, ws) in &g {
        for &(t, wt) in &g {
            let (p, w) = match patch.shape {
                super::super::patch::Shape::Parallelogram => {
                    (patch.origin + s * patch.u + t * patch.v, ws * wt)
                }
                super::super::patch::Shape::Triangle => (
                    patch.origin + s * (1.0 - t) * patch.u + s * t * patch.v,
                    2.0 * s * ws * wt,
                ),
            };
            out.push((p, w));
        }
    }
    out
}

/// Settings of the adaptive reference quadrature.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AnalyticOptions {
    /// Target absolute error of `F_ij` (in `[10⁻¹⁴, 0.1]`).
    pub tolerance: f64,
    /// Gauss–Legendre points per axis and cell (1 ..= 32).
    pub order: u32,
    /// Deepest cell subdivision (0 ..= 30); 0 is the plain `order × order` rule.
    pub max_depth: u32,
}

impl Default for AnalyticOptions {
    fn default() -> Self {
        AnalyticOptions {
            tolerance: 1e-10,
            order: 8,
            max_depth: 24,
        }
    }
}

impl AnalyticOptions {
    pub fn validate(&self) -> Result<(), Error> {
        check_range("tolerance", self.tolerance, 1e-14, 0.1)?;
        check_range("order", self.order as f64, 1.0, 32.0)?;
        check_range("max_depth", self.max_depth as f64, 0.0, 30.0)
    }
}

/// An analytic form factor with the work it took.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Analytic {
    pub form_factor: f64,
    /// Point-to-polygon evaluations.
    pub evaluations: u64,
    /// Cells accepted by the adaptive rule.
    pub cells: u64,
    pub deepest: u32,
    /// False when some cell hit `max_depth` before meeting its tolerance.
    pub converged: bool,
    /// Why no integration ran, when the answer is 0 without one (facing away, coplanar).
    pub skipped: Option<&'static str>,
}

/// The reference form factor `F_ij` from patch `from` to patch `to` by adaptive Gauss–Legendre
/// quadrature of Lambert's point-to-polygon form factor over `from`.
///
/// The source is first cut to the part in front of `to`'s plane and the target to the part
/// above `from`'s plane (the integrand vanishes elsewhere, and the cut removes the kink it
/// would have along the planes' intersection). Cells of the Duffy square of each fan triangle of
/// the cut source are split while a cell and its four children differ by more than
/// `tolerance · A_i · h` (h the cell side): the error concentrates along a line (a shared edge),
/// so a tolerance per unit length keeps the total near `tolerance` without refining everywhere.
///
/// Degenerate inputs: an invalid patch is an error naming `from` or `to`; coplanar patches,
/// patches facing away from each other or entirely behind each other give 0 with the reason in
/// `skipped`.
pub fn patch_to_patch(from: &Patch, to: &Patch, opts: &AnalyticOptions) -> Result<Analytic, Error> {
    from.validate("from")?;
    to.validate("to")?;
    opts.validate()?;
    let zero = |why| Analytic {
        form_factor: 0.0,
        evaluations: 0,
        cells: 0,
        deepest: 0,
        converged: true,
        skipped: Some(why),
    };
    let (ni, nj) = (from.normal(), to.normal());
    let source = Polygon::of(from).clip(to.origin, nj);
    let target = Polygon::of(to).clip(from.origin, ni);
    if source.len == 0 || target.len == 0 || source.area() <= 0.0 || target.area() <= 0.0 {
        return Ok(zero(
            "the patches face away from each other or lie in one plane",
        ));
    }
    // Points of the source exactly in the target's plane would see it edge-on; the clip keeps
    // such vertices, but the Gauss nodes are interior so the integrand is never evaluated there.
    let rule = gauss_legendre(opts.order as usize);
    let t = target.as_slice();
    let target_centre = t.iter().copied().sum::<DVec3>() / t.len() as f64;
    let target_radius = t
        .iter()
        .map(|p| (*p - target_centre).length())
        .fold(0.0, f64::max);
    let mut acc = Adaptive {
        rule: &rule,
        target: target.as_slice(),
        normal: ni,
        tol_per_length: opts.tolerance * from.area(),
        max_depth: opts.max_depth,
        target_centre,
        target_radius,
        evaluations: 0,
        cells: 0,
        deepest: 0,
        converged: true,
    };
    let mut integral = 0.0;
    let s = source.as_slice();
    for k in 1..s.len() - 1 {
        let tri = [s[0], s[k], s[k + 1]];
        let coarse = acc.cell(&tri, 0.0, 0.0, 1.0);
        integral += acc.refine(&tri, 0.0, 0.0, 1.0, coarse, 0);
    }
    Ok(Analytic {
        form_factor: (integral / from.area()).clamp(0.0, 1.0),
        evaluations: acc.evaluations,
        cells: acc.cells,
        deepest: acc.deepest,
        converged: acc.converged,
        skipped: None,
    })
}

/// The fixed `q × q` Gauss–Legendre rule over the whole source (no cutting, no adaptivity):
/// the plain method whose slow convergence at a shared edge the adaptive rule cures.
pub fn patch_to_patch_fixed(from: &Patch, to: &Patch, q: usize) -> f64 {
    let n = from.normal();
    quadrature_points(from, q)
        .iter()
        .map(|&(x, w)| w * point_to_patch(x, n, to))
        .sum::<f64>()
        .clamp(0.0, 1.0)
}

struct Adaptive<'a> {
    rule: &'a [(f64, f64)],
    target: &'a [DVec3],
    normal: DVec3,
    tol_per_length: f64,
    max_depth: u32,
    /// The target's bounding sphere: a cell larger than the target and near it is split
    /// whatever its error estimate says, since a coarse rule can miss a small target entirely
    /// (both estimates 0).
    target_centre: DVec3,
    target_radius: f64,
    evaluations: u64,
    cells: u64,
    deepest: u32,
    converged: bool,
}

impl Adaptive<'_> {
    /// `∫` over the cell `[s0, s0+h] × [t0, t0+h]` of the Duffy square of `tri`: the point
    /// `A + s(B − A) + s t (C − B)` with Jacobian `2·area·s`.
    fn cell(&mut self, tri: &[DVec3; 3], s0: f64, t0: f64, h: f64) -> f64 {
        let (a, ab, bc) = (tri[0], tri[1] - tri[0], tri[2] - tri[1]);
        let area2 = ab.cross(bc).length();
        let mut sum = 0.0;
        for &(gs, ws) in self.rule {
            let s = s0 + h * gs;
            for &(gt, wt) in self.rule {
                let t = t0 + h * gt;
                let x = a + s * ab + (s * t) * bc;
                self.evaluations += 1;
                sum += ws * wt * s * contour_sum(x, self.normal, self.target);
            }
        }
        sum * area2 * h * h
    }

    fn refine(
        &mut self,
        tri: &[DVec3; 3],
        s0: f64,
        t0: f64,
        h: f64,
        coarse: f64,
        depth: u32,
    ) -> f64 {
        let half = 0.5 * h;
        let kids = [
            (s0, t0),
            (s0 + half, t0),
            (s0, t0 + half),
            (s0 + half, t0 + half),
        ];
        let values = kids.map(|(s, t)| self.cell(tri, s, t, half));
        let fine: f64 = values.iter().sum();
        let corners = [(s0, t0), (s0 + h, t0), (s0, t0 + h), (s0 + h, t0 + h)]
            .map(|(s, t)| tri[0] + s * (tri[1] - tri[0]) + (s * t) * (tri[2] - tri[1]));
        let diameter = (corners[0] - corners[3])
            .length()
            .max((corners[1] - corners[2]).length());
        let mid = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
        let gap = (mid - self.target_centre).length() - self.target_radius;
        let small_target_near = diameter > self.target_radius && gap < diameter;
        let settled = (fine - coarse).abs() <= self.tol_per_length * h && !small_target_near;
        if settled || depth + 1 >= self.max_depth {
            if (fine - coarse).abs() > self.tol_per_length * h {
                self.converged = false;
            }
            self.cells += 4;
            self.deepest = self.deepest.max(depth + 1);
            return fine;
        }
        kids.iter()
            .zip(values)
            .map(|(&(s, t), v)| self.refine(tri, s, t, half, v, depth + 1))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        for q in [1, 2, 5, 8, 20] {
            let g = gauss_legendre(q);
            assert!((g.iter().map(|p| p.1).sum::<f64>() - 1.0).abs() < 1e-14);
            // ∫₀¹ x^(2q−1) dx = 1/(2q), the highest degree the rule is exact for.
            let d = 2 * q - 1;
            let s: f64 = g.iter().map(|&(x, w)| w * x.powi(d as i32)).sum();
            assert!((s - 1.0 / (d as f64 + 1.0)).abs() < 1e-14, "q={q}");
        }
    }

    #[test]
    fn angles_near_zero_and_pi_keep_their_digits() {
        let a = DVec3::X;
        let b = DVec3::new(1.0, 1e-9, 0.0);
        assert!((angle_between(a, b) - 1e-9).abs() < 1e-24);
        let c = DVec3::new(-1.0, 1e-9, 0.0);
        assert!((angle_between(a, c) - (PI - 1e-9)).abs() < 1e-15);
    }

    #[test]
    fn degenerate_points_and_polygons() {
        let sq = [
            DVec3::new(-1.0, -1.0, 1.0),
            DVec3::new(1.0, -1.0, 1.0),
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(-1.0, 1.0, 1.0),
        ];
        // Entirely below the tangent plane.
        assert_eq!(
            point_to_polygon(DVec3::new(0.0, 0.0, 2.0), DVec3::Z, &sq),
            0.0
        );
        // The point on an edge's line and at a vertex: finite.
        for x in [DVec3::new(3.0, -1.0, 1.0), DVec3::new(1.0, 1.0, 1.0)] {
            let f = point_to_polygon(x, DVec3::new(0.0, 0.6, 0.8), &sq);
            assert!(f.is_finite() && (0.0..=1.0).contains(&f));
        }
        assert_eq!(point_to_polygon(DVec3::ZERO, DVec3::Z, &[]), 0.0);
    }
}
