//! One call from a scene to its radiosity solution: subdivide, compute form factors (unless the
//! solver needs none), solve, and summarize per element and per named surface. The CLI's
//! `illum radiosity` and (later) the catalog call this.

use super::display::{display_mesh, DisplayMesh};
use super::form_factor::{self, FormFactorStats, Method};
use super::hierarchical::{self, HierarchicalOptions, HierarchicalStats, Link};
use super::patch::Patch;
use super::scene::{Rgb, Scene};
use super::solve::{direct, gauss_seidel, jacobi, progressive, Solution, SolveOptions, System};
use super::stochastic::{self, StochasticOptions};
use crate::error::Error;
use serde::{Deserialize, Serialize};

/// The solvers, as the CLI and the JSON parameters name them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "kebab-case")]
pub enum SolverKind {
    Direct,
    Jacobi,
    GaussSeidel,
    #[default]
    Progressive,
    Hierarchical,
    Stochastic,
}

impl SolverKind {
    pub const ALL: [SolverKind; 6] = [
        SolverKind::Direct,
        SolverKind::Jacobi,
        SolverKind::GaussSeidel,
        SolverKind::Progressive,
        SolverKind::Hierarchical,
        SolverKind::Stochastic,
    ];

    pub fn name(self) -> &'static str {
        match self {
            SolverKind::Direct => "direct",
            SolverKind::Jacobi => "jacobi",
            SolverKind::GaussSeidel => "gauss-seidel",
            SolverKind::Progressive => "progressive",
            SolverKind::Hierarchical => "hierarchical",
            SolverKind::Stochastic => "stochastic",
        }
    }

    pub fn from_name(name: &str) -> Result<SolverKind, Error> {
        SolverKind::ALL.into_iter().find(|s| s.name() == name).ok_or_else(|| {
            Error::param("solver", format!("unknown solver '{name}' (known: direct, jacobi, gauss-seidel, progressive, hierarchical, stochastic)"))
        })
    }
}

/// Everything a solve needs besides the scene.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// Each scene patch into `subdivide × subdivide` elements (not used by hierarchical, which
    /// refines by its oracle).
    pub subdivide: u32,
    pub solver: SolverKind,
    pub form_factors: Method,
    pub solve: SolveOptions,
    pub hierarchical: HierarchicalOptions,
    pub stochastic: StochasticOptions,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            subdivide: 4,
            solver: SolverKind::default(),
            form_factors: Method::default(),
            solve: SolveOptions::default(),
            hierarchical: HierarchicalOptions::default(),
            stochastic: StochasticOptions::default(),
        }
    }
}

/// The area-averaged radiosity of one named surface.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SurfaceRadiosity {
    pub name: String,
    pub area: f64,
    pub radiosity: Rgb,
}

/// A solved scene: its elements (or hierarchical leaves) with their radiosities.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Run {
    pub patches: Vec<Patch>,
    /// Index into `surface_names` of each element.
    pub surface: Vec<usize>,
    pub surface_names: Vec<String>,
    pub area: Vec<f64>,
    pub solution: Solution,
    pub form_factors: Option<FormFactorStats>,
    /// Why no form-factor matrix was computed, when none was.
    pub form_factors_skipped: Option<String>,
    pub hierarchy: Option<HierarchicalStats>,
    /// Hierarchical links (receiver and source as element centroids), for the aspects widget.
    pub links: Option<Vec<LinkView>>,
}

/// A hierarchical link as drawn over the scene.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LinkView {
    pub receiver: [f64; 3],
    pub source: [f64; 3],
    pub receiver_level: u32,
    pub source_level: u32,
    pub form_factor: f64,
}

/// The `min`, `max` and area-weighted `mean` of the elements' radiosity, each channel counted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Summary {
    pub min: f64,
    pub max: f64,
    pub mean: f64,
}

impl Run {
    /// The area-averaged radiosity per named surface, in the order of first appearance.
    pub fn surfaces(&self) -> Vec<SurfaceRadiosity> {
        let mut out: Vec<SurfaceRadiosity> = self
            .surface_names
            .iter()
            .map(|n| SurfaceRadiosity {
                name: n.clone(),
                area: 0.0,
                radiosity: [0.0; 3],
            })
            .collect();
        for ((&s, &a), b) in self.surface.iter().zip(&self.area).zip(&self.solution.b) {
            out[s].area += a;
            for (r, x) in out[s].radiosity.iter_mut().zip(b) {
                *r += a * x;
            }
        }
        for s in &mut out {
            if s.area > 0.0 {
                s.radiosity = s.radiosity.map(|x| x / s.area);
            }
        }
        out
    }

