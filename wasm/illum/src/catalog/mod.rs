//! The catalog: every scene, trace and experiment that the front end and the CLI can ask for,
//! named once, with its typed parameters (their spec and defaults) and the one function that
//! runs it. The browser bindings and the CLI are two thin faces of it: adding a scene is one
//! entry here, and a number seen in a widget is reproduced with
//! `illum render --scene NAME --params JSON` or `illum trace --name NAME --params JSON`.
//!
//! Requests run in a [`Session`], which keeps what is expensive to build (meshes, experiment
//! references) between requests, so dragging a light does not rebuild the teapot.

mod accel;
mod detail;
mod illumination;
mod intersect;
mod mapping;
mod mapping_chain;
mod mapping_figures;
mod mapping_horizon;
mod mapping_presets;
mod mapping_probes;
mod radiosity;
mod scenes;
mod session;
mod trace;
mod traces;

pub use accel::{AccelCompare, Pick, Raycast, RaycastStats, RaycastWork};
pub use detail::{
    BumpRepresentation, RepresentationAnswer, RepresentationProbe, RepresentationStats,
};
pub use illumination::*;
pub use intersect::{
    InsideOutside, InsideOutsideRequest, LeakView, PolyhedronKind, PolyhedronScene,
    PolyhedronStats, PrecisionImage, PrecisionStats, PrecisionWork, SurfaceKind, Surfaces,
    SurfacesStats,
};
pub use mapping::{
    BumpBackSide, BumpCoin, BumpGrazing, BumpGrid, BumpShadows, BumpSilhouette, BumpSphere,
    BumpStrawberry, Envmap, MappingScene, MappingStats, MultiAnnotations, MultiBump,
    MultiBumpEnvTexture, MultiDirt, MultiLightMap, SolidScene, TextureSamples, TexturedWork,
};
pub use mapping_chain::{ChainStats, Look, ScanStats, TextureChain, TextureCylinder, TextureScan};
pub use mapping_figures::{
    BumpMapStats, BumpMaps, DisplacementCompare, DisplacementStats, EnvmapImage,
    FilterCompareStats, FilterMethodStats, ProceduralSlice, SideStats, SurfaceDetail, SurfaceStats,
    TextureFilter,
};
pub use mapping_horizon::HorizonAnswer;
pub use mapping_probes::{
    BumpAnswer, BumpProbe, ChainAnswer, ChainProbe, CylinderAnswer, CylinderProbe, EnvmapAnswer,
    EnvmapProbe, FootprintAnswer, FootprintProbe, ImageCheck, ImageInfo, Space,
};
pub use radiosity::{
    ConvergencePoint, FormFactorAnswer, FormFactorKind, FormFactorRequest, FormFactorShare,
    HemicubeRequest, HemicubeStatsView, Interpolation, LinkLine, LinksAnswer, LinksRequest,
    MatrixRequest, MatrixStats, MethodResult, Orbit, PairGeometry, PickAnswer, PickRequest,
    PlacedPatch, Polyline, Problem, RadiosityScene, RadiositySceneStats, RadiosityView, Shown,
    SolveProgress, SolveRequest, SolveSummary, StepRecord, StepsTrace,
};
pub use scenes::{
    CompareStats, MethodStats, PolygonStats, SceneFile, SceneFileStats, ShadingCompare,
};
pub use session::{CacheUse, ExperimentStep, Session};
pub use trace::{
    renderer_for, GlobalIllumination, GlobalStats, GlobalWork, LightDrag, LightMoved, RayTrace,
    RayTraceStats, RayTreeAnswer, RayTreeRequest,
};
pub use traces::{
    GouraudRequest, HighlightLight, LambertLight, LightAnswer, MeshData, NormalsRequest,
    ProfileRequest, TessellationRequest,
};

use crate::error::Error;
use crate::image::{RgbaImage, Rows};
use crate::spec::{self, Kind, Params};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::sync::OnceLock;

/// The screen a scene is rendered on, and the band of its rows this request renders (all of
/// them when `rows` is absent).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, ts_rs::TS)]
pub struct Screen {
    pub width: u32,
    pub height: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rows: Option<Rows>,
}

impl Screen {
    pub fn new(width: u32, height: u32) -> Screen {
        Screen {
            width,
            height,
            rows: None,
        }
    }

    /// The band to render (checked against the height).
    pub fn rows(&self) -> Result<Rows, Error> {
        crate::image::check_size(self.width, self.height)?;
        let rows = self.rows.unwrap_or(Rows::all(self.height));
        rows.check(self.height)?;
        Ok(rows)
    }
}

/// What a scene request gives back: its images (of the band rendered), in the order the entry
/// documents, and its stats. For an entry that renders in bands, the numbers under `work` in the
/// stats add up over the bands of a frame and everything else is the same in every band.
#[derive(Debug, Clone, PartialEq)]
pub struct Rendered {
    pub images: Vec<RgbaImage>,
    pub stats: Value,
}

