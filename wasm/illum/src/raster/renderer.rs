//! The polygon renderer: near-plane clipping, perspective projection, the scanline traversal with
//! a z-buffer, and the shading methods of slides 22–35.

use super::camera::{Camera, Projection};
use super::clip::{clip_near, ClipVertex};
use super::phong4::Phong4;
use super::scanline::{for_each_span_in_rows, Span};
use crate::error::Error;
use crate::geometry::{face_normal, Mesh};
use crate::image::{check_size, RgbaImage, Rows};
use crate::scene::{plan, Scene, Skipped};
use crate::shading::{Coefficients, Lighting};
use glam::{DVec2, Vec2, Vec3};
use serde::{Deserialize, Serialize};

/// Largest accepted image side (the same limit as every built-in scene's).
pub use crate::image::MAX_SIDE;

/// How a polygon gets its intensities.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Shading {
    /// One intensity per polygon (slide 22): the model at the centroid with the face normal.
    Flat,
    /// Intensities at the vertices, interpolated along edges and scanlines (slides 24–27).
    Gouraud,
    /// Vertex normals interpolated along edges and scanlines, renormalised, and the model
    /// evaluated per pixel (slides 30–34).
    #[default]
    Phong,
    /// The reference: the model per pixel with the exact normal of the surface the mesh was
    /// tessellated from, at the interpolated surface parameter (see
    /// [`crate::geometry::Surface::normal`]).
    Exact,
}

impl Shading {
    /// Every method, the reference last.
    pub const ALL: [Shading; 4] = [
        Shading::Flat,
        Shading::Gouraud,
        Shading::Phong,
        Shading::Exact,
    ];

    /// The method's name as the CLI and the JSON parameters spell it.
    pub fn name(self) -> &'static str {
        match self {
            Shading::Flat => "flat",
            Shading::Gouraud => "gouraud",
            Shading::Phong => "phong",
            Shading::Exact => "exact",
        }
    }

    /// Parses `flat`, `gouraud`, `phong` or `exact`.
    pub fn from_name(name: &str) -> Result<Shading, Error> {
        Shading::ALL
            .into_iter()
            .find(|s| s.name() == name)
            .ok_or_else(|| {
                Error::param(
                    "shading",
                    format!("unknown method '{name}' (known: flat, gouraud, phong, exact)"),
                )
            })
    }
}

/// Switches of one draw call.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Options {
    /// Skip triangles whose front faces away from the camera. When off they are drawn with their
    /// normals as they are, so a light in front of the camera leaves them at the ambient level.
    pub cull_back_faces: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            cull_back_faces: true,
        }
    }
}

/// The work one draw did, by kind. Every field is a count that adds up over the bands of a
/// frame: per-triangle and per-vertex work is counted by the band that holds the first row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[ts(rename = "RasterStats")]
pub struct Stats {
    pub triangles: u64,
    /// Zero-area triangles (in view space), skipped.
    pub degenerate: u64,
    pub back_facing_culled: u64,
    /// Triangles entirely behind the near plane, skipped.
    pub behind_near: u64,
    /// Triangles cut by the near plane.
    pub near_clipped: u64,
    /// Pixel centres covered (before the depth test).
    pub fragments: u64,
    pub depth_rejected: u64,
    /// Evaluations of the illumination model per polygon (flat), vertex (Gouraud) and pixel
    /// (Phong, exact).
    pub polygon_shadings: u64,
    pub vertex_shadings: u64,
    pub pixel_shadings: u64,
}

/// A frame buffer of RGB intensities with its z-buffer for one band of rows of a `width ×
/// height` screen, kept between frames so that an interactive widget does not reallocate. The
/// depth buffer stores `1/(−z_view)` (0 = empty, larger = nearer).
#[derive(Debug, Clone, PartialEq)]
pub struct Renderer {
    width: u32,
    height: u32,
    rows: Rows,
    pub(super) intensity: Vec<Vec3>,
    pub(super) depth: Vec<f32>,
    /// A column of the band whose frontmost surface point and normal an exact-normal draw
    /// records (see [`probe_surface`]).
    probe: Option<u32>,
    probed: Option<(Vec3, Vec3)>,
}

