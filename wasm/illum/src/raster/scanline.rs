//! The scanline traversal of a screen-space triangle under the top-left fill rule.
//!
//! Screen coordinates: x to the right, y downwards, pixel `(x, y)` covers `[x, x+1) × [y, y+1)`
//! and is sampled at its centre `(x + ½, y + ½)`. A pixel belongs to the triangle when its centre
//! is inside, or on a *left* or *top* edge (a top edge is horizontal with the triangle below it).
//! In scanline form that is: rows whose centre `y_s` satisfies `y_top ≤ y_s < y_bottom`, and in
//! each row the pixels whose centre satisfies `x_4 ≤ x_p < x_5` between the left crossing `x_4`
//! and the right crossing `x_5`.
//!
//! Why triangles sharing an edge cover each pixel exactly once: a scanline uses an edge only where
//! `y_upper ≤ y_s < y_lower` (half-open, so horizontal edges are never used and a vertex row
//! belongs to the edge below it). Whether a centre `q` lies right of the edge is decided by the
//! sign of the edge function `F(q) = (q_x − x_u)(y_l − y_u) − (q_y − y_u)(x_l − x_u)`, always
//! evaluated from the upper endpoint `u` to the lower one `l`: two triangles sharing the edge get
//! the same `F` bit for bit, and one takes the centres with `F ≥ 0` (the edge is its left end),
//! the other those with `F < 0` (its right end) — complementary whatever the rounding. For
//! coordinates with few significant bits (pixel centres, quarter pixels, …) `F` is exact, so a
//! centre exactly on an edge is classified exactly.

use glam::DVec2;
use serde::{Deserialize, Serialize};

/// Where a scanline crosses one edge of the triangle, in the terms of slide 26: the weights
/// `w_upper = (y_s − y_lower)/(y_upper − y_lower)` and `w_lower = (y_upper − y_s)/(y_upper −
/// y_lower)` that give I4 and I5, and the crossing `x = w_upper · x_upper + w_lower · x_lower`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Crossing {
    /// Index (0, 1, 2) into the triangle of the edge's upper endpoint (the smaller y).
    pub upper: usize,
    /// Index of the edge's lower endpoint.
    pub lower: usize,
    pub w_upper: f64,
    pub w_lower: f64,
    pub x: f64,
}

/// One scanline of a triangle: its row, the two crossings, and the covered pixel columns
/// `x_begin .. x_end` (already clipped to the screen; empty when `x_begin == x_end`). A covered
/// centre `x_p` satisfies `x_4 ≤ x_p < x_5` up to the rounding of the crossings (the edge
/// function decides ties).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    pub row: u32,
    /// The row's centre `y_s = row + ½`.
    pub ys: f64,
    /// The left crossing (point 4 of slide 26).
    pub left: Crossing,
    /// The right crossing (point 5 of slide 26).
    pub right: Crossing,
    pub x_begin: u32,
    pub x_end: u32,
}

/// The first integer `k` with `k + ½ ≥ v`, clamped to `[0, limit]`. `v − ½` is exact for
/// `v ≥ ½` (so the comparison with the centre is exact on screen), and any `v < ½` maps to 0.
fn first_centre_at_or_after(v: f64, limit: u32) -> u32 {
    let k = (v - 0.5).ceil();
    if k.is_nan() {
        return limit;
    }
    k.clamp(0.0, limit as f64) as u32
}

fn crossing(v: &[DVec2; 3], upper: usize, lower: usize, ys: f64) -> Crossing {
    let (a, b) = (v[upper], v[lower]);
    let w_upper = (ys - b.y) / (a.y - b.y);
    let w_lower = (a.y - ys) / (a.y - b.y);
    Crossing {
        upper,
        lower,
        w_upper,
        w_lower,
        // The same point as w_upper·x_u + w_lower·x_l, in the form with one rounding less.
        x: a.x + (ys - a.y) * ((b.x - a.x) / (b.y - a.y)),
    }
}

/// The first column whose centre lies on or right of the crossed edge (`F ≥ 0`, see the module
/// comment), clamped to `[0, width]`. The rounded crossing gives the candidate; the edge function
/// settles the pixels next to it.
fn first_column_right_of(v: &[DVec2; 3], c: &Crossing, ys: f64, width: u32) -> u32 {
    let (a, b) = (v[c.upper], v[c.lower]);
    let f = |k: u32| (k as f64 + 0.5 - a.x) * (b.y - a.y) - (ys - a.y) * (b.x - a.x);
    let mut k = first_centre_at_or_after(c.x, width);
    // The rounded crossing lies within a column of the answer, so this takes one step or none;
    // F grows monotonically along the row, so at most one of the two directions applies. (The
    // first step is written out: a bare loop gets vectorised for long walks, and its set-up
    // then costs several times the one step it nearly always takes.)
    if k > 0 && f(k - 1) >= 0.0 {
        k -= 1;
        while k > 0 && f(k - 1) >= 0.0 {
            k -= 1;
        }
    } else if k < width && f(k) < 0.0 {
        k += 1;
        while k < width && f(k) < 0.0 {
            k += 1;
        }
    }
    k
}

