//! Reducing object-intersection calculations (slides 63–69): structures that let a ray test only
//! the few primitives near its path instead of all of them.
//!
//! - [`Aggregate`] is the one interface: the closest hit and "any hit" (the shadow feeler's
//!   question) of a ray over a set of primitives. Brute force, the [`bvh`], the [`grid`] and the
//!   [`octree`] implement it, and so does [`Accelerated`], the scene of [`Shape`]s a tracer and
//!   `illum cast` build once and query in place of [`super::closest_hit`];
//! - [`Primitives`] is what a structure is built over: boxes to sort, an exact test to run;
//!   [`ShapeSet`] holds a scene's shapes with its meshes split into triangles;
//! - [`bvh`] the bounding-volume hierarchy (binned SAH, four boxes per node in f32 so that one
//!   SIMD slab test checks them all), [`grid`] the regular grid with the incremental traversal
//!   of slides 67–68 ([`traversal`]), [`grid_trace`] its step trace with the trial exit plane
//!   of slide 69,
//!   [`octree`] the octree ([`octree_view`] its trace for the widget), [`plan`] when a
//!   structure pays off, [`raydef`] the benchmark rays, [`objects`] and [`compare`] the scene
//!   and the side-by-side comparison of the widget, [`parallel`] casting on several threads.
//!
//! **Exactness.** Every structure returns exactly the hit brute force returns: the same `t`, and
//! of several primitives hit at that same `t` the one brute force tests first (the smallest
//! [`Primitives::key`]). Boxes and cells only decide what is tested, conservatively (a box test
//! never rejects a box that holds a hit, whatever its rounding); the tests themselves are the
//! primitives' own, run in the same precision on the same ray.

pub mod bvh;
pub mod compare;
pub mod grid;
pub mod grid_trace;
pub mod objects;
pub mod octree;
pub mod octree_view;
pub mod parallel;
pub mod plan;
pub mod primitives;
pub mod raydef;
pub mod traversal;

pub use bvh::Bvh;
pub use grid::Grid;
pub use octree::Octree;
pub use plan::{choose, Choice, CROSSOVER};
pub use primitives::ShapeSet;

use super::aabb::Aabb;
use super::counts::Counts;
use super::hit::Hit;
use super::ray::Ray64;
use super::shape::{self, Shape};
use super::watertight::TriangleHit;
use crate::error::Error;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A set of primitives searched as one: what a tracer asks of its scene.
pub trait Aggregate {
    /// The nearest hit in the open interval `(t_min, t_max)`, adding the work to `counts`.
    fn closest_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> Option<Hit>;

    /// Whether anything is hit in `(t_min, t_max)`; stops at the first hit found.
    fn any_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> bool;

    /// The nearest hit of each of `rays`, appended to `out` in order: the same hits as
    /// [`Aggregate::closest_hit`] ray by ray. Neighbouring rays given together may be traced
    /// together (the BVH takes them as packets).
    fn closest_hits(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
        out: &mut Vec<Option<Hit>>,
    ) {
        one_by_one(self, rays, t_min, t_max, counts, out);
    }

    /// [`Aggregate::closest_hits`] with each hit cut down to a [`BriefHit`] (the same numbers;
    /// a structure that can skip the rest of the hit does).
    fn closest_briefs(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
        out: &mut Vec<Option<BriefHit>>,
    ) {
        one_by_one_brief(self, rays, t_min, t_max, counts, out);
    }
}

/// The nearest hit of each of `rays` by [`Aggregate::closest_hit`], ray by ray, appended to
/// `out` (what [`Aggregate::closest_hits`] does where nothing is traced together).
pub fn one_by_one<A: Aggregate + ?Sized>(
    scene: &A,
    rays: &[Ray64],
    t_min: f64,
    t_max: f64,
    counts: &mut Counts,
    out: &mut Vec<Option<Hit>>,
) {
    out.extend(
        rays.iter()
            .map(|r| scene.closest_hit(r, t_min, t_max, counts)),
    );
}

