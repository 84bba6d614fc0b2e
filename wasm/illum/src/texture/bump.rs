//! Bump mapping exactly as the "Bump Mapping Calculation" slides derive it.
//!
//! The surface `P(u, v)` has tangents `P_u`, `P_v`, normal `N = P_u × P_v` and unit normal
//! `n = N/|N|`. The bump map `b(u, v)` moves it along n: `P' = P + b·n`, so
//! `P'_u = P_u + b_u·n + b·n_u ≈ P_u + b_u·n` (the `b·n_u` term is dropped: bumps are small
//! against the surface's curvature), likewise `P'_v`, and
//! `N' = P'_u × P'_v = N + b_v (P_u × n) + b_u (n × P_v) + b_u b_v (n × n)` with `n × n = 0`:
//!
//! `N' = N + b_v (P_u × n) + b_u (n × P_v)`.
//!
//! "Bump Mapping Representation": `b` is a raster image, and `b_u`, `b_v` are finite
//! differences of it. The geometry is not changed, which is the source of the problems of the
//! following slides; each has a small repair here: [`parallax_uv`] (flat-looking bumps at
//! grazing angles), [`face_viewer`] (a perturbed normal turned away from the viewer at the
//! silhouette — the silhouette itself needs displacement mapping), [`height_field_shadow`]
//! (missing shadows of bumps) and [`back_side_factor`] (light on the back side).

use super::sampling::bilinear;
use super::texels::{Texture, Wrap};
use super::trace::{NoTrace, Recorder};
use crate::error::{check_range, Error};
use glam::{DVec2, Vec2, Vec3};
use serde::Serialize;

/// A bump map: the raster `b` (texel values times `scale` are heights in surface units), over
/// `(u, v) ∈ [0, 1]²` — texel `(i, j)` is centred at `((i + ½)/W, (j + ½)/H)`.
#[derive(Debug, Clone, PartialEq)]
pub struct BumpMap {
    texture: Texture<f32>,
    scale: f32,
    wrap: Wrap,
    /// The greatest height `b` takes (the top of the relief march).
    highest: f32,
}

/// The finite differences of one lookup, with their terms (for the calculation widget).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct Differences {
    /// `b` at `u ± Δu` (or `u` itself where a one-sided difference is taken at a clamped edge).
    pub b_u_plus: f32,
    pub b_u_minus: f32,
    pub b_v_plus: f32,
    pub b_v_minus: f32,
    /// The parameter distance between the two samples of each difference.
    pub span_u: f32,
    pub span_v: f32,
    pub b_u: f32,
    pub b_v: f32,
}

impl BumpMap {
    /// A bump map from a raster image; `scale` must be finite (0 flattens it).
    pub fn new(texture: Texture<f32>, scale: f32, wrap: Wrap) -> Result<BumpMap, Error> {
        check_range("scale", scale as f64, -1e6, 1e6)?;
        let highest = texture
            .texels()
            .iter()
            .map(|&t| t * scale)
            .filter(|h| h.is_finite())
            .fold(0.0f32, f32::max);
        Ok(BumpMap {
            texture,
            scale,
            wrap,
            highest,
        })
    }

    pub fn texture(&self) -> &Texture<f32> {
        &self.texture
    }

    pub fn wrap(&self) -> Wrap {
        self.wrap
    }

    /// The greatest height of the map (at least 0).
    pub fn highest(&self) -> f32 {
        self.highest
    }

    /// Heights per texel value.
    pub fn scale(&self) -> f32 {
        self.scale
    }

    /// The height `b(u, v)`, bilinear between texel centres.
    pub fn height(&self, uv: Vec2) -> f32 {
        let (w, h) = (self.texture.width() as f64, self.texture.height() as f64);
        let p = DVec2::new(uv.x as f64 * w, uv.y as f64 * h);
        bilinear(&self.texture, self.wrap, p) * self.scale
    }

    /// `b_u = ∂b/∂u` and `b_v = ∂b/∂v` by central differences one texel apart
    /// (`Δu = 1/W`): `b_u ≈ (b(u + Δu) − b(u − Δu)) / 2Δu`. With `clamp`, a sample that would
    /// leave the map is replaced by the point itself (a one-sided difference over `Δu`), so
    /// the slope at an edge is not halved by the clamped continuation.
    pub fn gradient(&self, uv: Vec2) -> (f32, f32) {
        let d = self.differences(uv);
        (d.b_u, d.b_v)
    }

