//! The intensity profile along one scanline of a rendered frame, with its derivative: the plot
//! behind the Mach bands of slides 28–29.
//!
//! Gouraud shading interpolates intensities linearly inside each polygon, so along a scanline the
//! intensity is continuous and piecewise linear: its derivative is a staircase that jumps where the
//! scanline crosses a polygon edge. The eye exaggerates exactly those jumps of slope into bright
//! and dark stripes. This module reads the profile off a [`Frame`], differentiates it by finite
//! differences and locates the jumps (the *kinks*), so a widget can plot what the eye reacts to.
//!
//! Coordinates: column `x` has its centre at `x + ½`, as everywhere in the rasterizer; the
//! derivative is in intensity per pixel.

use super::renderer::Frame;
use crate::error::{check_range, Error};
use crate::shading::luminance;
use serde::{Deserialize, Serialize};

/// Default threshold for [`Kink`] detection, in intensity per pixel²: a slope that changes by less
/// between neighbouring pixels is not reported. The f32 frames carry about 10⁻⁷ of rounding per
/// pixel, so their second differences are a few 10⁻⁷ where the profile is linear; the Gouraud
/// slope jumps on the widget's low-poly meshes are 10⁻³ and more.
pub const DEFAULT_MIN_JUMP: f64 = 1e-4;

/// A place where the slope of the profile jumps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct Kink {
    /// Screen x of the kink (pixel-centre coordinates: column `k` is at `k + ½`).
    pub x: f64,
    /// The slope after the kink minus the slope before it, in intensity per pixel.
    pub jump: f64,
}

/// The profile of one scanline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct Profile {
    pub row: u32,
    pub width: u32,
    /// `I(x)` per column, `None` where nothing was drawn.
    pub intensity: Vec<Option<f64>>,
    /// `dI/dx` per column, `None` where nothing was drawn (see [`scanline`] for the stencil).
    pub derivative: Vec<Option<f64>>,
    /// The covered runs `[begin, end)` of the row, left to right.
    pub spans: Vec<[u32; 2]>,
    /// The slope jumps, left to right.
    pub kinks: Vec<Kink>,
}

/// The intensity profile of `frame` along `row`, its derivative and its kinks.
///
/// The derivative is taken over each covered run separately, never across an uncovered pixel
/// (the background is not part of the surface):
/// - inside a run the central difference `(I[x+1] − I[x−1]) / 2`, exact for linear and quadratic
///   profiles;
/// - at the first and last pixel of a run the one-sided difference towards the inside
///   (`I[x+1] − I[x]`, `I[x] − I[x−1]`), exact for linear profiles;
/// - on a run of a single pixel 0, since there is no neighbour to compare with;
/// - on an uncovered pixel `None`.
///
/// Kinks come from the second differences `Δ²[x] = I[x+1] − 2·I[x] + I[x−1]` inside runs. A kink
/// of a piecewise linear profile between the centres of columns `k` and `k+1` shows in `Δ²[k]`
/// and `Δ²[k+1]` only, with weights proportional to its distance from the other centre; their sum
/// is the jump of slope and their weighted centre the kink's exact position. So a kink is reported
/// for every group of one or two neighbouring pixels with `|Δ²| > min_jump` of the same sign, at
/// `x = Σ (k + ½)·Δ²[k] / Σ Δ²[k]` with `jump = Σ Δ²[k]`, provided the group stands out: its sum
/// exceeds three times the `|Δ²|` of the pixels just outside it. Longer groups, and groups that
/// do not stand out, are curvature of a smooth profile (a finely shaded sphere seen small, or the
/// bend of a Phong profile), not a jump, and are not reported. The limits of reading kinks off
/// pixels: two kinks closer than about two pixels are missed, and on a run of four or fewer
/// pixels strong curvature cannot be told from a kink.
///
/// Errors: `row` outside the frame, a negative or non-finite `min_jump`, or a frame whose buffers
/// do not match its size. Non-finite intensities count as uncovered.
pub fn scanline(frame: &Frame, row: u32, min_jump: f64) -> Result<Profile, Error> {
    let (w, h) = (frame.width as usize, frame.rows.len() as usize);
    if frame.intensities.len() != w * h || frame.covered.len() != w * h {
        return Err(Error::Invalid(format!(
            "frame: {}×{} pixels but {} intensities and {} coverage flags",
            frame.width,
            frame.rows.len(),
            frame.intensities.len(),
            frame.covered.len()
        )));
    }
    if row < frame.rows.begin || row >= frame.rows.end {
        return Err(Error::param(
            "row",
            format!(
                "must be an integer in [{}, {}], got {row}",
                frame.rows.begin,
                frame.rows.end.max(1) - 1
            ),
        ));
    }
    check_range("min_jump", min_jump, 0.0, f64::MAX)?;
    let start = (row - frame.rows.begin) as usize * w;
    let intensity: Vec<Option<f64>> = (start..start + w)
        .map(|k| {
            let v = luminance(frame.intensities[k].as_dvec3().to_array());
            (frame.covered[k] && v.is_finite()).then_some(v)
        })
        .collect();
    let spans = runs(&intensity);
    let mut derivative = vec![None; w];
    let mut kinks = Vec::new();
    for &[b, e] in &spans {
        let run: Vec<f64> = intensity[b as usize..e as usize]
            .iter()
            .flatten()
            .copied()
            .collect();
        for (k, d) in run_derivative(&run).into_iter().enumerate() {
            derivative[b as usize + k] = Some(d);
        }
        kinks.extend(run_kinks(&run, b, min_jump));
    }
    Ok(Profile {
        row,
        width: frame.width,
        intensity,
        derivative,
        spans,
        kinks,
    })
}

