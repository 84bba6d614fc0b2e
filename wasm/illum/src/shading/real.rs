//! The two precisions of the illumination model. The model is written once, generic over
//! [`Vector`]: the renderers run it in f32 ([`glam::Vec3`]) per pixel, the CLI and the references
//! in f64 ([`glam::DVec3`]), and a test checks that the two agree. A colour is a vector of the
//! same precision (x, y, z = red, green, blue), so RGB costs the same code as grey.

use glam::{DVec3, Vec3};
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub};

/// A floating-point scalar: `f32` or `f64`.
pub trait Real:
    Copy
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + std::fmt::Debug
{
    const ZERO: Self;
    const ONE: Self;
    fn from_f64(v: f64) -> Self;
    fn to_f64(self) -> f64;
    fn powf(self, e: Self) -> Self;
    fn powi(self, e: i32) -> Self;
    /// Whether the renderers' fast path may raise to a whole exponent by repeated squaring
    /// (`powi`) instead of `powf`: yes in f32, whose pixels do not see the few ulps of
    /// difference; no in f64, where the references keep the correctly rounded `powf`.
    const FAST_WHOLE_POWERS: bool;
    fn sqrt(self) -> Self;
    fn exp(self) -> Self;
    fn is_finite(self) -> bool;
}

macro_rules! real {
    ($t:ty, $fast:expr) => {
        impl Real for $t {
            const FAST_WHOLE_POWERS: bool = $fast;
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            fn to_f64(self) -> f64 {
                self as f64
            }
            fn powf(self, e: Self) -> Self {
                <$t>::powf(self, e)
            }
            fn powi(self, e: i32) -> Self {
                <$t>::powi(self, e)
            }
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            fn exp(self) -> Self {
                <$t>::exp(self)
            }
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
        }
    };
}
real!(f32, true);
real!(f64, false);

/// A 3-vector of one precision, with the few operations the model needs (glam's own names).
pub trait Vector:
    Copy
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Mul<<Self as Vector>::S, Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + std::fmt::Debug
{
    type S: Real;
    const ZERO: Self;
    fn new(x: Self::S, y: Self::S, z: Self::S) -> Self;
    fn splat(v: Self::S) -> Self;
    fn from_f64s(v: [f64; 3]) -> Self;
    fn to_f64s(self) -> [f64; 3];
    fn dot(self, o: Self) -> Self::S;
    fn length_squared(self) -> Self::S;
    fn normalize_or_zero(self) -> Self;
    /// `None` for a zero or non-finite vector.
    fn try_normalize(self) -> Option<Self>;
    fn is_finite(self) -> bool;
}

macro_rules! vector {
    ($v:ty, $s:ty) => {
        impl Vector for $v {
            type S = $s;
            const ZERO: Self = <$v>::ZERO;
            fn new(x: $s, y: $s, z: $s) -> Self {
                <$v>::new(x, y, z)
            }
            fn splat(v: $s) -> Self {
                <$v>::splat(v)
            }
            fn from_f64s(v: [f64; 3]) -> Self {
                <$v>::new(v[0] as $s, v[1] as $s, v[2] as $s)
            }
            fn to_f64s(self) -> [f64; 3] {
                [self.x as f64, self.y as f64, self.z as f64]
            }
            fn dot(self, o: Self) -> $s {
                <$v>::dot(self, o)
            }
            fn length_squared(self) -> $s {
                <$v>::length_squared(self)
            }
            fn normalize_or_zero(self) -> Self {
                <$v>::normalize_or_zero(self)
            }
            fn try_normalize(self) -> Option<Self> {
                <$v>::try_normalize(self)
            }
            fn is_finite(self) -> bool {
                <$v>::is_finite(self)
            }
        }
    };
}
vector!(Vec3, f32);
vector!(DVec3, f64);
