//! Gouraud shading of one screen-space triangle exactly as slides 25–27 compute it, in f64, with
//! an optional step trace for the stepper widget.
//!
//! For each scanline `y_s` the intensity is first interpolated along the two crossed edges
//! (slide 26): `I_4 = (y_4 − y_2)/(y_1 − y_2) · I_1 + (y_1 − y_4)/(y_1 − y_2) · I_2`, where 1 and 2
//! are the ends of the left edge and `y_4 = y_s` (likewise `I_5` on the right edge); then along
//! the scanline: `I_p = (x_5 − x_p)/(x_5 − x_4) · I_4 + (x_p − x_4)/(x_5 − x_4) · I_5`.
//!
//! The incremental form (slide 27) starts each edge with the direct formula on the first scanline
//! that uses it and then adds `ΔI = (I_1 − I_2)/(y_1 − y_2)` per scanline (the slide steps y
//! upwards and writes `(I_2 − I_1)/(y_1 − y_2)`; our screen y grows downwards, which flips the
//! sign); along a scanline it starts with the direct `I_p` of the first pixel and adds
//! `ΔI_p = (I_5 − I_4)/(x_5 − x_4)` per pixel.
//!
//! The slide formulas divide by `y_1 − y_2` and `x_5 − x_4`. The first is never zero: the fill
//! rule never interpolates along a horizontal edge. The second is positive on every span that
//! covers a pixel centre, except on a sliver thinner than the rounding of its crossings, where
//! `I_p = I_4` is used instead.

use super::scanline::{for_each_span, Crossing, Span};
use crate::error::Error;
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// Largest accepted |coordinate| of a vertex. Beyond about 2⁵² a pixel centre is no longer
/// representable in f64; 10¹⁵ leaves room for the edge arithmetic.
pub const MAX_COORDINATE: f64 = 1e15;
/// Largest accepted |intensity| of a vertex.
pub const MAX_INTENSITY: f64 = 1e12;
/// Largest accepted screen side.
pub const MAX_SIDE: u32 = 65_536;
/// Largest accepted number of screen pixels (width · height): every covered pixel is part of the
/// result (and of `illum gouraud`'s output), so the screen bounds the work and the output's size
/// (about 30 MB of JSON at most).
pub const MAX_PIXELS: u64 = 1 << 20;
/// Largest screen a step trace is recorded for: the trace keeps every term of every pixel.
pub const MAX_TRACE_PIXELS: u64 = 1 << 16;
/// The unit roundoff of f64, `u = 2⁻⁵³`.
pub const UNIT_ROUNDOFF: f64 = f64::EPSILON / 2.0;

/// A vertex of the screen triangle with its intensity `I_i`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[ts(rename = "GouraudVertex")]
pub struct Vertex {
    pub x: f64,
    pub y: f64,
    pub i: f64,
}

/// Direct evaluation (slide 26) or the incremental form (slide 27).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Evaluation {
    #[default]
    Direct,
    Incremental,
}

/// One shaded pixel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[ts(rename = "GouraudPixel")]
pub struct Pixel {
    pub x: u32,
    pub y: u32,
    pub i: f64,
}

/// The terms of `I_4` (or `I_5`) on one scanline: the crossed edge, its endpoints' `y` and `I`
/// in the slide's names (1 = the upper endpoint, 2 = the lower one), the two weights, the
/// crossing `x`, and the value used.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct EdgeTerms {
    /// Vertex indices (into [`Trace::vertices`]) of endpoints 1 and 2.
    pub edge: [usize; 2],
    pub y1: f64,
    pub y2: f64,
    pub i1: f64,
    pub i2: f64,
    /// `(y_s − y_2)/(y_1 − y_2)`, the weight of `I_1`.
    pub w1: f64,
    /// `(y_1 − y_s)/(y_1 − y_2)`, the weight of `I_2`.
    pub w2: f64,
    /// The crossing `x_4` (or `x_5`).
    pub x: f64,
    /// The intensity used: `w1·I1 + w2·I2` (direct) or the previous scanline's value plus
    /// `delta_i` (incremental, when `stepped`).
    pub i: f64,
    /// The direct value `w1·I1 + w2·I2`, for comparison.
    pub i_direct: f64,
    /// The per-scanline increment `ΔI = (I_1 − I_2)/(y_1 − y_2)` (y growing downwards).
    pub delta_i: f64,
    /// True when `i` was stepped from the previous scanline rather than computed directly.
    pub stepped: bool,
}

