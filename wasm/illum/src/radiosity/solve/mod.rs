//! Solving the radiosity equation `B_i = E_i + ρ_i Σ_j F_ij B_j`, i.e. `(I − ρF) B = E` per RGB
//! channel ("Radiosity Equation"): Gaussian elimination ([`direct`]), Jacobi ([`jacobi`]),
//! Gauss–Seidel "gathering" ([`gauss_seidel`]), Southwell / progressive refinement "shooting"
//! ([`progressive`]); hierarchical and stochastic radiosity, which work on the scene rather than
//! on a matrix, live in [`super::hierarchical`] and [`super::stochastic`].
//!
//! Every solver reports iterations, the residual and whether it converged. The residual is
//! always the exact relative residual `‖E − (I − ρF) B‖∞ / ‖E‖∞` of the returned `B`; the
//! iterative solvers stop when their last update (the change of `B` in a sweep, or the largest
//! unshot `ΔB`) falls to `tolerance · ‖E‖∞`. A system whose every row reflects all it receives
//! (`ρ_i Σ_j F_ij = 1` for all `i`: `ρ = 1` in a closed scene) has no finite solution and is an
//! error for every solver; as `ρ → 1` the iterations needed grow like `1/(1 − ρ)`, and running
//! out of them is reported as `converged: false` with an estimate of how many more are needed.

pub mod direct;
pub mod gauss_seidel;
pub mod jacobi;
pub mod progressive;

use super::form_factor::FormFactors;
use super::scene::{Elements, Rgb};
use crate::error::{check_range, Error};
use serde::{Deserialize, Serialize};

/// The linear system of a subdivided scene: `F` dense and row-major, `ρ`, `E` and `A` per element.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    pub n: usize,
    pub f: Vec<f64>,
    pub rho: Vec<Rgb>,
    pub emission: Vec<Rgb>,
    pub area: Vec<f64>,
}

/// Settings shared by the solvers; the front end sends them as JSON.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SolveOptions {
    /// Stop when the last update is at most `tolerance · ‖E‖∞` (in `[10⁻¹⁵, 1]`).
    pub tolerance: f64,
    /// Most sweeps (Jacobi, Gauss–Seidel, hierarchical), shots (progressive) or iterations
    /// (stochastic), 1 ..= 10⁷.
    pub max_iterations: u32,
    /// Stop after this many bounces of light (Jacobi, hierarchical, stochastic: one iteration
    /// is one bounce exactly). Gauss–Seidel and shooting mix bounces within a step and the
    /// direct solver has none, so they reject it.
    pub bounces: Option<u32>,
    /// Record a step trace (`B` after every sweep or shot).
    pub trace: bool,
    /// Most steps a trace keeps (the rest still run, unrecorded).
    pub max_trace_steps: u32,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            tolerance: 1e-6,
            max_iterations: 100_000,
            bounces: None,
            trace: false,
            max_trace_steps: 500,
        }
    }
}

impl SolveOptions {
    pub fn validate(&self) -> Result<(), Error> {
        check_range("tolerance", self.tolerance, 1e-15, 1.0)?;
        check_range("max_iterations", self.max_iterations as f64, 1.0, 1e7)?;
        if let Some(b) = self.bounces {
            check_range("bounces", b as f64, 0.0, 1e7)?;
        }
        Ok(())
    }

    /// The iteration limit: `bounces` when set, else `max_iterations`.
    pub fn limit(&self) -> u32 {
        self.bounces.unwrap_or(self.max_iterations)
    }

    /// An error for a solver that has no notion of a bounce.
    pub fn reject_bounces(&self, solver: &str, why: &str) -> Result<(), Error> {
        match self.bounces {
            Some(_) => Err(Error::param(
                "bounces",
                format!("the {solver} solver {why}; use jacobi, hierarchical or stochastic"),
            )),
            None => Ok(()),
        }
    }
}

/// One step of a solver's trace, recorded while it runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Step {
    /// After one Jacobi or Gauss–Seidel sweep ("gathering": every `B_i` recomputed from all
    /// `B_j`): `B` per patch and the sweep's update `max |ΔB| / ‖E‖∞`.
    Sweep {
        sweep: u32,
        b: Vec<Rgb>,
        update: f64,
    },
    /// After one shot of progressive refinement: the shooter `i`, its power `A_i ΔB_i` (summed
    /// over the channels) and the `ΔB_i` it shot, then `B` and the unshot `ΔB` per patch, and the
    /// ambient term added for display.
    Shot {
        shot: u32,
        shooter: usize,
        power: f64,
        delta_b: Rgb,
        b: Vec<Rgb>,
        unshot: Vec<Rgb>,
        ambient: Rgb,
    },
}

