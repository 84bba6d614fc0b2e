//! The texturing path of the polygon renderer (slides 99–134), beside flat, Gouraud and Phong:
//! inverse scanning `(x, y) → (u, v) → (s, t)` per pixel, with the surface detail of
//! [`super::surface_detail`] evaluated at every fragment.
//!
//! Perspective-correct interpolation: `(s, t)` (any attribute `A`) is not linear in screen space,
//! but `A/w` and `1/w` are (slide "Texture Mapping: Inverse Transformation" needs `M_VP⁻¹`, and
//! this is it per pixel). The renderer's depth attribute is `q = 1/w` already; the other
//! attributes are multiplied by it at the (clipped) vertices, interpolated along edges and
//! scanlines like any attribute, and divided by the pixel's `q`. The triangle's screen gradients
//! of `A·q` and `q` give the exact screen derivatives of `A`,
//! `∂A/∂x = (∂(Aq)/∂x − A·∂q/∂x)/q`, from which the pixel's footprint in the texture follows
//! ([`crate::texture::Footprint::from_st`]). [`Interpolation::Affine`] interpolates `A` itself,
//! the naive form whose checkerboards bend along a triangle's diagonal.

use super::camera::Camera;
use super::clip::{clip_near, ClipVertex};
use super::renderer::{check_mesh, Options, Renderer, Stats, Target};
use super::surface_detail::{Detail, DetailWork, EnvironmentLayer, Fragment, FragmentNormals};
use crate::error::Error;
use crate::geometry::{face_normal, uv_tangents, Mesh};
use crate::shading::{Coefficients, Lighting};
use crate::texture::filter::FilterStats;
use glam::{DVec2, Vec2, Vec3};
use serde::{Deserialize, Serialize};

/// How attributes are interpolated across a triangle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
#[ts(rename = "TextureInterpolation")]
pub enum Interpolation {
    /// `A/w` and `1/w` linear in screen space, divided per pixel: correct under perspective.
    #[default]
    Perspective,
    /// `A` linear in screen space: correct only where depth is constant.
    Affine,
}

/// The attributes of a textured vertex: `q = 1/w` (the depth), the world position, the vertex
/// normal and the surface parameters.
const N: usize = 9;

/// The screen gradients `(∂/∂x, ∂/∂y)` of the attributes over the screen triangle `t`.
fn gradients(t: &[(DVec2, [f32; N]); 3]) -> ([f32; N], [f32; N]) {
    let (p0, p1, p2) = (t[0].0, t[1].0, t[2].0);
    let det = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
    let (mut gx, mut gy) = ([0f32; N], [0f32; N]);
    if det == 0.0 || !det.is_finite() {
        return (gx, gy);
    }
    for k in 0..N {
        let (a1, a2) = (
            (t[1].1[k] - t[0].1[k]) as f64,
            (t[2].1[k] - t[0].1[k]) as f64,
        );
        gx[k] = ((a1 * (p2.y - p0.y) - a2 * (p1.y - p0.y)) / det) as f32;
        gy[k] = (((p1.x - p0.x) * a2 - (p2.x - p0.x) * a1) / det) as f32;
    }
    (gx, gy)
}

/// The attributes `a` (as interpolated) back as values: divided by `q` under perspective.
fn values(a: &[f32; N], interpolation: Interpolation) -> (Vec3, Vec3, Vec2) {
    let k = match interpolation {
        Interpolation::Perspective if a[0] > 0.0 => 1.0 / a[0],
        _ => 1.0,
    };
    (
        Vec3::new(a[1], a[2], a[3]) * k,
        Vec3::new(a[4], a[5], a[6]) * k,
        Vec2::new(a[7], a[8]) * k,
    )
}

/// The screen derivative of the surface parameters along a gradient `g` at a pixel with
/// attributes `a`.
fn duv(a: &[f32; N], g: &[f32; N], uv: Vec2, interpolation: Interpolation) -> Vec2 {
    let guv = Vec2::new(g[7], g[8]);
    match interpolation {
        Interpolation::Perspective if a[0] > 0.0 => (guv - uv * g[0]) / a[0],
        _ => guv,
    }
}

