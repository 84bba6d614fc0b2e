//! The solvers of the radiosity equation: the furnace's exact `B = E/(1 − ρ)`, iteration counts
//! against their closed forms as ρ → 1, singular systems, every solver against the direct
//! solution, bounces, traces.

use glam::DVec3;
use illum::radiosity::form_factor::{compute, Method};
use illum::radiosity::solve::{
    direct, gauss_seidel, jacobi, progressive, SolveOptions, Step, System,
};
use illum::radiosity::{cornell_box, furnace, Patch, Scene, ScenePatch};

fn furnace_system(rho: f64, n: u32, method: Method) -> System {
    let s = furnace(rho, 2.0, 1.0).unwrap();
    let e = s.elements(n).unwrap();
    let ff = compute(&s, &e, &method).unwrap();
    System::new(&e, &ff).unwrap()
}

const ANALYTIC: Method = Method::Analytic {
    points: 2,
    visibility: 1,
};

#[test]
fn furnace_is_exact_for_every_solver() {
    for rho in [0.5, 0.9, 0.99, 0.999] {
        let want = 2.0 / (1.0 - rho);
        for method in [
            ANALYTIC,
            Method::Hemicube {
                resolution: 16,
                hemicubes: 1,
            },
        ] {
            let sys = furnace_system(rho, 2, method);
            let d = direct::solve(&sys, &SolveOptions::default()).unwrap();
            for b in &d.b {
                for c in b {
                    assert!((c - want).abs() < 1e-9 * want, "ρ {rho}: {c} vs {want}");
                }
            }
            let opts = SolveOptions {
                tolerance: 1e-10,
                max_iterations: 2_000_000,
                ..SolveOptions::default()
            };
            // Shooting uses F_ij A_i / A_j for F_ji: exact for the analytic factors (exactly
            // reciprocal here), and for the hemicube's only against its own reciprocal system.
            let shot = progressive::solve(&sys, &opts).unwrap();
            let reference = if matches!(method, Method::Hemicube { .. }) {
                direct::solve(&sys.reciprocal(), &SolveOptions::default())
                    .unwrap()
                    .b
            } else {
                d.b.clone()
            };
            for s in [
                jacobi::solve(&sys, &opts).unwrap(),
                gauss_seidel::solve(&sys, &opts).unwrap(),
                shot,
            ] {
                assert!(s.converged, "{} ρ {rho}", s.solver);
                let reference = if s.solver == "progressive" {
                    reference.clone()
                } else {
                    d.b.clone()
                };
                let err =
                    s.b.iter()
                        .zip(&reference)
                        .flat_map(|(b, r)| (0..3).map(move |c| (b[c] - r[c]).abs() / want))
                        .fold(0.0, f64::max);
                // The update bound: what is left is at most the last update / (1 − ρ).
                assert!(
                    err < 1e-10 / (1.0 - rho) * 1.01,
                    "{} ρ {rho}: {err}",
                    s.solver
                );
                if s.solver != "progressive" {
                    assert!(s.residual < 1e-9, "{} {}", s.solver, s.residual);
                }
            }
        }
    }
}

#[test]
fn iterations_grow_like_one_over_one_minus_rho() {
    let tol = 1e-6;
    let opts = SolveOptions {
        tolerance: tol,
        ..SolveOptions::default()
    };
    let mut last = [0u32; 3];
    for rho in [0.5, 0.9, 0.99, 0.999] {
        let sys = furnace_system(rho, 1, ANALYTIC);
        let j = jacobi::solve(&sys, &opts).unwrap();
        // Jacobi from B⁰ = E: the k-th update is exactly ρᵏ E, so it stops at
        // k = ⌈ln tol / ln ρ⌉ ≈ ln(1/tol) / (1 − ρ).
        let want = (tol.ln() / rho.ln()).ceil() as u32;
        assert!(
            j.iterations.abs_diff(want) <= 1,
            "ρ {rho}: {} vs {want}",
            j.iterations
        );
        let g = gauss_seidel::solve(&sys, &opts).unwrap();
        let p = progressive::solve(&sys, &opts).unwrap();
        assert!(g.iterations <= j.iterations);
        let counts = [j.iterations, g.iterations, p.iterations];
        // (1 − ρ) · iterations stays within a small band: the 1/(1 − ρ) growth.
        for (k, &it) in counts.iter().enumerate() {
            let scaled = it as f64 * (1.0 - rho);
            assert!(
                scaled > 0.5 && scaled < 6.0 * 14.0,
                "solver {k} ρ {rho}: {it}"
            );
            if rho > 0.9 {
                let ratio = it as f64 / last[k] as f64;
                assert!(
                    (7.0..13.0).contains(&ratio),
                    "solver {k} ρ {rho}: {it} after {}",
                    last[k]
                );
            }
        }
        last = counts;
    }
}

