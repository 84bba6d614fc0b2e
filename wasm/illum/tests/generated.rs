//! The front end's copy of the core's types and catalog is generated from the Rust types, never
//! written by hand: this test renders the TypeScript declarations (ts-rs) and the catalog listing
//! and fails when the files checked in under `web/src/engine/generated/` differ.
//! `ILLUM_WRITE_GENERATED=1 cargo test -p illum --test generated` rewrites them.

use illum::catalog::{self, catalog};
use illum::raster::{gouraud, phong, profile};
use illum::ray::accel::{compare, grid_trace, objects, octree, octree_view};
use illum::ray::{diagram, leaks, polygon, primary, shadow, side_view, sphere_precision, tree};
use illum::{image, light, measure, radiosity, raster, ray, scene, shading, spec};
use std::path::PathBuf;
use ts_rs::{Config, TS};

fn decl<T: TS>(cfg: &Config) -> String {
    format!("export {}", T::decl(cfg))
}

macro_rules! decls {
    ($cfg:expr; $($t:ty),* $(,)?) => {
        vec![$(decl::<$t>($cfg)),*]
    };
}

fn typescript() -> String {
    let cfg = Config::new().with_large_int("number");
    let cfg = &cfg;
    let parts = decls![cfg;
        spec::Kind, spec::Field, spec::Variant,
        shading::Rgb, shading::Material, shading::Specular, shading::Medium, shading::Checker,
        shading::ShadeWork,
        light::Light, light::Attenuation, light::Sampling,
        raster::Camera, raster::Shading, raster::Options, raster::Stats,
        gouraud::Vertex, gouraud::Evaluation, gouraud::Pixel, gouraud::EdgeTerms,
        gouraud::PixelTerms, gouraud::ScanlineTerms, gouraud::Trace, gouraud::Gouraud,
        phong::NormalVertex, phong::NormalPixel, phong::NormalScanline,
        profile::Kink, profile::Profile,
        scene::Skipped, scene::Scene, scene::Object, scene::Normals, scene::Fog,
        scene::polygon::MeshKind, scene::polygon::Framing, scene::polygon::PolygonMaterial,
        scene::polygon::Illumination,
        scene::polygon::PolygonScene,
        scene::lambert_sphere::LambertSphere, scene::lambert_sphere::LambertWork,
        scene::lambert_sphere::LambertStats,
        image::Rows, image::Tone,
        measure::Point, measure::Curve, measure::Metric,
        catalog::Screen, catalog::CacheUse, catalog::ExperimentStep, catalog::ExperimentInfo,
        catalog::EntryInfo, catalog::Listing, catalog::PolygonStats, catalog::ShadingCompare,
        catalog::MethodStats, catalog::CompareStats, catalog::SceneFile, catalog::SceneFileStats,
        catalog::GouraudRequest, catalog::NormalsRequest, catalog::ProfileRequest,
        catalog::LambertLight, catalog::HighlightLight, catalog::LightAnswer,
        catalog::TessellationRequest, catalog::MeshData,
        ray::Counts, ray::TraceOptions, ray::TraceWork, primary::Supersampling,
        ray::world::Normalised, shadow::Feeler,
        tree::RayKind, tree::NodeHit, tree::LightSeen, tree::Stopped, tree::RayNode,
        tree::AlgorithmStep,
        side_view::SideView, side_view::SideShape, side_view::SideLight, side_view::SideRay,
        side_view::SideFeeler,
        diagram::DiagramSlide, diagram::DiagramRequest, diagram::DiagramShape,
        diagram::Occluded, diagram::DiagramHit, diagram::Diagram,
        polygon::FillRule, polygon::Step,
        leaks::LeakMesh, leaks::Precision, leaks::LeakParams, leaks::Crossings, leaks::FailedRay,
        leaks::LeakReport,
        sphere_precision::PrecisionParams, sphere_precision::MethodError,
        sphere_precision::PrecisionPoint,
        catalog::RayTrace, catalog::RayTraceStats, catalog::GlobalIllumination,
        catalog::GlobalWork, catalog::GlobalStats, catalog::RayTreeRequest,
        catalog::RayTreeAnswer, catalog::LightDrag, catalog::LightMoved,
        catalog::SurfaceKind, catalog::Surfaces, catalog::SurfacesStats,
        catalog::PolyhedronKind, catalog::PolyhedronScene, catalog::PolyhedronStats,
        catalog::PrecisionImage, catalog::PrecisionWork, catalog::PrecisionStats,
        catalog::InsideOutsideRequest, catalog::InsideOutside, catalog::LeakView,
        ray::accel::Structure, ray::accel::Choice, catalog::Pick, catalog::Raycast,
        catalog::RaycastWork, catalog::RaycastStats, catalog::AccelCompare,
        compare::Method, compare::MethodFigures, compare::CompareFigures,
        grid_trace::GridCase, grid_trace::GridTraversalRequest, grid_trace::GridFace,
        grid_trace::TrialPlane, grid_trace::GridStep, grid_trace::GridTraversal,
        octree_view::OctreeViewRequest, octree::OctNode, octree::OctreeStats,
        objects::Octahedron, octree_view::LeafVisit, octree_view::ViewHit,
        octree_view::OctreeView,
        radiosity::SolverKind, radiosity::form_factor::nusselt::Nusselt,
        radiosity::form_factor::hemicube::HemicubeStats,
        catalog::Problem, catalog::RadiosityScene, catalog::FormFactorKind, catalog::Orbit,
        catalog::Interpolation, catalog::Shown, catalog::RadiosityView,
        catalog::RadiositySceneStats, catalog::SolveRequest, catalog::SolveProgress,
        catalog::SolveSummary, catalog::StepRecord, catalog::StepsTrace,
        catalog::ConvergencePoint, catalog::HemicubeRequest, catalog::HemicubeStatsView,
        catalog::FormFactorShare, catalog::MatrixRequest, catalog::MatrixStats,
        catalog::FormFactorRequest, catalog::PlacedPatch, catalog::FormFactorAnswer,
        catalog::MethodResult, catalog::PairGeometry, catalog::Polyline, catalog::PickRequest,
        catalog::PickAnswer, catalog::LinksRequest, catalog::LinksAnswer, catalog::LinkLine,
    ];
    let mut out = String::from(
        "// Generated from the Rust types of the core by `cargo test -p illum --test generated`\n\
         // (ILLUM_WRITE_GENERATED=1 to rewrite). Do not edit: change the Rust type instead.\n\n",
    );
    for p in parts {
        out += &p;
        out += "\n\n";
    }
    out.trim_end().to_string() + "\n"
}

fn listing() -> String {
    serde_json::to_string_pretty(&catalog().listing()).unwrap() + "\n"
}

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../web/src/engine/generated")
}

fn check(name: &str, want: String) {
    let path = dir().join(name);
    if std::env::var_os("ILLUM_WRITE_GENERATED").is_some() {
        std::fs::create_dir_all(dir()).unwrap();
        std::fs::write(&path, &want).unwrap();
        return;
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "{} is not current: run `ILLUM_WRITE_GENERATED=1 cargo test -p illum --test generated` in wasm/",
        path.display()
    );
}

#[test]
fn typescript_types_are_current() {
    check("core.ts", typescript());
}

#[test]
fn catalog_listing_is_current() {
    check("catalog.json", listing());
}
