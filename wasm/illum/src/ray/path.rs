//! True global illumination (slide "True Global Illumination Example"): a small unbiased path
//! tracer on the same scene, the reference the Whitted image is compared against.
//!
//! It solves the light transport of the lecture's own model: at every hit the direct light of
//! the lights is the common illumination model without its ambient term ([`Lighting::shade_with`]
//! with `I_a = 0`: the diffuse and specular terms, with shadow feelers, area lights sampled);
//! the light that reaches the point *indirectly* — what the ambient term stands in for — is
//! followed: with probability `p_d` the path bounces diffusely (a cosine-distributed direction:
//! for the Lambertian BRDF `k_d/π` the estimator is `k_d·L_in`), with `p_r` along the mirror
//! direction (`k_r·L_in`), with `p_t` through the surface (`k_t·L_in`, refracted, or mirrored at
//! total internal reflection), each weighted by `k/p`, and with the rest it ends (Russian
//! roulette: the estimator stays unbiased). The `p` are the channels' largest coefficients,
//! which sum to at most 1 by the `k_d + k_r + k_t ≤ 1` rule. A path that leaves the scene brings
//! the background, a uniform sky. The specular lobe (`k_s`) is a direct-light highlight here as in
//! the Whitted tracer; lights are reached only by their feelers (an area light is not hit by
//! a bounce), so nothing is counted twice.
//!
//! Primary rays are the Whitted tracer's (through the pixel centres), so the difference of
//! the two images is the light transport alone. Paths longer than `MAX_BOUNCES` are cut (a bias
//! below `(max k)^64`, invisible).

use super::optics::{reflect, refract, Refraction};
use super::primary::Eye;
use super::shadow::Feelers;
use super::trace::{blocks, TraceOptions, TraceWork};
use super::world::World;
use super::{offset_origin, Ray64};
use crate::image::Rows;
use crate::sample::Rng;
use crate::scene::{plan, Scene};
use crate::shading::fresnel::dielectric;
use crate::shading::{Lighting, ShadeWork};
use glam::{DVec3, Vec3};

/// Bounces after which a path is cut.
pub const MAX_BOUNCES: u32 = 64;
/// Most paths per pixel.
pub const MAX_PATHS: u32 = 65_536;

/// The path tracer of one scene.
pub struct PathTracer<'w> {
    world: &'w World<'w>,
    scene: &'w Scene,
    options: TraceOptions,
    /// The direct light: the scene's lighting without its ambient term.
    lighting: Lighting<DVec3>,
    fog: Option<(DVec3, f64)>,
}

/// A cosine-distributed unit direction about the unit normal `n`.
fn cosine_direction(n: DVec3, rng: &mut Rng) -> DVec3 {
    let (a, b) = n.any_orthonormal_pair();
    let r = rng.next_f64().sqrt();
    let phi = std::f64::consts::TAU * rng.next_f64();
    let z = (1.0 - r * r).max(0.0).sqrt();
    (a * (r * phi.cos()) + b * (r * phi.sin()) + n * z).normalize_or(n)
}