/// The part of a [`Hit`] a picture of primary rays needs: where along the ray, what was hit,
/// and the unit normal there (the same numbers as the full hit's). What
/// [`Aggregate::closest_briefs`] gives, without the point, the surface parameters and the side
/// a full hit also works out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BriefHit {
    pub t: f64,
    pub object: u32,
    pub primitive: u32,
    pub normal: DVec3,
}

impl From<&Hit> for BriefHit {
    fn from(h: &Hit) -> BriefHit {
        BriefHit {
            t: h.t,
            object: h.object,
            primitive: h.primitive,
            normal: h.normal,
        }
    }
}

/// [`one_by_one`] with each hit cut down to a [`BriefHit`].
pub fn one_by_one_brief<A: Aggregate + ?Sized>(
    scene: &A,
    rays: &[Ray64],
    t_min: f64,
    t_max: f64,
    counts: &mut Counts,
    out: &mut Vec<Option<BriefHit>>,
) {
    out.extend(rays.iter().map(|r| {
        scene
            .closest_hit(r, t_min, t_max, counts)
            .map(|h| BriefHit::from(&h))
    }));
}

/// What a test found, before it is turned into a [`Hit`] (only the winner is).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Found {
    Triangle(TriangleHit<f64>),
    Hit(Hit),
}

impl Found {
    pub fn t(&self) -> f64 {
        match self {
            Found::Triangle(h) => h.t,
            Found::Hit(h) => h.t,
        }
    }
}

/// Primitives a structure is built over. Each has a finite box and an exact ray test; `key`
/// gives the order brute force tests them in, which decides between hits at the same `t`.
pub trait Primitives: Sync {
    /// What a ray computes once before any primitive is tested (the watertight test's shear).
    type Prepared;
    fn len(&self) -> usize;
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// A finite box containing primitive `k`.
    fn bounds(&self, k: usize) -> Aabb;
    fn prepare(&self, ray: &Ray64) -> Self::Prepared;
    /// The exact test of primitive `k` in `(t_min, t_max)`, counting it.
    fn test(
        &self,
        prepared: &Self::Prepared,
        ray: &Ray64,
        k: usize,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Found>;
    /// The tests of primitive `k` for two rays at once (each with its own `t_max`): the same
    /// results as two calls of [`Primitives::test`], which a set may run side by side.
    #[inline(always)]
    fn test_pair(
        &self,
        prepared: [&Self::Prepared; 2],
        rays: [&Ray64; 2],
        k: usize,
        t_min: f64,
        t_max: [f64; 2],
        counts: &mut Counts,
    ) -> [Option<Found>; 2] {
        test_each(self, prepared, rays, k, t_min, t_max, counts)
    }
    /// The full hit of what `test` found for primitive `k`.
    fn hit(&self, ray: &Ray64, k: usize, found: &Found) -> Hit;
    /// The same cut down to a [`BriefHit`] (a set may skip what the brief hit leaves out).
    fn brief(&self, ray: &Ray64, k: usize, found: &Found) -> BriefHit {
        BriefHit::from(&self.hit(ray, k, found))
    }
    /// Brute force's testing order: of two hits at the same `t` the smaller key wins.
    fn key(&self, k: usize) -> u64;
    /// Puts primitive `order[i]` at index `i` (a BVH stores each leaf's primitives together).
    fn reorder(&mut self, order: &[u32]);
}

/// The nearest candidate so far of a closest-hit search, with brute force's tie rule.
#[derive(Debug, Clone, Copy)]
pub struct Best {
    pub t: f64,
    pub k: usize,
    pub key: u64,
    pub found: Found,
}

/// One ray's search over primitives: the ray, its interval and what it prepared once.
pub struct Query<'a, P: Primitives> {
    pub prims: &'a P,
    pub ray: &'a Ray64,
    pub prepared: P::Prepared,
    pub t_min: f64,
    pub t_max: f64,
}

