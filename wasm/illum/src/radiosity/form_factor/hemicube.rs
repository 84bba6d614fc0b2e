//! The hemicube (Cohen and Greenberg 1985): the hemisphere over a patch replaced by half a cube —
//! a full top face and four half side faces — whose pixels carry precomputed *delta form
//! factors*. Every other patch is projected onto the five faces and rasterized into an *item
//! buffer* with a depth test, so each pixel remembers the nearest patch; `F_ij` is the sum of the
//! delta form factors of the pixels showing `j`.
//!
//! Rasterization uses the project's rasterizer: [`clip_near`] for the near plane of each face and
//! [`for_each_span`] (top-left rule) for the pixels. The other frustum planes of a face need no
//! clipping: `for_each_span` only visits rows and columns on the screen, which is exactly the
//! face; and a side face's screen is only the upper half of the cube's side, so whatever lies
//! below the patch's tangent plane projects below it and is never visited. The geometry is
//! handed to the rasterizer in f32 view coordinates relative to the hemicube's centre (small
//! numbers, so f32 keeps them to ~10⁻⁷ of the scene size); depths and delta form factors are f64.
//!
//! Delta form factors: the textbook values at pixel centres are `ΔF = ΔA / (π (x² + y² + 1)²)`
//! on the top face and `ΔF = z ΔA / (π (y² + z² + 1)²)` on a side face ([`DeltaFormFactors::centre`]);
//! they sum to 1 only up to `O(1/res²)`. The default, [`DeltaFormFactors::exact`], is each pixel's
//! exact form factor by Lambert's formula, which sum to 1 to rounding, so rows of a closed scene
//! sum to 1 and the furnace stays exact.

use super::super::patch::Patch;
use super::analytic::point_to_polygon;
use crate::error::{check_range, Error};
use crate::raster::clip::{clip_near, ClipVertex};
use crate::raster::scanline::for_each_span;
use glam::{DVec2, DVec3, Vec3};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Largest accepted hemicube resolution (pixels per side of the top face).
pub const MAX_RESOLUTION: u32 = 2048;

/// The five faces in their order everywhere (item buffers, stats).
pub const FACE_NAMES: [&str; 5] = ["top", "+u", "-u", "+v", "-v"];

/// Settings of a hemicube form-factor row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HemicubeOptions {
    /// Pixels per side of the top face (even, 2 ..= 2048); side faces are `res × res/2`.
    pub resolution: u32,
    /// `K`: a `K × K` grid of hemicubes over the source patch (1 ..= 32), averaged by area.
    pub hemicubes: u32,
}

impl Default for HemicubeOptions {
    fn default() -> Self {
        HemicubeOptions {
            resolution: 64,
            hemicubes: 1,
        }
    }
}

impl HemicubeOptions {
    pub fn validate(&self) -> Result<(), Error> {
        check_range(
            "resolution",
            self.resolution as f64,
            2.0,
            MAX_RESOLUTION as f64,
        )?;
        if !self.resolution.is_multiple_of(2) {
            return Err(Error::param(
                "resolution",
                format!(
                    "must be even (the side faces are half as high), got {}",
                    self.resolution
                ),
            ));
        }
        check_range("hemicubes", self.hemicubes as f64, 1.0, 32.0)
    }
}

/// The delta form factors of one resolution: `top` is `res × res` (row-major, row 0 at the far
/// `+v` edge), `side` is `res × res/2` (row 0 at the top of the side face, the cube's rim) and
/// serves all four side faces.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DeltaFormFactors {
    pub resolution: u32,
    pub top: Vec<f64>,
    pub side: Vec<f64>,
}

/// The local frame of one face: its axis and the screen's x and up directions, in the frame
/// (tangent t₁, tangent t₂, normal n) of the patch.
fn face_frame(face: usize) -> (DVec3, DVec3, DVec3) {
    let (x, y, z) = (DVec3::X, DVec3::Y, DVec3::Z);
    match face {
        0 => (z, x, y),
        1 => (x, y, z),
        2 => (-x, -y, z),
        3 => (y, -x, z),
        _ => (-y, x, z),
    }
}

