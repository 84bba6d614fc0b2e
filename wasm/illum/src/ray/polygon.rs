//! Ray-polygon intersection as slides 60–61 do it: select front faces by `u·N < 0`, solve the
//! plane equation `s = −(D + N·P_0)/(N·u)`, then decide whether the plane point is inside the
//! polygon's boundary — for convex and concave polygons alike — by the inside-outside test in
//! the plane's 2D projection.
//!
//! **The inside-outside test.** The polygon and the point are projected onto the coordinate
//! plane that drops the normal's largest component (a projection that keeps areas non-zero).
//! A test ray runs from the point in the +x direction of that projection; each edge it crosses
//! flips inside/outside (*crossing number*, the even-odd rule) or adds ±1 by the edge's direction
//! (*winding number*, the non-zero rule). The two rules agree for simple polygons, convex or
//! concave, and differ for self-intersecting ones (the pentagram's centre).
//!
//! **Points exactly on an edge or vertex.** An edge counts when one endpoint lies strictly above
//! the point and the other at or below it (`y_lower ≤ y < y_upper`, half-open), and only when the
//! crossing lies *strictly* to the right, decided by the sign of the orientation
//! `(upper − lower) × (p − lower)` — always evaluated from the lower endpoint upwards. This is
//! the test for the point moved by an infinitesimal `(δ_x, δ_y)` with `0 < δ_y ≪ δ_x`: a point
//! on a left or bottom edge is inside, on a right or top edge outside, and a vertex belongs to
//! the polygon that covers the region just right of and above it. Polygons sharing an edge
//! compute its orientation bit for bit alike, so a 2D point on (or within rounding of) the shared
//! edge belongs to exactly one of them, and a shared vertex (where `p − lower` is exactly zero)
//! to exactly one polygon of the fan around it. In 3D the hit point comes from each polygon's
//! own plane, so for faces meeting at an angle (or coplanar faces with planes rounded apart)
//! rounding decides near their shared edge; meshes that must not leak use the watertight
//! triangle test of [`super::watertight`].

use super::counts::Counts;
use super::hit::Hit;
use super::plane::Plane;
use super::ray::Ray64;
use crate::error::Error;
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// How crossings of the test ray decide "inside".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum FillRule {
    /// Inside when the test ray crosses the boundary an odd number of times (crossing number).
    #[default]
    EvenOdd,
    /// Inside when the signed crossings (upward +1, downward −1) do not sum to zero (winding).
    NonZero,
}

/// Which faces may be hit: the slide's front-face selection, or both sides.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum FaceSelection {
    /// Only faces with `u·N < 0`. Correct for the first hit of a ray starting outside a closed
    /// polyhedron — primary rays and shadow feelers from outside — and it halves the face tests;
    /// a ray starting inside (a refracted ray) hits nothing.
    FrontOnly,
    /// Front and back faces.
    #[default]
    Both,
}

/// A planar polygon of at least three vertices, convex or concave, whose front side is the one
/// from which the vertices run counter-clockwise.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Polygon {
    pub vertices: Vec<DVec3>,
    /// The plane of slide 60 (its normal by Newell's method, robust for concave polygons).
    pub plane: Plane,
    pub rule: FillRule,
    /// The coordinate axis dropped by the projection.
    pub dropped_axis: usize,
    /// The vertices in the projection's coordinates.
    pub projected: Vec<DVec2>,
}

/// One step of a traced polygon test, in the order the algorithm takes them.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
#[serde(tag = "kind", rename_all = "snake_case")]
#[ts(rename = "PolygonStep")]
pub enum Step {
    /// Front-face selection: `u·N` and whether the face is kept.
    FrontFace { n_dot_u: f64, kept: bool },
    /// The plane solution `s = −(D + N·P_0)/(N·u)` and the point it gives.
    Plane {
        numerator: f64,
        n_dot_u: f64,
        s: Option<f64>,
        #[ts(as = "Option<[f64; 3]>")]
        point: Option<DVec3>,
        /// Whether `s` lies in the ray's open interval.
        in_range: bool,
    },
    /// The point in the projection that drops `dropped_axis`.
    Project {
        dropped_axis: usize,
        #[ts(as = "[f64; 2]")]
        point: DVec2,
    },
    /// One edge examined by the test ray.
    Edge {
        edge: usize,
        #[ts(as = "[f64; 2]")]
        from: DVec2,
        #[ts(as = "[f64; 2]")]
        to: DVec2,
        /// One endpoint strictly above the point, the other at or below (half-open rule).
        straddles: bool,
        /// `(upper − lower) × (p − lower)`: > 0 puts the crossing right of the point, 0 on it.
        orientation: Option<f64>,
        /// Where the edge crosses the test ray's line (for drawing).
        crossing_x: Option<f64>,
        crosses: bool,
        /// The point lies exactly on this edge (orientation 0 while straddling).
        on_edge: bool,
        /// +1 for an upward edge, −1 downward, 0 when it does not cross.
        direction: i32,
        crossings: u32,
        winding: i32,
    },
    /// The verdict, with the crossed edges in order along the test ray.
    Verdict {
        rule: FillRule,
        crossings: u32,
        winding: i32,
        inside: bool,
        crossed: Vec<usize>,
    },
}

