//! Progressive refinement radiosity (Cohen, Chen, Wallace and Greenberg 1988), "shooting": the
//! Southwell iteration that always relaxes the patch with the most unshot power. Exactly the
//! pseudocode of "Progressive Refinement Radiosity (2)":
//!
//! ```text
//! select patch i with highest A_i · ΔB_i
//! calculate form factors F_ij            (a hemicube at i, or a row of the matrix)
//! for each patch j:
//!     Δrad := ρ_j · ΔB_i · F_ij · A_i / A_j
//!     ΔB_j := ΔB_j + Δrad
//!     B_j  := B_j  + Δrad
//! ΔB_i := 0
//! ```
//! initially `ΔB_i = B_i = E_i`. `F_ij A_i / A_j = F_ji` by reciprocity, so a single row — the
//! shooter's own hemicube — serves all receivers: the form factors of patches that never shoot
//! are never computed. For display the unshot light is approximated by an ambient term
//! (Cohen et al.): `ambient = R · Σ_j ΔB_j A_j / Σ_j A_j` with `R = 1 / (1 − ρ_avg)`, the
//! interreflection factor of the area-averaged reflectance, and patch `j` shown as
//! `B_j + ρ_j · ambient`.

use super::super::form_factor::hemicube::{self, Hemicube};
use super::super::patch::Patch;
use super::super::scene::Rgb;
use super::{
    max_norm, not_converged, record, Solution, SolveOptions, SolveStats, Step, System, Trace,
};
use crate::error::Error;

/// Where the shooter's row `F_i·` comes from.
pub trait Rows {
    fn row(&mut self, i: usize) -> &[f64];
    /// Rows computed so far (each once).
    fn computed(&self) -> u64;
}

/// Rows of a precomputed matrix.
pub struct DenseRows<'a> {
    pub f: &'a [f64],
    pub n: usize,
}

impl Rows for DenseRows<'_> {
    fn row(&mut self, i: usize) -> &[f64] {
        &self.f[i * self.n..(i + 1) * self.n]
    }
    fn computed(&self) -> u64 {
        0
    }
}

/// Hemicube rows computed when a patch first shoots and kept for its later shots.
pub struct HemicubeRows {
    pub patches: Vec<Patch>,
    pub hemicubes: u32,
    pub cube: Hemicube,
    cache: Vec<Option<Vec<f64>>>,
    computed: u64,
}

impl HemicubeRows {
    pub fn new(
        patches: Vec<Patch>,
        resolution: u32,
        hemicubes: u32,
    ) -> Result<HemicubeRows, Error> {
        Ok(HemicubeRows {
            hemicubes,
            cube: Hemicube::new(resolution)?,
            cache: vec![None; patches.len()],
            patches,
            computed: 0,
        })
    }
}

impl Rows for HemicubeRows {
    fn row(&mut self, i: usize) -> &[f64] {
        if self.cache[i].is_none() {
            self.computed += 1;
            self.cache[i] = Some(hemicube::row(
                &self.patches[i],
                &self.patches,
                Some(i),
                self.hemicubes,
                &mut self.cube,
            ));
        }
        self.cache[i].as_deref().unwrap_or(&[])
    }
    fn computed(&self) -> u64 {
        self.computed
    }
}

/// The ambient term for display (see the module comment), per channel.
pub fn ambient(rho: &[Rgb], area: &[f64], unshot: &[Rgb]) -> Rgb {
    let total: f64 = area.iter().sum();
    if total <= 0.0 {
        return [0.0; 3];
    }
    [0, 1, 2].map(|c| {
        let rho_avg = rho.iter().zip(area).map(|(r, a)| r[c] * a).sum::<f64>() / total;
        let unshot_avg = unshot.iter().zip(area).map(|(d, a)| d[c] * a).sum::<f64>() / total;
        // ρ_avg < 1 whenever the system is solvable; the clamp keeps R finite regardless.
        unshot_avg / (1.0 - rho_avg).max(1e-12)
    })
}

/// Progressive refinement on a system with its matrix.
pub fn solve(system: &System, opts: &SolveOptions) -> Result<Solution, Error> {
    opts.validate()?;
    opts.reject_bounces("progressive", "shoots one patch at a time, mixing bounces")?;
    system.check_solvable()?;
    let mut rows = DenseRows {
        f: &system.f,
        n: system.n,
    };
    let mut s = shoot(&system.rho, &system.emission, &system.area, &mut rows, opts)?;
    s.residual = system.residual(&s.b);
    Ok(s)
}

/// Progressive refinement with rows from `rows` (the matrix, or hemicubes on demand). Stops when
/// the largest unshot `ΔB` is at most `tolerance · ‖E‖∞` (the residual `ρFΔB` is then at most
/// that too), or after `max_iterations` shots. The caller checks solvability (with hemicube
/// rows there is no matrix to check: a closed `ρ = 1` scene then runs out of shots). Without a
/// matrix the residual reported is its bound `ρ_max · max ΔB / ‖E‖∞` (the residual of `B` is
/// `ρFΔB`).
pub fn shoot(
    rho: &[Rgb],
    emission: &[Rgb],
    area: &[f64],
    rows: &mut dyn Rows,
    opts: &SolveOptions,
) -> Result<Solution, Error> {
    let mut s = Shooter::new(rho, emission, area, opts);
    while s.shoot_once(rows) {}
    Ok(s.finish())
}

