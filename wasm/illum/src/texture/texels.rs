//! The texture array of "Texture Mapping: Principle": texels on an (s, t) grid, and what happens
//! outside it (wrap and clamp).
//!
//! Conventions shared by the whole module: a texture of `width × height` texels is row-major,
//! row 0 first. Texel `(i, j)` (column i, row j) covers `s ∈ [i/W, (i+1)/W)`, `t ∈ [j/H, (j+1)/H)`
//! in texture space, or `[i, i+1) × [j, j+1)` in *texel units* `(x, y) = (s·W, t·H)`, which the
//! filters work in. Its centre is `(i + ½, j + ½)`. In an image file, row 0 is the top row, so `t`
//! grows downwards in the picture.

use crate::error::Error;
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};
use std::ops::{Add, Mul, Sub};

/// Largest accepted side of a texture: 8k, so that the 8192 × 8192 summed-area table of the
/// anti-aliasing slide is possible.
pub const MAX_TEXTURE_SIDE: u32 = 8192;

/// What a texel can be: a luminance (`f32`) or an RGB colour (`Vec3`). Filters accumulate in the
/// wide twin (`f64`, `DVec3`) where sums are long (summed-area tables, the exact reference, the
/// pyramid's box reduction).
pub trait Texel:
    Copy + Default + PartialEq + std::fmt::Debug + Add<Output = Self> + Mul<f32, Output = Self>
{
    type Wide: Copy
        + Default
        + PartialEq
        + std::fmt::Debug
        + Add<Output = Self::Wide>
        + Sub<Output = Self::Wide>
        + Mul<f64, Output = Self::Wide>;
    fn widen(self) -> Self::Wide;
    fn narrow(w: Self::Wide) -> Self;
    fn is_finite(self) -> bool;
    /// The one number a step trace shows for a texel: the value itself, or a colour's
    /// luminance.
    fn scalar(self) -> f64;
    /// [`Texel::scalar`] of a wide value.
    fn wide_scalar(w: Self::Wide) -> f64;
}

impl Texel for f32 {
    type Wide = f64;
    fn widen(self) -> f64 {
        self as f64
    }
    fn narrow(w: f64) -> f32 {
        w as f32
    }
    fn is_finite(self) -> bool {
        f32::is_finite(self)
    }
    fn scalar(self) -> f64 {
        self as f64
    }
    fn wide_scalar(w: f64) -> f64 {
        w
    }
}

impl Texel for Vec3 {
    type Wide = DVec3;
    fn widen(self) -> DVec3 {
        self.as_dvec3()
    }
    fn narrow(w: DVec3) -> Vec3 {
        w.as_vec3()
    }
    fn is_finite(self) -> bool {
        Vec3::is_finite(self)
    }
    fn scalar(self) -> f64 {
        luminance(self) as f64
    }
    fn wide_scalar(w: DVec3) -> f64 {
        0.2126 * w.x + 0.7152 * w.y + 0.0722 * w.z
    }
}

/// A texture: `width × height` texels of type `T` (luminance by default).
#[derive(Debug, Clone, PartialEq)]
pub struct Texture<T = f32> {
    width: u32,
    height: u32,
    texels: Vec<T>,
}

impl<T: Texel> Texture<T> {
    /// A texture from its texels (row-major, row 0 first). Sides must lie in
    /// `1 ..= MAX_TEXTURE_SIDE`, `texels.len()` must be `width · height`, and every texel finite.
    pub fn new(width: u32, height: u32, texels: Vec<T>) -> Result<Self, Error> {
        check_texture_size(width, height)?;
        let n = width as usize * height as usize;
        if texels.len() != n {
            return Err(Error::param(
                "texels",
                format!(
                    "expected {width}·{height} = {n} texels, got {}",
                    texels.len()
                ),
            ));
        }
        if let Some(k) = texels.iter().position(|t| !t.is_finite()) {
            return Err(Error::param(
                format!("texels[{k}]"),
                "must be finite".to_string(),
            ));
        }
        Ok(Texture {
            width,
            height,
            texels,
        })
    }

    /// A texture whose texel `(i, j)` is `f(i, j)`; non-finite values become zero, so the result
    /// is always valid.
    pub fn from_fn(
        width: u32,
        height: u32,
        mut f: impl FnMut(u32, u32) -> T,
    ) -> Result<Self, Error> {
        check_texture_size(width, height)?;
        let mut texels = Vec::with_capacity(width as usize * height as usize);
        for j in 0..height {
            for i in 0..width {
                let v = f(i, j);
                texels.push(if v.is_finite() { v } else { T::default() });
            }
        }
        Ok(Texture {
            width,
            height,
            texels,
        })
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    pub fn texels(&self) -> &[T] {
        &self.texels
    }

    /// Texel `(i, j)`. Callers wrap or clamp first (see [`Texture::fetch`]); an index beyond
    /// the texture is clamped to its last column or row, so the answer is always defined.
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> T {
        let i = i.min(self.width as usize - 1);
        let j = j.min(self.height as usize - 1);
        self.texels[j * self.width as usize + i]
    }

    /// The texel at integer texel coordinates `(i, j)` anywhere in the plane, after `wrap`.
    #[inline]
    pub fn fetch(&self, wrap: Wrap, i: i64, j: i64) -> T {
        self.get(wrap.index(i, self.width), wrap.index(j, self.height))
    }

    /// Texture space `(s, t)` to texel units `(s·W, t·H)`.
    pub fn to_texel_units(&self, s: f64, t: f64) -> (f64, f64) {
        (s * self.width as f64, t * self.height as f64)
    }

    /// The same texture with every texel mapped by `f`.
    pub fn map<U: Texel>(&self, f: impl Fn(T) -> U) -> Texture<U> {
        Texture {
            width: self.width,
            height: self.height,
            texels: self
                .texels
                .iter()
                .map(|&t| {
                    let u = f(t);
                    if u.is_finite() {
                        u
                    } else {
                        U::default()
                    }
                })
                .collect(),
        }
    }
}

impl Texture<Vec3> {
    /// The luminance `Y = 0.2126 R + 0.7152 G + 0.0722 B` (the Rec. 709 weights) of each texel,
    /// clamped to [0, 1].
    pub fn luminance(&self) -> Texture<f32> {
        self.map(|c| luminance(c).clamp(0.0, 1.0))
    }
}

/// The Rec. 709 luminance of an RGB triple (unclamped).
pub fn luminance(c: Vec3) -> f32 {
    0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z
}

/// Checks texture dimensions, naming `width` or `height`.
pub fn check_texture_size(width: u32, height: u32) -> Result<(), Error> {
    for (name, v) in [("width", width), ("height", height)] {
        if v == 0 || v > MAX_TEXTURE_SIDE {
            return Err(Error::param(
                name,
                format!("must be an integer in [1, {MAX_TEXTURE_SIDE}], got {v}"),
            ));
        }
    }
    Ok(())
}

/// What a texture shows outside `[0, 1]²`: the pattern repeated (`repeat`) or its edge texels
/// continued (`clamp`, "clamp to edge").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Wrap {
    #[default]
    Repeat,
    Clamp,
}

