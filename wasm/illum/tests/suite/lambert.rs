//! The lambert sphere against closed-form integrals over the disc it covers.
//!
//! With r the sphere's radius in pixels, the sum of all pixel values (each a pixel-area average)
//! is the integral of the intensity over the image plane:
//! - ambient only: `k_a·I_a · π r²` (the disc's area);
//! - diffuse with L = +z: `k_d·I_l · ∫∫ √(1 − u² − v²) = k_d·I_l · (2π/3) r²`;
//! - diffuse with L = +x: `k_d·I_l · ∫∫_{u>0} u = k_d·I_l · (2/3) r²`.

use illum::image::Rows;
use illum::measure::{self, experiments, InstantClock};
use illum::scene::lambert_sphere::{render, LambertSphere as Params, RADIUS_FRACTION};
use std::f64::consts::PI;

fn total(p: &Params, side: u32) -> (f64, f64) {
    let out = render(p, side, side, Rows::all(side)).unwrap();
    let r = RADIUS_FRACTION * side as f64;
    (out.values.iter().map(|v| v.x).sum(), r)
}

#[test]
fn ambient_integrates_to_the_disc_area() {
    let p = Params {
        ka: 1.0,
        ia: 1.0,
        kd: 0.0,
        samples: 16,
        ..Params::default()
    };
    let (sum, r) = total(&p, 64);
    let want = PI * r * r;
    assert!((sum - want).abs() / want < 1e-3, "{sum} vs {want}");
}

#[test]
fn diffuse_integrates_to_the_hemisphere_volume() {
    for (light, factor) in [
        ([0.0, 0.0, 1.0], 2.0 * PI / 3.0),
        ([1.0, 0.0, 0.0], 2.0 / 3.0),
    ] {
        let p = Params {
            ka: 0.0,
            kd: 0.5,
            il: 2.0,
            light,
            samples: 16,
            ..Params::default()
        };
        let (sum, r) = total(&p, 64);
        let want = factor * r * r;
        assert!(
            (sum - want).abs() / want < 2e-3,
            "{light:?}: {sum} vs {want}"
        );
    }
}

#[test]
fn supersampling_error_falls_with_samples() {
    let e = experiments::lambert_supersampling(&Params::default());
    let curve = measure::run(&e, &InstantClock::new());
    assert_eq!(curve.points.len(), experiments::LAMBERT_LADDER.len());
    for p in &curve.points {
        assert!(p.error.is_finite() && p.error > 0.0, "{p:?}");
        assert!(p.seconds.is_finite() && p.seconds > 0.0, "{p:?}");
    }
    let first = curve.points.first().unwrap().error;
    let last = curve.points.last().unwrap().error;
    assert!(last < first / 20.0, "{first} → {last}");
    // Silhouette pixels dominate: the error falls at least like spp^(-1/2).
    let order = curve.order.unwrap();
    assert!(order < -0.5, "order {order}");
}
