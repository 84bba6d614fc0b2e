//! What a radiosity widget solves — a scene, its subdivision, the form factors and the solver —
//! and the solve as a job kept in the session: the form-factor matrix a few rows at a time
//! (or progressive refinement a few shots at a time, with hemicube rows on demand), so that a
//! request can stop after its time budget and a newer one can run between two requests. The
//! render of the solved scene takes the job's result, so the camera and the display change
//! without a new solve.

use super::super::Session;
use crate::error::Error;
use crate::measure::Clock;
use crate::radiosity::form_factor::hemicube::HemicubeOptions;
use crate::radiosity::form_factor::{FormFactorStats, MatrixJob, Method};
use crate::radiosity::hierarchical::{HierarchicalOptions, Oracle};
use crate::radiosity::run::{self, Run, SolverKind};
use crate::radiosity::scene::{cornell_box, furnace, Elements, Rgb, Scene};
use crate::radiosity::solve::progressive::{HemicubeRows, Shooter};
use crate::radiosity::solve::{direct, gauss_seidel, jacobi, progressive};
use crate::radiosity::solve::{Solution, SolveOptions, System};
use crate::radiosity::stochastic::StochasticOptions;
use crate::spec::{choice, field, integer, number, object, optional, Kind, Params};
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::rc::Rc;

/// The built-in radiosity scenes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "kebab-case")]
pub enum RadiosityScene {
    /// The Cornell box as published (see [`cornell_box`]).
    #[default]
    Cornell,
    /// A closed cube whose every face emits `emission` and reflects `rho`: `B = E / (1 − ρ)`.
    Furnace,
}

/// How the form factors are computed (the CLI's `--form-factors`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum FormFactorKind {
    #[default]
    Analytic,
    Hemicube,
    Montecarlo,
}

/// Most elements per side of a scene patch: 21 × 14² = 4,116 elements in the Cornell box, whose
/// dense matrix takes 135 MB.
pub const MAX_SUBDIVIDE: u32 = 14;

/// A radiosity problem: everything the solution depends on, and nothing else (the camera and
/// the display are not part of it, so changing them never re-solves).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
#[ts(rename = "RadiosityProblem")]
pub struct Problem {
    pub scene: RadiosityScene,
    /// Cornell box: with its two blocks.
    pub blocks: bool,
    /// Cornell box: the light's emission times this.
    pub light: f64,
    /// Furnace: every face's reflectance and emission.
    pub rho: f64,
    pub emission: f64,
    /// Each scene patch into `subdivide × subdivide` elements (hierarchical radiosity refines by
    /// its own oracle instead).
    pub subdivide: u32,
    pub solver: SolverKind,
    pub form_factors: FormFactorKind,
    /// Hemicube pixels per side of the top face.
    pub resolution: u32,
    /// Monte Carlo samples per pair.
    pub samples: u32,
    /// Stochastic radiosity: rays per iteration.
    pub rays: u32,
    /// Hierarchical radiosity: the form-factor oracle's ε.
    pub epsilon: f64,
    pub seed: u32,
    /// Stop after this many bounces (Jacobi, hierarchical, stochastic).
    pub bounces: Option<u32>,
    pub tolerance: f64,
}

impl Default for Problem {
    fn default() -> Self {
        Problem {
            scene: RadiosityScene::Cornell,
            blocks: true,
            light: 1.0,
            rho: 0.5,
            emission: 1.0,
            subdivide: 4,
            solver: SolverKind::GaussSeidel,
            form_factors: FormFactorKind::Analytic,
            resolution: 64,
            samples: 64,
            rays: 20_000,
            epsilon: 0.02,
            seed: 1,
            bounces: None,
            tolerance: 1e-6,
        }
    }
}

