//! `cargo bench -p illum --bench ray`: the intersection routines of the ray module, brute force
//! (no acceleration structure yet), natively. Prints the median of several runs per case with
//! rays per second; asserts nothing.
//!
//! - sphere: naive and stable, f32 and f64, one ray-sphere test per ray;
//! - the teapot tessellated (6,320 triangles) at 128 × 128 primary rays, watertight against
//!   Möller–Trumbore;
//! - the teapot's 32 Bézier patches at 128 × 128 by Newton's method, with iterations per ray;
//! - a CSG object (a capped cylinder through a ball minus a box) at 256 × 256;
//! - the Whitted tracer on the `raytrace` widget's built-in scene (mirror and glass spheres over
//!   a checkered plane, three lights, depth limit 5) at 512 × 512, one thread: the coarse frame
//!   (one ray per 8 × 8 pixels), the full frame, and rays per second counting every kind.

use glam::{DVec3, Vec3};
use illum::geometry::teapot;
use illum::image::Rows;
use illum::ray::counts::Counts;
use illum::ray::sphere::{roots, Method};
use illum::ray::{
    Aabb, Csg, Geometry, Intersect, PatchSettings, PatchSurface, Quadric, Ray, Ray64, Solid,
    Sphere, TraceOptions, TraceWork, Tracer, TriangleMesh, TriangleTest, World,
};
use illum::sample::Rng;
use illum::scene::presets;
use std::hint::black_box;
use std::time::Instant;

const RUNS: usize = 5;

/// Median seconds of `RUNS` runs of `f`.
fn median(mut f: impl FnMut()) -> f64 {
    let mut s: Vec<f64> = (0..RUNS)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .collect();
    s.sort_by(f64::total_cmp);
    s[RUNS / 2]
}

fn report(name: &str, rays: usize, seconds: f64, extra: &str) {
    println!(
        "{name:<34} {:>9.3} ms  {:>7.2} Mrays/s  {extra}",
        seconds * 1e3,
        rays as f64 / seconds / 1e6
    );
}

/// Pinhole rays over a square image from `eye` towards `look`, half-angle `spread`.
fn camera(side: usize, eye: DVec3, look: DVec3, spread: f64) -> Vec<Ray64> {
    let f = (look - eye).normalize();
    let r = f.cross(DVec3::Z).normalize();
    let u = r.cross(f);
    (0..side * side)
        .map(|k| {
            let (i, j) = ((k % side) as f64, (k / side) as f64);
            let sx = ((i + 0.5) / side as f64 * 2.0 - 1.0) * spread;
            let sy = (1.0 - (j + 0.5) / side as f64 * 2.0) * spread;
            Ray64::new(eye, f + r * sx + u * sy).expect("non-zero direction")
        })
        .collect()
}

