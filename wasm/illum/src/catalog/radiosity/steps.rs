//! The solvers step by step ("gathering" vs "shooting", "Progressive Refinement Radiosity"):
//! each solver run on the problem's system with its steps recorded by the solver itself — a
//! Jacobi or Gauss–Seidel sweep, a shot of progressive refinement with its shooter and `ΔB` —
//! and every step's error against the direct solution of the same system, against the time it
//! took. The states after each step stay in the session, so the picture after step `k` is a
//! render of the same problem (`radiosity-scene` with `step: k`).
//!
//! Times: sweeps cost the same (`n²` products each), so the time of a Jacobi or Gauss–Seidel run
//! is spread over its sweeps evenly; shots from a precomputed matrix are spread by the products
//! each did; shots with hemicube rows on demand, stochastic bounces, hierarchical and direct
//! solves are timed on the clock. A solver that needs the matrix starts at the matrix's time
//! (`offset_seconds`), so every curve measures from the scene to the solution.

use super::super::Session;
use super::problem::{materials, FormFactorKind, Problem};
use crate::error::Error;
use crate::measure::Metric;
use crate::radiosity::form_factor::{compute, Method};
use crate::radiosity::patch::Patch;
use crate::radiosity::run::{self, SolverKind};
use crate::radiosity::scene::{Elements, Rgb, Scene};
use crate::radiosity::solve::progressive::{DenseRows, HemicubeRows, Rows, Shooter};
use crate::radiosity::solve::{direct, gauss_seidel, jacobi, SolveOptions, Step, System};
use crate::radiosity::stochastic::{self, StochasticOptions};
use serde::Serialize;
use std::rc::Rc;

/// Most steps recorded with their states (the rest still count in the curve).
pub const MAX_STEPS: u32 = 400;
/// Most points of a curve sent to the front end (log-spaced over the iterations).
const CURVE_POINTS: usize = 240;

/// The system of a problem's geometry with its direct solution: the reference of every step.
pub struct Reference {
    pub scene: Scene,
    pub elements: Elements,
    pub system: System,
    pub direct: Vec<Rgb>,
    pub matrix_seconds: f64,
    pub direct_seconds: f64,
}

/// The state after one step: what the picture shows.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    pub b: Vec<Rgb>,
    /// Progressive refinement: the unshot `ΔB` and the ambient term for display.
    pub unshot: Option<Vec<Rgb>>,
    pub ambient: Rgb,
    pub shooter: Option<usize>,
}

impl State {
    /// A state with radiosities only (no unshot light, no shooter).
    fn of(b: Vec<Rgb>) -> State {
        State {
            b,
            unshot: None,
            ambient: [0.0; 3],
            shooter: None,
        }
    }
}

/// One recorded step as the widget shows it.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct StepRecord {
    /// 0 is the start (`B = E`).
    pub k: u32,
    /// Sweeps, shots or bounces done.
    pub iterations: u32,
    /// From the scene: the matrix (for solvers that need it) and the steps so far.
    pub seconds: f64,
    /// `‖B − B_direct‖₂ / ‖B_direct‖₂` over the elements and channels (`B_direct` with analytic
    /// form factors).
    pub error: f64,
    /// The step's update relative to `‖E‖∞` (the largest unshot `ΔB` for shooting).
    pub update: f64,
    pub shooter: Option<u32>,
    pub shooter_surface: Option<String>,
    /// The shooter's unshot power `A_i ΔB_i` (summed over the channels) and the `ΔB_i` it shot.
    pub power: Option<f64>,
    pub delta_b: Option<Rgb>,
    /// `Σ_j A_j ΔB_j` left after the step.
    pub unshot_power: Option<f64>,
}

/// One point of a convergence curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct ConvergencePoint {
    pub iterations: u32,
    pub seconds: f64,
    pub error: f64,
}

