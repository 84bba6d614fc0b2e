//! "Environment Mapping Filtering": maps blurred in advance for surfaces that are not perfect
//! mirrors, and the brute-force integral they approximate.
//!
//! A glossy surface with a Phong-like lobe of exponent `n` reflects towards `R` the
//! lobe-weighted average of the environment,
//! `I_n(R) = ∫ L(ω) max(0, R·ω)ⁿ dω / ∫ max(0, R·ω)ⁿ dω`, with `∫ max(0, R·ω)ⁿ dω = 2π/(n+1)`.
//! - [`cosine_prefilter`] tabulates `I_n` on a new cube map, each output texel the weighted sum
//!   over all source texels (weights `(R·ω)ⁿ` times the texel's exact solid angle; the back
//!   hemisphere, where the weight is exactly zero, is skipped and counted).
//! - The box levels of [`CubeMap`] are the cheap alternative: 2 × 2 averages, a blur that grows
//!   by two per level, picked by how glossy the surface is.
//! - [`glossy_reference`] integrates `I_n` of an environment *function* directly, in the lobe's
//!   own frame: with `μ = cos θ` from R, `I_n = (n+1)/(2π) ∫₀¹ μⁿ ∫₀^{2π} L dφ dμ`, by
//!   Gauss–Legendre in μ and the trapezoid rule in φ (spectrally accurate for the periodic
//!   integrand). The φ-average of a smooth L is smooth in μ (odd powers of sin θ cancel over
//!   φ), so the μ rule converges fast too.

use super::environment::{cube_direction, cube_solid_angle, CubeMap, Environment, Sky};
use super::work::Skips;
use crate::error::Error;
use crate::measure::{Experiment, Metric, Values};
use glam::{DVec3, Vec3};
use serde::Serialize;
use std::cell::OnceCell;
use std::f64::consts::{PI, TAU};
use std::rc::Rc;

/// Largest accepted lobe exponent.
pub const MAX_EXPONENT: u32 = 100_000;

/// The work of a prefilter.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct PrefilterStats {
    pub output_texels: u64,
    pub source_texels: u64,
    /// Lobe weights evaluated.
    pub products: u64,
    pub skipped: Skips,
}

/// The cosine-power prefilter of `source` (its level 0) with exponent `n` onto a new cube map
/// of `size × size` texels per face. Exponent 0 averages the hemisphere around each direction.
/// Errors: a size out of range, an exponent above [`MAX_EXPONENT`].
pub fn cosine_prefilter(
    source: &CubeMap,
    n: u32,
    size: u32,
    stats: &mut PrefilterStats,
) -> Result<CubeMap, Error> {
    if n > MAX_EXPONENT {
        return Err(Error::param(
            "exponent",
            format!("must be at most {MAX_EXPONENT}, got {n}"),
        ));
    }
    let faces = &source.levels()[0];
    let m = source.size();
    // Each source texel's direction, solid angle and radiance, computed once.
    let mut texels: Vec<(Vec3, f32, Vec3)> = Vec::with_capacity(6 * (m * m) as usize);
    for (face, tex) in faces.iter().enumerate() {
        for j in 0..m {
            for i in 0..m {
                let (a0, a1) = (
                    2.0 * i as f64 / m as f64 - 1.0,
                    2.0 * (i + 1) as f64 / m as f64 - 1.0,
                );
                let (b0, b1) = (
                    2.0 * j as f64 / m as f64 - 1.0,
                    2.0 * (j + 1) as f64 / m as f64 - 1.0,
                );
                let d = cube_direction(face, 0.5 * (a0 + a1), 0.5 * (b0 + b1)).normalize();
                let omega = cube_solid_angle(a0, a1, b0, b1);
                texels.push((d.as_vec3(), omega as f32, tex.get(i as usize, j as usize)));
            }
        }
    }
    stats.source_texels = texels.len() as u64;
    let mut skipped = 0u64;
    let out = CubeMap::from_fn(size, |r| {
        stats.output_texels += 1;
        let r = r.as_vec3();
        let (mut sum, mut weight) = (DVec3::ZERO, 0.0f64);
        for &(d, omega, l) in &texels {
            let c = r.dot(d);
            if c <= 0.0 {
                skipped += 1;
                continue;
            }
            let w = (c.powi(n as i32) * omega) as f64;
            sum += l.as_dvec3() * w;
            weight += w;
        }
        if weight > 0.0 {
            (sum / weight).as_vec3()
        } else {
            // Only for huge exponents whose weights all underflow: the lobe is a mirror.
            source.lookup(r.as_dvec3())
        }
    })
    .map_err(|e| match e {
        Error::InvalidParameter { message, .. } => Error::param("size", message),
        other => other,
    })?;
    stats.products += stats.output_texels * stats.source_texels - skipped;
    stats.skipped.add(
        "lobe weights of source texels",
        "the texel is behind the lobe's hemisphere (weight exactly 0)",
        skipped,
    );
    Ok(out)
}

