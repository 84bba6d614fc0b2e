//! Bézier patches by Newton's method against independent references: the teapot tessellated
//! finely and intersected by the watertight triangle test (hits agree to the tessellation's
//! chord error), the residual `|S(u, v) − (P_0 + t·u)|` evaluated from the patch itself, and the
//! subdivision fallback against full Newton; plus the tolerance experiment's curve.

use glam::DVec3;
use illum::geometry::{teapot, teapot_patches};
use illum::measure::{run, InstantClock};
use illum::ray::counts::Counts;
use illum::ray::experiments::{patch_tolerance, MISS, TOLERANCE_LADDER};
use illum::ray::patch::PatchSettings;
use illum::ray::{Intersect, PatchSurface, Ray64, TriangleMesh};

/// A grid of rays from a camera above and in front of the teapot, over its whole silhouette.
fn camera_rays(side: usize) -> Vec<Ray64> {
    let eye = DVec3::new(6.0, -8.0, 5.0);
    let look = DVec3::new(0.0, 0.0, 1.3);
    let f = (look - eye).normalize();
    let r = f.cross(DVec3::Z).normalize();
    let u = r.cross(f);
    let mut rays = Vec::new();
    for i in 0..side {
        for j in 0..side {
            let sx = (i as f64 + 0.5) / side as f64 * 2.0 - 1.0;
            let sy = (j as f64 + 0.5) / side as f64 * 2.0 - 1.0;
            rays.push(Ray64::new(eye, f + r * (0.3 * sx) + u * (0.3 * sy)).unwrap());
        }
    }
    rays
}

#[test]
fn teapot_hits_agree_with_the_fine_tessellation() {
    let surface = PatchSurface::teapot(PatchSettings::default()).unwrap();
    let m = teapot(32).unwrap();
    let mesh = TriangleMesh::new(
        m.positions.iter().map(|p| p.as_dvec3()).collect(),
        m.triangles.clone(),
    )
    .unwrap();
    let rays = camera_rays(40);
    let (mut both, mut disagree, mut close) = (0, 0, 0);
    let mut counts = Counts::default();
    for ray in &rays {
        let p = surface.intersect_counted(ray, 0.0, f64::INFINITY, &mut counts);
        let q = mesh.intersect(ray, 0.0, f64::INFINITY);
        match (p, q) {
            (Some(p), Some(q)) => {
                both += 1;
                let len = ray.direction.length();
                let dist = (p.t - q.t).abs() * len;
                // The residual: the patch point found lies on the ray to within the tolerance
                // (10⁻⁷ of the patch size; the teapot's patches are at most ~5 across).
                let patch = &teapot_patches()[p.primitive as usize];
                let uv = p.uv.unwrap();
                let s = patch.point(uv.x, uv.y);
                let along = ray.origin + ray.direction * p.t;
                assert!(
                    (s - along).length() < 1e-6,
                    "residual {}",
                    (s - along).length()
                );
                // The surfaces are apart by the chord error of 32 quads per patch side, at most
                // κh²/8 ≈ 4·(3/32)²/8 ≈ 4·10⁻³ at the spout's tightest curve and ~10⁻⁴ on the
                // body; along the ray that separation is seen magnified by 1/cos.
                let cos = p.normal.dot(ray.direction).abs() / len;
                let separation = dist * cos;
                assert!(separation <= 5e-3, "Δ = {dist} at cos {cos}");
                close += (separation <= 1e-3) as usize;
                // Mesh faces and patch normals agree to the tessellation's angle (a few
                // degrees) away from creases.
                if cos > 0.3 {
                    assert!(p.normal.dot(q.normal) > 0.95 || p.front != q.front);
                }
            }
            (None, None) => {}
            _ => disagree += 1,
        }
    }
    assert!(both > 400, "{both}");
    // Hit or miss may differ only along the silhouette, by the tessellation's sliver.
    assert!(disagree * 50 < both, "{disagree} of {both}");
    assert!(close * 100 >= both * 97, "{close} of {both}");
    assert!(
        counts.newton_iteration > 0 && counts.patch > 0,
        "{counts:?}"
    );
}

