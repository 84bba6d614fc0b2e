//! The radiosity entries of the catalog (slides 70–96): the solved scene rendered through the
//! polygon renderer, the hemicube of one element, the matrix of a small scene; the stepped
//! solve, the solvers step by step, the form factor of two placed patches, picking an element
//! and hierarchical radiosity's links.
//!
//! What is expensive stays in the session: the form-factor matrix of a geometry (shared by every
//! solver of it), each problem's solve and its steps. So moving the camera, changing the display
//! or stepping through a trace renders without solving again.

mod form_factor;
mod hemicube;
mod matrix;
mod problem;
mod steps;
#[cfg(test)]
mod tests;
mod view;

pub use form_factor::{
    FormFactorAnswer, FormFactorRequest, MethodResult, PairGeometry, PlacedPatch, Polyline,
};
pub use hemicube::{FormFactorShare, HemicubeRequest, HemicubeStatsView};
pub use matrix::{MatrixRequest, MatrixStats};
pub use problem::{FormFactorKind, Problem, RadiosityScene, SolveProgress, SolveSummary};
pub use steps::{ConvergencePoint, StepRecord, StepsTrace, MAX_STEPS};
pub use view::{Interpolation, Orbit};

use super::scenes::{renderer_for, stats_value};
use super::traces::pixel_fields;
use super::{Rendered, SceneEntry, Screen, Session, TraceEntry};
use crate::error::Error;
use crate::radiosity::display::{display_mesh, DisplayMesh};
use crate::radiosity::run::SolverKind;
use crate::radiosity::scene::Rgb;
use crate::raster::Stats;
use crate::spec::{choice, field, integer, number, object, optional, Kind, Params};
use glam::Vec3;
use serde::{Deserialize, Serialize};
use std::rc::Rc;

pub(super) fn scenes() -> Vec<SceneEntry> {
    vec![
        SceneEntry::new::<RadiosityView>(
            "radiosity-scene",
            "a solved radiosity scene (the Cornell box, the furnace) through the polygon renderer: vertex radiosities Gouraud-interpolated or one value per element, the element mesh, the state after a solver's step",
            &["image"],
            true,
            radiosity_scene,
        ),
        SceneEntry::new::<HemicubeRequest>(
            "hemicube",
            "the hemicube of one element unfolded: the item buffer in patch colours and the delta form factors as a heat map, with the row F_ij",
            &["items", "deltas"],
            false,
            hemicube_scene,
        ),
        SceneEntry::new::<MatrixRequest>(
            "radiosity-matrix",
            "the matrix I − ρF of a small scene for one channel, with E, ρ and the solution B",
            &["matrix"],
            false,
            matrix_scene,
        ),
    ]
}

pub(super) fn traces() -> Vec<TraceEntry> {
    vec![
        TraceEntry::new::<SolveRequest, _>(
            "radiosity-solve",
            "the solve of a radiosity problem, advanced by a time budget per request (form-factor rows, shots): progress, then what it did",
            |s, p: SolveRequest| problem::advance(s, &p.solve, p.budget_ms * 1e-3),
        ),
        TraceEntry::new::<Problem, _>(
            "radiosity-steps",
            "a solver step by step (sweeps, shots, bounces) with every step's error against the direct solution and its time",
            |s, p: Problem| Ok(steps::steps(s, &p)?.trace.clone()),
        ),
        TraceEntry::new::<FormFactorRequest, _>(
            "form-factor",
            "the form factor of two placed patches: analytic, hemicube and Monte Carlo with errors and times, the small-patch formula, the Nusselt projection, the geometry as lines",
            |s, p: FormFactorRequest| form_factor::form_factor(s, &p),
        ),
        TraceEntry::new::<PickRequest, _>(
            "radiosity-pick",
            "query: the element under a pixel of the radiosity scene's picture",
            pick,
        ),
        TraceEntry::new::<LinksRequest, _>(
            "radiosity-links",
            "hierarchical radiosity's links as lines on the radiosity scene's picture",
            links,
        ),
    ]
}

/// A problem's check inside a request: its errors name the field under `solve`.
fn nested(r: Result<(), Error>) -> Result<(), Error> {
    r.map_err(|e| crate::radiosity::form_factor::prefix("solve", e))
}

/// What the picture shows of each element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Shown {
    /// The radiosity `B`.
    #[default]
    Radiosity,
    /// Progressive refinement's unshot radiosity `ΔB` after a step.
    Unshot,
    /// The reflectances `ρ` (and the emitters' colour): the scene before any solve.
    Reflectance,
}