impl<'a, P: Primitives> Query<'a, P> {
    pub fn new(prims: &'a P, ray: &'a Ray64, t_min: f64, t_max: f64) -> Self {
        Query {
            prims,
            ray,
            prepared: prims.prepare(ray),
            t_min,
            t_max,
        }
    }

    /// Tests primitive `k` against the best hit so far and keeps it if it is nearer, or as
    /// near and first in brute force's order. A test limited to `t ≤ best.t` (the next float
    /// above it, as tests take open intervals) sees every candidate that could win.
    #[inline]
    pub fn consider(&self, k: usize, best: &mut Option<Best>, counts: &mut Counts) {
        let found = self.prims.test(
            &self.prepared,
            self.ray,
            k,
            self.t_min,
            self.limit(best),
            counts,
        );
        self.keep(k, found, best);
    }

    /// [`Query::consider`] of primitive `k` for two queries with the same primitives and
    /// `t_min`, tested side by side ([`Primitives::test_pair`]).
    #[inline]
    pub fn consider_pair(
        q: [&Self; 2],
        k: usize,
        [b0, b1]: [&mut Option<Best>; 2],
        counts: &mut Counts,
    ) {
        let limit = [q[0].limit(b0), q[1].limit(b1)];
        let [f0, f1] = q[0].prims.test_pair(
            [&q[0].prepared, &q[1].prepared],
            [q[0].ray, q[1].ray],
            k,
            q[0].t_min,
            limit,
            counts,
        );
        q[0].keep(k, f0, b0);
        q[1].keep(k, f1, b1);
    }

    /// The upper end of a test's interval: up to and including the best hit so far.
    #[inline(always)]
    fn limit(&self, best: &Option<Best>) -> f64 {
        best.map_or(self.t_max, |b| b.t.next_up())
    }

    /// Keeps `found` (of primitive `k`) when it beats `best`.
    #[inline(always)]
    fn keep(&self, k: usize, found: Option<Found>, best: &mut Option<Best>) {
        if let Some(found) = found {
            let t = found.t();
            let key = self.prims.key(k);
            if best.is_none_or(|b| t < b.t || (t == b.t && key < b.key)) {
                *best = Some(Best { t, k, key, found });
            }
        }
    }

    /// Whether primitive `k` is hit anywhere in the interval (the shadow feeler's test).
    #[inline]
    pub fn blocks(&self, k: usize, counts: &mut Counts) -> bool {
        self.prims
            .test(&self.prepared, self.ray, k, self.t_min, self.t_max, counts)
            .is_some()
    }

    /// The full hit of the winner.
    pub fn hit(&self, best: Option<Best>) -> Option<Hit> {
        best.map(|b| self.prims.hit(self.ray, b.k, &b.found))
    }

    /// The winner's [`BriefHit`].
    pub fn brief(&self, best: Option<Best>) -> Option<BriefHit> {
        best.map(|b| self.prims.brief(self.ray, b.k, &b.found))
    }
}

/// [`Primitives::test_pair`] as two calls of [`Primitives::test`].
#[inline(always)]
pub fn test_each<P: Primitives + ?Sized>(
    prims: &P,
    prepared: [&P::Prepared; 2],
    rays: [&Ray64; 2],
    k: usize,
    t_min: f64,
    t_max: [f64; 2],
    counts: &mut Counts,
) -> [Option<Found>; 2] {
    [0, 1].map(|l| prims.test(prepared[l], rays[l], k, t_min, t_max[l], counts))
}

/// Brute force over primitives: every one tested, in key order.
pub fn brute_force<P: Primitives>(
    prims: &P,
    ray: &Ray64,
    t_min: f64,
    t_max: f64,
    counts: &mut Counts,
) -> Option<Hit> {
    let q = Query::new(prims, ray, t_min, t_max);
    let mut best = None;
    for k in 0..prims.len() {
        q.consider(k, &mut best, counts);
    }
    q.hit(best)
}

