//! The sphere scenes of the illumination slides, each a preset of [`crate::scene::spheres`]: the
//! row of diffuse coefficients, the dull and the shiny highlight, the table of `k_s` against
//! `n_s`, the Fresnel coefficient W(θ) against a constant `k_s`, Phong against Blinn with the
//! fitted exponent, and the vectors of the specular terms at a point; with the queries that place
//! a light under the pointer and fit the Blinn exponent.

use super::super::scenes::stats_value;
use super::super::traces::LightAnswer;
use super::super::{Rendered, SceneEntry, Screen, Session, TraceEntry};
use crate::diagram::{vectors, Label};
use crate::error::Error;
use crate::image::{check_size, Tone};
use crate::light::Light;
use crate::measure::compare::compare_frames;
use crate::scene::spheres::{normal_at, view, Ball, BallStats, Spheres};
use crate::shading::fit::{blinn_for_phong, Fit};
use crate::shading::MAX_EXPONENT;
use crate::shading::{halfway, reflect, Lighting, Material, Medium, Passes, Rgb, Specular};
use crate::spec::{choice, direction, field, integer, list, number, object, Kind, Params};
use glam::DVec3;
use serde::{Deserialize, Serialize};

pub(super) fn scenes() -> Vec<SceneEntry> {
    vec![
        SceneEntry::new::<DiffuseRow>(
            "diffuse-row",
            "a row of spheres with increasing k_d (0, 0.2, …, 1) and I_a = 0, one image each",
            &["sphere", "…"],
            false,
            diffuse_row,
        ),
        SceneEntry::new::<Highlight>(
            "highlight",
            "a dull and a shiny sphere: the specular term k_s·I_l·cos^n_s φ with a small and a large n_s",
            &["dull", "shiny"],
            false,
            highlight,
        ),
        SceneEntry::new::<SpecularTable>(
            "specular-table",
            "the table of spheres k_s × n_s (rows k_s, columns n_s) of slide \"Specular Reflection Results\"",
            &["sphere", "…"],
            false,
            specular_table,
        ),
        SceneEntry::new::<FresnelSphere>(
            "fresnel-sphere",
            "a sphere whose specular coefficient is the Fresnel reflectance W(θ) of a medium, beside one with the constant k_s = W(0°)",
            &["W(θ)", "constant k_s"],
            false,
            fresnel_sphere,
        ),
        SceneEntry::new::<PhongBlinn>(
            "phong-blinn",
            "one sphere with Phong's (V·R)^n and with Blinn's (N·H)^n', and their difference; n' fitted, 4n, n or given",
            &["phong", "blinn", "difference"],
            false,
            phong_blinn,
        ),
        SceneEntry::new::<SpecularVectors>(
            "specular-vectors",
            "the vectors N, L, R, V, H at a point of the phong-blinn sphere, drawn, with each term's value",
            &["diagram"],
            false,
            specular_vectors,
        ),
    ]
}

pub(super) fn traces() -> Vec<TraceEntry> {
    vec![
        TraceEntry::new::<SphereLight, _>(
            "sphere-light",
            "query: the light that makes a sphere scene's point under a pixel brightest (L = N) or puts its highlight there (L = 2(N·V)N − V)",
            sphere_light,
        ),
        TraceEntry::new::<BlinnFitRequest, _>(
            "blinn-fit",
            "query: the Blinn exponent n' whose (N·H)^n' best matches Phong's (V·R)^n on the sphere, with its RMSE and that of the classic 4n",
            blinn_fit,
        ),
    ]
}

/// The light of the sphere scenes: the ambient intensity `I_a` and one directional light of
/// intensity `I_l` from `direction` (towards the light; any non-zero length).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct SphereLighting {
    pub ia: f64,
    pub il: f64,
    pub direction: [f64; 3],
}

/// Largest accepted `I_a` and `I_l` of the sphere scenes: a few times white, to show clipping.
pub const MAX_INTENSITY: f64 = 4.0;

impl Default for SphereLighting {
    fn default() -> Self {
        SphereLighting {
            ia: 1.0,
            il: 1.0,
            direction: [-0.45, 0.55, 0.75],
        }
    }
}

impl SphereLighting {
    pub fn spec() -> Kind {
        object(vec![
            field("ia", number(0.0, MAX_INTENSITY)),
            field("il", number(0.0, MAX_INTENSITY)),
            field("direction", direction(1e6)),
        ])
    }