/// The parameters of `radiosity-scene`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct RadiosityView {
    pub solve: Problem,
    pub view: Orbit,
    pub show: Shown,
    pub interpolation: Interpolation,
    /// Draw the element mesh.
    pub mesh: bool,
    /// Display value `(exposure · B)^(1/2.2)`.
    pub exposure: f64,
    /// The state after this step of the solver's trace (`radiosity-steps`), instead of the
    /// solution.
    pub step: Option<u32>,
    /// With a shooting step: show `B + ρ·ambient`, the unshot light as an ambient term.
    pub ambient: bool,
    /// Outline this element (a shooting step outlines its shooter when none is given).
    pub highlight: Option<u32>,
}

impl Default for RadiosityView {
    fn default() -> Self {
        RadiosityView {
            solve: Problem::default(),
            view: Orbit::default(),
            show: Shown::Radiosity,
            interpolation: Interpolation::Gouraud,
            mesh: false,
            exposure: 1.0,
            step: None,
            ambient: false,
            highlight: None,
        }
    }
}

impl Params for RadiosityView {
    fn spec() -> Kind {
        object(vec![
            field("solve", Problem::spec()),
            field("view", Orbit::spec()),
            field("show", choice(&["radiosity", "unshot", "reflectance"])),
            field("interpolation", choice(&["gouraud", "flat"])),
            field("mesh", Kind::Boolean),
            field("exposure", number(0.01, 100.0)),
            field("step", optional(integer(0, MAX_STEPS as u64))),
            field("ambient", Kind::Boolean),
            field("highlight", optional(integer(0, 100_000))),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        nested(self.solve.check())?;
        if self.show == Shown::Unshot && self.step.is_none() {
            return Err(Error::param(
                "show",
                "the unshot radiosity belongs to a shooting step: give a step",
            ));
        }
        Ok(())
    }
}

/// What one render of `radiosity-scene` shows and did.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct RadiositySceneStats {
    pub elements: u64,
    pub triangles: u64,
    pub show: Shown,
    /// The solve behind the picture (none for a step or the reflectances).
    pub summary: Option<SolveSummary>,
    /// The step shown.
    pub step: Option<StepRecord>,
    pub highlight: Option<u32>,
    /// The largest radiosity shown, per channel.
    pub max: Rgb,
    pub work: Stats,
}

/// The element mesh of the problem's subdivision with `values` per element (their vertex
/// averages per surface for Gouraud).
fn element_mesh(
    p: &Problem,
    values: impl Fn(&crate::radiosity::Element) -> Rgb,
) -> Result<DisplayMesh, Error> {
    let scene = p.scene()?;
    let elements = scene.elements(p.subdivide)?;
    let surface = problem::surfaces_of(&scene, &elements);
    let patches: Vec<_> = elements.elements.iter().map(|e| e.patch).collect();
    let v: Vec<Rgb> = elements.elements.iter().map(values).collect();
    Ok(display_mesh(&patches, &surface, &v))
}

/// The reflectances, and each emitter's colour at full brightness.
fn reflectance(e: &crate::radiosity::Element) -> Rgb {
    let m = e.emission.iter().copied().fold(0.0f64, f64::max);
    if m > 0.0 {
        e.emission.map(|x| x / m)
    } else {
        e.rho
    }
}

fn radiosity_scene(
    session: &mut Session,
    p: RadiosityView,
    screen: &Screen,
) -> Result<Rendered, Error> {
    crate::spec::validate(&p)?;
    let scene = p.solve.scene()?;
    let camera = view::camera(p.solve.scene, &scene, &p.view);
    let mut exposure = p.exposure;
    let (mut summary, mut step, mut highlight) = (None, None, p.highlight.map(|h| h as usize));
    let (mesh, element): (Rc<DisplayMesh>, Vec<Rgb>) = match (p.show, p.step) {
        (Shown::Reflectance, _) => {
            exposure = 1.0;
            let key = p.solve.key("reflectance-mesh");
            let m = session.cached(&key, || element_mesh(&p.solve, reflectance))?;
            let elements = scene.elements(p.solve.subdivide)?;
            (m, elements.elements.iter().map(reflectance).collect())
        }
        (shown, Some(k)) => {
            let s = steps::steps(session, &p.solve)?;
            let Some(state) = s.states.get(k as usize) else {
                return Err(Error::param(
                    "step",
                    format!("this trace has steps 0 ..= {}, got {k}", s.states.len() - 1),
                ));
            };
            let b: Vec<Rgb> = match (shown, &state.unshot) {
                (Shown::Unshot, Some(u)) => u.clone(),
                (Shown::Unshot, None) => {
                    return Err(Error::param(
                        "show",
                        format!(
                            "only shooting steps have an unshot radiosity, not {}",
                            s.trace.solver
                        ),
                    ))
                }
                _ if p.ambient => state
                    .b
                    .iter()
                    .zip(&s.rho)
                    .map(|(b, r)| [0, 1, 2].map(|c| b[c] + r[c] * state.ambient[c]))
                    .collect(),
                _ => state.b.clone(),
            };
            step = s.trace.steps.get(k as usize).cloned();
            highlight = highlight.or(state.shooter);
            (Rc::new(display_mesh(&s.patches, &s.surface, &b)), b)
        }
        (_, None) => {
            let solved = problem::solved(session, &p.solve)?;
            summary = Some(problem::summary(&solved));
            let key = p.solve.key("display-mesh");
            let m = session.cached(&key, || Ok(solved.run.display_mesh()))?;
            let run = &solved.run;
            let b = run
                .solution
                .display
                .clone()
                .unwrap_or_else(|| run.solution.b.clone());
            (m, b)
        }
    };
    let vertex: Vec<Vec3> = mesh
        .vertex_rgb
        .iter()
        .map(|c| view::tone([c[0] as f64, c[1] as f64, c[2] as f64], exposure))
        .collect();
    let element_colours: Vec<Vec3> = element.iter().map(|b| view::tone(*b, exposure)).collect();
    let interpolation = if p.show == Shown::Reflectance {
        Interpolation::Flat
    } else {
        p.interpolation
    };
    let renderer = renderer_for(session, screen)?;
    let mut r = renderer.borrow_mut();
    let lines = view::Lines {
        mesh: p.mesh,
        highlight,
    };
    let work = view::draw(
        &mut r,
        &mesh,
        &vertex,
        &element_colours,
        interpolation,
        lines,
        &camera,
    )?;
    let max = element
        .iter()
        .fold([0.0f64; 3], |m, b| [0, 1, 2].map(|c| m[c].max(b[c])));
    Ok(Rendered {
        images: vec![r.to_image()],
        stats: stats_value(&RadiositySceneStats {
            elements: element.len() as u64,
            triangles: mesh.triangles.len() as u64,
            show: p.show,
            summary,
            step,
            highlight: highlight.map(|h| h as u32),
            max,
            work,
        })?,
    })
}

/// The parameters of `radiosity-solve`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct SolveRequest {
    pub solve: Problem,
    /// Work per request, in milliseconds.
    pub budget_ms: f64,
}

