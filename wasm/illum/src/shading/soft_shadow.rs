//! Soft shadows of an area light (slide "Light Sources": the window), as an error-against-run-time
//! experiment: a square light above a floor with a ball between them, the light made of n × n
//! samples placed at random or one per cell of an n × n grid (stratified), each sample's shadow
//! feeler tested against the ball by the ray module. The error is the RMSE of the floor's
//! diffuse intensity over a grid of points against a converged reference.

use super::{Lighting, Material, Occlusion, Passes, Rgb, ShadeWork, Specular};
use crate::light::{Light, Sampling, MAX_AREA_SAMPLES};
use crate::measure::{Experiment, Metric, Values};
use crate::ray::ray::Ray64;
use crate::ray::sphere::Sphere;
use crate::sample::Rng;
use glam::DVec3;

/// The ladder of n (n × n samples per floor point), cheapest first.
pub const LADDER: [u32; 6] = [1, 2, 4, 8, 16, MAX_AREA_SAMPLES];
/// Independent stratified runs at the largest n a light accepts ([`MAX_AREA_SAMPLES`], the
/// ladder's top) averaged into the reference: 16 × 32² = 16,384 samples per point, with an error
/// about a quarter of one run's.
pub const REFERENCE_RUNS: u64 = 16;
/// Floor points per side of the grid the error is taken over.
pub const GRID: u32 = 16;
/// The seed of every run: the experiment is reproducible.
pub const SEED: u64 = 7;

/// The ball between the light and the floor.
fn ball() -> Sphere {
    Sphere {
        center: DVec3::new(0.0, 1.0, 0.0),
        radius: 0.55,
    }
}

/// A unit square at height 2 emitting downwards (`u × v` = −y).
fn window(n: u32, sampling: Sampling) -> Light {
    Light::Area {
        corner: [-0.5, 2.0, -0.5],
        u: [1.0, 0.0, 0.0],
        v: [0.0, 0.0, 1.0],
        intensity: Rgb::grey(1.0),
        samples: n,
        sampling,
    }
}

/// Shadow feelers against the ball, through the ray module's stable sphere test.
struct Ball(Sphere);

impl Occlusion<DVec3> for Ball {
    fn blocked(&mut self, p: DVec3, _n: DVec3, l: DVec3, distance: f64) -> bool {
        Ray64::new(p, l)
            .ok()
            .and_then(|r| self.0.intersect(&r, 1e-9, distance))
            .is_some()
    }
}

/// The floor's diffuse intensity `Σ I_l·k_d·(N·L)` over the visible samples, at `GRID × GRID`
/// points of `[−1.5, 1.5]²` (umbra, penumbra and fully lit floor), with `n × n` samples drawn
/// from the random stream `seed`.
pub fn floor(n: u32, sampling: Sampling, seed: u64) -> Values {
    let mut lighting = Lighting::<DVec3>::new(
        Rgb::grey(0.0),
        &[window(n, sampling)],
        Specular::Blinn,
        Passes {
            diffuse: true,
            specular: false,
        },
    );
    lighting.occludable = vec![true];
    let m = Material {
        ka: Rgb::grey(0.0),
        kd: Rgb::grey(1.0),
        ks: Rgb::grey(0.0),
        ..Material::default()
    }
    .coefficients::<DVec3>();
    let mut ball = Ball(ball());
    let mut rng = Rng::new(seed);
    let mut work = ShadeWork::default();
    let (up, eye) = (DVec3::Y, DVec3::new(0.0, 5.0, 3.0));
    let at = |k: u32| -1.5 + 3.0 * (k as f64 + 0.5) / GRID as f64;
    (0..GRID * GRID)
        .map(|k| {
            let p = DVec3::new(at(k % GRID), 0.0, at(k / GRID));
            let i = lighting.shade_with(&m, p, up, eye, &mut ball, Some(&mut rng), &mut work);
            i.x
        })
        .collect()
}

/// `area-shadow-stratified` or `area-shadow-random`: the floor's RMSE against the reference for
/// n² samples per point, n on [`LADDER`] (the setting is n², the samples per point).
pub fn experiment(sampling: Sampling) -> Experiment {
    let name = match sampling {
        Sampling::Random => "random",
        Sampling::Regular => "regular",
        Sampling::Stratified => "stratified",
    };
    Experiment {
        name: format!("area-shadow-{name}"),
        knob: format!(
            "samples per point (n × n, {name}) of a square area light casting a ball's soft shadow"
        ),
        reference: format!(
            "the mean of {REFERENCE_RUNS} independent {0} × {0} stratified runs per point, {GRID} × {GRID} floor points",
            MAX_AREA_SAMPLES
        ),
        metric: Metric::Rmse,
        settings: LADDER.iter().map(|&n| (n * n) as f64).collect(),
        compute_reference: Box::new(reference),
        approximate: Box::new(move |spp: f64| floor(spp.sqrt().round() as u32, sampling, SEED)),
    }
}

/// The converged floor: [`REFERENCE_RUNS`] stratified runs on streams other than [`SEED`]'s,
/// averaged point by point.
fn reference() -> Values {
    let mut sum = vec![0.0; (GRID * GRID) as usize];
    for run in 1..=REFERENCE_RUNS {
        let f = floor(MAX_AREA_SAMPLES, Sampling::Stratified, SEED + 1000 * run);
        sum.iter_mut().zip(f).for_each(|(s, v)| *s += v);
    }
    sum.into_iter().map(|s| s / REFERENCE_RUNS as f64).collect()
}

/// Both experiments: random and stratified sampling of the area light.
pub fn experiments() -> Vec<Experiment> {
    vec![
        experiment(Sampling::Random),
        experiment(Sampling::Stratified),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::{run, InstantClock};

    #[test]
    fn the_floor_has_umbra_penumbra_and_full_light() {
        let f = reference();
        let max = f.iter().cloned().fold(0.0, f64::max);
        let min = f.iter().cloned().fold(f64::INFINITY, f64::min);
        // Directly below the ball the whole window is hidden (seen from the origin the ball's
        // half-angle is asin 0.55 = 33.4°, the window's corners are atan(0.71/2) = 19.5° off
        // the vertical): black.
        assert!(min < 1e-12, "{min}");
        // A fully lit point's intensity is at most the unblocked window's.
        assert!(max > 0.05 && max < 1.0, "{max}");
        let partial = f
            .iter()
            .filter(|&&v| v > 0.02 * max && v < 0.98 * max)
            .count();
        assert!(partial > 10, "{partial} penumbra points");
    }

    #[test]
    fn stratified_converges_faster_than_random() {
        let curves: Vec<_> = experiments()
            .iter()
            .map(|e| run(e, &InstantClock::new()))
            .collect();
        let (random, stratified) = (&curves[0], &curves[1]);
        for c in &curves {
            assert!(c
                .points
                .iter()
                .all(|p| p.error.is_finite() && p.error >= 0.0));
            assert!(c.points.last().unwrap().error < c.points[0].error / 4.0);
        }
        // Independent random samples: the error of a mean of N falls as N^(−1/2).
        let r = random.order.unwrap();
        assert!((-0.65..=-0.35).contains(&r), "random order {r}");
        // Jittered strata do better (N^(−3/4) where a shadow edge crosses the light).
        let s = stratified.order.unwrap();
        assert!(s < r - 0.1, "stratified order {s} against random {r}");
        let last = LADDER.len() - 1;
        assert!(stratified.points[last].error < random.points[last].error);
    }
}
