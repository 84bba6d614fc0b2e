//! "Texture Mapping: Transformation" and "…: Inverse Transformation": the two ways through the
//! chain texture space `(s, t)` → surface `(u, v)` → pixel `(x, y)`.
//!
//! - **Texture scanning** (forward, `(s, t) → (x, y)`): every texel is carried through `M_T`
//!   and `M_VP` and splatted onto the pixel it lands in. Where the texture is magnified, texels
//!   land further apart than pixels and the pixels between them are never written — the holes
//!   [`ForwardStats::holes`] counts; where it is minified, many texels land on one pixel and all
//!   but one are wasted ([`ForwardStats::overdraw`]).
//! - **Inverse scanning** (`(x, y) → (s, t)`): every pixel's ray is intersected with the
//!   surface (`M_VP⁻¹`), its `(u, v)` taken back by `M_T⁻¹`, and the texture filtered over the
//!   pixel's footprint there (finite differences of the same chain at the neighbouring pixel
//!   centres). Every covered pixel gets a value: no holes, and anti-aliasing by the filter.
//!
//! Pixels follow the rasterizer's convention: pixel `(i, j)` covers `[i, i+1) × [j, j+1)`, y
//! down, and is sampled at its centre.

use super::cylinder::QuarterCylinder;
use super::filter::{FilterStats, Prepared};
use super::footprint::Footprint;
use super::mapping::TextureSurface;
use super::texels::Texture;
use super::trace::{NoTrace, Recorder};
use crate::error::{check_range, Error};
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// Largest accepted image side of a scan.
pub const MAX_SCAN_SIDE: u32 = 2048;

/// A pinhole camera (`M_VP`) in f64.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct View {
    pub eye: [f64; 3],
    pub look_at: [f64; 3],
    pub up: [f64; 3],
    /// Vertical field of view in degrees, in [1, 170].
    pub fov_deg: f64,
    pub width: u32,
    pub height: u32,
}

impl Default for View {
    fn default() -> Self {
        View {
            eye: [2.5, 2.0, 1.6],
            look_at: [0.5, 0.5, 0.5],
            up: [0.0, 0.0, 1.0],
            fov_deg: 40.0,
            width: 128,
            height: 128,
        }
    }
}

/// The camera's orthonormal frame and focal length in pixels.
#[derive(Debug, Clone, Copy)]
struct Frame {
    eye: DVec3,
    right: DVec3,
    up: DVec3,
    forward: DVec3,
    focal: f64,
    half: DVec2,
}

impl View {
    /// Checks the camera, naming the field: finite coordinates, an eye apart from `look_at`, an
    /// `up` not parallel to the view direction, `fov_deg` in [1, 170], sides in
    /// `1 ..= MAX_SCAN_SIDE`.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, v) in [
            ("view.eye", self.eye),
            ("view.look_at", self.look_at),
            ("view.up", self.up),
        ] {
            for (i, c) in v.iter().enumerate() {
                check_range(&format!("{name}[{i}]"), *c, -1e9, 1e9)?;
            }
        }
        check_range("view.fov_deg", self.fov_deg, 1.0, 170.0)?;
        for (name, v) in [("view.width", self.width), ("view.height", self.height)] {
            if v == 0 || v > MAX_SCAN_SIDE {
                return Err(Error::param(
                    name,
                    format!("must be an integer in [1, {MAX_SCAN_SIDE}], got {v}"),
                ));
            }
        }
        let forward = DVec3::from(self.look_at) - DVec3::from(self.eye);
        if forward.length_squared() == 0.0 {
            return Err(Error::param("view.look_at", "must differ from view.eye"));
        }
        let up = DVec3::from(self.up);
        if up.cross(forward).length() <= 1e-12 * up.length() * forward.length() {
            return Err(Error::param(
                "view.up",
                "must not be zero or parallel to the view direction",
            ));
        }
        Ok(())
    }

    fn frame(&self) -> Frame {
        let eye = DVec3::from(self.eye);
        let forward = (DVec3::from(self.look_at) - eye).normalize_or_zero();
        let right = forward.cross(DVec3::from(self.up)).normalize_or_zero();
        let up = right.cross(forward);
        let half = DVec2::new(self.width as f64, self.height as f64) * 0.5;
        // The field of view clamped as `validate` requires, so the focal length is finite
        // even for an unvalidated view.
        let fov = if self.fov_deg.is_finite() {
            self.fov_deg.clamp(1.0, 170.0)
        } else {
            40.0
        };
        let focal = half.y / (fov.to_radians() * 0.5).tan();
        Frame {
            eye,
            right,
            up,
            forward,
            focal,
            half,
        }
    }

    /// The pixel coordinates of `p` and its depth along the view direction; `None` for a point
    /// at or behind the eye's plane.
    pub fn project(&self, p: DVec3) -> Option<(DVec2, f64)> {
        let f = self.frame();
        let d = p - f.eye;
        let depth = d.dot(f.forward);
        if depth.is_nan() || depth <= 1e-12 * d.length() {
            return None;
        }
        let x = f.half.x + f.focal * d.dot(f.right) / depth;
        let y = f.half.y - f.focal * d.dot(f.up) / depth;
        Some((DVec2::new(x, y), depth))
    }

    /// The ray through pixel coordinates `px` (a pixel's centre is `(i + ½, j + ½)`): the eye
    /// and a unit direction.
    pub fn ray(&self, px: DVec2) -> (DVec3, DVec3) {
        let f = self.frame();
        let dir = f.forward * f.focal + f.right * (px.x - f.half.x) - f.up * (px.y - f.half.y);
        (f.eye, dir.normalize_or_zero())
    }
}

