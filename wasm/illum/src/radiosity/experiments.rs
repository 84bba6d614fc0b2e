//! Error against run time for radiosity: hemicube resolution and Monte Carlo samples against
//! closed-form form factors, every iterative solver against the direct solution of the Cornell
//! box at two subdivision levels, stochastic radiosity's noise against rays, and hierarchical
//! radiosity's oracle against a fine direct solution per surface.

use super::form_factor::closed_form;
use super::form_factor::hemicube::Hemicube;
use super::form_factor::monte_carlo::{self, Estimator};
use super::form_factor::{compute, Method};
use super::hierarchical::{HierarchicalOptions, Oracle};
use super::patch::Patch;
use super::run::{run, Params, SolverKind};
use super::scene::{cornell_box, Elements, Scene};
use super::solve::{direct, gauss_seidel, jacobi, progressive, SolveOptions, System};
use super::stochastic::{self, StochasticOptions};
use crate::measure::{Experiment, Metric, Values};
use glam::DVec3;
use std::cell::OnceCell;
use std::rc::Rc;

/// Every radiosity experiment.
pub fn experiments() -> Vec<Experiment> {
    let mut out = vec![hemicube_resolution(), monte_carlo_samples()];
    for n in [2, 4] {
        let shared = Rc::new(Cornell::new(n));
        for solver in [
            SolverKind::Jacobi,
            SolverKind::GaussSeidel,
            SolverKind::Progressive,
        ] {
            out.push(solver_experiment(solver, shared.clone()));
        }
    }
    out.push(stochastic_rays());
    out.push(hierarchical_epsilon());
    out
}

/// The hemicube at a point under a rectangle's corner against Howell B-3.
fn hemicube_resolution() -> Experiment {
    let (a, b, c) = (1.3, 0.7, 1.0);
    Experiment {
        name: "radiosity-hemicube-resolution".into(),
        knob: "hemicube resolution (pixels per top-face side)".into(),
        reference: "closed form, point to a parallel rectangle at its corner (Howell B-3)".into(),
        metric: Metric::MaxAbs,
        settings: vec![8.0, 16.0, 32.0, 64.0, 128.0, 256.0],
        compute_reference: Box::new(move || {
            vec![closed_form::point_to_parallel_rectangle_corner(a, b, c)]
        }),
        approximate: Box::new(move |res| {
            let target = [Patch::parallelogram(
                DVec3::new(0.0, 0.0, c),
                DVec3::new(0.0, b, 0.0),
                DVec3::new(a, 0.0, 0.0),
            )];
            let Ok(mut cube) = Hemicube::new(res as u32) else {
                return Vec::new();
            };
            cube.render(
                DVec3::ZERO,
                DVec3::Z,
                DVec3::new(1.0, 0.3, 0.0),
                &target,
                None,
            );
            let mut row = [0.0];
            cube.accumulate(&mut row, 1.0);
            row.to_vec()
        }),
    }
}

/// Monte Carlo point-polygon estimates (8 seeds) of perpendicular unit squares sharing an edge
/// against Howell C-14: RMSE over the seeds.
fn monte_carlo_samples() -> Experiment {
    const SEEDS: u64 = 8;
    Experiment {
        name: "radiosity-montecarlo-samples".into(),
        knob: "samples".into(),
        reference: "closed form, perpendicular squares with a common edge (Howell C-14)".into(),
        metric: Metric::Rmse,
        settings: vec![16.0, 64.0, 256.0, 1024.0, 4096.0],
        compute_reference: Box::new(|| {
            vec![closed_form::perpendicular_rectangles(1.0, 1.0, 1.0); SEEDS as usize]
        }),
        approximate: Box::new(|n| {
            let floor = Patch::parallelogram(DVec3::ZERO, DVec3::X, DVec3::Y);
            let wall = Patch::parallelogram(DVec3::ZERO, DVec3::Y, DVec3::Z);
            (0..SEEDS)
                .map(|s| {
                    monte_carlo::patch_to_patch(&floor, &wall, n as u32, s, Estimator::PointPolygon)
                        .map(|e| e.form_factor)
                        .unwrap_or(f64::NAN)
                })
                .collect()
        }),
    }
}

/// The Cornell box at one subdivision with its system and direct solution, built once and
/// shared by the solver experiments of that level.
struct Cornell {
    n: u32,
    data: OnceCell<Option<(System, Values)>>,
}

impl Cornell {
    fn new(n: u32) -> Cornell {
        Cornell {
            n,
            data: OnceCell::new(),
        }
    }

    fn get(&self) -> Option<&(System, Values)> {
        self.data
            .get_or_init(|| {
                let scene = cornell_box();
                let e = scene.elements(self.n).ok()?;
                let ff = compute(&scene, &e, &Method::default()).ok()?;
                let sys = System::new(&e, &ff).ok()?;
                let d = direct::solve(&sys, &SolveOptions::default()).ok()?;
                Some((sys, flatten(&d.b)))
            })
            .as_ref()
    }
}

fn flatten(b: &[[f64; 3]]) -> Values {
    b.iter().flat_map(|x| x.iter().copied()).collect()
}