#[test]
fn rho_one_in_a_closed_scene_is_singular_for_every_solver() {
    let sys = furnace_system(1.0, 2, ANALYTIC);
    let opts = SolveOptions::default();
    for r in [
        direct::solve(&sys, &opts),
        jacobi::solve(&sys, &opts),
        gauss_seidel::solve(&sys, &opts),
        progressive::solve(&sys, &opts),
    ] {
        let e = r.unwrap_err().to_string();
        assert!(e.contains("singular"), "{e}");
    }
}

#[test]
fn running_out_of_iterations_near_rho_one_is_reported_not_hidden() {
    let sys = furnace_system(0.9999, 1, ANALYTIC);
    let opts = SolveOptions {
        tolerance: 1e-8,
        max_iterations: 200,
        ..SolveOptions::default()
    };
    for s in [
        jacobi::solve(&sys, &opts).unwrap(),
        gauss_seidel::solve(&sys, &opts).unwrap(),
        progressive::solve(&sys, &opts).unwrap(),
    ] {
        assert!(!s.converged);
        let m = s.message.clone().unwrap();
        assert!(m.contains("more are needed"), "{m}");
        assert!(s.b.iter().flat_map(|b| b.iter()).all(|x| x.is_finite()) && s.residual.is_finite());
    }
}

#[test]
fn emitters_only_and_dark_scenes() {
    let mut s = furnace(0.0, 3.0, 1.0).unwrap();
    let e = s.elements(2).unwrap();
    let sys = System::new(&e, &compute(&s, &e, &ANALYTIC).unwrap()).unwrap();
    for sol in [
        direct::solve(&sys, &SolveOptions::default()).unwrap(),
        jacobi::solve(&sys, &SolveOptions::default()).unwrap(),
    ] {
        assert!(sol.b.iter().all(|b| *b == [3.0; 3]), "{}", sol.solver);
    }
    for p in &mut s.patches {
        p.emission = [0.0; 3];
        p.rho = [0.5; 3];
    }
    let e = s.elements(1).unwrap();
    let sys = System::new(&e, &compute(&s, &e, &ANALYTIC).unwrap()).unwrap();
    let sol = progressive::solve(&sys, &SolveOptions::default()).unwrap();
    assert!(sol.converged && sol.iterations == 0 && sol.b.iter().all(|b| *b == [0.0; 3]));
}

