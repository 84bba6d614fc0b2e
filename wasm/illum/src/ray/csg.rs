//! Constructive solid geometry by classifying ray intervals (slide 55: "CSG: recursive
//! evaluation"). Each closed leaf reports the parts of the ray's line inside it; an operator
//! node combines its children's lists by a sweep over their boundaries — union keeps where
//! either is inside, intersection where both are, difference where the left is and the right
//! is not — and the first boundary in `(t_min, t_max)` of the root's list is the hit.
//!
//! **Normals.** Every boundary carries the outward normal of the leaf surface it lies on. The
//! right operand of a difference is turned inside out, so its normals are flipped (twice-flipped
//! normals of a nested difference come out right by the same rule).
//!
//! **Coincident surfaces.** The operations are *regularised*: all boundaries at one `t` are
//! applied together and only a change of the combined inside/outside state makes a boundary, so
//! parts of zero length vanish. Hence two solids touching along a face unite into one piece with
//! no internal surface; their intersection along that face is empty; subtracting a solid that
//! shares a face with the minuend leaves no skin on that face. Where surfaces of both operands
//! coincide at the boundary that *is* made, the left operand's surface (its normal, leaf index
//! and `uv`) is the one reported.
//!
//! **Leaving out work.** An operator whose bounding box the ray misses contributes nothing, and
//! an empty left side of an intersection or a difference makes the right side unnecessary; both
//! are counted.

use super::aabb::Aabb;
use super::counts::Counts;
use super::hit::{Hit, Intersect};
use super::quadric::Quadric;
use super::ray::Ray64;
use super::sphere::Sphere;
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// A closed primitive solid that can be a CSG leaf.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Solid {
    Sphere(Sphere),
    Box(Aabb),
    /// The solid `Q ≤ 0`, cut by its clip box (which then also caps it) when it has one.
    Quadric(Quadric),
}

/// The three operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Op {
    Union,
    Intersection,
    Difference,
}

/// One end of an inside part: where it is, the outward normal of the result there, and the
/// leaf surface it lies on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Boundary {
    pub t: f64,
    pub normal: DVec3,
    pub leaf: u32,
    pub uv: Option<DVec2>,
}

/// A part of the line inside a solid, `enter..exit`; `None` is an unbounded end.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Span {
    pub enter: Option<Boundary>,
    pub exit: Option<Boundary>,
}

impl Span {
    pub fn t_in(&self) -> f64 {
        self.enter.map_or(f64::NEG_INFINITY, |b| b.t)
    }
    pub fn t_out(&self) -> f64 {
        self.exit.map_or(f64::INFINITY, |b| b.t)
    }
}

/// A CSG tree. Leaves are numbered depth-first from 0 (the `primitive` of a hit).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Csg {
    Leaf {
        solid: Solid,
        id: u32,
    },
    Node {
        op: Op,
        left: Box<Csg>,
        right: Box<Csg>,
        /// A box containing the result, for the rejection test.
        bounds: Aabb,
        leaves: u32,
    },
}

impl Solid {
    /// A box containing the solid ([`Aabb::EVERYTHING`] for an unbounded quadric).
    pub fn bounds(&self) -> Aabb {
        match self {
            Solid::Sphere(s) => Aabb {
                min: s.center - DVec3::splat(s.radius),
                max: s.center + DVec3::splat(s.radius),
            },
            Solid::Box(b) => *b,
            Solid::Quadric(q) => q.bounds(),
        }
    }

    /// Whether the point is inside or on the solid.
    pub fn contains(&self, p: DVec3) -> bool {
        match self {
            Solid::Sphere(s) => s.contains(p),
            Solid::Box(b) => b.contains(p),
            Solid::Quadric(q) => q.contains(p),
        }
    }