    fn spheres(&self, balls: Vec<Ball>, tone: Tone) -> Spheres {
        Spheres {
            ambient: Rgb::grey(self.ia),
            lights: vec![Light::Directional {
                direction: self.direction,
                intensity: Rgb::grey(self.il),
            }],
            balls,
            tone,
        }
    }
}

fn tone_spec() -> Kind {
    choice(&["clamp", "reinhard"])
}

fn model_spec() -> Kind {
    choice(&["blinn", "phong"])
}

fn material(ka: f64, kd: f64, ks: f64, ns: f64) -> Material {
    Material {
        ka: Rgb::grey(ka),
        kd: Rgb::grey(kd),
        ks: Rgb::grey(ks),
        ns,
        ..Material::default()
    }
}

fn non_empty(name: &str, v: &[f64]) -> Result<(), Error> {
    if v.is_empty() {
        return Err(Error::param(name, "give at least one value"));
    }
    Ok(())
}

/// What a sphere scene's images show: per sphere, in the order of the images.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SpheresStats {
    pub spheres: Vec<BallStats>,
    /// Clipped pixels over all images.
    pub clipped_pixels: u64,
    pub tone: Tone,
    /// Rows and columns of a table (a row: 1 × the number of spheres).
    pub rows: u32,
    pub columns: u32,
}

fn render_set(s: &Spheres, screen: &Screen, rows: u32) -> Result<Rendered, Error> {
    check_size(screen.width, screen.height)?;
    let shaded = s.render_all(screen.width, screen.height)?;
    let spheres: Vec<BallStats> = shaded.iter().map(|b| b.stats.clone()).collect();
    let n = spheres.len() as u32;
    Ok(Rendered {
        images: shaded.into_iter().map(|b| b.image).collect(),
        stats: stats_value(&SpheresStats {
            clipped_pixels: spheres.iter().map(|b| b.clipped_pixels).sum(),
            spheres,
            tone: s.tone,
            rows,
            columns: n / rows.max(1),
        })?,
    })
}

/// The parameters of `diffuse-row`: one sphere per `k_d`, no specular term, `I_a = 0` by default
/// (slide "Diffuse Reflection Coefficient").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct DiffuseRow {
    pub kd: Vec<f64>,
    pub ka: f64,
    pub lighting: SphereLighting,
    pub tone: Tone,
}

impl Default for DiffuseRow {
    fn default() -> Self {
        DiffuseRow {
            kd: vec![0.0, 0.2, 0.4, 0.6, 0.8, 1.0],
            ka: 0.2,
            lighting: SphereLighting {
                ia: 0.0,
                il: 1.0,
                direction: [-0.5, 0.55, 0.7],
            },
            tone: Tone::Clamp,
        }
    }
}

impl Params for DiffuseRow {
    fn spec() -> Kind {
        object(vec![
            field("kd", list(number(0.0, 1.0), 12)),
            field("ka", number(0.0, 1.0)),
            field("lighting", SphereLighting::spec()),
            field("tone", tone_spec()),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        non_empty("kd", &self.kd)
    }
}

fn diffuse_row(_: &mut Session, p: DiffuseRow, screen: &Screen) -> Result<Rendered, Error> {
    let balls =
        p.kd.iter()
            .map(|&kd| Ball {
                material: material(p.ka, kd, 0.0, 1.0),
                specular: Specular::Blinn,
            })
            .collect();
    render_set(&p.lighting.spheres(balls, p.tone), screen, 1)
}

/// The parameters of `highlight`: a dull and a shiny sphere of the same material but for `n_s`
/// (slides "Specular Highlights" to "Specular Reflection Coefficient"); `specular_term: false`
/// shows them with the diffuse model alone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Highlight {
    pub dull_ns: f64,
    pub shiny_ns: f64,
    pub ka: f64,
    pub kd: f64,
    pub ks: f64,
    pub specular_term: bool,
    pub model: Specular,
    pub lighting: SphereLighting,
    pub tone: Tone,
}

impl Default for Highlight {
    fn default() -> Self {
        Highlight {
            dull_ns: 4.0,
            shiny_ns: 250.0,
            ka: 0.1,
            kd: 0.45,
            ks: 0.5,
            specular_term: true,
            model: Specular::Phong,
            lighting: SphereLighting::default(),
            tone: Tone::Clamp,
        }
    }
}

impl Params for Highlight {
    fn spec() -> Kind {
        object(vec![
            field("dull_ns", number(0.0, MAX_EXPONENT)),
            field("shiny_ns", number(0.0, MAX_EXPONENT)),
            field("ka", number(0.0, 1.0)),
            field("kd", number(0.0, 1.0)),
            field("ks", number(0.0, 1.0)),
            field("specular_term", Kind::Boolean),
            field("model", model_spec()),
            field("lighting", SphereLighting::spec()),
            field("tone", tone_spec()),
        ])
    }
}

fn highlight(_: &mut Session, p: Highlight, screen: &Screen) -> Result<Rendered, Error> {
    let ks = if p.specular_term { p.ks } else { 0.0 };
    let balls = [p.dull_ns, p.shiny_ns]
        .into_iter()
        .map(|ns| Ball {
            material: material(p.ka, p.kd, ks, ns),
            specular: p.model,
        })
        .collect();
    render_set(&p.lighting.spheres(balls, p.tone), screen, 1)
}

/// The parameters of `specular-table`: one sphere per `k_s` (rows) and `n_s` (columns).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct SpecularTable {
    pub ks: Vec<f64>,
    pub ns: Vec<f64>,
    pub ka: f64,
    pub kd: f64,
    pub model: Specular,
    pub lighting: SphereLighting,
    pub tone: Tone,
}

