//! Shadow feelers (slide "Ray-Tracing: Shadows"): from the hit point `P` a ray
//! `P + s·(L − P)` towards the light at `L`; the light counts only if nothing is hit for
//! `0 < s < 1` (for a directional light, `s > 0` along its direction). The feeler starts at
//! [`offset_origin`] — `P` moved off its surface by a few ulps of `|P|` towards the light — so
//! the surface does not shadow itself through rounding.
//!
//! For an area light the illumination model first asks whether the whole rectangle is seen or
//! hidden ([`Occlusion::area`]); an exact answer saves every sample's feeler:
//! - **all visible** when no object's bounding sphere touches the pyramid from `P` to the
//!   rectangle (tested against the pyramid's five face planes: a sphere wholly outside one of
//!   them is disjoint from it; the object `P` lies on is left out when no feeler can meet it
//!   again — a flat one, or the front of a convex solid, since feelers with `N·L ≤ 0` are never
//!   cast);
//! - **all hidden** when one closed convex object, not holding `P`, blocks the feelers to all
//!   four corners: every point of the rectangle is a convex combination of the corners, and the
//!   matching combination of the four blocked points lies on its feeler and inside the object.
//!
//! Anything else is "not known", and the samples are felt one by one.

use super::counts::Counts;
use super::offset::offset_origin;
use super::ray::Ray64;
use super::world::Geometry;
use crate::shading::Occlusion;
use glam::DVec3;
use serde::Serialize;

/// One shadow feeler as the ray tree records it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct Feeler {
    /// The feeler's start (`P` moved off the surface).
    pub origin: [f64; 3],
    /// The light's position (or, for a directional light, a point far along `L`).
    pub target: [f64; 3],
    pub blocked: bool,
    /// The first object hit with `0 < s < 1`, and its `s`.
    pub blocker: Option<u32>,
    pub s: Option<f64>,
}

/// The tracer's answer to the illumination model's shadow questions.
pub struct Feelers<'a> {
    pub geometry: &'a Geometry,
    pub counts: &'a mut Counts,
    /// The object the shaded point lies on, when no feeler can meet it again.
    pub on: Option<usize>,
    /// Feelers cast by the whole-light test (corner feelers), besides the model's.
    pub verdict_feelers: u64,
    /// When set, every feeler is recorded here (with its blocker: slower, for the ray tree).
    pub record: Option<Vec<Feeler>>,
}

impl<'a> Feelers<'a> {
    pub fn new(geometry: &'a Geometry, counts: &'a mut Counts, on: Option<usize>) -> Self {
        Feelers {
            geometry,
            counts,
            on,
            verdict_feelers: 0,
            record: None,
        }
    }

    /// The feeler from `p` (normal `n`) along unit `l` to a light `distance` away.
    fn feeler(p: DVec3, n: DVec3, l: DVec3, distance: f64) -> Option<(Ray64, f64)> {
        let origin = offset_origin(p, n, l);
        if distance.is_finite() {
            let target = p + l * distance;
            Ray64::new(origin, target - origin).ok().map(|r| (r, 1.0))
        } else {
            Ray64::new(origin, l).ok().map(|r| (r, f64::INFINITY))
        }
    }

    /// Whether the sphere `(c, r)` may touch the pyramid from `p` to the parallelogram
    /// `corners` (false only when it provably does not): the centre is inside the pyramid, or
    /// within `r` of one of its faces (exact point–triangle distances, with a rounding slack).
    fn may_touch(p: DVec3, corners: &[DVec3; 4], c: DVec3, r: f64) -> bool {
        if !r.is_finite() {
            return true;
        }
        let slack = 1e-9 * (r + (c - p).abs().max_element() + (corners[0] - p).length());
        let [q0, q1, q2, q3] = *corners;
        let faces = [
            (p, q0, q1),
            (p, q1, q2),
            (p, q2, q3),
            (p, q3, q0),
            (q0, q1, q2),
            (q0, q2, q3),
        ];
        let near = faces.iter().any(|&(a, b, d)| {
            closest_on_triangle(c, a, b, d).distance_squared(c) <= (r + slack) * (r + slack)
        });
        near || inside_pyramid(c, p, corners)
    }
}