pub(super) fn check_mesh(mesh: &Mesh) -> Result<(), Error> {
    let n = mesh.positions.len();
    if mesh.normals.len() != n || mesh.uvs.len() != n {
        return Err(Error::Invalid(format!(
            "mesh: {n} positions but {} normals and {} uvs",
            mesh.normals.len(),
            mesh.uvs.len()
        )));
    }
    if mesh.parts.len() != mesh.triangles.len() {
        return Err(Error::Invalid(format!(
            "mesh: {} triangles but {} parts",
            mesh.triangles.len(),
            mesh.parts.len()
        )));
    }
    check_triangles("mesh", &mesh.positions, &mesh.triangles)
}

/// Every triangle's indices name a vertex and every position is finite; errors start with `what`.
pub(super) fn check_triangles(
    what: &str,
    positions: &[Vec3],
    triangles: &[[u32; 3]],
) -> Result<(), Error> {
    let n = positions.len();
    if let Some(t) = triangles
        .iter()
        .find(|t| t.iter().any(|&i| i as usize >= n))
    {
        return Err(Error::Invalid(format!(
            "{what}: triangle {t:?} refers to a vertex beyond {n}"
        )));
    }
    if !positions.iter().all(|p| p.is_finite()) {
        return Err(Error::Invalid(format!("{what}: non-finite position")));
    }
    Ok(())
}

/// Whether a screen triangle with these vertex rows lies wholly above or below the band `rows`
/// (then it has nothing to draw there). Comparisons, not `min`/`max`: those are calls in wasm.
fn beside_band(ys: [f64; 3], rows: Rows) -> bool {
    let (top, bottom) = (rows.begin as f64, rows.end as f64);
    ys.iter().all(|&y| y < top) || ys.iter().all(|&y| y > bottom)
}

/// Everything a per-triangle rasterization needs besides the buffers.
/// How a pixel's intensity comes from its column and interpolated attributes: any closure
/// `(x, attributes) → intensity`, or a shader that also does four pixels at a time.
pub(super) trait Shade<const N: usize> {
    /// Whether [`Shade::four`] should be given the pixels of a span four at a time.
    const FOUR: bool = false;
    fn one(&mut self, x: u32, a: &[f32; N]) -> Vec3;
    /// Four pixels at once; the same as four calls of [`Shade::one`].
    fn four(&mut self, x: [u32; 4], a: &[[f32; N]; 4]) -> [Vec3; 4] {
        [0, 1, 2, 3].map(|k| self.one(x[k], &a[k]))
    }
}

impl<const N: usize, F: FnMut(u32, &[f32; N]) -> Vec3> Shade<N> for F {
    #[inline]
    fn one(&mut self, x: u32, a: &[f32; N]) -> Vec3 {
        self(x, a)
    }
}

/// Phong shading's pixels (attributes: depth, position, normal) of one triangle, four at a time
/// where [`Phong4`] covers the model (`fast`), otherwise one at a time by the scalar model.
struct PhongPixels<'a> {
    fast: Option<&'a Phong4>,
    lighting: &'a Lighting<Vec3>,
    material: &'a Coefficients<Vec3>,
    eye: Vec3,
    face: Vec3,
    count: &'a mut u64,
}

impl Shade<7> for PhongPixels<'_> {
    const FOUR: bool = true;

    #[inline]
    fn one(&mut self, _: u32, a: &[f32; 7]) -> Vec3 {
        *self.count += 1;
        let n = Vec3::new(a[4], a[5], a[6]);
        // Opposite vertex normals can cancel; the model then uses the face.
        let n = if n.length_squared() > 1e-12 {
            n
        } else {
            self.face
        };
        self.lighting
            .shade(self.material, Vec3::new(a[1], a[2], a[3]), n, self.eye)
    }

    #[inline]
    fn four(&mut self, x: [u32; 4], a: &[[f32; 7]; 4]) -> [Vec3; 4] {
        let Some(fast) = self.fast else {
            return [0, 1, 2, 3].map(|k| self.one(x[k], &a[k]));
        };
        *self.count += 4;
        let p = a.map(|a| Vec3::new(a[1], a[2], a[3]));
        let n = a.map(|a| Vec3::new(a[4], a[5], a[6]));
        fast.shade(p, n, self.face)
    }
}

#[cfg(test)]
thread_local! {
    /// Test switch: Phong's pixels one at a time only (the reference for the four-pixel path).
    static SCALAR_ONLY: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

fn scalar_only() -> bool {
    #[cfg(test)]
    return SCALAR_ONLY.with(|c| c.get());
    #[cfg(not(test))]
    false
}

pub(super) struct Target<'a> {
    pub(super) proj: &'a Projection,
    pub(super) rows: Rows,
    pub(super) intensity: &'a mut [Vec3],
    pub(super) depth: &'a mut [f32],
    pub(super) stats: &'a mut Stats,
}