/// Gauss–Legendre nodes and weights of `n ≥ 1` points on [0, 1] (Newton's method on the
/// Legendre polynomial from the usual cosine guesses), exact for polynomials of degree
/// `2n − 1`.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let n = n.max(1);
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        let mut z = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            // P_n(z) and P_n'(z) by the three-term recurrence.
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            // For n = 1 the loop does not run and (p1, p0) = (P_1, P_0) already.
            dp = n as f64 * (z * p1 - p0) / (z * z - 1.0);
            let dz = p1 / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        let wi = 2.0 / ((1.0 - z * z) * dp * dp);
        // Map [−1, 1] to [0, 1].
        x[i] = 0.5 * (1.0 - z);
        x[n - 1 - i] = 0.5 * (1.0 + z);
        w[i] = 0.5 * wi;
        w[n - 1 - i] = 0.5 * wi;
    }
    (x, w)
}

/// Quadrature points of [`glossy_reference`]: Gauss–Legendre nodes in μ and trapezoid points in
/// φ. 128 × 256 resolves the default sky's 6° sun inside a lobe of exponent 20 to about 10⁻⁹.
pub const REFERENCE_NODES: (usize, usize) = (128, 256);

/// `I_n(R)` of the environment function `radiance` (see the module comment), with `nodes`
/// Gauss–Legendre points in μ and `phis` trapezoid points in φ.
pub fn glossy_reference(
    radiance: &impl Fn(DVec3) -> DVec3,
    r: DVec3,
    n: u32,
    nodes: usize,
    phis: usize,
) -> DVec3 {
    let r = r.try_normalize().unwrap_or(DVec3::Z);
    let (t, b) = r.any_orthonormal_pair();
    let (mu, w) = gauss_legendre(nodes);
    let phis = phis.max(1);
    let mut sum = DVec3::ZERO;
    for (&m, &wm) in mu.iter().zip(&w) {
        let s = (1.0 - m * m).max(0.0).sqrt();
        let mut ring = DVec3::ZERO;
        for k in 0..phis {
            let phi = TAU * k as f64 / phis as f64;
            let d = m * r + s * (phi.cos() * t + phi.sin() * b);
            ring += radiance(d);
        }
        sum += ring * (TAU / phis as f64) * (wm * m.powi(n as i32));
    }
    sum * ((n as f64 + 1.0) / TAU)
}

/// `count` directions spread evenly over the sphere (the Fibonacci spiral), the probes of the
/// environment experiments.
pub fn fibonacci_directions(count: usize) -> Vec<DVec3> {
    let golden = PI * (3.0 - 5f64.sqrt());
    (0..count)
        .map(|k| {
            let z = 1.0 - 2.0 * (k as f64 + 0.5) / count as f64;
            let r = (1.0 - z * z).sqrt();
            let phi = golden * k as f64;
            DVec3::new(r * phi.cos(), r * phi.sin(), z)
        })
        .collect()
}

/// Lobe exponent of the experiments (a glossy, not mirror-like, surface).
pub const EXPERIMENT_EXPONENT: u32 = 20;
/// Probe directions of the experiments.
pub const EXPERIMENT_PROBES: usize = 48;
/// Face size of the source cube map of the cosine-prefilter experiment.
pub const COSINE_SOURCE_SIZE: u32 = 24;
/// Prefiltered face sizes measured.
pub const COSINE_LADDER: [u32; 7] = [2, 3, 4, 6, 8, 12, 16];
/// Face size of the cube map whose box levels are measured.
pub const BOX_SOURCE_SIZE: u32 = 64;

fn sky() -> Environment {
    Environment::Sky(Sky::default())
}

fn flatten(colours: impl Iterator<Item = DVec3>) -> Values {
    colours.flat_map(|c| c.to_array()).collect()
}

