//! The form factor between two patches the user places ("Projection of a Polygon", "Radiosity:
//! Form Factors"): the three methods of the core side by side — the analytic reference, the
//! hemicube at a resolution, Monte Carlo at a sample count — with their errors and times, the
//! small-patch formula of the slides, and the Nusselt analog (the target projected onto the
//! hemisphere over the source's centre and down to the unit circle), with the geometry drawn
//! as lines in a picture of the two patches. The patches are the same as `illum formfactor
//! --from … --to …` reads (`from` and `to` in the answer), so every number is reproducible.

use super::super::Session;
use super::view::Orbit;
use crate::error::Error;
use crate::radiosity::form_factor::analytic::{self, AnalyticOptions};
use crate::radiosity::form_factor::hemicube::{self, HemicubeOptions};
use crate::radiosity::form_factor::monte_carlo::{self, Estimator};
use crate::radiosity::form_factor::nusselt::{self, Nusselt};
use crate::radiosity::patch::Patch;
use crate::raster::Camera;
use crate::spec::{field, integer, number, object, point, Kind, Params};
use glam::{DMat3, DVec3};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The receiving patch `j`: a rectangle centred at `centre`, facing down (towards the source) at
/// `tilt = 0`, tilted about the x axis by `tilt` and turned about the vertical by `turn`
/// (degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct PlacedPatch {
    pub centre: [f64; 3],
    pub tilt: f64,
    pub turn: f64,
    pub width: f64,
    pub height: f64,
}

impl Default for PlacedPatch {
    fn default() -> Self {
        PlacedPatch {
            centre: [0.6, 0.3, 1.0],
            tilt: 30.0,
            turn: 0.0,
            width: 0.8,
            height: 0.6,
        }
    }
}

/// The parameters of the `form-factor` trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct FormFactorRequest {
    /// The source patch `i`: a `width × height` rectangle in the plane z = 0, centred at the
    /// origin, facing up.
    pub source_width: f64,
    pub source_height: f64,
    pub target: PlacedPatch,
    pub resolution: u32,
    pub hemicubes: u32,
    pub samples: u32,
    pub seed: u32,
    /// Samples per edge of the projected outlines.
    pub per_edge: u32,
    /// The picture: its camera orbit and size in pixels.
    pub view: Orbit,
    pub width: u32,
    pub height: u32,
}

impl Default for FormFactorRequest {
    fn default() -> Self {
        FormFactorRequest {
            source_width: 1.0,
            source_height: 1.0,
            target: PlacedPatch::default(),
            resolution: 32,
            hemicubes: 1,
            samples: 256,
            seed: 0,
            per_edge: 24,
            view: Orbit::default(),
            width: 480,
            height: 360,
        }
    }
}

impl Params for FormFactorRequest {
    fn spec() -> Kind {
        let size = || number(0.01, 10.0);
        object(vec![
            field("source_width", size()),
            field("source_height", size()),
            field(
                "target",
                object(vec![
                    field("centre", point(10.0)),
                    field("tilt", number(-180.0, 180.0)),
                    field("turn", number(-180.0, 180.0)),
                    field("width", size()),
                    field("height", size()),
                ]),
            ),
            field("resolution", integer(2, 1024)),
            field("hemicubes", integer(1, 16)),
            field("samples", integer(1, 1_000_000)),
            field("seed", integer(0, u32::MAX as u64)),
            field("per_edge", integer(1, 256)),
            field("view", Orbit::spec()),
            field("width", integer(16, 2048)),
            field("height", integer(16, 2048)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        HemicubeOptions {
            resolution: self.resolution,
            hemicubes: self.hemicubes,
        }
        .validate()
    }
}

impl FormFactorRequest {
    pub fn source(&self) -> Patch {
        let (u, v) = (DVec3::X * self.source_width, DVec3::Y * self.source_height);
        Patch::parallelogram(-0.5 * (u + v), u, v)
    }

    pub fn target(&self) -> Patch {
        let t = &self.target;
        let turn = DMat3::from_rotation_z(t.turn.to_radians())
            * DMat3::from_rotation_x(t.tilt.to_radians());
        // u × v = x × (−y) = −z: facing down, towards the source, before the rotation.
        let (u, v) = (
            turn * (DVec3::X * t.width),
            turn * (DVec3::NEG_Y * t.height),
        );
        Patch::parallelogram(DVec3::from_array(t.centre) - 0.5 * (u + v), u, v)
    }
}

/// One method's result.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct MethodResult {
    pub form_factor: f64,
    /// Mean seconds of one evaluation (repeated until a few milliseconds have passed).
    pub seconds: f64,
    /// `|F − F_analytic|`.
    pub error: f64,
    /// Monte Carlo: the estimate's standard error.
    pub standard_error: Option<f64>,
}

/// The geometry of the two centroids: the slides' `r`, `φ_i`, `φ_j`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct PairGeometry {
    pub r: f64,
    pub phi_i_deg: f64,
    pub phi_j_deg: f64,
    pub area_i: f64,
    pub area_j: f64,
}

/// A line of the picture, in pixels.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Polyline {
    /// `source`, `target`, `hemisphere`, `on-hemisphere`, `on-disc`, `ray`, `drop`, `normal`,
    /// `centres`.
    pub kind: String,
    pub points: Vec<[f32; 2]>,
    pub closed: bool,
}

