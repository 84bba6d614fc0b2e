//! Schlick against the exact Fresnel equations (slide "Fresnel Specular Reflection
//! Coefficient"): how far the approximation is from the exact reflectance and what each costs per
//! evaluation, for a dielectric and for a metal.

use super::fresnel::Medium;
use crate::measure::{Experiment, Metric, Values};

/// Angles of incidence the reflectance is compared at: every degree from 0° to 90°.
const ANGLES: usize = 91;

fn cosines() -> Vec<f64> {
    (0..ANGLES).map(|d| (d as f64).to_radians().cos()).collect()
}

/// `fresnel-<medium>`: setting 1 is Schlick's approximation, setting 2 the exact equations, both
/// in f32; the reference is the exact equations in f64; the error is the largest difference
/// over the angles and channels.
pub fn fresnel_experiment(medium: Medium) -> Experiment {
    let reference = move || -> Values {
        cosines()
            .into_iter()
            .flat_map(|c| medium.reflectance(c))
            .collect()
    };
    let approximate = move |setting: f64| -> Values {
        cosines()
            .into_iter()
            .flat_map(|c| {
                let c = c as f32;
                let w = if setting < 1.5 {
                    medium.schlick(c)
                } else {
                    medium.reflectance(c)
                };
                w.map(f64::from)
            })
            .collect()
    };
    Experiment {
        name: format!("fresnel-{}", medium.name()),
        knob: "method (1 = Schlick's approximation, 2 = exact equations), in f32".into(),
        reference: format!(
            "the exact Fresnel equations in f64 at every degree of incidence, {} (per channel)",
            medium.name()
        ),
        metric: Metric::MaxAbs,
        settings: vec![1.0, 2.0],
        compute_reference: Box::new(reference),
        approximate: Box::new(approximate),
    }
}

/// The Fresnel experiments: glass (a dielectric) and gold (a conductor).
pub fn experiments() -> Vec<Experiment> {
    [Medium::Glass, Medium::Gold]
        .into_iter()
        .map(fresnel_experiment)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::{run, InstantClock};

    #[test]
    fn schlick_is_the_cheap_approximation() {
        for e in experiments() {
            let c = run(&e, &InstantClock::new());
            let (schlick, exact) = (c.points[0], c.points[1]);
            // Exact in f32 is off only by rounding; Schlick by its approximation.
            assert!(exact.error < 1e-5, "{}: {exact:?}", e.name);
            assert!(
                schlick.error > 1e-3 && schlick.error < 0.2,
                "{}: {schlick:?}",
                e.name
            );
        }
    }
}