impl Params for Problem {
    fn spec() -> Kind {
        object(vec![
            field("scene", choice(&["cornell", "furnace"])),
            field("blocks", Kind::Boolean),
            field("light", number(0.0, 100.0)),
            field("rho", number(0.0, 1.0)),
            field("emission", number(0.0, 1e6)),
            field("subdivide", integer(1, MAX_SUBDIVIDE as u64)),
            field(
                "solver",
                choice(&SolverKind::ALL.iter().map(|s| s.name()).collect::<Vec<_>>()),
            ),
            field(
                "form_factors",
                choice(&["analytic", "hemicube", "montecarlo"]),
            ),
            field("resolution", integer(2, 512)),
            field("samples", integer(1, 4096)),
            field("rays", integer(100, 1_000_000)),
            field("epsilon", number(1e-4, 1.0)),
            field("seed", integer(0, u32::MAX as u64)),
            field("bounces", optional(integer(0, 1000))),
            field("tolerance", number(1e-12, 0.1)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        HemicubeOptions {
            resolution: self.resolution,
            hemicubes: 1,
        }
        .validate()?;
        if self.bounces.is_some()
            && !matches!(
                self.solver,
                SolverKind::Jacobi | SolverKind::Hierarchical | SolverKind::Stochastic
            )
        {
            return Err(Error::param(
                "bounces",
                format!(
                    "counts bounces of light, which only jacobi, hierarchical and stochastic keep apart (not {})",
                    self.solver.name()
                ),
            ));
        }
        Ok(())
    }
}

impl Problem {
    /// The scene, before subdivision.
    pub fn scene(&self) -> Result<Scene, Error> {
        match self.scene {
            RadiosityScene::Furnace => furnace(self.rho, self.emission, 1.0),
            RadiosityScene::Cornell => {
                let mut s = cornell_box();
                if !self.blocks {
                    s.patches.retain(|p| !p.name.ends_with("_block"));
                }
                for p in &mut s.patches {
                    p.emission = p.emission.map(|e| e * self.light);
                }
                Ok(s)
            }
        }
    }

    /// How the matrix is computed.
    pub fn method(&self) -> Method {
        match self.form_factors {
            FormFactorKind::Analytic => Method::default(),
            FormFactorKind::Hemicube => Method::Hemicube {
                resolution: self.resolution,
                hemicubes: 1,
            },
            FormFactorKind::Montecarlo => Method::MonteCarlo {
                samples: self.samples,
                seed: self.seed as u64,
            },
        }
    }

    pub fn solve_options(&self) -> SolveOptions {
        SolveOptions {
            tolerance: self.tolerance,
            bounces: self.bounces,
            ..SolveOptions::default()
        }
    }

    /// The parameters of [`run::run`] for the same problem.
    pub fn run_params(&self) -> run::Params {
        run::Params {
            subdivide: self.subdivide,
            solver: self.solver,
            form_factors: self.method(),
            solve: self.solve_options(),
            hierarchical: HierarchicalOptions {
                oracle: Oracle::FormFactor {
                    epsilon: self.epsilon,
                },
                ..HierarchicalOptions::default()
            },
            stochastic: StochasticOptions {
                rays: self.rays,
                seed: self.seed as u64,
            },
        }
    }

    /// The session key of anything built from this problem.
    pub fn key(&self, what: &str) -> String {
        format!(
            "radiosity-{what}:{}",
            serde_json::to_string(self).unwrap_or_default()
        )
    }

    /// The key of what the problem's system depends on (geometry, materials and form factors,
    /// not the solver).
    pub fn system_key(&self, what: &str) -> String {
        Problem {
            solver: SolverKind::Direct,
            rays: 0,
            epsilon: 0.0,
            bounces: None,
            tolerance: 0.0,
            ..self.clone()
        }
        .key(what)
    }

    /// The same problem's geometry only: what the form factors depend on.
    pub fn geometry_key(&self) -> String {
        let g = Problem {
            solver: SolverKind::Direct,
            light: 1.0,
            rho: 0.5,
            emission: 1.0,
            rays: 0,
            epsilon: 0.0,
            bounces: None,
            tolerance: 0.0,
            ..self.clone()
        };
        g.key("matrix")
    }
}

/// A solved problem with the time its parts took.
#[derive(Debug, Clone)]
pub struct Solved {
    pub run: Run,
    /// The form-factor matrix's time (when another solve of the same geometry computed it and
    /// this one reused it: `form_factors_reused`).
    pub form_factor_seconds: f64,
    pub form_factors_reused: bool,
    pub solve_seconds: f64,
}

/// A form-factor matrix job shared by the solves of one geometry, with the time it took so far
/// and how many solves used it.
pub struct SharedMatrix {
    pub job: MatrixJob,
    pub seconds: f64,
    pub users: u32,
}

/// Where a solve job stands.
enum Stage {
    /// Computing the form-factor matrix (kept under the geometry's key for other solvers).
    Matrix(Rc<RefCell<SharedMatrix>>),
    /// Progressive refinement with hemicube rows computed when a patch first shoots.
    Shooting(Box<(HemicubeRows, Shooter)>),
    /// Hierarchical or stochastic radiosity: one call of [`run::run`].
    Whole,
    Done(Rc<Solved>),
    Failed(Error),
}

/// What a request of the stepped solve reports.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SolveProgress {
    /// `form factors`, `shooting`, `solving` or `done`.
    pub phase: String,
    pub done: u64,
    pub total: u64,
    pub finished: bool,
    /// Once finished: what the solve did.
    pub summary: Option<SolveSummary>,
}

/// A finished solve in numbers.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SolveSummary {
    pub solver: String,
    pub elements: u64,
    pub iterations: u32,
    pub residual: f64,
    pub converged: bool,
    pub message: Option<String>,
    pub form_factor_seconds: f64,
    /// The matrix was computed for another solver of the same geometry and reused.
    pub form_factors_reused: bool,
    pub solve_seconds: f64,
    /// How the form factors were computed, and why none were where none were.
    pub form_factors: Option<String>,
    pub form_factors_skipped: Option<String>,
    /// Hemicube rows computed (progressive refinement with rows on demand).
    pub rows_used: u64,
    /// Hierarchical radiosity: links between the quadtrees' nodes.
    pub links: Option<u64>,
}

/// The solve of one problem, kept in the session and advanced request by request.
pub struct SolveJob {
    problem: Problem,
    scene: Scene,
    elements: Option<Elements>,
    stage: Stage,
    form_factor_seconds: f64,
    solve_seconds: f64,
}

/// Each element's surface, as an index into the scene's surface names.
pub fn surfaces_of(scene: &Scene, elements: &Elements) -> Vec<usize> {
    let names = scene.surface_names();
    elements
        .elements
        .iter()
        .map(|e| {
            names
                .iter()
                .position(|n| *n == scene.patches[e.source].name)
                .unwrap_or(0)
        })
        .collect()
}

/// A run of the subdivided scene with `solution`.
pub fn run_of(
    scene: &Scene,
    elements: &Elements,
    solution: Solution,
    form_factors: Option<FormFactorStats>,
    skipped: Option<String>,
) -> Run {
    Run {
        patches: elements.elements.iter().map(|e| e.patch).collect(),
        surface: surfaces_of(scene, elements),
        area: elements.areas(),
        surface_names: scene.surface_names(),
        solution,
        form_factors,
        form_factors_skipped: skipped,
        hierarchy: None,
        links: None,
    }
}

/// Per-element reflectances and emissions.
pub fn materials(elements: &Elements) -> (Vec<Rgb>, Vec<Rgb>) {
    (
        elements.elements.iter().map(|e| e.rho).collect(),
        elements.elements.iter().map(|e| e.emission).collect(),
    )
}

impl SolveJob {
    fn new(session: &mut Session, problem: &Problem) -> Result<SolveJob, Error> {
        crate::spec::validate(problem)?;
        let scene = problem.scene()?;
        let mut job = SolveJob {
            problem: problem.clone(),
            elements: None,
            stage: Stage::Whole,
            form_factor_seconds: 0.0,
            solve_seconds: 0.0,
            scene,
        };
        if matches!(
            problem.solver,
            SolverKind::Hierarchical | SolverKind::Stochastic
        ) {
            return Ok(job);
        }
        let elements = job.scene.elements(problem.subdivide)?;
        job.stage = match (problem.solver, problem.form_factors) {
            (SolverKind::Progressive, FormFactorKind::Hemicube) => {
                let patches = elements.elements.iter().map(|e| e.patch).collect();
                let rows = HemicubeRows::new(patches, problem.resolution, 1)?;
                let (rho, emission) = materials(&elements);
                let shooter =
                    Shooter::new(&rho, &emission, &elements.areas(), &problem.solve_options());
                Stage::Shooting(Box::new((rows, shooter)))
            }
            _ => Stage::Matrix(matrix_job(session, problem, &job.scene, &elements)?),
        };
        job.elements = Some(elements);
        Ok(job)
    }

