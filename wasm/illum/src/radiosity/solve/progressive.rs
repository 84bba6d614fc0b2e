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
pub struct HemicubeRows<'a> {
    pub patches: &'a [Patch],
    pub hemicubes: u32,
    pub cube: Hemicube,
    cache: Vec<Option<Vec<f64>>>,
    computed: u64,
}

impl<'a> HemicubeRows<'a> {
    pub fn new(
        patches: &'a [Patch],
        resolution: u32,
        hemicubes: u32,
    ) -> Result<HemicubeRows<'a>, Error> {
        Ok(HemicubeRows {
            patches,
            hemicubes,
            cube: Hemicube::new(resolution)?,
            cache: vec![None; patches.len()],
            computed: 0,
        })
    }
}

impl Rows for HemicubeRows<'_> {
    fn row(&mut self, i: usize) -> &[f64] {
        if self.cache[i].is_none() {
            self.computed += 1;
            self.cache[i] = Some(hemicube::row(
                &self.patches[i],
                self.patches,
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
    let n = rho.len();
    let e_norm = max_norm(emission);
    let mut b = emission.to_vec();
    let mut unshot = emission.to_vec();
    let mut history = Vec::new();
    let mut trace = opts.trace.then(Trace::default);
    let mut shots = 0u32;
    let mut interactions = 0u64;
    let mut shot_once = vec![false; n];
    let mut converged = e_norm == 0.0;
    while !converged && shots < opts.max_iterations {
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
                b[j][c] += d_rad;
            }
            interactions += 1;
        }
        unshot[i] = [0.0; 3];
        shot_once[i] = true;
        shots += 1;
        let update = max_norm(&unshot) / e_norm;
        history.push(update);
        record(&mut trace, opts.max_trace_steps, || Step::Shot {
            shot: shots,
            shooter: i,
            power,
            delta_b,
            b: b.clone(),
            unshot: unshot.clone(),
            ambient: ambient(rho, area, &unshot),
        });
        converged = update <= opts.tolerance;
    }
    let amb = ambient(rho, area, &unshot);
    let display = b
        .iter()
        .zip(rho)
        .map(|(bj, r)| [0, 1, 2].map(|c| bj[c] + r[c] * amb[c]))
        .collect();
    let rho_max = rho
        .iter()
        .flat_map(|r| r.iter())
        .fold(0.0f64, |m, x| m.max(*x));
    let residual = if e_norm > 0.0 {
        rho_max * max_norm(&unshot) / e_norm
    } else {
        0.0
    };
    let used = shot_once.iter().filter(|s| **s).count() as u64;
    let message =
        (!converged).then(|| not_converged(&history, opts.tolerance, opts.max_iterations));
    Ok(Solution {
        solver: "progressive",
        b,
        iterations: shots,
        residual,
        converged,
        message,
        history,
        stats: SolveStats {
            interactions,
            rows_used: used,
            rows_skipped: n as u64 - used,
            ..SolveStats::default()
        },
        trace,
        display: Some(display),
    })
}
