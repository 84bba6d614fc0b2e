//! The probes of the mapping widgets: the slides' numbers at one pixel or point, read off the
//! same computation that draws the picture (a one-row band of the same scene, or the same
//! mapping chain), so a number shown beside a picture is the one the picture used.

use super::mapping::{check_image, draw_mapping, BumpSphere, Envmap, MappingScene};
use super::mapping_chain::{TextureChain, TextureCylinder};
use super::mapping_figures::{MapLayout, TextureFilter};
use super::{Session, TraceEntry};
use crate::error::Error;
use crate::image::Rows;
use crate::raster::surface_detail::TextureLayer;
use crate::raster::texturing::{Probe, Probed};
use crate::raster::Renderer;
use crate::scene::detail::{key_of, ImageSource};
use crate::spec::{choice, field, integer, number, object, Kind, Params};
use crate::texture::bump::{perturbed_normal_unnormalized, BumpStep, Differences};
use crate::texture::environment::reflect_f32;
use crate::texture::filter::FilterTrace;
use crate::texture::scanning::{trace_pixel, trace_texel, MappingStep};
use crate::texture::{Footprint, Method, Prepared, QuarterCylinder, Wrap};
use glam::{DVec2, DVec3, Vec3};
use serde::{Deserialize, Serialize};
use std::rc::Rc;

pub(super) fn traces() -> Vec<TraceEntry> {
    vec![
        TraceEntry::new::<EnvmapProbe, _>(
            "envmap-probe",
            "query: at a pixel of the envmap scene, the surface point, N, V, the reflection R = 2(N·V)N − V and where R and the pixel's reflected area fall on the map",
            envmap_probe,
        ),
        TraceEntry::new::<BumpProbe, _>(
            "bump-probe",
            "query: at a pixel of a bump-mapped scene, P_u, P_v, N = P_u × P_v, n, the finite differences b_u, b_v and N' = N + b_v(P_u × n) + b_u(n × P_v)",
            bump_probe,
        ),
        TraceEntry::new::<ChainProbe, _>(
            "texture-chain-probe",
            "query: a point of texture space, of the surface's parameters or of the screen, carried through M_T and M_VP (or back), step by step",
            chain_probe,
        ),
        TraceEntry::new::<CylinderProbe, _>(
            "cylinder-probe",
            "query: the quarter cylinder at a pixel: (x, y, z), u = atan2(y, x) beside the slide's cos⁻¹(x/r), v = z, s = 2u/π, t = v/h",
            cylinder_probe,
        ),
        TraceEntry::new::<FootprintProbe, _>(
            "texture-footprint",
            "query: a pixel's footprint in the texture of the texture-filter plane, and each filter's lookup over it, step by step",
            footprint_probe,
        ),
        TraceEntry::new::<ImageCheck, _>(
            "image-check",
            "query: decodes an image (an upload) under the core's limits: its size, or the one-line reason it is refused",
            image_check,
        ),
    ]
}

/// A pixel of a `width × height` picture.
fn pixel_fields() -> Vec<crate::spec::Field> {
    let side = crate::image::MAX_SIDE as u64;
    vec![
        field("width", integer(1, side)),
        field("height", integer(1, side)),
        field("x", number(-1e6, 1e6)),
        field("y", number(-1e6, 1e6)),
    ]
}

/// The frontmost fragment of `scene` at pixel `(x, y)` (drawn in a band of that one row).
pub(super) fn probe(
    session: &mut Session,
    scene: &MappingScene,
    width: u32,
    height: u32,
    x: f64,
    y: f64,
) -> Result<Option<Probed>, Error> {
    let (px, py) = (x.floor(), y.floor());
    if !(px >= 0.0 && py >= 0.0 && px < width as f64 && py < height as f64) {
        return Ok(None);
    }
    let mut r = Renderer::new(
        width,
        height,
        Rows {
            begin: py as u32,
            end: py as u32 + 1,
        },
    )?;
    let mut p = Probe {
        x: px as u32,
        hit: None,
    };
    draw_mapping(session, scene, &mut r, Some(&mut p))?;
    Ok(p.hit)
}