impl Target<'_> {
    /// Clips, projects and fills one triangle whose attribute slot 0 is reserved for the depth;
    /// `shade` turns the column and the interpolated attributes of a pixel into its intensity.
    pub(super) fn fill<const N: usize>(
        &mut self,
        tri: [ClipVertex<N>; 3],
        screen: [Option<(DVec2, f32)>; 3],
        shade: &mut impl Shade<N>,
    ) {
        let first = self.rows.is_first() as u64;
        // The common case: the triangle lies in front of the near plane, so its vertices'
        // projections (computed once per vertex) are its screen triangle — the same numbers the
        // clipping path below would compute. A triangle entirely above or below this band of
        // rows has nothing to draw here.
        if let [Some(a), Some(b), Some(c)] = screen {
            if beside_band([a.0.y, b.0.y, c.0.y], self.rows) {
                return;
            }
            let with_depth = |(p, depth): (DVec2, f32), v: &ClipVertex<N>| {
                let mut attr = v.attr;
                attr[0] = depth;
                (p, attr)
            };
            self.fill_screen(
                [
                    with_depth(a, &tri[0]),
                    with_depth(b, &tri[1]),
                    with_depth(c, &tri[2]),
                ],
                shade,
            );
            return;
        }
        let (n, poly) = clip_near(&tri, self.proj.near);
        if n == 0 {
            self.stats.behind_near += first;
            return;
        }
        if tri.iter().any(|v| v.view.z > -self.proj.near) {
            self.stats.near_clipped += first;
        }
        let mut screen = [(DVec2::ZERO, [0f32; N]); 4];
        for (s, v) in screen.iter_mut().zip(&poly[..n]) {
            let (x, y, depth) = self.proj.to_screen(v.view);
            let mut attr = v.attr;
            attr[0] = depth;
            *s = (DVec2::new(x, y), attr);
        }
        for k in 1..n - 1 {
            self.fill_screen([screen[0], screen[k], screen[k + 1]], shade);
        }
    }

    pub(super) fn fill_screen<const N: usize, S: Shade<N>>(
        &mut self,
        tri: [(DVec2, [f32; N]); 3],
        shade: &mut S,
    ) {
        let points = tri.map(|t| t.0);
        let attrs = tri.map(|t| t.1);
        let width = self.proj.width as usize;
        let band = self.rows;
        let (intensity, depth, stats) = (&mut *self.intensity, &mut *self.depth, &mut *self.stats);
        for_each_span_in_rows(&points, self.proj.width, band.range(), |s: &Span| {
            if s.x_begin == s.x_end {
                return;
            }
            // Along the edges by y (slide 26's weights), then along the scanline by x in the
            // incremental form of slide 27.
            let edge = |c: &super::scanline::Crossing| {
                let (wu, wl) = (c.w_upper as f32, c.w_lower as f32);
                let mut a = [0f32; N];
                for (k, x) in a.iter_mut().enumerate() {
                    *x = wu * attrs[c.upper][k] + wl * attrs[c.lower][k];
                }
                a
            };
            let (a4, a5) = (edge(&s.left), edge(&s.right));
            // A sliver narrower than the rounding of its crossings keeps the left values.
            let span = s.right.x - s.left.x;
            let inv = if span > 0.0 { (1.0 / span) as f32 } else { 0.0 };
            let offset = (s.x_begin as f64 + 0.5 - s.left.x) as f32;
            let mut d = [0f32; N];
            let mut a = a4;
            for k in 0..N {
                d[k] = (a5[k] - a4[k]) * inv;
                a[k] = a4[k] + d[k] * offset;
            }
            let row = (s.row - band.begin) as usize * width;
            // With a four-pixel shader, the pixels that pass the depth test wait in fours (the
            // span's pixels are distinct, so the order of their writes does not matter).
            let mut held = 0;
            let (mut hx, mut ha) = ([0u32; 4], [[0f32; N]; 4]);
            for x in s.x_begin as usize..s.x_end as usize {
                stats.fragments += 1;
                let idx = row + x;
                if a[0] > depth[idx] {
                    depth[idx] = a[0];
                    if S::FOUR {
                        (hx[held], ha[held]) = (x as u32, a);
                        held += 1;
                        if held == 4 {
                            let out = shade.four(hx, &ha);
                            for k in 0..4 {
                                intensity[row + hx[k] as usize] = out[k];
                            }
                            held = 0;
                        }
                    } else {
                        intensity[idx] = shade.one(x as u32, &a);
                    }
                } else {
                    stats.depth_rejected += 1;
                }
                for k in 0..N {
                    a[k] += d[k];
                }
            }
            for k in 0..held {
                intensity[row + hx[k] as usize] = shade.one(hx[k], &ha[k]);
            }
        });
    }
}

