//! The step traces of the catalog: algorithms run with every step recorded, for the stepper
//! widgets to replay.

use super::{Session, TraceEntry};
use crate::error::Error;
use crate::image::Rows;
use crate::raster::gouraud::{self, Evaluation, Gouraud, Vertex};
use crate::raster::phong::{self, NormalScanline, NormalVertex};
use crate::raster::profile::{self, Profile, DEFAULT_MIN_JUMP};
use crate::scene::polygon::{Illumination, PolygonScene};
use crate::shading::reflect;
use crate::spec::{choice, field, integer, list, number, object, required, Kind, Params};
use glam::Vec3;
use serde::{Deserialize, Serialize};

pub(super) fn all() -> Vec<TraceEntry> {
    vec![
        TraceEntry::new::<GouraudRequest, _>(
            "gouraud",
            "Gouraud shading of one screen triangle as slides 25–27 compute it: I4, I5 per scanline, I_p per pixel",
            gouraud_trace,
        ),
        TraceEntry::new::<NormalsRequest, _>(
            "phong-normals",
            "Phong shading's normal interpolation on one screen triangle, before and after renormalisation",
            normals_trace,
        ),
        TraceEntry::new::<LambertLight, _>(
            "lambert-light",
            "query: the light direction that makes the lambert sphere brightest under a pixel (L = N)",
            lambert_light,
        ),
        TraceEntry::new::<HighlightLight, _>(
            "highlight-light",
            "query: the light direction that puts the polygon scene's highlight under a pixel, L = 2(N·V)N − V",
            highlight_light,
        ),
        TraceEntry::new::<TessellationRequest, _>(
            "tessellation",
            "query: the triangle mesh the polygon renderer draws for the polygon scene (for peers and exports)",
            tessellation,
        ),
        TraceEntry::new::<ProfileRequest, _>(
            "scanline-profile",
            "the intensity profile of one scanline of the polygon scene, its derivative and its kinks (Mach bands)",
            profile_trace,
        ),
    ]
}

fn screen_fields(max: u64) -> [crate::spec::Field; 2] {
    [
        field("width", integer(1, max)),
        field("height", integer(1, max)),
    ]
}

fn vertex_spec(value: &str, value_kind: Kind) -> Kind {
    let c = || number(-gouraud::MAX_COORDINATE, gouraud::MAX_COORDINATE);
    object(vec![
        required("x", c()),
        required("y", c()),
        required(value, value_kind),
    ])
}

/// The parameters of the `gouraud` trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct GouraudRequest {
    pub tri: [Vertex; 3],
    pub width: u32,
    pub height: u32,
    pub evaluation: Evaluation,
}

impl Default for GouraudRequest {
    fn default() -> Self {
        let v = |x, y, i| Vertex { x, y, i };
        GouraudRequest {
            tri: [v(3.25, 1.25, 0.9), v(13.5, 4.75, 0.2), v(5.75, 10.5, 0.55)],
            width: 16,
            height: 12,
            evaluation: Evaluation::Direct,
        }
    }
}