fn v3(v: Vec3) -> [f64; 3] {
    v.as_dvec3().to_array()
}

// ---------------------------------------------------------------------------------------------

/// The parameters of `envmap-probe`: the envmap scene, a pixel of its picture, and the size
/// of the map's picture (`envmap-image`) the answer's map positions refer to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct EnvmapProbe {
    pub scene: Envmap,
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
    pub map_width: u32,
    pub map_height: u32,
}

impl Default for EnvmapProbe {
    fn default() -> Self {
        EnvmapProbe {
            scene: Envmap::default(),
            width: 256,
            height: 256,
            x: 128.0,
            y: 128.0,
            map_width: 256,
            map_height: 192,
        }
    }
}

impl Params for EnvmapProbe {
    fn spec() -> Kind {
        let mut f = vec![field("scene", MappingScene::spec())];
        f.extend(pixel_fields());
        f.push(field("map_width", integer(1, 4096)));
        f.push(field("map_height", integer(1, 4096)));
        object(f)
    }
    fn check(&self) -> Result<(), Error> {
        self.scene.0.check()?;
        if self.scene.0.material.environment.is_none() {
            return Err(Error::param(
                "scene.material.environment",
                "the probe needs an environment map",
            ));
        }
        Ok(())
    }
}

/// What `envmap-probe` found.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct EnvmapAnswer {
    pub hit: bool,
    pub point: Option<[f64; 3]>,
    /// The (bump-mapped) unit normal, the unit direction towards the eye, and `R`.
    pub normal: Option<[f64; 3]>,
    pub view: Option<[f64; 3]>,
    pub reflect: Option<[f64; 3]>,
    pub n_dot_v: Option<f64>,
    /// Where `R` falls in the map's picture, and the pixel's area reflected onto it (the
    /// corners of `R ± ΔR_x/2 ± ΔR_y/2`).
    pub map: Option<[f64; 2]>,
    pub area: Option<[[f64; 2]; 4]>,
    /// Where the view ray itself falls on the map when the pixel shows the background.
    pub background: Option<[f64; 2]>,
}

fn envmap_probe(session: &mut Session, p: EnvmapProbe) -> Result<EnvmapAnswer, Error> {
    let scene = &p.scene.0;
    let env = scene
        .material
        .environment
        .as_ref()
        .map(|e| e.map)
        .unwrap_or_default();
    let layout = MapLayout {
        kind: env,
        w: p.map_width as f64,
        h: p.map_height as f64,
    };
    let camera = scene.camera();
    let eye = camera.eye();
    let hit = probe(session, scene, p.width, p.height, p.x, p.y)?;
    let Some(h) = hit else {
        // The background: the view ray's direction.
        let dir = {
            let proj = camera.projection(p.width, p.height);
            let (sx, sy) = (
                2.0 * p.x / p.width as f64 - 1.0,
                1.0 - 2.0 * p.y / p.height as f64,
            );
            let aspect = p.width as f32 / p.height as f32;
            let d = Vec3::new(
                sx as f32 * aspect / proj.focal,
                sy as f32 / proj.focal,
                -1.0,
            );
            proj.view.inverse().transform_vector3(d).normalize_or_zero()
        };
        return Ok(EnvmapAnswer {
            hit: false,
            point: None,
            normal: None,
            view: None,
            reflect: None,
            n_dot_v: None,
            map: None,
            area: None,
            background: Some(layout.position(dir.as_dvec3()).to_array()),
        });
    };
    let f = h.fragment;
    let n = h
        .normals
        .map(|x| Vec3::from(x.n_prime))
        .unwrap_or_else(|| f.n.try_normalize().unwrap_or(f.n_face));
    let v = (eye - f.p).normalize_or_zero();
    let r = reflect_f32(n, v);
    let area = f.neighbours.map(|nb| {
        let rs = nb.map(|(q, m)| reflect_f32(m.normalize_or_zero(), (eye - q).normalize_or_zero()));
        let (dx, dy) = ((rs[0] - r) * 0.5, (rs[1] - r) * 0.5);
        [r - dx - dy, r + dx - dy, r + dx + dy, r - dx + dy]
            .map(|c| layout.position(c.as_dvec3()).to_array())
    });
    Ok(EnvmapAnswer {
        hit: true,
        point: Some(v3(f.p)),
        normal: Some(v3(n)),
        view: Some(v3(v)),
        reflect: Some(v3(r)),
        n_dot_v: Some(n.dot(v) as f64),
        map: Some(layout.position(r.as_dvec3()).to_array()),
        area,
        background: None,
    })
}