fn main() {
    // Spheres: random rays towards a unit sphere at distance 10, in f32 and f64.
    let mut rng = Rng::new(1);
    let n = 1_000_000;
    let rays64: Vec<Ray64> = (0..n)
        .map(|_| {
            // Slopes up to ±0.125 against the sphere's ≈ 0.1: about half miss.
            let d = DVec3::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5, 4.0) * 2.5;
            Ray64::new(DVec3::ZERO, d).expect("non-zero")
        })
        .collect();
    let rays32: Vec<Ray<Vec3>> = rays64.iter().map(|r| r.to_f32()).collect();
    let c64 = DVec3::new(0.0, 0.0, 10.0);
    for method in [Method::Naive, Method::Stable] {
        let mut hits = 0;
        let s = median(|| {
            hits = rays32
                .iter()
                .filter(|r| roots(c64.as_vec3(), 1.0, black_box(r), method).t.is_some())
                .count();
        });
        report(
            &format!("sphere f32 {method:?}"),
            n,
            s,
            &format!("{hits} hits"),
        );
        let s = median(|| {
            hits = rays64
                .iter()
                .filter(|r| roots(c64, 1.0, black_box(r), method).t.is_some())
                .count();
        });
        report(
            &format!("sphere f64 {method:?}"),
            n,
            s,
            &format!("{hits} hits"),
        );
    }

    // The tessellated teapot.
    let side = 128;
    let view = camera(
        side,
        DVec3::new(6.0, -8.0, 5.0),
        DVec3::new(0.0, 0.0, 1.3),
        0.3,
    );
    let m = teapot(10).expect("teapot");
    let mut mesh = TriangleMesh::new(
        m.positions.iter().map(|p| p.as_dvec3()).collect(),
        m.triangles.clone(),
    )
    .expect("mesh");
    for test in [TriangleTest::Watertight, TriangleTest::MollerTrumbore] {
        mesh.test = test;
        let mut hits = 0;
        let s = median(|| {
            hits = view
                .iter()
                .filter(|r| mesh.intersect(r, 0.0, f64::INFINITY).is_some())
                .count();
        });
        report(
            &format!("teapot mesh {test:?}"),
            view.len(),
            s,
            &format!("{} triangles, {hits} hits", mesh.triangles.len()),
        );
    }

    // The teapot's patches.
    let patches = PatchSurface::teapot(PatchSettings::default()).expect("patches");
    let mut counts = Counts::default();
    let mut hits = 0;
    let s = median(|| {
        counts = Counts::default();
        hits = view
            .iter()
            .filter(|r| {
                patches
                    .intersect_counted(r, 0.0, f64::INFINITY, &mut counts)
                    .is_some()
            })
            .count();
    });
    report(
        "teapot patches (Newton)",
        view.len(),
        s,
        &format!(
            "{hits} hits, {:.2} Newton iterations and {:.3} fallbacks per ray",
            counts.newton_iteration as f64 / view.len() as f64,
            counts.newton_fallback as f64 / view.len() as f64
        ),
    );

    // CSG.
    let capped = Quadric::cylinder(DVec3::ZERO, 0.4)
        .and_then(|q| {
            Ok(q.clipped(Aabb::new(
                DVec3::new(-2.0, -2.0, -1.5),
                DVec3::new(2.0, 2.0, 1.5),
            )?))
        })
        .expect("cylinder");
    let csg = Csg::difference(
        Csg::union(
            Csg::leaf(Solid::Sphere(
                Sphere::new(DVec3::ZERO, 1.0).expect("sphere"),
            )),
            Csg::leaf(Solid::Quadric(capped)),
        ),
        Csg::leaf(Solid::Box(
            Aabb::new(DVec3::new(0.0, -2.0, 0.0), DVec3::splat(2.0)).expect("box"),
        )),
    );
    let view = camera(256, DVec3::new(3.0, -4.0, 2.5), DVec3::ZERO, 0.35);
    let s = median(|| {
        hits = view
            .iter()
            .filter(|r| csg.intersect(r, 0.0, f64::INFINITY).is_some())
            .count();
    });
    report(
        "csg (ball ∪ capped cylinder) − box",
        view.len(),
        s,
        &format!("{hits} hits"),
    );

    whitted(512);
}

/// The Whitted tracer on the built-in spheres scene at `side × side`: the progressive coarse
/// frame, then the full frame, with the rays of every kind it cast.
fn whitted(side: u32) {
    let scene = presets::spheres();
    let geometry = Geometry::from_scene(&scene).expect("the built-in scene is valid");
    let world = World::of_scene(&geometry, &scene);
    for block in [8, 1] {
        let tracer = Tracer::new(
            &world,
            &scene,
            TraceOptions {
                block,
                ..TraceOptions::default()
            },
        );
        let mut work = TraceWork::default();
        let s = median(|| {
            work = tracer.render(side, side, Rows::all(side)).1;
        });
        let rays = work.primary + work.shadow + work.reflection + work.refraction;
        let what = if block == 1 {
            "full frame"
        } else {
            "coarse 8×8"
        };
        report(
            &format!("whitted {side}×{side} {what}"),
            rays as usize,
            s,
            &format!(
                "{} primary, {} shadow, {} reflected, {} refracted",
                work.primary, work.shadow, work.reflection, work.refraction
            ),
        );
    }
}