/// The surface the texture is mapped onto, with its parameters `(u, v)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum MappedSurface {
    /// The parallelogram `P(u, v) = origin + u·edge_u + v·edge_v`, `(u, v) ∈ [0, 1]²`.
    Plane {
        origin: [f64; 3],
        edge_u: [f64; 3],
        edge_v: [f64; 3],
    },
    /// The quarter cylinder of the slides, `u ∈ [0, π/2]`, `v ∈ [0, h]`.
    QuarterCylinder { radius: f64, height: f64 },
}

impl MappedSurface {
    /// Checks the surface: finite coordinates and edges spanning a parallelogram of non-zero
    /// area, or a valid cylinder.
    pub fn validate(&self) -> Result<(), Error> {
        match *self {
            MappedSurface::Plane {
                origin,
                edge_u,
                edge_v,
            } => {
                for (name, v) in [("origin", origin), ("edge_u", edge_u), ("edge_v", edge_v)] {
                    for (i, c) in v.iter().enumerate() {
                        check_range(&format!("surface.{name}[{i}]"), *c, -1e9, 1e9)?;
                    }
                }
                let (a, b) = (DVec3::from(edge_u), DVec3::from(edge_v));
                if a.cross(b).length() <= 1e-12 * a.length() * b.length() || a == DVec3::ZERO {
                    return Err(Error::param(
                        "surface.edge_v",
                        "must not be zero or parallel to edge_u",
                    ));
                }
                Ok(())
            }
            MappedSurface::QuarterCylinder { radius, height } => {
                QuarterCylinder::new(radius, height).map(|_| ())
            }
        }
    }

    /// The `M_T` that covers the surface once with the texture: the identity on the plane, the
    /// slides' `u = s·π/2, v = t·h` on the cylinder.
    pub fn natural_m_t(&self) -> TextureSurface {
        match *self {
            MappedSurface::Plane { .. } => TextureSurface::default(),
            MappedSurface::QuarterCylinder { radius, height } => {
                QuarterCylinder { radius, height }.m_t()
            }
        }
    }

    /// Whether `(u, v)` is in the parameter domain (within a rounding-sized margin).
    pub fn in_domain(&self, u: f64, v: f64) -> bool {
        let (u1, v1) = match *self {
            MappedSurface::Plane { .. } => (1.0, 1.0),
            MappedSurface::QuarterCylinder { height, .. } => (std::f64::consts::FRAC_PI_2, height),
        };
        let eps = 1e-12;
        u >= -eps * u1 && u <= u1 * (1.0 + eps) && v >= -eps * v1 && v <= v1 * (1.0 + eps)
    }

    /// The surface point at `(u, v)`.
    pub fn point(&self, u: f64, v: f64) -> DVec3 {
        match *self {
            MappedSurface::Plane {
                origin,
                edge_u,
                edge_v,
            } => DVec3::from(origin) + u * DVec3::from(edge_u) + v * DVec3::from(edge_v),
            MappedSurface::QuarterCylinder { radius, height } => {
                QuarterCylinder { radius, height }.point(u, v)
            }
        }
    }

