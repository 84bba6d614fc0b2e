//! Error metrics between an approximation and its reference.

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// Root mean square of the differences.
    Rmse,
    /// Largest absolute difference.
    MaxAbs,
    /// `‖a − r‖₂ / ‖r‖₂`; falls back to the absolute norm when the reference is all zero.
    Relative,
}

impl Metric {
    /// The error of `approx` against `reference`. An empty `reference` means that `approx`
    /// already holds the differences from a reference that changes with the setting (a mesh
    /// against its own exact shading), i.e. it is compared with zeros. Slices of different
    /// lengths, an empty `approx`, or a non-finite value give `f64::INFINITY`: a defined "as wrong
    /// as it gets", never a NaN.
    pub fn error(self, approx: &[f64], reference: &[f64]) -> f64 {
        if reference.is_empty() && !approx.is_empty() {
            return self.error(approx, &vec![0.0; approx.len()]);
        }
        if approx.len() != reference.len() || approx.is_empty() {
            return f64::INFINITY;
        }
        let diffs = approx.iter().zip(reference).map(|(a, r)| a - r);
        let e = match self {
            Metric::Rmse => (pairwise_sum_sq(diffs) / approx.len() as f64).sqrt(),
            Metric::MaxAbs => diffs.fold(0.0, |m: f64, d| m.max(d.abs())),
            Metric::Relative => {
                let num = pairwise_sum_sq(diffs).sqrt();
                let den = pairwise_sum_sq(reference.iter().copied()).sqrt();
                if den > 0.0 {
                    num / den
                } else {
                    num
                }
            }
        };
        if e.is_nan() {
            f64::INFINITY
        } else {
            e
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Metric::Rmse => "RMSE",
            Metric::MaxAbs => "max error",
            Metric::Relative => "relative error",
        }
    }
}

/// Sum of squares by pairwise summation, so long images do not lose the small differences.
fn pairwise_sum_sq(values: impl Iterator<Item = f64>) -> f64 {
    let squares: Vec<f64> = values.map(|d| d * d).collect();
    pairwise(&squares)
}

fn pairwise(v: &[f64]) -> f64 {
    if v.len() <= 16 {
        return v.iter().sum();
    }
    let (a, b) = v.split_at(v.len() / 2);
    pairwise(a) + pairwise(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metrics_by_hand() {
        let a = [1.0, 2.0, 3.0, 4.0];
        let r = [1.0, 2.0, 3.0, 6.0];
        assert!((Metric::Rmse.error(&a, &r) - 1.0).abs() < 1e-15); // sqrt(4/4)
        assert_eq!(Metric::MaxAbs.error(&a, &r), 2.0);
        let rel = 2.0 / (1.0f64 + 4.0 + 9.0 + 36.0).sqrt();
        assert!((Metric::Relative.error(&a, &r) - rel).abs() < 1e-15);
    }

    #[test]
    fn degenerate_inputs_are_defined() {
        assert_eq!(Metric::Rmse.error(&[1.0], &[1.0, 2.0]), f64::INFINITY);
        assert_eq!(Metric::Rmse.error(&[], &[]), f64::INFINITY);
        // An empty reference: the values are differences already.
        assert!((Metric::Rmse.error(&[3.0, -4.0], &[]) - 12.5f64.sqrt()).abs() < 1e-15);
        assert_eq!(Metric::Rmse.error(&[f64::NAN], &[0.0]), f64::INFINITY);
        assert_eq!(Metric::Relative.error(&[0.5], &[0.0]), 0.5);
    }

    #[test]
    fn pairwise_keeps_small_terms() {
        // 1 followed by a million 1e-16 squares' roots: naive summation would drop them all.
        let mut v = vec![1.0];
        v.extend(std::iter::repeat_n(1e-8, 1_000_000)); // squares are 1e-16
        let s = pairwise_sum_sq(v.into_iter());
        assert!((s - (1.0 + 1e-10)).abs() < 1e-14, "{s}"); // naive summation gives exactly 1
    }
}