/// What the `radiosity-steps` trace returns.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct StepsTrace {
    pub solver: String,
    pub elements: u64,
    /// The recorded steps, step 0 first.
    pub steps: Vec<StepRecord>,
    /// Every iteration's error against time (log-spaced when there are many).
    pub curve: Vec<ConvergencePoint>,
    pub iterations: u32,
    pub converged: bool,
    /// Steps run beyond the recorded ones.
    pub unrecorded: u32,
    pub matrix_seconds: f64,
    pub direct_seconds: f64,
    /// Where this solver's clock starts: the matrix's time, or 0 for solvers without one.
    pub offset_seconds: f64,
    /// How the step times were measured.
    pub timing: String,
}

/// A problem's steps: the trace and the states behind it.
pub struct Steps {
    pub trace: StepsTrace,
    pub patches: Vec<Patch>,
    pub surface: Vec<usize>,
    pub rho: Vec<Rgb>,
    pub states: Vec<State>,
}

fn flat(b: &[Rgb]) -> Vec<f64> {
    b.iter().flat_map(|x| x.iter().copied()).collect()
}

fn unshot_power(unshot: &[Rgb], area: &[f64]) -> f64 {
    unshot
        .iter()
        .zip(area)
        .map(|(d, a)| a * (d[0] + d[1] + d[2]))
        .sum()
}

/// The reference of `problem`'s system, built once: the matrix of its form factors, and the
/// direct solution with analytic form factors (so that the steps of every method are measured
/// against the same solution, and a method's own error shows as the level it converges to).
pub fn reference(session: &mut Session, problem: &Problem) -> Result<Rc<Reference>, Error> {
    let key = problem.system_key("reference");
    if let Some(r) = session.peek::<Reference>(&key) {
        return Ok(r);
    }
    let scene = problem.scene()?;
    let elements = scene.elements(problem.subdivide)?;
    let (rho, emission) = materials(&elements);
    let start = session.now();
    let ff = compute(&scene, &elements, &problem.method())?;
    let mid = session.now();
    let system = System {
        n: ff.n,
        f: ff.f,
        rho,
        emission,
        area: elements.areas(),
    };
    let d = direct::solve(&system, &SolveOptions::default())?;
    let (matrix_seconds, direct_seconds) = (mid - start, session.now() - mid);
    let direct = if problem.method() == Method::default() {
        d.b
    } else {
        let exact = compute(&scene, &elements, &Method::default())?;
        let sys = System {
            f: exact.f,
            ..system.clone()
        };
        direct::solve(&sys, &SolveOptions::default())?.b
    };
    let built = Reference {
        matrix_seconds,
        direct_seconds,
        scene,
        elements,
        system,
        direct,
    };
    session.cached(&key, move || Ok(built))
}

/// The problem's steps, recorded once per session.
pub fn steps(session: &mut Session, problem: &Problem) -> Result<Rc<Steps>, Error> {
    let key = problem.key("steps");
    if let Some(s) = session.peek::<Steps>(&key) {
        return Ok(s);
    }
    crate::spec::validate(problem)?;
    let r = reference(session, problem)?;
    let built = match problem.solver {
        SolverKind::Jacobi | SolverKind::GaussSeidel => sweeps(session, problem, &r)?,
        SolverKind::Progressive => shots(session, problem, &r)?,
        SolverKind::Stochastic => bounces(session, problem, &r)?,
        SolverKind::Direct | SolverKind::Hierarchical => whole(session, problem, &r)?,
    };
    session.cached(&key, move || Ok(built))
}

/// The recorder shared by the solvers: states, steps and the curve.
struct Recorder<'a> {
    r: &'a Reference,
    reference: Vec<f64>,
    steps: Vec<StepRecord>,
    states: Vec<State>,
    curve: Vec<ConvergencePoint>,
}

