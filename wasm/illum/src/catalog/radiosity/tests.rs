use super::super::{Screen, Session};
use crate::measure::InstantClock;
use crate::radiosity::form_factor::analytic::{self, AnalyticOptions};
use crate::radiosity::form_factor::closed_form;
use crate::radiosity::form_factor::hemicube::{self, HemicubeOptions};
use crate::radiosity::form_factor::monte_carlo::{self, Estimator};
use crate::radiosity::form_factor::{compute, Method};
use crate::radiosity::solve::{gauss_seidel, SolveOptions, System};
use crate::radiosity::Patch;
use serde_json::{json, Value};

fn session() -> Session {
    Session::new(Box::new(InstantClock::new()))
}

fn render(s: &mut Session, name: &str, params: Value, side: u32) -> super::super::Rendered {
    s.render(name, &params.to_string(), &Screen::new(side, side))
        .unwrap_or_else(|e| panic!("{name} {params}: {e}"))
}

fn error(s: &mut Session, name: &str, params: Value) -> String {
    match s.render(name, &params.to_string(), &Screen::new(16, 16)) {
        Ok(_) => panic!("{name} {params}: no error"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn the_camera_and_the_display_change_without_a_new_solve() {
    let mut s = session();
    let solve = json!({"subdivide": 2});
    let a = render(&mut s, "radiosity-scene", json!({"solve": solve}), 48);
    let summary = a.stats["summary"].clone();
    assert!(summary["form_factor_seconds"].as_f64().unwrap() > 0.0);
    for change in [
        json!({"solve": solve, "view": {"yaw": 30, "pitch": -10}}),
        json!({"solve": solve, "interpolation": "flat", "mesh": true}),
        json!({"solve": solve, "exposure": 2.5}),
    ] {
        let b = render(&mut s, "radiosity-scene", change.clone(), 48);
        assert_eq!(
            b.stats["cache"]["built"], 0,
            "{change}: {}",
            b.stats["cache"]
        );
        assert_eq!(b.stats["summary"], summary, "{change}");
        assert_ne!(b.images[0], a.images[0], "{change}");
    }
    // A new solver of the same geometry solves again but reuses the form factors.
    let c = render(
        &mut s,
        "radiosity-scene",
        json!({"solve": {"subdivide": 2, "solver": "jacobi"}}),
        48,
    );
    assert_eq!(c.stats["summary"]["form_factors_reused"], true);
    let d = render(
        &mut s,
        "radiosity-scene",
        json!({"solve": {"subdivide": 3}}),
        48,
    );
    assert!(d.stats["cache"]["built"].as_u64().unwrap() > 0);
}

#[test]
fn a_stepped_solve_gives_the_solve_of_one_request() {
    let mut s = session();
    let p = json!({"solve": {"subdivide": 3}, "budget_ms": 1});
    let mut requests = 0;
    let mut last = 0;
    let summary = loop {
        let r = s.trace("radiosity-solve", &p.to_string()).unwrap();
        requests += 1;
        if r["finished"] == true {
            break r["summary"].clone();
        }
        assert_eq!(r["phase"], "form factors");
        let done = r["done"].as_u64().unwrap();
        assert!(done > last && done < r["total"].as_u64().unwrap());
        last = done;
    };
    assert!(requests > 2, "{requests} requests");
    let one = session()
        .render(
            "radiosity-scene",
            &json!({"solve": {"subdivide": 3}}).to_string(),
            &Screen::new(8, 8),
        )
        .unwrap()
        .stats["summary"]
        .clone();
    for k in ["iterations", "residual", "converged", "elements"] {
        assert_eq!(summary[k], one[k], "{k}");
    }
    // The picture takes the finished solve.
    let r = render(
        &mut s,
        "radiosity-scene",
        json!({"solve": {"subdivide": 3}}),
        16,
    );
    assert_eq!(r.stats["summary"]["iterations"], summary["iterations"]);
    // Progressive refinement with hemicube rows on demand is stepped shot by shot.
    let p = json!({"solve": {"subdivide": 2, "solver": "progressive", "form_factors": "hemicube", "resolution": 16}, "budget_ms": 1});
    let first = s.trace("radiosity-solve", &p.to_string()).unwrap();
    assert_eq!(first["phase"], "shooting");
}

/// In the furnace `B = E / (1 − ρ)` on every patch, so every pixel of the box shows the display
/// value `(exposure · E / (1 − ρ))^(1/2.2)`, Gouraud or flat.
#[test]
fn the_furnace_shows_its_closed_form_radiosity() {
    let mut s = session();
    let (rho, e, exposure) = (0.6, 0.1, 0.8);
    let b = e / (1.0 - rho);
    let want = crate::image::to_byte(((exposure * b) as f32).powf(1.0 / 2.2));
    for interpolation in ["gouraud", "flat"] {
        let params = json!({"solve": {"scene": "furnace", "rho": rho, "emission": e, "subdivide": 3, "solver": "direct"},
            "interpolation": interpolation, "exposure": exposure});
        let r = render(&mut s, "radiosity-scene", params, 64);
        let img = &r.images[0];
        let centre = (32 * 64 + 32) * 4;
        for c in 0..3 {
            assert!(
                (img.pixels[centre + c] as i32 - want as i32).abs() <= 1,
                "{interpolation}"
            );
        }
        let max = r.stats["max"][0].as_f64().unwrap();
        assert!((max - b).abs() < 1e-9 * b, "{max} vs {b}");
    }
}

#[test]
fn the_steps_are_the_solvers_own() {
    let mut s = session();
    let p = json!({"subdivide": 2, "solver": "gauss-seidel"});
    let t = s.trace("radiosity-steps", &p.to_string()).unwrap();
    let steps = t["steps"].as_array().unwrap();
    assert_eq!(steps.len() as u64, t["iterations"].as_u64().unwrap() + 1);
    // The state after sweep 2 is Gauss–Seidel stopped after two sweeps.
    let scene = crate::radiosity::cornell_box();
    let el = scene.elements(2).unwrap();
    let ff = compute(&scene, &el, &Method::default()).unwrap();
    let sys = System::new(&el, &ff).unwrap();
    let two = gauss_seidel::solve(
        &sys,
        &SolveOptions {
            max_iterations: 2,
            tolerance: 1e-15,
            ..SolveOptions::default()
        },
    )
    .unwrap();
    let steps_rc = super::steps::steps(&mut s, &serde_json::from_value(p).unwrap()).unwrap();
    assert_eq!(steps_rc.states[2].b, two.b);
    // Errors fall; the last is tiny.
    let errors: Vec<f64> = steps.iter().map(|x| x["error"].as_f64().unwrap()).collect();
    assert!(errors.windows(2).all(|w| w[1] < w[0]), "{errors:?}");
    assert!(*errors.last().unwrap() < 1e-5);

    // Shooting: each shooter has the largest unshot power of the state before its shot.
    let p = json!({"subdivide": 2, "solver": "progressive"});
    let shots = super::steps::steps(&mut s, &serde_json::from_value(p.clone()).unwrap()).unwrap();
    let area = el.areas();
    for k in 1..20 {
        let before = shots.states[k - 1]
            .unshot
            .clone()
            .unwrap_or_else(|| shots.states[0].b.clone());
        // The first of equals wins, as in the pseudocode's selection.
        let power = |i: usize| area[i] * before[i].iter().sum::<f64>();
        let best = (0..area.len()).fold(0, |b, i| if power(i) > power(b) { i } else { b });
        assert_eq!(shots.states[k].shooter, Some(best), "shot {k}");
    }
    // The picture after a shot outlines its shooter and shows its unshot radiosity.
    let start = render(
        &mut s,
        "radiosity-scene",
        json!({"solve": p, "step": 0, "show": "unshot"}),
        16,
    );
    assert_eq!(start.stats["step"]["k"], 0);
    let view = json!({"solve": p, "step": 5, "show": "unshot"});
    let r = render(&mut s, "radiosity-scene", view, 32);
    assert_eq!(r.stats["highlight"], json!(shots.states[5].shooter));
    assert_eq!(r.stats["step"]["k"], 5);
    for solver in ["jacobi", "stochastic", "hierarchical", "direct"] {
        let t = s
            .trace(
                "radiosity-steps",
                &json!({"subdivide": 1, "solver": solver, "rays": 2000}).to_string(),
            )
            .unwrap();
        let last = t["steps"].as_array().unwrap().last().unwrap()["error"]
            .as_f64()
            .unwrap();
        assert!(last < 0.05, "{solver}: {last}");
    }
}

#[test]
fn the_hemicube_row_sums_its_surfaces() {
    let mut s = session();
    let r = render(
        &mut s,
        "hemicube",
        json!({"patch": 4, "resolution": 16}),
        64,
    );
    assert_eq!(r.images.len(), 2);
    let st = &r.stats;
    assert_eq!(st["surface"], "floor");
    let per: f64 = st["per_surface"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["form_factor"].as_f64().unwrap())
        .sum();
    let sum = st["row_sum"].as_f64().unwrap();
    assert!(
        (per - sum).abs() < 1e-12 && sum > 0.3 && sum < 1.0,
        "{per} {sum}"
    );
    // A floor patch never sees the floor; in the closed furnace a row sums to 1.
    assert_eq!(st["per_surface"][0]["form_factor"], 0.0);
    let f = render(
        &mut s,
        "hemicube",
        json!({"solve": {"scene": "furnace", "subdivide": 2}, "patch": 1, "resolution": 8}),
        32,
    );
    assert!((f.stats["row_sum"].as_f64().unwrap() - 1.0).abs() < 1e-9);
}

#[test]
fn the_matrix_is_i_minus_rho_f_and_its_solution_solves_it() {
    let mut s = session();
    let r = render(
        &mut s,
        "radiosity-matrix",
        json!({"row": 8, "column": 2, "channel": 1}),
        42,
    );
    let m = &r.stats;
    let n = m["n"].as_u64().unwrap() as usize;
    assert_eq!(n, 21);
    let at = |i: usize, j: usize| m["matrix"][i * n + j].as_f64().unwrap();
    assert_eq!(at(3, 3), 1.0);
    let rho = m["rho"][8].as_f64().unwrap();
    assert!((at(8, 2) + rho * m["f_ij"].as_f64().unwrap()).abs() < 1e-15);
    // Row 8 is the light: (I − ρF)B = E there, to rounding.
    let (lhs, e) = (m["lhs"].as_f64().unwrap(), m["e"][8].as_f64().unwrap());
    assert!(e > 0.0 && (lhs - e).abs() < 1e-9 * e, "{lhs} vs {e}");
}

#[test]
fn the_form_factor_trace_is_what_the_cli_computes() {
    let mut s = session();
    let p = json!({"target": {"centre": [0.2, -0.1, 0.9], "tilt": 20, "turn": 35}, "resolution": 16, "samples": 100, "seed": 3});
    let a = s.trace("form-factor", &p.to_string()).unwrap();
    let from = Patch::parse(a["from"].as_str().unwrap(), "--from").unwrap();
    let to = Patch::parse(a["to"].as_str().unwrap(), "--to").unwrap();
    let f = analytic::patch_to_patch(&from, &to, &AnalyticOptions::default())
        .unwrap()
        .form_factor;
    let opts = HemicubeOptions {
        resolution: 16,
        hemicubes: 1,
    };
    let h = hemicube::patch_to_patch(&from, &to, &opts).unwrap().0;
    let m = monte_carlo::patch_to_patch(&from, &to, 100, 3, Estimator::PointPolygon)
        .unwrap()
        .form_factor;
    assert_eq!(a["analytic"]["form_factor"].as_f64().unwrap(), f);
    assert_eq!(a["hemicube"]["form_factor"].as_f64().unwrap(), h);
    assert_eq!(a["montecarlo"]["form_factor"].as_f64().unwrap(), m);
    let n = &a["nusselt"];
    assert!((n["covered_fraction"].as_f64().unwrap() - n["exact"].as_f64().unwrap()).abs() < 2e-3);
    // Parallel opposed unit squares at distance 1: Howell C-11.
    let p = json!({"target": {"centre": [0, 0, 1], "tilt": 0, "width": 1, "height": 1}});
    let a = s.trace("form-factor", &p.to_string()).unwrap();
    let want = closed_form::parallel_rectangles(1.0, 1.0, 1.0);
    assert!((a["analytic"]["form_factor"].as_f64().unwrap() - want).abs() < 1e-9);
    assert!(!a["lines"].as_array().unwrap().is_empty());
}

#[test]
fn picks_and_links_and_errors_that_name_the_field() {
    let mut s = session();
    let pick = |s: &mut Session, x: f64| {
        s.trace(
            "radiosity-pick",
            &json!({"x": x, "y": 128, "width": 256, "height": 256}).to_string(),
        )
        .unwrap()["surface"]
            .clone()
    };
    assert_eq!(pick(&mut s, 15.0), "left");
    assert_eq!(pick(&mut s, 245.0), "right");
    let l = s
        .trace(
            "radiosity-links",
            &json!({"solve": {"solver": "hierarchical", "epsilon": 0.2}, "max_links": 50})
                .to_string(),
        )
        .unwrap();
    assert!(l["lines"].as_array().unwrap().len() <= 50);
    assert!(l["receiver_links"].as_u64().unwrap() < l["links"].as_u64().unwrap());
    for (name, params, path) in [
        ("radiosity-scene", json!({"step": 9999}), "step"),
        ("radiosity-scene", json!({"show": "unshot"}), "show"),
        (
            "radiosity-scene",
            json!({"solve": {"solver": "gauss-seidel", "bounces": 2}}),
            "solve.bounces",
        ),
        (
            "radiosity-scene",
            json!({"solve": {"subdivide": 99}}),
            "solve.subdivide",
        ),
        ("hemicube", json!({"patch": 5000}), "patch"),
        ("hemicube", json!({"resolution": 15}), "resolution"),
        ("radiosity-matrix", json!({"row": 40}), "row"),
        (
            "radiosity-matrix",
            json!({"solve": {"subdivide": 3}}),
            "solve.subdivide",
        ),
    ] {
        let e = error(&mut s, name, params.clone());
        assert!(e.starts_with(&format!("{path}:")), "{name} {params}: {e}");
    }
    let e = s
        .trace(
            "radiosity-links",
            &json!({"solve": {"solver": "direct"}}).to_string(),
        )
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("solve.solver:"), "{e}");
}
