//! Gauss–Seidel iteration, "gathering": `B_i^{k+1} = E_i + ρ_i Σ_{j≠i} B_j F_ij`, each `B_i`
//! gathered from all others and written back at once, so later rows of the same sweep already
//! see it (twice as fast as Jacobi for these diagonally dominant systems).

use super::{iterate, Solution, SolveOptions, System};
use crate::error::Error;

/// Solves by Gauss–Seidel sweeps until the update is at most `tolerance · ‖E‖∞`.
pub fn solve(system: &System, opts: &SolveOptions) -> Result<Solution, Error> {
    opts.validate()?;
    opts.reject_bounces("gauss-seidel", "mixes bounces within a sweep")?;
    system.check_solvable()?;
    Ok(iterate(
        system,
        opts,
        true,
        "gauss-seidel",
        opts.max_iterations,
    ))
}
