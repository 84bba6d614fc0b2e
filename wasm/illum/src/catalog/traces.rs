//! The step traces of the catalog: algorithms run with every step recorded, for the stepper
//! widgets to replay.

use super::{Session, TraceEntry};
use crate::error::Error;
use crate::image::Rows;
use crate::raster::gouraud::{self, Evaluation, Gouraud, Vertex};
use crate::raster::phong::{self, NormalScanline, NormalVertex};
use crate::raster::profile::{self, Profile, DEFAULT_MIN_JUMP};
use crate::scene::polygon::{Illumination, PolygonScene};
use crate::spec::{choice, field, integer, list, number, object, required, Kind, Params};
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