/// The structures to choose from (`illum cast --accel`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Structure {
    /// Brute force: every object tested ([`super::closest_hit`]).
    None,
    Bvh,
    Grid,
    Octree,
}

impl Structure {
    pub const ALL: [Structure; 4] = [
        Structure::None,
        Structure::Bvh,
        Structure::Grid,
        Structure::Octree,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Structure::None => "none",
            Structure::Bvh => "bvh",
            Structure::Grid => "grid",
            Structure::Octree => "octree",
        }
    }

    pub fn parse(s: &str) -> Result<Structure, Error> {
        Structure::ALL
            .into_iter()
            .find(|x| x.name() == s)
            .ok_or_else(|| {
                Error::param(
                    "accel",
                    format!("unknown structure '{s}' (known: none, bvh, grid, octree)"),
                )
            })
    }
}

/// A built structure over a set of primitives: one `match` per operation.
pub enum Built<P: Primitives> {
    Bvh(Bvh<P>),
    Grid(Grid<P>),
    Octree(Octree<P>),
}

impl<P: Primitives> Built<P> {
    /// Builds `structure` over `prims` (`None` for brute force, which needs no build).
    pub fn new(structure: Structure, prims: P) -> Option<Built<P>> {
        match structure {
            Structure::None => None,
            Structure::Bvh => Some(Built::Bvh(Bvh::build(prims))),
            Structure::Grid => Some(Built::Grid(Grid::build(prims))),
            Structure::Octree => Some(Built::Octree(Octree::build(prims))),
        }
    }

    pub fn primitives(&self) -> &P {
        match self {
            Built::Bvh(b) => &b.prims,
            Built::Grid(g) => &g.prims,
            Built::Octree(o) => &o.prims,
        }
    }

    /// Bytes the structure itself holds (not counting the primitives).
    pub fn memory_bytes(&self) -> usize {
        match self {
            Built::Bvh(b) => b.memory_bytes(),
            Built::Grid(g) => g.memory_bytes(),
            Built::Octree(o) => o.memory_bytes(),
        }
    }
}

impl<P: Primitives> Aggregate for Built<P> {
    fn closest_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, c: &mut Counts) -> Option<Hit> {
        match self {
            Built::Bvh(b) => b.closest_hit(ray, t_min, t_max, c),
            Built::Grid(g) => g.closest_hit(ray, t_min, t_max, c),
            Built::Octree(o) => o.closest_hit(ray, t_min, t_max, c),
        }
    }

    fn any_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, c: &mut Counts) -> bool {
        match self {
            Built::Bvh(b) => b.any_hit(ray, t_min, t_max, c),
            Built::Grid(g) => g.any_hit(ray, t_min, t_max, c),
            Built::Octree(o) => o.any_hit(ray, t_min, t_max, c),
        }
    }

    fn closest_hits(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        c: &mut Counts,
        out: &mut Vec<Option<Hit>>,
    ) {
        match self {
            Built::Bvh(b) => b.closest_hits(rays, t_min, t_max, c, out),
            Built::Grid(g) => g.closest_hits(rays, t_min, t_max, c, out),
            Built::Octree(o) => o.closest_hits(rays, t_min, t_max, c, out),
        }
    }

    fn closest_briefs(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        c: &mut Counts,
        out: &mut Vec<Option<BriefHit>>,
    ) {
        match self {
            Built::Bvh(b) => b.closest_briefs(rays, t_min, t_max, c, out),
            Built::Grid(g) => g.closest_briefs(rays, t_min, t_max, c, out),
            Built::Octree(o) => o.closest_briefs(rays, t_min, t_max, c, out),
        }
    }
}

/// The primitives a structure over `shapes` is built over: a mesh's triangles one by one,
/// every other shape with finite bounds as one (what the plan counts).
pub fn primitive_count(shapes: &[Shape]) -> usize {
    shapes
        .iter()
        .map(|s| match s {
            Shape::Mesh(m) => m.triangles.len(),
            Shape::Triangle(_) => 1,
            other => {
                let b = other.bounds();
                (b.is_finite() && !b.is_empty()) as usize
            }
        })
        .sum()
}

