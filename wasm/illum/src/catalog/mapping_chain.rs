//! The figures of the mapping chain (slides "Texture Mapping: Principle" to "Texture-Mapping:
//! Cylindrical Surface"): the three spaces `(s, t)`, `(u, v)`, `(x, y)` side by side, forward
//! against inverse scanning with the holes counted, and the quarter cylinder — all computed in
//! f64 by [`crate::texture::scanning`], ray by ray, exactly as the slides map points.

use super::{Rendered, SceneEntry, Screen, Session};
use crate::error::Error;
use crate::image::RgbaImage;
use crate::scene::detail::{key_of, ImageSource};
use crate::spec::{choice, field, integer, number, object, point, Kind, Params, Variant};
use crate::texture::scanning::{
    forward_scan, inverse_scan, ForwardStats, InverseStats, MappedSurface, View,
};
use crate::texture::{Method, Prepared, Texture, TextureSurface, Wrap};
use glam::DVec2;
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;
use std::rc::Rc;

pub(super) fn scenes() -> Vec<SceneEntry> {
    vec![
        SceneEntry::new::<TextureChain>(
            "texture-chain",
            "texture space (s, t), the surface's parameters (u, v) through M_T, and the screen (x, y) through M_VP, by inverse scanning",
            &["texture", "surface", "screen"],
            false,
            texture_chain,
        ),
        SceneEntry::new::<TextureScan>(
            "texture-scan",
            "texture scanning (s, t) → (x, y), texels splatted with the holes they leave, against inverse scanning (x, y) → (s, t)",
            &["forward", "inverse"],
            false,
            texture_scan,
        ),
        SceneEntry::new::<TextureCylinder>(
            "texture-cylinder",
            "the quarter cylinder of the slides, x = r cos u, y = r sin u, z = v, with u = s·π/2, v = t·h, by inverse scanning",
            &["image", "texture"],
            false,
            texture_cylinder,
        ),
    ]
}

/// A camera of the chain figures (the image size is the request's).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Look {
    pub eye: [f64; 3],
    pub look_at: [f64; 3],
    pub up: [f64; 3],
    pub fov_deg: f64,
}

impl Default for Look {
    fn default() -> Self {
        Look {
            eye: [1.0, -1.7, 2.3],
            look_at: [1.0, 0.9, 0.0],
            up: [0.0, 0.0, 1.0],
            fov_deg: 45.0,
        }
    }
}

impl Look {
    pub fn spec() -> Kind {
        object(vec![
            field("eye", point(1e6)),
            field("look_at", point(1e6)),
            field("up", crate::spec::direction(1e6)),
            field("fov_deg", number(1.0, 170.0)),
        ])
    }

    /// The scanning camera of a `width × height` picture; errors name `look.…`.
    pub fn view(&self, width: u32, height: u32) -> Result<View, Error> {
        let v = View {
            eye: self.eye,
            look_at: self.look_at,
            up: self.up,
            fov_deg: self.fov_deg,
            width,
            height,
        };
        v.validate().map_err(|e| match e {
            Error::InvalidParameter { path, message } => {
                Error::param(path.replacen("view.", "look.", 1), message)
            }
            other => other,
        })?;
        Ok(v)
    }
}

pub fn surface_spec() -> Kind {
    let p = || point(1e6);
    Kind::Tagged {
        tag: "type".into(),
        variants: vec![
            Variant {
                name: "plane".into(),
                fields: vec![
                    field("origin", p()),
                    field("edge_u", p()),
                    field("edge_v", p()),
                ],
            },
            Variant {
                name: "quarter_cylinder".into(),
                fields: vec![
                    field("radius", crate::spec::positive(1e6)),
                    field("height", crate::spec::positive(1e6)),
                ],
            },
        ],
    }
}

fn m_t_spec() -> Kind {
    let c = || number(-1e6, 1e6);
    object(
        ["a_u", "b_u", "c_u", "a_v", "b_v", "c_v"]
            .iter()
            .map(|n| field(n, c()))
            .collect(),
    )
}

fn default_plane() -> MappedSurface {
    MappedSurface::Plane {
        origin: [0.0, 0.0, 0.0],
        edge_u: [2.0, 0.0, 0.0],
        edge_v: [0.0, 2.0, 0.0],
    }
}

/// The parameter domain `[0, u₁] × [0, v₁]` of a surface.
fn domain(s: &MappedSurface) -> (f64, f64) {
    match *s {
        MappedSurface::Plane { .. } => (1.0, 1.0),
        MappedSurface::QuarterCylinder { height, .. } => (FRAC_PI_2, height),
    }
}

fn to_value(s: &impl Serialize) -> Result<serde_json::Value, Error> {
    serde_json::to_value(s).map_err(|e| Error::Invalid(e.to_string()))
}

