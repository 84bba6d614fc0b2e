//! The noise function of "Procedural Texturing" ("stochastic variations"): gradient noise
//! (Perlin's improved noise, 2002) over a seeded permutation, its fractal sums, and cellular
//! noise for foam.
//!
//! Gradient noise: every integer lattice point gets a pseudo-random gradient `g` (one of the 12
//! directions to the edges of a cube, picked by hashing the point through a permutation of
//! 0..255); inside a cell the value blends the eight corners' linear ramps `g·(p − corner)`
//! with the quintic fade `6t⁵ − 15t⁴ + 10t³`, whose first and second derivatives vanish at 0 and
//! 1, so the noise is C² across cell faces: no creases where cells meet. At a lattice point the
//! value is exactly 0 and the gradient is exactly that point's `g`. Evaluated in f64, so the
//! fraction survives at coordinates in the millions (an f32 coordinate there has a spacing of
//! 1/8 of a cell).

use crate::sample::Rng;
use glam::DVec3;

/// The 12 gradient directions: the midpoints of a cube's edges.
const GRADIENTS: [[f64; 3]; 12] = [
    [1.0, 1.0, 0.0],
    [-1.0, 1.0, 0.0],
    [1.0, -1.0, 0.0],
    [-1.0, -1.0, 0.0],
    [1.0, 0.0, 1.0],
    [-1.0, 0.0, 1.0],
    [1.0, 0.0, -1.0],
    [-1.0, 0.0, -1.0],
    [0.0, 1.0, 1.0],
    [0.0, -1.0, 1.0],
    [0.0, 1.0, -1.0],
    [0.0, -1.0, -1.0],
];

/// Largest |coordinate| noise is evaluated at; beyond it (or for non-finite input) the point is
/// taken as 0, so the lattice index always fits.
pub const MAX_COORDINATE: f64 = 1e15;

/// Seeded gradient noise.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GradientNoise {
    perm: [u8; 256],
}

/// `6t⁵ − 15t⁴ + 10t³`.
fn fade(t: f64) -> f64 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + t * (b - a)
}

/// `p` with non-finite or huge coordinates replaced by 0.
pub(crate) fn sanitize(p: DVec3) -> DVec3 {
    let c = |v: f64| {
        if v.is_finite() && v.abs() <= MAX_COORDINATE {
            v
        } else {
            0.0
        }
    };
    DVec3::new(c(p.x), c(p.y), c(p.z))
}