impl Default for SolveRequest {
    fn default() -> Self {
        SolveRequest {
            solve: Problem::default(),
            budget_ms: 40.0,
        }
    }
}

impl Params for SolveRequest {
    fn spec() -> Kind {
        object(vec![
            field("solve", Problem::spec()),
            field("budget_ms", number(1.0, 600_000.0)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        nested(self.solve.check())
    }
}

fn hemicube_scene(_: &mut Session, p: HemicubeRequest, screen: &Screen) -> Result<Rendered, Error> {
    let rows = screen.rows()?;
    let scene = p.solve.scene()?;
    let elements = scene.elements(p.solve.subdivide)?;
    let v = hemicube::render_view(&elements, &p)?;
    let surface = problem::surfaces_of(&scene, &elements);
    let [items, deltas] = hemicube::pictures(&surface, &v, screen.width, screen.height, rows);
    Ok(Rendered {
        images: vec![items, deltas],
        stats: stats_value(&hemicube::stats(&scene, &elements, &p, &v))?,
    })
}

fn matrix_scene(_: &mut Session, p: MatrixRequest, screen: &Screen) -> Result<Rendered, Error> {
    let rows = screen.rows()?;
    let m = matrix::matrix(&p)?;
    Ok(Rendered {
        images: vec![matrix::picture(&m, screen.width, screen.height, rows)],
        stats: stats_value(&m)?,
    })
}

/// The parameters of the `radiosity-pick` query: the scene's elements seen along `view` on a
/// `width × height` picture, and the pixel `(x, y)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct PickRequest {
    pub solve: Problem,
    pub view: Orbit,
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
}

impl Default for PickRequest {
    fn default() -> Self {
        PickRequest {
            solve: Problem::default(),
            view: Orbit::default(),
            width: 256,
            height: 256,
            x: 128.0,
            y: 200.0,
        }
    }
}

impl Params for PickRequest {
    fn spec() -> Kind {
        let mut f = vec![
            field("solve", Problem::spec()),
            field("view", Orbit::spec()),
        ];
        f.extend(pixel_fields());
        object(f)
    }

    fn check(&self) -> Result<(), Error> {
        nested(self.solve.check())
    }
}

/// The element under a pixel.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct PickAnswer {
    pub element: Option<u32>,
    pub surface: Option<String>,
    pub elements: u64,
}

fn pick(session: &mut Session, p: PickRequest) -> Result<PickAnswer, Error> {
    let scene = p.solve.scene()?;
    let key = p.solve.key("reflectance-mesh");
    let mesh = session.cached(&key, || element_mesh(&p.solve, reflectance))?;
    let camera = view::camera(p.solve.scene, &scene, &p.view);
    let (x, y) = (p.x.floor(), p.y.floor());
    let inside = x >= 0.0 && y >= 0.0 && x < p.width as f64 && y < p.height as f64;
    let hit = if inside {
        view::pick(&mesh, &camera, p.width, p.height, x as u32, y as u32)?
    } else {
        None
    };
    let elements = scene.elements(p.solve.subdivide)?;
    Ok(PickAnswer {
        element: hit.map(|e| e as u32),
        surface: hit.map(|e| scene.patches[elements.elements[e].source].name.clone()),
        elements: elements.len() as u64,
    })
}

/// The parameters of `radiosity-links`: hierarchical radiosity of `solve` (its solver must be
/// `hierarchical`) seen along `view`, the links of `receiver` (a surface name; all when empty),
/// at most `max_links` of the strongest.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct LinksRequest {
    pub solve: Problem,
    pub view: Orbit,
    pub width: u32,
    pub height: u32,
    pub receiver: String,
    pub max_links: u32,
}