/// A grey texture kept in the session, prepared for `filter`.
fn grey_texture(
    session: &mut Session,
    image: &ImageSource,
    filter: Method,
) -> Result<Rc<Prepared<f32>>, Error> {
    let key = format!("{}:{:?}", key_of("grey", image), filter);
    session.cached(&key, || {
        Ok(Prepared::new(image.grey("image")?, Wrap::Repeat, filter))
    })
}

/// The texture as a `w × h` picture of `[0, 1]²` (the texel under each pixel centre).
fn texture_picture(t: &Texture<f32>, w: u32, h: u32) -> RgbaImage {
    let mut img = RgbaImage::new(w, h);
    for y in 0..h {
        for x in 0..w {
            let (s, u) = ((x as f64 + 0.5) / w as f64, (y as f64 + 0.5) / h as f64);
            let p = DVec2::new(s * t.width() as f64, u * t.height() as f64);
            img.set_grey(x, y, crate::texture::nearest(t, Wrap::Repeat, p));
        }
    }
    img
}

/// An inverse scan as a picture: the filtered values, dark blue where the surface is not.
fn scan_picture(values: &[f32], covered: &[bool], w: u32, h: u32) -> RgbaImage {
    let mut img = RgbaImage::new(w, h);
    for (k, (&v, &c)) in values.iter().zip(covered).enumerate() {
        let rgb = if c { [v; 3] } else { [0.06, 0.07, 0.12] };
        img.set_rgb(k as u32 % w, k as u32 / w, rgb);
    }
    img
}

// ---------------------------------------------------------------------------------------------
// The three spaces

/// The parameters of `texture-chain`: a surface, `M_T`, a camera and a grey texture.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct TextureChain {
    pub surface: MappedSurface,
    pub m_t: TextureSurface,
    pub look: Look,
    pub image: ImageSource,
    pub filter: Method,
}

impl Default for TextureChain {
    fn default() -> Self {
        TextureChain {
            surface: default_plane(),
            m_t: TextureSurface::default(),
            look: Look::default(),
            image: ImageSource::Checker { size: 64, check: 8 },
            filter: Method::Mipmap,
        }
    }
}

impl Params for TextureChain {
    fn spec() -> Kind {
        object(vec![
            field("surface", surface_spec()),
            field("m_t", m_t_spec()),
            field("look", Look::spec()),
            field("image", ImageSource::spec()),
            field(
                "filter",
                choice(&["nearest", "bilinear", "mipmap", "sat", "reference"]),
            ),
        ])
    }
    fn check(&self) -> Result<(), Error> {
        self.surface.validate()?;
        self.m_t.inverse()?;
        self.look.view(16, 16).map(|_| ())
    }
}

/// What `texture-chain` shows beside its pictures: the coefficients of `M_T` and `M_T⁻¹`.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct ChainStats {
    pub m_t: TextureSurface,
    pub m_t_inverse: TextureSurface,
    pub determinant: f64,
    /// The surface's parameter domain `[0, u₁] × [0, v₁]`.
    pub domain: [f64; 2],
    pub inverse: InverseStats,
}

fn texture_chain(
    session: &mut Session,
    p: TextureChain,
    screen: &Screen,
) -> Result<Rendered, Error> {
    let (w, h) = (screen.width, screen.height);
    let view = p.look.view(w, h)?;
    let tex = grey_texture(session, &p.image, p.filter)?;
    let inv = p.m_t.inverse()?;
    let (u1, v1) = domain(&p.surface);
    // (u, v) picture: the texture carried onto the parameter domain by M_T (outside the unit
    // square of texture space it repeats, tinted).
    let t = tex.texture();
    let mut surface = RgbaImage::new(w, h);
    for y in 0..h {
        for x in 0..w {
            let (u, v) = (
                (x as f64 + 0.5) / w as f64 * u1,
                (y as f64 + 0.5) / h as f64 * v1,
            );
            let (s, tt) = inv.apply(u, v);
            let g = crate::texture::bilinear(
                t,
                Wrap::Repeat,
                DVec2::new(s * t.width() as f64, tt * t.height() as f64),
            );
            let inside = (0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&tt);
            let rgb = if inside {
                [g; 3]
            } else {
                [0.15 + 0.25 * g, 0.2 + 0.25 * g, 0.4 + 0.3 * g]
            };
            surface.set_rgb(x, y, rgb);
        }
    }
    let scan = inverse_scan(&tex, &p.m_t, &p.surface, &view)?;
    Ok(Rendered {
        images: vec![
            texture_picture(t, w, h),
            surface,
            scan_picture(&scan.values, &scan.covered, w, h),
        ],
        stats: to_value(&ChainStats {
            m_t: p.m_t,
            m_t_inverse: inv,
            determinant: p.m_t.determinant(),
            domain: [u1, v1],
            inverse: scan.stats,
        })?,
    })
}

// ---------------------------------------------------------------------------------------------
// Forward against inverse scanning

/// The parameters of `texture-scan`: a checkerboard of `texels²` texels (squares of `check`)
/// on a surface, mapped both ways.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct TextureScan {
    pub texels: u32,
    pub check: u32,
    pub surface: MappedSurface,
    pub m_t: TextureSurface,
    pub look: Look,
    /// The filter inverse scanning averages the footprint with.
    pub filter: Method,
}

