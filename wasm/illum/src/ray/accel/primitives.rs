//! A scene's shapes as primitives for a structure: each triangle of a mesh is a primitive of its
//! own (a mesh of 3,674 triangles is searched triangle by triangle, not as one object), every
//! other bounded shape is one primitive, and shapes without finite bounds are handed back to be
//! tested by every ray.

use super::{test_each, BriefHit, Found, Primitives};
use crate::ray::aabb::Aabb;
use crate::ray::counts::Counts;
use crate::ray::hit::{Hit, Intersect};
use crate::ray::mesh::{triangle_hit, TriangleTest};
use crate::ray::moller_trumbore;
use crate::ray::ray::Ray64;
use crate::ray::shape::Shape;
use crate::ray::watertight::{intersect_pair, intersect_sheared, WatertightRay};
use glam::DVec3;

/// One primitive.
#[derive(Debug, Clone, PartialEq)]
enum Item {
    /// A triangle of a mesh (or a [`Shape::Triangle`]), with the mesh's test.
    Triangle([DVec3; 3], TriangleTest),
    /// Any other bounded shape, by its index into [`ShapeSet::shapes`].
    Shape(u32),
}

/// The bounded primitives of a list of shapes.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeSet {
    items: Vec<Item>,
    /// `object << 32 | primitive`: brute force's order (objects in turn, a mesh's triangles in
    /// turn) and the ids a hit reports.
    keys: Vec<u64>,
    shapes: Vec<Shape>,
}

fn key(object: usize, primitive: usize) -> u64 {
    ((object as u64) << 32) | primitive as u64
}

impl ShapeSet {
    /// The primitives of `shapes`, and the indices of the shapes left out because their bounds
    /// are not finite (planes, unclipped quadrics).
    pub fn new(shapes: &[Shape]) -> (ShapeSet, Vec<usize>) {
        let mut set = ShapeSet {
            items: Vec::new(),
            keys: Vec::new(),
            shapes: Vec::new(),
        };
        let mut unbounded = Vec::new();
        for (i, s) in shapes.iter().enumerate() {
            match s {
                Shape::Mesh(m) => {
                    for k in 0..m.triangles.len() {
                        if let Some(v) = m.triangle(k) {
                            set.items.push(Item::Triangle(v, m.test));
                            set.keys.push(key(i, k));
                        }
                    }
                }
                Shape::Triangle(v) => {
                    set.items.push(Item::Triangle(*v, TriangleTest::Watertight));
                    set.keys.push(key(i, 0));
                }
                _ => {
                    let b = s.bounds();
                    if b.is_finite() && !b.is_empty() {
                        set.items.push(Item::Shape(set.shapes.len() as u32));
                        set.keys.push(key(i, 0));
                        set.shapes.push(s.clone());
                    } else {
                        unbounded.push(i);
                    }
                }
            }
        }
        (set, unbounded)
    }

    /// The triangles of one watertight mesh (the benchmark's case), as object 0.
    pub fn triangles(triangles: impl IntoIterator<Item = [DVec3; 3]>) -> ShapeSet {
        let items: Vec<Item> = triangles
            .into_iter()
            .map(|v| Item::Triangle(v, TriangleTest::Watertight))
            .collect();
        ShapeSet {
            keys: (0..items.len()).map(|k| key(0, k)).collect(),
            items,
            shapes: Vec::new(),
        }
    }

    /// The test of item `k`, shape `s`: out of line, so that the triangles' test stays small
    /// enough to be inlined into the loops over a leaf.
    #[inline(never)]
    fn test_shape(
        &self,
        s: u32,
        ray: &Ray64,
        k: usize,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Found> {
        self.shapes[s as usize]
            .intersect_counted(ray, t_min, t_max, counts)
            .map(|mut h| {
                h.object = (self.keys[k] >> 32) as u32;
                Found::Hit(h)
            })
    }
}

impl Primitives for ShapeSet {
    type Prepared = WatertightRay<DVec3>;

    fn len(&self) -> usize {
        self.items.len()
    }

    fn bounds(&self, k: usize) -> Aabb {
        match &self.items[k] {
            Item::Triangle(v, _) => Aabb::from_points(v.iter().copied()),
            Item::Shape(s) => self.shapes[*s as usize].bounds(),
        }
    }

    fn prepare(&self, ray: &Ray64) -> WatertightRay<DVec3> {
        WatertightRay::new(ray)
    }

    #[inline(always)]
    fn test(
        &self,
        w: &WatertightRay<DVec3>,
        ray: &Ray64,
        k: usize,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Found> {
        match self.items.get(k)? {
            Item::Triangle([a, b, c], test) => {
                counts.triangle += 1;
                match test {
                    // The same arithmetic as the mesh's own test, vertex by vertex, so the
                    // same t to the last bit.
                    TriangleTest::Watertight => {
                        intersect_sheared(w.shear(*a), w.shear(*b), w.shear(*c), t_min, t_max)
                    }
                    TriangleTest::MollerTrumbore => {
                        moller_trumbore::intersect(ray, *a, *b, *c, t_min, t_max)
                    }
                }
                .map(Found::Triangle)
            }
            Item::Shape(s) => self.test_shape(*s, ray, k, t_min, t_max, counts),
        }
    }

    /// Two rays whose sheared frames share their axes test a watertight triangle side by
    /// side; anything else is tested ray by ray.
    #[inline(always)]
    fn test_pair(
        &self,
        w: [&WatertightRay<DVec3>; 2],
        rays: [&Ray64; 2],
        k: usize,
        t_min: f64,
        t_max: [f64; 2],
        counts: &mut Counts,
    ) -> [Option<Found>; 2] {
        if let Some(Item::Triangle(v, TriangleTest::Watertight)) = self.items.get(k) {
            if (w[0].kx, w[0].ky, w[0].kz) == (w[1].kx, w[1].ky, w[1].kz) {
                counts.triangle += 2;
                return intersect_pair(w, *v, t_min, t_max).map(|h| h.map(Found::Triangle));
            }
        }
        test_each(self, w, rays, k, t_min, t_max, counts)
    }

    fn hit(&self, ray: &Ray64, k: usize, found: &Found) -> Hit {
        match (found, &self.items[k]) {
            (Found::Triangle(h), Item::Triangle(v, _)) => {
                let key = self.keys[k];
                let mut hit = triangle_hit(ray, *v, h, key as u32);
                hit.object = (key >> 32) as u32;
                hit
            }
            (Found::Hit(h), _) => *h,
            // A triangle test always finds a triangle hit; this pairing does not occur.
            (Found::Triangle(h), Item::Shape(_)) => Hit::new(ray, h.t, -ray.direction, 0, None),
        }
    }

    fn brief(&self, ray: &Ray64, k: usize, found: &Found) -> BriefHit {
        match (found, &self.items[k]) {
            // The normal as `triangle_hit` gives it, without the point and the barycentrics.
            (Found::Triangle(h), Item::Triangle([a, b, c], _)) => {
                let key = self.keys[k];
                BriefHit {
                    t: h.t,
                    object: (key >> 32) as u32,
                    primitive: key as u32,
                    normal: Hit::unit_normal(ray, (*b - *a).cross(*c - *a)),
                }
            }
            _ => BriefHit::from(&self.hit(ray, k, found)),
        }
    }

    fn key(&self, k: usize) -> u64 {
        self.keys[k]
    }

    fn reorder(&mut self, order: &[u32]) {
        self.items = order
            .iter()
            .map(|&i| self.items[i as usize].clone())
            .collect();
        self.keys = order.iter().map(|&i| self.keys[i as usize]).collect();
    }
}