impl Default for SpecularTable {
    fn default() -> Self {
        SpecularTable {
            ks: vec![0.5, 0.3, 0.1],
            ns: vec![8.0, 16.0, 32.0, 64.0, 128.0],
            ka: 0.1,
            kd: 0.35,
            model: Specular::Phong,
            lighting: SphereLighting::default(),
            tone: Tone::Clamp,
        }
    }
}

impl Params for SpecularTable {
    fn spec() -> Kind {
        object(vec![
            field("ks", list(number(0.0, 1.0), 6)),
            field("ns", list(number(0.0, MAX_EXPONENT), 8)),
            field("ka", number(0.0, 1.0)),
            field("kd", number(0.0, 1.0)),
            field("model", model_spec()),
            field("lighting", SphereLighting::spec()),
            field("tone", tone_spec()),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        non_empty("ks", &self.ks)?;
        non_empty("ns", &self.ns)
    }
}

fn specular_table(_: &mut Session, p: SpecularTable, screen: &Screen) -> Result<Rendered, Error> {
    let balls =
        p.ks.iter()
            .flat_map(|&ks| p.ns.iter().map(move |&ns| (ks, ns)))
            .map(|(ks, ns)| Ball {
                material: material(p.ka, p.kd, ks, ns),
                specular: p.model,
            })
            .collect();
    render_set(
        &p.lighting.spheres(balls, p.tone),
        screen,
        p.ks.len() as u32,
    )
}

/// The parameters of `fresnel-sphere`: the medium whose W(θ) is the specular coefficient, beside
/// the same sphere with the constant `k_s = W(0°)` (Phong's term; slide "Fresnel Specular
/// Reflection Coefficient"). The default light comes from behind and to the side, so the
/// highlight falls where the light arrives at a flat angle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct FresnelSphere {
    pub medium: Medium,
    pub ns: f64,
    pub ka: f64,
    pub kd: f64,
    pub lighting: SphereLighting,
    pub tone: Tone,
}

impl Default for FresnelSphere {
    fn default() -> Self {
        FresnelSphere {
            medium: Medium::Glass,
            ns: 20.0,
            ka: 0.1,
            kd: 0.2,
            lighting: SphereLighting {
                ia: 1.0,
                il: 2.0,
                direction: [-0.55, 0.25, -0.8],
            },
            tone: Tone::Clamp,
        }
    }
}

fn media() -> Vec<&'static str> {
    Medium::ALL.iter().map(|m| m.name()).collect()
}

impl Params for FresnelSphere {
    fn spec() -> Kind {
        object(vec![
            field("medium", choice(&media())),
            field("ns", number(0.0, MAX_EXPONENT)),
            field("ka", number(0.0, 1.0)),
            field("kd", number(0.0, 1.0)),
            field("lighting", SphereLighting::spec()),
            field("tone", tone_spec()),
        ])
    }
}