// ---------------------------------------------------------------------------------------------

/// The parameters of `bump-probe`: a bump-mapped mapping scene and a pixel of its picture.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct BumpProbe {
    pub scene: BumpSphere,
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
}

impl Default for BumpProbe {
    fn default() -> Self {
        BumpProbe {
            scene: BumpSphere::default(),
            width: 256,
            height: 256,
            x: 128.0,
            y: 128.0,
        }
    }
}

impl Params for BumpProbe {
    fn spec() -> Kind {
        let mut f = vec![field("scene", MappingScene::spec())];
        f.extend(pixel_fields());
        object(f)
    }
    fn check(&self) -> Result<(), Error> {
        self.scene.0.check()
    }
}

/// What `bump-probe` found: the slide's quantities at the pixel, as the renderer used them.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct BumpAnswer {
    pub hit: bool,
    pub point: Option<[f64; 3]>,
    /// Texture space `(s, t)` the bump map was read at, and the surface's `(u, v)`.
    pub st: Option<[f64; 2]>,
    pub uv: Option<[f64; 2]>,
    /// The slide's steps: P_u, P_v, N, n; the map's finite differences (in texture space);
    /// the two terms; N' and its unit vector. `b_u`, `b_v` in the terms are per unit of the
    /// surface's (u, v), through `M_T⁻¹` (the chain rule).
    pub steps: Vec<BumpStep>,
    pub b_u: Option<f32>,
    pub b_v: Option<f32>,
    /// The angle between n and N' in degrees.
    pub tilt_deg: Option<f64>,
}

fn bump_probe(session: &mut Session, p: BumpProbe) -> Result<BumpAnswer, Error> {
    let scene = &p.scene.0;
    let miss = BumpAnswer {
        hit: false,
        point: None,
        st: None,
        uv: None,
        steps: Vec::new(),
        b_u: None,
        b_v: None,
        tilt_deg: None,
    };
    let Some(h) = probe(session, scene, p.width, p.height, p.x, p.y)? else {
        return Ok(miss);
    };
    let Some(q) = h.normals else {
        // No bump map, or no tangent frame here: the point alone.
        return Ok(BumpAnswer {
            hit: true,
            point: Some(v3(h.fragment.p)),
            uv: Some(h.fragment.uv.as_dvec2().to_array()),
            ..miss
        });
    };
    let (p_u, p_v, n) = (Vec3::from(q.p_u), Vec3::from(q.p_v), Vec3::from(q.n));
    let big_n = p_u.cross(p_v);
    let map = scene
        .material
        .bump
        .as_ref()
        .map(|b| b.build("scene.material.bump"))
        .transpose()?;
    let differences: Option<Differences> =
        map.map(|b| b.map.differences(DVec2::from(q.st).as_vec2()));
    let mut steps = vec![BumpStep::Surface {
        p_u: q.p_u,
        p_v: q.p_v,
        big_n: big_n.to_array(),
        n: (big_n.try_normalize().unwrap_or(n)).to_array(),
    }];
    if let Some(d) = differences {
        steps.push(BumpStep::Differences(d));
    }
    steps.push(BumpStep::Terms {
        b_v_pu_x_n: (q.b_v * p_u.cross(n)).to_array(),
        b_u_n_x_pv: (q.b_u * n.cross(p_v)).to_array(),
    });
    steps.push(BumpStep::Result {
        n_prime: perturbed_normal_unnormalized(p_u, p_v, n, q.b_u, q.b_v).to_array(),
        n_prime_unit: q.n_prime,
    });
    let tilt = Vec3::from(q.n_prime)
        .dot(n)
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees() as f64;
    Ok(BumpAnswer {
        hit: true,
        point: Some(v3(h.fragment.p)),
        st: Some(q.st),
        uv: Some(h.fragment.uv.as_dvec2().to_array()),
        steps,
        b_u: Some(q.b_u),
        b_v: Some(q.b_v),
        tilt_deg: Some(tilt),
    })
}

