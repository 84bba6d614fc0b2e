//! Horizon mapping (Max 1988): the bump shadows of "Bump Mapping: Missing Bump Shadows"
//! precomputed once per height field instead of marched per pixel.
//!
//! For every texel centre and each of `k` azimuths `φ_d = 2πd/k` the map keeps the horizon: the
//! largest elevation angle `θ_d = atan(max_m (b(p + m·τ·e_d) − b(p)) / (m·τ))` at which the
//! height field is seen from the texel along `e_d = (cos φ_d, sin φ_d)`, over the same samples
//! the march of [`height_field_shadow`] takes (`m = 1…steps`, `τ` one texel). A light at
//! elevation `θ_L` above that horizon reaches the point; the march asks exactly that question
//! for one direction at one point, so at a texel centre and a stored azimuth the two agree.
//! In between, the shading interpolates `θ` linearly between the two azimuths around the
//! light's and bilinearly over the four texel centres around the point, and turns
//! `θ_L − θ` into a factor with a small soft transition (a centred smoothstep of width
//! `softness`) so that the interpolated horizon does not draw jagged shadow edges.
//!
//! The trade: building costs `W·H·k·steps` height samples once; shading costs 8 reads.

use super::bump::{height_field_shadow, BumpMap};
use super::texels::Wrap;
use crate::error::Error;
use crate::measure::{Experiment, Metric, Values};
use glam::{DVec2, Vec2, Vec3};
use serde::Serialize;
use std::cell::RefCell;
use std::f32::consts::{FRAC_PI_2, TAU};
use std::rc::Rc;

/// The azimuths a horizon map may store.
pub const MIN_DIRECTIONS: u32 = 2;
pub const MAX_DIRECTIONS: u32 = 64;
/// Samples along each azimuth, one texel apart: the march's reach (see [`MARCH_STEPS`]).
pub const HORIZON_STEPS: u32 = MARCH_STEPS;
/// Samples of the per-pixel march the renderer takes (and the reference of the comparison).
pub const MARCH_STEPS: u32 = 48;
/// The width of the soft transition around the horizon, in radians (2°).
pub const SOFTNESS: f32 = 2.0 * std::f32::consts::PI / 180.0;

/// The horizon angles of a height field: `k` per texel, in radians in `[−π/2, π/2]`
/// (`−π/2` where no sample lies on the map, a clamped map's edge looking outwards).
#[derive(Debug, Clone, PartialEq)]
pub struct HorizonMap {
    width: u32,
    height: u32,
    directions: u32,
    wrap: Wrap,
    /// `angles[(j·W + i)·k + d]`.
    angles: Vec<f32>,
}

