//! The two precisions of the intersection core: `f32` with glam's `Vec3` and `f64` with `DVec3`.
//!
//! The sphere, the quadratic solver, the triangle tests, the slab test and the origin offset are
//! written once over [`Real`] (and its vector type [`Real::V`]), so the f32 and f64 versions are
//! the same code and differ only in the rounding they suffer — which is what the
//! `sphere-precision` widget and the watertightness tests compare.

use glam::{DVec3, Vec3};
use std::fmt::{Debug, Display};
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub};

/// A floating-point scalar: `f32` or `f64`.
pub trait Real:
    Copy
    + PartialOrd
    + Debug
    + Display
    + Default
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + Send
    + Sync
    + 'static
{
    /// The 3-vector of this precision.
    type V: Vector<R = Self>;
    const ZERO: Self;
    const ONE: Self;
    const TWO: Self;
    /// The machine epsilon (distance from 1 to the next larger number).
    const EPSILON: Self;
    const INFINITY: Self;
    /// The smallest positive normal number.
    const MIN_POSITIVE: Self;
    /// Name of the precision, as the CLI spells it.
    const NAME: &'static str;

    fn sqrt(self) -> Self;
    fn abs(self) -> Self;
    fn is_finite(self) -> bool;
    fn max(self, other: Self) -> Self;
    fn min(self, other: Self) -> Self;
    /// The next representable number towards +∞ (`next_up`) or −∞ (`next_down`).
    fn next_up(self) -> Self;
    fn next_down(self) -> Self;
    /// Rounds an f64 to this precision (saturating to ±infinity beyond its range).
    fn from_f64(x: f64) -> Self;
    /// The exact value as an f64.
    fn to_f64(self) -> f64;
    /// `+1` for `x ≥ +0`, `−1` for `x ≤ −0`: the sign of the stable quadratic's
    /// `q = −b − sign(b)·√Δ`, where `b = 0` must still pick a side.
    fn sign_bit_signum(self) -> Self;
    /// The power of two `2^k` with `2^k · x ∈ [1, 2)` for a positive finite `x`, with `k` kept
    /// inside the normal range so the factor itself is exact. Multiplying by it is exact (as long
    /// as the product stays normal), so rescaling a problem by it changes no rounding.
    fn pow2_normalizer(x: Self) -> Self;
    /// The sign (−1, 0 or +1) of `a·b − c·d`, computed exactly: the fallback of the watertight
    /// triangle test when an edge function rounds to exactly zero (for f32 in f64 arithmetic,
    /// as Woop et al. do; for f64 by exact two-product expansions).
    fn exact_sign_of_difference_of_products(a: Self, b: Self, c: Self, d: Self) -> Self;
}

/// A 3-vector over a [`Real`]: `Vec3` or `DVec3`, with the operations the intersection code uses.
pub trait Vector:
    Copy
    + Debug
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Neg<Output = Self>
    + Mul<<Self as Vector>::R, Output = Self>
    + Send
    + Sync
    + 'static
{
    type R: Real<V = Self>;
    const ZERO: Self;
    fn new(x: Self::R, y: Self::R, z: Self::R) -> Self;
    /// Component `i` (0, 1, 2); any larger `i` reads `z`.
    fn get(self, i: usize) -> Self::R;
    fn dot(self, other: Self) -> Self::R;
    fn cross(self, other: Self) -> Self;
    fn length_squared(self) -> Self::R;
    /// The largest absolute component, `‖v‖∞`.
    fn max_abs(self) -> Self::R;
    fn is_finite(self) -> bool;
    /// The index of the component with the largest magnitude (the first one on ties).
    fn max_abs_axis(self) -> usize;
    /// Rounds an f64 vector to this precision.
    fn from_dvec3(v: DVec3) -> Self;
    fn to_dvec3(self) -> DVec3;
}

/// Exact sign of `a·b − c·d` in f64 by error-free transformations: `a·b = p + e_p` exactly with
/// `e_p = fma(a, b, −p)`, likewise `c·d = q + e_q`, then the four-term sum `p − q + e_p − e_q` is
/// carried as a non-overlapping expansion whose leading non-zero term has the sign of the exact
/// value. Exact unless a product underflows (|a·b| below about 2⁻⁹⁶⁹), which the callers' ray-space
/// coordinates never reach in practice; there the result is still the correctly rounded sign.
fn exact_sign_f64(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let p = a * b;
    let ep = a.mul_add(b, -p);
    let q = c * d;
    let eq = c.mul_add(d, -q);
    // Shewchuk's grow-expansion: add the terms one by one, keeping every rounding error.
    let mut expansion: [f64; 4] = [0.0; 4];
    for (len, x) in [p, -q, ep, -eq].into_iter().enumerate() {
        let mut carry = x;
        for slot in expansion.iter_mut().take(len) {
            let (s, e) = two_sum(carry, *slot);
            *slot = e;
            carry = s;
        }
        expansion[len] = carry;
    }
    // The components grow in magnitude with their index; the last non-zero one dominates.
    for &x in expansion.iter().rev() {
        if x != 0.0 {
            return x.signum();
        }
    }
    0.0
}

