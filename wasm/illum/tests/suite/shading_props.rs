//! Property tests of the illumination model: for any normal, light, viewer, material and
//! exponent the terms are finite, none is negative, none exceeds what its coefficient allows
//! (energy is never created: `k_d·I_l·(N·L) ≤ k_d·I_l`, the specular term `≤ k_s·I_l`), and the
//! Fresnel reflectance lies in [0, 1] for any medium, either direction and any angle.

use glam::DVec3;
use illum::light::Light;
use illum::shading::fresnel::{conductor, dielectric, schlick};
use illum::shading::{lobe, Lighting, Material, Medium, Passes, Rgb, Specular};
use proptest::prelude::*;

fn vector() -> impl Strategy<Value = DVec3> {
    (-1e3f64..1e3, -1e3f64..1e3, -1e3f64..1e3).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn exponent() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(1e6),
        0f64..10.0,
        (0f64..6.0).prop_map(|e| 10f64.powf(e))
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn terms_are_finite_non_negative_and_bounded(
        n in vector(), l in vector(), eye in vector(), p in vector(),
        ka in 0f64..=1.0, kd in 0f64..=1.0, ks in 0f64..=1.0, ns in exponent(),
        ia in 0f64..16.0, il in 0f64..16.0, phong in any::<bool>(), medium in 0usize..8,
    ) {
        let fresnel = if medium == 7 { Medium::None } else { Medium::ALL[medium] };
        let m = Material { ka: Rgb::grey(ka), kd: Rgb::grey(kd), ks: Rgb::grey(ks), ns, fresnel, ..Material::default() };
        let spec = if phong { Specular::Phong } else { Specular::Blinn };
        let lights = [Light::Directional { direction: l.to_array(), intensity: Rgb::grey(il) }];
        let lit = Lighting::<DVec3>::new(Rgb::grey(ia), &lights, spec, Passes::default());
        let t = lit.terms(&m.coefficients(), p, n, eye);
        let coefficient = if fresnel == Medium::None { ks } else { 1.0 };
        for (term, bound) in [(t.ambient, ka * ia), (t.diffuse, kd * il), (t.specular, coefficient * il)] {
            prop_assert!(term.is_finite(), "{term}");
            prop_assert!(term.min_element() >= 0.0, "{term}");
            prop_assert!(term.max_element() <= bound * (1.0 + 1e-12) + 1e-300, "{term} > {bound}");
        }
        // The f32 path too.
        let lit32 = Lighting::<glam::Vec3>::new(Rgb::grey(ia), &lights, spec, Passes::default());
        let i = lit32.shade(&m.coefficients(), p.as_vec3(), n.as_vec3(), eye.as_vec3());
        prop_assert!(i.is_finite() && i.min_element() >= 0.0);
    }

    #[test]
    fn fresnel_lies_in_zero_one(
        cos in -2f64..2.0, n1 in 1e-3f64..10.0, n2 in 1e-3f64..10.0, k in 0f64..20.0, medium in 0usize..7,
    ) {
        for w in [dielectric(cos, n1, n2), schlick(cos, n1, n2), conductor(cos, n1, n2, k)] {
            prop_assert!((0.0..=1.0).contains(&w), "{w}");
        }
        for w in Medium::ALL[medium].reflectance(cos).into_iter().chain(Medium::ALL[medium].schlick(cos)) {
            prop_assert!((0.0..=1.0).contains(&w), "{w}");
        }
        let w32 = dielectric(cos as f32, n1 as f32, n2 as f32);
        prop_assert!((0.0..=1.0).contains(&w32));
    }

    #[test]
    fn lobes_lie_in_zero_one_and_fall_with_the_exponent(c in -2f64..2.0, a in exponent(), b in exponent()) {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        let (x, y) = (lobe(c, lo), lobe(c, hi));
        prop_assert!((0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y));
        prop_assert!(y <= x, "cos {c}: n {lo} → {x}, n {hi} → {y}");
    }
}
