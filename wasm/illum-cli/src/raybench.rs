//! `illum raybench --scene FILE.json --rays FILE [--accel none|bvh|grid|octree] [--threads N]
//! [--json]`: how fast the scene's closest hits of the rays file are found — the best of several
//! runs (reading the files is not timed; building the structure is, separately).
//!
//! Prints `{"rays": n, "hits": h, "seconds": s, "rays_per_second": r, "build_seconds": b,
//! "accel": a, "threads": t, "runs": k, "tests": n}`. For comparison: one Embree 4.4 thread cast
//! the bunny under `raydef.json`'s rays (`illum raydef` writes both files) at 8.6 to 11.9
//! million rays per second on the 2-core development machines.

use crate::cast::{build, load_rays, load_shapes, structure};
use crate::Output;
use illum::ray::accel::parallel;
use serde_json::json;
use std::path::PathBuf;
use std::time::Instant;

/// Runs at least this many times, and keeps going for up to a second of casting.
const MIN_RUNS: usize = 5;
const MORE_SECONDS: f64 = 1.0;
/// A slow case (brute force) stops after this long.
const MAX_SECONDS: f64 = 20.0;

#[derive(clap::Args)]
pub struct Args {
    /// The scene file (JSON, with `objects`).
    #[arg(long)]
    pub scene: PathBuf,
    /// The rays file: one ray per line, `ox oy oz dx dy dz`.
    #[arg(long)]
    pub rays: PathBuf,
    /// The acceleration structure (default: the plan's choice for the scene's size).
    #[arg(long, value_parser = ["none", "bvh", "grid", "octree"])]
    pub accel: Option<String>,
    /// Threads casting the rays.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=256))]
    pub threads: u32,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: &Args) -> Result<Output, String> {
    let shapes = load_shapes(&a.scene)?;
    let rays = load_rays(&a.rays)?;
    let structure = structure(&a.accel, &shapes)?;
    let (scene, build_seconds) = build(shapes, structure);
    let threads = a.threads as usize;
    let (mut best, mut total, mut runs) = (f64::INFINITY, 0.0, 0);
    let (mut hits, mut tests) = (0, 0);
    while runs < MIN_RUNS && total < MAX_SECONDS || total < MORE_SECONDS {
        let t0 = Instant::now();
        let (h, counts) = parallel::cast(&scene, &rays, threads);
        let s = t0.elapsed().as_secs_f64();
        best = best.min(s);
        total += s;
        runs += 1;
        hits = h.iter().filter(|x| x.is_some()).count();
        tests = counts.primitive_tests();
    }
    let rps = rays.len() as f64 / best;
    let text = format!(
        "{} rays, {hits} hits, {} with {threads} thread{}: best of {runs} runs {:.2} ms = {:.2} million rays/s \
         (build {:.2} ms, {:.2} tests per ray); one Embree 4.4 thread: 8.6–11.9 million rays/s on the bunny\n",
        rays.len(),
        structure.name(),
        if threads == 1 { "" } else { "s" },
        best * 1e3,
        rps / 1e6,
        build_seconds * 1e3,
        tests as f64 / rays.len().max(1) as f64,
    );
    Ok(Output {
        json: json!({
            "rays": rays.len(),
            "hits": hits,
            "seconds": best,
            "rays_per_second": rps,
            "build_seconds": build_seconds,
            "accel": structure.name(),
            "threads": threads,
            "runs": runs,
            "tests": tests,
        }),
        text,
    })
}