#[test]
fn two_patches_by_hand() {
    // Two opposed unit squares at distance 1: B1 = E1 + ρ1 F12 B2, B2 = E2 + ρ2 F21 B1, so
    // B1 = (E1 + ρ1 F12 E2) / (1 − ρ1 ρ2 F12 F21).
    let f = illum::radiosity::form_factor::closed_form::parallel_rectangles(1.0, 1.0, 1.0);
    let a = Patch::parallelogram(DVec3::ZERO, DVec3::X, DVec3::Y);
    let b = Patch::parallelogram(DVec3::Z, DVec3::Y, DVec3::X);
    let scene = Scene {
        patches: vec![
            ScenePatch {
                name: "a".into(),
                patch: a,
                rho: [0.3, 0.6, 0.9],
                emission: [1.0, 0.0, 2.0],
            },
            ScenePatch {
                name: "b".into(),
                patch: b,
                rho: [0.8, 0.5, 0.2],
                emission: [0.0, 4.0, 1.0],
            },
        ],
    };
    let e = scene.elements(1).unwrap();
    let ff = compute(
        &scene,
        &e,
        &Method::Analytic {
            points: 12,
            visibility: 1,
        },
    )
    .unwrap();
    assert!((ff.get(0, 1) - f).abs() < 1e-6, "{}", ff.get(0, 1));
    let f12 = ff.get(0, 1);
    let sys = System::new(&e, &ff).unwrap();
    let sol = direct::solve(&sys, &SolveOptions::default()).unwrap();
    for c in 0..3 {
        let (e1, e2, r1, r2) = (
            scene.patches[0].emission[c],
            scene.patches[1].emission[c],
            scene.patches[0].rho[c],
            scene.patches[1].rho[c],
        );
        let b1 = (e1 + r1 * f12 * e2) / (1.0 - r1 * r2 * f12 * f12);
        let b2 = e2 + r2 * f12 * b1;
        assert!((sol.b[0][c] - b1).abs() < 1e-14 && (sol.b[1][c] - b2).abs() < 1e-14);
    }
    // One bounce of Jacobi: E + ρFE.
    let one = jacobi::solve(
        &sys,
        &SolveOptions {
            bounces: Some(1),
            ..SolveOptions::default()
        },
    )
    .unwrap();
    assert_eq!(one.iterations, 1);
    for c in 0..3 {
        let want = scene.patches[0].emission[c]
            + scene.patches[0].rho[c] * f12 * scene.patches[1].emission[c];
        assert!((one.b[0][c] - want).abs() < 1e-15);
    }
    for r in [
        direct::solve(
            &sys,
            &SolveOptions {
                bounces: Some(2),
                ..SolveOptions::default()
            },
        ),
        progressive::solve(
            &sys,
            &SolveOptions {
                bounces: Some(2),
                ..SolveOptions::default()
            },
        ),
    ] {
        assert!(r.unwrap_err().to_string().starts_with("bounces"));
    }
}

#[test]
fn every_solver_agrees_with_the_direct_solution_in_the_cornell_box() {
    let s = cornell_box();
    let e = s.elements(2).unwrap();
    let ff = compute(&s, &e, &ANALYTIC).unwrap();
    let sys = System::new(&e, &ff).unwrap();
    let d = direct::solve(&sys, &SolveOptions::default()).unwrap();
    assert!(d.residual < 1e-12);
    let scale =
        d.b.iter()
            .flat_map(|b| b.iter())
            .fold(0.0f64, |m, x| m.max(*x));
    let opts = SolveOptions {
        tolerance: 1e-9,
        trace: true,
        ..SolveOptions::default()
    };
    // Shooting solves the reciprocal system (see System::reciprocal).
    let d_shoot = direct::solve(&sys.reciprocal(), &SolveOptions::default()).unwrap();
    for sol in [
        jacobi::solve(&sys, &opts).unwrap(),
        gauss_seidel::solve(&sys, &opts).unwrap(),
        progressive::solve(&sys, &opts).unwrap(),
    ] {
        assert!(sol.converged, "{}", sol.solver);
        let reference = if sol.solver == "progressive" {
            &d_shoot.b
        } else {
            &d.b
        };
        let err = sol
            .b
            .iter()
            .zip(reference)
            .flat_map(|(a, b)| (0..3).map(move |c| (a[c] - b[c]).abs()))
            .fold(0.0, f64::max);
        assert!(err < 1e-7 * scale, "{}: {err}", sol.solver);
        // Light is only ever added: every B_i at least E_i.
        assert!(sol
            .b
            .iter()
            .zip(&sys.emission)
            .all(|(b, e)| (0..3).all(|c| b[c] >= e[c])));
        let trace = sol.trace.unwrap();
        assert!(!trace.steps.is_empty());
    }
    // Progressive: the light shoots first, and each shot zeroes the shooter's unshot ΔB.
    let p = progressive::solve(
        &sys,
        &SolveOptions {
            trace: true,
            max_iterations: 5,
            ..SolveOptions::default()
        },
    )
    .unwrap();
    let steps = p.trace.unwrap().steps;
    let Step::Shot {
        shooter, unshot, ..
    } = &steps[0]
    else {
        panic!("not a shot")
    };
    assert_eq!(s.patches[e.elements[*shooter].source].name, "light");
    assert_eq!(unshot[*shooter], [0.0; 3]);
    // The ambient-corrected display is brighter than B while light is unshot.
    let display = p.display.unwrap();
    assert!(display
        .iter()
        .zip(&p.b)
        .all(|(d, b)| (0..3).all(|c| d[c] >= b[c])));
}