impl Renderer {
    /// A cleared buffer for the band `rows` of a `width × height` screen (each side
    /// 1 ..= 4096).
    pub fn new(width: u32, height: u32, rows: Rows) -> Result<Renderer, Error> {
        check_size(width, height)?;
        rows.check(height)?;
        let n = width as usize * rows.len() as usize;
        Ok(Renderer {
            width,
            height,
            rows,
            intensity: vec![Vec3::ZERO; n],
            depth: vec![0.0; n],
            probe: None,
            probed: None,
        })
    }

    /// The screen's width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// The screen's height in pixels (the buffer holds the band [`Renderer::rows`] of it).
    pub fn height(&self) -> u32 {
        self.height
    }

    pub fn rows(&self) -> Rows {
        self.rows
    }

    /// Clears intensities to 0 and the z-buffer to "nothing drawn".
    pub fn clear(&mut self) {
        self.intensity.fill(Vec3::ZERO);
        self.depth.fill(0.0);
    }

    /// The band's RGB intensities, row-major, top row first; 0 where nothing was drawn.
    pub fn intensities(&self) -> &[Vec3] {
        &self.intensity
    }

    /// Whether pixel `index` (row-major within the band) was drawn since the last clear.
    pub fn is_covered(&self, index: usize) -> bool {
        self.depth.get(index).is_some_and(|&d| d > 0.0)
    }

    /// The band's intensities as pixels (clamped to [0, 1]).
    pub fn to_image(&self) -> RgbaImage {
        rgb_image(self.width, self.rows.len(), &self.intensity)
    }

    /// The band's intensities as pixels shown with `tone`, and how many pixels have a channel
    /// above 1 (those that clamping clips).
    pub fn to_image_tone(&self, tone: crate::image::Tone) -> (RgbaImage, u64) {
        crate::image::from_rgb_tone(self.width, self.rows.len(), &self.intensity, tone)
    }