impl DeltaFormFactors {
    fn build(res: u32, f: impl Fn(usize, f64, f64, f64) -> f64) -> DeltaFormFactors {
        let h = 2.0 / res as f64;
        let mut top = Vec::with_capacity((res * res) as usize);
        let mut side = Vec::with_capacity((res * res / 2) as usize);
        for (face, out, rows) in [(0usize, &mut top, res), (1, &mut side, res / 2)] {
            for row in 0..rows {
                for col in 0..res {
                    // The pixel's lower-left corner in face coordinates (x right, y up, ∈ [−1, 1]).
                    let x0 = -1.0 + col as f64 * h;
                    let y0 = 1.0 - (row + 1) as f64 * h;
                    out.push(f(face, x0, y0, h));
                }
            }
        }
        DeltaFormFactors {
            resolution: res,
            top,
            side,
        }
    }

    /// Each pixel's exact form factor from the cube's centre (Lambert's contour integral over
    /// the pixel square): they sum to 1 up to rounding.
    pub fn exact(res: u32) -> DeltaFormFactors {
        DeltaFormFactors::build(res, |face, x0, y0, h| {
            let (axis, ex, ey) = face_frame(face);
            let p = |x: f64, y: f64| axis + x * ex + y * ey;
            let quad = [p(x0, y0), p(x0 + h, y0), p(x0 + h, y0 + h), p(x0, y0 + h)];
            point_to_polygon(DVec3::ZERO, DVec3::Z, &quad)
        })
    }

    /// The classic centre-sample values of Cohen and Greenberg.
    pub fn centre(res: u32) -> DeltaFormFactors {
        DeltaFormFactors::build(res, |face, x0, y0, h| {
            let (x, y) = (x0 + 0.5 * h, y0 + 0.5 * h);
            let da = h * h;
            let r2 = x * x + y * y + 1.0;
            if face == 0 {
                da / (PI * r2 * r2)
            } else {
                y * da / (PI * r2 * r2)
            }
        })
    }

    /// The sum over the whole hemicube (top plus four sides).
    pub fn total(&self) -> f64 {
        self.top.iter().sum::<f64>() + 4.0 * self.side.iter().sum::<f64>()
    }

    /// The delta form factor of pixel `idx` of face `face`.
    pub fn at(&self, face: usize, idx: usize) -> f64 {
        if face == 0 {
            self.top[idx]
        } else {
            self.side[idx]
        }
    }
}

/// The work one hemicube did, by kind (skipped work with its reason in the field's doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, ts_rs::TS)]
pub struct HemicubeStats {
    pub hemicubes: u64,
    /// Targets projected onto at least one face.
    pub targets_drawn: u64,
    /// Skipped: every vertex at or below the source's tangent plane (cannot be seen).
    pub below_horizon: u64,
    /// Skipped: the hemicube's centre lies in the target's plane (seen edge-on, covers no pixel).
    pub edge_on: u64,
    /// Drawn but seen from behind: they hide what lies beyond them but receive nothing.
    pub back_facing: u64,
    /// (target, face) pairs skipped because the target lies outside one plane of the face's
    /// frustum.
    pub face_culled: u64,
    /// Triangles cut by a face's near plane.
    pub near_clipped: u64,
    /// Pixel centres covered (before the depth test).
    pub fragments: u64,
    pub depth_rejected: u64,
}

/// A hemicube of one resolution with its item and depth buffers, kept between rows so the
/// matrix of a thousand patches allocates once.
#[derive(Debug, Clone)]
pub struct Hemicube {
    pub delta: DeltaFormFactors,
    /// Per face: the nearest target's index, `u32::MAX` where no patch is seen.
    item: [Vec<u32>; 5],
    /// Per face: `1/d` of the nearest target (d the depth along the face's axis; 0 = empty).
    depth: [Vec<f64>; 5],
    back: Vec<bool>,
    pub stats: HemicubeStats,
}

/// One face as the widget draws it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FaceView {
    pub name: &'static str,
    pub width: u32,
    pub height: u32,
    /// The item buffer: the patch seen by each pixel, −1 for none.
    pub item: Vec<i64>,
    /// The delta form factor of each pixel.
    pub delta: Vec<f64>,
}

/// The five faces of a rendered hemicube with the row of form factors they give.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HemicubeView {
    pub resolution: u32,
    pub faces: Vec<FaceView>,
    /// `F_ij` for every target `j`.
    pub form_factors: Vec<f64>,
    /// Targets seen from behind (they occlude but receive no energy).
    pub back_facing: Vec<usize>,
    pub stats: HemicubeStats,
}