#[test]
fn the_subdivision_fallback_finds_what_newton_finds() {
    // One Newton step per start: most starts fail and the sub-patches are subdivided to
    // max_depth, whose box centre is the hit. It must land within that box size of the
    // converged hit (2⁻¹⁶ of a patch ≈ 10⁻⁴ here) and never invent or lose a hit away from the
    // silhouette.
    let newton = PatchSurface::teapot(PatchSettings::default()).unwrap();
    let crippled = PatchSurface::teapot(PatchSettings {
        max_iterations: 1,
        tolerance: 1e-10,
        ..PatchSettings::default()
    })
    .unwrap();
    let mut counts = Counts::default();
    let (mut both, mut disagree) = (0, 0);
    for ray in camera_rays(16) {
        let a = newton.intersect(&ray, 0.0, f64::INFINITY);
        let b = crippled.intersect_counted(&ray, 0.0, f64::INFINITY, &mut counts);
        match (a, b) {
            (Some(a), Some(b)) => {
                both += 1;
                assert!(
                    (a.t - b.t).abs() * ray.direction.length() < 2e-3,
                    "{} vs {}",
                    a.t,
                    b.t
                );
            }
            (None, None) => {}
            _ => disagree += 1,
        }
    }
    assert!(counts.newton_fallback > 0, "{counts:?}");
    assert!(both > 60 && disagree * 20 < both, "{disagree} of {both}");
}

#[test]
fn tolerance_experiment_converges() {
    let e = patch_tolerance(&PatchSettings::default());
    let reference = (e.compute_reference)();
    assert!(
        reference.iter().all(|&t| t != MISS),
        "every ray of the grid hits the body"
    );
    let curve = run(&e, &InstantClock::new());
    assert_eq!(curve.points.len(), TOLERANCE_LADDER.len());
    let errors: Vec<f64> = curve.points.iter().map(|p| p.error).collect();
    // Loose tolerances stop Newton early; at 10⁻⁸ of the patch size the RMSE in t (t ≈ 10) is
    // below 10⁻⁷.
    assert!(errors[0] > 1e-4, "{errors:?}");
    assert!(*errors.last().unwrap() < 1e-7, "{errors:?}");
    for w in errors.windows(2) {
        // Quadratic convergence overshoots, so a tighter tolerance never does worse than twice
        // the looser one's error.
        assert!(w[1] <= 2.0 * w[0] + 1e-12, "{errors:?}");
    }
    assert!(curve.points.iter().all(|p| p.seconds > 0.0));
}

#[test]
fn settings_are_checked_by_name() {
    let bad = |s: PatchSettings| PatchSurface::teapot(s).unwrap_err().to_string();
    let d = PatchSettings::default();
    assert!(bad(PatchSettings {
        tolerance: 0.0,
        ..d
    })
    .starts_with("tolerance"));
    assert!(bad(PatchSettings {
        max_iterations: 0,
        ..d
    })
    .starts_with("max_iterations"));
    assert!(bad(PatchSettings {
        start_depth: 4,
        max_depth: 3,
        ..d
    })
    .starts_with("max_depth"));
    let parsed: PatchSettings = serde_json::from_str(r#"{"tolerance": 1e-5}"#).unwrap();
    assert_eq!(parsed.max_iterations, d.max_iterations);
    assert!(serde_json::from_str::<PatchSettings>(r#"{"tol": 1}"#).is_err());
    // The registry builds it from a widget's JSON and adds its tolerance to the ladder.
    let e =
        illum::measure::experiments::by_name("patch-tolerance", r#"{"tolerance": 3e-4}"#).unwrap();
    assert!(e.settings.contains(&3e-4));
    assert!(
        illum::measure::experiments::by_name("patch-tolerance", r#"{"tolerance": 2}"#).is_err()
    );
}