/// Progressive refinement one shot at a time: the state of the pseudocode between two refinement
/// steps (`B`, the unshot `ΔB`), so that a caller can show or time each step, or pause between
/// shots. [`shoot`] runs it to the end.
#[derive(Debug, Clone)]
pub struct Shooter {
    rho: Vec<Rgb>,
    area: Vec<f64>,
    opts: SolveOptions,
    e_norm: f64,
    /// `B_j` so far.
    pub b: Vec<Rgb>,
    /// `ΔB_j`: received and not yet shot.
    pub unshot: Vec<Rgb>,
    history: Vec<f64>,
    trace: Option<Trace>,
    shots: u32,
    interactions: u64,
    shot_once: Vec<bool>,
    converged: bool,
}

impl Shooter {
    /// Initially `ΔB_i = B_i = E_i`.
    pub fn new(rho: &[Rgb], emission: &[Rgb], area: &[f64], opts: &SolveOptions) -> Self {
        let e_norm = max_norm(emission);
        Shooter {
            rho: rho.to_vec(),
            area: area.to_vec(),
            opts: *opts,
            e_norm,
            b: emission.to_vec(),
            unshot: emission.to_vec(),
            history: Vec::new(),
            trace: opts.trace.then(Trace::default),
            shots: 0,
            interactions: 0,
            shot_once: vec![false; rho.len()],
            converged: e_norm == 0.0,
        }
    }

    /// Shots so far.
    pub fn shots(&self) -> u32 {
        self.shots
    }

    /// Products `F_ij · ΔB_i` done so far (one per receiver of each shot).
    pub fn interactions(&self) -> u64 {
        self.interactions
    }

    /// Whether another shot would run (not converged, shots left).
    pub fn running(&self) -> bool {
        !self.converged && self.shots < self.opts.max_iterations
    }

    /// One refinement step (nothing once converged or out of shots); returns [`Shooter::running`].
    pub fn shoot_once(&mut self, rows: &mut dyn Rows) -> bool {
        if !self.running() {
            return false;
        }
        let (rho, area, n) = (&self.rho, &self.area, self.rho.len());
        let unshot = &mut self.unshot;
        // select patch i with highest A_i · ΔB_i (the channels' sum: the patch's total unshot power)
        let (i, power) = (0..n)
            .map(|i| (i, area[i] * (unshot[i][0] + unshot[i][1] + unshot[i][2])))
            .fold(
                (0, f64::NEG_INFINITY),
                |best, x| if x.1 > best.1 { x } else { best },
            );
        let delta_b = unshot[i];
        let f_i = rows.row(i);
        for j in 0..n {
            if j == i || f_i[j] == 0.0 {
                continue;
            }
            let scale = f_i[j] * area[i] / area[j];
            for c in 0..3 {
                let d_rad = rho[j][c] * delta_b[c] * scale;
                unshot[j][c] += d_rad;
                self.b[j][c] += d_rad;
            }
            self.interactions += 1;
        }
        unshot[i] = [0.0; 3];
        self.shot_once[i] = true;
        self.shots += 1;
        let update = max_norm(unshot) / self.e_norm;
        self.history.push(update);
        let (b, unshot, shots) = (&self.b, &self.unshot, self.shots);
        record(&mut self.trace, self.opts.max_trace_steps, || Step::Shot {
            shot: shots,
            shooter: i,
            power,
            delta_b,
            b: b.clone(),
            unshot: unshot.clone(),
            ambient: ambient(rho, area, unshot),
        });
        self.converged = update <= self.opts.tolerance;
        self.running()
    }

    /// The solution so far, with the ambient term for display.
    pub fn finish(self) -> Solution {
        let (rho, area) = (&self.rho, &self.area);
        let amb = ambient(rho, area, &self.unshot);
        let display = self
            .b
            .iter()
            .zip(rho)
            .map(|(bj, r)| [0, 1, 2].map(|c| bj[c] + r[c] * amb[c]))
            .collect();
        let rho_max = rho
            .iter()
            .flat_map(|r| r.iter())
            .fold(0.0f64, |m, x| m.max(*x));
        let residual = if self.e_norm > 0.0 {
            rho_max * max_norm(&self.unshot) / self.e_norm
        } else {
            0.0
        };
        let n = rho.len() as u64;
        let used = self.shot_once.iter().filter(|s| **s).count() as u64;
        let message = (!self.converged)
            .then(|| not_converged(&self.history, self.opts.tolerance, self.opts.max_iterations));
        Solution {
            solver: "progressive",
            b: self.b,
            iterations: self.shots,
            residual,
            converged: self.converged,
            message,
            history: self.history,
            stats: SolveStats {
                interactions: self.interactions,
                rows_used: used,
                rows_skipped: n - used,
                ..SolveStats::default()
            },
            trace: self.trace,
            display: Some(display),
        }
    }
}