impl Hemicube {
    /// A hemicube of `resolution` (even, 2 ..= 2048) with exact delta form factors.
    pub fn new(resolution: u32) -> Result<Hemicube, Error> {
        HemicubeOptions {
            resolution,
            hemicubes: 1,
        }
        .validate()?;
        Ok(Hemicube::with_deltas(DeltaFormFactors::exact(resolution)))
    }

    /// A hemicube with the given delta form factors (e.g. [`DeltaFormFactors::centre`]).
    pub fn with_deltas(delta: DeltaFormFactors) -> Hemicube {
        let res = delta.resolution as usize;
        let sizes = [
            res * res,
            res * res / 2,
            res * res / 2,
            res * res / 2,
            res * res / 2,
        ];
        Hemicube {
            delta,
            item: sizes.map(|n| vec![u32::MAX; n]),
            depth: sizes.map(|n| vec![0.0; n]),
            back: Vec::new(),
            stats: HemicubeStats::default(),
        }
    }

    fn face_size(&self, face: usize) -> (u32, u32) {
        let r = self.delta.resolution;
        if face == 0 {
            (r, r)
        } else {
            (r, r / 2)
        }
    }

    /// Draws every target except `skip` into the item buffers of a hemicube at `centre` with
    /// unit normal `normal` and unit tangent `tangent` (⊥ normal). A zero or non-unit frame is
    /// re-orthonormalised; a degenerate one (tangent ∥ normal) falls back to any tangent.
    pub fn render(
        &mut self,
        centre: DVec3,
        normal: DVec3,
        tangent: DVec3,
        targets: &[Patch],
        skip: Option<usize>,
    ) {
        for f in 0..5 {
            self.item[f].fill(u32::MAX);
            self.depth[f].fill(0.0);
        }
        self.back.clear();
        self.back.resize(targets.len(), false);
        self.stats.hemicubes += 1;
        let n = normal.normalize_or_zero();
        let t1 = {
            let t = (tangent - tangent.dot(n) * n).normalize_or_zero();
            if t == DVec3::ZERO {
                n.any_orthonormal_vector()
            } else {
                t
            }
        };
        let t2 = n.cross(t1);
        let to_local = |p: DVec3| {
            let d = p - centre;
            DVec3::new(d.dot(t1), d.dot(t2), d.dot(n))
        };
        let res = self.delta.resolution;
        let scale = targets
            .iter()
            .map(|t| (t.origin - centre).length())
            .fold(0.0f64, f64::max)
            .max(1e-300);
        let near = (1e-7 * scale) as f32;
        for (j, target) in targets.iter().enumerate() {
            if Some(j) == skip {
                continue;
            }
            let verts = target.vertices();
            let mut buf = [DVec3::ZERO; 4];
            for (l, &p) in buf.iter_mut().zip(verts.as_slice()) {
                *l = to_local(p);
            }
            let local = &buf[..verts.len];
            if local.iter().all(|p| p.z <= 0.0) {
                self.stats.below_horizon += 1;
                continue;
            }
            let m = {
                let c = target.cross();
                DVec3::new(c.dot(t1), c.dot(t2), c.dot(n)).normalize_or_zero()
            };
            // The target's plane m·p = h' in the local frame (p relative to the centre).
            let hp = m.dot(local[0]);
            if hp.abs() <= 1e-12 * local[0].length() {
                self.stats.edge_on += 1;
                continue;
            }
            // hp > 0: the centre is behind the target's plane (m points away from it).
            let back = hp > 0.0;
            if back {
                self.back[j] = true;
                self.stats.back_facing += 1;
            }
            self.stats.targets_drawn += 1;
            let tris: &[[usize; 3]] = if local.len() == 4 {
                &[[0, 1, 2], [0, 2, 3]]
            } else {
                &[[0, 1, 2]]
            };
            for face in 0..5 {
                let (axis, ex, ey) = face_frame(face);
                // Exact frustum culls: all vertices beyond one plane of the face.
                let beyond = |f: &dyn Fn(DVec3) -> f64| local.iter().all(|&p| f(p) <= 0.0);
                if beyond(&|p| p.dot(axis))
                    || beyond(&|p| p.dot(axis) - p.dot(ex))
                    || beyond(&|p| p.dot(axis) + p.dot(ex))
                    || beyond(&|p| p.dot(axis) - p.dot(ey))
                    || beyond(&|p| {
                        if face == 0 {
                            p.dot(axis) + p.dot(ey)
                        } else {
                            p.dot(ey)
                        }
                    })
                {
                    self.stats.face_culled += 1;
                    continue;
                }
                let (w, h) = self.face_size(face);
                let plane = (m.dot(axis) / hp, m.dot(ex) / hp, m.dot(ey) / hp);
                for tri in tris {
                    let cv = tri.map(|k| {
                        let p = local[k];
                        ClipVertex::<0> {
                            view: Vec3::new(
                                p.dot(ex) as f32,
                                p.dot(ey) as f32,
                                -(p.dot(axis) as f32),
                            ),
                            attr: [],
                        }
                    });
                    let (count, poly) = clip_near(&cv, near);
                    if count == 0 {
                        continue;
                    }
                    if cv.iter().any(|v| v.view.z > -near) {
                        self.stats.near_clipped += 1;
                    }
                    let screen: Vec<DVec2> = poly[..count]
                        .iter()
                        .map(|v| {
                            let d = -(v.view.z as f64);
                            let (sx, sy) = (v.view.x as f64 / d, v.view.y as f64 / d);
                            DVec2::new((sx + 1.0) * 0.5 * res as f64, (1.0 - sy) * 0.5 * res as f64)
                        })
                        .collect();
                    for k in 1..count - 1 {
                        let pts = [screen[0], screen[k], screen[k + 1]];
                        let (item, depth, stats) =
                            (&mut self.item[face], &mut self.depth[face], &mut self.stats);
                        for_each_span(&pts, w, h, |s| {
                            let sy = 1.0 - 2.0 * s.ys / res as f64;
                            for x in s.x_begin..s.x_end {
                                stats.fragments += 1;
                                let sx = 2.0 * (x as f64 + 0.5) / res as f64 - 1.0;
                                // 1/d is affine in the face coordinates for a plane: exact,
                                // no interpolation needed.
                                let inv_d = plane.0 + sx * plane.1 + sy * plane.2;
                                let idx = (s.row * w + x) as usize;
                                if inv_d > depth[idx] {
                                    depth[idx] = inv_d;
                                    item[idx] = j as u32;
                                } else {
                                    stats.depth_rejected += 1;
                                }
                            }
                        });
                    }
                }
            }
        }
    }