/// A recorded polygon test.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Trace {
    pub steps: Vec<Step>,
}

/// The inside-outside test of the 2D point `p` against the polygon `pts` (see the module
/// comment for the edge rule), recording steps into `trace` when given. A polygon of fewer than
/// three points contains nothing.
pub fn inside_outside(
    pts: &[DVec2],
    p: DVec2,
    rule: FillRule,
    mut trace: Option<&mut Vec<Step>>,
) -> bool {
    let n = pts.len();
    let (mut crossings, mut winding) = (0u32, 0i32);
    let mut crossed: Vec<(f64, usize)> = Vec::new();
    for i in 0..n {
        let (a, b) = (pts[i], pts[(i + 1) % n]);
        let straddles = (a.y > p.y) != (b.y > p.y);
        let (mut orientation, mut crossing_x, mut crosses, mut on_edge, mut direction) =
            (None, None, false, false, 0);
        if straddles {
            let (lower, upper) = if a.y < b.y { (a, b) } else { (b, a) };
            let o = (upper - lower).perp_dot(p - lower);
            orientation = Some(o);
            crossing_x =
                Some(lower.x + (p.y - lower.y) * ((upper.x - lower.x) / (upper.y - lower.y)));
            on_edge = o == 0.0;
            if o > 0.0 {
                crosses = true;
                direction = if b.y > a.y { 1 } else { -1 };
                crossings += 1;
                winding += direction;
                crossed.push((crossing_x.unwrap_or(p.x), i));
            }
        }
        if let Some(t) = trace.as_deref_mut() {
            t.push(Step::Edge {
                edge: i,
                from: a,
                to: b,
                straddles,
                orientation,
                crossing_x,
                crosses,
                on_edge,
                direction,
                crossings,
                winding,
            });
        }
    }
    let inside = n >= 3
        && match rule {
            FillRule::EvenOdd => crossings % 2 == 1,
            FillRule::NonZero => winding != 0,
        };
    if let Some(t) = trace {
        crossed.sort_by(|x, y| x.0.total_cmp(&y.0));
        t.push(Step::Verdict {
            rule,
            crossings,
            winding,
            inside,
            crossed: crossed.into_iter().map(|(_, i)| i).collect(),
        });
    }
    inside
}

/// Drops coordinate `axis` (0, 1, or 2; anything larger drops z), keeping the cyclic order of
/// the other two (so a polygon that is counter-clockwise seen along +axis stays
/// counter-clockwise).
pub fn project(p: DVec3, axis: usize) -> DVec2 {
    match axis {
        0 => DVec2::new(p.y, p.z),
        1 => DVec2::new(p.z, p.x),
        _ => DVec2::new(p.x, p.y),
    }
}

/// Relative tolerance of the planarity check (of the polygon's extent).
pub const PLANARITY_TOLERANCE: f64 = 1e-6;

impl Polygon {
    /// A polygon from its vertices in counter-clockwise order seen from the front. Errors name
    /// the field: fewer than 3 vertices or a non-finite one (`vertices[k]`), zero area
    /// (collinear or coincident vertices), or a vertex off the plane by more than
    /// [`PLANARITY_TOLERANCE`] of the extent.
    pub fn new(vertices: Vec<DVec3>, rule: FillRule) -> Result<Polygon, Error> {
        if vertices.len() < 3 {
            return Err(Error::param(
                "vertices",
                format!("need at least 3, got {}", vertices.len()),
            ));
        }
        if let Some(k) = vertices.iter().position(|v| !v.is_finite()) {
            return Err(Error::param(format!("vertices[{k}]"), "must be finite"));
        }
        // Newell's normal: the vector area Σ (v_i × v_{i+1}) / 2, taken about the centroid.
        let centroid = vertices.iter().sum::<DVec3>() / vertices.len() as f64;
        let n = vertices.len();
        let area: DVec3 = (0..n)
            .map(|i| (vertices[i] - centroid).cross(vertices[(i + 1) % n] - centroid))
            .sum();
        let extent = vertices
            .iter()
            .map(|v| v.distance(centroid))
            .fold(0.0, f64::max);
        if area.length() <= 1e-12 * extent * extent {
            return Err(Error::param("vertices", "the polygon has zero area"));
        }
        let plane = Plane::from_point_normal(centroid, area)?;
        for (k, v) in vertices.iter().enumerate() {
            if (plane.normal.dot(*v) + plane.d).abs() > PLANARITY_TOLERANCE * extent {
                return Err(Error::param(
                    format!("vertices[{k}]"),
                    "does not lie in the polygon's plane",
                ));
            }
        }
        let dropped_axis = plane.normal.abs().max_position();
        let projected = vertices.iter().map(|&v| project(v, dropped_axis)).collect();
        Ok(Polygon {
            vertices,
            plane,
            rule,
            dropped_axis,
            projected,
        })
    }

