//! The Whitted ray tracer of slide "Ray-Tracing: Basic Algorithm": for every pixel
//!
//! 1. trace the **primary ray** eye → pixel and find the closest intersection `P`;
//! 2. for every light, trace a **shadow feeler** `P → L`; the light adds its influence only if
//!    nothing lies between (the common illumination model, [`Lighting::shade_with`], asks the
//!    feelers of [`Feelers`]);
//! 3. if the surface reflects, trace the reflected ray and add `k_r·X_r`;
//! 4. if it is transparent, trace the refracted ray and add `k_t·X_t`,
//!
//! so `I = I_d + I_r + I_t` (slide "A Complete Shading Method"), `k_d + k_r + k_t ≤ 1` kept by
//! normalising the materials ([`super::world`]).
//!
//! **Total internal reflection.** Where Snell's law has no solution (leaving glass past the
//! critical angle) there is no refracted ray; all the light the transmission would carry is
//! reflected, so the transmitted child runs along the mirror direction `R` with weight `k_t` —
//! the node says `total_internal_reflection` — and nothing is lost or created. With `fresnel`
//! the transmitted share is split further by the exact dielectric reflectance `F(θ)`:
//! `k_r' = k_r + k_t·F`, `k_t' = k_t·(1 − F)` (F = 1 at total internal reflection).
//!
//! **Stopping.** A secondary ray deeper than `max_depth` is not traced (depth 0 traces primary
//! rays only), nor one whose weight (the product of the coefficients down to it) is below
//! `cutoff` in every channel; both are counted, and the light they would bring counts as 0.
//! Media are not nested: a ray entering a surface from its front goes from air (η = 1) into the
//! material's η, one leaving through the back the other way.
//!
//! **The plan obeyed.** Feelers only for lights something can occlude (`Plan::shadows`);
//! reflection rays only if some `k_r > 0` (or `fresnel` and some `k_t > 0`), refraction rays only
//! if some `k_t > 0`; supersampling only when `samples > 1`. Everything left out is listed in
//! [`Tracer::skipped`]; rays are counted by kind in [`TraceWork`].
//!
//! **Fog and tone.** The scene's depth fog acts on every ray over its own length,
//! `I' = f·I + (1 − f)·I_fog` with `f = e^(−density·t)`; a ray that hits nothing brings the
//! background (the fog colour when there is fog). Pixels are shown by the scene's tone mapping.
//!
//! **Progressive frames.** With `block = b > 1` one ray set is traced per `b × b` block of
//! pixels (through the centre of its middle pixel) and the block filled with it: a coarse frame
//! first while the user drags, the full one after. Randomness (jitter, area-light samples) is
//! seeded per pixel, so a pixel comes out the same whatever the band or block it is traced in.

use super::optics::{reflect, refract, Refraction};
use super::primary::{sample_point, Eye, Supersampling};
use super::shadow::Feelers;
use super::tree::{LightSeen, NodeHit, RayKind, RayNode, Stopped, MAX_FEELERS_SHOWN};
use super::world::World;
use super::{counts::Counts, offset_origin, Ray64};
use crate::image::{from_rgb_tone, RgbaImage, Rows};
use crate::sample::Rng;
use crate::scene::{plan, Plan, Scene, Skipped};
use crate::shading::fresnel::dielectric;
use crate::shading::{Lighting, Rgb, ShadeWork};
use crate::spec::{choice, colour, field, integer, number, object, Kind};
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};

/// Deepest accepted depth limit.
pub const MAX_DEPTH: u32 = 50;
/// Most samples per pixel side (n × n = 1024 per pixel).
pub const MAX_SAMPLES: u32 = 32;
/// Largest progressive block side.
pub const MAX_BLOCK: u32 = 32;

/// How the tracer runs; `{}` is the default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct TraceOptions {
    /// Deepest secondary ray (0: primary rays only).
    pub max_depth: u32,
    /// Secondary rays whose weight is below this in every channel are not traced.
    pub cutoff: f64,
    pub shadows: bool,
    pub reflection: bool,
    pub refraction: bool,
    /// Split the transmitted light by the exact Fresnel reflectance at `η`.
    pub fresnel: bool,
    /// n for n × n samples per pixel (1: through the pixel centre).
    pub samples: u32,
    pub sampling: Supersampling,
    pub seed: u32,
    /// Progressive frames: one traced sample per `block × block` pixels.
    pub block: u32,
    /// What a ray that hits nothing brings (without fog).
    pub background: Rgb,
}

