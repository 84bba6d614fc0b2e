//! The highlight of each shading method (slides 28–34), through `Frame::peak`: Gouraud can never
//! be brighter than its brightest vertex, so a highlight that falls between vertices is lost,
//! while Phong and the exact-normal reference find it. Expected values are derived here from the
//! geometry, independently of the renderer.

use crate::common;
use common::{render, Model};
use glam::Vec3;
use illum::geometry::uv_sphere;
use illum::light::Light;
use illum::raster::{Camera, Frame, Options, Shading};
use illum::shading::{Lighting, Material, Passes, Rgb, Specular};

const CENTRE: Vec3 = Vec3::ZERO;
const RADIUS: f32 = 1.6;
const EYE: [f64; 3] = [0.0, -6.0, 0.5];

fn eye() -> Vec3 {
    glam::DVec3::from(EYE).as_vec3()
}

fn camera() -> Camera {
    Camera {
        position: EYE,
        look_at: [0.0, 0.0, 0.0],
        up: [0.0, 0.0, 1.0],
        fov_deg: 40.0,
        near: 0.01,
    }
}

/// Specular only (k_d = 0), so the brightest point of the surface is where N = H, with
/// intensity k_a·I_a + I_l·k_s exactly.
fn specular_model(direction: Vec3, ns: f64) -> Model {
    let material = Material {
        ka: Rgb::grey(0.1),
        kd: Rgb::grey(0.0),
        ks: Rgb::grey(0.9),
        ns,
        ..Material::default()
    };
    Model {
        lighting: Lighting::new(
            Rgb::grey(1.0),
            &[Light::Directional {
                direction: direction.as_dvec3().to_array(),
                intensity: Rgb::grey(1.0),
            }],
            Specular::Blinn,
            Passes::default(),
        ),
        material: material.coefficients(),
    }
}

fn draw(slices: u32, model: &Model, shading: Shading) -> Frame {
    let mesh = uv_sphere(CENTRE, RADIUS, slices, slices / 2).unwrap();
    render(
        &mesh,
        &camera(),
        model,
        shading,
        &Options::default(),
        256,
        256,
    )
    .unwrap()
}

/// The direction towards the light that puts the mirror direction of point `p` on the sphere
/// onto the eye: `L = 2(H·V)H − V` with `H` the sphere's normal at `p`.
fn light_mirroring_at(p: Vec3) -> Vec3 {
    let h = (p - CENTRE).normalize();
    let v = (eye() - p).normalize();
    2.0 * h.dot(v) * h - v
}

#[test]
fn peak_of_an_empty_frame_is_zero() {
    let model = specular_model(Vec3::Z, 10.0);
    let mut cam = camera();
    cam.look_at = [0.0, -12.0, 0.0]; // looking away from the sphere
    let mesh = uv_sphere(CENTRE, RADIUS, 8, 4).unwrap();
    let f = render(
        &mesh,
        &cam,
        &model,
        Shading::Phong,
        &Options::default(),
        32,
        32,
    )
    .unwrap();
    assert!(f.covered.iter().all(|&c| !c));
    assert_eq!(f.peak(), 0.0);
}

#[test]
fn exact_and_phong_peaks_reach_the_mirror_point_intensity() {
    // The point of the sphere facing the eye, a little up: its mirror light.
    let p = CENTRE + RADIUS * Vec3::new(0.2, -1.0, 0.3).normalize();
    let model = specular_model(light_mirroring_at(p), 40.0);
    let want = 0.1 + 0.9; // k_a·I_a + I_l·k_s at N = H
    for shading in [Shading::Exact, Shading::Phong] {
        let peak = draw(96, &model, shading).peak();
        assert!(
            peak <= want + 1e-5,
            "{shading:?}: {peak} above the bound {want}"
        );
        assert!(
            peak > want - 0.01,
            "{shading:?}: {peak} misses the highlight {want}"
        );
    }
}

#[test]
fn gouraud_never_exceeds_its_brightest_vertex() {
    let mesh = uv_sphere(CENTRE, RADIUS, 10, 5).unwrap();
    for dir in [
        Vec3::new(-0.4, -1.0, 1.2),
        Vec3::new(0.7, -0.3, 0.1),
        Vec3::new(0.0, -1.0, 0.0),
    ] {
        let model = specular_model(dir, 120.0);
        let brightest = mesh
            .positions
            .iter()
            .zip(&mesh.normals)
            .map(|(&p, &n)| model.intensity(p, n, eye()))
            .fold(0.0f32, f32::max);
        let f = render(
            &mesh,
            &camera(),
            &model,
            Shading::Gouraud,
            &Options::default(),
            128,
            128,
        )
        .unwrap();
        assert!(f.peak() <= brightest + 1e-5, "{} > {brightest}", f.peak());
    }
}

#[test]
fn a_highlight_between_vertices_is_lost_by_gouraud_and_kept_by_phong() {
    let mesh = uv_sphere(CENTRE, RADIUS, 8, 4).unwrap();
    let eye = eye();
    // The triangle whose centroid faces the eye most directly.
    let centroid = mesh
        .triangles
        .iter()
        .map(|t| t.map(|i| mesh.positions[i as usize]))
        .map(|[a, b, c]| (a + b + c) / 3.0)
        .max_by(|a, b| {
            let facing = |p: &Vec3| (*p - CENTRE).normalize().dot((eye - *p).normalize());
            facing(a).total_cmp(&facing(b))
        })
        .unwrap();
    // On a sphere the vertex normals are (p_v − c)/r, so Phong's interpolated normal at the
    // centroid points along (centroid − c): put the mirror direction exactly there.
    let model = specular_model(light_mirroring_at(centroid), 200.0);
    let peak = |s| draw(8, &model, s).peak();
    let (gouraud, phong, exact) = (
        peak(Shading::Gouraud),
        peak(Shading::Phong),
        peak(Shading::Exact),
    );
    assert!(phong > 0.9, "Phong keeps the highlight: {phong}");
    assert!(exact > 0.9, "the surface has it: {exact}");
    assert!(gouraud < 0.3, "Gouraud loses it: {gouraud}");
}
