//! The incremental grid traversal of slides 66–69 in grid coordinates (cell `(i, j, k)` is the
//! box `[i, i+1] × [j, j+1] × [k, k+1]`; the world's grid maps onto it by `g = (p − min)/size`,
//! which leaves the ray parameter `t` unchanged).
//!
//! Inside a cell the ray's potential exit faces are those with `u·N_k > 0` — by the signs of
//! `u`'s components at most three. Each is reached at `s_k = (−D_k − N_k·P_in)/(N_k·u)` (slide 68;
//! for `N_k = (1, 0, 0)`: `s_k = (x_k − x_0)/u_x`), and the smallest `s_k` is the exit. Counted
//! from the ray's origin instead of `P_in`, these are Amanatides and Woo's `tMax`, one per axis,
//! which grow by `tDelta = 1/|u_k|` per cell crossed: [`Dda`] keeps them. (`tMax` is recomputed
//! from the next boundary, `(i + 1 − g_x)/u_x`, rather than accumulated by adding `tDelta`,
//! which is the same number up to rounding but does not drift over many cells.)
//!
//! **Conventions for the edge cases.** A ray that starts on a boundary plane is in the cell it
//! moves into; a ray lying in a boundary plane (`u_k = 0` there) belongs to the cell above it.
//! Where two or three `tMax` are equal the ray leaves through an edge or a corner and steps
//! diagonally: cells it only touches in a point (or along an edge) are not visited — the cells
//! visited are exactly those whose interior the ray passes through (tested against an
//! independent per-cell computation). Structures store a primitive in every cell its box
//! touches, so a primitive in a skipped cell is also in a visited one.

use glam::DVec3;

/// One cell of a traversal: its index and the ray's parameter interval inside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Visit {
    pub cell: [i64; 3],
    pub t_in: f64,
    pub t_out: f64,
    /// The axes stepped on leaving (several: through an edge or a corner; none at the end).
    pub exit: [bool; 3],
}

/// Amanatides–Woo 3D-DDA over a grid of `dims` cells.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dda {
    /// The ray in grid coordinates.
    pub origin: DVec3,
    pub direction: DVec3,
    pub dims: [i64; 3],
    pub cell: [i64; 3],
    step: [i64; 3],
    /// `t` where the ray enters the current cell, and where it leaves the grid (or its range).
    pub t: f64,
    pub t_end: f64,
    /// Per axis the `t` of the next boundary crossed (`∞` for `u_k = 0`).
    pub t_max: [f64; 3],
    /// Per axis the `t` from one boundary to the next, `1/|u_k|`.
    pub t_delta: [f64; 3],
    done: bool,
}

/// The interval `[t0, t1]` of the ray inside the box `[0, dims]`, or `None`.
pub fn grid_slab(origin: DVec3, direction: DVec3, dims: [i64; 3]) -> Option<(f64, f64)> {
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    for k in 0..3 {
        let (o, d, n) = (origin[k], direction[k], dims[k] as f64);
        if d == 0.0 {
            if o < 0.0 || o > n {
                return None;
            }
            continue;
        }
        let (a, b) = ((0.0 - o) / d, (n - o) / d);
        let (a, b) = if d < 0.0 { (b, a) } else { (a, b) };
        t0 = t0.max(a);
        t1 = t1.min(b);
    }
    (t0 <= t1).then_some((t0, t1))
}

impl Dda {
    /// The traversal of the ray `origin + t·direction` (grid coordinates) over `t ∈ (t_min,
    /// t_max)`, or `None` when it misses the grid there.
    pub fn new(
        origin: DVec3,
        direction: DVec3,
        dims: [i64; 3],
        t_min: f64,
        t_max: f64,
    ) -> Option<Dda> {
        let (t0, t1) = grid_slab(origin, direction, dims)?;
        let t = t0.max(t_min);
        let t_end = t1.min(t_max);
        // Only a ray that runs inside the grid for a while traverses cells.
        if t.is_nan() || t_end.is_nan() || t >= t_end {
            return None;
        }
        let p = origin + direction * t;
        let mut dda = Dda {
            origin,
            direction,
            dims,
            cell: [0; 3],
            step: [0; 3],
            t,
            t_end,
            t_max: [f64::INFINITY; 3],
            t_delta: [f64::INFINITY; 3],
            done: false,
        };
        for k in 0..3 {
            let d = direction[k];
            let mut c = p[k].floor();
            // On a boundary, the cell the ray moves into.
            if p[k] == c && d < 0.0 {
                c -= 1.0;
            }
            dda.cell[k] = (c as i64).clamp(0, dims[k] - 1);
            dda.step[k] = if d > 0.0 {
                1
            } else if d < 0.0 {
                -1
            } else {
                0
            };
            if d != 0.0 {
                dda.t_delta[k] = 1.0 / d.abs();
            }
            dda.t_max[k] = dda.boundary_t(k);
        }
        Some(dda)
    }

    /// The `t` of the next boundary along axis `k`: `(i + 1 − g_k)/u_k` or `(i − g_k)/u_k`.
    fn boundary_t(&self, k: usize) -> f64 {
        let d = self.direction[k];
        if d == 0.0 {
            return f64::INFINITY;
        }
        let next = self.cell[k] + if d > 0.0 { 1 } else { 0 };
        (next as f64 - self.origin[k]) / d
    }

    /// The axes whose `tMax` is the smallest (the exit faces), and that `t`.
    pub fn exits(&self) -> ([bool; 3], f64) {
        let t = self.t_max[0].min(self.t_max[1]).min(self.t_max[2]);
        (self.t_max.map(|x| x == t && t.is_finite()), t)
    }
}

impl Iterator for Dda {
    type Item = Visit;

    fn next(&mut self) -> Option<Visit> {
        if self.done {
            return None;
        }
        let (exit, t_out) = self.exits();
        let t_in = self.t;
        if t_out >= self.t_end || !t_out.is_finite() {
            self.done = true;
            return Some(Visit {
                cell: self.cell,
                t_in,
                t_out: self.t_end,
                exit: [false; 3],
            });
        }
        let visit = Visit {
            cell: self.cell,
            t_in,
            t_out,
            exit,
        };
        for (k, &crossed) in exit.iter().enumerate() {
            if crossed {
                self.cell[k] += self.step[k];
                if self.cell[k] < 0 || self.cell[k] >= self.dims[k] {
                    self.done = true;
                }
                self.t_max[k] = self.boundary_t(k);
            }
        }
        self.t = t_out;
        Some(visit)
    }
}

#[cfg(test)]
mod tests;