impl Wrap {
    /// The texel index for an integer texel coordinate `i` on an axis of `n ≥ 1` texels.
    #[inline]
    pub fn index(self, i: i64, n: u32) -> usize {
        match self {
            Wrap::Repeat => i.rem_euclid(n as i64) as usize,
            Wrap::Clamp => i.clamp(0, n as i64 - 1) as usize,
        }
    }

    /// Moves the interval `[x0, x1]` (texel units, on an axis of `n` texels) to an equivalent
    /// place near the texture, so that later arithmetic works on small numbers however far
    /// outside `[0, 1]` the coordinates were: with `repeat` by a whole number of periods so that
    /// `x0 ∈ [0, n)`; with `clamp`, an interval entirely beyond an edge is slid back to touch it
    /// (the texture is constant out there, so its average does not change). Non-finite ends
    /// give the interval `[0, 0]`. Returns the shifted `(x0, x1)`.
    pub fn reduce(self, x0: f64, x1: f64, n: u32) -> (f64, f64) {
        if !(x0.is_finite() && x1.is_finite()) {
            return (0.0, 0.0);
        }
        let n = n as f64;
        let shift = match self {
            Wrap::Repeat => {
                // floor(x0/n)·n is a whole number of periods; the remainder is computed once so
                // x0 lands in [0, n) even when x0 is huge (then the shift absorbs all of it).
                let periods = (x0 / n).floor();
                let mut s = periods * n;
                if x0 - s >= n {
                    s += n;
                } else if x0 - s < 0.0 {
                    s -= n;
                }
                s
            }
            Wrap::Clamp => {
                if x0 > n {
                    x0 - n
                } else if x1 < 0.0 {
                    x1
                } else {
                    0.0
                }
            }
        };
        (x0 - shift, x1 - shift)
    }

    /// A single coordinate reduced as [`Wrap::reduce`] does an interval.
    pub fn reduce_point(self, x: f64, n: u32) -> f64 {
        self.reduce(x, x, n).0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_wrap_and_clamp() {
        assert_eq!(Wrap::Repeat.index(-1, 4), 3);
        assert_eq!(Wrap::Repeat.index(9, 4), 1);
        assert_eq!(Wrap::Clamp.index(-7, 4), 0);
        assert_eq!(Wrap::Clamp.index(9, 4), 3);
    }

    #[test]
    fn reduce_keeps_length_and_lands_near_the_texture() {
        let (a, b) = Wrap::Repeat.reduce(-3.25, 1.75, 4);
        assert_eq!((a, b), (0.75, 5.75));
        let (a, b) = Wrap::Repeat.reduce(1e12 + 0.5, 1e12 + 2.5, 4);
        assert_eq!((a, b), (0.5, 2.5));
        let (a, b) = Wrap::Clamp.reduce(100.0, 103.0, 4);
        assert_eq!((a, b), (4.0, 7.0));
        let (a, b) = Wrap::Clamp.reduce(-10.0, -8.0, 4);
        assert_eq!((a, b), (-2.0, 0.0));
        assert_eq!(Wrap::Repeat.reduce(f64::NAN, 1.0, 4), (0.0, 0.0));
        // Huge values beyond 2⁵³ have no fraction left; the result is still in range.
        let (a, _) = Wrap::Repeat.reduce(1e300, 1e300, 3);
        assert!((0.0..3.0).contains(&a));
    }

    #[test]
    fn construction_checks_its_input() {
        assert!(Texture::new(2, 2, vec![0.0f32; 3]).is_err());
        assert!(Texture::new(0, 2, Vec::<f32>::new()).is_err());
        let e = Texture::new(1, 2, vec![0.0, f32::NAN]).unwrap_err();
        assert!(e.to_string().starts_with("texels[1]"), "{e}");
        let t =
            Texture::from_fn(3, 2, |i, j| if i == 1 { f32::INFINITY } else { j as f32 }).unwrap();
        assert_eq!(t.texels(), &[0.0, 0.0, 0.0, 1.0, 0.0, 1.0]);
        assert_eq!(t.fetch(Wrap::Repeat, -1, 3), 1.0);
    }
}