/// One pixel of a scanline with the terms of `I_p`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct PixelTerms {
    pub x: u32,
    /// The pixel centre `x_p = x + ½`.
    pub xp: f64,
    /// `(x_5 − x_p)/(x_5 − x_4)`, the weight of `I_4`.
    pub w4: f64,
    /// `(x_p − x_4)/(x_5 − x_4)`, the weight of `I_5`.
    pub w5: f64,
    /// The intensity written (direct or incremental).
    pub i: f64,
    /// The direct `w4·I4 + w5·I5` (from the direct `I_4`, `I_5`), for comparison.
    pub i_direct: f64,
    /// The largest `|incremental − direct|` of every edge value and pixel computed so far, this
    /// pixel included (0 for direct evaluation).
    pub worst_so_far: f64,
}

/// One scanline of the trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct ScanlineTerms {
    pub row: u32,
    /// The scanline's centre `y_s = row + ½` (the slide's `y_4 = y_5`).
    pub ys: f64,
    /// Left crossing, point 4.
    pub i4: EdgeTerms,
    /// Right crossing, point 5.
    pub i5: EdgeTerms,
    /// `ΔI_p = (I_5 − I_4)/(x_5 − x_4)`, the per-pixel increment (0 when `x_5 = x_4`).
    pub delta_ip: f64,
    /// The largest `|incremental − direct|` so far, after this scanline's `I_4` and `I_5`.
    pub worst_so_far: f64,
    /// The covered pixels, left to right (possibly none).
    pub pixels: Vec<PixelTerms>,
}

/// Everything the rasterizer computed for one triangle, in order: the vertex intensities, then
/// scanline by scanline the edge crossings with I4 and I5, then each pixel's I_p. A stepper
/// replays this record; it never recomputes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[ts(rename = "GouraudTrace")]
pub struct Trace {
    pub evaluation: Evaluation,
    pub vertices: [Vertex; 3],
    pub scanlines: Vec<ScanlineTerms>,
}

/// The result of [`rasterize`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct Gouraud {
    /// Covered pixels in scanline order (top to bottom, left to right).
    pub pixels: Vec<Pixel>,
    /// Guaranteed bound on `|I_incremental − I_direct|` over all pixels (see
    /// [`incremental_bound`]); 0 for direct evaluation.
    pub bound: f64,
    /// The step trace, when asked for.
    pub trace: Option<Trace>,
}

