//! Surface detail at one fragment: the texture, solid texture and layers give the albedo, the
//! bump map the normal, the environment map a reflection — each built once from the scene
//! description (see [`crate::scene::detail`]) and kept while the camera or the light moves.
//!
//! The fragment's colour is the illumination model of [`Lighting`] with the albedo multiplying
//! `k_a` and `k_d` (texture modulating the diffuse colour; the highlight keeps the light's
//! colour), evaluated with the bump-mapped normal, plus `k_r` times the environment seen along
//! `R = 2(N'·V)N' − V`.

use crate::scene::detail::{BumpRepairs, ShadowMethod};
use crate::shading::{Coefficients, Lighting};
use crate::texture::bump::{
    back_side_factor, bump_normal, face_viewer, height_field_shadow, relief_uv,
};
use crate::texture::environment::{reflect_f32, CubeMap, DirectionMap};
use crate::texture::filter::{FilterStats, MAX_LEVELS};
use crate::texture::horizon::{HorizonMap, MARCH_STEPS, SOFTNESS};
use crate::texture::multitexture::{with_annotation, with_dirt, with_light_map};
use crate::texture::{BumpMap, Footprint, Prepared, SolidTexture, TextureSurface};
use glam::{DVec2, Vec2, Vec3};
use serde::Serialize;

/// A texture ready to sample: the image prepared for its filter and `M_T⁻¹`, which takes a
/// fragment's surface parameters `(u, v)` to texture space `(s, t)`.
#[derive(Debug, Clone)]
pub struct TextureLayer {
    pub prepared: Prepared<Vec3>,
    pub st_of_uv: TextureSurface,
}

/// A solid texture: the pattern at `scale · P`, times `tint`.
#[derive(Debug, Clone)]
pub struct SolidLayer {
    pub texture: SolidTexture,
    pub scale: f64,
    pub tint: Vec3,
}

/// Steps of the relief march down through the height field.
pub const RELIEF_STEPS: u32 = 32;

/// A bump map over texture space, with `M_T⁻¹` and the repairs switched on.
#[derive(Debug, Clone)]
pub struct BumpLayer {
    pub map: BumpMap,
    pub st_of_uv: TextureSurface,
    pub repairs: BumpRepairs,
    /// The horizon map of `map` when the bump shadows read one.
    pub horizon: Option<HorizonMap>,
}

/// An environment map in one of its parametrizations.
#[derive(Debug, Clone)]
pub enum EnvironmentMap {
    Cube(CubeMap),
    Direction(DirectionMap),
}

/// An environment map and how blurred it is read.
#[derive(Debug, Clone)]
pub struct EnvironmentLayer {
    pub map: EnvironmentMap,
    pub blur: f64,
    pub area: bool,
}

impl EnvironmentLayer {
    /// The radiance towards `r` at prefilter level `level` (the cube map's; the others are
    /// read sharp).
    pub fn lookup(&self, r: Vec3, level: f64) -> Vec3 {
        match &self.map {
            EnvironmentMap::Cube(c) if level > 0.0 => c.lookup_blurred(r.as_dvec3(), level),
            EnvironmentMap::Cube(c) => c.lookup(r.as_dvec3()),
            EnvironmentMap::Direction(d) => d.lookup(r.as_dvec3()),
        }
    }

    /// The level at which a pixel whose reflection directions spread by `spread` radians
    /// (between neighbouring pixels) reads the cube map: the level whose texels subtend about
    /// that angle (a face's texel subtends about `(π/2)/size` at its centre), at least `blur`.
    pub fn level_for(&self, spread: f32) -> f64 {
        let EnvironmentMap::Cube(c) = &self.map else {
            return 0.0;
        };
        if !self.area || spread.is_nan() || spread <= 0.0 {
            return self.blur;
        }
        let texel = std::f64::consts::FRAC_PI_2 / c.size() as f64;
        (spread as f64 / texel).log2().max(self.blur)
    }
}