    /// The nearest intersection of a ray with the surface patch: `(λ, (u, v))`, or `None`.
    /// A ray parallel to the plane (`|n·d|` below 10⁻¹² of `|n||d|`) misses it.
    pub fn intersect(&self, origin: DVec3, dir: DVec3) -> Option<(f64, (f64, f64))> {
        match *self {
            MappedSurface::Plane {
                origin: o,
                edge_u,
                edge_v,
            } => {
                let (a, b, o) = (DVec3::from(edge_u), DVec3::from(edge_v), DVec3::from(o));
                let n = a.cross(b);
                let nd = n.dot(dir);
                if nd.is_nan() || nd.abs() <= 1e-12 * n.length() * dir.length() {
                    return None;
                }
                let lambda = n.dot(o - origin) / nd;
                if !(lambda > 0.0 && lambda.is_finite()) {
                    return None;
                }
                // (u, v) by the dual basis: u = ((p − o)·(b × n))/(a·(b × n)), likewise v.
                let d = origin + lambda * dir - o;
                let (bn, na) = (b.cross(n), n.cross(a));
                let u = d.dot(bn) / a.dot(bn);
                let v = d.dot(na) / b.dot(na);
                self.in_domain(u, v)
                    .then_some((lambda, (u.clamp(0.0, 1.0), v.clamp(0.0, 1.0))))
            }
            MappedSurface::QuarterCylinder { radius, height } => {
                QuarterCylinder { radius, height }.intersect(origin, dir)
            }
        }
    }
}

/// One step of the mapping chain at one point, with the numbers the widget shows.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MappingStep {
    /// A pixel position (a pixel's centre is `(i + ½, j + ½)`) and, going forward, its depth.
    Pixel { x: f64, y: f64, depth: Option<f64> },
    /// The pixel's ray (`M_VP⁻¹`).
    Ray {
        origin: [f64; 3],
        direction: [f64; 3],
    },
    /// The surface point and its distance along the ray (0 going forward).
    SurfacePoint { point: [f64; 3], lambda: f64 },
    /// The ray missed the surface, or the point is behind the eye.
    Miss { reason: &'static str },
    /// The surface parameters; on the cylinder also the slide's `u = cos⁻¹(x/r)`.
    SurfaceParams { u: f64, v: f64, u_acos: Option<f64> },
    /// Texture coordinates, and whether they lie in the texture `[0, 1]²`.
    TextureCoords { s: f64, t: f64, inside: bool },
}

/// The steps of one traced mapping.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct MappingTrace {
    pub steps: Vec<MappingStep>,
}

fn inside_unit(st: DVec2) -> bool {
    let eps = 1e-12;
    st.x >= -eps && st.x <= 1.0 + eps && st.y >= -eps && st.y <= 1.0 + eps
}

/// Pixel → texture: `M_VP⁻¹` (ray, intersection, `(u, v)`), then `M_T⁻¹`. `None` when the ray
/// misses or `(s, t)` falls outside the texture.
fn map_pixel(
    view: &View,
    surface: &MappedSurface,
    m_t_inv: &TextureSurface,
    px: DVec2,
    rec: &mut impl Recorder<MappingStep>,
) -> Option<DVec2> {
    rec.record(|| MappingStep::Pixel {
        x: px.x,
        y: px.y,
        depth: None,
    });
    let (origin, dir) = view.ray(px);
    rec.record(|| MappingStep::Ray {
        origin: origin.to_array(),
        direction: dir.to_array(),
    });
    let Some((lambda, (u, v))) = surface.intersect(origin, dir) else {
        rec.record(|| MappingStep::Miss {
            reason: "the ray misses the surface",
        });
        return None;
    };
    let p = origin + lambda * dir;
    rec.record(|| MappingStep::SurfacePoint {
        point: p.to_array(),
        lambda,
    });
    rec.record(|| MappingStep::SurfaceParams {
        u,
        v,
        u_acos: match *surface {
            MappedSurface::QuarterCylinder { radius, height } => {
                Some(QuarterCylinder { radius, height }.u_acos(p))
            }
            MappedSurface::Plane { .. } => None,
        },
    });
    let (s, t) = m_t_inv.apply(u, v);
    let st = DVec2::new(s, t);
    let inside = inside_unit(st);
    rec.record(|| MappingStep::TextureCoords { s, t, inside });
    inside.then_some(st)
}

fn check_scan(
    view: &View,
    surface: &MappedSurface,
    m_t: &TextureSurface,
) -> Result<TextureSurface, Error> {
    view.validate()?;
    surface.validate()?;
    m_t.inverse()
}