    /// Works on the solve until `budget` seconds have passed on `clock` (at least one row or
    /// shot), or until it is done.
    fn advance(&mut self, clock: &dyn Clock, budget: f64) -> SolveProgress {
        let start = clock.now_seconds();
        let over = || clock.now_seconds() - start >= budget;
        loop {
            let t0 = clock.now_seconds();
            let next = match &mut self.stage {
                Stage::Done(_) | Stage::Failed(_) => return self.progress(),
                Stage::Whole => Some(match run::run(&self.scene, &self.problem.run_params()) {
                    Ok(run) => {
                        self.solve_seconds = clock.now_seconds() - t0;
                        self.done(run, false)
                    }
                    Err(e) => Stage::Failed(e),
                }),
                Stage::Matrix(shared) => {
                    let shared = shared.clone();
                    let finished = {
                        let mut m = shared.borrow_mut();
                        let finished = m.job.step(1);
                        m.seconds += clock.now_seconds() - t0;
                        finished
                    };
                    finished.then(|| self.solve_matrix(clock, &shared.borrow()))
                }
                Stage::Shooting(state) => {
                    let (rows, shooter) = &mut **state;
                    let running = shooter.shoot_once(rows);
                    self.solve_seconds += clock.now_seconds() - t0;
                    (!running).then(|| match std::mem::replace(&mut self.stage, Stage::Whole) {
                        Stage::Shooting(state) => self.finish_shooting(*state),
                        other => other,
                    })
                }
            };
            if let Some(stage) = next {
                self.stage = stage;
            } else if over() {
                return self.progress();
            }
        }
    }

