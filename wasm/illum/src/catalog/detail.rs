//! The entries of the bump-mapping slides that the mapping scenes do not already make:
//! "Bump Mapping Representation" — the raster height map, the normal map it implies and the
//! error of its finite differences against the exact derivatives (`bump-representation`), and
//! the numbers of one texel's differences (`bump-representation-probe`). The experiments
//! behind its curve are [`crate::texture::bump_fd`]'s.

use super::{Rendered, SceneEntry, Screen, Session, TraceEntry};
use crate::error::Error;
use crate::image::RgbaImage;
use crate::spec::{choice, field, integer, number, object, Kind, Params};
use crate::texture::bump::{bump_normal, BumpMap, Differences, Scheme};
use crate::texture::bump_fd::{texel_centre, WaveField, MAX_CYCLES};
use glam::{Vec2, Vec3};
use serde::{Deserialize, Serialize};

pub(super) fn scenes() -> Vec<SceneEntry> {
    vec![SceneEntry::new::<BumpRepresentation>(
        "bump-representation",
        "a bump map stored as a raster of N × N texels (b = A·sin(2πk·u)·sin(2πk·v)), the normal map its finite differences give, and their error against the exact derivatives",
        &["height map", "normal map", "error of b_u"],
        false,
        representation,
    )]
}

pub(super) fn traces() -> Vec<TraceEntry> {
    vec![TraceEntry::new::<RepresentationProbe, _>(
        "bump-representation-probe",
        "query: at a pixel of bump-representation, its texel's finite differences b_u, b_v against the exact derivatives, and the normal each gives",
        representation_probe,
    )]
}

/// The parameters of `bump-representation`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct BumpRepresentation {
    pub field: WaveField,
    /// Texels per side `N`; the step of the differences is one texel, `Δu = 1/N`.
    pub texels: u32,
    pub scheme: Scheme,
}

impl Default for BumpRepresentation {
    fn default() -> Self {
        BumpRepresentation {
            field: WaveField::default(),
            texels: 16,
            scheme: Scheme::Forward,
        }
    }
}

pub const MAX_TEXELS: u32 = 512;

