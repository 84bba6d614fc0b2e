//! The axis-aligned box and its slab test: the interval of the ray inside each pair of parallel
//! planes `x = x_min`, `x = x_max` (and y, z) is `s_k = (x_k − x_0)/u_x` (slide 68's exit-plane
//! formula for `N_k = (±1, 0, 0)`); the ray is inside the box where all three intervals overlap.
//!
//! Robustness: a zero direction component never divides — the ray is then inside that slab for
//! every `t` or for none, decided by comparing the origin with the slab (`0 · ∞` never occurs, so
//! no NaN). An origin exactly on a face gives `t = 0` exactly; since hits are taken in an open
//! interval `(t_min, t_max)`, a ray leaving the face outwards misses and one entering hits the
//! opposite face. Infinite bounds (an unbounded shape's `bounds()`) work: their slabs give
//! `±∞`.

use super::hit::Hit;
use super::ray::Ray64;
use crate::error::Error;
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// An axis-aligned box `[min, max]` (closed; a box with `min = max` along an axis is flat).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Aabb {
    pub min: DVec3,
    pub max: DVec3,
}

/// Where the ray's line is inside a box: `t_near ≤ t_far`, with the axes of the faces crossed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Slab {
    pub t_near: f64,
    pub t_far: f64,
    /// Axis of the face where the line enters (3 when no slab bounds it from below: `t_near` is
    /// `−∞`).
    pub near_axis: usize,
    /// Axis of the face where the line leaves (3 when `t_far` is `+∞`).
    pub far_axis: usize,
}

/// The unit roundoff of f64.
const U: f64 = f64::EPSILON / 2.0;

/// The slab of one axis: the parameters `(t_0, t_1)`, `t_0 ≤ t_1`, where the line is between
/// the planes `x = lo` and `x = hi` (`(−∞, ∞)` for a line parallel to them and between them),
/// or `None` for a parallel line outside.
fn axis_slab(o: f64, d: f64, lo: f64, hi: f64) -> Option<(f64, f64)> {
    if d == 0.0 {
        // Parallel to this slab: inside it everywhere or nowhere; no 0·∞ is ever formed.
        return (o >= lo && o <= hi).then_some((f64::NEG_INFINITY, f64::INFINITY));
    }
    let (t0, t1) = ((lo - o) / d, (hi - o) / d);
    Some(if d < 0.0 { (t1, t0) } else { (t0, t1) })
}

impl Aabb {
    /// The box containing nothing (its `min` exceeds its `max`).
    pub const EMPTY: Aabb = Aabb {
        min: DVec3::INFINITY,
        max: DVec3::NEG_INFINITY,
    };
    /// All of space: the bounds of unbounded shapes (planes, infinite quadrics).
    pub const EVERYTHING: Aabb = Aabb {
        min: DVec3::NEG_INFINITY,
        max: DVec3::INFINITY,
    };

    /// The box `[min, max]`; NaN components or `min > max` along an axis are errors naming
    /// `min`/`max`. Infinite components are allowed (half-spaces, slabs).
    pub fn new(min: DVec3, max: DVec3) -> Result<Aabb, Error> {
        if min.is_nan() {
            return Err(Error::param("min", "must not be NaN"));
        }
        if max.is_nan() {
            return Err(Error::param("max", "must not be NaN"));
        }
        if min.cmpgt(max).any() {
            return Err(Error::param("max", "must be ≥ min on every axis"));
        }
        Ok(Aabb { min, max })
    }

    /// The smallest box containing the points; [`Aabb::EMPTY`] for none.
    pub fn from_points(points: impl IntoIterator<Item = DVec3>) -> Aabb {
        points.into_iter().fold(Aabb::EMPTY, |b, p| Aabb {
            min: b.min.min(p),
            max: b.max.max(p),
        })
    }

    pub fn is_empty(&self) -> bool {
        self.min.cmpgt(self.max).any()
    }

    pub fn union(&self, o: &Aabb) -> Aabb {
        Aabb {
            min: self.min.min(o.min),
            max: self.max.max(o.max),
        }
    }

    /// The common part (possibly [`Aabb::is_empty`]).
    pub fn intersection(&self, o: &Aabb) -> Aabb {
        Aabb {
            min: self.min.max(o.min),
            max: self.max.min(o.max),
        }
    }