    /// [`BumpMap::gradient`] with its terms.
    pub fn differences(&self, uv: Vec2) -> Differences {
        self.differences_by(uv, Scheme::Central)
    }

    /// The finite differences of `scheme` one texel apart. [`Scheme::Forward`] is the slide's
    /// `b_u ≈ (b(u + Δu, v) − b(u, v)) / Δu` (then `b_u_minus` is `b(u)` itself); at a
    /// clamped edge the sample that would leave the map is replaced by the point itself, so a
    /// forward difference turns backward there and a central one one-sided.
    pub fn differences_by(&self, uv: Vec2, scheme: Scheme) -> Differences {
        if scheme == Scheme::Forward {
            return self.forward_differences(uv);
        }
        let du = 1.0 / self.texture.width() as f32;
        let dv = 1.0 / self.texture.height() as f32;
        let clamp = self.wrap == Wrap::Clamp;
        let inside = |x: f32| !clamp || (0.0..=1.0).contains(&x);
        let axis = |plus: Vec2, minus: Vec2, step: f32| {
            let (p, m) = (
                if inside(plus.x) && inside(plus.y) {
                    (self.height(plus), step)
                } else {
                    (self.height(uv), 0.0)
                },
                if inside(minus.x) && inside(minus.y) {
                    (self.height(minus), step)
                } else {
                    (self.height(uv), 0.0)
                },
            );
            let span = p.1 + m.1;
            let slope = if span > 0.0 { (p.0 - m.0) / span } else { 0.0 };
            (p.0, m.0, span, slope)
        };
        let (bup, bum, su, b_u) = axis(uv + Vec2::X * du, uv - Vec2::X * du, du);
        let (bvp, bvm, sv, b_v) = axis(uv + Vec2::Y * dv, uv - Vec2::Y * dv, dv);
        Differences {
            b_u_plus: bup,
            b_u_minus: bum,
            b_v_plus: bvp,
            b_v_minus: bvm,
            span_u: su,
            span_v: sv,
            b_u,
            b_v,
        }
    }
}

impl BumpMap {
    fn forward_differences(&self, uv: Vec2) -> Differences {
        let clamp = self.wrap == Wrap::Clamp;
        let b0 = self.height(uv);
        let axis = |dir: Vec2, step: f32| {
            let plus = uv + dir * step;
            let leaves = clamp && !(0.0..=1.0).contains(&plus.dot(dir));
            if !leaves {
                return (self.height(plus), b0, step, (self.height(plus) - b0) / step);
            }
            let minus = uv - dir * step;
            let bm = self.height(minus);
            (b0, bm, step, (b0 - bm) / step)
        };
        let (bup, bum, su, b_u) = axis(Vec2::X, 1.0 / self.texture.width() as f32);
        let (bvp, bvm, sv, b_v) = axis(Vec2::Y, 1.0 / self.texture.height() as f32);
        Differences {
            b_u_plus: bup,
            b_u_minus: bum,
            b_v_plus: bvp,
            b_v_minus: bvm,
            span_u: su,
            span_v: sv,
            b_u,
            b_v,
        }
    }
}

/// How `b_u`, `b_v` are taken from the raster: the slide's forward difference, or the
/// central one the renderer uses (second order: its error falls with the square of the step).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, serde::Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Scheme {
    Forward,
    #[default]
    Central,
}

/// `N' = N + b_v (P_u × n) + b_u (n × P_v)` with `N = P_u × P_v`, unnormalized (the slide's
/// vector). `n` is used as given (the slide's unit normal).
pub fn perturbed_normal_unnormalized(p_u: Vec3, p_v: Vec3, n: Vec3, b_u: f32, b_v: f32) -> Vec3 {
    p_u.cross(p_v) + b_v * p_u.cross(n) + b_u * n.cross(p_v)
}

/// The unit bump-mapped normal `N'/|N'|`. Degenerate input has a defined answer: a zero
/// gradient gives `n` (normalized) itself; where `N'` is zero or not finite (a degenerate
/// tangent frame, a gradient overflowing f32) the result is `n` normalized, or zero if `n` is
/// zero too.
pub fn bump_normal(p_u: Vec3, p_v: Vec3, n: Vec3, b_u: f32, b_v: f32) -> Vec3 {
    let fallback = n.normalize_or_zero();
    if b_u == 0.0 && b_v == 0.0 {
        return fallback;
    }
    // N'/m has N's direction and cannot overflow: a gradient up to f32::MAX stays finite.
    let m = 1f32.max(b_u.abs()).max(b_v.abs());
    let np = p_u.cross(p_v) / m + (b_v / m) * p_u.cross(n) + (b_u / m) * n.cross(p_v);
    if !np.is_finite() {
        return fallback;
    }
    np.try_normalize().unwrap_or(fallback)
}

