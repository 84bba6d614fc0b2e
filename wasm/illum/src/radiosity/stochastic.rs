//! Stochastic radiosity ("stochastic methods … to calculate form factors, to solve radiosity
//! equation system"): stochastic Jacobi shooting with rays, so no form factor is ever computed.
//!
//! Each iteration shoots the unshot radiosity `ΔB` of the last one as `N` rays: a ray starts on
//! element `i` with probability `p_i ∝ A_i ΔB_i` (its unshot power), at a uniform point, in a
//! cosine-distributed direction — the direction density of a Lambertian emitter, so the ray's
//! first hit `j` is drawn with probability `F_ij` exactly. It carries the power
//! `A_i ΔB_i / (p_i N)` per channel, and `j` gains `ρ_j · power / A_j` of new unshot radiosity.
//! In expectation one iteration is one Jacobi bounce `ΔB' = ρ F ΔB`; the noise of a patch falls
//! like `1/√N`. Rays that leave the scene (the Cornell box's open side) or hit a back face carry
//! their power away, as the form factors would.

use super::scene::{Elements, Rgb, Scene};
use super::solve::{not_converged, Solution, SolveOptions, SolveStats};
use super::visibility::first_hit;
use crate::error::{check_range, Error};
use crate::sample::Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Settings of stochastic radiosity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StochasticOptions {
    /// Rays per iteration (1 ..= 10⁸).
    pub rays: u32,
    pub seed: u64,
}

impl Default for StochasticOptions {
    fn default() -> Self {
        StochasticOptions {
            rays: 20_000,
            seed: 1,
        }
    }
}

/// Solves by stochastic Jacobi iterations until the unshot power is at most `tolerance` of the
/// emitted power, or for `bounces` iterations exactly. `residual` is that unshot fraction (there
/// is no matrix). The solution is an unbiased estimate whose noise falls like `1/√rays`.
pub fn solve(
    scene: &Scene,
    elements: &Elements,
    opts: &SolveOptions,
    sto: &StochasticOptions,
) -> Result<Solution, Error> {
    opts.validate()?;
    check_range("stochastic.rays", sto.rays as f64, 1.0, 1e8)?;
    let n = elements.len();
    let area = elements.areas();
    let emission: Vec<Rgb> = elements.elements.iter().map(|e| e.emission).collect();
    let power = |d: &Rgb, a: f64| a * (d[0] + d[1] + d[2]);
    let emitted: f64 = emission.iter().zip(&area).map(|(e, a)| power(e, *a)).sum();
    let mut b = emission.clone();
    let mut unshot = emission.clone();
    let mut rng = Rng::new(sto.seed);
    let mut history = Vec::new();
    let (mut iterations, mut tests, mut rays_cast, mut escaped) = (0u32, 0u64, 0u64, 0u64);
    let limit = opts.limit();
    let mut converged = emitted <= 0.0;
    let mut cdf = vec![0.0; n];
    while !converged && iterations < limit {
        let mut total = 0.0;
        for i in 0..n {
            total += power(&unshot[i], area[i]);
            cdf[i] = total;
        }
        if total <= 0.0 {
            converged = true;
            break;
        }
        let mut next = vec![[0.0; 3]; n];
        let rays = sto.rays as f64;
        for _ in 0..sto.rays {
            let x = rng.next_f64() * total;
            let i = cdf.partition_point(|&c| c <= x).min(n - 1);
            let pi = power(&unshot[i], area[i]) / total;
            if pi <= 0.0 {
                continue;
            }
            let e = &elements.elements[i];
            let origin = e.patch.sample(rng.next_f64(), rng.next_f64());
            let nrm = e.patch.normal();
            let t1 = e.patch.u.normalize_or_zero();
            let t2 = nrm.cross(t1);
            // Cosine-distributed: a uniform point on the unit disk lifted to the hemisphere.
            let (r, phi) = (rng.next_f64().sqrt(), 2.0 * PI * rng.next_f64());
            let z = (1.0 - r * r).max(0.0).sqrt();
            let dir = r * phi.cos() * t1 + r * phi.sin() * t2 + z * nrm;
            rays_cast += 1;
            let Some(hit) = first_hit(scene, origin, dir, e.source, &mut tests) else {
                escaped += 1;
                continue;
            };
            if !hit.front {
                escaped += 1;
                continue;
            }
            let j = elements.locate(scene, hit.patch, hit.a, hit.b);
            let carried = [0, 1, 2].map(|c| area[i] * unshot[i][c] / (pi * rays));
            for c in 0..3 {
                next[j][c] += elements.elements[j].rho[c] * carried[c] / area[j];
            }
        }
        for (bj, dj) in b.iter_mut().zip(&next) {
            for c in 0..3 {
                bj[c] += dj[c];
            }
        }
        unshot = next;
        iterations += 1;
        let left: f64 = unshot
            .iter()
            .zip(&area)
            .map(|(d, a)| power(d, *a))
            .sum::<f64>()
            / emitted;
        history.push(left);
        converged = left <= opts.tolerance;
    }
    let residual = if emitted > 0.0 {
        unshot
            .iter()
            .zip(&area)
            .map(|(d, a)| power(d, *a))
            .sum::<f64>()
            / emitted
    } else {
        0.0
    };
    let message = (!converged).then(|| not_converged(&history, opts.tolerance, limit));
    Ok(Solution {
        solver: "stochastic",
        b,
        iterations,
        residual,
        converged: converged
            || (opts.bounces.is_some() && iterations == limit && residual <= opts.tolerance),
        message,
        history,
        stats: SolveStats {
            rays: rays_cast,
            ray_tests: tests,
            rays_escaped: escaped,
            ..SolveStats::default()
        },
        trace: None,
        display: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radiosity::scene::furnace;

    #[test]
    fn furnace_mean_is_exact_within_noise() {
        let s = furnace(0.5, 1.0, 1.0).unwrap();
        let e = s.elements(2).unwrap();
        let sol = solve(
            &s,
            &e,
            &SolveOptions {
                tolerance: 1e-4,
                ..SolveOptions::default()
            },
            &StochasticOptions {
                rays: 20_000,
                seed: 3,
            },
        )
        .unwrap();
        assert!(sol.converged);
        // Area-weighted mean over the closed box: no ray escapes, so the power balance is exact
        // in every iteration up to the sampling of which patch receives it.
        let total_area: f64 = e.areas().iter().sum();
        let mean: f64 = sol
            .b
            .iter()
            .zip(e.areas())
            .map(|(b, a)| b[0] * a)
            .sum::<f64>()
            / total_area;
        assert!((mean - 2.0).abs() < 1e-3, "{mean}");
        for b in &sol.b {
            assert!((b[0] - 2.0).abs() < 0.1, "{b:?}");
        }
    }
}
