//! Gaussian elimination with partial pivoting on `(I − ρF) B = E`, one channel at a time
//! ("solving the radiosity equation: Gaussian elimination … very time and storage intensive":
//! `O(n³)` time, `O(n²)` storage).

use super::{max_norm, Solution, SolveOptions, SolveStats, System};
use crate::error::Error;

/// Solves the system directly. Partial pivoting (the largest remaining entry of the column as
/// pivot) keeps the multipliers at most 1 in size. A pivot below `n · ε · ‖M‖∞` means the
/// matrix is singular to working precision: an error that says so, never a NaN. `bounces` is
/// rejected (elimination has no bounces).
pub fn solve(system: &System, opts: &SolveOptions) -> Result<Solution, Error> {
    opts.validate()?;
    opts.reject_bounces("direct", "computes the full solution at once")?;
    system.check_solvable()?;
    let n = system.n;
    let mut b = vec![[0.0; 3]; n];
    let mut interactions = 0u64;
    for c in 0..3 {
        let mut m = system.matrix(c);
        let mut rhs: Vec<f64> = system.emission.iter().map(|e| e[c]).collect();
        let norm = (0..n)
            .map(|i| m[i * n..(i + 1) * n].iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max);
        let tiny = n as f64 * f64::EPSILON * norm;
        for k in 0..n {
            let p = (k..n)
                .max_by(|&a, &b| m[a * n + k].abs().total_cmp(&m[b * n + k].abs()))
                .unwrap_or(k);
            if m[p * n + k].abs() <= tiny {
                return Err(Error::Invalid(format!(
                    "singular system: pivot {k} of {n} is {:.3e} (≤ n·ε·‖I − ρF‖ = {tiny:.3e}); some part of the scene reflects all the light it receives",
                    m[p * n + k]
                )));
            }
            if p != k {
                for j in 0..n {
                    m.swap(k * n + j, p * n + j);
                }
                rhs.swap(k, p);
            }
            let pivot = m[k * n + k];
            let (top, rest) = m.split_at_mut((k + 1) * n);
            let row_k = &top[k * n..];
            for i in k + 1..n {
                let row_i = &mut rest[(i - k - 1) * n..(i - k) * n];
                let l = row_i[k] / pivot;
                if l == 0.0 {
                    continue;
                }
                for j in k..n {
                    row_i[j] -= l * row_k[j];
                }
                interactions += (n - k) as u64;
                rhs[i] -= l * rhs[k];
            }
        }
        for k in (0..n).rev() {
            let s: f64 = (k + 1..n).map(|j| m[k * n + j] * b[j][c]).sum();
            b[k][c] = (rhs[k] - s) / m[k * n + k];
        }
    }
    if !b.iter().all(|x| x.iter().all(|v| v.is_finite())) {
        return Err(Error::Invalid(format!(
            "singular system: the elimination overflowed (‖E‖ = {:e})",
            max_norm(&system.emission)
        )));
    }
    let residual = system.residual(&b);
    Ok(Solution {
        solver: "direct",
        iterations: 1,
        residual,
        converged: true,
        message: None,
        history: vec![residual],
        stats: SolveStats {
            interactions,
            rows_used: n as u64,
            rows_skipped: 0,
            ..SolveStats::default()
        },
        trace: None,
        display: None,
        b,
    })
}