/// Bound on `|I_incremental − I_direct|` for a pixel reached after `rows` scanline increments
/// along an edge and `pixels` increments along its scanline, with vertex intensities of largest
/// magnitude `m`, in f64 with unit roundoff `u = 2⁻⁵³`:
///
/// `2 · (54 + 3·rows + pixels) · u · m`.
///
/// Derivation (first order in u, then doubled to cover the higher-order terms). The direct edge
/// value `w1·I1 + w2·I2` has weights with relative error ≤ 3u (two subtractions, one division) and
/// two products and a sum, so its error is ≤ 5um. Each incremental step adds the rounded `ΔI`,
/// whose relative error is ≤ 3u; as the number of steps k is at most `y_2 − y_1` (rows are one
/// apart), the accumulated increment error is ≤ 3u·k·|ΔI| ≤ 3u·|I_1 − I_2| ≤ 6um, plus ≤ um of
/// rounding per addition: after k steps an edge value is off by E ≤ (11 + k)·um. On the scanline
/// the first pixel's direct `I_p` (weights in [0, 1]) is off by ≤ E + 5um; `ΔI_p` inherits
/// (e₄ + e₅)/(x₅ − x₄) ≤ 2E/(x₅ − x₄) from the edge values and 6um/(x₅ − x₄) of its own, and at
/// most `x₅ − x₄` pixel steps are taken, so the pixel is off by ≤ 3E + 11um + pixels·um
/// = (44 + 3k + pixels)·um from the exact interpolant; the direct pixel is off by ≤ 10um. The
/// difference is ≤ (54 + 3k + pixels)·um.
///
/// At 20 000 scanlines and a 20 000-pixel span that is about 1.8·10⁻¹¹·m: the drift of the
/// incremental form is real but far below anything an 8-bit pixel can show. Negative or
/// non-finite `m` gives a bound of 0.
pub fn incremental_bound(rows: u64, pixels: u64, m: f64) -> f64 {
    if !(m > 0.0 && m.is_finite()) {
        return 0.0;
    }
    2.0 * (54.0 + 3.0 * rows as f64 + pixels as f64) * UNIT_ROUNDOFF * m
}

/// Checks a triangle and screen before rasterizing; errors name the offending value
/// (`tri[1].y`, `width`, …).
pub fn validate(tri: &[Vertex; 3], width: u32, height: u32) -> Result<(), Error> {
    // Like `check_range`, but huge values are printed in exponent form, so the message stays
    // one short line.
    let check = |path: String, value: f64, max: f64| {
        if !value.is_finite() {
            return Err(Error::param(
                path,
                format!("must be a finite number, got {value}"),
            ));
        }
        if value.abs() > max {
            return Err(Error::param(
                path,
                format!("must lie in [-{max:e}, {max:e}], got {value:e}"),
            ));
        }
        Ok(())
    };
    for (k, v) in tri.iter().enumerate() {
        check(format!("tri[{k}].x"), v.x, MAX_COORDINATE)?;
        check(format!("tri[{k}].y"), v.y, MAX_COORDINATE)?;
        check(format!("tri[{k}].i"), v.i, MAX_INTENSITY)?;
    }
    for (name, side) in [("width", width), ("height", height)] {
        if side == 0 || side > MAX_SIDE {
            return Err(Error::param(
                name,
                format!("must be an integer in [1, {MAX_SIDE}], got {side}"),
            ));
        }
    }
    if width as u64 * height as u64 > MAX_PIXELS {
        return Err(Error::param(
            "width",
            format!("width × height must be at most {MAX_PIXELS} pixels"),
        ));
    }
    Ok(())
}

/// A running edge intensity for the incremental form: which edge it belongs to and its value.
#[derive(Clone, Copy)]
struct Running {
    edge: [usize; 2],
    i: f64,
    steps: u64,
}

fn edge_terms(
    tri: &[Vertex; 3],
    c: &Crossing,
    evaluation: Evaluation,
    running: &mut Option<Running>,
) -> (EdgeTerms, u64) {
    let (a, b) = (tri[c.upper], tri[c.lower]);
    let edge = [c.upper, c.lower];
    let i_direct = c.w_upper * a.i + c.w_lower * b.i;
    // dI/dy along the edge, with y growing downwards (slide 27 with the sign flipped).
    let delta_i = (a.i - b.i) / (a.y - b.y);
    let (i, stepped, steps) = match (evaluation, *running) {
        (Evaluation::Incremental, Some(r)) if r.edge == edge => (r.i + delta_i, true, r.steps + 1),
        _ => (i_direct, false, 0),
    };
    *running = Some(Running { edge, i, steps });
    (
        EdgeTerms {
            edge,
            y1: a.y,
            y2: b.y,
            i1: a.i,
            i2: b.i,
            w1: c.w_upper,
            w2: c.w_lower,
            x: c.x,
            i,
            i_direct,
            delta_i,
            stepped,
        },
        steps,
    )
}