/// One step of the bump calculation at a point, with the slide's quantities.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum BumpStep {
    /// The surface frame: `P_u`, `P_v`, `N = P_u × P_v`, `n = N/|N|`.
    Surface {
        p_u: [f32; 3],
        p_v: [f32; 3],
        big_n: [f32; 3],
        n: [f32; 3],
    },
    /// The bump map's finite differences.
    Differences(Differences),
    /// The two perturbation terms `b_v (P_u × n)` and `b_u (n × P_v)`.
    Terms {
        b_v_pu_x_n: [f32; 3],
        b_u_n_x_pv: [f32; 3],
    },
    /// `N'` and its unit vector.
    Result {
        n_prime: [f32; 3],
        n_prime_unit: [f32; 3],
    },
}

/// The steps of one traced bump calculation.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct BumpTrace {
    pub steps: Vec<BumpStep>,
}

/// The bump-mapped normal at `uv` of a surface with tangents `P_u`, `P_v` (n from them), its
/// gradient from `bump`'s finite differences.
pub fn bump_normal_at(bump: &BumpMap, p_u: Vec3, p_v: Vec3, uv: Vec2) -> Vec3 {
    bump_normal_rec(bump, p_u, p_v, uv, &mut NoTrace)
}

/// [`bump_normal_at`] with its step trace (the "Bump Mapping Calculation" widget).
pub fn trace_bump(bump: &BumpMap, p_u: Vec3, p_v: Vec3, uv: Vec2) -> BumpTrace {
    let mut steps = Vec::new();
    bump_normal_rec(bump, p_u, p_v, uv, &mut steps);
    BumpTrace { steps }
}

fn bump_normal_rec(
    bump: &BumpMap,
    p_u: Vec3,
    p_v: Vec3,
    uv: Vec2,
    rec: &mut impl Recorder<BumpStep>,
) -> Vec3 {
    let big_n = p_u.cross(p_v);
    let n = big_n.normalize_or_zero();
    rec.record(|| BumpStep::Surface {
        p_u: p_u.to_array(),
        p_v: p_v.to_array(),
        big_n: big_n.to_array(),
        n: n.to_array(),
    });
    let d = bump.differences(uv);
    rec.record(|| BumpStep::Differences(d));
    rec.record(|| BumpStep::Terms {
        b_v_pu_x_n: (d.b_v * p_u.cross(n)).to_array(),
        b_u_n_x_pv: (d.b_u * n.cross(p_v)).to_array(),
    });
    let unit = bump_normal(p_u, p_v, n, d.b_u, d.b_v);
    rec.record(|| BumpStep::Result {
        n_prime: perturbed_normal_unnormalized(p_u, p_v, n, d.b_u, d.b_v).to_array(),
        n_prime_unit: unit.to_array(),
    });
    unit
}

/// Repair for a bump normal turned away from the viewer (near the silhouette, where `N·V ≈ 0`
/// and a bump can tilt `N'` past it): when `N'·V < ε` the normal is bent towards `V` just far
/// enough that `N'·V = ε` (before renormalizing), otherwise it is returned unchanged. `V`
/// points towards the viewer; zero vectors give `n_prime` back.
pub fn face_viewer(n_prime: Vec3, v: Vec3, epsilon: f32) -> Vec3 {
    let (np, v) = (n_prime.normalize_or_zero(), v.normalize_or_zero());
    if np == Vec3::ZERO || v == Vec3::ZERO {
        return n_prime;
    }
    let d = np.dot(v);
    if d >= epsilon {
        return n_prime;
    }
    (np + (epsilon - d) * v).normalize_or_zero()
}

/// Repair for light on the back side: the bump normal can face a light that the real surface
/// (geometric normal `n`) faces away from. The factor multiplies the bump-shaded light: 0 when
/// `n·L ≤ 0`, rising smoothly (smoothstep) to 1 at `n·L = width`, so the terminator stays where
/// the geometry puts it. `width ≤ 0` is a hard step.
pub fn back_side_factor(n: Vec3, l: Vec3, width: f32) -> f32 {
    let c = n.normalize_or_zero().dot(l.normalize_or_zero());
    if c.is_nan() || c <= 0.0 {
        return 0.0;
    }
    if width.is_nan() || width <= 0.0 || c >= width {
        return 1.0;
    }
    let x = c / width;
    x * x * (3.0 - 2.0 * x)
}

