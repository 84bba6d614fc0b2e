//! Casting many rays on several threads (the native CLI's `--threads N`; in the browser the
//! worker pool shares a frame by bands of rows instead, one session per worker). Rays are taken
//! in chunks from a shared counter, so a thread that finishes early takes the next chunk; the
//! result is in ray order and does not depend on the number of threads.

use super::Aggregate;
use crate::ray::counts::Counts;
use crate::ray::ray::Ray64;
use serde::Serialize;

/// Rays a thread takes at a time.
pub const CHUNK: usize = 2048;

/// What `illum cast` reports of a hit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CastHit {
    pub t: f64,
    pub object: u32,
    pub primitive: u32,
}

fn cast_chunk<A: Aggregate + ?Sized>(
    scene: &A,
    rays: &[Ray64],
    counts: &mut Counts,
) -> Vec<Option<CastHit>> {
    let mut hits = Vec::with_capacity(rays.len());
    scene.closest_hits(rays, 0.0, f64::INFINITY, counts, &mut hits);
    hits.into_iter()
        .map(|h| {
            h.map(|h| CastHit {
                t: h.t,
                object: h.object,
                primitive: h.primitive,
            })
        })
        .collect()
}

/// The closest hit with `t > 0` of every ray, on `threads` threads (1 in wasm, which has no
/// threads here), and the work summed over them.
pub fn cast<A: Aggregate + Sync + ?Sized>(
    scene: &A,
    rays: &[Ray64],
    threads: usize,
) -> (Vec<Option<CastHit>>, Counts) {
    let threads = if cfg!(target_arch = "wasm32") {
        1
    } else {
        threads.max(1)
    };
    let mut counts = Counts::default();
    if threads == 1 || rays.len() <= CHUNK {
        let hits = cast_chunk(scene, rays, &mut counts);
        return (hits, counts);
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let chunks = rays.len().div_ceil(CHUNK);
    let mut parts: Vec<(usize, Vec<Option<CastHit>>, Counts)> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let c = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        if c >= chunks {
                            return mine;
                        }
                        let mut counts = Counts::default();
                        let end = ((c + 1) * CHUNK).min(rays.len());
                        let hits = cast_chunk(scene, &rays[c * CHUNK..end], &mut counts);
                        mine.push((c, hits, counts));
                    }
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap_or_default())
            .collect()
    });
    parts.sort_by_key(|p| p.0);
    let mut hits = Vec::with_capacity(rays.len());
    for (_, h, c) in parts {
        hits.extend(h);
        counts += c;
    }
    (hits, counts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ray::accel::raydef::{bunny, RayDef};
    use crate::ray::accel::{Accelerated, Structure};
    use crate::ray::shape::Shape;

    #[test]
    fn threads_change_nothing_but_time() {
        let a = Accelerated::build(vec![Shape::Mesh(bunny().unwrap())], Structure::Bvh);
        let rays: Vec<Ray64> = RayDef::get().all_rays().into_iter().step_by(9).collect();
        let (one, c1) = cast(&a, &rays, 1);
        let (four, c4) = cast(&a, &rays, 4);
        assert_eq!(one, four);
        assert_eq!(c1, c4);
        assert!(one.iter().filter(|h| h.is_some()).count() > 10_000);
    }
}