type SceneRun = dyn Fn(&mut Session, Value, &Screen) -> Result<Rendered, Error> + Send + Sync;
type TraceRun = dyn Fn(&mut Session, Value) -> Result<Value, Error> + Send + Sync;

/// One scene of the catalog.
pub struct SceneEntry {
    pub name: &'static str,
    pub about: &'static str,
    /// The images a render returns, by name, in order.
    pub images: &'static [&'static str],
    /// Whether the scene renders bands of rows (so a frame can be split across workers and a
    /// newer request can preempt between bands).
    pub bands: bool,
    pub spec: Kind,
    pub defaults: Value,
    /// Fields fixed by this entry (an alias of another scene with some fields set).
    pub fixed: Value,
    sanitize: Box<Sanitize>,
    run: Box<SceneRun>,
}

type Sanitize = dyn Fn(&Value) -> spec::Sanitized<Value> + Send + Sync;

/// One step trace of the catalog: an algorithm run with its steps recorded.
pub struct TraceEntry {
    pub name: &'static str,
    pub about: &'static str,
    pub spec: Kind,
    pub defaults: Value,
    sanitize: fn(&Value) -> spec::Sanitized<Value>,
    run: Box<TraceRun>,
}

/// One error-against-run-time experiment of the catalog (see [`crate::measure`]).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct ExperimentInfo {
    pub name: String,
    pub knob: String,
    pub reference: String,
    pub settings: Vec<f64>,
}

pub struct Catalog {
    pub scenes: Vec<SceneEntry>,
    pub traces: Vec<TraceEntry>,
    pub experiments: Vec<ExperimentInfo>,
}

fn sanitize_as<P: Params>(raw: &Value) -> spec::Sanitized<Value> {
    let s = spec::sanitize::<P>(raw);
    spec::Sanitized {
        value: serde_json::to_value(&s.value).unwrap_or(Value::Null),
        problems: s.problems,
    }
}

impl SceneEntry {
    /// An entry whose parameters are `P`, rendered by `run`.
    pub fn new<P: Params + 'static>(
        name: &'static str,
        about: &'static str,
        images: &'static [&'static str],
        bands: bool,
        run: fn(&mut Session, P, &Screen) -> Result<Rendered, Error>,
    ) -> SceneEntry {
        SceneEntry {
            name,
            about,
            images,
            bands,
            spec: P::spec(),
            defaults: serde_json::to_value(P::default()).unwrap_or(Value::Null),
            fixed: Value::Object(Default::default()),
            sanitize: Box::new(sanitize_as::<P>),
            run: Box::new(move |session, value, screen| {
                run(session, spec::from_value(name, value)?, screen)
            }),
        }
    }

    /// The entry with other defaults (a preset: a built-in scene for the same parameters). A
    /// request's top-level fields replace the preset's; absent ones keep it, and a link's state
    /// is restored onto it.
    pub fn presetting<P: Params + 'static>(self, preset: P) -> SceneEntry {
        let defaults = serde_json::to_value(preset).unwrap_or(Value::Null);
        let inner = self.run;
        let (d, s) = (defaults.clone(), defaults.clone());
        SceneEntry {
            defaults,
            sanitize: Box::new(move |raw| {
                let out = spec::sanitize_from::<P>(&s, raw);
                spec::Sanitized {
                    value: serde_json::to_value(&out.value).unwrap_or(Value::Null),
                    problems: out.problems,
                }
            }),
            run: Box::new(move |session, value, screen| {
                let mut full = d.clone();
                merge(&mut full, &value);
                inner(session, full, screen)
            }),
            ..self
        }
    }

    /// The entry with some fields fixed (an alias of another scene: `teapot` is the polygon
    /// scene with `mesh: teapot`): a fixed field may be given, but only with its fixed value.
    pub fn fixing(self, fixed: Value) -> SceneEntry {
        let mut defaults = self.defaults;
        merge(&mut defaults, &fixed);
        let (name, inner, f) = (self.name, self.run, fixed.clone());
        SceneEntry {
            defaults,
            fixed,
            run: Box::new(move |session, mut value, screen| {
                if let (Value::Object(given), Value::Object(f)) = (&value, &f) {
                    for (k, want) in f {
                        if given.get(k).is_some_and(|v| v != want) {
                            return Err(Error::param(
                                k.as_str(),
                                format!("must be {want} for the scene {name}"),
                            ));
                        }
                    }
                }
                merge(&mut value, &f);
                inner(session, value, screen)
            }),
            ..self
        }
    }

    /// Renders the scene with its parameters as JSON (`{}` for the defaults).
    pub fn render(
        &self,
        session: &mut Session,
        params: Value,
        screen: &Screen,
    ) -> Result<Rendered, Error> {
        (self.run)(session, params, screen)
    }
}

