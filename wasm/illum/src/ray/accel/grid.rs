//! The regular grid of slide 64: the scene's box divided into equal cells, each listing the
//! primitives whose box touches it; a ray walks its cells front to back ([`super::traversal`])
//! and stops in the first cell that holds a hit before the cell's exit.
//!
//! Resolution: about [`DENSITY`] cells per primitive, shaped like the scene's box (the usual
//! choice since Cleary and Wyvill). A flat scene gets one layer along its flat axis. Each
//! primitive's box is widened by a millionth of a cell before it is put into cells, far more
//! than the rounding of the traversal (f64), so a primitive hit near a cell boundary is listed
//! in the cells on both sides and no rounding of the walk can skip it.

use super::traversal::Dda;
use super::{Aggregate, Best, Primitives, Query};
use crate::ray::aabb::Aabb;
use crate::ray::counts::Counts;
use crate::ray::hit::Hit;
use crate::ray::ray::Ray64;
use glam::DVec3;
use serde::Serialize;

/// Cells per primitive.
pub const DENSITY: f64 = 2.0;
/// Most cells along one axis, and in all.
pub const MAX_DIM: i64 = 512;
pub const MAX_CELLS: i64 = 1 << 24;
/// The primitives a ray tested last, so that one listed in several cells is tested once (a
/// "mailbox"; small, since a primitive's cells are visited one after the other).
#[derive(Debug, Clone, Copy)]
pub struct Mailbox {
    recent: [u32; 8],
    next: usize,
}

impl Default for Mailbox {
    fn default() -> Self {
        Mailbox {
            recent: [u32::MAX; 8],
            next: 0,
        }
    }
}

impl Mailbox {
    /// Whether `p` was tested lately; remembers it otherwise.
    pub fn seen(&mut self, p: u32) -> bool {
        if self.recent.contains(&p) {
            return true;
        }
        self.recent[self.next] = p;
        self.next = (self.next + 1) % self.recent.len();
        false
    }
}

/// The shape of a built grid.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, ts_rs::TS)]
pub struct GridStats {
    pub dims: [u32; 3],
    pub cells: u64,
    pub empty_cells: u64,
    /// Entries over all cells (a primitive counts once per cell it touches).
    pub references: u64,
    pub max_per_cell: u64,
}

pub struct Grid<P> {
    pub prims: P,
    /// The grid's box (the primitives' box, slightly enlarged).
    pub bounds: Aabb,
    pub dims: [i64; 3],
    pub cell: DVec3,
    /// Cell `c`'s primitives are `items[offsets[c] .. offsets[c + 1]]`.
    offsets: Vec<u32>,
    items: Vec<u32>,
    pub stats: GridStats,
}

/// Cells per axis for `n` primitives in a box of extent `e` (all positive).
fn resolution(e: DVec3, n: usize) -> [i64; 3] {
    let per_unit = (DENSITY * n.max(1) as f64 / (e.x * e.y * e.z)).cbrt();
    let mut dims = [0; 3];
    for k in 0..3 {
        dims[k] = ((e[k] * per_unit).round() as i64).clamp(1, MAX_DIM);
    }
    while dims.iter().product::<i64>() > MAX_CELLS {
        for d in dims.iter_mut() {
            *d = (*d / 2).max(1);
        }
    }
    dims
}