/// Repair for flat-looking bumps at grazing angles (parallax mapping): the texture coordinate
/// where the ray towards the viewer meets the height field's local level `h = b(uv)` instead
/// of the base surface, `uv' = uv + h·(V_u, V_v)/V_n`. `view` is the direction towards the
/// viewer in the surface's coordinates: `(V·P_u/|P_u|², V·P_v/|P_v|², V·n)` (parameter units
/// per unit of height). Exact for a locally constant height; `V_n` is clamped to at least 0.1
/// so grazing rays do not throw the lookup across the texture. A non-finite `view` or `uv`
/// gives `uv` back.
pub fn parallax_uv(bump: &BumpMap, uv: Vec2, view: Vec3) -> Vec2 {
    if !view.is_finite() || !uv.is_finite() {
        return uv;
    }
    let h = bump.height(uv);
    let vn = view.z.max(0.1);
    uv + h * Vec2::new(view.x, view.y) / vn
}

/// Steep parallax (relief) mapping, the repair for grazing angles where bumps hide each other:
/// the ray from the base point `uv` towards the viewer (`view` as in [`parallax_uv`]) is marched
/// down through the height field `height` from the top of the relief (`highest`, where the ray
/// is at `t = highest/V_n`) in `steps` equal steps of `t`; the first sample below the heights
/// is the first surface the eye meets, refined by the secant between it and the sample before.
/// Returns the texture coordinate seen there, `uv + t·(V_u, V_v)`. Unlike [`parallax_uv`],
/// which reads the height at `uv` alone, a ridge in front of the point hides it. `V_n` is
/// clamped to at least 0.05; a non-finite input, `V_n ≤ 0` or `steps = 0` gives `uv` back, as
/// does a ray that stays above the heights all the way down (a negative height at `uv`).
pub fn relief_uv(
    height: impl Fn(Vec2) -> f32,
    uv: Vec2,
    view: Vec3,
    highest: f32,
    steps: u32,
) -> Vec2 {
    let no_relief = highest.is_nan() || highest <= 0.0;
    if !view.is_finite() || !uv.is_finite() || view.z <= 0.0 || steps == 0 || no_relief {
        return uv;
    }
    let vz = view.z.max(0.05);
    let dir = Vec2::new(view.x, view.y);
    let t_max = highest / vz;
    // d(t) = ray height − field height: positive above the surface.
    let d = |t: f32| t * vz - height(uv + dir * t);
    let mut prev = (t_max, d(t_max));
    if prev.1 <= 0.0 {
        return uv + dir * t_max;
    }
    for k in 1..=steps {
        let t = t_max * (1.0 - k as f32 / steps as f32);
        let dk = d(t);
        if dk <= 0.0 {
            let a = prev.1 / (prev.1 - dk);
            return uv + dir * (prev.0 + (t - prev.0) * a);
        }
        prev = (t, dk);
    }
    uv
}