impl Params for GouraudRequest {
    fn spec() -> Kind {
        let [w, h] = screen_fields(gouraud::MAX_SIDE as u64);
        object(vec![
            field(
                "tri",
                list(
                    vertex_spec("i", number(-gouraud::MAX_INTENSITY, gouraud::MAX_INTENSITY)),
                    3,
                ),
            ),
            w,
            h,
            field("evaluation", choice(&["direct", "incremental"])),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        gouraud::validate(&self.tri, self.width, self.height)
    }
}

fn gouraud_trace(_: &mut Session, p: GouraudRequest) -> Result<Gouraud, Error> {
    gouraud::rasterize(&p.tri, p.width, p.height, p.evaluation, true)
}

/// The parameters of the `phong-normals` trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct NormalsRequest {
    pub tri: [NormalVertex; 3],
    pub width: u32,
    pub height: u32,
    pub illumination: Illumination,
}

impl Default for NormalsRequest {
    fn default() -> Self {
        let v = |x, y, n| NormalVertex { x, y, n };
        NormalsRequest {
            tri: [
                v(2.5, 1.5, [-0.6, 0.5, 0.62]),
                v(21.5, 5.5, [0.7, 0.3, 0.65]),
                v(8.5, 14.5, [0.0, -0.7, 0.71]),
            ],
            width: 24,
            height: 16,
            illumination: Illumination::default(),
        }
    }
}

impl Params for NormalsRequest {
    fn spec() -> Kind {
        let [w, h] = screen_fields(gouraud::MAX_SIDE as u64);
        object(vec![
            field("tri", list(vertex_spec("n", crate::spec::point(1e6)), 3)),
            w,
            h,
            field("illumination", Illumination::spec()),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        let as_gouraud = self.tri.map(|v| Vertex {
            x: v.x,
            y: v.y,
            i: 0.0,
        });
        gouraud::validate(&as_gouraud, self.width, self.height)
    }
}

fn normals_trace(_: &mut Session, p: NormalsRequest) -> Result<Vec<NormalScanline>, Error> {
    phong::rasterize_normals(&p.tri, p.width, p.height, &p.illumination)
}

/// The parameters of the `scanline-profile` trace: the polygon scene rendered at
/// `width × height` and read along scanline `row`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct ProfileRequest {
    pub scene: PolygonScene,
    pub width: u32,
    pub height: u32,
    pub row: u32,
    pub min_jump: f64,
}

impl Default for ProfileRequest {
    fn default() -> Self {
        ProfileRequest {
            scene: PolygonScene::default(),
            width: 256,
            height: 256,
            row: 128,
            min_jump: DEFAULT_MIN_JUMP,
        }
    }
}

impl Params for ProfileRequest {
    fn spec() -> Kind {
        let [w, h] = screen_fields(crate::image::MAX_SIDE as u64);
        object(vec![
            field("scene", PolygonScene::spec()),
            w,
            h,
            field("row", integer(0, crate::image::MAX_SIDE as u64)),
            field("min_jump", number(0.0, 1e6)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.scene.check()?;
        if self.row >= self.height {
            return Err(Error::param(
                "row",
                format!(
                    "must be an integer in [0, {}], got {}",
                    self.height - 1,
                    self.row
                ),
            ));
        }
        Ok(())
    }
}

/// The profile is read off the one row it needs: the scene is rendered in a band of one row.
fn profile_trace(session: &mut Session, p: ProfileRequest) -> Result<Profile, Error> {
    let object = p.scene.object();
    let mesh = session.cached(&format!("mesh:{}", object.mesh_key()), || {
        object.tessellate()
    })?;
    let rows = Rows {
        begin: p.row,
        end: p.row + 1,
    };
    let frame = p
        .scene
        .render_mesh(&mesh, p.scene.shading, p.width, p.height, rows)?;
    profile::scanline(&frame, p.row, p.min_jump)
}

/// A pixel position `(x, y)` (fractional, y down) on a `width × height` image.
pub(super) fn pixel_fields() -> Vec<crate::spec::Field> {
    let side = crate::image::MAX_SIDE as u64;
    vec![
        field("width", integer(1, side)),
        field("height", integer(1, side)),
        field("x", number(-1e6, 1e6)),
        field("y", number(-1e6, 1e6)),
    ]
}

/// The parameters of the `lambert-light` query.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct LambertLight {
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
}

impl Default for LambertLight {
    fn default() -> Self {
        LambertLight {
            width: 512,
            height: 512,
            x: 256.0,
            y: 256.0,
        }
    }
}

impl Params for LambertLight {
    fn spec() -> Kind {
        object(pixel_fields())
    }
}

/// A light direction asked for by a pointer.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct LightAnswer {
    /// Whether the pixel shows a surface (otherwise `light` is null: keep the light as it is).
    pub hit: bool,
    pub light: Option<[f64; 3]>,
    /// The surface point and its unit normal under the pixel.
    pub point: Option<[f64; 3]>,
    pub normal: Option<[f64; 3]>,
}

fn lambert_light(_: &mut Session, p: LambertLight) -> Result<LightAnswer, Error> {
    Ok(LightAnswer {
        hit: true,
        light: Some(crate::scene::lambert_sphere::light_at(
            p.width, p.height, p.x, p.y,
        )),
        point: None,
        normal: None,
    })
}

/// The parameters of the `highlight-light` query: the polygon scene and a pixel of its image.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct HighlightLight {
    pub scene: PolygonScene,
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
}

impl Default for HighlightLight {
    fn default() -> Self {
        let at = LambertLight::default();
        HighlightLight {
            scene: PolygonScene::default(),
            width: at.width,
            height: at.height,
            x: at.x,
            y: at.y,
        }
    }
}

impl Params for HighlightLight {
    fn spec() -> Kind {
        let mut fields = vec![field("scene", PolygonScene::spec())];
        fields.extend(pixel_fields());
        object(fields)
    }

    fn check(&self) -> Result<(), Error> {
        self.scene.check()
    }
}

/// The surface point under the pixel (the scene's exact normals), then the light whose mirror
/// direction about the normal is the direction to the eye: the highlight lands there.
fn highlight_light(session: &mut Session, p: HighlightLight) -> Result<LightAnswer, Error> {
    let object = p.scene.object();
    let mesh = session.cached(&format!("mesh:{}", object.mesh_key()), || {
        object.tessellate()
    })?;
    let (x, y) = (p.x.floor(), p.y.floor());
    let inside = x >= 0.0 && y >= 0.0 && x < p.width as f64 && y < p.height as f64;
    let hit = if inside {
        crate::raster::probe_surface(
            &mesh,
            &p.scene.camera(),
            &p.scene.options(),
            p.width,
            p.height,
            x as u32,
            y as u32,
        )?
    } else {
        None
    };
    Ok(match hit {
        None => LightAnswer {
            hit: false,
            light: None,
            point: None,
            normal: None,
        },
        Some((point, n)) => {
            let n = n.normalize_or_zero();
            let v = (p.scene.camera().eye() - point).normalize_or_zero();
            let l: Vec3 = reflect(v, n);
            let dir = |a: Vec3| a.as_dvec3().to_array();
            LightAnswer {
                hit: true,
                light: Some(dir(l)),
                point: Some(dir(point)),
                normal: Some(dir(n)),
            }
        }
    })
}

/// The parameters of the `tessellation` query.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct TessellationRequest {
    pub scene: PolygonScene,
}

impl Params for TessellationRequest {
    fn spec() -> Kind {
        object(vec![field("scene", PolygonScene::spec())])
    }

    fn check(&self) -> Result<(), Error> {
        self.scene.check()
    }
}

/// A triangle mesh as flat lists: x, y, z per vertex, the unit vertex normals, and three vertex
/// indices per triangle (counter-clockwise from the front).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct MeshData {
    pub positions: Vec<f32>,
    pub normals: Vec<f32>,
    pub indices: Vec<u32>,
}

fn tessellation(session: &mut Session, p: TessellationRequest) -> Result<MeshData, Error> {
    let object = p.scene.object();
    let mesh = session.cached(&format!("mesh:{}", object.mesh_key()), || {
        object.tessellate()
    })?;
    Ok(MeshData {
        positions: mesh.positions.iter().flat_map(|v| v.to_array()).collect(),
        normals: mesh.normals.iter().flat_map(|v| v.to_array()).collect(),
        indices: mesh.triangles.iter().flatten().copied().collect(),
    })
}