// ---------------------------------------------------------------------------------------------

/// The space a chain probe's point is given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Space {
    #[default]
    Texture,
    Surface,
    Screen,
}

/// The parameters of `texture-chain-probe`: the chain, the size of its pictures, and a point
/// as fractions `[0, 1]²` of the picture of `space` (y down).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct ChainProbe {
    pub chain: TextureChain,
    pub width: u32,
    pub height: u32,
    pub space: Space,
    pub point: [f64; 2],
}

impl Default for ChainProbe {
    fn default() -> Self {
        ChainProbe {
            chain: TextureChain::default(),
            width: 256,
            height: 256,
            space: Space::Screen,
            point: [0.5, 0.6],
        }
    }
}

impl Params for ChainProbe {
    fn spec() -> Kind {
        object(vec![
            field("chain", TextureChain::spec()),
            field("width", integer(1, 2048)),
            field("height", integer(1, 2048)),
            field("space", choice(&["texture", "surface", "screen"])),
            field(
                "point",
                Kind::Vector {
                    len: 2,
                    min: -10.0,
                    max: 10.0,
                    nonzero: false,
                },
            ),
        ])
    }
    fn check(&self) -> Result<(), Error> {
        self.chain.check()
    }
}

/// A point of the chain in each space (absent where the chain does not reach), as values and
/// as fractions of each picture, and the steps that took it there.
#[derive(Debug, Clone, PartialEq, Serialize, Default, ts_rs::TS)]
pub struct ChainAnswer {
    pub texture: Option<[f64; 2]>,
    pub surface: Option<[f64; 2]>,
    pub screen: Option<[f64; 2]>,
    pub point: Option<[f64; 3]>,
    /// Fractions of the texture, surface and screen pictures.
    pub marks: [Option<[f64; 2]>; 3],
    /// The screen pixel's corners carried back to texture space (its footprint).
    pub footprint: Option<[[f64; 2]; 4]>,
    pub steps: Vec<MappingStep>,
}

fn chain_probe(_: &mut Session, p: ChainProbe) -> Result<ChainAnswer, Error> {
    let c = &p.chain;
    let view = c.look.view(p.width, p.height)?;
    let (u1, v1) = match c.surface {
        crate::texture::scanning::MappedSurface::Plane { .. } => (1.0, 1.0),
        crate::texture::scanning::MappedSurface::QuarterCylinder { height, .. } => {
            (std::f64::consts::FRAC_PI_2, height)
        }
    };
    let inv = c.m_t.inverse()?;
    let trace = match p.space {
        Space::Screen => {
            let px = DVec2::new(p.point[0] * p.width as f64, p.point[1] * p.height as f64);
            trace_pixel(&view, &c.surface, &c.m_t, px)?
        }
        Space::Texture => trace_texel(&view, &c.surface, &c.m_t, DVec2::from(p.point))?,
        Space::Surface => {
            let (s, t) = inv.apply(p.point[0] * u1, p.point[1] * v1);
            trace_texel(&view, &c.surface, &c.m_t, DVec2::new(s, t))?
        }
    };
    let mut a = ChainAnswer::default();
    for step in &trace.steps {
        match *step {
            MappingStep::TextureCoords { s, t, .. } => a.texture = Some([s, t]),
            MappingStep::SurfaceParams { u, v, .. } => a.surface = Some([u, v]),
            MappingStep::SurfacePoint { point, .. } => a.point = Some(point),
            MappingStep::Pixel { x, y, depth } if depth.is_some() || p.space == Space::Screen => {
                a.screen = Some([x, y])
            }
            _ => {}
        }
    }
    if a.point.is_none() {
        a.screen = (p.space == Space::Screen)
            .then_some([p.point[0] * p.width as f64, p.point[1] * p.height as f64]);
    }
    a.marks = [
        a.texture,
        a.surface.map(|[u, v]| [u / u1, v / v1]),
        a.screen
            .map(|[x, y]| [x / p.width as f64, y / p.height as f64]),
    ];
    if p.space == Space::Screen && a.point.is_some() {
        let px = DVec2::new(p.point[0] * p.width as f64, p.point[1] * p.height as f64).floor();
        let corners = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y].map(|d| {
            trace_pixel(&view, &c.surface, &c.m_t, px + d)
                .ok()
                .and_then(|t| {
                    t.steps.iter().find_map(|s| match *s {
                        MappingStep::TextureCoords { s, t, .. } => Some([s, t]),
                        _ => None,
                    })
                })
        });
        if corners.iter().all(Option::is_some) {
            a.footprint = Some(corners.map(|c| c.unwrap_or_default()));
        }
    }
    a.steps = trace.steps;
    Ok(a)
}