/// Repair for missing bump shadows: whether the point `uv` of the height field is lit by a
/// light in direction `light` (surface coordinates as in [`parallax_uv`]), by marching the ray
/// towards the light over the height field: `steps` samples spaced one texel apart; lit (1) if
/// the ray stays above the heights, shadowed (0) otherwise. A light at or below the horizon
/// (`light.z ≤ 0`) shadows everything.
pub fn height_field_shadow(bump: &BumpMap, uv: Vec2, light: Vec3, steps: u32) -> f32 {
    if light.z <= 0.0 || !light.is_finite() {
        return 0.0;
    }
    let dir_uv = Vec2::new(light.x, light.y);
    let len = dir_uv.length();
    if len == 0.0 {
        return 1.0; // the light is straight above: nothing is higher along the way.
    }
    let texel = 1.0 / bump.texture.width().max(bump.texture.height()) as f32;
    let step = dir_uv / len * texel;
    let rise = light.z / len * texel;
    let h0 = bump.height(uv);
    for k in 1..=steps {
        let p = uv + step * k as f32;
        let on_map = (0.0..=1.0).contains(&p.x) && (0.0..=1.0).contains(&p.y);
        if bump.wrap == Wrap::Clamp && !on_map {
            break;
        }
        if bump.height(p) > h0 + rise * k as f32 {
            return 0.0;
        }
    }
    1.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slide_formula_on_a_plane() {
        // P = (u, v, 0): P_u = x, P_v = y, n = z. P_u × n = −y, n × P_v = −x, so
        // N' = (−b_u, −b_v, 1): the exact normal of the height field (u, v, b).
        let np = perturbed_normal_unnormalized(Vec3::X, Vec3::Y, Vec3::Z, 0.5, -2.0);
        assert_eq!(np, Vec3::new(-0.5, 2.0, 1.0));
        assert_eq!(bump_normal(Vec3::X, Vec3::Y, Vec3::Z, 0.0, 0.0), Vec3::Z);
    }

    #[test]
    fn degenerate_frames_and_steep_maps_are_finite() {
        // A pole: P_v = 0, so N = 0; n is given, the result is defined.
        let n = bump_normal(Vec3::X, Vec3::ZERO, Vec3::Z, 0.0, 0.0);
        assert_eq!(n, Vec3::Z);
        for g in [1e6f32, 1e30, f32::MAX] {
            let n = bump_normal(Vec3::X, Vec3::Y, Vec3::Z, g, 0.0);
            assert!(n.is_finite() && (n.length() - 1.0).abs() < 1e-5, "{g}: {n}");
            assert!(n.x < -0.99, "{g}: {n}");
        }
        assert_eq!(
            bump_normal(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO, 1.0, 1.0),
            Vec3::ZERO
        );
        assert_eq!(
            bump_normal(Vec3::X, Vec3::Y, Vec3::Z, f32::NAN, 0.0),
            Vec3::Z
        );
    }

    /// A plateau of height H for u > ½ seen from the −u side at a point under it: where the ray
    /// towards the eye leaves the plateau's top before u = ½ it meets the wall instead, so the
    /// eye sees the wall at u = ½; plain parallax reads the height at the point only and looks
    /// past the wall onto the floor.
    #[test]
    fn relief_mapping_sees_the_wall_parallax_looks_through() {
        let h = 0.1f32;
        let plateau = |p: Vec2| if p.x > 0.5 { h } else { 0.0 };
        let view = Vec3::new(-1.0, 0.0, 0.5); // per unit of height: 2 of u
        let uv = Vec2::new(0.6, 0.3);
        // The top is at t = H/V_n = 0.2, u = 0.6 − 0.2 = 0.4 < ½: beyond the wall.
        let steps = 64;
        let r = relief_uv(plateau, uv, view, h, steps);
        let step_u = h / view.z / steps as f32; // one march step in u
        assert!((r.x - 0.5).abs() <= step_u + 1e-6, "{r}");
        assert_eq!(r.y, 0.3);
        let naive = uv + h * Vec2::new(view.x, view.y) / view.z;
        assert!((naive.x - 0.4).abs() < 1e-6);
        // Where the top is reached above the plateau both agree: u = 0.9 − 0.2 = 0.7.
        let far = Vec2::new(0.9, 0.3);
        assert!((relief_uv(plateau, far, view, h, steps).x - 0.7).abs() < 1e-6);
        // A flat field and degenerate input leave the point where it is.
        assert_eq!(relief_uv(|_| 0.0, uv, view, 0.0, steps), uv);
        assert_eq!(
            relief_uv(plateau, uv, Vec3::new(1.0, 0.0, -0.2), h, steps),
            uv
        );
        assert_eq!(relief_uv(plateau, uv, Vec3::NAN, h, steps), uv);
        assert_eq!(relief_uv(plateau, uv, view, h, 0), uv);
    }

    #[test]
    fn repairs_by_hand() {
        assert_eq!(back_side_factor(Vec3::Z, -Vec3::Z, 0.1), 0.0);
        assert_eq!(back_side_factor(Vec3::Z, Vec3::Z, 0.1), 1.0);
        assert_eq!(
            back_side_factor(Vec3::Z, Vec3::new(1.0, 0.0, 0.05), 0.0),
            1.0
        );
        // n' = (−1, 0, 2)/√5 has n'·V = −1/√5 for V = x: bent by (0.05 + 1/√5)·V it becomes
        // (0.05, 0, 2/√5) before normalizing.
        let v = Vec3::X;
        let turned = face_viewer(Vec3::new(-0.5, 0.0, 1.0), v, 0.05);
        let want = Vec3::new(0.05, 0.0, 2.0 / 5f32.sqrt()).normalize();
        assert!((turned - want).length() < 1e-6, "{turned}");
        let fine = Vec3::new(0.6, 0.0, 0.8);
        assert_eq!(face_viewer(fine, v, 0.05), fine);
    }
}