/// The recorded steps.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Trace {
    pub steps: Vec<Step>,
    /// Steps run but not recorded (beyond `max_trace_steps`).
    pub unrecorded: u32,
}

/// The work a solve did, by kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct SolveStats {
    /// Multiply-adds `F_ij · B_j` (per RGB triple).
    pub interactions: u64,
    /// Form-factor rows used (progressive: one per shot; computed once each on demand).
    pub rows_used: u64,
    /// Rows never needed, so never computed (progressive with on-demand rows: never shot).
    pub rows_skipped: u64,
    /// Stochastic radiosity: rays shot, ray–patch tests, and rays that left the scene or hit a
    /// back face (their power is absorbed, as the form factors would have it).
    pub rays: u64,
    pub ray_tests: u64,
    pub rays_escaped: u64,
}

/// A solution of the radiosity system.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Solution {
    pub solver: &'static str,
    /// `B_i` per element.
    pub b: Vec<Rgb>,
    /// Sweeps, shots or iterations (1 for the direct solver).
    pub iterations: u32,
    /// The exact relative residual `‖E − (I − ρF)B‖∞ / ‖E‖∞` (0 when `E = 0`); for stochastic
    /// radiosity, which has no matrix, the unshot power fraction.
    pub residual: f64,
    pub converged: bool,
    /// Why it did not converge, when it did not.
    pub message: Option<String>,
    /// The update after each iteration (relative to `‖E‖∞`): the convergence plot.
    pub history: Vec<f64>,
    pub stats: SolveStats,
    pub trace: Option<Trace>,
    /// Progressive refinement's `B + ρ·ambient` for display (Cohen et al. 1988).
    pub display: Option<Vec<Rgb>>,
}

/// `‖E‖∞` over all channels.
pub fn max_norm(v: &[Rgb]) -> f64 {
    v.iter()
        .flat_map(|c| c.iter())
        .fold(0.0f64, |m, x| m.max(x.abs()))
}

impl System {
    /// The system of `elements` with form factors `ff` (same element count).
    pub fn new(elements: &Elements, ff: &FormFactors) -> Result<System, Error> {
        if ff.n != elements.len() {
            return Err(Error::Invalid(format!(
                "form factors for {} elements, but the scene has {}",
                ff.n,
                elements.len()
            )));
        }
        Ok(System {
            n: ff.n,
            f: ff.f.clone(),
            rho: elements.elements.iter().map(|e| e.rho).collect(),
            emission: elements.elements.iter().map(|e| e.emission).collect(),
            area: elements.areas(),
        })
    }

    pub fn row(&self, i: usize) -> &[f64] {
        &self.f[i * self.n..(i + 1) * self.n]
    }

    /// The matrix `I − ρF` of one channel (0, 1, 2), row-major: the radiosity-matrix widget.
    pub fn matrix(&self, channel: usize) -> Vec<f64> {
        let c = channel.min(2);
        let mut m = vec![0.0; self.n * self.n];
        for i in 0..self.n {
            for j in 0..self.n {
                m[i * self.n + j] =
                    if i == j { 1.0 } else { 0.0 } - self.rho[i][c] * self.f[i * self.n + j];
            }
        }
        m
    }