impl<P: Primitives> Grid<P> {
    pub fn build(prims: P) -> Grid<P> {
        let n = prims.len();
        let boxes: Vec<Aabb> = (0..n).map(|k| prims.bounds(k)).collect();
        let mut b = boxes.iter().fold(Aabb::EMPTY, |a, x| a.union(x));
        if b.is_empty() {
            b = Aabb {
                min: DVec3::ZERO,
                max: DVec3::ONE,
            };
        }
        // Flat or point-like scenes still get cells of positive size.
        let reach = b.min.abs().max(b.max.abs()).max_element();
        let e_max = (b.max - b.min)
            .max_element()
            .max(1e-9 * reach)
            .max(f64::MIN_POSITIVE);
        let pad = DVec3::splat(1e-7 * e_max + 1e-12 * reach)
            .max((DVec3::splat(1e-3 * e_max) - (b.max - b.min)) * 0.5);
        let bounds = Aabb {
            min: b.min - pad,
            max: b.max + pad,
        };
        let extent = bounds.max - bounds.min;
        let dims = resolution(extent, n);
        let cell = extent / DVec3::new(dims[0] as f64, dims[1] as f64, dims[2] as f64);
        let widen = cell * 1e-6 + DVec3::splat(1e-12 * reach);
        let range = |x: &Aabb| -> ([i64; 3], [i64; 3]) {
            let lo = ((x.min - widen - bounds.min) / cell).floor();
            let hi = ((x.max + widen - bounds.min) / cell).floor();
            let c = |v: f64, k: usize| (v as i64).clamp(0, dims[k] - 1);
            (
                [c(lo.x, 0), c(lo.y, 1), c(lo.z, 2)],
                [c(hi.x, 0), c(hi.y, 1), c(hi.z, 2)],
            )
        };
        let index = |c: [i64; 3]| ((c[2] * dims[1] + c[1]) * dims[0] + c[0]) as usize;
        let cells = (dims[0] * dims[1] * dims[2]) as usize;
        let mut offsets = vec![0u32; cells + 1];
        let each = |x: &Aabb, f: &mut dyn FnMut(usize)| {
            let (lo, hi) = range(x);
            for k in lo[2]..=hi[2] {
                for j in lo[1]..=hi[1] {
                    for i in lo[0]..=hi[0] {
                        f(index([i, j, k]));
                    }
                }
            }
        };
        for x in &boxes {
            each(x, &mut |c| offsets[c + 1] += 1);
        }
        for c in 0..cells {
            offsets[c + 1] += offsets[c];
        }
        let mut fill = offsets.clone();
        let mut items = vec![0u32; offsets[cells] as usize];
        for (p, x) in boxes.iter().enumerate() {
            each(x, &mut |c| {
                items[fill[c] as usize] = p as u32;
                fill[c] += 1;
            });
        }
        let sizes = offsets.windows(2).map(|w| (w[1] - w[0]) as u64);
        let stats = GridStats {
            dims: dims.map(|d| d as u32),
            cells: cells as u64,
            empty_cells: sizes.clone().filter(|&s| s == 0).count() as u64,
            references: items.len() as u64,
            max_per_cell: sizes.max().unwrap_or(0),
        };
        Grid {
            prims,
            bounds,
            dims,
            cell,
            offsets,
            items,
            stats,
        }
    }

    pub fn memory_bytes(&self) -> usize {
        4 * (self.offsets.len() + self.items.len())
    }

    /// The primitives listed in cell `c`.
    pub fn cell_items(&self, c: [i64; 3]) -> &[u32] {
        let i = ((c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0]) as usize;
        &self.items[self.offsets[i] as usize..self.offsets[i + 1] as usize]
    }

    /// The traversal of `ray` in grid coordinates (same `t`).
    pub fn dda(&self, ray: &Ray64, t_min: f64, t_max: f64) -> Option<Dda> {
        let o = (ray.origin - self.bounds.min) / self.cell;
        let d = ray.direction / self.cell;
        Dda::new(o, d, self.dims, t_min, t_max)
    }

    /// Walks the cells, calling `test(k)` for each primitive not tested yet; stops when `done`
    /// says the best hit so far lies before the current cell's exit.
    fn walk(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
        mut test: impl FnMut(usize, &mut Counts),
        done: impl Fn(f64) -> bool,
    ) {
        let Some(dda) = self.dda(ray, t_min, t_max) else {
            return;
        };
        let mut mailbox = Mailbox::default();
        for v in dda {
            counts.cell += 1;
            for &p in self.cell_items(v.cell) {
                if !mailbox.seen(p) {
                    test(p as usize, counts);
                }
            }
            if done(v.t_out) {
                return;
            }
        }
    }
}

impl<P: Primitives> Aggregate for Grid<P> {
    fn closest_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> Option<Hit> {
        let q = Query::new(&self.prims, ray, t_min, t_max);
        let best = std::cell::Cell::new(None::<Best>);
        self.walk(
            ray,
            t_min,
            t_max,
            counts,
            |k, counts| {
                let mut b = best.get();
                q.consider(k, &mut b, counts);
                best.set(b);
            },
            // A hit before the exit lies in this cell or an earlier one; a primitive hit later
            // is in a later cell. (A margin of 10⁻⁹ keeps rounding on the safe side.)
            |t_out| {
                best.get()
                    .is_some_and(|b| b.t <= t_out - 1e-9 * t_out.abs())
            },
        );
        q.hit(best.get())
    }

    fn any_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> bool {
        let q = Query::new(&self.prims, ray, t_min, t_max);
        let hit = std::cell::Cell::new(false);
        self.walk(
            ray,
            t_min,
            t_max,
            counts,
            |k, counts| {
                if !hit.get() && q.blocks(k, counts) {
                    hit.set(true);
                }
            },
            |_| hit.get(),
        );
        hit.get()
    }
}
