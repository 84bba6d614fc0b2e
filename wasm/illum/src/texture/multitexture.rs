//! "Multitexturing: Combination of Mappings": two or more textures on one surface, each a small
//! per-sample function that a renderer chains at a fragment:
//! - texture + dirt: [`with_dirt`] darkens the base colour where the dirt map is;
//! - texture + light map: [`with_light_map`] multiplies the albedo by stored irradiance (e.g. a
//!   radiosity solution baked into a texture);
//! - texture + bump map: the texture gives `k_d`'s colour, the bump map the normal of
//!   [`diffuse`];
//! - photo + annotations: [`with_annotation`] lays ink over the photo by its coverage alpha;
//! - bump + environment + texture: [`BumpEnvTexture`], all three at once.

use super::bump::{bump_normal, BumpMap};
use super::environment::{reflect_f32, CubeMap};
use super::filter::{FilterStats, Prepared};
use super::footprint::Footprint;
use super::work::Skips;
use crate::shading::lambert_cos;
use glam::{Vec2, Vec3};
use serde::Serialize;

/// Texture + dirt: `base · (1 − amount·dirt)`, dirt and amount clamped to [0, 1] (no dirt or
/// amount 0 leave the base unchanged; full dirt at amount 1 is black).
pub fn with_dirt(base: Vec3, dirt: f32, amount: f32) -> Vec3 {
    let k = (clamp01(dirt) * clamp01(amount)).min(1.0);
    base * (1.0 - k)
}

/// Texture + light map: the albedo times the irradiance stored in the light map, per channel
/// (negative or non-finite irradiance reads as 0).
pub fn with_light_map(albedo: Vec3, irradiance: Vec3) -> Vec3 {
    let e = if irradiance.is_finite() {
        irradiance.max(Vec3::ZERO)
    } else {
        Vec3::ZERO
    };
    albedo * e
}

/// Photo + annotations: `α·ink + (1 − α)·photo` with the annotation's coverage `α` clamped to
/// [0, 1] (the "over" operator with the photo opaque).
pub fn with_annotation(photo: Vec3, ink: Vec3, alpha: f32) -> Vec3 {
    let a = clamp01(alpha);
    ink * a + photo * (1.0 - a)
}

fn clamp01(x: f32) -> f32 {
    if x.is_nan() {
        0.0
    } else {
        x.clamp(0.0, 1.0)
    }
}

/// Ambient plus diffuse of slide 10 with a coloured albedo: `albedo · (k_a·I_a + k_d·I_l·(N·L))`,
/// `N·L` clamped at 0 (by [`lambert_cos`]); `n` and `l` are normalized here (zero gives the
/// ambient term alone).
pub fn diffuse(albedo: Vec3, n: Vec3, l: Vec3, k_a: f32, i_a: f32, k_d: f32, i_l: f32) -> Vec3 {
    let c = n.normalize_or_zero().dot(l.normalize_or_zero());
    let i = k_a * i_a + lambert_cos(k_d as f64, i_l as f64, c as f64) as f32;
    albedo * i
}

/// The work of [`BumpEnvTexture::shade`] calls.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct MultiStats {
    pub samples: u64,
    pub texture_lookups: u64,
    pub bump_lookups: u64,
    pub environment_lookups: u64,
    pub filter: FilterStats,
    pub skipped: Skips,
}

/// The slide's last example, bump + environment + texture: the bump map perturbs the normal,
/// the texture colours the diffuse term, the environment map is reflected about the perturbed
/// normal: `c = tex(uv)·(k_a I_a + k_d I_l max(0, N'·L)) + k_r · env(2(N'·V)N' − V)`.
#[derive(Debug, Clone, Copy)]
pub struct BumpEnvTexture<'a> {
    pub texture: &'a Prepared<Vec3>,
    pub bump: &'a BumpMap,
    pub environment: &'a CubeMap,
    pub k_a: f32,
    pub i_a: f32,
    pub k_d: f32,
    pub i_l: f32,
    pub k_r: f32,
}

/// What a renderer knows at one fragment: the surface parameters and the pixel's footprint in
/// the texture, the tangents, and the directions towards the viewer and the light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fragment {
    pub uv: Vec2,
    pub footprint: Footprint,
    pub p_u: Vec3,
    pub p_v: Vec3,
    pub v: Vec3,
    pub l: Vec3,
}

impl BumpEnvTexture<'_> {
    /// The colour of one fragment. Work left out (and counted): the texture when
    /// `k_d = k_a = 0`, the environment when `k_r = 0`.
    pub fn shade(&self, f: &Fragment, stats: &mut MultiStats) -> Vec3 {
        let Fragment {
            uv,
            footprint,
            p_u,
            p_v,
            v,
            l,
        } = *f;
        stats.samples += 1;
        let n = p_u.cross(p_v).normalize_or_zero();
        let (b_u, b_v) = self.bump.gradient(uv);
        stats.bump_lookups += 1;
        let np = bump_normal(p_u, p_v, n, b_u, b_v);
        let mut c = Vec3::ZERO;
        if self.k_d == 0.0 && self.k_a == 0.0 {
            stats.skipped.add("texture lookup", "k_a = k_d = 0", 1);
        } else {
            let albedo = self.texture.sample(&footprint, &mut stats.filter);
            stats.texture_lookups += 1;
            c += diffuse(albedo, np, l, self.k_a, self.i_a, self.k_d, self.i_l);
        }
        if self.k_r == 0.0 {
            stats.skipped.add("environment lookup", "k_r = 0", 1);
        } else {
            let r = reflect_f32(np, v);
            stats.environment_lookups += 1;
            c += self.environment.lookup(r.as_dvec3()) * self.k_r;
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layers_by_hand() {
        let base = Vec3::new(0.8, 0.6, 0.4);
        assert_eq!(with_dirt(base, 0.0, 1.0), base);
        assert_eq!(with_dirt(base, 0.5, 0.5), base * 0.75);
        assert_eq!(with_dirt(base, 2.0, 9.0), Vec3::ZERO);
        assert_eq!(with_light_map(base, Vec3::ONE), base);
        assert_eq!(
            with_light_map(base, Vec3::new(0.5, 2.0, -1.0)),
            Vec3::new(0.4, 1.2, 0.0)
        );
        let ink = Vec3::new(1.0, 0.0, 0.0);
        assert_eq!(with_annotation(base, ink, 0.0), base);
        assert_eq!(with_annotation(base, ink, 1.0), ink);
        assert_eq!(with_annotation(base, ink, f32::NAN), base);
        // 0.1·1 + 0.7·1·cos 60° = 0.45.
        let l = Vec3::new(3f32.sqrt() / 2.0, 0.0, 0.5);
        let d = diffuse(Vec3::ONE, Vec3::Z, l, 0.1, 1.0, 0.7, 1.0);
        assert!((d - Vec3::splat(0.45)).length() < 1e-6);
        assert_eq!(
            diffuse(Vec3::ONE, Vec3::Z, -Vec3::Z, 0.1, 1.0, 0.7, 1.0),
            Vec3::splat(0.1)
        );
    }
}
