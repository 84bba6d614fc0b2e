//! Jacobi iteration `B^{k+1} = E + ρ F B^k`, started at `B^0 = E`: iteration `k` holds exactly
//! the light of `k` bounces, `Σ_{m ≤ k} (ρF)^m E`, which is what `--bounces` shows.

use super::{iterate, Solution, SolveOptions, System};
use crate::error::Error;

/// Solves by Jacobi sweeps until the update is at most `tolerance · ‖E‖∞`, or for exactly
/// `bounces` sweeps.
pub fn solve(system: &System, opts: &SolveOptions) -> Result<Solution, Error> {
    opts.validate()?;
    system.check_solvable()?;
    Ok(iterate(system, opts, false, "jacobi", opts.limit()))
}