    fn done(&self, run: Run, reused: bool) -> Stage {
        Stage::Done(Rc::new(Solved {
            run,
            form_factor_seconds: self.form_factor_seconds,
            form_factors_reused: reused,
            solve_seconds: self.solve_seconds,
        }))
    }

    /// The solve once the matrix is complete (the matrix stays in the session for other solvers).
    fn solve_matrix(&mut self, clock: &dyn Clock, shared: &SharedMatrix) -> Stage {
        let Some(elements) = &self.elements else {
            return Stage::Failed(Error::Invalid("radiosity: no elements".into()));
        };
        let Some(ff) = shared.job.form_factors() else {
            return Stage::Failed(Error::Invalid("radiosity: the matrix is incomplete".into()));
        };
        self.form_factor_seconds = shared.seconds;
        let t0 = clock.now_seconds();
        let (rho, emission) = materials(elements);
        let sys = System {
            n: ff.n,
            f: ff.f,
            rho,
            emission,
            area: elements.areas(),
        };
        let opts = self.problem.solve_options();
        let solved = match self.problem.solver {
            SolverKind::Direct => direct::solve(&sys, &opts),
            SolverKind::Jacobi => jacobi::solve(&sys, &opts),
            SolverKind::GaussSeidel => gauss_seidel::solve(&sys, &opts),
            _ => progressive::solve(&sys, &opts),
        };
        self.solve_seconds = clock.now_seconds() - t0;
        match solved {
            Ok(s) => {
                let run = run_of(&self.scene, elements, s, Some(ff.stats), None);
                self.done(run, shared.users > 1)
            }
            Err(e) => Stage::Failed(e),
        }
    }