impl GradientNoise {
    /// The noise of `seed`: a permutation of 0..255 shuffled by Fisher–Yates with the core's
    /// seeded generator, so a seed gives the same noise everywhere.
    pub fn new(seed: u64) -> GradientNoise {
        let mut perm = [0u8; 256];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i as u8;
        }
        let mut rng = Rng::new(seed);
        for i in (1..256).rev() {
            let j = rng.below(i as u32 + 1) as usize;
            perm.swap(i, j);
        }
        GradientNoise { perm }
    }

    /// The permutation (for tests and the widget's explanation).
    pub fn permutation(&self) -> &[u8; 256] {
        &self.perm
    }

    fn hash(&self, i: i64, j: i64, k: i64) -> usize {
        let p = |v: i64| self.perm[v.rem_euclid(256) as usize] as i64;
        p(p(p(i) + j) + k) as usize
    }

    /// The gradient of lattice point `(i, j, k)`.
    pub fn lattice_gradient(&self, i: i64, j: i64, k: i64) -> DVec3 {
        DVec3::from(GRADIENTS[self.hash(i, j, k) % 12])
    }

    /// The noise at `p`, in [−1, 1] (each corner's ramp is at most |g|·|p − corner| = √2·√3
    /// and the fade weights sum to one, so |n| ≤ √6 is guaranteed; the values seen are within
    /// ±1.04). Non-finite or huge coordinates are read as 0.
    pub fn noise(&self, p: DVec3) -> f64 {
        let p = sanitize(p);
        let cell = p.floor();
        let f = p - cell;
        let (i, j, k) = (cell.x as i64, cell.y as i64, cell.z as i64);
        let (u, v, w) = (fade(f.x), fade(f.y), fade(f.z));
        let ramp = |di: i64, dj: i64, dk: i64| {
            let g = self.lattice_gradient(i + di, j + dj, k + dk);
            g.dot(f - DVec3::new(di as f64, dj as f64, dk as f64))
        };
        let x00 = lerp(ramp(0, 0, 0), ramp(1, 0, 0), u);
        let x10 = lerp(ramp(0, 1, 0), ramp(1, 1, 0), u);
        let x01 = lerp(ramp(0, 0, 1), ramp(1, 0, 1), u);
        let x11 = lerp(ramp(0, 1, 1), ramp(1, 1, 1), u);
        lerp(lerp(x00, x10, v), lerp(x01, x11, v), w)
    }

    /// The fractal sum (fBm) `Σ_{k<octaves} gain^k · noise(lacunarity^k · p)`; `octaves` is
    /// capped at 16 (finer octaves are below any pixel), 0 octaves give 0.
    pub fn fractal(&self, p: DVec3, octaves: u32, lacunarity: f64, gain: f64) -> f64 {
        let mut sum = 0.0;
        let (mut freq, mut amp) = (1.0, 1.0);
        for _ in 0..octaves.min(16) {
            sum += amp * self.noise(p * freq);
            freq *= lacunarity;
            amp *= gain;
        }
        sum
    }

    /// Perlin's turbulence `Σ_{k<octaves} |noise(2^k · p)| / 2^k` (≥ 0; the absolute value puts
    /// creases where the noise crosses zero, the veins of marble).
    pub fn turbulence(&self, p: DVec3, octaves: u32) -> f64 {
        let mut sum = 0.0;
        let mut freq = 1.0;
        for _ in 0..octaves.min(16) {
            sum += self.noise(p * freq).abs() / freq;
            freq *= 2.0;
        }
        sum
    }

    /// The feature point of lattice cell `(i, j, k)` for cellular noise: one per cell, at a
    /// hashed position inside it.
    fn feature(&self, i: i64, j: i64, k: i64) -> DVec3 {
        let h1 = self.hash(i, j, k);
        let h2 = self.hash(i + 101, j + 37, k + 11);
        let h3 = self.hash(i + 59, j + 211, k + 163);
        DVec3::new(i as f64, j as f64, k as f64)
            + DVec3::new(h1 as f64, h2 as f64, h3 as f64) / 256.0
            + DVec3::splat(0.5 / 256.0)
    }

    /// Cellular (Worley) noise: the distances `(F1, F2)` from `p` to the nearest and
    /// second-nearest feature points among the 3 × 3 × 3 cells around it. `F2 − F1` is small on
    /// the walls between cells: the bubbles of foam. The 27-cell search is the usual one; it
    /// can miss a nearer feature two cells away (a cell's own feature may be up to √3 from a
    /// point in it), which happens rarely and only moves a wall slightly.
    pub fn cellular(&self, p: DVec3) -> (f64, f64) {
        let p = sanitize(p);
        let cell = p.floor();
        let (i, j, k) = (cell.x as i64, cell.y as i64, cell.z as i64);
        let (mut f1, mut f2) = (f64::INFINITY, f64::INFINITY);
        for dk in -1..=1 {
            for dj in -1..=1 {
                for di in -1..=1 {
                    let d = self.feature(i + di, j + dj, k + dk).distance(p);
                    if d < f1 {
                        f2 = f1;
                        f1 = d;
                    } else if d < f2 {
                        f2 = d;
                    }
                }
            }
        }
        (f1, f2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fade_has_flat_ends() {
        assert_eq!(fade(0.0), 0.0);
        assert_eq!(fade(1.0), 1.0);
        assert_eq!(fade(0.5), 0.5);
        // f'(t) = 30t²(t − 1)²: zero at both ends.
        // The one-sided difference quotients are 10h² + O(h³).
        let h = 1e-4;
        assert!(((fade(h) - fade(0.0)) / h).abs() < 1.1e-7);
        assert!(((fade(1.0) - fade(1.0 - h)) / h).abs() < 1.1e-7);
    }

    #[test]
    fn permutation_is_a_permutation_per_seed() {
        let a = GradientNoise::new(1);
        let mut seen = [false; 256];
        for &p in a.permutation() {
            seen[p as usize] = true;
        }
        assert!(seen.iter().all(|&s| s));
        assert_eq!(a, GradientNoise::new(1));
        assert_ne!(a, GradientNoise::new(2));
        assert_eq!(a.noise(DVec3::new(f64::NAN, 1e300, 0.0)), 0.0);
    }
}