// ---------------------------------------------------------------------------------------------

/// The parameters of `cylinder-probe`: the cylinder figure and a pixel of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct CylinderProbe {
    pub cylinder: TextureCylinder,
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
}

impl Default for CylinderProbe {
    fn default() -> Self {
        CylinderProbe {
            cylinder: TextureCylinder::default(),
            width: 256,
            height: 256,
            x: 128.0,
            y: 128.0,
        }
    }
}

impl Params for CylinderProbe {
    fn spec() -> Kind {
        let mut f = vec![field("cylinder", TextureCylinder::spec())];
        f.extend(pixel_fields());
        object(f)
    }
    fn check(&self) -> Result<(), Error> {
        self.cylinder.check()
    }
}

/// The slides' numbers at the pixel: the point, `u` both ways, `v`, `s`, `t`.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct CylinderAnswer {
    pub hit: bool,
    pub radius: f64,
    pub height: f64,
    pub point: Option<[f64; 3]>,
    /// `u = atan2(y, x)`, accurate to a rounding everywhere, and the slide's `cos⁻¹(x/r)`.
    pub u: Option<f64>,
    pub u_acos: Option<f64>,
    pub v: Option<f64>,
    pub s: Option<f64>,
    pub t: Option<f64>,
    /// Back again: `M_T` and the surface point from `(s, t)`, and how far it lands from the
    /// point (the round trip's error).
    pub round_trip: Option<f64>,
    pub steps: Vec<MappingStep>,
}

fn cylinder_probe(_: &mut Session, p: CylinderProbe) -> Result<CylinderAnswer, Error> {
    let c = &p.cylinder;
    let view = c.look.view(p.width, p.height)?;
    let surface = c.surface();
    let trace = trace_pixel(
        &view,
        &surface,
        &surface.natural_m_t(),
        DVec2::new(p.x, p.y),
    )?;
    let q = QuarterCylinder::new(c.radius, c.height)?;
    let point = trace.steps.iter().find_map(|s| match *s {
        MappingStep::SurfacePoint { point, .. } => Some(point),
        _ => None,
    });
    let mapped = point.and_then(|pt| q.to_texture(pt).ok());
    let back = mapped.and_then(|m| q.from_texture(m.s, m.t).ok());
    Ok(CylinderAnswer {
        hit: mapped.is_some(),
        radius: c.radius,
        height: c.height,
        point,
        u: mapped.map(|m| m.u),
        u_acos: point.map(|pt| q.u_acos(DVec3::from(pt))),
        v: mapped.map(|m| m.v),
        s: mapped.map(|m| m.s),
        t: mapped.map(|m| m.t),
        round_trip: match (point, back) {
            (Some(a), Some(b)) => Some(DVec3::from(a).distance(DVec3::from(b.point))),
            _ => None,
        },
        steps: trace.steps,
    })
}

// ---------------------------------------------------------------------------------------------

/// The parameters of `texture-footprint`: the texture-filter plane and a pixel of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct FootprintProbe {
    pub filter: TextureFilter,
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
}

