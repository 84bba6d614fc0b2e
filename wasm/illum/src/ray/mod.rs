//! Ray-object intersection (slides 55–62): everything a ray tracer needs to find what a ray
//! hits, and the lecture's comparisons of how to compute it.
//!
//! - [`ray`] the ray `P = P_0 + s·u` (f32 and f64), [`hit`] what a hit reports, [`counts`] the
//!   work done and saved;
//! - [`sphere`] naive (slide 57) and stable (slide 58) in both precisions ([`sphere_precision`]
//!   their error curve in f32 as the sphere moves away), [`quadratic`] the
//!   stable quadratic, [`quadric`] general quadrics;
//! - [`plane`], [`polygon`] (front faces, inside-outside test with its step trace),
//!   [`polyhedron`] (bounding-sphere rejection, slides 59–61);
//! - [`watertight`] (Woop, Benthin and Wald) beside [`moller_trumbore`], [`mesh`], [`leaks`] the
//!   latter's leaks on shared edges of closed meshes;
//! - [`aabb`] slab test, [`bounding_sphere`]; [`accel`] the structures that reduce the tests
//!   (bounding-volume hierarchy, regular grid, octree) behind one [`Aggregate`] interface;
//! - [`csg`] union, intersection and difference by ray intervals;
//! - [`patch`] bicubic Bézier patches by Newton's method with a subdivision fallback;
//! - [`shape`] the closed set of all of them, [`closest_hit`] over a list;
//! - [`offset`] the secondary-ray origin offset against self-intersection;
//! - the Whitted tracer (slides 36–54): [`world`] the scene turned into shapes once,
//!   [`primary`] camera rays, [`shadow`] shadow feelers and whole-area-light verdicts,
//!   [`optics`] reflection and refraction, [`trace`] the tracer, [`tree`] the ray tree of a
//!   pixel and [`side_view`] its side view, [`path`] the path tracer it is compared against,
//!   [`diagram`] the slides' diagrams, [`trace_experiments`] their error against run time;
//! - [`experiments`] the error-against-run-time experiments of this module.
//!
//! **Conventions.** Hits are searched in the *open* interval `(t_min, t_max)`: a shadow feeler
//! `P + s·(L − P)` asks for `(0, 1)`, a camera ray for `(0, ∞)`. `t` is always in units of the
//! given direction, which need not be unit length. A hit's normal faces as the surface defines
//! it (outwards for solids) and `front` tells whether the ray arrives on that side.

pub mod aabb;
pub mod accel;
pub mod bounding_sphere;
pub mod counts;
pub mod csg;
pub mod diagram;
pub mod experiments;
pub mod hit;
pub mod leaks;
pub mod mesh;
pub mod moller_trumbore;
pub mod offset;
pub mod optics;
pub mod patch;
pub mod path;
pub mod plane;
pub mod polygon;
pub mod polyhedron;
pub mod primary;
pub mod quadratic;
pub mod quadric;
#[allow(clippy::module_inception)]
pub mod ray;
pub mod real;
pub mod shadow;
pub mod shape;
pub mod side_view;
pub mod sphere;
pub mod sphere_precision;
pub mod trace;
pub mod trace_experiments;
pub mod tree;
pub mod watertight;
pub mod world;

pub use aabb::Aabb;
pub use accel::{Accelerated, Aggregate, Structure};
pub use bounding_sphere::BoundingSphere;
pub use counts::{Counts, SkippedWork};
pub use csg::{Csg, Op, Solid};
pub use experiments::experiments;
pub use hit::{Hit, Intersect};
pub use mesh::{TriangleMesh, TriangleTest};
pub use offset::offset_origin;
pub use patch::{PatchSettings, PatchSurface};
pub use plane::Plane;
pub use polygon::{FaceSelection, FillRule, Polygon};
pub use polyhedron::Polyhedron;
pub use quadric::Quadric;
pub use ray::{Ray, Ray32, Ray64};
pub use real::{Real, Vector};
pub use shape::{any_hit, closest_hit, Shape};
pub use sphere::Sphere;
pub use trace::{TraceOptions, TraceWork, Tracer};
pub use tree::{RayKind, RayNode};
pub use watertight::WatertightRay;
pub use world::{Geometry, World};

use crate::error::Error;

/// `e` with its field path put under `prefix` (`faces[2]` + `vertices` → `faces[2].vertices`).
pub(crate) fn within(prefix: &str, e: Error) -> Error {
    match e {
        Error::InvalidParameter { path, message } => {
            let sep = if path.starts_with('[') { "" } else { "." };
            Error::param(format!("{prefix}{sep}{path}"), message)
        }
        Error::Invalid(message) => Error::Invalid(format!("{prefix}: {message}")),
    }
}