/// What the `form-factor` trace returns.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct FormFactorAnswer {
    /// The patches as `illum formfactor --from` and `--to` read them.
    pub from: String,
    pub to: String,
    pub analytic: MethodResult,
    pub hemicube: MethodResult,
    pub montecarlo: MethodResult,
    /// The slides' `cos φ_i cos φ_j A_j / (π r²)` at the centroids.
    pub small_patch: MethodResult,
    /// `F_ji = F_ij A_i / A_j` (reciprocity).
    pub reciprocal: f64,
    pub geometry: PairGeometry,
    /// Seen from the source's centre.
    pub nusselt: Nusselt,
    pub lines: Vec<Polyline>,
}

/// A patch as the CLI writes it: `ox,oy,oz;ux,uy,uz;vx,vy,vz` (shortest round-trip decimals).
pub fn cli_patch(p: &Patch) -> String {
    [p.origin, p.u, p.v]
        .iter()
        // `+ 0.0` writes a negative zero as 0.
        .map(|v| format!("{},{},{}", v.x + 0.0, v.y + 0.0, v.z + 0.0))
        .collect::<Vec<_>>()
        .join(";")
}

/// Runs `f` until at least 3 ms have passed on the session's clock (at most 1000 times) and
/// returns its last value and the mean seconds per run.
fn timed<T>(session: &Session, mut f: impl FnMut() -> Result<T, Error>) -> Result<(T, f64), Error> {
    let start = session.now();
    let mut runs = 0u32;
    loop {
        let v = f()?;
        runs += 1;
        let elapsed = session.now() - start;
        if elapsed >= 3e-3 || runs >= 1000 {
            return Ok((v, elapsed.max(0.0) / runs as f64));
        }
    }
}

pub fn form_factor(
    session: &mut Session,
    p: &FormFactorRequest,
) -> Result<FormFactorAnswer, Error> {
    let (from, to) = (p.source(), p.target());
    from.validate("source")?;
    to.validate("target")?;
    let (a, ta) = timed(session, || {
        analytic::patch_to_patch(&from, &to, &AnalyticOptions::default())
    })?;
    let f = a.form_factor;
    let opts = HemicubeOptions {
        resolution: p.resolution,
        hemicubes: p.hemicubes,
    };
    let ((h, _), th) = timed(session, || hemicube::patch_to_patch(&from, &to, &opts))?;
    let (m, tm) = timed(session, || {
        monte_carlo::patch_to_patch(
            &from,
            &to,
            p.samples,
            p.seed as u64,
            Estimator::PointPolygon,
        )
    })?;
    let (ci, cj) = (from.centroid(), to.centroid());
    let d = cj - ci;
    let r = d.length();
    let cos_i = from.normal().dot(d) / r;
    let cos_j = -to.normal().dot(d) / r;
    let small = if cos_i > 0.0 && cos_j > 0.0 && r > 0.0 {
        cos_i * cos_j * to.area() / (PI * r * r)
    } else {
        0.0
    };
    let result = |form_factor: f64, seconds: f64, standard_error| MethodResult {
        form_factor,
        seconds,
        error: (form_factor - f).abs(),
        standard_error,
    };
    let nusselt = nusselt::project(ci, from.normal(), from.u, &to, p.per_edge as usize);
    Ok(FormFactorAnswer {
        from: cli_patch(&from),
        to: cli_patch(&to),
        analytic: result(f, ta, None),
        hemicube: result(h, th, None),
        montecarlo: result(m.form_factor, tm, Some(m.standard_error)),
        small_patch: result(small, 0.0, None),
        reciprocal: f * from.area() / to.area(),
        geometry: PairGeometry {
            r,
            phi_i_deg: cos_i.clamp(-1.0, 1.0).acos().to_degrees(),
            phi_j_deg: cos_j.clamp(-1.0, 1.0).acos().to_degrees(),
            area_i: from.area(),
            area_j: to.area(),
        },
        lines: lines(p, &from, &to, &nusselt),
        nusselt,
    })
}