/// Whether `x` lies inside the pyramid from `p` over the parallelogram `q` (on no face's outer
/// side; a flat pyramid holds nothing).
fn inside_pyramid(x: DVec3, p: DVec3, q: &[DVec3; 4]) -> bool {
    let centroid = q.iter().copied().sum::<DVec3>() / 4.0;
    let inner = |a: DVec3, b: DVec3, d: DVec3| {
        let n = (b - a).cross(d - a);
        let side = n.dot(centroid * 0.5 + p * 0.5 - a);
        side != 0.0 && n.dot(x - a) * side >= 0.0
    };
    (0..4).all(|i| inner(p, q[i], q[(i + 1) % 4])) && inner(q[0], q[1], q[2])
}

/// The point of triangle `abc` closest to `x` (Ericson, "Real-Time Collision Detection" 5.1.5);
/// a degenerate triangle gives a point of its edges.
fn closest_on_triangle(x: DVec3, a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    let (ab, ac, ax) = (b - a, c - a, x - a);
    let (d1, d2) = (ab.dot(ax), ac.dot(ax));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bx = x - b;
    let (d3, d4) = (ab.dot(bx), ac.dot(bx));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cx = x - c;
    let (d5, d6) = (ab.dot(cx), ac.dot(cx));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = va + vb + vc;
    if denom == 0.0 || !denom.is_finite() {
        // Degenerate: the nearest of the three edges' closest points.
        let seg = |s: DVec3, e: DVec3| {
            let d = e - s;
            let t = if d.length_squared() > 0.0 {
                ((x - s).dot(d) / d.length_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            s + d * t
        };
        return [seg(a, b), seg(b, c), seg(c, a)]
            .into_iter()
            .min_by(|u, v| u.distance_squared(x).total_cmp(&v.distance_squared(x)))
            .unwrap_or(a);
    }
    a + ab * (vb / denom) + ac * (vc / denom)
}

impl Occlusion<DVec3> for Feelers<'_> {
    fn blocked(&mut self, p: DVec3, n: DVec3, l: DVec3, distance: f64) -> bool {
        let Some((ray, t_max)) = Self::feeler(p, n, l, distance) else {
            return false;
        };
        let Some(record) = self.record.as_mut() else {
            return self.geometry.blocked(&ray, 0.0, t_max, self.counts);
        };
        let hit = self.geometry.closest(&ray, 0.0, t_max, self.counts);
        let far = if t_max.is_finite() { 1.0 } else { 1e3 };
        record.push(Feeler {
            origin: ray.origin.to_array(),
            target: ray.at(far).to_array(),
            blocked: hit.is_some(),
            blocker: hit.map(|h| h.object),
            s: hit.map(|h| h.t),
        });
        hit.is_some()
    }

    fn area(&mut self, p: DVec3, n: DVec3, corners: &[DVec3; 4]) -> Option<bool> {
        let g = self.geometry;
        let touched: Vec<usize> = (0..g.shapes.len())
            .filter(|&k| Some(k) != self.on)
            .filter(|&k| {
                let (c, r) = g.parts[k].bound;
                Self::may_touch(p, corners, c, r)
            })
            .collect();
        if touched.is_empty() {
            return Some(true);
        }
        for &k in &touched {
            if !g.parts[k].convex || g.contains(k, p) {
                continue;
            }
            let hides = corners.iter().all(|&q| {
                let d = q - p;
                let len = d.length();
                let Some((ray, t_max)) = Self::feeler(p, n, d / len, len) else {
                    return false;
                };
                self.verdict_feelers += 1;
                g.hit_object(k, &ray, 0.0, t_max, self.counts).is_some()
            });
            if hides {
                return Some(false);
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ray::{Shape, Sphere};
    use crate::sample::Rng;

    /// The verdicts against brute force: 24 × 24 feelers over the rectangle from many points.
    #[test]
    fn whole_light_verdicts_agree_with_brute_force_feelers() {
        let floor = crate::ray::Polygon::new(
            vec![
                DVec3::new(-6.0, -6.0, 0.0),
                DVec3::new(6.0, -6.0, 0.0),
                DVec3::new(6.0, 6.0, 0.0),
                DVec3::new(-6.0, 6.0, 0.0),
            ],
            crate::ray::FillRule::EvenOdd,
        )
        .unwrap();
        let g = Geometry::from_shapes(vec![
            Shape::Polygon(floor),
            Shape::Sphere(Sphere::new(DVec3::new(0.0, 0.0, 1.5), 1.0).unwrap()),
            Shape::Box(
                crate::ray::Aabb::new(DVec3::new(2.0, -1.0, 0.0), DVec3::new(3.0, 1.0, 2.0))
                    .unwrap(),
            ),
        ]);
        let corners = [
            DVec3::new(-0.75, -0.75, 4.0),
            DVec3::new(0.75, -0.75, 4.0),
            DVec3::new(0.75, 0.75, 4.0),
            DVec3::new(-0.75, 0.75, 4.0),
        ];
        let mut rng = Rng::new(4);
        let mut seen = [0u32; 3];
        for _ in 0..600 {
            let p = DVec3::new(
                rng.next_f64() * 12.0 - 6.0,
                rng.next_f64() * 12.0 - 6.0,
                0.0,
            );
            let mut counts = Counts::default();
            let mut f = Feelers::new(&g, &mut counts, Some(0));
            let verdict = f.area(p, DVec3::Z, &corners);
            let mut blocked = 0;
            let n = 24;
            for i in 0..n {
                for j in 0..n {
                    let q = corners[0]
                        + (corners[1] - corners[0]) * ((i as f64 + 0.5) / n as f64)
                        + (corners[3] - corners[0]) * ((j as f64 + 0.5) / n as f64);
                    let d = q - p;
                    if f.blocked(p, DVec3::Z, d.normalize(), d.length()) {
                        blocked += 1;
                    }
                }
            }
            match verdict {
                Some(true) => {
                    assert_eq!(blocked, 0, "all visible at {p}");
                    seen[0] += 1;
                }
                Some(false) => {
                    assert_eq!(blocked, n * n, "all hidden at {p}");
                    seen[1] += 1;
                }
                None => seen[2] += 1,
            }
        }
        // Each verdict occurs, and most points get an exact one.
        assert!(seen.iter().all(|&s| s > 10), "{seen:?}");
        assert!(seen[2] < seen[0] + seen[1], "{seen:?}");
    }

    #[test]
    fn feelers_see_blockers_only_between_p_and_the_light() {
        let g = Geometry::from_shapes(vec![Shape::Sphere(
            Sphere::new(DVec3::new(0.0, 0.0, 3.0), 1.0).unwrap(),
        )]);
        let mut counts = Counts::default();
        let mut f = Feelers::new(&g, &mut counts, None);
        f.record = Some(Vec::new());
        // The light beyond the sphere: blocked at s = 2/5; the light before it: free.
        assert!(f.blocked(DVec3::ZERO, DVec3::Z, DVec3::Z, 5.0));
        assert!(!f.blocked(DVec3::ZERO, DVec3::Z, DVec3::Z, 1.5));
        // A directional light straight up: blocked.
        assert!(f.blocked(DVec3::ZERO, DVec3::Z, DVec3::Z, f64::INFINITY));
        let rec = f.record.take().unwrap();
        assert!((rec[0].s.unwrap() - 0.4).abs() < 1e-12 && rec[0].blocker == Some(0));
        assert!(!rec[1].blocked && rec[1].s.is_none());
        assert_eq!(counts.sphere, 3);
    }
}