    /// The parts of the ray's whole line inside the solid, with outward normals at the ends.
    pub fn spans(&self, ray: &Ray64, leaf: u32, counts: &mut Counts) -> Vec<Span> {
        let at = |t: f64, normal: DVec3, uv: Option<DVec2>| Boundary {
            t,
            normal: normal.normalize_or(-ray.direction.normalize()),
            leaf,
            uv,
        };
        match self {
            Solid::Sphere(s) => {
                counts.sphere += 1;
                match s.interval(ray) {
                    Some([t0, t1]) if t0 < t1 => {
                        let end = |t: f64| {
                            let n = s.normal_at(ray.at(t));
                            at(t, n, Some(super::sphere::sphere_uv(n)))
                        };
                        vec![Span {
                            enter: Some(end(t0)),
                            exit: Some(end(t1)),
                        }]
                    }
                    _ => vec![],
                }
            }
            Solid::Box(b) => {
                counts.aabb += 1;
                box_spans(b, ray, leaf)
            }
            Solid::Quadric(q) => {
                counts.quadric += 1;
                let spans: Vec<Span> = q
                    .intervals(ray)
                    .into_iter()
                    .map(|[t0, t1]| {
                        let end = |t: f64| {
                            t.is_finite()
                                .then(|| at(t, q.gradient(q.refine(ray.at(t))), None))
                        };
                        Span {
                            enter: end(t0),
                            exit: end(t1),
                        }
                    })
                    .collect();
                match q.clip {
                    Some(clip) => {
                        counts.aabb += 1;
                        combine(Op::Intersection, &spans, &box_spans(&clip, ray, leaf))
                    }
                    None => spans,
                }
            }
        }
    }
}

/// The box's span, its ends on the faces the slab test names.
fn box_spans(b: &Aabb, ray: &Ray64, leaf: u32) -> Vec<Span> {
    let Some(s) = b.slab(ray) else {
        return vec![];
    };
    if s.t_near >= s.t_far || s.t_near.is_nan() {
        return vec![];
    }
    let face = |t: f64, axis: usize, sign: f64| {
        (axis < 3 && t.is_finite()).then(|| {
            let mut n = DVec3::ZERO;
            n[axis] = sign;
            Boundary {
                t,
                normal: n,
                leaf,
                uv: None,
            }
        })
    };
    let d = ray.direction;
    vec![Span {
        enter: face(s.t_near, s.near_axis, -d[s.near_axis.min(2)].signum()),
        exit: face(s.t_far, s.far_axis, d[s.far_axis.min(2)].signum()),
    }]
}

/// Combines two sorted lists of disjoint spans by `op` (regularised; see the module comment).
/// The right operand's normals are flipped for a difference.
pub fn combine(op: Op, a: &[Span], b: &[Span]) -> Vec<Span> {
    let flip = op == Op::Difference;
    // (t, operand: 0 left / 1 right, entering?, boundary), left first on equal t.
    let mut events: Vec<(f64, u8, bool, Boundary)> = Vec::with_capacity(2 * (a.len() + b.len()));
    for (side, list) in [(0u8, a), (1u8, b)] {
        for s in list {
            for (end, entering) in [(s.enter, true), (s.exit, false)] {
                if let Some(mut bd) = end {
                    if side == 1 && flip {
                        bd.normal = -bd.normal;
                    }
                    events.push((bd.t, side, entering, bd));
                }
            }
        }
    }
    events.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    let starts_inside = |list: &[Span]| list.first().is_some_and(|s| s.enter.is_none());
    let mut inside = [starts_inside(a), starts_inside(b)];
    let state = |inside: &[bool; 2]| match op {
        Op::Union => inside[0] || inside[1],
        Op::Intersection => inside[0] && inside[1],
        Op::Difference => inside[0] && !inside[1],
    };
    let mut current = state(&inside);
    let mut out = Vec::new();
    let mut open: Option<Option<Boundary>> = current.then_some(None);
    let mut i = 0;
    while i < events.len() {
        let t = events[i].0;
        let group_start = i;
        while i < events.len() && events[i].0 == t {
            inside[events[i].1 as usize] = events[i].2;
            i += 1;
        }
        let next = state(&inside);
        if next != current {
            // The left operand's surface wins where both have a boundary here (events of a
            // group are ordered left first).
            let bd = events[group_start].3;
            if next {
                open = Some(Some(bd));
            } else if let Some(enter) = open.take() {
                out.push(Span {
                    enter,
                    exit: Some(bd),
                });
            }
            current = next;
        }
    }
    if let Some(enter) = open {
        out.push(Span { enter, exit: None });
    }
    out
}

impl Csg {
    /// A leaf.
    pub fn leaf(solid: Solid) -> Csg {
        Csg::Leaf { solid, id: 0 }
    }

    pub fn union(a: Csg, b: Csg) -> Csg {
        Csg::node(Op::Union, a, b)
    }

    pub fn intersection(a: Csg, b: Csg) -> Csg {
        Csg::node(Op::Intersection, a, b)
    }

    pub fn difference(a: Csg, b: Csg) -> Csg {
        Csg::node(Op::Difference, a, b)
    }