/// The picture's camera: an orbit about the source's centre, from the front, above and to the
/// side, far enough to hold a target up to about 1.5 units away.
fn camera(view: &Orbit) -> Camera {
    let pivot = DVec3::new(0.1, 0.1, 0.5);
    let offset = DVec3::new(1.4, -2.6, 1.3);
    let turn = DMat3::from_rotation_z(view.yaw.to_radians())
        * DMat3::from_axis_angle(offset.cross(DVec3::Z).normalize(), -view.pitch.to_radians());
    Camera {
        position: (pivot + turn * offset / view.zoom.max(1e-3)).to_array(),
        look_at: pivot.to_array(),
        up: [0.0, 0.0, 1.0],
        fov_deg: 40.0,
        near: 1e-3,
    }
}

/// The geometry as lines in pixels: both patches, the hemisphere over the source's centre (its
/// rim and a few meridians), the target's outline on the hemisphere and on the disc below it,
/// rays from the centre to the outline's corners and drops from the hemisphere to the disc, the
/// normals, and the line between the centroids.
fn lines(p: &FormFactorRequest, from: &Patch, to: &Patch, n: &Nusselt) -> Vec<Polyline> {
    let proj = camera(&p.view).projection(p.width, p.height);
    let px = |w: DVec3| -> Option<[f32; 2]> {
        let v = proj.to_view(w.as_vec3());
        (v.z <= -proj.near).then(|| {
            let (x, y, _) = proj.to_screen(v);
            [x as f32, y as f32]
        })
    };
    let mut out = Vec::new();
    let mut push = |kind: &str, pts: Vec<DVec3>, closed: bool| {
        let points: Option<Vec<[f32; 2]>> = pts.into_iter().map(px).collect();
        if let Some(points) = points.filter(|p| p.len() >= 2) {
            out.push(Polyline {
                kind: kind.into(),
                points,
                closed,
            });
        }
    };
    push("source", from.vertices().as_slice().to_vec(), true);
    push("target", to.vertices().as_slice().to_vec(), true);
    let c = from.centroid();
    let (t1, nn) = (from.u.normalize(), from.normal());
    let t2 = nn.cross(t1);
    let radius = 0.5 * from.u.length().min(from.v.length());
    let local = |d: [f64; 3]| c + radius * (d[0] * t1 + d[1] * t2 + d[2] * nn);
    let circle = |k: usize, m: usize| {
        let a = 2.0 * PI * k as f64 / m as f64;
        [a.cos(), a.sin(), 0.0]
    };
    push(
        "hemisphere",
        (0..72).map(|k| local(circle(k, 72))).collect(),
        true,
    );
    for m in 0..4 {
        let phi = PI * m as f64 / 4.0;
        let arc = (0..=36)
            .map(|k| {
                let th = PI * k as f64 / 36.0;
                local([th.cos() * phi.cos(), th.cos() * phi.sin(), th.sin()])
            })
            .collect();
        push("hemisphere", arc, false);
    }
    push(
        "on-hemisphere",
        n.hemisphere.iter().map(|d| local(*d)).collect(),
        true,
    );
    push(
        "on-disc",
        n.disc.iter().map(|d| local([d[0], d[1], 0.0])).collect(),
        true,
    );
    let per_edge = (p.per_edge as usize).max(1);
    for d in n.hemisphere.iter().step_by(per_edge) {
        let on = local(*d);
        push("drop", vec![on, local([d[0], d[1], 0.0])], false);
    }
    let visible = analytic::Polygon::of(to).clip(c, nn);
    for v in visible.as_slice() {
        push("ray", vec![c, *v], false);
    }
    let len = 0.35 * from.u.length().max(from.v.length());
    push("normal", vec![c, c + len * nn], false);
    push(
        "normal",
        vec![to.centroid(), to.centroid() + len * to.normal()],
        false,
    );
    push("centres", vec![c, to.centroid()], false);
    out
}