impl Default for TextureScan {
    fn default() -> Self {
        TextureScan {
            texels: 48,
            check: 6,
            surface: default_plane(),
            m_t: TextureSurface::default(),
            look: Look::default(),
            filter: Method::Bilinear,
        }
    }
}

impl Params for TextureScan {
    fn spec() -> Kind {
        object(vec![
            field("texels", integer(2, 1024)),
            field("check", integer(1, 1024)),
            field("surface", surface_spec()),
            field("m_t", m_t_spec()),
            field("look", Look::spec()),
            field(
                "filter",
                choice(&["nearest", "bilinear", "mipmap", "sat", "reference"]),
            ),
        ])
    }
    fn check(&self) -> Result<(), Error> {
        self.surface.validate()?;
        self.m_t.inverse()?;
        if self.check > self.texels {
            return Err(Error::param(
                "check",
                format!("must be at most texels = {}", self.texels),
            ));
        }
        self.look.view(16, 16).map(|_| ())
    }
}

/// What `texture-scan` did each way.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct ScanStats {
    pub forward: ForwardStats,
    pub forward_ms: f64,
    pub inverse: InverseStats,
    pub inverse_ms: f64,
}

fn texture_scan(session: &mut Session, p: TextureScan, screen: &Screen) -> Result<Rendered, Error> {
    let (w, h) = (screen.width, screen.height);
    let view = p.look.view(w, h)?;
    let image = ImageSource::Checker {
        size: p.texels,
        check: p.check,
    };
    let tex = grey_texture(session, &image, p.filter)?;
    let t0 = session.now();
    let fwd = forward_scan(tex.texture(), &p.m_t, &p.surface, &view)?;
    let forward_ms = (session.now() - t0) * 1e3;
    let t0 = session.now();
    let inv = inverse_scan(&tex, &p.m_t, &p.surface, &view)?;
    let inverse_ms = (session.now() - t0) * 1e3;
    let mut forward = RgbaImage::new(w, h);
    for k in 0..(w * h) as usize {
        let rgb = if fwd.holes[k] {
            [0.95, 0.15, 0.1]
        } else if fwd.hit[k] {
            [fwd.values[k]; 3]
        } else {
            [0.06, 0.07, 0.12]
        };
        forward.set_rgb(k as u32 % w, k as u32 / w, rgb);
    }
    Ok(Rendered {
        images: vec![forward, scan_picture(&inv.values, &inv.covered, w, h)],
        stats: to_value(&ScanStats {
            forward: fwd.stats,
            forward_ms,
            inverse: inv.stats,
            inverse_ms,
        })?,
    })
}

// ---------------------------------------------------------------------------------------------
// The quarter cylinder

/// The parameters of `texture-cylinder`: the quarter cylinder of radius `radius` and height
/// `height`, its texture, and the camera.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct TextureCylinder {
    pub radius: f64,
    pub height: f64,
    pub look: Look,
    pub image: ImageSource,
    pub filter: Method,
}

impl Default for TextureCylinder {
    fn default() -> Self {
        TextureCylinder {
            radius: 1.0,
            height: 1.5,
            look: Look {
                eye: [3.2, 2.6, 2.4],
                look_at: [0.45, 0.45, 0.7],
                up: [0.0, 0.0, 1.0],
                fov_deg: 38.0,
            },
            image: ImageSource::Checker { size: 64, check: 8 },
            filter: Method::Mipmap,
        }
    }
}

impl Params for TextureCylinder {
    fn spec() -> Kind {
        object(vec![
            field("radius", number(0.05, 100.0)),
            field("height", number(0.05, 100.0)),
            field("look", Look::spec()),
            field("image", ImageSource::spec()),
            field(
                "filter",
                choice(&["nearest", "bilinear", "mipmap", "sat", "reference"]),
            ),
        ])
    }
    fn check(&self) -> Result<(), Error> {
        self.look.view(16, 16).map(|_| ())
    }
}

impl TextureCylinder {
    pub fn surface(&self) -> MappedSurface {
        MappedSurface::QuarterCylinder {
            radius: self.radius,
            height: self.height,
        }
    }
}

fn texture_cylinder(
    session: &mut Session,
    p: TextureCylinder,
    screen: &Screen,
) -> Result<Rendered, Error> {
    let (w, h) = (screen.width, screen.height);
    let view = p.look.view(w, h)?;
    let surface = p.surface();
    let tex = grey_texture(session, &p.image, p.filter)?;
    let scan = inverse_scan(&tex, &surface.natural_m_t(), &surface, &view)?;
    Ok(Rendered {
        images: vec![
            scan_picture(&scan.values, &scan.covered, w, h),
            texture_picture(tex.texture(), w, h),
        ],
        stats: to_value(&scan.stats)?,
    })
}