    /// Draws `mesh` with the material `material` into the buffers (call [`Renderer::clear`]
    /// first for a new frame).
    ///
    /// Degenerate input: zero-area triangles are skipped, triangles behind the camera are clipped
    /// at the near plane, vertices far off screen cost nothing beyond their triangle's on-screen
    /// rows; a zero vertex normal (or an interpolated normal that cancels to zero) is replaced by
    /// the face normal. An inconsistent mesh (lengths that disagree, an index out of range, a
    /// non-finite position) or an invalid camera is an [`Error`] and draws nothing.
    pub fn draw(
        &mut self,
        mesh: &Mesh,
        material: &Coefficients<Vec3>,
        camera: &Camera,
        lighting: &Lighting<Vec3>,
        shading: Shading,
        options: &Options,
    ) -> Result<Stats, Error> {
        check_mesh(mesh)?;
        camera.validate()?;
        let proj = camera.projection(self.width, self.height);
        let eye = camera.eye();
        let first = self.rows.is_first() as u64;
        let view: Vec<Vec3> = mesh.positions.iter().map(|&p| proj.to_view(p)).collect();
        let screen: Vec<Option<(DVec2, f32)>> = view
            .iter()
            .map(|&v| {
                (v.z <= -proj.near).then(|| {
                    let (x, y, depth) = proj.to_screen(v);
                    (DVec2::new(x, y), depth)
                })
            })
            .collect();
        let mut stats = Stats {
            triangles: mesh.triangles.len() as u64 * first,
            ..Stats::default()
        };
        let shade = |p: Vec3, n: Vec3| lighting.shade(material, p, n, eye);
        // Gouraud applies the model once per vertex (slide 24), before any triangle is drawn.
        let vertex_intensity: Vec<Vec3> = if shading == Shading::Gouraud {
            stats.vertex_shadings = mesh.positions.len() as u64 * first;
            mesh.positions
                .iter()
                .zip(&mesh.normals)
                .map(|(&p, &n)| shade(p, n))
                .collect()
        } else {
            Vec::new()
        };
        let mut target = Target {
            proj: &proj,
            rows: self.rows,
            intensity: &mut self.intensity,
            depth: &mut self.depth,
            stats: &mut stats,
        };
        let mut pixel_shadings = 0u64;
        // Phong's pixels four at a time where that form covers the model.
        let phong4 = (shading == Shading::Phong && !scalar_only())
            .then(|| Phong4::new(lighting, material, eye))
            .flatten();
        let mut probe = self.probe.map(|x| (x, None));
        for (t, tri) in mesh.triangles.iter().enumerate() {
            let idx = tri.map(|i| i as usize);
            // A band below the first one counts no per-triangle work (the first band does), so a
            // triangle wholly above or below it can be passed over before any of that work: the
            // test `fill` would make after it, made first.
            if first == 0 {
                if let [Some(a), Some(b), Some(c)] = idx.map(|i| screen[i]) {
                    if beside_band([a.0.y, b.0.y, c.0.y], self.rows) {
                        continue;
                    }
                }
            }
            let [va, vb, vc] = idx.map(|i| view[i]);
            let n_view = (vb - va).cross(vc - va);
            if n_view == Vec3::ZERO || !n_view.is_finite() {
                target.stats.degenerate += first;
                continue;
            }
            // The camera sits at the view-space origin: the front faces it when the normal
            // points back towards it.
            if options.cull_back_faces && n_view.dot(va) >= 0.0 {
                target.stats.back_facing_culled += first;
                continue;
            }
            let [pa, pb, pc] = idx.map(|i| mesh.positions[i]);
            let n_face = face_normal(pa, pb, pc);
            let smooth = |i: usize| {
                let n = mesh.normals[i];
                if n == Vec3::ZERO {
                    n_face
                } else {
                    n
                }
            };
            match shading {
                Shading::Flat => {
                    target.stats.polygon_shadings += first;
                    let centroid = (pa + pb + pc) / 3.0;
                    let i_flat = shade(centroid, n_face);
                    let v = idx.map(|i| ClipVertex {
                        view: view[i],
                        attr: [0.0],
                    });
                    target.fill(v, idx.map(|i| screen[i]), &mut |_, _: &[f32; 1]| i_flat);
                }
                Shading::Gouraud => {
                    let v = idx.map(|i| {
                        let c = vertex_intensity[i];
                        ClipVertex {
                            view: view[i],
                            attr: [0.0, c.x, c.y, c.z],
                        }
                    });
                    target.fill(v, idx.map(|i| screen[i]), &mut |_, a: &[f32; 4]| {
                        Vec3::new(a[1], a[2], a[3])
                    });
                }
                Shading::Phong => {
                    let v = idx.map(|i| {
                        let (p, n) = (mesh.positions[i], smooth(i));
                        ClipVertex {
                            view: view[i],
                            attr: [0.0, p.x, p.y, p.z, n.x, n.y, n.z],
                        }
                    });
                    let mut pixels = PhongPixels {
                        fast: phong4.as_ref(),
                        lighting,
                        material,
                        eye,
                        face: n_face,
                        count: &mut pixel_shadings,
                    };
                    target.fill(v, idx.map(|i| screen[i]), &mut pixels);
                }
                Shading::Exact => {
                    let part = mesh.parts[t];
                    let v = idx.map(|i| {
                        let (p, uv) = (mesh.positions[i], mesh.uvs[i]);
                        ClipVertex {
                            view: view[i],
                            attr: [0.0, p.x, p.y, p.z, uv.x, uv.y],
                        }
                    });
                    target.fill(v, idx.map(|i| screen[i]), &mut |x, a: &[f32; 6]| {
                        pixel_shadings += 1;
                        let n = mesh
                            .surface
                            .normal(part, Vec2::new(a[4], a[5]))
                            .unwrap_or(n_face);
                        let p = Vec3::new(a[1], a[2], a[3]);
                        // The last write that passes the depth test is the frontmost surface.
                        if probe.is_some_and(|(px, _)| px == x) {
                            probe = Some((x, Some((p, n))));
                        }
                        shade(p, n)
                    });
                }
            }
        }
        stats.pixel_shadings = pixel_shadings;
        if let Some((_, hit)) = probe {
            self.probed = hit.or(self.probed);
        }
        Ok(stats)
    }
}

