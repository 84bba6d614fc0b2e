//! The incidence figure and the curves of the illumination slides, computed by the core: the
//! beam falling on a surface and its patch (slide "Illumination and Shading") with the pointer's
//! angle and the `cos θ` curve of Lambert's law, the `cos^n φ` lobes of slides "Specular
//! Reflection Model" to "Specular Reflection Coefficient", and the Fresnel coefficient `W(θ)` of
//! slide "Fresnel Specular Reflection Coefficient", exact and by Schlick, with the Brewster and
//! critical angles.

use super::super::scenes::stats_value;
use super::super::{Rendered, SceneEntry, Screen, Session, TraceEntry};
use crate::diagram::{incidence, Label};
use crate::error::Error;
use crate::shading::fresnel::{dielectric, dielectric_polarized, schlick};
use crate::shading::{lambert, lobe, luminance, Medium, MAX_EXPONENT};
use crate::spec::{choice, field, list, number, object, Kind, Params};
use glam::DVec3;
use serde::{Deserialize, Serialize};

pub(super) fn scenes() -> Vec<SceneEntry> {
    vec![SceneEntry::new::<IncidenceScene>(
        "incidence",
        "light falling on a surface at the angle θ: the beam, N, L and the lit strip w/cos θ drawn, and the patch at I = k_d·I_l·cos θ",
        &["diagram", "patch"],
        false,
        incidence_scene,
    )]
}

pub(super) fn traces() -> Vec<TraceEntry> {
    vec![
        TraceEntry::new::<AngleRequest, _>(
            "incidence-angle",
            "query: the angle of incidence a pointer on the incidence figure points at",
            incidence_angle,
        ),
        TraceEntry::new::<LambertCurveRequest, _>(
            "lambert-curve",
            "the curve I(θ) = k_d·I_l·max(0, cos θ) from −180° to 180°, with cos θ itself",
            lambert_curve,
        ),
        TraceEntry::new::<CosPower, _>(
            "cos-power",
            "the specular lobes cos^n φ for 0° ≤ φ ≤ 90°, one curve per exponent",
            cos_power,
        ),
        TraceEntry::new::<FresnelCurves, _>(
            "fresnel-curves",
            "W(θ) of tabulated media, exact and by Schlick, from 0° to 90°, with the Brewster and critical angles",
            fresnel_curves,
        ),
    ]
}

/// Step sizes of the curves: at least 0.01°, at most 45°.
fn step_spec() -> Kind {
    number(0.01, 45.0)
}

/// `from, from + step, …` up to and including `to` (the last point is `to` itself).
fn ladder(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step).floor() as usize;
    let mut v: Vec<f64> = (0..=n).map(|k| from + k as f64 * step).collect();
    if v.last().is_some_and(|&x| to - x > 1e-9) {
        v.push(to);
    }
    v
}

/// The light direction of the incidence figure: in the x-z plane at θ from the normal +z.
fn light_at(theta_deg: f64) -> DVec3 {
    let t = theta_deg.to_radians();
    DVec3::new(t.sin(), 0.0, t.cos())
}

/// The parameters of `incidence`: the angle of incidence θ between N and L (degrees, −180 to
/// 180: past ±90° the light comes from behind) and the material and light.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct IncidenceScene {
    pub theta_deg: f64,
    pub kd: f64,
    pub il: f64,
}

impl Default for IncidenceScene {
    fn default() -> Self {
        IncidenceScene {
            theta_deg: 35.0,
            kd: 0.8,
            il: 1.0,
        }
    }
}

impl Params for IncidenceScene {
    fn spec() -> Kind {
        object(vec![
            field("theta_deg", number(-180.0, 180.0)),
            field("kd", number(0.0, 1.0)),
            field("il", number(0.0, 4.0)),
        ])
    }
}

/// What the incidence figure shows.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct IncidenceStats {
    pub theta_deg: f64,
    pub cos_theta: f64,
    /// `max(0, N·L)`.
    pub n_dot_l: f64,
    /// `I = k_d·I_l·max(0, cos θ)`.
    pub intensity: f64,
    /// The lit strip's width in beam widths, `1/cos θ` (none when the light comes from behind).
    pub footprint: Option<f64>,
    /// Labels of the diagram, then of the patch.
    pub labels: Vec<Label>,
    pub patch_labels: Vec<Label>,
}

