//! The numerically stable quadratic `a·t² + b·t + c = 0` (the architecture's
//! `q = −(b + sign(b)·√Δ)/2` rule), shared by the quadrics.
//!
//! The textbook `t = (−b ± √Δ)/(2a)` subtracts two nearly equal numbers for the root of smaller
//! magnitude whenever `b² ≫ |4ac|`. Computing the larger root `q/a` with matching signs and the
//! smaller from the product of the roots, `c/q`, has no such cancellation. The same form also
//! covers a vanishing `a` gracefully: `c/q → −c/b`, the linear root, while `q/a` runs off to
//! infinity — only `a = 0` exactly needs its own branch.

use super::real::Real;

/// The real roots of `a·t² + b·t + c`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum QuadraticRoots<T> {
    /// No real root: `Δ < 0`, or `a = b = 0 ≠ c`.
    None,
    /// `a = 0`: the one root `−c/b` of the linear equation.
    Linear(T),
    /// Two roots in ascending order (equal for a tangent, `Δ = 0`). A root whose magnitude
    /// exceeds the precision's range (when `a` is tiny but not zero) is `±∞`.
    Two([T; 2]),
    /// `a = b = c = 0`: every `t` solves it.
    Everywhere,
}

/// Solves `a·t² + b·t + c = 0` stably. The coefficients are first scaled by a common power of
/// two (exact, so no rounding changes) to keep `b²` and `4ac` from overflowing or underflowing.
/// A coefficient that underflows to zero in that scaling is negligible against the others and
/// counts as zero. Non-finite coefficients give [`QuadraticRoots::None`].
pub fn solve_quadratic<T: Real>(a: T, b: T, c: T) -> QuadraticRoots<T> {
    if !(a.is_finite() && b.is_finite() && c.is_finite()) {
        return QuadraticRoots::None;
    }
    let s = T::pow2_normalizer(a.abs().max(b.abs()).max(c.abs()));
    let (a, b, c) = (a * s, b * s, c * s);
    if a == T::ZERO {
        return if b != T::ZERO {
            QuadraticRoots::Linear(-c / b)
        } else if c == T::ZERO {
            QuadraticRoots::Everywhere
        } else {
            QuadraticRoots::None
        };
    }
    let four = T::TWO * T::TWO;
    let delta = b * b - four * a * c;
    if delta < T::ZERO {
        return QuadraticRoots::None;
    }
    let q = -(b + b.sign_bit_signum() * delta.sqrt()) / T::TWO;
    if q == T::ZERO {
        // b = 0 and Δ = 0 force c = 0: the double root 0.
        return QuadraticRoots::Two([T::ZERO, T::ZERO]);
    }
    let (t0, t1) = (q / a, c / q);
    QuadraticRoots::Two(if t0 <= t1 { [t0, t1] } else { [t1, t0] })
}

/// The textbook roots `(−b ± √Δ)/(2a)`, kept beside the stable form so the difference can be
/// shown; `a = 0` is [`QuadraticRoots::None`] here (the formula divides by zero).
pub fn solve_quadratic_naive<T: Real>(a: T, b: T, c: T) -> QuadraticRoots<T> {
    if !(a.is_finite() && b.is_finite() && c.is_finite()) || a == T::ZERO {
        return QuadraticRoots::None;
    }
    let delta = b * b - T::TWO * T::TWO * a * c;
    if delta < T::ZERO {
        return QuadraticRoots::None;
    }
    let (t0, t1) = (
        (-b - delta.sqrt()) / (T::TWO * a),
        (-b + delta.sqrt()) / (T::TWO * a),
    );
    QuadraticRoots::Two(if t0 <= t1 { [t0, t1] } else { [t1, t0] })
}

#[cfg(test)]
mod tests {
    use super::*;
    use QuadraticRoots::*;

    #[test]
    fn simple_roots() {
        // (t − 1)(t − 3) = t² − 4t + 3.
        assert_eq!(solve_quadratic(1.0, -4.0, 3.0), Two([1.0, 3.0]));
        assert_eq!(solve_quadratic(-2.0, 8.0, -6.0), Two([1.0, 3.0]));
        assert_eq!(solve_quadratic(1.0, 0.0, 1.0), None);
        assert_eq!(solve_quadratic(1.0, 0.0, 0.0), Two([0.0, 0.0]));
        assert_eq!(solve_quadratic(0.0, 2.0, -4.0), Linear(2.0));
        assert_eq!(solve_quadratic(0.0, 0.0, 1.0), None);
        assert_eq!(solve_quadratic(0.0, 0.0, 0.0), Everywhere);
        assert_eq!(solve_quadratic(f64::NAN, 0.0, 0.0), None);
    }

    #[test]
    fn stable_small_root_where_the_textbook_cancels() {
        // t² − 10⁸ t + 1: roots 10⁸ − 10⁻⁸ and 1/(10⁸ − 10⁻⁸) ≈ 10⁻⁸ + 10⁻²⁴.
        let Two([small, large]) = solve_quadratic(1.0f64, -1e8, 1.0) else {
            panic!()
        };
        assert!((small - 1e-8).abs() / 1e-8 < 1e-15, "{small}");
        assert!((large - 1e8).abs() / 1e8 < 1e-15);
        let Two([naive_small, _]) = solve_quadratic_naive(1.0f64, -1e8, 1.0) else {
            panic!()
        };
        // The textbook small root loses about half its digits (here it is off by ~25 %).
        assert!((naive_small - 1e-8).abs() / 1e-8 > 1e-3, "{naive_small}");
    }

    #[test]
    fn nearly_linear_and_huge_coefficients() {
        // a = 10⁻³⁰⁰: the small root is the linear one, the other is ≈ −b/a = −10³⁰⁰.
        let Two([t0, t1]) = solve_quadratic(1e-300, 1.0, -2.0) else {
            panic!()
        };
        assert!((t1 - 2.0).abs() < 1e-15);
        assert!((t0 + 1e300).abs() / 1e300 < 1e-15);
        // So small that −b/a overflows: the root is −∞, the other still exact.
        let Two([t0, t1]) = solve_quadratic(1e-300f64, 1e10, -2e10) else {
            panic!()
        };
        assert_eq!(t0, f64::NEG_INFINITY);
        assert_eq!(t1, 2.0);
        // A quadratic term that underflows against the others after scaling is no term at all.
        assert_eq!(solve_quadratic(1e-320f64, 1e10, -2e10), Linear(2.0));
        // Coefficients whose b² overflows unscaled (powers of two, so the roots stay exact).
        let k = 2f64.powi(600);
        let Two([t0, t1]) = solve_quadratic(k, -4.0 * k, 3.0 * k) else {
            panic!()
        };
        assert_eq!([t0, t1], [1.0, 3.0]);
        let k = 2f32.powi(100);
        let Two([t0, t1]) = solve_quadratic(k, -4.0 * k, 3.0 * k) else {
            panic!()
        };
        assert_eq!([t0, t1], [1.0, 3.0]);
    }
}