impl<'w> PathTracer<'w> {
    /// The path tracer of `scene` on `world`; of `options` it uses `shadows`, `fresnel`, `seed`,
    /// `block` and `background` (a path's length is decided by the roulette, not `max_depth`).
    pub fn new(world: &'w World<'w>, scene: &'w Scene, options: TraceOptions) -> PathTracer<'w> {
        let mut lighting = plan(scene).lighting::<DVec3>(scene);
        lighting.ambient = DVec3::ZERO;
        lighting.fog = None;
        if !options.shadows {
            lighting.occludable.iter_mut().for_each(|o| *o = false);
        }
        PathTracer {
            world,
            scene,
            options,
            lighting,
            fog: scene.fog.map(|f| (DVec3::from(f.colour.0), f.density)),
        }
    }

    /// One path's estimate of the light along `ray`.
    fn path(
        &self,
        ray: Ray64,
        rng: &mut Rng,
        work: &mut TraceWork,
        shade: &mut ShadeWork,
    ) -> DVec3 {
        let g = self.world.geometry;
        let (mut ray, mut beta, mut sum) = (ray, DVec3::ONE, DVec3::ZERO);
        for bounce in 0..=MAX_BOUNCES {
            let Some(h) = g.closest(&ray, 0.0, f64::INFINITY, &mut work.tests) else {
                let sky = self
                    .fog
                    .map_or(DVec3::from(self.options.background.0), |(c, _)| c);
                return sum + beta * sky;
            };
            if let Some((colour, density)) = self.fog {
                let f = (-density * h.t * ray.direction.length()).exp();
                sum += beta * colour * (1.0 - f);
                beta *= f;
            }
            let n = if h.front { h.normal } else { -h.normal };
            let s = self.world.surface(h.object);
            let m = s.at(h.point, n);
            let part = g.parts[h.object as usize];
            let on = (part.flat || (part.convex && h.front)).then_some(h.object as usize);
            let mut feelers = Feelers::new(g, &mut work.tests, on);
            sum += beta
                * self.lighting.shade_with(
                    &m,
                    h.point,
                    n,
                    ray.origin,
                    &mut feelers,
                    Some(rng),
                    shade,
                );
            work.shadow += feelers.verdict_feelers;
            if bounce == MAX_BOUNCES {
                break;
            }
            // The three ways on, with their coefficients.
            let (mut kr, mut kt) = (s.kr, s.kt);
            let (eta_i, eta_r) = if h.front { (1.0, s.eta) } else { (s.eta, 1.0) };
            let through = if kt.max_element() > 0.0 {
                match refract(ray.direction, n, eta_i, eta_r) {
                    Refraction::Transmitted { t, cos_i, .. } => {
                        if self.options.fresnel {
                            let f = dielectric(cos_i, eta_i, eta_r);
                            kr += kt * f;
                            kt *= 1.0 - f;
                        }
                        t
                    }
                    Refraction::TotalInternalReflection { r, .. } => {
                        work.total_internal_reflections += 1;
                        r
                    }
                }
            } else {
                DVec3::ZERO
            };
            let p = [m.kd.max_element(), kr.max_element(), kt.max_element()];
            let total = p.iter().sum::<f64>().max(1.0);
            let xi = rng.next_f64() * total;
            let (dir, k, pk) = if xi < p[0] {
                (cosine_direction(n, rng), m.kd, p[0])
            } else if xi < p[0] + p[1] {
                (reflect(ray.direction, n), kr, p[1])
            } else if xi < p[0] + p[1] + p[2] {
                (through, kt, p[2])
            } else {
                break; // absorbed
            };
            beta *= k * (total / pk);
            if xi < p[0] + p[1] {
                work.reflection += 1;
            } else {
                work.refraction += 1;
            }
            ray = Ray64 {
                origin: offset_origin(h.point, h.normal, dir),
                direction: dir,
            };
        }
        sum
    }

    /// The mean of `paths` paths through the centre of pixel `(x, y)`.
    pub fn pixel(
        &self,
        eye: &Eye,
        width: u32,
        x: u32,
        y: u32,
        paths: u32,
        work: &mut TraceWork,
    ) -> DVec3 {
        let mut rng = Rng::with_stream(
            self.options.seed as u64 ^ 0x9e37_79b9,
            y as u64 * width as u64 + x as u64,
        );
        let mut shade = ShadeWork::default();
        let ray = eye.through_centre(x, y);
        let paths = paths.clamp(1, MAX_PATHS);
        let mut sum = DVec3::ZERO;
        for _ in 0..paths {
            sum += self.path(ray, &mut rng, work, &mut shade);
        }
        work.primary += paths as u64;
        work.shadow += shade.shadow_feelers;
        work.light_samples += shade.light_samples;
        work.feelers_saved += shade.feelers_saved;
        sum / paths as f64
    }

    /// The rows `rows` of a `width × height` frame with `paths` paths per pixel.
    pub fn trace(&self, width: u32, height: u32, rows: Rows, paths: u32) -> (Vec<Vec3>, TraceWork) {
        let eye = Eye::new(&self.scene.camera, width, height);
        blocks(width, height, rows, self.options.block, |x, y, work| {
            self.pixel(&eye, width, x, y, paths, work)
        })
    }
}
