//! `cargo bench -p illum --bench accel`: the acceleration structures natively. Prints, asserts
//! nothing (timings on a shared machine are noisy: every figure is the best of several runs).
//!
//! - the Stanford bunny under the 262,144 primary rays of `data/raydef.json`: build time,
//!   memory, rays per second on one thread and on every core, tests per ray, for the BVH, the
//!   grid and the octree — beside one Embree 4.4 thread on the same rays (8.6–11.9 million per
//!   second on the 2-core development machines; Embree is not a dependency, the figure is the
//!   issue's);
//! - the crossover of the plan: scenes of n small random triangles, a 256 × 256 frame cast by
//!   brute force and by a BVH built for it, and the smallest n from which the BVH is faster;
//! - a million triangles: build time and memory of each structure, and rays per second.

use glam::DVec3;
use illum::ray::accel::parallel;
use illum::ray::accel::raydef::{bunny, RayDef};
use illum::ray::accel::{Accelerated, Structure, CROSSOVER};
use illum::ray::{Ray64, Shape, TriangleMesh};
use illum::sample::Rng;
use std::time::Instant;

const EMBREE: &str = "8.6–11.9";

/// The best seconds of `runs` runs of `f`.
fn best(runs: usize, mut f: impl FnMut()) -> f64 {
    (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn threads() -> usize {
    std::thread::available_parallelism().map_or(2, |n| n.get())
}

fn structures(shapes: &[Shape], rays: &[Ray64], what: &str, runs: usize) {
    for s in [Structure::Bvh, Structure::Grid, Structure::Octree] {
        let mut built = None;
        let build = best(3, || built = Some(Accelerated::build(shapes.to_vec(), s)));
        let a = built.expect("built");
        let (hits, counts) = parallel::cast(&a, rays, 1);
        let one = best(runs, || {
            std::hint::black_box(parallel::cast(&a, rays, 1));
        });
        let all = best(runs, || {
            std::hint::black_box(parallel::cast(&a, rays, threads()));
        });
        let n = rays.len() as f64;
        println!(
            "{what} {:<7} build {:>8.2} ms  {:>6.1} MB  1 thread {:>6.2} Mrays/s  {} threads {:>6.2} Mrays/s  {:>5.2} tests/ray  {} hits",
            s.name(),
            build * 1e3,
            a.memory_bytes() as f64 / 1e6,
            n / one / 1e6,
            threads(),
            n / all / 1e6,
            counts.primitive_tests() as f64 / n,
            hits.iter().filter(|h| h.is_some()).count(),
        );
    }
}

fn triangles(rng: &mut Rng, n: usize, reach: f64, size: f64) -> Vec<Shape> {
    let mut positions = Vec::with_capacity(9 * n);
    for _ in 0..n {
        let c = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * reach;
        for v in [
            c,
            c + DVec3::new(size, 0.0, 0.3 * size),
            c + DVec3::new(0.0, size, -0.3 * size),
        ] {
            positions.extend(v.to_array());
        }
    }
    let indices: Vec<u32> = (0..3 * n as u32).collect();
    vec![Shape::Mesh(
        TriangleMesh::from_flat(&positions, &indices).expect("a mesh"),
    )]
}

fn main() {
    // 1. The bunny.
    let bunny = vec![Shape::Mesh(bunny().expect("the bunny"))];
    let rays = RayDef::get().all_rays();
    println!("bunny, 3,674 triangles, 262,144 rays of raydef.json (one Embree 4.4 thread: {EMBREE} Mrays/s):");
    structures(&bunny, &rays, "  bunny", 9);

    // 2. The crossover: a 256 × 256 frame over n small triangles in the unit cube, looked at
    //    from z = 3; brute force against building a BVH and casting through it.
    let mut rng = Rng::new(1);
    let frame: Vec<Ray64> = (0..256 * 256)
        .map(|k| {
            let (x, y) = ((k % 256) as f64 / 256.0, (k / 256) as f64 / 256.0);
            Ray64 {
                origin: DVec3::new(0.5, 0.5, 3.0),
                direction: DVec3::new(x - 0.5, y - 0.5, -3.0),
            }
        })
        .collect();
    let mut crossover = None;
    print!("crossover (frame ms, brute force / BVH with build):");
    for n in [1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64] {
        let shapes = triangles(&mut rng, n, 1.0, 0.15);
        let brute = best(5, || {
            let a = Accelerated::build(shapes.clone(), Structure::None);
            std::hint::black_box(parallel::cast(&a, &frame, 1));
        });
        let bvh = best(5, || {
            let a = Accelerated::build(shapes.clone(), Structure::Bvh);
            std::hint::black_box(parallel::cast(&a, &frame, 1));
        });
        print!("  {n}: {:.1}/{:.1}", brute * 1e3, bvh * 1e3);
        if bvh < brute && crossover.is_none() {
            crossover = Some(n);
        }
    }
    println!();
    println!(
        "crossover: a BVH pays off from {} primitives (the plan's constant: {CROSSOVER})",
        crossover.map_or("more than 64".to_string(), |n| n.to_string())
    );

    // 3. A million triangles.
    let million = triangles(&mut rng, 1_000_000, 100.0, 0.3);
    let probe: Vec<Ray64> = (0..65_536)
        .map(|_| {
            let o = DVec3::new(rng.next_f64() * 100.0, rng.next_f64() * 100.0, -50.0);
            Ray64 {
                origin: o,
                direction: DVec3::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5, 1.0),
            }
        })
        .collect();
    println!("10⁶ random triangles in a 100³ box, 65,536 random rays:");
    structures(&million, &probe, "  10⁶   ", 3);
}