impl HorizonMap {
    /// Builds the map of `bump` with `directions` azimuths and `steps` samples per azimuth.
    /// `directions` must be in `[MIN_DIRECTIONS, MAX_DIRECTIONS]`, `steps` in `[1, 4096]`.
    pub fn build(bump: &BumpMap, directions: u32, steps: u32) -> Result<HorizonMap, Error> {
        if !(MIN_DIRECTIONS..=MAX_DIRECTIONS).contains(&directions) {
            return Err(Error::Invalid(format!(
                "horizon map: {directions} directions (must be {MIN_DIRECTIONS} to {MAX_DIRECTIONS})"
            )));
        }
        if !(1..=4096).contains(&steps) {
            return Err(Error::Invalid(format!(
                "horizon map: {steps} steps (must be 1 to 4096)"
            )));
        }
        let tex = bump.texture();
        let (w, h) = (tex.width(), tex.height());
        let texel = 1.0 / w.max(h) as f64;
        // From a texel centre, the m-th sample along φ_d lies at the same offset in texels from
        // every centre: its integer part, bilinear weights and distance are computed once.
        let samples: Vec<Vec<Sample>> = (0..directions)
            .map(|d| {
                let phi = std::f64::consts::TAU * d as f64 / directions as f64;
                (1..=steps)
                    .map(|m| Sample::new(phi, m, texel, w, h))
                    .collect()
            })
            .collect();
        let scale = bump.scale();
        let wrap = bump.wrap();
        // The map with a border as wide as the reach, filled through the wrap, so that a
        // sample reads four neighbours without reducing indices.
        let border = steps as i64 + 2;
        let pw = w as i64 + 2 * border;
        let padded: Vec<f32> = (-border..h as i64 + border)
            .flat_map(|j| (-border..w as i64 + border).map(move |i| (i, j)))
            .map(|(i, j)| tex.texels()[wrap.index(j, h) * w as usize + wrap.index(i, w)] * scale)
            .collect();
        let highest = padded.iter().copied().fold(f32::NEG_INFINITY, f32::max);
        let at = |i: i64, j: i64| padded[((j + border) * pw + i + border) as usize];
        let mut angles = Vec::with_capacity((w * h * directions) as usize);
        for j in 0..h as i64 {
            for i in 0..w as i64 {
                let h0 = at(i, j);
                for along in &samples {
                    let mut best = f32::NEG_INFINITY;
                    for s in along {
                        // A clamped map ends where the march stops: at its border.
                        if wrap == Wrap::Clamp && !s.on_map(i, j, w, h) {
                            break;
                        }
                        // Nothing farther can rise more steeply than the highest point at this
                        // distance: the rest of the samples cannot raise the horizon.
                        if best >= (highest - h0) * s.inv_distance {
                            break;
                        }
                        let (x, y) = (i + s.di, j + s.dj);
                        let b = (1.0 - s.g) * ((1.0 - s.f) * at(x, y) + s.f * at(x + 1, y))
                            + s.g * ((1.0 - s.f) * at(x, y + 1) + s.f * at(x + 1, y + 1));
                        best = best.max((b - h0) * s.inv_distance);
                    }
                    angles.push(if best == f32::NEG_INFINITY {
                        -FRAC_PI_2
                    } else {
                        best.atan()
                    });
                }
            }
        }
        Ok(HorizonMap {
            width: w,
            height: h,
            directions,
            wrap: bump.wrap(),
            angles,
        })
    }

    pub fn directions(&self) -> u32 {
        self.directions
    }

    /// The stored horizon angle of texel `(i, j)` at azimuth `φ_d` (indices through the wrap).
    pub fn angle(&self, i: i64, j: i64, d: u32) -> f32 {
        let i = self.wrap.index(i, self.width);
        let j = self.wrap.index(j, self.height);
        let k = self.directions as usize;
        self.angles[(j * self.width as usize + i) * k + (d % self.directions) as usize]
    }

    /// The horizon angle at `uv` towards azimuth `phi` (radians, from the u axis towards v):
    /// linear between the two stored azimuths around `phi`, bilinear over the texel centres.
    pub fn horizon(&self, uv: Vec2, phi: f32) -> f32 {
        let k = self.directions as f32;
        let x = (phi.rem_euclid(TAU) / TAU * k).clamp(0.0, k);
        let d0 = (x.floor() as u32).min(self.directions - 1);
        let a = x - d0 as f32;
        let d1 = (d0 + 1) % self.directions;
        let p = DVec2::new(
            self.wrap
                .reduce_point(uv.x as f64 * self.width as f64, self.width)
                - 0.5,
            self.wrap
                .reduce_point(uv.y as f64 * self.height as f64, self.height)
                - 0.5,
        );
        let (i0, j0) = (p.x.floor() as i64, p.y.floor() as i64);
        let (f, g) = ((p.x - p.x.floor()) as f32, (p.y - p.y.floor()) as f32);
        let at = |i: i64, j: i64| (1.0 - a) * self.angle(i, j, d0) + a * self.angle(i, j, d1);
        (1.0 - g) * ((1.0 - f) * at(i0, j0) + f * at(i0 + 1, j0))
            + g * ((1.0 - f) * at(i0, j0 + 1) + f * at(i0 + 1, j0 + 1))
    }