/// The signed doubled area `(x₁ − x₀)(y₂ − y₀) − (x₂ − x₀)(y₁ − y₀)`; positive when the three
/// points run clockwise on a y-down screen.
pub fn signed_area2(v: &[DVec2; 3]) -> f64 {
    (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y)
}

/// Calls `f` for every scanline of the `width × height` screen that the triangle `v` reaches,
/// top to bottom, including rows whose span covers no pixel centre (`x_begin == x_end`), so a
/// step trace shows them too.
///
/// Degenerate input draws nothing: a zero-area triangle (collinear or coincident vertices,
/// including all three on one row), a triangle with a non-finite coordinate, or an empty screen.
/// Either winding is accepted. Vertices far outside the screen (±10⁷ and beyond) are fine: only
/// the rows and columns on the screen are visited, so the cost is bounded by the screen size.
pub fn for_each_span(v: &[DVec2; 3], width: u32, height: u32, f: impl FnMut(&Span)) {
    for_each_span_in_rows(v, width, 0..height, f)
}

/// [`for_each_span`] restricted to the screen rows `rows` (a band of the screen, so that several
/// workers can share one frame): the spans are exactly those of the full screen that fall into
/// the band, computed the same way, so a frame assembled from bands is the frame.
pub fn for_each_span_in_rows(
    v: &[DVec2; 3],
    width: u32,
    rows: std::ops::Range<u32>,
    mut f: impl FnMut(&Span),
) {
    let height = rows.end;
    if width == 0 || rows.is_empty() || !v.iter().all(|p| p.is_finite()) {
        return;
    }
    // Sort by y: s[0] is the top vertex, s[2] the bottom one.
    let mut s = [0usize, 1, 2];
    s.sort_by(|&i, &j| v[i].y.total_cmp(&v[j].y));
    let (y0, y1, y2) = (v[s[0]].y, v[s[1]].y, v[s[2]].y);
    let area2 = signed_area2(&[v[s[0]], v[s[1]], v[s[2]]]);
    if area2 == 0.0 || !area2.is_finite() {
        return;
    }
    // With the vertices sorted top to bottom, a positive area puts the middle vertex to the
    // right of the long edge s0–s2, which is then the left boundary of every row.
    let long_is_left = area2 > 0.0;
    let first = first_centre_at_or_after(y0, height).max(rows.start);
    let last = first_centre_at_or_after(y2, height);
    for row in first..last {
        let ys = row as f64 + 0.5;
        let long = crossing(v, s[0], s[2], ys);
        let short = if ys < y1 {
            crossing(v, s[0], s[1], ys)
        } else {
            crossing(v, s[1], s[2], ys)
        };
        let (left, right) = if long_is_left {
            (long, short)
        } else {
            (short, long)
        };
        let x_begin = first_column_right_of(v, &left, ys, width);
        let x_end = first_column_right_of(v, &right, ys, width).max(x_begin);
        f(&Span {
            row,
            ys,
            left,
            right,
            x_begin,
            x_end,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn covered(v: [(f64, f64); 3], w: u32, h: u32) -> Vec<(u32, u32)> {
        let v = v.map(|(x, y)| DVec2::new(x, y));
        let mut out = Vec::new();
        for_each_span(&v, w, h, |s| {
            out.extend((s.x_begin..s.x_end).map(|x| (x, s.row)));
        });
        out
    }

    #[test]
    fn centre_on_edges_follow_the_top_left_rule() {
        // Right triangle with legs through pixel centres: (0.5,0.5) (3.5,0.5) (0.5,3.5).
        // Top edge and left edge are inclusive, the hypotenuse x + y = 4 is a right edge.
        let got = covered([(0.5, 0.5), (3.5, 0.5), (0.5, 3.5)], 8, 8);
        let want: Vec<(u32, u32)> = (0..3)
            .flat_map(|y| (0..3 - y).map(move |x| (x, y)))
            .collect();
        assert_eq!(got, want);
    }

    #[test]
    fn degenerate_triangles_draw_nothing() {
        assert!(covered([(0.5, 0.5), (3.5, 0.5), (6.5, 0.5)], 8, 8).is_empty());
        assert!(covered([(0.5, 0.5), (2.5, 2.5), (4.5, 4.5)], 8, 8).is_empty());
        assert!(covered([(1.0, 1.0); 3], 8, 8).is_empty());
        assert!(covered([(f64::NAN, 1.0), (2.0, 5.0), (5.0, 2.0)], 8, 8).is_empty());
        assert!(covered([(0.0, 0.0), (8.0, 0.0), (0.0, 8.0)], 0, 8).is_empty());
    }

    #[test]
    fn first_centre_is_exact() {
        assert_eq!(first_centre_at_or_after(0.5, 10), 0);
        assert_eq!(first_centre_at_or_after(0.5000001, 10), 1);
        assert_eq!(first_centre_at_or_after(-1e300, 10), 0);
        assert_eq!(first_centre_at_or_after(1e300, 10), 10);
        assert_eq!(first_centre_at_or_after(f64::NAN, 10), 10);
    }
}