/// The maximal runs of `Some` values as `[begin, end)`.
fn runs(values: &[Option<f64>]) -> Vec<[u32; 2]> {
    let mut out = Vec::new();
    let mut begin = None;
    for (x, v) in values.iter().enumerate() {
        match (v.is_some(), begin) {
            (true, None) => begin = Some(x),
            (false, Some(b)) => {
                out.push([b as u32, x as u32]);
                begin = None;
            }
            _ => {}
        }
    }
    if let Some(b) = begin {
        out.push([b as u32, values.len() as u32]);
    }
    out
}

/// The derivative of one covered run (see [`scanline`] for the stencil at the ends).
fn run_derivative(run: &[f64]) -> Vec<f64> {
    let n = run.len();
    (0..n)
        .map(|k| match (k, n) {
            (_, 1) => 0.0,
            (0, _) => run[1] - run[0],
            (k, n) if k == n - 1 => run[k] - run[k - 1],
            (k, _) => (run[k + 1] - run[k - 1]) / 2.0,
        })
        .collect()
}

/// The kinks of one covered run starting at column `begin` (see [`scanline`]).
fn run_kinks(run: &[f64], begin: u32, min_jump: f64) -> Vec<Kink> {
    let n = run.len();
    // Δ² of the interior pixels; the run's ends have none and count as 0.
    let d2 = |k: usize| {
        if k == 0 || k + 1 >= n {
            0.0
        } else {
            run[k + 1] - 2.0 * run[k] + run[k - 1]
        }
    };
    let flagged = |k: usize| d2(k).abs() > min_jump;
    let mut out = Vec::new();
    let mut k = 1;
    while k + 1 < n {
        if !flagged(k) {
            k += 1;
            continue;
        }
        // A group: neighbouring flagged pixels whose Δ² has the same sign.
        let positive = d2(k) > 0.0;
        let mut end = k + 1;
        while end + 1 < n && flagged(end) && (d2(end) > 0.0) == positive {
            end += 1;
        }
        let jump: f64 = (k..end).map(d2).sum();
        let outside = d2(k - 1).abs().max(d2(end).abs());
        if end - k <= 2 && jump.abs() > 3.0 * outside {
            let moment: f64 = (k..end)
                .map(|j| (begin as f64 + j as f64 + 0.5) * d2(j))
                .sum();
            out.push(Kink {
                x: moment / jump,
                jump,
            });
        }
        k = end;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::Stats;

    /// A frame whose row 1 holds `f(x + ½)` where `covered(x)`, rows 0 and 2 empty.
    fn frame_with_row(width: u32, f: impl Fn(f64) -> f64, covered: impl Fn(u32) -> bool) -> Frame {
        let w = width as usize;
        let mut intensities = vec![glam::Vec3::ZERO; 3 * w];
        let mut cov = vec![false; 3 * w];
        for x in 0..width {
            if covered(x) {
                intensities[w + x as usize] = glam::Vec3::splat(f(x as f64 + 0.5) as f32);
                cov[w + x as usize] = true;
            }
        }
        Frame {
            width,
            height: 3,
            rows: crate::image::Rows::all(3),
            intensities,
            covered: cov,
            stats: Stats::default(),
            skipped: Vec::new(),
        }
    }

    #[test]
    fn linear_ramp_has_a_constant_derivative_and_no_kinks() {
        // I = 0.1 + 0.02·x: the slope is 0.02 per pixel everywhere, ends included.
        let f = frame_with_row(40, |x| 0.1 + 0.02 * x, |_| true);
        let p = scanline(&f, 1, DEFAULT_MIN_JUMP).unwrap();
        assert_eq!(p.spans, vec![[0, 40]]);
        for (x, d) in p.derivative.iter().enumerate() {
            assert!((d.unwrap() - 0.02).abs() < 1e-6, "x = {x}: {d:?}");
        }
        for (x, i) in p.intensity.iter().enumerate() {
            assert!((i.unwrap() - (0.1 + 0.02 * (x as f64 + 0.5))).abs() < 1e-6);
        }
        assert!(p.kinks.is_empty(), "{:?}", p.kinks);
    }

    #[test]
    fn quadratic_ramp_central_differences_are_exact() {
        // I = a·(x − 20)², dI/dx = 2a·(x − 20): exact inside, off by a at the ends (one-sided).
        let a = 1e-3;
        let f = frame_with_row(40, |x| a * (x - 20.0) * (x - 20.0), |_| true);
        let p = scanline(&f, 1, 1.0).unwrap();
        for x in 1..39 {
            let want = 2.0 * a * (x as f64 + 0.5 - 20.0);
            assert!((p.derivative[x].unwrap() - want).abs() < 1e-6, "x = {x}");
        }
        let (first, last) = (p.derivative[0].unwrap(), p.derivative[39].unwrap());
        assert!((first - (2.0 * a * (1.0 - 20.0))).abs() < 1e-6);
        assert!((last - (2.0 * a * (39.0 - 20.0))).abs() < 1e-6);
        // Its constant second difference 2a = 2·10⁻³ is curvature, not a kink.
        let p = scanline(&f, 1, 1e-4).unwrap();
        assert!(p.kinks.is_empty(), "{:?}", p.kinks);
    }

    #[test]
    fn a_kink_of_a_piecewise_linear_profile_is_found_at_its_exact_position() {
        for c in [10.3, 10.5, 10.9, 17.0] {
            let (s1, s2) = (0.03, -0.01);
            let f = frame_with_row(
                32,
                |x| 0.5 + if x < c { s1 } else { s2 } * (x - c),
                |_| true,
            );
            let p = scanline(&f, 1, DEFAULT_MIN_JUMP).unwrap();
            assert_eq!(p.kinks.len(), 1, "c = {c}: {:?}", p.kinks);
            let k = p.kinks[0];
            assert!((k.x - c).abs() < 1e-3, "c = {c}: found at {}", k.x);
            assert!(
                (k.jump - (s2 - s1)).abs() < 1e-5,
                "c = {c}: jump {}",
                k.jump
            );
            // The derivative is the staircase s1 … s2, with one mixed sample around the kink.
            assert!((p.derivative[2].unwrap() - s1).abs() < 1e-6);
            assert!((p.derivative[29].unwrap() - s2).abs() < 1e-6);
        }
    }

    #[test]
    fn gaps_split_the_row_into_runs_with_one_sided_ends() {
        // Covered: 2..6 and 9, and 12..14; the rest is background.
        let cov = |x: u32| (2..6).contains(&x) || x == 9 || (12..14).contains(&x);
        // A ramp with a step of 0.5 in the middle gap: the step is in the background.
        let f = frame_with_row(16, |x| 0.01 * x + if x > 8.0 { 0.5 } else { 0.0 }, cov);
        let p = scanline(&f, 1, DEFAULT_MIN_JUMP).unwrap();
        assert_eq!(p.spans, vec![[2, 6], [9, 10], [12, 14]]);
        for x in [0, 1, 6, 7, 8, 10, 11, 14, 15] {
            assert_eq!(p.intensity[x], None);
            assert_eq!(p.derivative[x], None);
        }
        let i = |x: usize| p.intensity[x].unwrap();
        assert_eq!(p.derivative[2], Some(i(3) - i(2)));
        assert_eq!(p.derivative[5], Some(i(5) - i(4)));
        assert_eq!(p.derivative[9], Some(0.0));
        assert_eq!(p.derivative[12], Some(i(13) - i(12)));
        assert_eq!(p.derivative[13], Some(i(13) - i(12)));
        // The step is no kink: differences never cross the background.
        assert!(p.kinks.is_empty(), "{:?}", p.kinks);
        assert!(p
            .derivative
            .iter()
            .flatten()
            .all(|d| (d - 0.01).abs() < 1e-6 || *d == 0.0));
    }

    /// A diffuse low-poly cylinder under parallel light: its Gouraud intensity is the same at
    /// both ends of each vertical edge, so along a row it is linear between the edges and bends
    /// exactly where the row crosses one. Every edge between two visible faces must show up as a
    /// kink within a pixel of its projection (computed here from the camera, not the renderer),
    /// and every clear kink must lie on a projected edge.
    #[test]
    fn gouraud_kinks_sit_on_the_projected_polygon_edges() {
        use crate::raster::Shading;
        use crate::scene::polygon::{MeshKind, PolygonScene as Params};
        use glam::Vec3;
        let (w, h, n) = (240u32, 240u32, 8u32);
        let mut p = Params {
            mesh: MeshKind::Cylinder,
            tessellation: Some(n),
            shading: Shading::Gouraud,
            camera: Some(crate::raster::Camera::default()),
            ..Params::default()
        };
        p.illumination.material.ks = crate::shading::Rgb::grey(0.0);
        // Light from the camera's side: every visible face is lit, so the terminator (where
        // max(0, N·L) bends the exact profile too) is out of sight.
        p.illumination.lights = vec![crate::light::Light::Directional {
            direction: [0.05, -1.0, 0.35],
            intensity: crate::shading::Rgb::grey(1.0),
        }];
        let frame = p.render(w, h).unwrap();
        let proj = p.camera().projection(w, h);
        let eye = p.camera().eye();
        let mesh = p.build_mesh().unwrap();
        let row = h / 2;
        let ys = row as f64 + 0.5;
        let profile = scanline(&frame, row, DEFAULT_MIN_JUMP).unwrap();
        let faces_eye = |phi: f32| {
            let n = Vec3::new(phi.cos(), phi.sin(), 0.0);
            n.dot(eye - 1.3 * n) > 0.0
        };
        let step = std::f32::consts::TAU / n as f32;
        let mut checked = 0;
        for j in 0..n as usize {
            let phi = j as f32 * step;
            if !(faces_eye(phi - step / 2.0) && faces_eye(phi + step / 2.0)) {
                continue;
            }
            // Side vertex j at the bottom ring and at the top ring (rows of `n + 1` vertices).
            let (b, t) = (mesh.positions[j], mesh.positions[j + n as usize + 1]);
            let (bx, by, _) = proj.to_screen(proj.to_view(b));
            let (tx, ty, _) = proj.to_screen(proj.to_view(t));
            if !((ty..by).contains(&ys)) {
                continue;
            }
            let x = tx + (ys - ty) / (by - ty) * (bx - tx);
            let nearest = profile
                .kinks
                .iter()
                .map(|k| (k.x - x).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(
                nearest < 1.0,
                "edge {j} at x = {x:.2}: kinks {:?}",
                profile.kinks
            );
            checked += 1;
        }
        assert!(checked >= 2, "only {checked} edges checked");
        // Conversely, every clear kink lies on an edge or on a quad's diagonal (bottom j to top
        // j + 1), where perspective bends the profile a little.
        let crossing = |a: Vec3, b: Vec3| {
            let (ax, ay, _) = proj.to_screen(proj.to_view(a));
            let (bx, by, _) = proj.to_screen(proj.to_view(b));
            ax + (ys - ay) / (by - ay) * (bx - ax)
        };
        let ring = n as usize + 1;
        let lines: Vec<f64> = (0..n as usize)
            .flat_map(|j| {
                let (b, t) = (mesh.positions[j], mesh.positions[j + ring]);
                [crossing(b, t), crossing(b, mesh.positions[j + 1 + ring])]
            })
            .collect();
        for k in profile.kinks.iter().filter(|k| k.jump.abs() > 1e-3) {
            assert!(
                lines.iter().any(|&x| (x - k.x).abs() < 1.0),
                "kink {k:?} on no edge of {lines:?}"
            );
        }
        // The exact-normal reference of the same cylinder is smooth: no kink is reported.
        p.shading = Shading::Exact;
        let smooth = scanline(&p.render(w, h).unwrap(), row, DEFAULT_MIN_JUMP).unwrap();
        assert!(smooth.kinks.is_empty(), "{:?}", smooth.kinks);
    }

    #[test]
    fn degenerate_inputs() {
        let f = frame_with_row(8, |x| x, |_| true);
        // Empty rows give no runs, all None.
        let p = scanline(&f, 0, DEFAULT_MIN_JUMP).unwrap();
        assert!(p.spans.is_empty() && p.kinks.is_empty());
        assert!(p.intensity.iter().chain(&p.derivative).all(Option::is_none));
        // A one-column frame.
        let one = frame_with_row(1, |_| 0.5, |_| true);
        let p = scanline(&one, 1, DEFAULT_MIN_JUMP).unwrap();
        assert_eq!(p.derivative, vec![Some(0.0)]);
        // Out of range.
        assert!(scanline(&f, 3, DEFAULT_MIN_JUMP)
            .unwrap_err()
            .to_string()
            .starts_with("row:"));
        assert!(scanline(&f, 1, -1.0).is_err());
        assert!(scanline(&f, 1, f64::NAN).is_err());
        let mut broken = f.clone();
        broken.covered.pop();
        assert!(scanline(&broken, 1, DEFAULT_MIN_JUMP).is_err());
        // A non-finite intensity is treated as background.
        let mut nan = f.clone();
        nan.intensities[8 + 4] = glam::Vec3::splat(f32::NAN);
        let p = scanline(&nan, 1, DEFAULT_MIN_JUMP).unwrap();
        assert_eq!(p.spans, vec![[0, 4], [5, 8]]);
    }
}