    pub fn contains(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    /// Whether every bound is finite.
    pub fn is_finite(&self) -> bool {
        self.min.is_finite() && self.max.is_finite()
    }

    /// The interval of the ray's line inside the box, or `None` when the line misses it (or
    /// the box is empty, or the ray is degenerate). See the module comment for zero direction
    /// components and origins on a face.
    pub fn slab(&self, ray: &Ray64) -> Option<Slab> {
        if self.is_empty() || !ray.origin.is_finite() {
            return None;
        }
        let mut s = Slab {
            t_near: f64::NEG_INFINITY,
            t_far: f64::INFINITY,
            near_axis: 3,
            far_axis: 3,
        };
        for axis in 0..3 {
            let (t0, t1) = axis_slab(
                ray.origin[axis],
                ray.direction[axis],
                self.min[axis],
                self.max[axis],
            )?;
            if t0 > s.t_near {
                s.t_near = t0;
                s.near_axis = axis;
            }
            if t1 < s.t_far {
                s.t_far = t1;
                s.far_axis = axis;
            }
        }
        (s.t_near <= s.t_far).then_some(s)
    }

    /// Whether the ray may meet the box inside `(t_min, t_max)`: the bounding-volume test. It
    /// is conservative — each slab parameter carries at most two roundings (`(x_k − x_0)/u_x`),
    /// so the interval is widened by `4u·(|t_near| + |t_far|)` and a ray that grazes a face of the
    /// box (and so may still hit a primitive inside) is never rejected by rounding.
    pub fn hits(&self, ray: &Ray64, t_min: f64, t_max: f64) -> bool {
        if self.is_empty() {
            return false;
        }
        let mut t_near = t_min;
        let mut t_far = t_max;
        let mut slack: f64 = 0.0;
        for axis in 0..3 {
            let Some((t0, t1)) = axis_slab(
                ray.origin[axis],
                ray.direction[axis],
                self.min[axis],
                self.max[axis],
            ) else {
                return false;
            };
            t_near = t_near.max(t0);
            t_far = t_far.min(t1);
            for t in [t0, t1] {
                if t.is_finite() {
                    slack = slack.max(4.0 * U * t.abs());
                }
            }
        }
        t_near <= t_far + 2.0 * slack
    }

    /// The box as an object: the entering face in `(t_min, t_max)`, or else the leaving face
    /// (from inside), with the face's outward normal and `uv` in `[0, 1]²` across the face (the
    /// two other axes in cyclic order). A flat or infinite box can be hit on its finite faces
    /// only.
    pub fn intersect(&self, ray: &Ray64, t_min: f64, t_max: f64) -> Option<Hit> {
        let s = self.slab(ray)?;
        let in_range = |t: f64| t > t_min && t < t_max && t.is_finite();
        let (t, axis, outward_sign) = if in_range(s.t_near) {
            // Entering through the face the ray runs into: its normal opposes u along the axis.
            (s.t_near, s.near_axis, -ray.direction[s.near_axis].signum())
        } else if in_range(s.t_far) {
            (s.t_far, s.far_axis, ray.direction[s.far_axis].signum())
        } else {
            return None;
        };
        let mut n = DVec3::ZERO;
        n[axis] = outward_sign;
        let mut p = ray.at(t);
        // The face coordinate is known exactly.
        p[axis] = if outward_sign > 0.0 {
            self.max[axis]
        } else {
            self.min[axis]
        };
        let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
        let uv = |k: usize| {
            let w = self.max[k] - self.min[k];
            if w > 0.0 && w.is_finite() {
                ((p[k] - self.min[k]) / w).clamp(0.0, 1.0)
            } else {
                0.0
            }
        };
        Some(Hit::at_point(
            ray,
            t,
            p,
            n,
            0,
            Some(DVec2::new(uv(i), uv(j))),
        ))
    }

    /// The outward normal of the face nearest to `p` (for a point on the surface).
    pub fn normal_at(&self, p: DVec3) -> DVec3 {
        let mut best = (f64::INFINITY, DVec3::X);
        for axis in 0..3 {
            for (bound, sign) in [(self.min[axis], -1.0), (self.max[axis], 1.0)] {
                let d = (p[axis] - bound).abs();
                if d < best.0 {
                    let mut n = DVec3::ZERO;
                    n[axis] = sign;
                    best = (d, n);
                }
            }
        }
        best.1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit() -> Aabb {
        Aabb::new(DVec3::ZERO, DVec3::ONE).unwrap()
    }

    #[test]
    fn zero_direction_components_and_faces() {
        // Along x only, at y = z = 0.5: enters x = 0 at t = 1, leaves x = 1 at t = 2.
        let r = Ray64::new(DVec3::new(-1.0, 0.5, 0.5), DVec3::X).unwrap();
        let s = unit().slab(&r).unwrap();
        assert_eq!(
            (s.t_near, s.t_far, s.near_axis, s.far_axis),
            (1.0, 2.0, 0, 0)
        );
        let h = unit().intersect(&r, 0.0, f64::INFINITY).unwrap();
        assert_eq!((h.t, h.normal), (1.0, -DVec3::X));
        // Parallel to a slab but outside it: a miss, no NaN.
        let r = Ray64::new(DVec3::new(-1.0, 2.0, 0.5), DVec3::X).unwrap();
        assert!(unit().slab(&r).is_none());
        // In the plane of a face (y = 1 exactly), parallel to it: closed box, so inside.
        let r = Ray64::new(DVec3::new(-1.0, 1.0, 0.5), DVec3::X).unwrap();
        assert!(unit().slab(&r).is_some());
        // Origin on the face x = 0 going in: t = 0 is excluded, the exit face is hit.
        let r = Ray64::new(DVec3::new(0.0, 0.5, 0.5), DVec3::X).unwrap();
        let h = unit().intersect(&r, 0.0, f64::INFINITY).unwrap();
        assert_eq!((h.t, h.normal, h.front), (1.0, DVec3::X, false));
        // … and going out: nothing.
        let r = Ray64::new(DVec3::new(0.0, 0.5, 0.5), -DVec3::X).unwrap();
        assert!(unit().intersect(&r, 0.0, f64::INFINITY).is_none());
    }

    #[test]
    fn everything_and_empty() {
        let r = Ray64::new(DVec3::ZERO, DVec3::new(1.0, -2.0, 0.0)).unwrap();
        assert!(Aabb::EVERYTHING.hits(&r, 0.0, f64::INFINITY));
        assert!(Aabb::EVERYTHING.intersect(&r, 0.0, f64::INFINITY).is_none());
        assert!(!Aabb::EMPTY.hits(&r, 0.0, f64::INFINITY));
        assert!(Aabb::new(DVec3::ONE, DVec3::ZERO).is_err());
        assert!(Aabb::from_points([]).is_empty());
    }
}
