//! The reference of every filter: the exact area-weighted average of the piecewise-constant
//! texture over the footprint ("project pixel area into texture space and take average texture
//! value"), by brute force over the covered texels, accumulated in f64.
//!
//! For an axis-aligned box the weight of texel `(i, j)` factors into the length of the box's
//! x-interval inside column i times that of its y-interval inside row j, so the average is
//! `Σ_j w_y(j) Σ_i w_x(i) T(i, j) / (Σ w_x · Σ w_y)`. With `repeat`, a box wider than the
//! texture visits a column several times; its weights are then folded onto the `n` columns in
//! closed form (the box's length inside column `i` of every period), so the cost is
//! `O(min(box, texture))` per axis and never grows with the minification. A general
//! parallelogram is clipped against every texel cell it touches and the pieces' areas weight
//! the texels.

use super::filter::{FilterStats, FilterStep};
use super::footprint::Footprint;
use super::texels::{Texel, Texture, Wrap};
use super::trace::Recorder;
use glam::DVec2;

/// The weights of one axis: `(texel index, length of the interval inside it)`.
pub(crate) type Weights = Vec<(usize, f64)>;

/// The texels an interval `[x0, x1]` (texel units) of an axis of `n` texels covers and the
/// length it covers of each, after `wrap`. A zero-length interval (`x1 ≤ x0`) gives weight 1 to
/// the texel containing `x0`: the limit of the average as the width shrinks to zero. Returns the
/// weights and whether whole periods were folded (repeat, interval longer than the texture).
pub(crate) fn axis_weights(x0: f64, x1: f64, n: u32, wrap: Wrap) -> (Weights, bool) {
    let (x0, x1) = wrap.reduce(x0, x1, n);
    if x1 <= x0 {
        return (vec![(wrap.index(x0.floor() as i64, n), 1.0)], false);
    }
    let nf = n as f64;
    let mut w = Weights::new();
    match wrap {
        Wrap::Repeat if x1 - x0 >= nf => {
            // Length of [0, x] that falls in columns ≡ i (mod n): whole periods plus the part of
            // the last one. x0 ∈ [0, n) after the reduction, so both terms are small numbers.
            let covered = |x: f64, i: f64| (x / nf).floor() + ((x % nf) - i).clamp(0.0, 1.0);
            for i in 0..n {
                let fi = i as f64;
                let len = covered(x1, fi) - covered(x0, fi);
                if len > 0.0 {
                    w.push((i as usize, len));
                }
            }
            return (w, true);
        }
        Wrap::Repeat => {
            let (c0, c1) = (x0.floor() as i64, x1.ceil() as i64);
            for c in c0..c1 {
                let len = x1.min((c + 1) as f64) - x0.max(c as f64);
                if len > 0.0 {
                    w.push((wrap.index(c, n), len));
                }
            }
        }
        Wrap::Clamp => {
            // Beyond the edges the edge texel continues: the parts outside go to it whole.
            let below = (x1.min(0.0) - x0).max(0.0);
            let above = (x1 - x0.max(nf)).max(0.0);
            if below > 0.0 {
                w.push((0, below));
            }
            let (c0, c1) = (x0.max(0.0).floor() as i64, x1.min(nf).ceil() as i64);
            for c in c0..c1 {
                let len = x1.min((c + 1) as f64) - x0.max(c as f64);
                if len > 0.0 {
                    w.push((c as usize, len));
                }
            }
            if above > 0.0 {
                w.push((n as usize - 1, above));
            }
        }
    }
    if w.is_empty() {
        // Only when rounding left no positive length: fall back to the containing texel.
        w.push((wrap.index(x0.floor() as i64, n), 1.0));
    }
    (w, false)
}

/// The exact average of `tex` over the axis-aligned box `[lo, hi]` (texel units), in the wide
/// type. Degenerate boxes (zero width or height) average the line or point at their limit (see
/// the axis weights); reversed corners are swapped, non-finite ones read as 0, and sides
/// longer than [`super::footprint::MAX_EXTENT`] are shrunk about their centre.
pub fn box_average<T: Texel>(tex: &Texture<T>, wrap: Wrap, lo: DVec2, hi: DVec2) -> T::Wide {
    box_average_rec(
        tex,
        wrap,
        lo,
        hi,
        &mut FilterStats::default(),
        &mut super::trace::NoTrace,
    )
}