fn fresnel_sphere(_: &mut Session, p: FresnelSphere, screen: &Screen) -> Result<Rendered, Error> {
    let w = Material {
        fresnel: p.medium,
        // Ignored where W(θ) replaces it.
        ks: Rgb::grey(1.0),
        ..material(p.ka, p.kd, 0.0, p.ns)
    };
    let constant = Material {
        ks: Rgb(p.medium.reflectance(1.0f64)),
        ..material(p.ka, p.kd, 0.0, p.ns)
    };
    let balls = [w, constant]
        .into_iter()
        .map(|material| Ball {
            material,
            specular: Specular::Phong,
        })
        .collect();
    render_set(&p.lighting.spheres(balls, p.tone), screen, 1)
}

/// How `phong-blinn` picks the Blinn exponent n': fitted to Phong's n by the core
/// ([`blinn_for_phong`]), the classic `4n`, the same `n`, or `blinn_ns` as given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum BlinnExponent {
    #[default]
    Fitted,
    Classic,
    Same,
    Custom,
}

/// The parameters of `phong-blinn` (slides "Simple Specular Reflection" and "Simplified Specular
/// Reflection"): Phong's exponent `ns`, how the Blinn exponent is chosen, the material, the light,
/// and the gain of the difference image.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct PhongBlinn {
    pub ns: f64,
    pub blinn: BlinnExponent,
    pub blinn_ns: f64,
    pub ka: f64,
    pub kd: f64,
    pub ks: f64,
    pub lighting: SphereLighting,
    pub gain: f64,
    pub tone: Tone,
}

impl Default for PhongBlinn {
    fn default() -> Self {
        PhongBlinn {
            ns: 20.0,
            blinn: BlinnExponent::Fitted,
            blinn_ns: 80.0,
            ka: 0.1,
            kd: 0.35,
            ks: 0.6,
            lighting: SphereLighting {
                direction: [-0.6, 0.45, 0.65],
                ..SphereLighting::default()
            },
            gain: 4.0,
            tone: Tone::Clamp,
        }
    }
}

impl Params for PhongBlinn {
    fn spec() -> Kind {
        object(vec![
            field("ns", number(0.0, MAX_EXPONENT)),
            field("blinn", choice(&["fitted", "classic", "same", "custom"])),
            field("blinn_ns", number(0.0, MAX_EXPONENT)),
            field("ka", number(0.0, 1.0)),
            field("kd", number(0.0, 1.0)),
            field("ks", number(0.0, 1.0)),
            field("lighting", SphereLighting::spec()),
            field("gain", number(0.0, 1000.0)),
            field("tone", tone_spec()),
        ])
    }
}

/// Samples per side of the disc the Blinn fit compares the lobes on.
const FIT_GRID: u32 = 48;

impl PhongBlinn {
    /// The fit for this Phong exponent and light, kept in the session while only the material or
    /// the choice changes.
    fn fit(&self, session: &mut Session) -> Result<Fit, Error> {
        let key = format!("blinn-fit:{}:{:?}", self.ns, self.lighting.direction);
        let (ns, l) = (self.ns, DVec3::from(self.lighting.direction));
        Ok(*session.cached(&key, || Ok(blinn_for_phong(ns, l, view(), FIT_GRID)))?)
    }

    /// The Blinn exponent n' in effect, and the fit.
    fn blinn_ns(&self, session: &mut Session) -> Result<(f64, Fit), Error> {
        let fit = self.fit(session)?;
        let n = match self.blinn {
            BlinnExponent::Fitted => fit.blinn_ns,
            BlinnExponent::Classic => fit.classic_ns,
            BlinnExponent::Same => self.ns,
            BlinnExponent::Custom => self.blinn_ns,
        };
        Ok((n, fit))
    }

    fn balls(&self, blinn_ns: f64) -> Vec<Ball> {
        vec![
            Ball {
                material: material(self.ka, self.kd, self.ks, self.ns),
                specular: Specular::Phong,
            },
            Ball {
                material: material(self.ka, self.kd, self.ks, blinn_ns),
                specular: Specular::Blinn,
            },
        ]
    }
}

/// What `phong-blinn` shows.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct PhongBlinnStats {
    pub phong_ns: f64,
    pub blinn_ns: f64,
    pub blinn: BlinnExponent,
    pub fit: Fit,
    /// Phong's sphere, then Blinn's.
    pub spheres: Vec<BallStats>,
    /// Blinn's image against Phong's, over the sphere: RMSE and largest difference (of any
    /// channel).
    pub rmse: f64,
    pub max_difference: f64,
    pub tone: Tone,
}