impl TraceEntry {
    pub fn new<P: Params + 'static, T: Serialize + 'static>(
        name: &'static str,
        about: &'static str,
        run: fn(&mut Session, P) -> Result<T, Error>,
    ) -> TraceEntry {
        TraceEntry {
            name,
            about,
            spec: P::spec(),
            defaults: serde_json::to_value(P::default()).unwrap_or(Value::Null),
            sanitize: sanitize_as::<P>,
            run: Box::new(move |session, value| {
                let out = run(session, spec::from_value(name, value)?)?;
                serde_json::to_value(out).map_err(|e| Error::Invalid(e.to_string()))
            }),
        }
    }
}

/// Sets the fields of `fixed` in `value` (both objects).
fn merge(value: &mut Value, fixed: &Value) {
    if let (Value::Object(v), Value::Object(f)) = (value, fixed) {
        for (k, x) in f {
            v.insert(k.clone(), x.clone());
        }
    }
}

/// The catalog, built once.
pub fn catalog() -> &'static Catalog {
    static CATALOG: OnceLock<Catalog> = OnceLock::new();
    CATALOG.get_or_init(|| {
        let mut scenes = scenes::all();
        let mut traces = traces::all();
        scenes.extend(trace::scenes());
        traces.extend(trace::traces());
        scenes.extend(accel::scenes());
        traces.extend(accel::traces());
        scenes.extend(radiosity::scenes());
        traces.extend(radiosity::traces());
        scenes.extend(illumination::scenes());
        traces.extend(illumination::traces());
        scenes.extend(mapping::scenes());
        traces.extend(mapping::traces());
        scenes.extend(detail::scenes());
        traces.extend(detail::traces());
        Catalog {
            scenes,
            traces,
            experiments: crate::measure::experiments::all()
                .into_iter()
                .map(|e| ExperimentInfo {
                    name: e.name,
                    knob: e.knob,
                    reference: e.reference,
                    settings: e.settings,
                })
                .collect(),
        }
    })
}

fn unknown(kind: &str, name: &str, known: Vec<&str>) -> Error {
    Error::Invalid(format!(
        "unknown {kind} '{}' (known: {})",
        name.chars().take(60).collect::<String>(),
        known.join(", ")
    ))
}

impl Catalog {
    pub fn scene(&self, name: &str) -> Result<&SceneEntry, Error> {
        self.scenes
            .iter()
            .find(|s| s.name == name)
            .ok_or_else(|| unknown("scene", name, self.scenes.iter().map(|s| s.name).collect()))
    }

    pub fn trace(&self, name: &str) -> Result<&TraceEntry, Error> {
        self.traces
            .iter()
            .find(|s| s.name == name)
            .ok_or_else(|| unknown("trace", name, self.traces.iter().map(|s| s.name).collect()))
    }

    /// A link's state for entry `name` (a scene or a trace) restored field by field: what the
    /// core accepts is kept, the rest falls back to the defaults and is named (see
    /// [`spec::sanitize`]). Fixed fields of an alias always take their fixed value.
    pub fn sanitize(&self, name: &str, raw: &Value) -> Result<spec::Sanitized<Value>, Error> {
        if let Ok(s) = self.scene(name) {
            let mut out = (s.sanitize)(raw);
            merge(&mut out.value, &s.fixed);
            return Ok(out);
        }
        Ok((self.trace(name)?.sanitize)(raw))
    }

    /// The listing of `illum catalog --json` and of the front end's generated catalog: every
    /// entry's name, what it is, its defaults and the spec of its parameters.
    pub fn listing(&self) -> Listing {
        Listing {
            scenes: self
                .scenes
                .iter()
                .map(|s| EntryInfo {
                    name: s.name.into(),
                    about: s.about.into(),
                    defaults: s.defaults.clone(),
                    spec: s.spec.clone(),
                    images: s.images.iter().map(|x| x.to_string()).collect(),
                    bands: s.bands,
                })
                .collect(),
            traces: self
                .traces
                .iter()
                .map(|t| EntryInfo {
                    name: t.name.into(),
                    about: t.about.into(),
                    defaults: t.defaults.clone(),
                    spec: t.spec.clone(),
                    images: Vec::new(),
                    bands: false,
                })
                .collect(),
            experiments: self.experiments.clone(),
        }
    }
}

/// One entry of the listing.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct EntryInfo {
    pub name: String,
    pub about: String,
    #[ts(type = "Record<string, unknown>")]
    pub defaults: Value,
    pub spec: Kind,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub images: Vec<String>,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub bands: bool,
}

/// The whole catalog as data.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Listing {
    pub scenes: Vec<EntryInfo>,
    pub traces: Vec<EntryInfo>,
    pub experiments: Vec<ExperimentInfo>,
}

#[cfg(test)]
mod tests;