    /// The system that shooting actually solves: progressive refinement uses `F_ij A_i / A_j`
    /// in place of `F_ji`, so with form factors that are not exactly reciprocal (hemicubes,
    /// point rules, sampled visibility) it converges to the solution with
    /// `F'_ji = F_ij A_i / A_j`, which differs from gathering's by the reciprocity error.
    /// Zero areas give a zero row.
    pub fn reciprocal(&self) -> System {
        let n = self.n;
        let mut f = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                if self.area[j] > 0.0 {
                    f[j * n + i] = self.f[i * n + j] * self.area[i] / self.area[j];
                }
            }
        }
        System { f, ..self.clone() }
    }

    /// `ρ_i Σ_j F_ij` per element and channel: the fraction of received light each reflects
    /// back into the scene.
    pub fn reflected_fraction(&self) -> Vec<Rgb> {
        (0..self.n)
            .map(|i| {
                let s: f64 = self.row(i).iter().sum();
                [0, 1, 2].map(|c| self.rho[i][c] * s)
            })
            .collect()
    }

    /// An error when some channel has `ρ_i Σ_j F_ij ≥ 1 − 10⁻⁹` on every row: then the spectral
    /// radius of `ρF` is at least 1 (a non-negative matrix's is at least its smallest row sum),
    /// so `B = E + ρFB` has no finite non-negative solution and `I − ρF` is (numerically)
    /// singular.
    pub fn check_solvable(&self) -> Result<(), Error> {
        let frac = self.reflected_fraction();
        for (c, name) in ["red", "green", "blue"].iter().enumerate() {
            let min = frac.iter().map(|f| f[c]).fold(f64::INFINITY, f64::min);
            if self.n > 0 && min >= 1.0 - 1e-9 {
                return Err(Error::Invalid(format!(
                    "singular system ({name} channel): every patch reflects all the light it receives (ρ·ΣF = {min:.12} on every row, e.g. ρ = 1 in a closed scene), so B = E + ρFB has no finite solution"
                )));
            }
        }
        Ok(())
    }

    /// `E + ρ F B` for element `i`.
    pub fn gather(&self, i: usize, b: &[Rgb]) -> Rgb {
        let mut s = [0.0; 3];
        for (fij, bj) in self.row(i).iter().zip(b) {
            for c in 0..3 {
                s[c] += fij * bj[c];
            }
        }
        [0, 1, 2].map(|c| self.emission[i][c] + self.rho[i][c] * s[c])
    }

    /// The exact relative residual `‖E − (I − ρF)B‖∞ / ‖E‖∞` (absolute when `E = 0`).
    pub fn residual(&self, b: &[Rgb]) -> f64 {
        let mut worst = 0.0f64;
        for (i, bi) in b.iter().enumerate().take(self.n) {
            let g = self.gather(i, b);
            for c in 0..3 {
                worst = worst.max((g[c] - bi[c]).abs());
            }
        }
        let e = max_norm(&self.emission);
        let r = if e > 0.0 { worst / e } else { worst };
        if r.is_finite() {
            r
        } else {
            f64::MAX
        }
    }
}

/// The message of an iterative solver that ran out of iterations: the observed rate `q` of the
/// last updates and the iterations it would still need at that rate.
pub fn not_converged(history: &[f64], tolerance: f64, limit: u32) -> String {
    let n = history.len();
    let rate = if n >= 2 && history[n - 2] > 0.0 {
        history[n - 1] / history[n - 2]
    } else {
        f64::NAN
    };
    if rate.is_finite() && rate > 0.0 && rate < 1.0 {
        let more = ((tolerance / history[n - 1]).ln() / rate.ln()).ceil();
        format!(
            "not converged after {limit} iterations: the update falls by {rate:.6} per iteration (ρ·ΣF close to 1), so about {more:.0} more are needed for tolerance {tolerance:e}"
        )
    } else {
        format!(
            "not converged after {limit} iterations (update {:.3e}, tolerance {tolerance:e})",
            history.last().copied().unwrap_or(f64::NAN)
        )
    }
}

/// Records a step unless the trace is full.
pub fn record(trace: &mut Option<Trace>, max: u32, step: impl FnOnce() -> Step) {
    if let Some(t) = trace {
        if t.steps.len() < max as usize {
            t.steps.push(step());
        } else {
            t.unrecorded += 1;
        }
    }
}

/// The sweeps of Jacobi (`in_place = false`: every `B_i` from the previous sweep's `B`) and
/// Gauss–Seidel (`in_place = true`: from the `B` as updated so far), started at `B = E`, for at
/// most `limit` sweeps.
fn iterate(
    system: &System,
    opts: &SolveOptions,
    in_place: bool,
    solver: &'static str,
    limit: u32,
) -> Solution {
    let n = system.n;
    let e_norm = max_norm(&system.emission);
    let mut b = system.emission.clone();
    let mut next = b.clone();
    let mut history = Vec::new();
    let mut trace = opts.trace.then(Trace::default);
    let mut converged = e_norm == 0.0;
    let mut iterations = 0;
    while !converged && iterations < limit {
        let mut change = 0.0f64;
        for i in 0..n {
            let x = system.gather(i, if in_place { &next } else { &b });
            for c in 0..3 {
                change = change.max((x[c] - b[i][c]).abs());
            }
            next[i] = x;
        }
        b.copy_from_slice(&next);
        iterations += 1;
        let update = change / e_norm;
        history.push(update);
        record(&mut trace, opts.max_trace_steps, || Step::Sweep {
            sweep: iterations,
            b: b.clone(),
            update,
        });
        converged = update <= opts.tolerance;
    }
    let residual = system.residual(&b);
    let message = (!converged).then(|| not_converged(&history, opts.tolerance, limit));
    Solution {
        solver,
        b,
        iterations,
        residual,
        converged,
        message,
        history,
        stats: SolveStats {
            interactions: iterations as u64 * (n * n) as u64,
            rows_used: n as u64,
            rows_skipped: 0,
            ..SolveStats::default()
        },
        trace,
        display: None,
    }
}