/// Exact sign of `a·b − c·d` for f32 inputs: the products are exact in f64 (24 + 24 bits ≤ 53)
/// and the difference of two exact values is correctly rounded, so its sign is exact — the
/// double-precision fallback of Woop, Benthin and Wald.
fn exact_sign_f32(a: f32, b: f32, c: f32, d: f32) -> f32 {
    let x = (a as f64) * (b as f64) - (c as f64) * (d as f64);
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Knuth's error-free sum: `s + e == a + b` exactly, with `s = fl(a + b)`.
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

macro_rules! impl_real {
    ($t:ty, $v:ty, $name:literal, $min_exp:expr, $max_exp:expr, $sign:expr) => {
        impl Real for $t {
            type V = $v;
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const EPSILON: Self = <$t>::EPSILON;
            const INFINITY: Self = <$t>::INFINITY;
            const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;
            const NAME: &'static str = $name;
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            fn max(self, other: Self) -> Self {
                <$t>::max(self, other)
            }
            fn min(self, other: Self) -> Self {
                <$t>::min(self, other)
            }
            fn next_up(self) -> Self {
                <$t>::next_up(self)
            }
            fn next_down(self) -> Self {
                <$t>::next_down(self)
            }
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            fn to_f64(self) -> f64 {
                self as f64
            }
            fn sign_bit_signum(self) -> Self {
                if self.is_sign_negative() {
                    -1.0
                } else {
                    1.0
                }
            }
            fn pow2_normalizer(x: Self) -> Self {
                if !(x > 0.0 && x.is_finite()) {
                    return 1.0;
                }
                // floor(log2 x) from the exponent bits would miss subnormals; log2 is exact
                // enough here because only the power of two matters, and we correct by one step.
                let mut k = -(x.log2().floor() as i32);
                k = k.clamp($min_exp, $max_exp);
                let mut s = (2.0 as $t).powi(k);
                if s * x >= 2.0 && k > $min_exp {
                    s *= 0.5;
                } else if s * x < 1.0 && k < $max_exp {
                    s *= 2.0;
                }
                s
            }
            fn exact_sign_of_difference_of_products(a: Self, b: Self, c: Self, d: Self) -> Self {
                $sign(a, b, c, d)
            }
        }

        impl Vector for $v {
            type R = $t;
            const ZERO: Self = <$v>::ZERO;
            fn new(x: $t, y: $t, z: $t) -> Self {
                <$v>::new(x, y, z)
            }
            fn get(self, i: usize) -> $t {
                match i {
                    0 => self.x,
                    1 => self.y,
                    _ => self.z,
                }
            }
            fn dot(self, other: Self) -> $t {
                <$v>::dot(self, other)
            }
            fn cross(self, other: Self) -> Self {
                <$v>::cross(self, other)
            }
            fn length_squared(self) -> $t {
                <$v>::length_squared(self)
            }
            fn max_abs(self) -> $t {
                self.abs().max_element()
            }
            fn is_finite(self) -> bool {
                <$v>::is_finite(self)
            }
            fn max_abs_axis(self) -> usize {
                let a = self.abs();
                if a.x >= a.y && a.x >= a.z {
                    0
                } else if a.y >= a.z {
                    1
                } else {
                    2
                }
            }
            fn from_dvec3(v: DVec3) -> Self {
                <$v>::new(v.x as $t, v.y as $t, v.z as $t)
            }
            fn to_dvec3(self) -> DVec3 {
                DVec3::new(self.x as f64, self.y as f64, self.z as f64)
            }
        }
    };
}

impl_real!(f32, Vec3, "f32", -127, 126, exact_sign_f32);
impl_real!(f64, DVec3, "f64", -1023, 1022, exact_sign_f64);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalizer_is_a_power_of_two_into_one_two() {
        for x in [1.0f64, 1.5, 2.0, 3.0, 1e-300, 1e300, 5e-324, 0.75] {
            let s = f64::pow2_normalizer(x);
            assert_eq!(s.log2().fract(), 0.0, "{x}");
            if x > 1e-307 {
                assert!((1.0..2.0).contains(&(s * x)), "{x} {s}");
            }
        }
        for x in [1.0f32, 3.0, 1e-38, 1e38, 1e-45] {
            let s = f32::pow2_normalizer(x);
            assert!(s > 0.0 && s.is_finite(), "{x} {s}");
            if x > 1e-37 {
                assert!((1.0..2.0).contains(&(s * x)), "{x} {s}");
            }
        }
        assert_eq!(f64::pow2_normalizer(0.0), 1.0);
        assert_eq!(f64::pow2_normalizer(f64::NAN), 1.0);
    }

    #[test]
    fn exact_sign_sees_what_rounding_hides() {
        // (1 + 2⁻³⁰)² − (1 + 2⁻²⁹) = 2⁻⁶⁰ > 0, but both products round to the same double.
        let a = 1.0 + 2f64.powi(-30);
        let c = 1.0 + 2f64.powi(-29);
        assert_eq!(a * a - c, 0.0);
        assert_eq!(f64::exact_sign_of_difference_of_products(a, a, c, 1.0), 1.0);
        assert_eq!(
            f64::exact_sign_of_difference_of_products(c, 1.0, a, a),
            -1.0
        );
        assert_eq!(
            f64::exact_sign_of_difference_of_products(3.0, 4.0, 6.0, 2.0),
            0.0
        );
        // The same in f32: (1 + 2⁻¹²)² − (1 + 2⁻¹¹) = 2⁻²⁴, invisible in f32 products.
        let a = 1.0 + 2f32.powi(-12);
        let c = 1.0 + 2f32.powi(-11);
        assert_eq!(a * a - c, 0.0);
        assert_eq!(f32::exact_sign_of_difference_of_products(a, a, c, 1.0), 1.0);
        assert_eq!(
            f32::exact_sign_of_difference_of_products(2.0, 3.0, 3.0, 2.0),
            0.0
        );
    }

    #[test]
    fn sign_bit_signum_picks_a_side_for_zero() {
        assert_eq!(0.0f64.sign_bit_signum(), 1.0);
        assert_eq!((-0.0f64).sign_bit_signum(), -1.0);
        assert_eq!((-3.0f32).sign_bit_signum(), -1.0);
    }
}