    /// Adds `weight · F_ij` of the last render into `row` (length = number of targets): the sum of
    /// the delta form factors of the pixels whose item is `j`, leaving out targets seen from
    /// behind.
    pub fn accumulate(&self, row: &mut [f64], weight: f64) {
        for face in 0..5 {
            for (idx, &j) in self.item[face].iter().enumerate() {
                if j != u32::MAX && !self.back[j as usize] {
                    row[j as usize] += weight * self.delta.at(face, idx);
                }
            }
        }
    }

    /// The last render as the widget shows it, with its row of form factors.
    pub fn view(&self, targets: usize) -> HemicubeView {
        let mut form_factors = vec![0.0; targets];
        self.accumulate(&mut form_factors, 1.0);
        let faces = (0..5)
            .map(|face| {
                let (width, height) = self.face_size(face);
                FaceView {
                    name: FACE_NAMES[face],
                    width,
                    height,
                    item: self.item[face]
                        .iter()
                        .map(|&j| if j == u32::MAX { -1 } else { j as i64 })
                        .collect(),
                    delta: (0..(width * height) as usize)
                        .map(|i| self.delta.at(face, i))
                        .collect(),
                }
            })
            .collect();
        HemicubeView {
            resolution: self.delta.resolution,
            faces,
            form_factors,
            back_facing: self
                .back
                .iter()
                .enumerate()
                .filter(|b| *b.1)
                .map(|b| b.0)
                .collect(),
            stats: self.stats,
        }
    }
}