    /// Whether a point of the polygon's plane lies inside (the inside-outside test alone).
    pub fn contains(&self, p: DVec3) -> bool {
        inside_outside(
            &self.projected,
            project(p, self.dropped_axis),
            self.rule,
            None,
        )
    }

    /// The hit in `(t_min, t_max)`, from either side.
    pub fn intersect(&self, ray: &Ray64, t_min: f64, t_max: f64) -> Option<Hit> {
        self.intersect_counted(
            ray,
            t_min,
            t_max,
            FaceSelection::Both,
            &mut Counts::default(),
        )
    }

    /// The hit in `(t_min, t_max)` under `selection`, counting plane solutions and
    /// inside-outside tests (and faces saved by the front-face selection).
    pub fn intersect_counted(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        selection: FaceSelection,
        counts: &mut Counts,
    ) -> Option<Hit> {
        self.run(ray, t_min, t_max, selection, counts, None)
    }

    /// The same test with every step recorded: front-face selection, the plane solution, the
    /// projection and each edge of the inside-outside test.
    pub fn intersect_traced(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        selection: FaceSelection,
    ) -> (Option<Hit>, Trace) {
        let mut trace = Trace::default();
        let hit = self.run(
            ray,
            t_min,
            t_max,
            selection,
            &mut Counts::default(),
            Some(&mut trace.steps),
        );
        (hit, trace)
    }

    fn run(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        selection: FaceSelection,
        counts: &mut Counts,
        mut trace: Option<&mut Vec<Step>>,
    ) -> Option<Hit> {
        let n_dot_u = self.plane.normal.dot(ray.direction);
        if selection == FaceSelection::FrontOnly {
            let kept = n_dot_u < 0.0;
            if let Some(t) = trace.as_deref_mut() {
                t.push(Step::FrontFace { n_dot_u, kept });
            }
            if !kept {
                counts.saved_by_front_face += 1;
                return None;
            }
        }
        counts.plane += 1;
        let sol = self.plane.solve(ray);
        let point = sol.s.map(|s| ray.at(s));
        let in_range = sol.s.is_some_and(|s| s > t_min && s < t_max);
        if let Some(t) = trace.as_deref_mut() {
            t.push(Step::Plane {
                numerator: sol.numerator,
                n_dot_u: sol.n_dot_u,
                s: sol.s,
                point,
                in_range,
            });
        }
        let (Some(s), Some(p), true) = (sol.s, point, in_range) else {
            return None;
        };
        counts.inside_outside += 1;
        let q = project(p, self.dropped_axis);
        if let Some(t) = trace.as_deref_mut() {
            t.push(Step::Project {
                dropped_axis: self.dropped_axis,
                point: q,
            });
        }
        if !inside_outside(&self.projected, q, self.rule, trace) {
            return None;
        }
        let (t1, t2) = self.plane.tangents();
        let p = self.plane.project(p);
        let rel = p - self.vertices.first().copied().unwrap_or(p);
        Some(Hit::at_point(
            ray,
            s,
            p,
            self.plane.normal,
            0,
            Some(DVec2::new(rel.dot(t1), rel.dot(t2))),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<DVec2> {
        vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ]
    }

    #[test]
    fn edge_rule_left_bottom_in_right_top_out() {
        let sq = square();
        let inside = |x, y| inside_outside(&sq, DVec2::new(x, y), FillRule::EvenOdd, None);
        assert!(inside(0.5, 0.5));
        assert!(inside(0.0, 0.5), "left edge");
        assert!(inside(0.5, 0.0), "bottom edge");
        assert!(!inside(1.0, 0.5), "right edge");
        assert!(!inside(0.5, 1.0), "top edge");
        assert!(inside(0.0, 0.0), "bottom-left vertex");
        assert!(!inside(1.0, 1.0) && !inside(1.0, 0.0) && !inside(0.0, 1.0));
        assert!(!inside_outside(
            &sq[..2],
            DVec2::ZERO,
            FillRule::EvenOdd,
            None
        ));
    }

    #[test]
    fn trace_lists_crossed_edges_along_the_test_ray() {
        // A "U" (concave): the test ray from the left arm's inside crosses the left arm's right
        // side, then both sides of the right arm.
        let u = [
            (0.0, 0.0),
            (4.0, 0.0),
            (4.0, 4.0),
            (3.0, 4.0),
            (3.0, 1.0),
            (1.0, 1.0),
            (1.0, 4.0),
            (0.0, 4.0),
        ]
        .map(|(x, y)| DVec2::new(x, y));
        let mut steps = Vec::new();
        assert!(inside_outside(
            &u,
            DVec2::new(0.5, 2.0),
            FillRule::EvenOdd,
            Some(&mut steps)
        ));
        let Some(Step::Verdict {
            crossings, crossed, ..
        }) = steps.last()
        else {
            panic!()
        };
        assert_eq!(*crossings, 3);
        assert_eq!(crossed, &[5, 3, 1]);
        assert_eq!(steps.len(), 9);
    }
}