/// The frontmost surface point of `mesh` seen at the centre of pixel `(x, y)` of a `width ×
/// height` screen, with the exact surface normal there, or `None` where the pixel shows no
/// surface (back faces culled as `options` says). This is how a widget turns a pointer position
/// into a point of the surface, e.g. to put a highlight under the pointer.
pub fn probe_surface(
    mesh: &Mesh,
    camera: &Camera,
    options: &Options,
    width: u32,
    height: u32,
    x: u32,
    y: u32,
) -> Result<Option<(Vec3, Vec3)>, Error> {
    if x >= width || y >= height {
        return Ok(None);
    }
    let mut r = Renderer::new(
        width,
        height,
        Rows {
            begin: y,
            end: y + 1,
        },
    )?;
    r.probe = Some(x);
    let dark = Lighting::new(
        crate::shading::Rgb::grey(0.0),
        &[],
        Default::default(),
        Default::default(),
    );
    let material = crate::shading::Material::default().coefficients();
    r.draw(mesh, &material, camera, &dark, Shading::Exact, options)?;
    Ok(r.probed)
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, o: Stats) {
        self.triangles += o.triangles;
        self.degenerate += o.degenerate;
        self.back_facing_culled += o.back_facing_culled;
        self.behind_near += o.behind_near;
        self.near_clipped += o.near_clipped;
        self.fragments += o.fragments;
        self.depth_rejected += o.depth_rejected;
        self.polygon_shadings += o.polygon_shadings;
        self.vertex_shadings += o.vertex_shadings;
        self.pixel_shadings += o.pixel_shadings;
    }
}

/// Row-major RGB intensities as pixels (each channel clamped to [0, 1]); missing values stay
/// black.
pub fn rgb_image(width: u32, height: u32, values: &[Vec3]) -> RgbaImage {
    crate::image::from_rgb(width, height, values)
}

/// One rendered frame (or one band of rows of it): RGB intensities, coverage, the work done and
/// the passes the scene's plan left out.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    /// The rows of the screen this frame holds (all of them unless a band was asked for).
    pub rows: Rows,
    /// Row-major RGB intensities of the rows, 0 where nothing was drawn.
    pub intensities: Vec<Vec3>,
    /// Row-major: whether a triangle covered the pixel.
    pub covered: Vec<bool>,
    pub stats: Stats,
    pub skipped: Vec<Skipped>,
}

impl Frame {
    /// The intensities as pixels (clamped to [0, 1]).
    pub fn to_image(&self) -> RgbaImage {
        rgb_image(self.width, self.rows.len(), &self.intensities)
    }

    /// The largest channel over the covered pixels: the brightest point of the highlight as
    /// the method renders it. Gouraud shading can never exceed its brightest vertex, which is
    /// how a highlight between vertices gets lost (slide 28). 0 when no pixel is covered; a
    /// non-finite intensity is skipped.
    pub fn peak(&self) -> f32 {
        self.intensities
            .iter()
            .zip(&self.covered)
            .filter(|(i, &c)| c && i.is_finite())
            .fold(0.0f32, |m, (&i, _)| m.max(i.max_element()))
    }
}

/// Draws the objects of `scene`, object `k` from its tessellation `meshes[k]` (kept by the caller
/// between frames; see [`crate::scene::Object::tessellate`]), into `renderer` (cleared first),
/// obeying the scene's plan; returns the work and what the plan skipped. An interactive caller
/// keeps the renderer, so its buffers are not reallocated every frame.
pub fn draw_scene(
    renderer: &mut Renderer,
    scene: &Scene,
    meshes: &[&Mesh],
    shading: Shading,
    options: &Options,
) -> Result<(Stats, Vec<Skipped>), Error> {
    if meshes.len() != scene.objects.len() {
        return Err(Error::Invalid(format!(
            "{} meshes for {} objects",
            meshes.len(),
            scene.objects.len()
        )));
    }
    let (lighting, skipped) = scene_lighting(scene);
    renderer.clear();
    let mut stats = Stats::default();
    for (k, mesh) in meshes.iter().enumerate() {
        let material = scene.material_of(k).coefficients::<Vec3>();
        stats += renderer.draw(mesh, &material, &scene.camera, &lighting, shading, options)?;
    }
    Ok((stats, skipped))
}