fn per_surface(
    scene: &Scene,
    params: &illum::radiosity::Params,
) -> (
    Vec<illum::radiosity::run::SurfaceRadiosity>,
    illum::radiosity::Run,
) {
    let r = illum::radiosity::run(scene, params).unwrap();
    (r.surfaces(), r)
}

#[test]
fn hierarchical_and_stochastic_agree_with_the_direct_solution_per_surface() {
    use illum::radiosity::{Params, SolverKind};
    let scene = cornell_box();
    let direct_params = Params {
        subdivide: 6,
        solver: SolverKind::Direct,
        ..Params::default()
    };
    let (want, _) = per_surface(&scene, &direct_params);
    // Both differ from the direct solution by discretization (links vs a uniform mesh; exact ray
    // visibility vs point-sampled visibility) and, for stochastic, noise: a few per cent.
    for (solver, tol) in [
        (SolverKind::Hierarchical, 0.06),
        (SolverKind::Stochastic, 0.07),
    ] {
        let (got, run) = per_surface(
            &scene,
            &Params {
                subdivide: 6,
                solver,
                solve: SolveOptions {
                    tolerance: 1e-4,
                    ..SolveOptions::default()
                },
                stochastic: illum::radiosity::stochastic::StochasticOptions {
                    rays: 60_000,
                    seed: 7,
                },
                ..Params::default()
            },
        );
        assert!(run.solution.converged, "{solver:?}");
        for (g, w) in got.iter().zip(&want) {
            assert_eq!(g.name, w.name);
            assert!((g.area - w.area).abs() < 1e-6 * w.area);
            for c in 0..3 {
                let rel = (g.radiosity[c] - w.radiosity[c]).abs() / w.radiosity[c].max(1e-3);
                assert!(
                    rel < tol,
                    "{solver:?} {} channel {c}: {} vs {}",
                    g.name,
                    g.radiosity[c],
                    w.radiosity[c]
                );
            }
        }
        if solver == SolverKind::Hierarchical {
            let h = run.hierarchy.unwrap();
            assert!(h.links < h.uniform_interactions, "{h:?}");
            assert!(run.links.unwrap().len() as u64 == h.links);
        }
    }
}

#[test]
fn hierarchical_furnace_and_singular() {
    use illum::radiosity::hierarchical::{solve, HierarchicalOptions, Oracle};
    let s = furnace(0.9, 1.0, 1.0).unwrap();
    let opts = SolveOptions {
        tolerance: 1e-9,
        ..SolveOptions::default()
    };
    // The area oracle links leaves of one level: each leaf's links tile the box, so the
    // furnace is exact to quadrature accuracy.
    let uniform = HierarchicalOptions {
        oracle: Oracle::Area { max_area: 0.01 },
        ..HierarchicalOptions::default()
    };
    let (sol, _) = solve(&s, &opts, &uniform).unwrap();
    assert!(sol.converged);
    assert!(
        sol.b.iter().all(|b| (b[0] - 10.0).abs() < 1e-6),
        "{:?}",
        sol.b[0]
    );
    // The form-factor oracle pushes an ancestor's average share to every leaf below it: each
    // link errs by up to about ε, and near edges those errors add up, amplified by 1/(1 − ρ) = 10
    // here; the area-weighted mean stays within 10 %.
    let (sol, h) = solve(&s, &opts, &HierarchicalOptions::default()).unwrap();
    let leaves = h.leaves();
    let areas: Vec<f64> = leaves.iter().map(|&k| h.nodes[k].patch.area()).collect();
    let mean =
        sol.b.iter().zip(&areas).map(|(b, a)| b[0] * a).sum::<f64>() / areas.iter().sum::<f64>();
    assert!((mean - 10.0).abs() < 0.1 * 10.0, "{mean}");
    assert!(h.stats.links < h.stats.uniform_interactions / 20);
    let s = furnace(1.0, 1.0, 1.0).unwrap();
    let e = solve(
        &s,
        &SolveOptions::default(),
        &HierarchicalOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("singular"), "{e}");
}