impl Default for TraceOptions {
    fn default() -> Self {
        TraceOptions {
            max_depth: 5,
            cutoff: 1.0 / 256.0,
            shadows: true,
            reflection: true,
            refraction: true,
            fresnel: false,
            samples: 1,
            sampling: Supersampling::Jittered,
            seed: 1,
            block: 1,
            background: Rgb([0.04, 0.05, 0.08]),
        }
    }
}

impl TraceOptions {
    pub fn spec() -> Kind {
        object(vec![
            field("max_depth", integer(0, MAX_DEPTH as u64)),
            field("cutoff", number(0.0, 1.0)),
            field("shadows", Kind::Boolean),
            field("reflection", Kind::Boolean),
            field("refraction", Kind::Boolean),
            field("fresnel", Kind::Boolean),
            field("samples", integer(1, MAX_SAMPLES as u64)),
            field("sampling", choice(&["regular", "jittered"])),
            field("seed", integer(0, u32::MAX as u64)),
            field("block", integer(1, MAX_BLOCK as u64)),
            field("background", colour(0.0, crate::light::MAX_INTENSITY)),
        ])
    }
}

/// The work of a frame (or band), by kind; every field adds up over the bands of a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, ts_rs::TS)]
pub struct TraceWork {
    /// Rays by kind (shadow: feelers, including the whole-light test's corner feelers).
    pub primary: u64,
    pub shadow: u64,
    pub reflection: u64,
    pub refraction: u64,
    /// Secondary rays not traced: weight below the cutoff, or past the depth limit.
    pub cut_off: u64,
    pub depth_limited: u64,
    pub total_internal_reflections: u64,
    /// Light samples evaluated, and area-light feelers saved by a whole-light verdict.
    pub light_samples: u64,
    pub feelers_saved: u64,
    /// Pixels with a channel above 1 (clipped unless the tone mapping keeps them).
    pub clipped_pixels: u64,
    /// Intersection tests by kind and tests saved.
    #[serde(flatten)]
    pub tests: Counts,
}

/// The tracer of one scene: its world, the lighting the plan keeps, and the passes it runs.
pub struct Tracer<'w> {
    pub world: &'w World<'w>,
    pub scene: &'w Scene,
    pub options: TraceOptions,
    pub plan: Plan,
    lighting: Lighting<DVec3>,
    reflection: bool,
    refraction: bool,
    fog: Option<(DVec3, f64)>,
    skipped: Vec<Skipped>,
}

/// The running state of one pixel's rays.
struct Cx {
    work: TraceWork,
    shade: ShadeWork,
    rng: Rng,
}