    /// The bump-shadow factor at `uv` for a light in direction `light` (height-field
    /// coordinates as for [`height_field_shadow`]): 1 well above the horizon, 0 well below,
    /// a smoothstep over `softness` radians centred on it (`softness ≤ 0`: a hard step, lit at
    /// or above). The march's edge cases are kept: a light at or below the surface
    /// (`light.z ≤ 0`) or not finite gives 0, one straight above gives 1.
    pub fn shadow(&self, uv: Vec2, light: Vec3, softness: f32) -> f32 {
        if light.z <= 0.0 || !light.is_finite() || !uv.is_finite() {
            return 0.0;
        }
        let len = Vec2::new(light.x, light.y).length();
        if len == 0.0 {
            return 1.0;
        }
        let elevation = light.z.atan2(len);
        let over = elevation - self.horizon(uv, light.y.atan2(light.x));
        if softness.is_nan() || softness <= 0.0 {
            return if over >= 0.0 { 1.0 } else { 0.0 };
        }
        let x = (over / softness + 0.5).clamp(0.0, 1.0);
        x * x * (3.0 - 2.0 * x)
    }
}

/// The m-th sample along an azimuth, relative to a texel centre: the texel `(di, dj)` below
/// and left of it, its bilinear weights `(f, g)`, its offset in texels and `1/distance`
/// (distance in surface parameters, as the march measures it).
struct Sample {
    di: i64,
    dj: i64,
    f: f32,
    g: f32,
    ox: f64,
    oy: f64,
    inv_distance: f32,
}

impl Sample {
    fn new(phi: f64, m: u32, texel: f64, w: u32, h: u32) -> Sample {
        let d = m as f64 * texel;
        let (ox, oy) = (phi.cos() * d * w as f64, phi.sin() * d * h as f64);
        let (fx, fy) = (ox.floor(), oy.floor());
        Sample {
            di: fx as i64,
            dj: fy as i64,
            f: (ox - fx) as f32,
            g: (oy - fy) as f32,
            ox,
            oy,
            inv_distance: (1.0 / d) as f32,
        }
    }

    /// Whether the sample from texel `(i, j)`'s centre lies on the map `[0, 1]²`.
    fn on_map(&self, i: i64, j: i64, w: u32, h: u32) -> bool {
        let x = i as f64 + 0.5 + self.ox;
        let y = j as f64 + 0.5 + self.oy;
        (0.0..=w as f64).contains(&x) && (0.0..=h as f64).contains(&y)
    }
}

/// The horizon map's shadows against the march's, at the texel corners `(i/W, j/H)` (between
/// four texel centres, where both interpolations of the map are at work).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct ShadowComparison {
    pub points: u32,
    /// Points where one says lit (factor ≥ ½) and the other shadowed.
    pub disagree: u32,
    /// RMSE of the horizon map's factor against the march's 0/1.
    pub rmse: f64,
    /// Points the march finds lit.
    pub lit: u32,
}

/// The march's factors at the comparison points (the reference).
pub fn march_at_corners(bump: &BumpMap, light: Vec3) -> Vec<f64> {
    corners(bump)
        .map(|uv| height_field_shadow(bump, uv, light, MARCH_STEPS) as f64)
        .collect()
}

/// The horizon map's factors at the comparison points.
pub fn horizon_at_corners(bump: &BumpMap, map: &HorizonMap, light: Vec3) -> Vec<f64> {
    corners(bump)
        .map(|uv| map.shadow(uv, light, SOFTNESS) as f64)
        .collect()
}

fn corners(bump: &BumpMap) -> impl Iterator<Item = Vec2> {
    let (w, h) = (bump.texture().width(), bump.texture().height());
    (0..h)
        .flat_map(move |j| (0..w).map(move |i| Vec2::new(i as f32 / w as f32, j as f32 / h as f32)))
}

/// Compares the two at the texel corners of `bump`.
pub fn compare(bump: &BumpMap, map: &HorizonMap, light: Vec3) -> ShadowComparison {
    compare_values(
        &march_at_corners(bump, light),
        &horizon_at_corners(bump, map, light),
    )
}