pub(crate) fn box_average_rec<T: Texel>(
    tex: &Texture<T>,
    wrap: Wrap,
    lo: DVec2,
    hi: DVec2,
    stats: &mut FilterStats,
    rec: &mut impl Recorder<FilterStep>,
) -> T::Wide {
    let (lo, hi) = super::footprint::limit_box(lo, hi);
    let (wx, folded_x) = axis_weights(lo.x, hi.x, tex.width(), wrap);
    let (wy, folded_y) = axis_weights(lo.y, hi.y, tex.height(), wrap);
    if folded_x || folded_y {
        stats.skips.add(
            "revisiting texels of repeated periods",
            "the box is wider than the texture: each texel's weight is its whole coverage",
            1,
        );
    }
    let (sx, sy): (f64, f64) = (wx.iter().map(|w| w.1).sum(), wy.iter().map(|w| w.1).sum());
    let mut sum = T::Wide::default();
    let w = tex.width() as usize;
    for &(j, wj) in &wy {
        // The weights' indices are in range by construction: read the row directly.
        let texels = &tex.texels()[j * w..(j + 1) * w];
        let mut row = T::Wide::default();
        for &(i, wi) in &wx {
            row = row + texels[i].widen() * wi;
        }
        sum = sum + row * wj;
    }
    stats.texel_reads += (wx.len() * wy.len()) as u64;
    let value = sum * (1.0 / (sx * sy));
    rec.record(|| FilterStep::Reference {
        lo: lo.to_array(),
        hi: hi.to_array(),
        texels: (wx.len() * wy.len()) as u64,
        area: sx * sy,
        value: T::wide_scalar(value),
    });
    value
}

/// Largest number of texel cells a parallelogram's bounding box may have for the exact
/// clipping (4M cells, a fraction of a second).
pub const MAX_CLIPPED_CELLS: f64 = (1u64 << 22) as f64;

/// The exact average over any footprint: [`box_average`] for an axis-aligned one, else the
/// parallelogram clipped against each texel cell of its bounding box (cells wholly inside get
/// weight 1 without clipping, cells wholly outside are skipped). A parallelogram of (nearly)
/// zero area — its area below 10⁻¹² of `|dx|² + |dy|²` — has no interior to average, and one
/// whose bounding box has more than [`MAX_CLIPPED_CELLS`] cells would take too long to clip;
/// both fall back to the average over the bounding box (the second counted as skipped).
pub fn average<T: Texel>(tex: &Texture<T>, wrap: Wrap, fp: &Footprint) -> T::Wide {
    average_rec(
        tex,
        wrap,
        fp,
        &mut FilterStats::default(),
        &mut super::trace::NoTrace,
    )
}

pub(crate) fn average_rec<T: Texel>(
    tex: &Texture<T>,
    wrap: Wrap,
    fp: &Footprint,
    stats: &mut FilterStats,
    rec: &mut impl Recorder<FilterStep>,
) -> T::Wide {
    let (lo, hi) = fp.bounding_box();
    let scale = fp.dx.length_squared() + fp.dy.length_squared();
    let area = fp.area();
    if fp.is_axis_aligned() || area.is_nan() || area <= 1e-12 * scale {
        return box_average_rec(tex, wrap, lo, hi, stats, rec);
    }
    let cells = (hi.x - lo.x + 1.0) * (hi.y - lo.y + 1.0);
    if cells.is_nan() || cells > MAX_CLIPPED_CELLS {
        stats.skips.add(
            "clipping the parallelogram against texel cells",
            "its bounding box has more than 2²² cells: averaged over the box instead",
            1,
        );
        return box_average_rec(tex, wrap, lo, hi, stats, rec);
    }
    // Bring the parallelogram near the texture (whole periods, or slid along a clamped edge).
    let (x0, _) = wrap.reduce(lo.x, hi.x, tex.width());
    let (y0, _) = wrap.reduce(lo.y, hi.y, tex.height());
    let shift = DVec2::new(x0, y0) - lo;
    let c = fp.center + shift;
    let corners = [
        c - 0.5 * fp.dx - 0.5 * fp.dy,
        c + 0.5 * fp.dx - 0.5 * fp.dy,
        c + 0.5 * fp.dx + 0.5 * fp.dy,
        c - 0.5 * fp.dx + 0.5 * fp.dy,
    ];
    // Counter-clockwise, so the inside test and the clipping agree on sides.
    let corners = if polygon_area(&corners) < 0.0 {
        [corners[0], corners[3], corners[2], corners[1]]
    } else {
        corners
    };
    let inside = |p: DVec2| {
        (0..4).all(|k| {
            let (a, b) = (corners[k], corners[(k + 1) % 4]);
            (b - a).perp_dot(p - a) >= 0.0
        })
    };
    let (lo, hi) = (lo + shift, hi + shift);
    let mut sum = T::Wide::default();
    let mut total = 0.0;
    let (mut clipped, mut whole) = (0u64, 0u64);
    for cy in lo.y.floor() as i64..hi.y.ceil() as i64 {
        for cx in lo.x.floor() as i64..hi.x.ceil() as i64 {
            let cell = DVec2::new(cx as f64, cy as f64);
            let cell_corners = [cell, cell + DVec2::X, cell + DVec2::ONE, cell + DVec2::Y];
            let area = if cell_corners.iter().all(|&p| inside(p)) {
                whole += 1;
                1.0
            } else {
                clipped += 1;
                clip_area(&corners, cell)
            };
            if area > 0.0 {
                sum = sum + tex.fetch(wrap, cx, cy).widen() * area;
                total += area;
                stats.texel_reads += 1;
            }
        }
    }
    stats.skips.add(
        "clipping a texel cell against the footprint",
        "the cell lies wholly inside the parallelogram",
        whole,
    );
    let value = if total > 0.0 {
        sum * (1.0 / total)
    } else {
        return box_average_rec(tex, wrap, lo, hi, stats, rec);
    };
    rec.record(|| FilterStep::ReferenceParallelogram {
        corners: corners.map(|p| p.to_array()),
        cells_clipped: clipped,
        cells_whole: whole,
        area: total,
        value: T::wide_scalar(value),
    });
    value
}