impl<'w> Tracer<'w> {
    pub fn new(world: &'w World<'w>, scene: &'w Scene, options: TraceOptions) -> Tracer<'w> {
        let plan = plan(scene);
        let mut lighting = plan.lighting::<DVec3>(scene);
        // The tracer fogs each ray over its length instead of the model's eye distance.
        lighting.fog = None;
        let mut skipped = plan.skipped.clone();
        if !options.shadows {
            lighting.occludable.iter_mut().for_each(|o| *o = false);
            if plan.shadows.iter().any(|&s| s) {
                skipped.push(Skipped::new(
                    "shadow feelers",
                    "turned off (options.shadows)",
                ));
            }
        }
        let depth_ok = options.max_depth > 0;
        let mut pass = |name: &str, planned: bool, wanted: bool| {
            if !planned {
                if let Some(s) = plan.ray_skipped.iter().find(|s| s.pass == name) {
                    skipped.push(s.clone());
                }
            } else if !wanted {
                skipped.push(Skipped::new(name, "turned off in the options"));
            } else if !depth_ok {
                skipped.push(Skipped::new(
                    name,
                    "the depth limit is 0 (primary rays only)",
                ));
            }
            planned && wanted && depth_ok
        };
        let refraction = pass("refraction rays", plan.refraction, options.refraction);
        // Fresnel moves part of k_t into the reflected ray: then reflection needs only k_t > 0.
        let fresnel_reflects = options.fresnel && refraction;
        let reflection = pass(
            "reflection rays",
            plan.reflection || fresnel_reflects,
            options.reflection,
        );
        if options.samples <= 1 {
            skipped.push(Skipped::new(
                "supersampling",
                "not asked for: one ray through each pixel centre",
            ));
        }
        Tracer {
            world,
            scene,
            options,
            lighting,
            reflection,
            refraction,
            fog: scene.fog.map(|f| (DVec3::from(f.colour.0), f.density)),
            skipped,
            plan,
        }
    }

    /// The passes left out, with the reason (the plan's and the options').
    pub fn skipped(&self) -> &[Skipped] {
        &self.skipped
    }

    fn cx(&self, width: u32, x: u32, y: u32) -> Cx {
        Cx {
            work: TraceWork::default(),
            shade: ShadeWork::default(),
            rng: Rng::with_stream(self.options.seed as u64, y as u64 * width as u64 + x as u64),
        }
    }

    /// The light brought back along `ray` (unit direction) of `kind` at `depth` with `weight`;
    /// with `rec`, the node records what happened.
    fn radiance(
        &self,
        ray: &Ray64,
        kind: RayKind,
        depth: u32,
        weight: DVec3,
        cx: &mut Cx,
        mut rec: Option<&mut RayNode>,
    ) -> DVec3 {
        match kind {
            RayKind::Primary => cx.work.primary += 1,
            RayKind::Reflected => cx.work.reflection += 1,
            RayKind::Transmitted => cx.work.refraction += 1,
        }
        let g = self.world.geometry;
        let Some(h) = g.closest(ray, 0.0, f64::INFINITY, &mut cx.work.tests) else {
            let background = DVec3::from(self.options.background.0);
            let (f, i) = self.fog.map_or((1.0, background), |(c, _)| (0.0, c));
            if let Some(node) = rec {
                node.local = background.to_array();
                node.fog = f;
                node.radiance = i.to_array();
            }
            return i;
        };
        let n = if h.front { h.normal } else { -h.normal };
        let s = self.world.surface(h.object);
        let m = s.at(h.point, n);
        let part = g.parts[h.object as usize];
        let on = (part.flat || (part.convex && h.front)).then_some(h.object as usize);
        let local = match rec.as_deref_mut() {
            Some(node) => self.local_recorded(&m, h.point, n, ray.origin, on, cx, node),
            None => {
                let mut feelers = Feelers::new(g, &mut cx.work.tests, on);
                let i = self.lighting.shade_with(
                    &m,
                    h.point,
                    n,
                    ray.origin,
                    &mut feelers,
                    Some(&mut cx.rng),
                    &mut cx.shade,
                );
                cx.work.shadow += feelers.verdict_feelers;
                i
            }
        };
        let (mut kr, mut kt) = (s.kr, s.kt);
        let (eta_i, eta_r) = if h.front { (1.0, s.eta) } else { (s.eta, 1.0) };
        let mut tir = false;
        let mut transmitted = None;
        if self.refraction && kt.max_element() > 0.0 {
            match refract(ray.direction, n, eta_i, eta_r) {
                Refraction::Transmitted { t, cos_i, .. } => {
                    if self.options.fresnel {
                        let f = dielectric(cos_i, eta_i, eta_r);
                        kr += kt * f;
                        kt *= 1.0 - f;
                    }
                    transmitted = Some(t);
                }
                Refraction::TotalInternalReflection { r, .. } => {
                    tir = true;
                    cx.work.total_internal_reflections += 1;
                    transmitted = Some(r);
                }
            }
        }
        if let Some(node) = rec.as_deref_mut() {
            node.hit = Some(NodeHit {
                object: h.object,
                material: self
                    .scene
                    .objects
                    .get(h.object as usize)
                    .map_or("default", |o| o.material())
                    .to_string(),
                t: h.t,
                point: h.point.to_array(),
                normal: n.to_array(),
                front: h.front,
                eta: (s.kt.max_element() > 0.0).then_some([eta_i, eta_r]),
            });
            node.local = local.to_array();
            node.k_r = if self.reflection {
                kr.to_array()
            } else {
                [0.0; 3]
            };
            node.k_t = if transmitted.is_some() {
                kt.to_array()
            } else {
                [0.0; 3]
            };
            node.total_internal_reflection = tir;
        }
        let mut i = local;
        if self.reflection && kr.max_element() > 0.0 {
            let x = self.child(
                h.point,
                h.normal,
                reflect(ray.direction, n),
                RayKind::Reflected,
                depth,
                weight * kr,
                cx,
                rec.as_deref_mut(),
            );
            i += kr * x;
        }
        if let Some(d) = transmitted {
            let x = self.child(
                h.point,
                h.normal,
                d,
                RayKind::Transmitted,
                depth,
                weight * kt,
                cx,
                rec.as_deref_mut(),
            );
            i += kt * x;
        }
        let mut f = 1.0;
        if let Some((colour, density)) = self.fog {
            f = (-density * h.t * ray.direction.length()).exp();
            i = i * f + colour * (1.0 - f);
        }
        if let Some(node) = rec {
            node.fog = f;
            node.radiance = i.to_array();
        }
        i
    }

    /// A reflected or transmitted ray from surface point `p` (surface normal `n`) along `dir`,
    /// unless the depth limit or the cutoff stops it.
    #[allow(clippy::too_many_arguments)]
    fn child(
        &self,
        p: DVec3,
        n: DVec3,
        dir: DVec3,
        kind: RayKind,
        depth: u32,
        w: DVec3,
        cx: &mut Cx,
        rec: Option<&mut RayNode>,
    ) -> DVec3 {
        let stop = if depth >= self.options.max_depth {
            cx.work.depth_limited += 1;
            Some(format!(
                "the depth limit {} is reached",
                self.options.max_depth
            ))
        } else if w.max_element() < self.options.cutoff {
            cx.work.cut_off += 1;
            Some(format!(
                "its weight {:.2e} is below the cutoff {:.2e}",
                w.max_element(),
                self.options.cutoff
            ))
        } else {
            None
        };
        let ray = Ray64 {
            origin: offset_origin(p, n, dir),
            direction: dir,
        };
        match (stop, rec) {
            (Some(reason), Some(node)) => {
                node.stopped.push(Stopped { kind, reason });
                DVec3::ZERO
            }
            (Some(_), None) => DVec3::ZERO,
            (None, None) => self.radiance(&ray, kind, depth + 1, w, cx, None),
            (None, Some(node)) => {
                let mut c = RayNode::new(
                    kind,
                    depth + 1,
                    ray.origin.to_array(),
                    dir.to_array(),
                    w.to_array(),
                );
                let x = self.radiance(&ray, kind, depth + 1, w, cx, Some(&mut c));
                node.children.push(c);
                x
            }
        }
    }

    /// `I_d` light by light with every feeler recorded (the same random numbers in the same
    /// order as the unrecorded sum, so the tree shows the pixel's own values).
    #[allow(clippy::too_many_arguments)]
    fn local_recorded(
        &self,
        m: &crate::shading::Coefficients<DVec3>,
        p: DVec3,
        n: DVec3,
        eye: DVec3,
        on: Option<usize>,
        cx: &mut Cx,
        node: &mut RayNode,
    ) -> DVec3 {
        let mut total = m.ka * self.lighting.ambient;
        for (j, light) in self.lighting.lights.iter().enumerate() {
            let one = Lighting {
                ambient: DVec3::ZERO,
                lights: vec![*light],
                occludable: vec![self.lighting.occludable[j]],
                ..self.lighting.clone()
            };
            let mut feelers = Feelers::new(self.world.geometry, &mut cx.work.tests, on);
            feelers.record = Some(Vec::new());
            let mut work = ShadeWork::default();
            let term = one.shade_with(m, p, n, eye, &mut feelers, Some(&mut cx.rng), &mut work);
            cx.work.shadow += feelers.verdict_feelers;
            let recorded = feelers.record.take().unwrap_or_default();
            cx.shade += work;
            let note = if !self.lighting.occludable[j] {
                Some(
                    if self.options.shadows {
                        "nothing can block this light: no feeler (the plan)"
                    } else {
                        "shadow feelers are turned off"
                    }
                    .to_string(),
                )
            } else if work.feelers_saved > 0 {
                Some(
                    if term.max_element() > 0.0 {
                        "the whole light is seen: no feeler per sample"
                    } else {
                        "the whole light is hidden: no feeler per sample"
                    }
                    .to_string(),
                )
            } else if work.shadow_feelers == 0 {
                Some("the light is behind the surface (N·L ≤ 0): no feeler needed".to_string())
            } else {
                None
            };
            node.lights.push(LightSeen {
                light: self.plan.lights[j] as u32,
                term: term.to_array(),
                samples: work.light_samples,
                feelers: work.shadow_feelers,
                blocked: recorded.iter().filter(|f| f.blocked).count() as u64,
                shown: recorded.into_iter().take(MAX_FEELERS_SHOWN).collect(),
                note,
            });
            total += term;
        }
        total
    }

    /// The intensity of pixel `(x, y)` of a `width`-wide image: the mean over its samples.
    pub fn pixel(&self, eye: &Eye, width: u32, x: u32, y: u32, work: &mut TraceWork) -> DVec3 {
        let mut cx = self.cx(width, x, y);
        let n = self.options.samples.clamp(1, MAX_SAMPLES);
        let mut sum = DVec3::ZERO;
        for k in 0..n * n {
            let ray = if n == 1 {
                eye.through_centre(x, y)
            } else {
                let (sx, sy) = sample_point(x, y, k, n, self.options.sampling, &mut cx.rng);
                eye.ray(sx, sy)
            };
            sum += self.radiance(&ray, RayKind::Primary, 0, DVec3::ONE, &mut cx, None);
        }
        add(work, &cx);
        sum / (n * n) as f64
    }

    /// The rows `rows` of a `width × height` frame as linear RGB, and the work done.
    pub fn trace(&self, width: u32, height: u32, rows: Rows) -> (Vec<Vec3>, TraceWork) {
        let eye = Eye::new(&self.scene.camera, width, height);
        blocks(width, height, rows, self.options.block, |x, y, work| {
            self.pixel(&eye, width, x, y, work)
        })
    }

    /// [`Tracer::trace`] shown by the scene's tone mapping.
    pub fn render(&self, width: u32, height: u32, rows: Rows) -> (RgbaImage, TraceWork) {
        let (values, mut work) = self.trace(width, height, rows);
        let (img, clipped) = from_rgb_tone(width, rows.len(), &values, self.scene.tone);
        work.clipped_pixels = clipped;
        (img, work)
    }

    /// The ray tree of pixel `(x, y)` of a `width × height` frame (its centre ray; the pixel's
    /// random numbers), with the work it took.
    pub fn tree(&self, width: u32, height: u32, x: u32, y: u32) -> (RayNode, TraceWork) {
        let eye = Eye::new(&self.scene.camera, width, height);
        self.tree_of(&eye.through_centre(x, y), self.cx(width, x, y))
    }

    /// The ray tree of any primary ray (unit direction), e.g. one of a diagram.
    pub fn tree_of_ray(&self, ray: &Ray64) -> (RayNode, TraceWork) {
        self.tree_of(ray, self.cx(1, 0, 0))
    }

    fn tree_of(&self, ray: &Ray64, mut cx: Cx) -> (RayNode, TraceWork) {
        let mut root = RayNode::new(
            RayKind::Primary,
            0,
            ray.origin.to_array(),
            ray.direction.to_array(),
            [1.0; 3],
        );
        self.radiance(
            ray,
            RayKind::Primary,
            0,
            DVec3::ONE,
            &mut cx,
            Some(&mut root),
        );
        let fog = self.fog.map_or([0.0; 3], |(c, _)| c.to_array());
        root.finish(&mut 0, 1.0, fog);
        let mut work = TraceWork::default();
        add(&mut work, &cx);
        (root, work)
    }
}

/// The rows `rows` of a `width × height` frame with one value `pixel(x, y, work)` per `block ×
/// block` pixels (of its middle pixel), filled into the block; a block's work counts in the band
/// holding its first row, so the work of the bands adds up to the frame's.
pub fn blocks(
    width: u32,
    height: u32,
    rows: Rows,
    block: u32,
    mut pixel: impl FnMut(u32, u32, &mut TraceWork) -> DVec3,
) -> (Vec<Vec3>, TraceWork) {
    let b = block.clamp(1, MAX_BLOCK);
    let mut values = vec![Vec3::ZERO; (width * rows.len()) as usize];
    let mut work = TraceWork::default();
    let mut scratch = TraceWork::default();
    let mut by = rows.begin - rows.begin % b;
    while by < rows.end {
        for bx in (0..width).step_by(b as usize) {
            let (sx, sy) = ((bx + b / 2).min(width - 1), (by + b / 2).min(height - 1));
            let w = if by >= rows.begin {
                &mut work
            } else {
                &mut scratch
            };
            let v = pixel(sx, sy, w).as_vec3();
            for y in by.max(rows.begin)..(by + b).min(rows.end) {
                let row = ((y - rows.begin) * width) as usize;
                values[row + bx as usize..row + (bx + b).min(width) as usize].fill(v);
            }
        }
        by += b;
    }
    (values, work)
}

fn add(work: &mut TraceWork, cx: &Cx) {
    let w = &cx.work;
    work.primary += w.primary;
    work.shadow += w.shadow + cx.shade.shadow_feelers;
    work.reflection += w.reflection;
    work.refraction += w.refraction;
    work.cut_off += w.cut_off;
    work.depth_limited += w.depth_limited;
    work.total_internal_reflections += w.total_internal_reflections;
    work.light_samples += cx.shade.light_samples;
    work.feelers_saved += cx.shade.feelers_saved;
    work.tests += w.tests;
}