/// What a multitexturing layer does to the albedo.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LayerKind {
    /// Darkened by `amount · dirt`.
    Dirt(f32),
    /// Times the stored irradiance times the strength.
    LightMap(f32),
    /// Ink of this colour over it, coverage `1 − grey level`.
    Annotation(Vec3),
}

/// One layer, sampled bilinearly at its own `(s, t) = M_T⁻¹(u, v)`.
#[derive(Debug, Clone)]
pub struct Layer {
    pub prepared: Prepared<Vec3>,
    pub st_of_uv: TextureSurface,
    pub kind: LayerKind,
}

/// The surface detail of one draw, borrowed from where it is kept.
#[derive(Debug, Clone, Default)]
pub struct Detail<'a> {
    pub texture: Option<&'a TextureLayer>,
    pub solid: Option<&'a SolidLayer>,
    pub bump: Option<&'a BumpLayer>,
    pub environment: Option<&'a EnvironmentLayer>,
    pub layers: Vec<&'a Layer>,
    /// One albedo per triangle instead of a texture: the facets of "Adding Surface Detail".
    pub facets: Option<&'a [Vec3]>,
    /// The weight of the environment's reflection (the material's `k_r`).
    pub kr: Vec3,
}

/// The work of textured drawing, by kind; every count adds up over the bands of a frame.
#[derive(Debug, Clone, Default, PartialEq, Serialize, ts_rs::TS)]
pub struct DetailWork {
    pub texture_samples: u64,
    pub texel_reads: u64,
    pub table_reads: u64,
    /// Bilinear reads per mip level (a level never read was never needed).
    pub mip_level_reads: [u64; MAX_LEVELS],
    pub anisotropic_probes: u64,
    /// Second mip levels left out (magnification, coarsest level, exact match).
    pub second_levels_skipped: u64,
    pub solid_evaluations: u64,
    pub layer_lookups: u64,
    pub bump_lookups: u64,
    /// Tangent frames `(P_u, P_v)` from the surface's closed form, and from the mesh's
    /// surface parameters (per triangle).
    pub tangents_analytic: u64,
    pub tangents_from_uv: u64,
    /// Fragments whose bump normal was computed without a tangent frame (none could be had):
    /// the interpolated normal is used.
    pub tangents_missing: u64,
    pub parallax_lookups: u64,
    /// Fragments whose lookup came from the relief march ([`RELIEF_STEPS`] height reads each).
    pub relief_marches: u64,
    pub shadow_marches: u64,
    /// Bump shadows read from the horizon map (8 texel reads each) instead of marched.
    pub horizon_lookups: u64,
    pub environment_lookups: u64,
    /// Background pixels that show the environment along their view ray.
    pub background_lookups: u64,
}

impl DetailWork {
    /// Takes in the counts of the texture filter's stats.
    pub fn add_filter(&mut self, f: &FilterStats) {
        self.texture_samples += f.samples;
        self.texel_reads += f.texel_reads;
        self.table_reads += f.table_reads;
        for (a, b) in self.mip_level_reads.iter_mut().zip(&f.level_reads) {
            *a += b;
        }
        self.anisotropic_probes += f.anisotropic_probes;
        self.second_levels_skipped += f.skips.count("second mip level");
    }
}

impl std::ops::AddAssign<&DetailWork> for DetailWork {
    fn add_assign(&mut self, o: &DetailWork) {
        self.texture_samples += o.texture_samples;
        self.texel_reads += o.texel_reads;
        self.table_reads += o.table_reads;
        for (a, b) in self.mip_level_reads.iter_mut().zip(&o.mip_level_reads) {
            *a += b;
        }
        self.anisotropic_probes += o.anisotropic_probes;
        self.second_levels_skipped += o.second_levels_skipped;
        self.solid_evaluations += o.solid_evaluations;
        self.layer_lookups += o.layer_lookups;
        self.bump_lookups += o.bump_lookups;
        self.tangents_analytic += o.tangents_analytic;
        self.tangents_from_uv += o.tangents_from_uv;
        self.tangents_missing += o.tangents_missing;
        self.parallax_lookups += o.parallax_lookups;
        self.relief_marches += o.relief_marches;
        self.shadow_marches += o.shadow_marches;
        self.horizon_lookups += o.horizon_lookups;
        self.environment_lookups += o.environment_lookups;
        self.background_lookups += o.background_lookups;
    }
}

