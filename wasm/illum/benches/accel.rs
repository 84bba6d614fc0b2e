//! quick
use illum::ray::accel::raydef::{bunny, RayDef};
use illum::ray::accel::{Aggregate, Bvh, ShapeSet};
use illum::ray::counts::Counts;
use std::time::Instant;
fn main() {
    let m = bunny().unwrap();
    let tris: Vec<_> = (0..m.triangles.len())
        .map(|k| m.triangle(k).unwrap())
        .collect();
    let t0 = Instant::now();
    let bvh = Bvh::build(ShapeSet::triangles(tris));
    println!(
        "build {:.2} ms {:?}",
        t0.elapsed().as_secs_f64() * 1e3,
        bvh.stats
    );
    let rays = RayDef::get().all_rays();
    for _ in 0..12 {
        let mut c = Counts::default();
        let t0 = Instant::now();
        let mut hits = 0;
        for r in &rays {
            if bvh.closest_hit(r, 0.0, f64::INFINITY, &mut c).is_some() {
                hits += 1;
            }
        }
        let s = t0.elapsed().as_secs_f64();
        println!(
            "hits {hits} {:.1} ms {:.2} Mrays/s tri/ray {:.2} box/ray {:.2}",
            s * 1e3,
            rays.len() as f64 / s / 1e6,
            c.triangle as f64 / rays.len() as f64,
            c.node_box as f64 / rays.len() as f64
        );
    }
}