/// Gouraud-shades the triangle on a `width × height` screen: every pixel whose centre it covers
/// under the top-left rule (see [`super::scanline`]), with its intensity from the slides'
/// edge-then-scanline interpolation, evaluated directly or incrementally; with `trace`, also the
/// full step record.
///
/// Degenerate triangles (zero area, sub-pixel ones that contain no pixel centre) give no pixels;
/// horizontal edges are never interpolated along; vertices far off screen are fine (only rows and
/// columns on the screen are visited, and the incremental form starts at the first visible
/// scanline and pixel). Out-of-range input is an [`Error`] (see [`validate`]).
pub fn rasterize(
    tri: &[Vertex; 3],
    width: u32,
    height: u32,
    evaluation: Evaluation,
    trace: bool,
) -> Result<Gouraud, Error> {
    validate(tri, width, height)?;
    if trace && width as u64 * height as u64 > MAX_TRACE_PIXELS {
        return Err(Error::param(
            "width",
            format!("width × height must be at most {MAX_TRACE_PIXELS} pixels for a step trace"),
        ));
    }
    let points = tri.map(|v| DVec2::new(v.x, v.y));
    let m = tri.iter().map(|v| v.i.abs()).fold(0.0, f64::max);
    let mut pixels = Vec::new();
    let mut scanlines = Vec::new();
    let (mut left_run, mut right_run) = (None, None);
    let (mut max_rows, mut max_span) = (0u64, 0u64);
    let mut worst = 0f64;
    for_each_span(&points, width, height, |s: &Span| {
        let (i4, rows4) = edge_terms(tri, &s.left, evaluation, &mut left_run);
        let (i5, rows5) = edge_terms(tri, &s.right, evaluation, &mut right_run);
        worst = worst
            .max((i4.i - i4.i_direct).abs())
            .max((i5.i - i5.i_direct).abs());
        let worst_edges = worst;
        max_rows = max_rows.max(rows4).max(rows5);
        let (x4, x5) = (i4.x, i5.x);
        // A span that covers a centre is wider than zero, except for a sliver narrower than the
        // rounding of its crossings: there the scanline's intensity is taken as I4.
        let width45 = x5 - x4;
        let wide = width45 > 0.0;
        let delta_ip = if wide { (i5.i - i4.i) / width45 } else { 0.0 };
        let mut row_terms = Vec::new();
        let mut ip = 0.0;
        for (k, x) in (s.x_begin..s.x_end).enumerate() {
            let xp = x as f64 + 0.5;
            let (w4, w5) = if wide {
                ((x5 - xp) / width45, (xp - x4) / width45)
            } else {
                (1.0, 0.0)
            };
            let i_direct = w4 * i4.i_direct + w5 * i5.i_direct;
            ip = match evaluation {
                Evaluation::Direct => i_direct,
                Evaluation::Incremental if k == 0 => w4 * i4.i + w5 * i5.i,
                Evaluation::Incremental => ip + delta_ip,
            };
            pixels.push(Pixel { x, y: s.row, i: ip });
            worst = worst.max((ip - i_direct).abs());
            if trace {
                row_terms.push(PixelTerms {
                    worst_so_far: worst,
                    x,
                    xp,
                    w4,
                    w5,
                    i: ip,
                    i_direct,
                });
            }
        }
        max_span = max_span.max((s.x_end - s.x_begin).saturating_sub(1) as u64);
        if trace {
            scanlines.push(ScanlineTerms {
                worst_so_far: worst_edges,
                row: s.row,
                ys: s.ys,
                i4,
                i5,
                delta_ip,
                pixels: row_terms,
            });
        }
    });
    let bound = match evaluation {
        Evaluation::Direct => 0.0,
        Evaluation::Incremental => incremental_bound(max_rows, max_span, m),
    };
    Ok(Gouraud {
        pixels,
        bound,
        trace: trace.then_some(Trace {
            evaluation,
            vertices: *tri,
            scanlines,
        }),
    })
}