fn shifted(a: &[f32; N], g: &[f32; N]) -> [f32; N] {
    std::array::from_fn(|k| a[k] + g[k])
}

impl Target<'_> {
    /// Clips one triangle at the near plane, projects it, takes its attributes to screen-linear
    /// form (times `q` under perspective), computes their gradients, and fills it; `shade` gets
    /// the column, the interpolated attributes and the gradients.
    fn fill_textured(
        &mut self,
        tri: [ClipVertex<N>; 3],
        interpolation: Interpolation,
        shade: &mut impl FnMut(u32, &[f32; N], &([f32; N], [f32; N])) -> Vec3,
    ) {
        let first = self.rows.is_first() as u64;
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
            let (x, y, q) = self.proj.to_screen(v.view);
            let mut attr = v.attr;
            if interpolation == Interpolation::Perspective {
                for a in &mut attr[1..] {
                    *a *= q;
                }
            }
            attr[0] = q;
            *s = (DVec2::new(x, y), attr);
        }
        let (lo, hi) = screen[..n]
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                (lo.min(s.0.y), hi.max(s.0.y))
            });
        if hi < self.rows.begin as f64 || lo > self.rows.end as f64 {
            return;
        }
        // The clipped polygon is planar: one set of gradients serves its whole fan.
        let g = gradients(&[screen[0], screen[1], screen[2]]);
        for k in 1..n - 1 {
            self.fill_screen(
                [screen[0], screen[k], screen[k + 1]],
                &mut |x: u32, a: &[f32; N]| shade(x, a, &g),
            );
        }
    }
}

/// A probe of the textured draw: the frontmost fragment at one pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probed {
    pub fragment: Fragment,
    pub normals: Option<FragmentNormals>,
    pub colour: Vec3,
}

/// The column whose frontmost fragment a draw records (see [`Renderer::draw_textured`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Probe {
    pub x: u32,
    pub hit: Option<Probed>,
}