/// The inverse mapping of one pixel position, traced (the "inverse transformation" and
/// cylinder widgets): pixel, ray, surface point, `(u, v)`, `(s, t)`.
pub fn trace_pixel(
    view: &View,
    surface: &MappedSurface,
    m_t: &TextureSurface,
    px: DVec2,
) -> Result<MappingTrace, Error> {
    let inv = check_scan(view, surface, m_t)?;
    let mut steps = Vec::new();
    map_pixel(view, surface, &inv, px, &mut steps);
    Ok(MappingTrace { steps })
}

/// Why a texel reaches no pixel.
enum Lost {
    OffSurface,
    BehindEye,
}

/// Texture → pixel (forward): `M_T`, the surface point, `M_VP`; the pixel position and depth,
/// or why there is none.
fn map_texel(
    view: &View,
    surface: &MappedSurface,
    m_t: &TextureSurface,
    st: DVec2,
    rec: &mut impl Recorder<MappingStep>,
) -> Result<(DVec2, f64), Lost> {
    rec.record(|| MappingStep::TextureCoords {
        s: st.x,
        t: st.y,
        inside: inside_unit(st),
    });
    let (u, v) = m_t.apply(st.x, st.y);
    rec.record(|| MappingStep::SurfaceParams { u, v, u_acos: None });
    if !surface.in_domain(u, v) {
        rec.record(|| MappingStep::Miss {
            reason: "M_T maps the texel off the surface",
        });
        return Err(Lost::OffSurface);
    }
    let p = surface.point(u, v);
    rec.record(|| MappingStep::SurfacePoint {
        point: p.to_array(),
        lambda: 0.0,
    });
    match view.project(p) {
        Some((px, depth)) => {
            rec.record(|| MappingStep::Pixel {
                x: px.x,
                y: px.y,
                depth: Some(depth),
            });
            Ok((px, depth))
        }
        None => {
            rec.record(|| MappingStep::Miss {
                reason: "the point is behind the eye",
            });
            Err(Lost::BehindEye)
        }
    }
}

/// The forward mapping of one texture point, traced.
pub fn trace_texel(
    view: &View,
    surface: &MappedSurface,
    m_t: &TextureSurface,
    st: DVec2,
) -> Result<MappingTrace, Error> {
    check_scan(view, surface, m_t)?;
    let mut steps = Vec::new();
    let _ = map_texel(view, surface, m_t, st, &mut steps);
    Ok(MappingTrace { steps })
}

/// The work of a forward scan.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, ts_rs::TS)]
pub struct ForwardStats {
    pub texels: u64,
    /// Texels written to a pixel (the nearest of those landing there wins).
    pub splatted: u64,
    /// Texels `M_T` carries off the surface's parameter domain.
    pub off_surface: u64,
    pub behind_eye: u64,
    pub off_screen: u64,
    /// Texels landing behind an already written, nearer texel.
    pub depth_rejected: u64,
    /// Texels that landed on a pixel already written (wasted under minification).
    pub overdraw: u64,
    pub pixels_hit: u64,
    /// Pixels the surface covers (by their centre's ray, as inverse scanning sees them).
    pub pixels_covered: u64,
    /// Covered pixels no texel landed in.
    pub holes: u64,
}

/// The image of a forward scan: texel values where one landed, the hit and hole masks.
#[derive(Debug, Clone, PartialEq)]
pub struct ForwardScan {
    pub width: u32,
    pub height: u32,
    pub values: Vec<f32>,
    pub hit: Vec<bool>,
    pub holes: Vec<bool>,
    pub stats: ForwardStats,
}