fn phong_blinn(session: &mut Session, p: PhongBlinn, screen: &Screen) -> Result<Rendered, Error> {
    check_size(screen.width, screen.height)?;
    let (blinn_ns, fit) = p.blinn_ns(session)?;
    let s = p.lighting.spheres(p.balls(blinn_ns), p.tone);
    let mut shaded = s.render_all(screen.width, screen.height)?.into_iter();
    let (phong, blinn) = (shaded.next().unwrap(), shaded.next().unwrap());
    let max_difference = phong
        .frame
        .intensities
        .iter()
        .zip(&blinn.frame.intensities)
        .map(|(a, b)| (*a - *b).abs().max_element() as f64)
        .fold(0.0, f64::max);
    let spheres = vec![phong.stats.clone(), blinn.stats.clone()];
    let c = compare_frames(blinn.frame, phong.frame);
    Ok(Rendered {
        images: vec![phong.image, blinn.image, c.difference_image(p.gain as f32)],
        stats: stats_value(&PhongBlinnStats {
            phong_ns: p.ns,
            blinn_ns,
            blinn: p.blinn,
            fit,
            spheres,
            rmse: c.rmse,
            max_difference,
            tone: p.tone,
        })?,
    })
}

/// The parameters of `specular-vectors`: the `phong-blinn` scene and a pixel `(x, y)` of its
/// sphere images, drawn `side × side`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct SpecularVectors {
    pub scene: PhongBlinn,
    pub side: u32,
    pub x: f64,
    pub y: f64,
}

impl Default for SpecularVectors {
    fn default() -> Self {
        SpecularVectors {
            scene: PhongBlinn::default(),
            side: 256,
            x: 100.0,
            y: 100.0,
        }
    }
}

impl Params for SpecularVectors {
    fn spec() -> Kind {
        let side = crate::image::MAX_SIDE as u64;
        object(vec![
            field("scene", PhongBlinn::spec()),
            field("side", integer(1, side)),
            field("x", number(-1e6, 1e6)),
            field("y", number(-1e6, 1e6)),
        ])
    }
}

/// The vectors and terms at the pixel, in f64.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct VectorStats {
    /// Whether the pixel shows the sphere (otherwise only `labels` and the exponents are set).
    pub hit: bool,
    pub point: Option<[f64; 3]>,
    pub n: Option<[f64; 3]>,
    pub l: Option<[f64; 3]>,
    pub v: Option<[f64; 3]>,
    pub r: Option<[f64; 3]>,
    /// `None` where `L = −V`.
    pub h: Option<[f64; 3]>,
    pub n_dot_l: Option<f64>,
    pub v_dot_r: Option<f64>,
    pub n_dot_h: Option<f64>,
    /// φ, the angle between V and R, and the angle between N and H, in degrees.
    pub phi_deg: Option<f64>,
    pub half_deg: Option<f64>,
    /// The terms at the point: `k_a·I_a`, `k_d·I_l·(N·L)`, Phong's `k_s·I_l·(V·R)^n` and Blinn's
    /// `k_s·I_l·(N·H)^n'`.
    pub ambient: Option<f64>,
    pub diffuse: Option<f64>,
    pub phong: Option<f64>,
    pub blinn: Option<f64>,
    pub phong_ns: f64,
    pub blinn_ns: f64,
    pub labels: Vec<Label>,
}

fn angle_deg(a: DVec3, b: DVec3) -> f64 {
    a.dot(b).clamp(-1.0, 1.0).acos().to_degrees()
}