fn incidence_scene(_: &mut Session, p: IncidenceScene, screen: &Screen) -> Result<Rendered, Error> {
    let l = light_at(p.theta_deg);
    let intensity = lambert(p.kd, p.il, DVec3::Z, l);
    let fig = incidence::draw(screen.width, screen.height, p.theta_deg)?;
    let (patch, patch_labels) = incidence::patch(screen.width, screen.height, intensity)?;
    Ok(Rendered {
        images: vec![fig.image, patch],
        stats: stats_value(&IncidenceStats {
            theta_deg: p.theta_deg,
            cos_theta: l.z,
            n_dot_l: l.z.max(0.0),
            intensity,
            footprint: fig.footprint,
            labels: fig.labels,
            patch_labels,
        })?,
    })
}

/// The parameters of the `incidence-angle` query: a pointer on the `width × height` figure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct AngleRequest {
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
}

impl Default for AngleRequest {
    fn default() -> Self {
        AngleRequest {
            width: 320,
            height: 240,
            x: 160.0,
            y: 60.0,
        }
    }
}

impl Params for AngleRequest {
    fn spec() -> Kind {
        object(super::super::traces::pixel_fields())
    }
}

/// The angle a pointer points at, in degrees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct AngleAnswer {
    pub theta_deg: f64,
}

fn incidence_angle(_: &mut Session, p: AngleRequest) -> Result<AngleAnswer, Error> {
    Ok(AngleAnswer {
        theta_deg: incidence::angle_at(p.width, p.height, p.x, p.y),
    })
}

/// The parameters of `lambert-curve`: the material and light, the angle to mark, the step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct LambertCurveRequest {
    pub kd: f64,
    pub il: f64,
    pub theta_deg: f64,
    pub step_deg: f64,
}

impl Default for LambertCurveRequest {
    fn default() -> Self {
        let s = IncidenceScene::default();
        LambertCurveRequest {
            kd: s.kd,
            il: s.il,
            theta_deg: s.theta_deg,
            step_deg: 2.0,
        }
    }
}

impl Params for LambertCurveRequest {
    fn spec() -> Kind {
        let mut fields = match IncidenceScene::spec() {
            Kind::Object { fields } => fields,
            _ => Vec::new(),
        };
        fields.push(field("step_deg", step_spec()));
        object(fields)
    }
}

/// A point of a curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct CurvePoint {
    pub x: f64,
    pub y: f64,
}

/// The curve `I(θ)`, `cos θ` beside it, and the marked angle's point.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct LambertCurve {
    pub theta_deg: Vec<f64>,
    pub cos: Vec<f64>,
    pub intensity: Vec<f64>,
    pub at: CurvePoint,
}

fn lambert_curve(_: &mut Session, p: LambertCurveRequest) -> Result<LambertCurve, Error> {
    let theta_deg = ladder(-180.0, 180.0, p.step_deg);
    let i = |t: f64| lambert(p.kd, p.il, DVec3::Z, light_at(t));
    Ok(LambertCurve {
        cos: theta_deg.iter().map(|&t| light_at(t).z).collect(),
        intensity: theta_deg.iter().map(|&t| i(t)).collect(),
        at: CurvePoint {
            x: p.theta_deg,
            y: i(p.theta_deg),
        },
        theta_deg,
    })
}

/// The parameters of `cos-power`: the exponents and the step in φ.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct CosPower {
    pub ns: Vec<f64>,
    pub step_deg: f64,
}

impl Default for CosPower {
    fn default() -> Self {
        CosPower {
            ns: vec![1.0, 5.0, 20.0, 100.0, 1000.0],
            step_deg: 0.5,
        }
    }
}

impl Params for CosPower {
    fn spec() -> Kind {
        object(vec![
            field("ns", list(number(0.0, MAX_EXPONENT), 12)),
            field("step_deg", step_spec()),
        ])
    }
}

/// One lobe `cos^n φ`.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct CosPowerCurve {
    pub ns: f64,
    pub values: Vec<f64>,
    /// The half-width: the angle where the lobe falls to 1/2, `acos(2^(−1/n))` (90° for n = 0,
    /// where the lobe is 1 everywhere).
    pub half_width_deg: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct CosPowerCurves {
    pub phi_deg: Vec<f64>,
    pub curves: Vec<CosPowerCurve>,
}