/// What the renderer knows at one fragment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fragment {
    /// The surface point (world space) and the interpolated vertex normal.
    pub p: Vec3,
    pub n: Vec3,
    /// Surface parameters and their screen derivatives (per pixel).
    pub uv: Vec2,
    pub duv_dx: Vec2,
    pub duv_dy: Vec2,
    pub n_face: Vec3,
    /// `(P_u, P_v)` when a frame could be had (only asked for when there is a bump map).
    pub tangents: Option<(Vec3, Vec3)>,
    pub triangle: usize,
    /// Point and normal at the next pixel to the right and below (only for a reflection whose
    /// blur follows the pixel's area).
    pub neighbours: Option<[(Vec3, Vec3); 2]>,
}

/// The slide's quantities at a fragment, for the bump widgets' probe.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct FragmentNormals {
    /// The geometric (interpolated) unit normal `n`.
    pub n: [f32; 3],
    /// The tangents `P_u`, `P_v` oriented so that `P_u × P_v` faces out (with `b_u` flipped to
    /// match where `P_u` was).
    pub p_u: [f32; 3],
    pub p_v: [f32; 3],
    pub b_u: f32,
    pub b_v: f32,
    /// The bump-mapped unit normal `N'/|N'|` (after any repair).
    pub n_prime: [f32; 3],
    /// The texture-space point the bump map was read at (after parallax).
    pub st: [f64; 2],
    /// The light's direction in the height field's coordinates `(Δs, Δt, Δheight)` where the
    /// bump-shadow repair is on.
    pub light_st: Option<[f32; 3]>,
}

/// `(s, t) = M_T⁻¹(u, v)`.
fn st_of(m: &TextureSurface, uv: Vec2) -> DVec2 {
    let (s, t) = m.apply(uv.x as f64, uv.y as f64);
    DVec2::new(s, t)
}

/// The linear part of `M_T⁻¹` applied to a change of `(u, v)`.
fn dst_of(m: &TextureSurface, d: Vec2) -> DVec2 {
    let (du, dv) = (d.x as f64, d.y as f64);
    DVec2::new(m.a_u * du + m.b_u * dv, m.a_v * du + m.b_v * dv)
}

/// A direction in surface coordinates: `(d·P_u/|P_u|², d·P_v/|P_v|², d·n)`, the change of
/// `(u, v)` and of height along `d` (for the parallax and bump-shadow repairs).
fn surface_coords(d: Vec3, p_u: Vec3, p_v: Vec3, n: Vec3) -> Vec3 {
    let k = |t: Vec3| {
        let l2 = t.length_squared();
        if l2 > 0.0 {
            d.dot(t) / l2
        } else {
            0.0
        }
    };
    Vec3::new(k(p_u), k(p_v), d.dot(n))
}