    fn finish_shooting(&mut self, (rows, shooter): (HemicubeRows, Shooter)) -> Stage {
        let Some(elements) = &self.elements else {
            return Stage::Failed(Error::Invalid("radiosity: no elements".into()));
        };
        let s = shooter.finish();
        let stats = FormFactorStats {
            method: "hemicube".into(),
            hemicube: Some(rows.cube.stats),
            ..FormFactorStats::default()
        };
        let skipped = format!(
            "rows computed on demand: {} of {} patches shot, the others' hemicubes were never needed",
            s.stats.rows_used,
            elements.len()
        );
        let run = run_of(&self.scene, elements, s, Some(stats), Some(skipped));
        self.done(run, false)
    }

    fn progress(&self) -> SolveProgress {
        let n = self.elements.as_ref().map_or(0, |e| e.len() as u64);
        let (phase, done, total) = match &self.stage {
            Stage::Matrix(m) => {
                let j = &m.borrow().job;
                ("form factors", j.rows_done() as u64, j.rows() as u64)
            }
            Stage::Shooting(state) => {
                let shots = state.1.shots() as u64;
                ("shooting", shots, shots.max(n) + 1)
            }
            Stage::Whole => ("solving", 0, 1),
            Stage::Done(_) | Stage::Failed(_) => ("done", 1, 1),
        };
        SolveProgress {
            phase: phase.into(),
            done,
            total,
            finished: matches!(self.stage, Stage::Done(_) | Stage::Failed(_)),
            summary: match &self.stage {
                Stage::Done(s) => Some(summary(s)),
                _ => None,
            },
        }
    }

    fn result(&self) -> Option<Result<Rc<Solved>, Error>> {
        match &self.stage {
            Stage::Done(s) => Some(Ok(s.clone())),
            Stage::Failed(e) => Some(Err(e.clone())),
            _ => None,
        }
    }
}

/// The matrix job of the problem's geometry, shared in the session by every solver.
fn matrix_job(
    session: &mut Session,
    problem: &Problem,
    scene: &Scene,
    elements: &Elements,
) -> Result<Rc<RefCell<SharedMatrix>>, Error> {
    let m = session.cached(&problem.geometry_key(), || {
        MatrixJob::new(scene, elements, &problem.method()).map(|job| {
            RefCell::new(SharedMatrix {
                job,
                seconds: 0.0,
                users: 0,
            })
        })
    })?;
    m.borrow_mut().users += 1;
    Ok(m)
}

pub fn summary(s: &Solved) -> SolveSummary {
    let r = &s.run;
    SolveSummary {
        solver: r.solution.solver.into(),
        elements: r.patches.len() as u64,
        iterations: r.solution.iterations,
        residual: r.solution.residual,
        converged: r.solution.converged,
        message: r.solution.message.clone(),
        form_factor_seconds: s.form_factor_seconds,
        form_factors_reused: s.form_factors_reused,
        solve_seconds: s.solve_seconds,
        form_factors: r.form_factors.as_ref().map(|f| f.method.clone()),
        form_factors_skipped: r.form_factors_skipped.clone(),
        rows_used: r.solution.stats.rows_used,
        links: r.hierarchy.map(|h| h.links),
    }
}

type Job = RefCell<SolveJob>;

fn job(session: &mut Session, problem: &Problem) -> Result<Rc<Job>, Error> {
    let key = problem.key("solve");
    if let Some(j) = session.peek::<Job>(&key) {
        return Ok(j);
    }
    let j = SolveJob::new(session, problem)?;
    session.cached(&key, || Ok(RefCell::new(j)))
}

/// Advances the problem's solve by about `budget` seconds of work.
pub fn advance(
    session: &mut Session,
    problem: &Problem,
    budget: f64,
) -> Result<SolveProgress, Error> {
    let j = job(session, problem)?;
    let p = j.borrow_mut().advance(session.clock(), budget);
    if let Some(Err(e)) = j.borrow().result() {
        return Err(e);
    }
    Ok(p)
}

/// The problem's solution, solving whatever is still missing.
pub fn solved(session: &mut Session, problem: &Problem) -> Result<Rc<Solved>, Error> {
    let j = job(session, problem)?;
    j.borrow_mut().advance(session.clock(), f64::INFINITY);
    let r = j.borrow().result();
    r.unwrap_or_else(|| Err(Error::Invalid("radiosity: the solve did not finish".into())))
}