/// A scene of shapes ready to be traced: brute force over the list, or a structure over its
/// bounded primitives with the unbounded ones (planes, infinite quadrics) tested by every ray.
/// Hits report `object` (the index into the shapes given) and `primitive` as
/// [`super::closest_hit`] does.
pub struct Accelerated {
    pub structure: Structure,
    shapes: Vec<Shape>,
    built: Option<Built<ShapeSet>>,
    /// Indices of the shapes without finite bounds.
    unbounded: Vec<usize>,
}

impl Accelerated {
    /// Builds `structure` over `shapes` (the shapes are kept for brute force and for the
    /// unbounded ones).
    pub fn build(shapes: Vec<Shape>, structure: Structure) -> Accelerated {
        let (set, unbounded) = ShapeSet::new(&shapes);
        Accelerated {
            structure,
            built: Built::new(structure, set),
            shapes,
            unbounded,
        }
    }

    /// The structure chosen by the [`plan`] for this many primitives, built.
    pub fn planned(shapes: Vec<Shape>) -> (Accelerated, Choice) {
        let choice = choose(primitive_count(&shapes));
        (Accelerated::build(shapes, choice.structure), choice)
    }

    pub fn shapes(&self) -> &[Shape] {
        &self.shapes
    }

    /// Bytes the structure holds (0 for brute force).
    pub fn memory_bytes(&self) -> usize {
        self.built.as_ref().map_or(0, Built::memory_bytes)
    }

    /// The nearest hit among the unbounded shapes, `object` set.
    fn unbounded_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, c: &mut Counts) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        for &i in &self.unbounded {
            let limit = best.map_or(t_max, |h| h.t);
            if let Some(mut h) =
                super::hit::Intersect::intersect_counted(&self.shapes[i], ray, t_min, limit, c)
            {
                h.object = i as u32;
                best = Some(h);
            }
        }
        best
    }
}

impl Aggregate for Accelerated {
    fn closest_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, c: &mut Counts) -> Option<Hit> {
        let Some(built) = &self.built else {
            return shape::closest_hit(&self.shapes, ray, t_min, t_max, c);
        };
        let far = self.unbounded_hit(ray, t_min, t_max, c);
        // The structure's hit up to (and including) the unbounded one's t, for the tie rule.
        let limit = far.map_or(t_max, |h| h.t.next_up());
        let near = built.closest_hit(ray, t_min, limit, c);
        match (near, far) {
            (Some(n), Some(f)) => {
                // Brute force tests objects in order: at equal t the lower index wins.
                Some(if n.t < f.t || (n.t == f.t && n.object < f.object) {
                    n
                } else {
                    f
                })
            }
            (n, f) => n.or(f),
        }
    }

    fn any_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, c: &mut Counts) -> bool {
        let Some(built) = &self.built else {
            return shape::any_hit(&self.shapes, ray, t_min, t_max, c);
        };
        self.unbounded.iter().any(|&i| {
            super::hit::Intersect::intersect_counted(&self.shapes[i], ray, t_min, t_max, c)
                .is_some()
        }) || built.any_hit(ray, t_min, t_max, c)
    }

    fn closest_hits(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        c: &mut Counts,
        out: &mut Vec<Option<Hit>>,
    ) {
        match &self.built {
            // Without unbounded shapes the structure's hits are the scene's.
            Some(built) if self.unbounded.is_empty() => {
                built.closest_hits(rays, t_min, t_max, c, out)
            }
            _ => one_by_one(self, rays, t_min, t_max, c, out),
        }
    }

    fn closest_briefs(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        c: &mut Counts,
        out: &mut Vec<Option<BriefHit>>,
    ) {
        match &self.built {
            Some(built) if self.unbounded.is_empty() => {
                built.closest_briefs(rays, t_min, t_max, c, out)
            }
            _ => one_by_one_brief(self, rays, t_min, t_max, c, out),
        }
    }
}