    pub fn summary(&self) -> Summary {
        let all = self.solution.b.iter().flat_map(|b| b.iter().copied());
        let min = all.clone().fold(f64::INFINITY, f64::min);
        let max = all.fold(0.0f64, f64::max);
        let total: f64 = self.area.iter().sum();
        let mean = if total > 0.0 {
            self.solution
                .b
                .iter()
                .zip(&self.area)
                .map(|(b, a)| a * (b[0] + b[1] + b[2]) / 3.0)
                .sum::<f64>()
                / total
        } else {
            0.0
        };
        Summary {
            min: if min.is_finite() { min } else { 0.0 },
            max,
            mean,
        }
    }

    /// The Gouraud display mesh (vertex radiosities averaged within each surface); progressive
    /// refinement's ambient-corrected values when present.
    pub fn display_mesh(&self) -> DisplayMesh {
        let b = self.solution.display.as_ref().unwrap_or(&self.solution.b);
        display_mesh(&self.patches, &self.surface, b)
    }
}

/// Solves `scene` with `params`. Errors name the offending field (`subdivide`,
/// `form_factors.resolution`, `tolerance`, …) or say why the system is singular.
pub fn run(scene: &Scene, params: &Params) -> Result<Run, Error> {
    scene.validate()?;
    params.form_factors.validate()?;
    params.solve.validate()?;
    let names = scene.surface_names();
    let name_index = |k: usize| {
        names
            .iter()
            .position(|n| *n == scene.patches[k].name)
            .unwrap_or(0)
    };
    if params.solver == SolverKind::Hierarchical {
        let (solution, h) = hierarchical::solve(scene, &params.solve, &params.hierarchical)?;
        let leaves = h.leaves();
        let links = h.links.iter().map(|l: &Link| LinkView {
            receiver: h.nodes[l.receiver].patch.centroid().to_array(),
            source: h.nodes[l.source].patch.centroid().to_array(),
            receiver_level: h.nodes[l.receiver].level,
            source_level: h.nodes[l.source].level,
            form_factor: l.form_factor,
        });
        return Ok(Run {
            patches: leaves.iter().map(|&k| h.nodes[k].patch).collect(),
            surface: leaves
                .iter()
                .map(|&k| name_index(h.nodes[k].source))
                .collect(),
            area: leaves.iter().map(|&k| h.nodes[k].patch.area()).collect(),
            surface_names: names.clone(),
            solution,
            form_factors: None,
            form_factors_skipped: Some(
                "hierarchical radiosity computes one form factor per link instead of a matrix"
                    .into(),
            ),
            hierarchy: Some(h.stats),
            links: Some(links.collect()),
        });
    }
    let elements = scene.elements(params.subdivide)?;
    let patches: Vec<Patch> = elements.elements.iter().map(|e| e.patch).collect();
    let base = |solution, ff, skipped| Run {
        surface: elements
            .elements
            .iter()
            .map(|e| name_index(e.source))
            .collect(),
        area: elements.areas(),
        surface_names: names.clone(),
        patches: patches.clone(),
        solution,
        form_factors: ff,
        form_factors_skipped: skipped,
        hierarchy: None,
        links: None,
    };
    match (params.solver, params.form_factors) {
        (SolverKind::Stochastic, _) => {
            let s = stochastic::solve(scene, &elements, &params.solve, &params.stochastic)?;
            Ok(base(
                s,
                None,
                Some("stochastic radiosity shoots rays instead of using form factors".into()),
            ))
        }
        (
            SolverKind::Progressive,
            Method::Hemicube {
                resolution,
                hemicubes,
            },
        ) => {
            params
                .solve
                .reject_bounces("progressive", "shoots one patch at a time, mixing bounces")?;
            let mut rows = progressive::HemicubeRows::new(patches.clone(), resolution, hemicubes)
                .map_err(|e| form_factor::prefix("form_factors", e))?;
            let rho: Vec<Rgb> = elements.elements.iter().map(|e| e.rho).collect();
            let emission: Vec<Rgb> = elements.elements.iter().map(|e| e.emission).collect();
            let s =
                progressive::shoot(&rho, &emission, &elements.areas(), &mut rows, &params.solve)?;
            let stats = FormFactorStats {
                method: "hemicube".into(),
                hemicube: Some(rows.cube.stats),
                ..FormFactorStats::default()
            };
            let skipped = format!("rows computed on demand: {} of {} patches shot, the others' hemicubes were never needed", s.stats.rows_used, patches.len());
            Ok(base(s, Some(stats), Some(skipped)))
        }
        (solver, method) => {
            let ff = form_factor::compute(scene, &elements, &method)?;
            let sys = System::new(&elements, &ff)?;
            let s = match solver {
                SolverKind::Direct => direct::solve(&sys, &params.solve)?,
                SolverKind::Jacobi => jacobi::solve(&sys, &params.solve)?,
                SolverKind::GaussSeidel => gauss_seidel::solve(&sys, &params.solve)?,
                _ => progressive::solve(&sys, &params.solve)?,
            };
            Ok(base(s, Some(ff.stats), None))
        }
    }
}