impl Params for BumpRepresentation {
    fn spec() -> Kind {
        object(vec![
            field(
                "field",
                object(vec![
                    field("amplitude", number(0.0, 0.5)),
                    field("cycles", integer(1, MAX_CYCLES as u64)),
                ]),
            ),
            field("texels", integer(8, MAX_TEXELS as u64)),
            field("scheme", choice(&["forward", "central"])),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.field.check()
    }
}

/// What `bump-representation` measured over all texels.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct RepresentationStats {
    pub texels: u32,
    /// `Δu = 1/N`.
    pub step: f64,
    /// RMSE and largest error of `b_u` and `b_v` together, over every texel centre.
    pub rms_error: f64,
    pub max_error: f64,
    /// The largest exact slope, `2πk·A` (what the error compares with).
    pub max_slope: f64,
    /// The largest angle between the normal from the differences and the exact one, degrees.
    pub max_normal_error_deg: f64,
}

/// One texel's differences, their exact values and the unit normals of the plane
/// `P = (u, v, 0)` they give (the slide's `N' = (−b_u, −b_v, 1)` normalized).
struct TexelNumbers {
    uv: Vec2,
    d: Differences,
    exact: (f64, f64),
    normal: Vec3,
    exact_normal: Vec3,
}

fn numbers(p: &BumpRepresentation, map: &BumpMap, i: u32, j: u32) -> TexelNumbers {
    let n = p.texels;
    let uv = Vec2::new(texel_centre(i, n), texel_centre(j, n));
    let d = map.differences_by(uv, p.scheme);
    let exact = p.field.gradient(uv.x as f64, uv.y as f64);
    let normal = bump_normal(Vec3::X, Vec3::Y, Vec3::Z, d.b_u, d.b_v);
    let exact_normal = bump_normal(Vec3::X, Vec3::Y, Vec3::Z, exact.0 as f32, exact.1 as f32);
    TexelNumbers {
        uv,
        d,
        exact,
        normal,
        exact_normal,
    }
}

fn angle_deg(a: Vec3, b: Vec3) -> f64 {
    (a.cross(b).length() as f64)
        .atan2(a.dot(b) as f64)
        .to_degrees()
}

/// The raster of `p`, kept in the session while only the picture's size changes.
fn raster(session: &mut Session, p: &BumpRepresentation) -> Result<std::rc::Rc<BumpMap>, Error> {
    let key = format!(
        "bump-representation:{}:{}:{}",
        p.field.amplitude, p.field.cycles, p.texels
    );
    session.cached(&key, || p.field.raster(p.texels))
}

fn representation(
    session: &mut Session,
    p: BumpRepresentation,
    screen: &Screen,
) -> Result<Rendered, Error> {
    crate::spec::validate(&p)?;
    let map = raster(session, &p)?;
    let n = p.texels;
    let texels: Vec<TexelNumbers> = (0..n * n)
        .map(|k| numbers(&p, &map, k % n, k / n))
        .collect();
    let mut sum_sq = 0.0;
    let (mut max_error, mut max_angle) = (0.0f64, 0.0f64);
    for t in &texels {
        let (eu, ev) = (t.d.b_u as f64 - t.exact.0, t.d.b_v as f64 - t.exact.1);
        sum_sq += eu * eu + ev * ev;
        max_error = max_error.max(eu.abs()).max(ev.abs());
        max_angle = max_angle.max(angle_deg(t.normal, t.exact_normal));
    }
    let a = p.field.amplitude.abs();
    let (w, h) = (screen.width, screen.height);
    let texel_at = |x: u32, y: u32| {
        let i = ((x as u64 * n as u64) / w as u64).min(n as u64 - 1) as u32;
        let j = ((y as u64 * n as u64) / h as u64).min(n as u64 - 1) as u32;
        &texels[(j * n + i) as usize]
    };
    let mut height = RgbaImage::new(w, h);
    let mut normals = RgbaImage::new(w, h);
    let mut error = RgbaImage::new(w, h);
    let scale = if max_error > 0.0 { max_error } else { 1.0 };
    for y in 0..h {
        for x in 0..w {
            let t = texel_at(x, y);
            // The height as the renderer reads it (bilinear between the texel centres); the
            // normal map and the error are per texel, as the differences are.
            let uv = Vec2::new((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32);
            let b = map.height(uv) as f64;
            height.set_grey(
                x,
                y,
                if a > 0.0 {
                    (0.5 + 0.5 * b / a) as f32
                } else {
                    0.5
                },
            );
            // The usual normal-map encoding: each component from [−1, 1] to [0, 1].
            normals.set_rgb(x, y, (t.normal * 0.5 + Vec3::splat(0.5)).to_array());
            error.set_grey(x, y, ((t.d.b_u as f64 - t.exact.0).abs() / scale) as f32);
        }
    }
    let stats = RepresentationStats {
        texels: n,
        step: 1.0 / n as f64,
        rms_error: (sum_sq / (2.0 * texels.len() as f64)).sqrt(),
        max_error,
        max_slope: std::f64::consts::TAU * p.field.cycles as f64 * a,
        max_normal_error_deg: max_angle,
    };
    Ok(Rendered {
        images: vec![height, normals, error],
        stats: serde_json::to_value(&stats).map_err(|e| Error::Invalid(e.to_string()))?,
    })
}

/// The parameters of `bump-representation-probe`: the scene and a pixel of its `width × height`
/// picture.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct RepresentationProbe {
    pub scene: BumpRepresentation,
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
}

impl Default for RepresentationProbe {
    fn default() -> Self {
        RepresentationProbe {
            scene: BumpRepresentation::default(),
            width: 256,
            height: 256,
            x: 128.0,
            y: 128.0,
        }
    }
}

impl Params for RepresentationProbe {
    fn spec() -> Kind {
        let side = crate::image::MAX_SIDE as u64;
        object(vec![
            field("scene", BumpRepresentation::spec()),
            field("width", integer(1, side)),
            field("height", integer(1, side)),
            field("x", number(-1e6, 1e6)),
            field("y", number(-1e6, 1e6)),
        ])
    }
    fn check(&self) -> Result<(), Error> {
        self.scene.check()
    }
}

/// One texel's numbers (nothing but `inside: false` off the picture).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct RepresentationAnswer {
    pub inside: bool,
    pub texel: Option<[u32; 2]>,
    pub uv: Option<[f32; 2]>,
    pub b: Option<f32>,
    pub differences: Option<Differences>,
    /// The exact `(∂b/∂u, ∂b/∂v)` at the texel's centre.
    pub exact: Option<[f64; 2]>,
    pub normal: Option<[f32; 3]>,
    pub exact_normal: Option<[f32; 3]>,
    pub normal_error_deg: Option<f64>,
}