impl Default for LinksRequest {
    fn default() -> Self {
        LinksRequest {
            solve: Problem {
                solver: SolverKind::Hierarchical,
                epsilon: 0.05,
                ..Problem::default()
            },
            view: Orbit::default(),
            width: 256,
            height: 256,
            receiver: "floor".into(),
            max_links: 600,
        }
    }
}

impl Params for LinksRequest {
    fn spec() -> Kind {
        let side = crate::image::MAX_SIDE as u64;
        object(vec![
            field("solve", Problem::spec()),
            field("view", Orbit::spec()),
            field("width", integer(1, side)),
            field("height", integer(1, side)),
            field("receiver", Kind::Text { max_len: 40 }),
            field("max_links", integer(1, 100_000)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        nested(self.solve.check())?;
        if self.solve.solver != SolverKind::Hierarchical {
            return Err(Error::param(
                "solve.solver",
                format!(
                    "links belong to hierarchical radiosity, not {}",
                    self.solve.solver.name()
                ),
            ));
        }
        Ok(())
    }
}

/// One link as a line on the picture.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct LinkLine {
    pub from: [f32; 2],
    pub to: [f32; 2],
    /// The deeper of the two nodes' levels (0: a whole scene patch).
    pub level: u32,
    pub form_factor: f64,
}

/// What `radiosity-links` returns.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct LinksAnswer {
    pub lines: Vec<LinkLine>,
    /// Links of the receiver, and of the whole hierarchy.
    pub receiver_links: u64,
    pub links: u64,
    pub leaves: u64,
    /// The `leaves²` interactions a uniform mesh of the same leaves would need.
    pub uniform_interactions: u64,
    /// The scene's surfaces (the receivers to choose from).
    pub surfaces: Vec<String>,
}

fn links(session: &mut Session, p: LinksRequest) -> Result<LinksAnswer, Error> {
    let solved = problem::solved(session, &p.solve)?;
    let run = &solved.run;
    let scene = p.solve.scene()?;
    let proj = view::camera(p.solve.scene, &scene, &p.view).projection(p.width, p.height);
    let px = |w: [f64; 3]| {
        let v = proj.to_view(glam::DVec3::from_array(w).as_vec3());
        (v.z <= -proj.near).then(|| {
            let (x, y, _) = proj.to_screen(v);
            [x as f32, y as f32]
        })
    };
    let all = run.links.as_deref().unwrap_or(&[]);
    // A link's receiver belongs to the surface whose leaves hold its centroid.
    let on_receiver = |l: &crate::radiosity::run::LinkView| {
        p.receiver.is_empty() || {
            let c = glam::DVec3::from_array(l.receiver);
            scene.patches.iter().any(|sp| {
                sp.name == p.receiver && {
                    let q = &sp.patch;
                    q.normal().dot(c - q.origin).abs() <= 1e-6 * q.u.length().max(q.v.length())
                        && q.parameters(c)
                            .is_some_and(|(a, b)| q.contains_parameters(a, b))
                }
            })
        }
    };
    let mut chosen: Vec<_> = all.iter().filter(|l| on_receiver(l)).collect();
    let receiver_links = chosen.len() as u64;
    chosen.sort_by(|a, b| b.form_factor.total_cmp(&a.form_factor));
    let lines = chosen
        .iter()
        .take(p.max_links as usize)
        .filter_map(|l| {
            Some(LinkLine {
                from: px(l.source)?,
                to: px(l.receiver)?,
                level: l.receiver_level.max(l.source_level),
                form_factor: l.form_factor,
            })
        })
        .collect();
    let h = run.hierarchy.unwrap_or_default();
    Ok(LinksAnswer {
        lines,
        receiver_links,
        links: h.links,
        leaves: h.leaves,
        uniform_interactions: h.uniform_interactions,
        surfaces: scene.surface_names(),
    })
}