fn specular_vectors(
    session: &mut Session,
    p: SpecularVectors,
    screen: &Screen,
) -> Result<Rendered, Error> {
    let (blinn_ns, _) = p.scene.blinn_ns(session)?;
    let lit = |model| {
        Lighting::<DVec3>::new(
            Rgb::grey(p.scene.lighting.ia),
            &[Light::Directional {
                direction: p.scene.lighting.direction,
                intensity: Rgb::grey(p.scene.lighting.il),
            }],
            model,
            Passes::default(),
        )
    };
    let mut stats = VectorStats {
        hit: false,
        point: None,
        n: None,
        l: None,
        v: None,
        r: None,
        h: None,
        n_dot_l: None,
        v_dot_r: None,
        n_dot_h: None,
        phi_deg: None,
        half_deg: None,
        ambient: None,
        diffuse: None,
        phong: None,
        blinn: None,
        phong_ns: p.scene.ns,
        blinn_ns,
        labels: Vec::new(),
    };
    let Some(n) = normal_at(p.side, p.side, p.x, p.y) else {
        let (image, labels) = crate::diagram::Figure::new(screen.width, screen.height)?.finish();
        stats.labels = labels;
        return Ok(Rendered {
            images: vec![image],
            stats: stats_value(&stats)?,
        });
    };
    let l = DVec3::from(p.scene.lighting.direction).normalize_or_zero();
    let v = view();
    let r = reflect(l, n);
    let h = halfway(l, v);
    let eye = DVec3::new(0.0, 0.0, 1e12);
    let [phong, blinn] = [p.scene.balls(blinn_ns)[0], p.scene.balls(blinn_ns)[1]];
    let tp = lit(Specular::Phong).terms(&phong.material.coefficients(), n, n, eye);
    let tb = lit(Specular::Blinn).terms(&blinn.material.coefficients(), n, n, eye);
    let (image, labels) = vectors::draw(
        screen.width,
        screen.height,
        &vectors::Vectors { n, l, r, v, h },
    )?;
    let arr = |a: DVec3| Some(a.to_array());
    stats = VectorStats {
        hit: true,
        point: arr(n),
        n: arr(n),
        l: arr(l),
        v: arr(v),
        r: arr(r),
        h: h.map(|h| h.to_array()),
        n_dot_l: Some(n.dot(l)),
        v_dot_r: Some(v.dot(r)),
        n_dot_h: h.map(|h| n.dot(h)),
        phi_deg: Some(angle_deg(v, r)),
        half_deg: h.map(|h| angle_deg(n, h)),
        ambient: Some(tp.ambient.x),
        diffuse: Some(tp.diffuse.x),
        phong: Some(tp.specular.x),
        blinn: Some(tb.specular.x),
        labels,
        ..stats
    };
    Ok(Rendered {
        images: vec![image],
        stats: stats_value(&stats)?,
    })
}

/// What a pointer on a sphere image asks the light for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Aim {
    /// The point under the pointer becomes the brightest diffuse point: `L = N` (off the sphere
    /// the light tilts past the horizon, as for the lambert sphere).
    #[default]
    Brightest,
    /// The highlight lands under the pointer: `L = 2(N·V)N − V`; off the sphere nothing changes.
    Highlight,
}

/// The parameters of the `sphere-light` query: a pixel of a sphere image and what to aim at.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct SphereLight {
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
    pub aim: Aim,
}

impl Default for SphereLight {
    fn default() -> Self {
        SphereLight {
            width: 256,
            height: 256,
            x: 128.0,
            y: 128.0,
            aim: Aim::Brightest,
        }
    }
}

impl Params for SphereLight {
    fn spec() -> Kind {
        let mut fields = super::super::traces::pixel_fields();
        fields.push(field("aim", choice(&["brightest", "highlight"])));
        object(fields)
    }
}

fn sphere_light(_: &mut Session, p: SphereLight) -> Result<LightAnswer, Error> {
    let n = normal_at(p.width, p.height, p.x, p.y);
    let light = match p.aim {
        Aim::Brightest => Some(crate::scene::lambert_sphere::light_at(
            p.width, p.height, p.x, p.y,
        )),
        Aim::Highlight => n.map(|n| reflect(view(), n).to_array()),
    };
    Ok(LightAnswer {
        hit: light.is_some(),
        light,
        point: n.map(|n| n.to_array()),
        normal: n.map(|n| n.to_array()),
    })
}

/// The parameters of the `blinn-fit` query: Phong's exponent and the light (the viewer along +z,
/// as on the sphere images).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct BlinnFitRequest {
    pub ns: f64,
    pub light: [f64; 3],
    pub grid: u32,
}

impl Default for BlinnFitRequest {
    fn default() -> Self {
        let p = PhongBlinn::default();
        BlinnFitRequest {
            ns: p.ns,
            light: p.lighting.direction,
            grid: FIT_GRID,
        }
    }
}

impl Params for BlinnFitRequest {
    fn spec() -> Kind {
        object(vec![
            field("ns", number(0.0, MAX_EXPONENT)),
            field("light", direction(1e6)),
            field("grid", integer(1, 512)),
        ])
    }
}

fn blinn_fit(_: &mut Session, p: BlinnFitRequest) -> Result<Fit, Error> {
    Ok(blinn_for_phong(p.ns, DVec3::from(p.light), view(), p.grid))
}