/// Texture scanning: each texel centre `((i + ½)/W, (j + ½)/H)` through `M_T` and `M_VP` to the
/// pixel containing it, with a depth test between texels; then the covered pixels that got no
/// texel are counted as holes. Errors: an invalid view or surface, a singular `M_T`.
pub fn forward_scan(
    texture: &Texture<f32>,
    m_t: &TextureSurface,
    surface: &MappedSurface,
    view: &View,
) -> Result<ForwardScan, Error> {
    let inv = check_scan(view, surface, m_t)?;
    let (w, h) = (view.width as usize, view.height as usize);
    let mut values = vec![0f32; w * h];
    let mut depth = vec![f64::INFINITY; w * h];
    let mut hit = vec![false; w * h];
    let mut stats = ForwardStats::default();
    let (tw, th) = (texture.width(), texture.height());
    for j in 0..th {
        for i in 0..tw {
            stats.texels += 1;
            let st = DVec2::new((i as f64 + 0.5) / tw as f64, (j as f64 + 0.5) / th as f64);
            let (px, d) = match map_texel(view, surface, m_t, st, &mut NoTrace) {
                Ok(r) => r,
                Err(Lost::OffSurface) => {
                    stats.off_surface += 1;
                    continue;
                }
                Err(Lost::BehindEye) => {
                    stats.behind_eye += 1;
                    continue;
                }
            };
            let (x, y) = (px.x.floor(), px.y.floor());
            if !(x >= 0.0 && y >= 0.0 && x < w as f64 && y < h as f64) {
                stats.off_screen += 1;
                continue;
            }
            let k = y as usize * w + x as usize;
            if hit[k] {
                stats.overdraw += 1;
            }
            if d < depth[k] {
                depth[k] = d;
                values[k] = texture.get(i as usize, j as usize);
                hit[k] = true;
                stats.splatted += 1;
            } else {
                stats.depth_rejected += 1;
            }
        }
    }
    let mut holes = vec![false; w * h];
    for y in 0..h {
        for x in 0..w {
            let px = DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
            if map_pixel(view, surface, &inv, px, &mut NoTrace).is_some() {
                stats.pixels_covered += 1;
                let k = y * w + x;
                if !hit[k] {
                    holes[k] = true;
                    stats.holes += 1;
                }
            }
        }
    }
    stats.pixels_hit = hit.iter().filter(|&&b| b).count() as u64;
    Ok(ForwardScan {
        width: view.width,
        height: view.height,
        values,
        hit,
        holes,
        stats,
    })
}

/// The work of an inverse scan.
#[derive(Debug, Clone, Default, PartialEq, Serialize, ts_rs::TS)]
pub struct InverseStats {
    pub pixels: u64,
    /// Rays cast: one per pixel centre, plus the neighbours' rays for the footprints.
    pub rays: u64,
    pub covered: u64,
    pub filter: FilterStats,
}

/// The image of an inverse scan: filtered texture values on the covered pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct InverseScan {
    pub width: u32,
    pub height: u32,
    pub values: Vec<f32>,
    pub covered: Vec<bool>,
    pub stats: InverseStats,
}

/// Inverse scanning: each pixel centre back through `M_VP⁻¹` and `M_T⁻¹`, the texture filtered
/// by `texture`'s method over the footprint spanned by the `(s, t)` of the neighbouring pixel
/// centres (central differences where both neighbours map onto the texture, one-sided where
/// one does, a point where none does). Errors: an invalid view or surface, a singular `M_T`.
pub fn inverse_scan(
    texture: &Prepared<f32>,
    m_t: &TextureSurface,
    surface: &MappedSurface,
    view: &View,
) -> Result<InverseScan, Error> {
    let inv = check_scan(view, surface, m_t)?;
    let (w, h) = (view.width as usize, view.height as usize);
    let mut values = vec![0f32; w * h];
    let mut covered = vec![false; w * h];
    let mut stats = InverseStats::default();
    let (tw, th) = (texture.texture().width(), texture.texture().height());
    for y in 0..h {
        for x in 0..w {
            stats.pixels += 1;
            stats.rays += 1;
            let c = DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
            let Some(st) = map_pixel(view, surface, &inv, c, &mut NoTrace) else {
                continue;
            };
            let mut derivative = |axis: DVec2| {
                stats.rays += 2;
                let plus = map_pixel(view, surface, &inv, c + axis, &mut NoTrace);
                let minus = map_pixel(view, surface, &inv, c - axis, &mut NoTrace);
                match (plus, minus) {
                    (Some(p), Some(m)) => (p - m) * 0.5,
                    (Some(p), None) => p - st,
                    (None, Some(m)) => st - m,
                    (None, None) => DVec2::ZERO,
                }
            };
            let (dx, dy) = (derivative(DVec2::X), derivative(DVec2::Y));
            let fp = Footprint::from_st(st, dx, dy, tw, th);
            let k = y * w + x;
            values[k] = texture.sample(&fp, &mut stats.filter);
            covered[k] = true;
            stats.covered += 1;
        }
    }
    Ok(InverseScan {
        width: view.width,
        height: view.height,
        values,
        covered,
        stats,
    })
}