impl Renderer {
    /// Draws `mesh` with the surface detail `detail` into the buffers (call [`Renderer::clear`]
    /// first for a new frame): the model per pixel with the detail's albedo, normal and
    /// reflection (see [`super::surface_detail`]); the work is added to `work`. `probe`, when given,
    /// records the frontmost fragment in its column: draw into a band of the probe's one row
    /// (as [`super::probe_surface`] does).
    ///
    /// Degenerate input as [`Renderer::draw`]: zero-area triangles skipped, triangles behind the
    /// camera clipped, a zero interpolated normal replaced by the face normal; a triangle whose
    /// surface parameters are degenerate has no tangent frame (counted) and is shaded without
    /// its bumps; an inconsistent mesh or an invalid camera is an [`Error`].
    #[allow(clippy::too_many_arguments)]
    pub fn draw_textured(
        &mut self,
        mesh: &Mesh,
        material: &Coefficients<Vec3>,
        detail: &Detail,
        camera: &Camera,
        lighting: &Lighting<Vec3>,
        options: &Options,
        interpolation: Interpolation,
        work: &mut DetailWork,
        mut probe: Option<&mut Probe>,
    ) -> Result<Stats, Error> {
        check_mesh(mesh)?;
        camera.validate()?;
        let rows = self.rows();
        let proj = camera.projection(self.width(), self.height());
        let eye = camera.eye();
        let first = rows.is_first() as u64;
        let view: Vec<Vec3> = mesh.positions.iter().map(|&p| proj.to_view(p)).collect();
        let mut stats = Stats {
            triangles: mesh.triangles.len() as u64 * first,
            ..Stats::default()
        };
        let mut filter = FilterStats::default();
        let mut target = Target {
            proj: &proj,
            rows,
            intensity: &mut self.intensity,
            depth: &mut self.depth,
            stats: &mut stats,
        };
        let tangents = detail.needs_tangents();
        // A probe records the neighbours too (the environment probe shows the reflected area).
        let neighbours = detail.needs_neighbours() || probe.is_some();
        let mut pixel_shadings = 0u64;
        for (t, tri) in mesh.triangles.iter().enumerate() {
            let idx = tri.map(|i| i as usize);
            let [va, vb, vc] = idx.map(|i| view[i]);
            let n_view = (vb - va).cross(vc - va);
            if n_view == Vec3::ZERO || !n_view.is_finite() {
                target.stats.degenerate += first;
                continue;
            }
            if options.cull_back_faces && n_view.dot(va) >= 0.0 {
                target.stats.back_facing_culled += first;
                continue;
            }
            let [pa, pb, pc] = idx.map(|i| mesh.positions[i]);
            let n_face = face_normal(pa, pb, pc);
            let part = mesh.parts[t];
            let tri_tangents = if tangents {
                uv_tangents([pa, pb, pc], idx.map(|i| mesh.uvs[i]))
            } else {
                None
            };
            let v = idx.map(|i| {
                let (p, n, uv) = (mesh.positions[i], mesh.normals[i], mesh.uvs[i]);
                ClipVertex {
                    view: view[i],
                    attr: [0.0, p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y],
                }
            });
            target.fill_textured(v, interpolation, &mut |x, a, (gx, gy)| {
                pixel_shadings += 1;
                let (p, n, uv) = values(a, interpolation);
                let frame = if !tangents {
                    None
                } else if let Some(f) = mesh.surface.tangents(part, uv) {
                    work.tangents_analytic += 1;
                    Some(f)
                } else if tri_tangents.is_some() {
                    work.tangents_from_uv += 1;
                    tri_tangents
                } else {
                    None
                };
                let f = Fragment {
                    p,
                    n: if n.length_squared() > 1e-12 {
                        n
                    } else {
                        n_face
                    },
                    uv,
                    duv_dx: duv(a, gx, uv, interpolation),
                    duv_dy: duv(a, gy, uv, interpolation),
                    n_face,
                    tangents: frame,
                    triangle: t,
                    neighbours: neighbours.then(|| {
                        [gx, gy].map(|g| {
                            let (p, n, _) = values(&shifted(a, g), interpolation);
                            (p, n)
                        })
                    }),
                };
                let (c, normals) = detail.shade(&f, material, lighting, eye, work, &mut filter);
                if let Some(pr) = probe.as_deref_mut() {
                    // The last write that passes the depth test is the frontmost fragment.
                    if pr.x == x {
                        pr.hit = Some(Probed {
                            fragment: f,
                            normals,
                            colour: c,
                        });
                    }
                }
                c
            });
        }
        stats.pixel_shadings = pixel_shadings;
        work.add_filter(&filter);
        Ok(stats)
    }
}

impl Renderer {
    /// Fills every pixel of the band that no triangle covered with the environment seen along
    /// its view ray (the enclosing universe of "Environment Mapping Principle"), read at the
    /// layer's blur; returns how many pixels it filled.
    pub fn fill_background(&mut self, camera: &Camera, env: &EnvironmentLayer) -> u64 {
        let (w, h) = (self.width(), self.height());
        let proj = camera.projection(w, h);
        let to_world = proj.view.inverse();
        let aspect = w as f32 / h as f32;
        let rows = self.rows();
        let mut filled = 0;
        for y in rows.range() {
            let sy = 1.0 - 2.0 * (y as f32 + 0.5) / h as f32;
            for x in 0..w {
                let k = (y - rows.begin) as usize * w as usize + x as usize;
                if self.depth[k] > 0.0 {
                    continue;
                }
                let sx = 2.0 * (x as f32 + 0.5) / w as f32 - 1.0;
                // The inverse of Projection::to_screen for a point at depth 1.
                let d = Vec3::new(sx * aspect / proj.focal, sy / proj.focal, -1.0);
                let d = to_world.transform_vector3(d).normalize_or_zero();
                self.intensity[k] = env.lookup(d, env.blur);
                filled += 1;
            }
        }
        filled
    }
}