/// The lighting of `scene` as the polygon renderer uses it (the scene's plan in f32), and what
/// the plan skipped — shadows among it, which the polygon renderer never casts.
pub fn scene_lighting(scene: &Scene) -> (Lighting<Vec3>, Vec<Skipped>) {
    let mut plan = plan(scene);
    let lighting = plan.lighting::<Vec3>(scene);
    // The polygon renderer casts no shadow feelers at all: say so where the scene has shadows.
    plan.skipped.retain(|s| s.pass != "shadow feelers");
    if plan.shadows.iter().any(|&s| s) {
        plan.skipped.push(Skipped::new(
            "shadows",
            "the polygon renderer casts no shadow feelers (the ray tracer does)",
        ));
    }
    (lighting, plan.skipped)
}

/// [`draw_scene`] into a fresh renderer for the band `rows` of a `width × height` screen, as a
/// [`Frame`].
pub fn render_meshes(
    scene: &Scene,
    meshes: &[&Mesh],
    shading: Shading,
    options: &Options,
    width: u32,
    height: u32,
    rows: Rows,
) -> Result<Frame, Error> {
    let mut r = Renderer::new(width, height, rows)?;
    let (stats, skipped) = draw_scene(&mut r, scene, meshes, shading, options)?;
    Ok(Frame {
        width,
        height,
        rows,
        covered: (0..r.depth.len()).map(|k| r.is_covered(k)).collect(),
        intensities: r.intensity,
        stats,
        skipped,
    })
}

/// [`render_meshes`] with every object tessellated afresh (for one-off renders; interactive
/// callers keep the meshes).
pub fn render(
    scene: &Scene,
    shading: Shading,
    options: &Options,
    width: u32,
    height: u32,
) -> Result<Frame, Error> {
    let meshes = scene
        .objects
        .iter()
        .map(|o| o.tessellate())
        .collect::<Result<Vec<_>, _>>()?;
    let refs: Vec<&Mesh> = meshes.iter().collect();
    render_meshes(
        scene,
        &refs,
        shading,
        options,
        width,
        height,
        Rows::all(height),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::teapot;
    use crate::light::Light;
    use crate::shading::material::Specular;
    use crate::shading::model::Passes;
    use crate::shading::{Material, Rgb};

    #[test]
    fn four_pixel_phong_draws_the_scalar_frame_bit_for_bit() {
        let mesh = teapot(6).unwrap();
        let camera = Camera {
            position: [0.5, -9.5, 4.5],
            look_at: [0.2, 0.0, 1.35],
            up: [0.0, 0.0, 1.0],
            fov_deg: 40.0,
            near: 0.01,
        };
        let lights = [
            Light::Directional {
                direction: [0.6, -1.0, 1.2],
                intensity: Rgb::grey(1.0),
            },
            Light::Directional {
                direction: [-1.0, 0.3, 0.2],
                intensity: Rgb([0.3, 0.2, 0.5]),
            },
        ];
        for specular in [Specular::Phong, Specular::Blinn] {
            let material = Material {
                ka: Rgb::grey(0.1),
                kd: Rgb::grey(0.6),
                ks: Rgb::grey(0.4),
                ns: 40.0,
                ..Material::default()
            }
            .coefficients::<Vec3>();
            let lighting =
                Lighting::<Vec3>::new(Rgb::grey(1.0), &lights, specular, Passes::default());
            assert!(Phong4::new(&lighting, &material, camera.eye()).is_some());
            let frame = |scalar: bool| {
                SCALAR_ONLY.with(|c| c.set(scalar));
                let mut r = Renderer::new(320, 240, Rows { begin: 0, end: 240 }).unwrap();
                r.clear();
                let stats = r
                    .draw(
                        &mesh,
                        &material,
                        &camera,
                        &lighting,
                        Shading::Phong,
                        &Options::default(),
                    )
                    .unwrap();
                SCALAR_ONLY.with(|c| c.set(false));
                (
                    r.intensity
                        .iter()
                        .map(|v| v.to_array().map(f32::to_bits))
                        .collect::<Vec<_>>(),
                    stats,
                )
            };
            let (four, four_stats) = frame(false);
            let (one, one_stats) = frame(true);
            assert!(one_stats.pixel_shadings > 3000, "{one_stats:?}");
            assert_eq!(four_stats, one_stats);
            assert!(four == one, "{specular:?}: the frames differ");
        }
    }
}