/// An iterative solver with a fixed number of sweeps (shots for progressive) against the direct
/// solution of the same system.
fn solver_experiment(solver: SolverKind, cornell: Rc<Cornell>) -> Experiment {
    let settings = match solver {
        SolverKind::Progressive => vec![10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0],
        _ => vec![1.0, 2.0, 4.0, 8.0, 16.0, 32.0],
    };
    let reference = cornell.clone();
    Experiment {
        name: format!("radiosity-{}-cornell-s{}", solver.name(), cornell.n),
        knob: if solver == SolverKind::Progressive { "shots" } else { "sweeps" }.into(),
        reference: format!(
            "direct solution (Gaussian elimination) of the same system, Cornell box subdivided {0}×{0}{1}",
            cornell.n,
            if solver == SolverKind::Progressive { "; shooting converges to the reciprocal system (F_ji := F_ij A_i/A_j), so its plateau is the form factors' reciprocity error" } else { "" }
        ),
        metric: Metric::Relative,
        settings,
        compute_reference: Box::new(move || reference.get().map(|d| d.1.clone()).unwrap_or_default()),
        approximate: Box::new(move |k| {
            let Some((sys, _)) = cornell.get() else { return Vec::new() };
            let opts = SolveOptions { tolerance: 1e-15, max_iterations: k as u32, ..SolveOptions::default() };
            let s = match solver {
                SolverKind::Jacobi => jacobi::solve(sys, &opts),
                SolverKind::GaussSeidel => gauss_seidel::solve(sys, &opts),
                _ => progressive::solve(sys, &opts),
            };
            s.map(|s| flatten(&s.b)).unwrap_or_default()
        }),
    }
}

/// Per-surface radiosities of the Cornell box, flattened.
fn per_surface(scene: &Scene, params: &Params) -> Values {
    run(scene, params)
        .map(|r| r.surfaces().iter().flat_map(|s| s.radiosity).collect())
        .unwrap_or_default()
}

/// Stochastic radiosity's noise against rays per iteration (subdivision 2), per element, against
/// the direct solution with accurate form factors.
fn stochastic_rays() -> Experiment {
    let shared: Rc<OnceCell<Option<(Scene, Elements)>>> = Rc::new(OnceCell::new());
    let scene_of = {
        let shared = shared.clone();
        move || {
            shared
                .get_or_init(|| {
                    let s = cornell_box();
                    let e = s.elements(2).ok()?;
                    Some((s, e))
                })
                .clone()
        }
    };
    let reference = scene_of.clone();
    Experiment {
        name: "radiosity-stochastic-rays-cornell-s2".into(),
        knob: "rays per iteration".into(),
        reference:
            "direct solution with 4×4-point form factors and 3×3 visibility, Cornell box 2×2".into(),
        metric: Metric::Relative,
        settings: vec![1000.0, 4000.0, 16000.0],
        compute_reference: Box::new(move || {
            let Some((s, e)) = reference() else {
                return Vec::new();
            };
            let Ok(ff) = compute(
                &s,
                &e,
                &Method::Analytic {
                    points: 4,
                    visibility: 3,
                },
            ) else {
                return Vec::new();
            };
            System::new(&e, &ff)
                .and_then(|sys| direct::solve(&sys, &SolveOptions::default()))
                .map(|d| flatten(&d.b))
                .unwrap_or_default()
        }),
        approximate: Box::new(move |rays| {
            let Some((s, e)) = scene_of() else {
                return Vec::new();
            };
            let opts = SolveOptions {
                tolerance: 1e-3,
                ..SolveOptions::default()
            };
            stochastic::solve(
                &s,
                &e,
                &opts,
                &StochasticOptions {
                    rays: rays as u32,
                    seed: 11,
                },
            )
            .map(|r| flatten(&r.b))
            .unwrap_or_default()
        }),
    }
}

/// Hierarchical radiosity's form-factor oracle (setting 1/ε) against a direct solution at
/// subdivision 6, per surface.
fn hierarchical_epsilon() -> Experiment {
    Experiment {
        name: "radiosity-hierarchical-epsilon-cornell".into(),
        knob: "1/ε of the form-factor oracle".into(),
        reference: "direct solution of the Cornell box subdivided 6×6, area-averaged per surface"
            .into(),
        metric: Metric::Relative,
        settings: vec![10.0, 20.0, 50.0],
        compute_reference: Box::new(|| {
            per_surface(
                &cornell_box(),
                &Params {
                    subdivide: 6,
                    solver: SolverKind::Direct,
                    ..Params::default()
                },
            )
        }),
        approximate: Box::new(|inv_eps| {
            let h = HierarchicalOptions {
                oracle: Oracle::FormFactor {
                    epsilon: 1.0 / inv_eps,
                },
                ..HierarchicalOptions::default()
            };
            per_surface(
                &cornell_box(),
                &Params {
                    solver: SolverKind::Hierarchical,
                    hierarchical: h,
                    solve: SolveOptions {
                        tolerance: 1e-4,
                        ..SolveOptions::default()
                    },
                    ..Params::default()
                },
            )
        }),
    }
}