impl Default for FootprintProbe {
    fn default() -> Self {
        FootprintProbe {
            filter: TextureFilter::default(),
            width: 256,
            height: 256,
            x: 128.0,
            y: 128.0,
        }
    }
}

impl Params for FootprintProbe {
    fn spec() -> Kind {
        let mut f = vec![field("filter", TextureFilter::spec())];
        f.extend(pixel_fields());
        object(f)
    }
    fn check(&self) -> Result<(), Error> {
        self.filter.check()
    }
}

/// The footprint of the pixel (texel units of level 0) and each filter's traced lookup.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct FootprintAnswer {
    pub hit: bool,
    pub st: Option<[f64; 2]>,
    pub center: Option<[f64; 2]>,
    pub dx: Option<[f64; 2]>,
    pub dy: Option<[f64; 2]>,
    /// `ρ = max(|dx|, |dy|)` and the footprint's area, in texels.
    pub size: Option<f64>,
    pub area: Option<f64>,
    pub traces: Vec<FilterTrace>,
}

/// The texture point `(s, t)` and footprint (in texels) of pixel `at` of the filter plane, with
/// the plane's texture (kept in the session, as the picture's own); `None` off the plane.
pub(super) fn footprint_at(
    session: &mut Session,
    filter: &TextureFilter,
    size: (u32, u32),
    at: (u32, u32),
) -> Result<Option<(DVec2, Footprint, Rc<TextureLayer>)>, Error> {
    // The footprint does not depend on the filter: the cheapest draws the probed row.
    let (hit, spec) =
        super::mapping_figures::filter_probe(session, filter, Method::Nearest, size, at)?;
    let Some(h) = hit else {
        return Ok(None);
    };
    let layer = session.cached(&key_of("texture", &spec), || spec.build("filter"))?;
    let f = h.fragment;
    let m = &layer.st_of_uv;
    let st = {
        let (s, t) = m.apply(f.uv.x as f64, f.uv.y as f64);
        DVec2::new(s, t)
    };
    let d = |v: glam::Vec2| {
        DVec2::new(
            m.a_u * v.x as f64 + m.b_u * v.y as f64,
            m.a_v * v.x as f64 + m.b_v * v.y as f64,
        )
    };
    let tex = layer.prepared.texture();
    let fp = Footprint::from_st(st, d(f.duv_dx), d(f.duv_dy), tex.width(), tex.height());
    Ok(Some((st, fp, layer)))
}

fn footprint_probe(session: &mut Session, p: FootprintProbe) -> Result<FootprintAnswer, Error> {
    let miss = FootprintAnswer {
        hit: false,
        st: None,
        center: None,
        dx: None,
        dy: None,
        size: None,
        area: None,
        traces: Vec::new(),
    };
    if !(p.x >= 0.0 && p.y >= 0.0) {
        return Ok(miss);
    }
    let at = (p.x.floor() as u32, p.y.floor() as u32);
    let Some((st, fp, layer)) = footprint_at(session, &p.filter, (p.width, p.height), at)? else {
        return Ok(miss);
    };
    let tex = layer.prepared.texture();
    let grey = tex.luminance();
    let traces = p
        .filter
        .methods
        .iter()
        .map(|&method| Prepared::new(grey.clone(), Wrap::Repeat, method).trace(&fp))
        .collect();
    Ok(FootprintAnswer {
        hit: true,
        st: Some(st.to_array()),
        center: Some(fp.center.to_array()),
        dx: Some(fp.dx.to_array()),
        dy: Some(fp.dy.to_array()),
        size: Some(fp.size()),
        area: Some(fp.area()),
        traces,
    })
}

// ---------------------------------------------------------------------------------------------

/// The parameters of `image-check`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct ImageCheck {
    pub image: ImageSource,
}

impl Params for ImageCheck {
    fn spec() -> Kind {
        object(vec![field("image", ImageSource::spec())])
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct ImageInfo {
    pub width: u32,
    pub height: u32,
}

fn image_check(_: &mut Session, p: ImageCheck) -> Result<ImageInfo, Error> {
    let (width, height) = check_image(&p.image)?;
    Ok(ImageInfo { width, height })
}