fn representation_probe(
    session: &mut Session,
    q: RepresentationProbe,
) -> Result<RepresentationAnswer, Error> {
    crate::spec::validate(&q)?;
    let p = q.scene;
    let outside = RepresentationAnswer {
        inside: false,
        texel: None,
        uv: None,
        b: None,
        differences: None,
        exact: None,
        normal: None,
        exact_normal: None,
        normal_error_deg: None,
    };
    let (fx, fy) = (q.x / q.width as f64, q.y / q.height as f64);
    if !((0.0..1.0).contains(&fx) && (0.0..1.0).contains(&fy)) {
        return Ok(outside);
    }
    let map = raster(session, &p)?;
    let n = p.texels;
    let (i, j) = ((fx * n as f64) as u32, (fy * n as f64) as u32);
    let t = numbers(&p, &map, i.min(n - 1), j.min(n - 1));
    Ok(RepresentationAnswer {
        inside: true,
        texel: Some([i, j]),
        uv: Some(t.uv.to_array()),
        b: Some(map.height(t.uv)),
        differences: Some(t.d),
        exact: Some([t.exact.0, t.exact.1]),
        normal: Some(t.normal.to_array()),
        exact_normal: Some(t.exact_normal.to_array()),
        normal_error_deg: Some(angle_deg(t.normal, t.exact_normal)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn session() -> Session {
        Session::new(Box::new(crate::measure::InstantClock::new()))
    }

    #[test]
    fn the_probe_by_hand() {
        // k = 1, A = 0.1, N = 8, forward: at texel (0, 1), u = 1/16, v = 3/16, the slide's
        // difference is (b(3/16, 3/16) − b(1/16, 3/16))·8.
        let p = BumpRepresentation {
            field: WaveField {
                amplitude: 0.1,
                cycles: 1,
            },
            texels: 8,
            scheme: Scheme::Forward,
        };
        let q = RepresentationProbe {
            scene: p,
            width: 80,
            height: 80,
            x: 5.0,
            y: 15.0,
        };
        let a = representation_probe(&mut session(), q.clone()).unwrap();
        assert_eq!(a.texel, Some([0, 1]));
        let b = |u: f64, v: f64| {
            0.1 * (std::f64::consts::TAU * u).sin() * (std::f64::consts::TAU * v).sin()
        };
        let want = (b(3.0 / 16.0, 3.0 / 16.0) - b(1.0 / 16.0, 3.0 / 16.0)) * 8.0;
        let d = a.differences.unwrap();
        assert!((d.b_u as f64 - want).abs() < 1e-5, "{} vs {want}", d.b_u);
        let e = a.exact.unwrap();
        let w = std::f64::consts::TAU;
        assert!((e[0] - 0.1 * w * (w / 16.0).cos() * (3.0 * w / 16.0).sin()).abs() < 1e-12);
        // N' = (−b_u, −b_v, 1) normalized.
        let nv = Vec3::from(a.normal.unwrap());
        let want_n = Vec3::new(-d.b_u, -d.b_v, 1.0).normalize();
        assert!((nv - want_n).length() < 1e-6);
        let off = RepresentationProbe { x: -1.0, ..q };
        assert!(!representation_probe(&mut session(), off).unwrap().inside);
    }

    #[test]
    fn the_picture_and_its_stats() {
        let p = BumpRepresentation::default();
        let r = representation(&mut session(), p, &Screen::new(64, 64)).unwrap();
        assert_eq!(r.images.len(), 3);
        let s = &r.stats;
        assert_eq!(s["texels"], 16);
        let rms = s["rms_error"].as_f64().unwrap();
        assert!(rms > 0.0 && rms < s["max_error"].as_f64().unwrap());
        let flat = BumpRepresentation {
            field: WaveField {
                amplitude: 0.0,
                cycles: 1,
            },
            ..p
        };
        let r = representation(&mut session(), flat, &Screen::new(8, 8)).unwrap();
        assert_eq!(r.stats["rms_error"], 0.0);
    }
}