/// The reference values of both experiments: `I_20` of the default sky at the probes.
fn reference_values() -> Values {
    let env = sky();
    let f = |d: DVec3| env.radiance(d);
    let (nodes, phis) = REFERENCE_NODES;
    flatten(
        fibonacci_directions(EXPERIMENT_PROBES)
            .into_iter()
            .map(|r| glossy_reference(&f, r, EXPERIMENT_EXPONENT, nodes, phis)),
    )
}

fn sky_cube(size: u32) -> CubeMap {
    let env = sky();
    CubeMap::from_fn(size, |d| env.radiance(d).as_vec3()).expect("a valid size")
}

const REFERENCE_TEXT: &str = "the lobe integral ∫L(ω)max(0,R·ω)²⁰dω/∫max(0,R·ω)²⁰dω of the \
     analytic sky, Gauss–Legendre 128 × trapezoid 256 in the lobe's frame, at 48 directions; \
     RMSE over their RGB";

/// The experiments of the module: cosine prefiltering by output size, and box levels.
pub fn experiments() -> Vec<Experiment> {
    vec![cosine_experiment(), box_experiment()]
}

/// `envmap-prefilter-cosine`: the exponent-20 prefilter of a 24² sky cube map onto faces of
/// 2 … 16 texels, looked up bilinearly at the probes; the time includes the prefilter.
pub fn cosine_experiment() -> Experiment {
    let source: Rc<OnceCell<CubeMap>> = Rc::default();
    Experiment {
        name: "envmap-prefilter-cosine".into(),
        knob: "prefiltered cube face size (texels)".into(),
        reference: REFERENCE_TEXT.into(),
        metric: Metric::Rmse,
        settings: COSINE_LADDER.iter().map(|&n| n as f64).collect(),
        compute_reference: Box::new(reference_values),
        approximate: Box::new(move |size| {
            let src = source.get_or_init(|| sky_cube(COSINE_SOURCE_SIZE));
            let size = size.round().clamp(1.0, 64.0) as u32;
            match cosine_prefilter(
                src,
                EXPERIMENT_EXPONENT,
                size,
                &mut PrefilterStats::default(),
            ) {
                Ok(map) => flatten(
                    fibonacci_directions(EXPERIMENT_PROBES)
                        .into_iter()
                        .map(|r| map.lookup(r).as_dvec3()),
                ),
                Err(_) => Vec::new(),
            }
        }),
    }
}

/// `envmap-prefilter-box`: the box level of a 64² sky cube map read for the glossy lobe, from
/// the sharp level 0 (a mirror) to 1 × 1 faces; the best level is where a texel is about as
/// wide as the lobe.
pub fn box_experiment() -> Experiment {
    let cube: Rc<OnceCell<CubeMap>> = Rc::default();
    let levels = (BOX_SOURCE_SIZE as f64).log2() as u32;
    Experiment {
        name: "envmap-prefilter-box".into(),
        knob: "box prefilter level (0 = sharp, face side 64/2^level)".into(),
        reference: REFERENCE_TEXT.into(),
        metric: Metric::Rmse,
        settings: (0..=levels).map(|k| k as f64).collect(),
        compute_reference: Box::new(reference_values),
        approximate: Box::new(move |level| {
            let map = cube.get_or_init(|| sky_cube(BOX_SOURCE_SIZE));
            flatten(
                fibonacci_directions(EXPERIMENT_PROBES)
                    .into_iter()
                    .map(|r| map.lookup_blurred(r, level).as_dvec3()),
            )
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        for n in [1usize, 2, 5, 16, 64] {
            let (x, w) = gauss_legendre(n);
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-14, "n = {n}");
            // ∫₀¹ x^k dx = 1/(k+1) for k ≤ 2n − 1.
            for k in 0..2 * n {
                let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(k as i32)).sum();
                assert!(
                    (q - 1.0 / (k as f64 + 1.0)).abs() < 1e-13,
                    "n = {n}, k = {k}: {q}"
                );
            }
        }
    }

    #[test]
    fn fibonacci_directions_are_unit_and_balanced() {
        let d = fibonacci_directions(100);
        assert!(d.iter().all(|v| (v.length() - 1.0).abs() < 1e-15));
        assert!(d.iter().sum::<DVec3>().length() < 0.1);
    }
}