/// Compares the march's factors with the horizon map's, point by point.
pub fn compare_values(march: &[f64], horizon: &[f64]) -> ShadowComparison {
    let mut disagree = 0;
    let mut sum = 0.0;
    for (m, h) in march.iter().zip(horizon) {
        if (*m >= 0.5) != (*h >= 0.5) {
            disagree += 1;
        }
        sum += (m - h) * (m - h);
    }
    let n = march.len().max(1);
    ShadowComparison {
        points: march.len() as u32,
        disagree,
        rmse: (sum / n as f64).sqrt(),
        lit: march.iter().filter(|m| **m >= 0.5).count() as u32,
    }
}

/// The azimuth counts the experiments measure.
pub const DIRECTION_LADDER: [u32; 4] = [4, 8, 16, 32];
pub const EXPERIMENT_BUILD: &str = "bump-horizon-build";
pub const EXPERIMENT_SHADE: &str = "bump-horizon-shade";
pub const EXPERIMENT_NAMES: [&str; 2] = [EXPERIMENT_BUILD, EXPERIMENT_SHADE];

/// The two experiments over `k` azimuths, against the march at every texel corner of `bump`
/// for a light in direction `light` (height-field coordinates), RMSE of the shadow factor:
/// `bump-horizon-build` times building the map and shading every point from it,
/// `bump-horizon-shade` the shading alone (each map built once, untimed).
pub fn experiment(name: &str, bump: BumpMap, light: Vec3) -> Result<Experiment, Error> {
    let bump = Rc::new(bump);
    let reference = {
        let bump = bump.clone();
        Box::new(move || march_at_corners(&bump, light)) as Box<dyn Fn() -> Values>
    };
    let approximate: Box<dyn Fn(f64) -> Values> = match name {
        EXPERIMENT_BUILD => {
            Box::new(
                move |k| match HorizonMap::build(&bump, k as u32, HORIZON_STEPS) {
                    Ok(map) => horizon_at_corners(&bump, &map, light),
                    Err(_) => Vec::new(),
                },
            )
        }
        EXPERIMENT_SHADE => {
            let maps: RefCell<Vec<(u32, HorizonMap)>> = RefCell::new(Vec::new());
            Box::new(move |k| {
                let k = k as u32;
                let mut maps = maps.borrow_mut();
                if !maps.iter().any(|(n, _)| *n == k) {
                    match HorizonMap::build(&bump, k, HORIZON_STEPS) {
                        Ok(map) => maps.push((k, map)),
                        Err(_) => return Vec::new(),
                    }
                }
                let map = &maps.iter().find(|(n, _)| *n == k).expect("built above").1;
                horizon_at_corners(&bump, map, light)
            })
        }
        _ => return Err(Error::Invalid(format!("unknown experiment '{name}'"))),
    };
    let timed = if name == EXPERIMENT_BUILD {
        "building the map and shading every point"
    } else {
        "shading every point from the built map"
    };
    Ok(Experiment {
        name: name.into(),
        knob: "horizon azimuths k".into(),
        reference: format!(
            "the march of {MARCH_STEPS} texel steps towards the light at every texel corner; \
             time: {timed}"
        ),
        metric: Metric::Rmse,
        settings: DIRECTION_LADDER.iter().map(|&k| k as f64).collect(),
        compute_reference: reference,
        approximate,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::Texture;

    fn map_of(w: u32, h: u32, wrap: Wrap, f: impl Fn(u32, u32) -> f32) -> BumpMap {
        let data = (0..h)
            .flat_map(|j| (0..w).map(move |i| (i, j)))
            .map(|(i, j)| f(i, j))
            .collect();
        BumpMap::new(Texture::new(w, h, data).unwrap(), 1.0, wrap).unwrap()
    }

    /// A ramp b = a·u (clamped at the edges): from an interior texel the height field seen
    /// along azimuth φ rises with slope a·cos φ at every sample, so θ(φ) = atan(a·cos φ)
    /// wherever the samples stay on the ramp.
    #[test]
    fn a_ramp_has_the_closed_form_horizon() {
        let (n, a) = (128u32, 0.7f32);
        let bump = map_of(n, n, Wrap::Clamp, |i, _| a * (i as f32 + 0.5) / n as f32);
        let k = 16;
        let map = HorizonMap::build(&bump, k, 20).unwrap();
        for d in 0..k {
            let phi = TAU * d as f32 / k as f32;
            let want = (a * phi.cos()).atan();
            // Texels whose 20 samples stay between the first and last texel centres.
            for (i, j) in [(40, 40), (64, 70), (80, 30), (50, 90)] {
                let got = map.angle(i, j, d);
                assert!(
                    (got - want).abs() < 2e-4,
                    "φ={phi} ({i},{j}): {got} vs {want}"
                );
            }
        }
        // Between stored azimuths the map interpolates the angle linearly: at φ halfway
        // between φ_0 = 0 and φ_1 = 2π/16 it is the mean of the two closed forms.
        let uv = Vec2::new(64.5 / n as f32, 64.5 / n as f32);
        let half = TAU / 32.0;
        let want = 0.5 * (a.atan() + (a * (2.0 * half).cos()).atan());
        assert!((map.horizon(uv, half) - want).abs() < 2e-4);
        // A light just above the ramp's horizon is lit, just below shadowed (hard step).
        let lit = Vec3::new(1.0, 0.0, a * 1.05);
        let dark = Vec3::new(1.0, 0.0, a * 0.95);
        assert_eq!(map.shadow(uv, lit, 0.0), 1.0);
        assert_eq!(map.shadow(uv, dark, 0.0), 0.0);
        assert_eq!(height_field_shadow(&bump, uv, lit, 20), 1.0);
        assert_eq!(height_field_shadow(&bump, uv, dark, 20), 0.0);
    }

    /// A sine ridge b = A·sin(2πu) (repeat): looking along +u from the trough's bottom
    /// (u = ¾) the horizon is the tangent from there to the curve, tan θ = b'(u₁) with
    /// b(u₁) − b(¾) = b'(u₁)(u₁ − ¾), found here by bisection on the continuous curve.
    #[test]
    fn a_sine_ridge_has_the_tangent_horizon() {
        let (n, amp) = (256u32, 0.02f64);
        let w = std::f64::consts::TAU;
        let b = |u: f64| amp * (w * u).sin();
        let db = |u: f64| amp * w * (w * u).cos();
        let bump = map_of(n, 1, Wrap::Repeat, |i, _| {
            b((i as f64 + 0.5) / n as f64) as f32
        });
        // The texel whose centre is nearest u = ¾: i = 191.5 − ½ → centre (191 + ½)/256.
        let i = 191;
        let u0 = (i as f64 + 0.5) / n as f64;
        // g(u) = b(u) − b(u0) − b'(u)(u − u0) changes sign at the tangent point in (u0, u0 + ½).
        let g = |u: f64| b(u) - b(u0) - db(u) * (u - u0);
        let (mut lo, mut hi) = (u0 + 1e-3, u0 + 0.5);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if g(lo).signum() == g(mid).signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let want = db(lo).atan() as f32;
        let map = HorizonMap::build(&bump, 4, 200).unwrap();
        let got = map.angle(i, 0, 0);
        // Samples one texel apart on the piecewise-linear raster: within a small fraction
        // of the angle.
        assert!(
            (got - want).abs() < 0.01 * want.abs() + 1e-4,
            "{got} vs {want}"
        );
        // Looking back (−u) from the trough sees the mirror image.
        assert!((map.angle(i, 0, 2) - want).abs() < 0.01 * want.abs() + 2e-3);
    }

    /// At a texel centre and a stored azimuth the map answers the march's question exactly;
    /// at the corners the disagreement stays small and falls with more directions.
    #[test]
    fn horizon_shadows_against_the_march() {
        let n = 64u32;
        let bump = map_of(n, n, Wrap::Repeat, |i, j| {
            let (x, y) = (i as f32 / n as f32 * TAU, j as f32 / n as f32 * TAU);
            0.02 * (x.sin() * (2.0 * y).cos())
        });
        let map = HorizonMap::build(&bump, 8, MARCH_STEPS).unwrap();
        for (i, j) in [(3u32, 5u32), (20, 40), (63, 0)] {
            let uv = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
            for d in 0..8 {
                for elevation in [0.05f32, 0.2, 0.5, 1.0] {
                    let l = Vec2::from_angle(TAU * d as f32 / 8.0).extend(elevation.tan());
                    let march = height_field_shadow(&bump, uv, l, MARCH_STEPS);
                    // Away from the exact horizon (where rounding decides) they agree.
                    let theta = map.angle(i as i64, j as i64, d);
                    if (elevation - theta).abs() > 1e-3 {
                        assert_eq!(
                            map.shadow(uv, l, 0.0),
                            march,
                            "({i},{j}) d={d} e={elevation}"
                        );
                    }
                }
            }
        }
        let light = Vec3::new(0.3, -0.8, 0.12);
        let coarse = compare(
            &bump,
            &HorizonMap::build(&bump, 4, MARCH_STEPS).unwrap(),
            light,
        );
        let fine = compare(
            &bump,
            &HorizonMap::build(&bump, 32, MARCH_STEPS).unwrap(),
            light,
        );
        assert_eq!(fine.points, n * n);
        assert!(fine.lit > 0 && fine.lit < fine.points, "{fine:?}");
        assert!(fine.disagree <= coarse.disagree, "{coarse:?} {fine:?}");
        assert!(
            (fine.disagree as f64) < 0.05 * fine.points as f64,
            "{fine:?}"
        );
    }

    #[test]
    fn the_experiments_fall_with_more_azimuths() {
        let n = 48u32;
        let field = || {
            map_of(n, n, Wrap::Repeat, |i, j| {
                let (x, y) = (i as f32 / n as f32 * TAU, j as f32 / n as f32 * TAU);
                0.02 * (x.sin() * (2.0 * y).cos())
            })
        };
        let light = Vec3::new(0.3, -0.8, 0.12);
        for name in EXPERIMENT_NAMES {
            let e = experiment(name, field(), light).unwrap();
            let c = crate::measure::run(&e, &crate::measure::InstantClock::new());
            assert_eq!(c.points.len(), DIRECTION_LADDER.len());
            let (first, last) = (c.points[0], c.points[c.points.len() - 1]);
            assert!(c
                .points
                .iter()
                .all(|p| p.error.is_finite() && p.seconds > 0.0));
            assert!(last.error < first.error, "{name}: {:?}", c.points);
        }
        assert!(experiment("bump-horizon-nope", field(), light).is_err());
        assert!(
            crate::texture::experiment_by_name(EXPERIMENT_BUILD, r#"{"light": [0, 0, "x"]}"#)
                .is_err()
        );
    }

    #[test]
    fn degenerate_inputs_are_defined() {
        let flat = map_of(8, 8, Wrap::Clamp, |_, _| 0.0);
        assert!(HorizonMap::build(&flat, 1, 8).is_err());
        assert!(HorizonMap::build(&flat, 65, 8).is_err());
        assert!(HorizonMap::build(&flat, 4, 0).is_err());
        let map = HorizonMap::build(&flat, 4, 8).unwrap();
        // A flat field's horizon is level; at the clamped edge looking out nothing is seen.
        assert_eq!(map.angle(3, 3, 0), 0.0);
        assert_eq!(map.angle(7, 3, 0), -FRAC_PI_2);
        let uv = Vec2::splat(0.5);
        assert_eq!(map.shadow(uv, Vec3::new(1.0, 0.0, -0.1), SOFTNESS), 0.0);
        assert_eq!(map.shadow(uv, Vec3::Z, SOFTNESS), 1.0);
        assert_eq!(map.shadow(uv, Vec3::new(f32::NAN, 0.0, 1.0), SOFTNESS), 0.0);
        assert_eq!(map.shadow(Vec2::NAN, Vec3::Z, SOFTNESS), 0.0);
        let s = map.shadow(uv, Vec3::new(1.0, 0.0, 0.3), f32::NAN);
        assert_eq!(s, 1.0);
        // A light exactly on the level horizon sits in the middle of the soft transition.
        assert!((map.shadow(uv, Vec3::new(1.0, 0.0, 0.0001), SOFTNESS) - 0.5).abs() < 0.01);
    }
}