impl<'a> Recorder<'a> {
    fn new(r: &'a Reference) -> Recorder<'a> {
        let mut rec = Recorder {
            r,
            reference: flat(&r.direct),
            steps: Vec::new(),
            states: Vec::new(),
            curve: Vec::new(),
        };
        let e = r.system.emission.clone();
        let error = rec.error(&e);
        rec.steps.push(StepRecord {
            unshot_power: Some(unshot_power(&e, &r.system.area)),
            ..plain(0, 0, 0.0, error, 1.0)
        });
        rec.curve.push(ConvergencePoint {
            iterations: 0,
            seconds: 0.0,
            error,
        });
        rec.states.push(State::of(e));
        rec
    }

    fn error(&self, b: &[Rgb]) -> f64 {
        Metric::Relative.error(&flat(b), &self.reference)
    }

    fn surface_of(&self, element: usize) -> String {
        let source = self.r.elements.elements[element].source;
        self.r.scene.patches[source].name.clone()
    }

    fn point(&mut self, iterations: u32, seconds: f64, error: f64) {
        self.curve.push(ConvergencePoint {
            iterations,
            seconds,
            error,
        });
    }

    #[allow(clippy::too_many_arguments)]
    fn finish(
        self,
        problem: &Problem,
        iterations: u32,
        converged: bool,
        unrecorded: u32,
        offset: f64,
        timing: &str,
        patches: Option<(Vec<Patch>, Vec<usize>, Vec<Rgb>)>,
    ) -> Steps {
        let r = self.r;
        let (patches, surface, rho) = patches.unwrap_or_else(|| {
            (
                r.elements.elements.iter().map(|e| e.patch).collect(),
                super::problem::surfaces_of(&r.scene, &r.elements),
                r.system.rho.clone(),
            )
        });
        Steps {
            trace: StepsTrace {
                solver: problem.solver.name().into(),
                elements: r.elements.len() as u64,
                steps: self.steps,
                curve: thin(self.curve),
                iterations,
                converged,
                unrecorded,
                matrix_seconds: r.matrix_seconds,
                direct_seconds: r.direct_seconds,
                offset_seconds: offset,
                timing: timing.into(),
            },
            patches,
            surface,
            rho,
            states: self.states,
        }
    }
}

/// At most [`CURVE_POINTS`] points, log-spaced over the iterations, always with the last.
fn thin(curve: Vec<ConvergencePoint>) -> Vec<ConvergencePoint> {
    if curve.len() <= CURVE_POINTS {
        return curve;
    }
    let last = curve.len() - 1;
    let mut keep = vec![false; curve.len()];
    keep[0] = true;
    keep[last] = true;
    for k in 1..CURVE_POINTS {
        let at = (last as f64)
            .powf(k as f64 / (CURVE_POINTS - 1) as f64)
            .round() as usize;
        keep[at.min(last)] = true;
    }
    curve
        .into_iter()
        .zip(keep)
        .filter(|(_, k)| *k)
        .map(|(p, _)| p)
        .collect()
}

/// Jacobi or Gauss–Seidel with every sweep recorded by the solver.
fn sweeps(session: &Session, problem: &Problem, r: &Reference) -> Result<Steps, Error> {
    let opts = SolveOptions {
        trace: true,
        max_trace_steps: MAX_STEPS,
        ..problem.solve_options()
    };
    let t0 = session.now();
    let s = if problem.solver == SolverKind::Jacobi {
        jacobi::solve(&r.system, &opts)?
    } else {
        gauss_seidel::solve(&r.system, &opts)?
    };
    let total = session.now() - t0;
    let mut rec = Recorder::new(r);
    let trace = s.trace.unwrap_or_default();
    let k_all = s.iterations.max(1) as f64;
    for step in &trace.steps {
        if let Step::Sweep { sweep, b, update } = step {
            let seconds = r.matrix_seconds + total * *sweep as f64 / k_all;
            let error = rec.error(b);
            rec.point(*sweep, seconds, error);
            rec.steps
                .push(plain(*sweep, *sweep, seconds, error, *update));
            rec.states.push(State::of(b.clone()));
        }
    }
    let timing = "the run's time spread evenly over its sweeps (each costs n² products)";
    Ok(rec.finish(
        problem,
        s.iterations,
        s.converged,
        trace.unrecorded,
        r.matrix_seconds,
        timing,
        None,
    ))
}

/// Progressive refinement shot by shot: from the matrix, or with hemicube rows on demand.
fn shots(session: &Session, problem: &Problem, r: &Reference) -> Result<Steps, Error> {
    let opts = SolveOptions {
        trace: true,
        max_trace_steps: MAX_STEPS,
        ..problem.solve_options()
    };
    let sys = &r.system;
    let on_demand = problem.form_factors == FormFactorKind::Hemicube;
    let mut hemicube_rows;
    let mut dense_rows;
    let rows: &mut dyn Rows = if on_demand {
        let patches = r.elements.elements.iter().map(|e| e.patch).collect();
        hemicube_rows = HemicubeRows::new(patches, problem.resolution, 1)?;
        &mut hemicube_rows
    } else {
        dense_rows = DenseRows {
            f: &sys.f,
            n: sys.n,
        };
        &mut dense_rows
    };
    let mut shooter = Shooter::new(&sys.rho, &sys.emission, &sys.area, &opts);
    let mut rec = Recorder::new(r);
    // Initially ΔB = B = E: everything is still to be shot.
    rec.states[0].unshot = Some(sys.emission.clone());
    // (shot, clock seconds, products so far, error)
    let mut marks: Vec<(u32, f64, u64, f64)> = Vec::new();
    let t0 = session.now();
    while shooter.shoot_once(rows) {
        let e = rec.error(&shooter.b);
        marks.push((
            shooter.shots(),
            session.now() - t0,
            shooter.interactions(),
            e,
        ));
    }
    if marks.last().map(|m| m.0) != Some(shooter.shots()) && shooter.shots() > 0 {
        let e = rec.error(&shooter.b);
        marks.push((
            shooter.shots(),
            session.now() - t0,
            shooter.interactions(),
            e,
        ));
    }
    let total = session.now() - t0;
    let work = marks.last().map_or(1, |m| m.2.max(1)) as f64;
    let offset = if on_demand { 0.0 } else { r.matrix_seconds };
    let time = |m: &(u32, f64, u64, f64)| {
        offset
            + if on_demand {
                m.1
            } else {
                total * m.2 as f64 / work
            }
    };
    for m in &marks {
        rec.point(m.0, time(m), m.3);
    }
    let solution = shooter.finish();
    let trace = solution.trace.clone().unwrap_or_default();
    for step in &trace.steps {
        if let Step::Shot {
            shot,
            shooter,
            power,
            delta_b,
            b,
            unshot,
            ambient,
        } = step
        {
            let m = marks[*shot as usize - 1];
            rec.steps.push(StepRecord {
                k: *shot,
                iterations: *shot,
                seconds: time(&m),
                error: m.3,
                update: crate::radiosity::solve::max_norm(unshot)
                    / crate::radiosity::solve::max_norm(&sys.emission).max(1e-300),
                shooter: Some(*shooter as u32),
                shooter_surface: Some(rec.surface_of(*shooter)),
                power: Some(*power),
                delta_b: Some(*delta_b),
                unshot_power: Some(unshot_power(unshot, &sys.area)),
            });
            rec.states.push(State {
                b: b.clone(),
                unshot: Some(unshot.clone()),
                ambient: *ambient,
                shooter: Some(*shooter),
            });
        }
    }
    let timing = if on_demand {
        "each shot timed on the clock (its hemicube row is computed when the patch first shoots)"
    } else {
        "the run's time spread over its shots by the products each did"
    };
    Ok(rec.finish(
        problem,
        solution.iterations,
        solution.converged,
        trace.unrecorded,
        offset,
        timing,
        None,
    ))
}

/// Stochastic radiosity after 1, 2, 4, … bounces (each run from the start, timed).
fn bounces(session: &Session, problem: &Problem, r: &Reference) -> Result<Steps, Error> {
    let mut rec = Recorder::new(r);
    let sto = StochasticOptions {
        rays: problem.rays,
        seed: problem.seed as u64,
    };
    let mut k = 1u32;
    let (mut iterations, mut converged) = (0, false);
    let limit = problem.bounces.unwrap_or(64);
    while k <= limit {
        let opts = SolveOptions {
            bounces: Some(k),
            ..problem.solve_options()
        };
        let t0 = session.now();
        let s = stochastic::solve(&r.scene, &r.elements, &opts, &sto)?;
        let seconds = session.now() - t0;
        let error = rec.error(&s.b);
        rec.point(s.iterations, seconds, error);
        rec.steps.push(plain(
            rec.steps.len() as u32,
            s.iterations,
            seconds,
            error,
            s.residual,
        ));
        rec.states.push(State::of(s.b));
        iterations = s.iterations;
        // Fewer iterations than bounces allowed: the unshot power ran out first.
        converged = s.iterations < k;
        if converged {
            break;
        }
        k *= 2;
    }
    let timing = "each bounce count run from the start and timed";
    Ok(rec.finish(problem, iterations, converged, 0, 0.0, timing, None))
}

/// The direct and the hierarchical solver: one step, the solution, timed.
fn whole(session: &Session, problem: &Problem, r: &Reference) -> Result<Steps, Error> {
    let mut rec = Recorder::new(r);
    if problem.solver == SolverKind::Direct {
        let error = rec.error(&r.direct);
        let seconds = r.matrix_seconds + r.direct_seconds;
        rec.point(1, seconds, error);
        rec.steps.push(one_step(seconds, error));
        rec.states.push(State::of(r.direct.clone()));
        let timing = "the matrix and the elimination, timed";
        return Ok(rec.finish(problem, 1, true, 0, r.matrix_seconds, timing, None));
    }
    let t0 = session.now();
    let run = run::run(&r.scene, &problem.run_params())?;
    let seconds = session.now() - t0;
    // The leaves' radiosity at the reference elements' centroids.
    let at = sample_at(&run, &r.elements);
    let error = rec.error(&at);
    rec.point(run.solution.iterations, seconds, error);
    rec.steps
        .push(plain(1, run.solution.iterations, seconds, error, 0.0));
    let rho: Vec<Rgb> = run
        .patches
        .iter()
        .zip(&run.surface)
        .map(|(_, &s)| rho_of_surface(&r.scene, &run.surface_names[s]))
        .collect();
    let emission: Vec<Rgb> = run
        .surface
        .iter()
        .map(|&s| emission_of_surface(&r.scene, &run.surface_names[s]))
        .collect();
    rec.states[0] = State::of(emission);
    rec.states.push(State::of(run.solution.b.clone()));
    let timing = "refinement and sweeps, timed (the error at the reference elements' centroids)";
    Ok(rec.finish(
        problem,
        run.solution.iterations,
        run.solution.converged,
        0,
        0.0,
        timing,
        Some((run.patches.clone(), run.surface.clone(), rho)),
    ))
}

fn one_step(seconds: f64, error: f64) -> StepRecord {
    plain(1, 1, seconds, error, 0.0)
}

/// A step without a shooter.
fn plain(k: u32, iterations: u32, seconds: f64, error: f64, update: f64) -> StepRecord {
    StepRecord {
        k,
        iterations,
        seconds,
        error,
        update,
        shooter: None,
        shooter_surface: None,
        power: None,
        delta_b: None,
        unshot_power: None,
    }
}

fn rho_of_surface(scene: &Scene, name: &str) -> Rgb {
    scene
        .patches
        .iter()
        .find(|p| p.name == name)
        .map_or([0.0; 3], |p| p.rho)
}

fn emission_of_surface(scene: &Scene, name: &str) -> Rgb {
    scene
        .patches
        .iter()
        .find(|p| p.name == name)
        .map_or([0.0; 3], |p| p.emission)
}

/// The radiosity of `run`'s patches (hierarchical leaves) at the centroids of `elements`: the
/// leaf of the same surface whose plane and outline hold the centroid.
pub fn sample_at(run: &run::Run, elements: &Elements) -> Vec<Rgb> {
    elements
        .elements
        .iter()
        .map(|e| {
            let c = e.patch.centroid();
            let n = e.patch.normal();
            let scale = e.patch.u.length().max(e.patch.v.length());
            run.patches
                .iter()
                .zip(&run.solution.b)
                .find(|(p, _)| {
                    p.normal().dot(n) > 0.999
                        && p.normal().dot(c - p.origin).abs() <= 1e-6 * scale
                        && p.parameters(c)
                            .is_some_and(|(a, b)| p.contains_parameters(a, b))
                })
                .map_or([0.0; 3], |(_, b)| *b)
        })
        .collect()
}
