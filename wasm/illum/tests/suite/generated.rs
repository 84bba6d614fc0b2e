//! The front end's copy of the core's types and catalog is generated from the Rust types, never
//! written by hand: this test renders the TypeScript declarations (ts-rs) and the catalog listing
//! and fails when the files checked in under `web/src/engine/generated/` differ.
//! `ILLUM_WRITE_GENERATED=1 cargo test -p illum --test suite generated` rewrites them.

use illum::catalog::{self, catalog};
use illum::raster::{gouraud, phong, profile};
use illum::ray::accel::{compare, grid_trace, objects, octree, octree_view};
use illum::ray::{leaks, polygon, primary, shadow, side_view, sphere_precision, tree};
use illum::{
    diagram, image, light, measure, radiosity, raster, ray, scene, shading, spec, texture,
};
use std::path::PathBuf;
use ts_rs::{Config, TS};

fn decl<T: TS>(cfg: &Config) -> String {
    format!("export {}", T::decl(cfg))
}

/// Declarations of `T` and of every type it depends on that is not declared yet (by name).
struct Closure<'a> {
    cfg: &'a Config,
    seen: std::collections::HashSet<String>,
    out: Vec<String>,
}

impl ts_rs::TypeVisitor for Closure<'_> {
    fn visit<T: TS + 'static + ?Sized>(&mut self) {
        if T::output_path().is_none() {
            // Not a declared type (a number, an array, an option): its parts may be.
            T::visit_generics(self);
            T::visit_dependencies(self);
            return;
        }
        if !self.seen.insert(T::ident(self.cfg)) {
            return;
        }
        self.out.push(format!("export {}", T::decl(self.cfg)));
        T::visit_dependencies(self);
    }
}

macro_rules! closure {
    ($closure:expr; $($t:ty),* $(,)?) => {
        $(ts_rs::TypeVisitor::visit::<$t>($closure);)*
    };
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
        shading::Rgb, shading::Material, shading::Specular, shading::Medium, shading::ShadeWork,
        shading::fit::Fit, light::Light, light::Attenuation, light::Sampling, diagram::Label,
        scene::spheres::BallStats,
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
        ray::diagram::DiagramSlide, ray::diagram::DiagramRequest, ray::diagram::DiagramShape,
        ray::diagram::Occluded, ray::diagram::DiagramHit, ray::diagram::Diagram,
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
        catalog::TeapotTerms, catalog::ToneWork, catalog::TermsStats, catalog::BuildUp,
        catalog::BuildUpWork, catalog::BuildUpStats, catalog::AmbientScene, catalog::AmbientObject,
        catalog::AmbientStats, catalog::IncidenceScene, catalog::IncidenceStats,
        catalog::AngleRequest, catalog::AngleAnswer, catalog::LambertCurveRequest,
        catalog::CurvePoint, catalog::LambertCurve, catalog::CosPower, catalog::CosPowerCurve,
        catalog::CosPowerCurves, catalog::FresnelCurves, catalog::FresnelCurve,
        catalog::FresnelCurveSet, catalog::SphereLighting, catalog::SpheresStats,
        catalog::DiffuseRow, catalog::Highlight, catalog::SpecularTable, catalog::FresnelSphere,
        catalog::BlinnExponent, catalog::PhongBlinn, catalog::PhongBlinnStats,
        catalog::SpecularVectors, catalog::VectorStats, catalog::Aim, catalog::SphereLight,
        catalog::BlinnFitRequest,
        // Surface detail: the mapping scenes' parameters and what the bump slides read back.
        scene::mapping::MappingObject, scene::mapping::Orbit, scene::mapping::LightAngles,
        scene::detail::ImageSource, scene::detail::TextureSpec, scene::detail::SolidSpec,
        scene::detail::BumpSpec, scene::detail::BumpRepairs, scene::detail::ShadowMethod, scene::detail::EnvironmentSource,
        scene::detail::MapKind, scene::detail::EnvironmentSpec, scene::detail::Layer,
        scene::detail::DisplacementSpec, scene::detail::SceneMaterial,
        texture::TextureSurface, texture::Wrap, texture::solid::Solid, texture::solid::Wood,
        texture::solid::Marble, texture::solid::Foam, texture::environment::Sky,
        texture::environment::Room, texture::Method,
        texture::bump::Differences, texture::bump::Scheme, texture::bump::BumpStep,
        texture::bump_fd::WaveField,
        raster::Interpolation, raster::DetailWork,
        catalog::MappingScene, catalog::TexturedWork, catalog::MappingStats,
        catalog::BumpProbe, catalog::BumpAnswer, catalog::BumpSphere,
        catalog::DisplacementCompare, catalog::DisplacementStats, catalog::SideStats,
        catalog::BumpRepresentation, catalog::RepresentationProbe,
        catalog::RepresentationAnswer, catalog::RepresentationStats,
    ];
    // The mapping entries (slides 97–132), each with the types it is made of.
    let named = |d: &String| d.split_whitespace().nth(2).map(str::to_string);
    let mut closure = Closure {
        cfg,
        seen: parts.iter().filter_map(named).collect(),
        out: Vec::new(),
    };
    closure!(&mut closure;
        catalog::MappingScene, catalog::MappingStats, catalog::Envmap, catalog::TextureSamples,
        catalog::SolidScene, catalog::EnvmapImage, catalog::TextureFilter,
        catalog::FilterCompareStats, catalog::SurfaceDetail, catalog::SurfaceStats,
        catalog::ProceduralSlice, catalog::TextureChain, catalog::ChainStats, catalog::TextureScan,
        catalog::ScanStats, catalog::TextureCylinder, catalog::EnvmapProbe, catalog::EnvmapAnswer,
        catalog::ChainProbe, catalog::ChainAnswer, catalog::CylinderProbe,
        catalog::CylinderAnswer, catalog::FootprintProbe, catalog::FootprintAnswer,
        catalog::BumpMaps, catalog::BumpMapStats, catalog::DisplacementCompare,
        catalog::DisplacementStats, catalog::BumpProbe, catalog::BumpAnswer,
        catalog::ImageCheck, catalog::ImageInfo, catalog::HorizonAnswer,
    );
    // A type listed twice (by two parts of the lecture that both use it) is declared once; two
    // different declarations of one name are left for tsc to refuse.
    // The closure's declarations sorted by text (so by name): the order ts-rs visits a type's
    // dependencies in differs between builds of the crate with different features (`-p illum`
    // against `--workspace`), and the file must be the same from both.
    let mut deps = closure.out;
    deps.sort();
    let mut parts: Vec<String> = parts.into_iter().chain(deps).collect();
    let mut seen = std::collections::HashSet::new();
    parts.retain(|p| seen.insert(p.clone()));
    let mut out = String::from(
        "// Generated from the Rust types of the core by `cargo test -p illum --test suite generated`\n\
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
        "{} is not current: run `ILLUM_WRITE_GENERATED=1 cargo test -p illum --test suite generated` in wasm/",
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
