//! The catalog entries of the illumination-model slides ("Illumination Models and Surface
//! Rendering Methods" to "Diffuse and Specular Reflection"): the teapot with each term and
//! shading method switchable, the ambient-only scene, the incidence figure and its cos θ curve,
//! the rows and tables of spheres, the cos^n φ and W(θ) curves, Phong against Blinn with the
//! fitted exponent and the vectors at a point, and the build-up of the full model under several
//! lights. Where intensities exceed 1 every image says how it is shown (`tone`) and counts the
//! clipped pixels.

mod curves;
mod spheres;
mod teapot;

pub use curves::{
    AngleAnswer, AngleRequest, CosPower, CosPowerCurve, CosPowerCurves, CurvePoint, FresnelCurve,
    FresnelCurveSet, FresnelCurves, IncidenceScene, IncidenceStats, LambertCurve,
    LambertCurveRequest,
};
pub use spheres::{
    Aim, BlinnExponent, BlinnFitRequest, DiffuseRow, FresnelSphere, Highlight, PhongBlinn,
    PhongBlinnStats, SpecularTable, SpecularVectors, SphereLight, SphereLighting, SpheresStats,
    VectorStats,
};
pub use teapot::{
    AmbientObject, AmbientScene, AmbientStats, BuildUp, BuildUpStats, BuildUpWork, TeapotTerms,
    TermsStats, ToneWork,
};

use super::{SceneEntry, TraceEntry};

pub(super) fn scenes() -> Vec<SceneEntry> {
    let mut out = teapot::scenes();
    out.extend(curves::scenes());
    out.extend(spheres::scenes());
    out
}

pub(super) fn traces() -> Vec<TraceEntry> {
    let mut out = curves::traces();
    out.extend(spheres::traces());
    out
}