fn cos_power(_: &mut Session, p: CosPower) -> Result<CosPowerCurves, Error> {
    let phi_deg = ladder(0.0, 90.0, p.step_deg);
    let curves =
        p.ns.iter()
            .map(|&n| CosPowerCurve {
                ns: n,
                values: phi_deg
                    .iter()
                    .map(|&f| lobe(f.to_radians().cos(), n))
                    .collect(),
                half_width_deg: if n > 0.0 {
                    0.5f64.powf(1.0 / n).acos().to_degrees()
                } else {
                    90.0
                },
            })
            .collect();
    Ok(CosPowerCurves { phi_deg, curves })
}

/// The parameters of `fresnel-curves`: the media, whether the light arrives from inside a
/// dielectric (index n into air, where total internal reflection happens), and the step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct FresnelCurves {
    pub media: Vec<Medium>,
    pub inside: bool,
    pub step_deg: f64,
}

impl Default for FresnelCurves {
    fn default() -> Self {
        FresnelCurves {
            media: vec![
                Medium::Glass,
                Medium::Water,
                Medium::Diamond,
                Medium::Gold,
                Medium::Silver,
                Medium::Aluminium,
            ],
            inside: false,
            step_deg: 1.0,
        }
    }
}

impl Params for FresnelCurves {
    fn spec() -> Kind {
        let names: Vec<&str> = Medium::ALL.iter().map(|m| m.name()).collect();
        object(vec![
            field("media", list(choice(&names), 8)),
            field("inside", Kind::Boolean),
            field("step_deg", step_spec()),
        ])
    }
}

/// One medium's W(θ): exact and by Schlick, as one number per angle (the value itself for a
/// dielectric, the luminance of the RGB reflectance for a metal), and the RGB values.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct FresnelCurve {
    pub name: String,
    pub metal: bool,
    /// Whether the light arrives from inside (dielectrics only; metals are always seen from air).
    pub inside: bool,
    pub exact: Vec<f64>,
    pub schlick: Vec<f64>,
    pub exact_rgb: Vec<[f64; 3]>,
    /// Dielectrics: the Brewster angle `atan(n₂/n₁)`, where the p-polarized reflection vanishes.
    pub brewster_deg: Option<f64>,
    /// From inside: the critical angle `asin(n₂/n₁)`, past which the reflection is total.
    pub critical_deg: Option<f64>,
}

/// W(θ) from 0° to 90° for every medium.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct FresnelCurveSet {
    pub theta_deg: Vec<f64>,
    pub media: Vec<FresnelCurve>,
}

fn fresnel_curves(_: &mut Session, p: FresnelCurves) -> Result<FresnelCurveSet, Error> {
    let theta_deg = ladder(0.0, 90.0, p.step_deg);
    let cosines: Vec<f64> = theta_deg.iter().map(|t| t.to_radians().cos()).collect();
    let mut media = Vec::new();
    for &m in &p.media {
        let Some((n, _)) = m.index() else {
            continue;
        };
        let metal = m.is_metal();
        let inside = p.inside && !metal;
        let (exact_rgb, exact, schlick_w): (Vec<[f64; 3]>, Vec<f64>, Vec<f64>) = if inside {
            let (n1, n2) = (n[0], 1.0);
            let e: Vec<f64> = cosines.iter().map(|&c| dielectric(c, n1, n2)).collect();
            (
                e.iter().map(|&x| [x; 3]).collect(),
                e,
                cosines.iter().map(|&c| schlick(c, n1, n2)).collect(),
            )
        } else {
            let rgb: Vec<[f64; 3]> = cosines.iter().map(|&c| m.reflectance(c)).collect();
            (
                rgb.clone(),
                rgb.iter().map(|&w| luminance(w)).collect(),
                cosines.iter().map(|&c| luminance(m.schlick(c))).collect(),
            )
        };
        let (n1, n2) = if inside { (n[0], 1.0) } else { (1.0, n[0]) };
        let brewster = (!metal).then(|| {
            let t = (n2 / n1).atan();
            debug_assert!(dielectric_polarized(t.cos(), n1, n2).1.abs() < 1e-9);
            t.to_degrees()
        });
        media.push(FresnelCurve {
            name: m.name().into(),
            metal,
            inside,
            exact,
            schlick: schlick_w,
            exact_rgb,
            brewster_deg: brewster,
            critical_deg: inside.then(|| (n2 / n1).asin().to_degrees()),
        });
    }
    Ok(FresnelCurveSet { theta_deg, media })
}