/// Signed area of a polygon (positive when counter-clockwise), by the shoelace formula.
fn polygon_area(p: &[DVec2]) -> f64 {
    let n = p.len();
    (0..n).map(|k| p[k].perp_dot(p[(k + 1) % n])).sum::<f64>() * 0.5
}

/// Area of the convex counter-clockwise quadrilateral `quad` inside the unit cell at `cell`,
/// by clipping it against the cell's four sides (Sutherland–Hodgman).
fn clip_area(quad: &[DVec2; 4], cell: DVec2) -> f64 {
    let mut poly: Vec<DVec2> = quad.to_vec();
    // Each side as (axis, bound, keep-below): x ≥ cx, x ≤ cx+1, y ≥ cy, y ≤ cy+1.
    for (axis, bound, keep_below) in [
        (0, cell.x, false),
        (0, cell.x + 1.0, true),
        (1, cell.y, false),
        (1, cell.y + 1.0, true),
    ] {
        if poly.is_empty() {
            return 0.0;
        }
        let d = |p: DVec2| {
            let v = if axis == 0 { p.x } else { p.y };
            if keep_below {
                bound - v
            } else {
                v - bound
            }
        };
        let mut out = Vec::with_capacity(poly.len() + 2);
        for k in 0..poly.len() {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            let (da, db) = (d(a), d(b));
            if da >= 0.0 {
                out.push(a);
            }
            if (da >= 0.0) != (db >= 0.0) {
                out.push(a + (b - a) * (da / (da - db)));
            }
        }
        poly = out;
    }
    if poly.len() < 3 {
        0.0
    } else {
        polygon_area(&poly).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn total(w: &Weights) -> f64 {
        w.iter().map(|x| x.1).sum()
    }

    #[test]
    fn axis_weights_by_hand() {
        let (w, folded) = axis_weights(0.5, 2.25, 4, Wrap::Repeat);
        assert_eq!(w, vec![(0, 0.5), (1, 1.0), (2, 0.25)]);
        assert!(!folded);
        // Across the seam: [3.5, 5) covers half of texel 3 and all of texel 0.
        let (w, _) = axis_weights(-0.5, 1.0, 4, Wrap::Repeat);
        assert_eq!(w, vec![(3, 0.5), (0, 1.0)]);
        // Ten periods and a half: every texel 10 or 11 times (in length), in closed form.
        let (w, folded) = axis_weights(1.0, 43.0, 4, Wrap::Repeat);
        assert!(folded);
        assert_eq!(w, vec![(0, 10.0), (1, 11.0), (2, 11.0), (3, 10.0)]);
        // Clamp: the part beyond the edge goes to the edge texel.
        let (w, _) = axis_weights(-2.0, 1.5, 4, Wrap::Clamp);
        assert_eq!(w, vec![(0, 2.0), (0, 1.0), (1, 0.5)]);
        let (w, _) = axis_weights(3.5, 10.0, 4, Wrap::Clamp);
        assert_eq!(total(&w), 6.5);
        // Degenerate: a point has weight 1 on its texel.
        assert_eq!(axis_weights(2.5, 2.5, 4, Wrap::Repeat).0, vec![(2, 1.0)]);
    }

    #[test]
    fn clipping_areas_by_hand() {
        // A diamond |x − 1| + |y − 1| ≤ 1 has area 2, a quarter of it (½) in each unit cell.
        let d = [
            DVec2::new(1.0, 0.0),
            DVec2::new(2.0, 1.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(0.0, 1.0),
        ];
        assert_eq!(polygon_area(&d), 2.0);
        for cell in [DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::ONE] {
            assert!((clip_area(&d, cell) - 0.5).abs() < 1e-15);
        }
        assert_eq!(clip_area(&d, DVec2::new(5.0, 5.0)), 0.0);
    }
}