impl Detail<'_> {
    /// Whether the fragment needs a tangent frame (a bump map).
    pub fn needs_tangents(&self) -> bool {
        self.bump.is_some()
    }

    /// Whether the fragment needs its neighbours' points and normals.
    pub fn needs_neighbours(&self) -> bool {
        self.environment
            .is_some_and(|e| e.area && self.kr.max_element() > 0.0)
    }

    /// The bump-mapped normal and the `(u, v)` the other lookups use (moved by parallax), with
    /// the slide's quantities; `shadowing` is the product of the bump-shadow and back-side
    /// factors for the light towards `l`.
    fn bumped(
        &self,
        f: &Fragment,
        n: Vec3,
        v: Vec3,
        l: Option<Vec3>,
        work: &mut DetailWork,
    ) -> (Vec3, Vec2, f32, Option<FragmentNormals>) {
        let Some(b) = self.bump else {
            return (n, f.uv, 1.0, None);
        };
        work.bump_lookups += 1;
        let Some((p_u, p_v)) = f.tangents else {
            work.tangents_missing += 1;
            return (n, f.uv, 1.0, None);
        };
        // The slide's N = P_u × P_v must face out; where the parametrization runs the other way
        // (the UV sphere's P_u × P_v points inwards) u is taken backwards: P_u → −P_u, b_u → −b_u.
        let flip = p_u.cross(p_v).dot(n) < 0.0;
        let p_u = if flip { -p_u } else { p_u };
        let mut uv = f.uv;
        let r = b.repairs;
        if r.parallax && r.relief {
            // Steep parallax (texture::bump::relief_uv) in surface parameters: the view ray
            // marched through the height field, so a ridge in front hides what lies behind it.
            work.relief_marches += 1;
            let w = surface_coords(v, p_u, p_v, n);
            let dir = Vec3::new(if flip { -w.x } else { w.x }, w.y, w.z);
            let height = |q: Vec2| b.map.height(st_of(&b.st_of_uv, q).as_vec2());
            uv = relief_uv(height, uv, dir, b.map.highest(), RELIEF_STEPS);
        } else if r.parallax {
            // Parallax mapping (texture::bump::parallax_uv) in surface parameters: the lookup
            // moves to where the ray towards the viewer meets the height field's level.
            work.parallax_lookups += 1;
            let h = b.map.height(st_of(&b.st_of_uv, uv).as_vec2());
            let w = surface_coords(v, p_u, p_v, n);
            let du = Vec2::new(w.x, w.y) * h / w.z.max(0.1);
            uv += if flip { Vec2::new(-du.x, du.y) } else { du };
        }
        let st = st_of(&b.st_of_uv, uv);
        let (b_s, b_t) = b.map.gradient(st.as_vec2());
        // Chain rule through (s, t) = M_T⁻¹(u, v).
        let m = &b.st_of_uv;
        let mut b_u = (b_s as f64 * m.a_u + b_t as f64 * m.a_v) as f32;
        let b_v = (b_s as f64 * m.b_u + b_t as f64 * m.b_v) as f32;
        if flip {
            b_u = -b_u;
        }
        let mut np = bump_normal(p_u, p_v, n, b_u, b_v);
        if r.face_viewer {
            np = face_viewer(np, v, 0.05);
        }
        let mut shadowing = 1.0;
        let mut light_st = None;
        if let Some(l) = l {
            if r.bump_shadows {
                // The light in the height field's coordinates: the change of (s, t) and of
                // height along L.
                let w = surface_coords(l, p_u, p_v, n);
                let d = dst_of(m, Vec2::new(if flip { -w.x } else { w.x }, w.y));
                let light = Vec3::new(d.x as f32, d.y as f32, w.z);
                light_st = Some(light.to_array());
                shadowing *= match (&b.horizon, r.shadow_method) {
                    (Some(h), ShadowMethod::HorizonMap) => {
                        work.horizon_lookups += 1;
                        h.shadow(st.as_vec2(), light, SOFTNESS)
                    }
                    _ => {
                        work.shadow_marches += 1;
                        height_field_shadow(&b.map, st.as_vec2(), light, MARCH_STEPS)
                    }
                };
            }
            if r.back_side {
                shadowing *= back_side_factor(n, l, 0.15);
            }
        }
        let normals = FragmentNormals {
            n: n.to_array(),
            p_u: p_u.to_array(),
            p_v: p_v.to_array(),
            b_u,
            b_v,
            n_prime: np.to_array(),
            st: st.to_array(),
            light_st,
        };
        (np, uv, shadowing, Some(normals))
    }

    /// The albedo at `uv` (white without a texture, solid texture, facets or layers).
    fn albedo(
        &self,
        f: &Fragment,
        uv: Vec2,
        work: &mut DetailWork,
        filter: &mut FilterStats,
    ) -> Vec3 {
        let mut albedo = Vec3::ONE;
        if let Some(facets) = self.facets {
            albedo = facets.get(f.triangle).copied().unwrap_or(Vec3::ONE);
        }
        if let Some(t) = self.texture {
            let tex = t.prepared.texture();
            let fp = Footprint::from_st(
                st_of(&t.st_of_uv, uv),
                dst_of(&t.st_of_uv, f.duv_dx),
                dst_of(&t.st_of_uv, f.duv_dy),
                tex.width(),
                tex.height(),
            );
            albedo *= t.prepared.sample(&fp, filter);
        }
        if let Some(s) = self.solid {
            work.solid_evaluations += 1;
            albedo *= s.tint * s.texture.eval(f.p.as_dvec3() * s.scale);
        }
        for layer in &self.layers {
            work.layer_lookups += 1;
            let tex = layer.prepared.texture();
            let fp = Footprint::from_st(
                st_of(&layer.st_of_uv, uv),
                DVec2::ZERO,
                DVec2::ZERO,
                tex.width(),
                tex.height(),
            );
            let c = layer.prepared.sample(&fp, &mut FilterStats::default());
            let grey = crate::texture::texels::luminance(c);
            albedo = match layer.kind {
                LayerKind::Dirt(amount) => with_dirt(albedo, grey, amount),
                LayerKind::LightMap(strength) => with_light_map(albedo, c * strength),
                LayerKind::Annotation(ink) => with_annotation(albedo, ink, 1.0 - grey),
            };
        }
        albedo
    }

    /// The colour of one fragment (see the module comment) and, for the probe, the slide's
    /// bump quantities.
    #[allow(clippy::too_many_arguments)]
    pub fn shade(
        &self,
        f: &Fragment,
        m: &Coefficients<Vec3>,
        lighting: &Lighting<Vec3>,
        eye: Vec3,
        work: &mut DetailWork,
        filter: &mut FilterStats,
    ) -> (Vec3, Option<FragmentNormals>) {
        let n = f.n.try_normalize().unwrap_or(f.n_face);
        let v = (eye - f.p).normalize_or_zero();
        let needs_light = self
            .bump
            .is_some_and(|b| b.repairs.bump_shadows || b.repairs.back_side);
        let l = if needs_light {
            lighting
                .lights
                .first()
                .and_then(|light| light.incident(f.p, 0, None))
                .map(|i| i.l)
        } else {
            None
        };
        let (normal, uv, shadowing, normals) = self.bumped(f, n, v, l, work);
        let albedo = self.albedo(f, uv, work, filter);
        let mut mat = *m;
        mat.ka *= albedo;
        mat.kd *= albedo;
        let mut c = if shadowing < 1.0 {
            // The repairs take the light away, not the ambient term (one light: the first).
            let t = lighting.terms(&mat, f.p, normal, eye);
            t.ambient + (t.diffuse + t.specular) * shadowing
        } else {
            lighting.shade(&mat, f.p, normal, eye)
        };
        if let Some(e) = self.environment {
            if self.kr.max_element() > 0.0 {
                work.environment_lookups += 1;
                let r = reflect_f32(normal, v);
                let level = match f.neighbours {
                    Some(nb) if e.area => {
                        // The pixel's area reflected onto the map: the spread of R to the
                        // neighbouring pixels.
                        let spread = nb
                            .iter()
                            .map(|&(p, n)| {
                                let rn = reflect_f32(
                                    n.normalize_or_zero(),
                                    (eye - p).normalize_or_zero(),
                                );
                                rn.cross(r).length().atan2(rn.dot(r))
                            })
                            .fold(0.0f32, f32::max);
                        e.level_for(spread)
                    }
                    _ => e.blur,
                };
                c += self.kr * e.lookup(r, level);
            }
        }
        (c, normals)
    }
}
