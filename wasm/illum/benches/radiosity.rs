//! `cargo bench -p illum --bench radiosity`: the Cornell box at about 1,000 and 4,000 elements
//! (subdivisions 7 and 14 of its 21 patches): form-factor time, solve time per solver, and in
//! the same run the dense LU solve of the same three systems (one per channel) by nalgebra, with
//! the ratio of our fastest solver to a relative error of 1e-3 against it. Prints the figures.

use illum::radiosity::form_factor::{compute, Method};
use illum::radiosity::solve::{
    direct, gauss_seidel, jacobi, progressive, Solution, SolveOptions, System,
};
use illum::radiosity::{cornell_box, stochastic, Elements, Scene};
use nalgebra::{DMatrix, DVector};
use std::time::Instant;

fn relative_error(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        for c in 0..3 {
            num += (x[c] - y[c]).powi(2);
            den += y[c] * y[c];
        }
    }
    (num / den).sqrt()
}

fn nalgebra_lu(sys: &System) -> Vec<[f64; 3]> {
    let n = sys.n;
    let mut b = vec![[0.0; 3]; n];
    for c in 0..3 {
        let m = DMatrix::from_row_slice(n, n, &sys.matrix(c));
        let e = DVector::from_iterator(n, sys.emission.iter().map(|e| e[c]));
        let x = m.lu().solve(&e).expect("non-singular");
        for i in 0..n {
            b[i][c] = x[i];
        }
    }
    b
}

/// The fewest sweeps or shots that reach `target` relative error against `reference`, and the
/// time they take: doubling the iteration budget until the error is met.
fn time_to(
    target: f64,
    reference: &[[f64; 3]],
    mut solve: impl FnMut(u32) -> Solution,
) -> (f64, u32, f64) {
    let mut k = 1;
    loop {
        let start = Instant::now();
        let s = solve(k);
        let t = start.elapsed().as_secs_f64();
        let err = relative_error(&s.b, reference);
        if err <= target || k >= 1 << 20 {
            return (t, s.iterations, err);
        }
        k *= 2;
    }
}

fn level(scene: &Scene, n: u32) {
    let e: Elements = scene.elements(n).expect("elements");
    println!("\nCornell box, subdivision {n}: {} elements", e.len());
    let start = Instant::now();
    let ff = compute(scene, &e, &Method::default()).expect("form factors");
    println!(
        "  form factors, analytic 2×2 points + visibility: {:8.3} s ({} pairs, {} shadow rays)",
        start.elapsed().as_secs_f64(),
        ff.stats.pairs_evaluated,
        ff.stats.visibility_rays
    );
    if e.len() <= 1500 {
        let start = Instant::now();
        let h = compute(
            scene,
            &e,
            &Method::Hemicube {
                resolution: 32,
                hemicubes: 1,
            },
        )
        .expect("hemicube");
        println!(
            "  form factors, hemicube 32:                      {:8.3} s ({} fragments)",
            start.elapsed().as_secs_f64(),
            h.stats.hemicube.map_or(0, |s| s.fragments)
        );
    }
    let sys = System::new(&e, &ff).expect("system");
    let start = Instant::now();
    let lu = nalgebra_lu(&sys);
    let t_lu = start.elapsed().as_secs_f64();
    println!("  nalgebra dense LU, 3 channels:                  {t_lu:8.3} s");
    if e.len() <= 1500 {
        let start = Instant::now();
        let d = direct::solve(&sys, &SolveOptions::default()).expect("direct");
        println!(
            "  ours: Gaussian elimination, 3 channels:         {:8.3} s (|Δ| to nalgebra {:.1e})",
            start.elapsed().as_secs_f64(),
            relative_error(&d.b, &lu)
        );
    } else {
        println!("  ours: Gaussian elimination: skipped (O(n³), the LU above shows the cost)");
    }
    let opts = |k: u32| SolveOptions {
        tolerance: 1e-15,
        max_iterations: k,
        ..SolveOptions::default()
    };
    let mut fastest = f64::INFINITY;
    for (name, run) in [
        (
            "jacobi",
            &mut (|k| jacobi::solve(&sys, &opts(k)).expect("jacobi"))
                as &mut dyn FnMut(u32) -> Solution,
        ),
        ("gauss-seidel", &mut |k| {
            gauss_seidel::solve(&sys, &opts(k)).expect("gs")
        }),
        ("progressive", &mut |k| {
            progressive::solve(&sys, &opts(k)).expect("progressive")
        }),
    ] {
        for target in [1e-2, 1e-3] {
            let (t, it, err) = time_to(target, &lu, &mut *run);
            println!(
                "  ours: {name:<13} to {target:.0e}: {t:8.4} s ({it} iterations, error {err:.2e})"
            );
            if target == 1e-3 && err <= target {
                fastest = fastest.min(t);
            }
        }
    }
    let start = Instant::now();
    let s = stochastic::solve(
        scene,
        &e,
        &SolveOptions {
            tolerance: 1e-3,
            ..SolveOptions::default()
        },
        &stochastic::StochasticOptions {
            rays: 20_000,
            seed: 1,
        },
    )
    .expect("stochastic");
    println!("  ours: stochastic, 20k rays/iteration: {:8.3} s ({} iterations, error {:.2e} — includes the form factors' own error)", start.elapsed().as_secs_f64(), s.iterations, relative_error(&s.b, &lu));
    println!(
        "  ratio, our fastest to 1e-3 / nalgebra LU: {:.4} (< 1: ours is faster)",
        fastest / t_lu
    );
}

fn main() {
    let scene = cornell_box();
    for n in [7, 14] {
        level(&scene, n);
    }
}