/// The face (in [`FACE_NAMES`] order) and the pixel (row-major index into that face's item
/// buffer) that a direction `d` in the patch's frame (tangent, tangent, normal) falls into on a
/// hemicube of `resolution`; `None` at or below the horizon or for a non-finite direction. The
/// face is the one whose axis has the largest component of `d` (the top face on ties), the pixel
/// is where the face's projection puts `d`, as [`Hemicube::render`] rasterizes.
pub fn pixel_of(resolution: u32, d: DVec3) -> Option<(usize, usize)> {
    if d.z.is_nan() || d.z <= 0.0 || !d.is_finite() {
        return None;
    }
    let face = if d.z >= d.x.abs() && d.z >= d.y.abs() {
        0
    } else if d.x.abs() >= d.y.abs() {
        if d.x > 0.0 {
            1
        } else {
            2
        }
    } else if d.y > 0.0 {
        3
    } else {
        4
    };
    let (axis, ex, ey) = face_frame(face);
    let a = d.dot(axis);
    let (sx, sy) = (d.dot(ex) / a, d.dot(ey) / a);
    let res = resolution.max(2) as f64;
    let w = resolution.max(2) as i64;
    let h = if face == 0 { w } else { w / 2 };
    let col = (((sx + 1.0) * 0.5 * res).floor() as i64).clamp(0, w - 1);
    let row = (((1.0 - sy) * 0.5 * res).floor() as i64).clamp(0, h - 1);
    Some((face, (row * w + col) as usize))
}

/// The hemicube row `F_ij` from `source` to every target (`skip` = the source's own index in
/// `targets`, if it is there): `K × K` hemicubes at the centroids of the source's `K × K`
/// subdivision, weighted by their areas. The cube's frame follows the source's `u` edge.
pub fn row(
    source: &Patch,
    targets: &[Patch],
    skip: Option<usize>,
    hemicubes: u32,
    cube: &mut Hemicube,
) -> Vec<f64> {
    let mut row = vec![0.0; targets.len()];
    let parts = source.subdivide(hemicubes.max(1));
    let area = source.area();
    for part in &parts {
        cube.render(part.centroid(), source.normal(), source.u, targets, skip);
        cube.accumulate(&mut row, part.area() / area);
    }
    row
}

/// `F` from patch `from` to patch `to` alone by the hemicube (the CLI's `--method hemicube`).
pub fn patch_to_patch(
    from: &Patch,
    to: &Patch,
    opts: &HemicubeOptions,
) -> Result<(f64, HemicubeStats), Error> {
    from.validate("from")?;
    to.validate("to")?;
    opts.validate()?;
    let mut cube = Hemicube::new(opts.resolution)?;
    let r = row(
        from,
        std::slice::from_ref(to),
        None,
        opts.hemicubes,
        &mut cube,
    );
    Ok((r[0], cube.stats))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_direction_finds_the_pixel_that_renders_it() {
        // A small target around the direction of one pixel centre of each face is drawn into
        // exactly that pixel, and pixel_of names it.
        let res = 16u32;
        let mut cube = Hemicube::new(res).unwrap();
        for (face, row, col) in [(0, 3, 11), (1, 2, 5), (2, 6, 0), (3, 0, 15), (4, 7, 8)] {
            let (axis, ex, ey) = face_frame(face);
            let sx = 2.0 * (col as f64 + 0.5) / res as f64 - 1.0;
            let sy = 1.0 - 2.0 * (row as f64 + 0.5) / res as f64;
            let d = axis + sx * ex + sy * ey;
            let size = 0.3 * 2.0 / res as f64 * 10.0;
            let (a, b) = d.normalize().any_orthonormal_pair();
            let c = 10.0 * d;
            let t = Patch::parallelogram(c - 0.5 * size * (a + b), a * size, b * size);
            cube.render(DVec3::ZERO, DVec3::Z, DVec3::X, &[t], None);
            let seen: Vec<(usize, usize)> = cube
                .view(1)
                .faces
                .iter()
                .enumerate()
                .flat_map(|(f, v)| {
                    let hits: Vec<usize> = (0..v.item.len()).filter(|&i| v.item[i] == 0).collect();
                    hits.into_iter().map(move |i| (f, i))
                })
                .collect();
            let want = (face, (row * res + col) as usize);
            assert_eq!(seen, vec![want], "face {face}");
            assert_eq!(pixel_of(res, d), Some(want), "face {face}");
        }
        assert_eq!(pixel_of(res, DVec3::new(1.0, 0.0, -0.1)), None);
    }

    #[test]
    fn delta_form_factors_sum_to_one() {
        for res in [2, 8, 32] {
            let exact = DeltaFormFactors::exact(res).total();
            assert!((exact - 1.0).abs() < 1e-12, "res {res}: {exact}");
        }
        // The centre rule's sum error falls like 1/res².
        let e16 = (DeltaFormFactors::centre(16).total() - 1.0).abs();
        let e64 = (DeltaFormFactors::centre(64).total() - 1.0).abs();
        assert!(e16 > 0.0 && e64 < e16 / 10.0, "{e16} {e64}");
    }
}