    /// The operator node `a op b`, renumbering `b`'s leaves after `a`'s.
    pub fn node(op: Op, a: Csg, mut b: Csg) -> Csg {
        let offset = a.leaf_count();
        b.shift_ids(offset);
        let (ba, bb) = (a.bounds(), b.bounds());
        let bounds = match op {
            Op::Union => ba.union(&bb),
            Op::Intersection => ba.intersection(&bb),
            Op::Difference => ba,
        };
        Csg::Node {
            op,
            leaves: offset + b.leaf_count(),
            left: Box::new(a),
            right: Box::new(b),
            bounds,
        }
    }

    fn shift_ids(&mut self, offset: u32) {
        match self {
            Csg::Leaf { id, .. } => *id += offset,
            Csg::Node { left, right, .. } => {
                left.shift_ids(offset);
                right.shift_ids(offset);
            }
        }
    }

    pub fn leaf_count(&self) -> u32 {
        match self {
            Csg::Leaf { .. } => 1,
            Csg::Node { leaves, .. } => *leaves,
        }
    }

    pub fn bounds(&self) -> Aabb {
        match self {
            Csg::Leaf { solid, .. } => solid.bounds(),
            Csg::Node { bounds, .. } => *bounds,
        }
    }

    /// Point membership by the same operators, for checking the interval classification.
    pub fn contains(&self, p: DVec3) -> bool {
        match self {
            Csg::Leaf { solid, .. } => solid.contains(p),
            Csg::Node {
                op, left, right, ..
            } => match op {
                Op::Union => left.contains(p) || right.contains(p),
                Op::Intersection => left.contains(p) && right.contains(p),
                Op::Difference => left.contains(p) && !right.contains(p),
            },
        }
    }

    /// The parts of the ray inside the solid that can matter in `(t_min, t_max)` (parts outside
    /// it may or may not be listed), with the work counted.
    pub fn spans(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> Vec<Span> {
        match self {
            Csg::Leaf { solid, id } => solid.spans(ray, *id, counts),
            Csg::Node {
                op,
                left,
                right,
                bounds,
                ..
            } => {
                counts.aabb += 1;
                if !bounds.hits(ray, t_min, t_max) {
                    counts.saved_by_bounding_box += 1;
                    return vec![];
                }
                counts.csg_node += 1;
                let a = left.spans(ray, t_min, t_max, counts);
                if a.is_empty() && *op != Op::Union {
                    counts.saved_by_csg_short_circuit += 1;
                    return vec![];
                }
                let b = right.spans(ray, t_min, t_max, counts);
                if b.is_empty() {
                    return match op {
                        Op::Intersection => vec![],
                        _ => a,
                    };
                }
                combine(*op, &a, &b)
            }
        }
    }
}

impl Intersect for Csg {
    /// The first boundary of the solid in `(t_min, t_max)`: an entry, or an exit when the ray
    /// starts inside. `primitive` is the leaf's depth-first index.
    fn intersect_counted(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Hit> {
        let spans = self.spans(ray, t_min, t_max, counts);
        spans
            .iter()
            .flat_map(|s| [s.enter, s.exit])
            .flatten()
            .find(|b| b.t > t_min && b.t < t_max)
            .map(|b| Hit::new(ray, b.t, b.normal, b.leaf, b.uv))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box(x0: f64) -> Csg {
        Csg::leaf(Solid::Box(
            Aabb::new(DVec3::new(x0, 0.0, 0.0), DVec3::new(x0 + 1.0, 1.0, 1.0)).unwrap(),
        ))
    }

    #[test]
    fn touching_boxes_unite_without_an_inner_face() {
        let u = Csg::union(unit_box(0.0), unit_box(1.0));
        let r = Ray64::new(DVec3::new(-1.0, 0.5, 0.5), DVec3::X).unwrap();
        let spans = u.spans(&r, 0.0, f64::INFINITY, &mut Counts::default());
        assert_eq!(spans.len(), 1);
        assert_eq!((spans[0].t_in(), spans[0].t_out()), (1.0, 3.0));
        assert_eq!(spans[0].exit.unwrap().leaf, 1);
        // Intersection along the shared face x = 1 is empty; the left box wins coincidences.
        let i = Csg::intersection(unit_box(0.0), unit_box(1.0));
        assert!(i.intersect(&r, 0.0, f64::INFINITY).is_none());
    }
}
