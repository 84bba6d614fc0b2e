//! The error-against-run-time harness (promise 1 of the brief).
//!
//! An [`Experiment`] names an approximate algorithm, the knob that trades accuracy for time, a
//! ladder of settings, a reference (closed form, high-precision or converged result) and an error
//! metric. [`run`] evaluates the reference once, then times every setting with the caller's
//! [`Clock`] (so the same code runs natively with `Instant` and in the browser with
//! `performance.now()`) and returns `(setting, seconds, error)` points.

pub mod compare;
pub mod experiments;
pub mod metrics;
pub mod shading_compare;

pub use metrics::Metric;
use serde::Serialize;

/// A monotonic clock in seconds. Natively [`InstantClock`]; in wasm the bindings pass one that
/// reads `performance.now()`.
pub trait Clock {
    fn now_seconds(&self) -> f64;
}

/// The native clock.
#[cfg(not(target_arch = "wasm32"))]
pub struct InstantClock(std::time::Instant);

#[cfg(not(target_arch = "wasm32"))]
impl InstantClock {
    pub fn new() -> Self {
        InstantClock(std::time::Instant::now())
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Default for InstantClock {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Clock for InstantClock {
    fn now_seconds(&self) -> f64 {
        self.0.elapsed().as_secs_f64()
    }
}

/// Output of one approximate or reference evaluation: the values the metric compares.
pub type Values = Vec<f64>;

/// One experiment of the harness.
pub struct Experiment {
    /// Stable id, used by `illum report`, the widgets and the tests.
    pub name: String,
    /// What the knob is (`samples per pixel`, `tessellation`, `iterations`, …).
    pub knob: String,
    /// How the reference is obtained, in words for the report.
    pub reference: String,
    pub metric: Metric,
    /// The ladder of knob settings, cheapest first.
    pub settings: Vec<f64>,
    /// Computes the reference values once.
    pub compute_reference: Box<dyn Fn() -> Values>,
    /// Computes the approximation at one setting.
    pub approximate: Box<dyn Fn(f64) -> Values>,
}

/// One measured point of the curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct Point {
    pub setting: f64,
    /// Mean wall-clock seconds of one evaluation at this setting.
    pub seconds: f64,
    pub error: f64,
}

/// The measured curve of one experiment.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Curve {
    pub name: String,
    pub knob: String,
    pub reference: String,
    pub metric: Metric,
    pub points: Vec<Point>,
    /// Least-squares slope of log(error) against log(setting): the observed order of convergence
    /// (negative when the error falls). `None` with fewer than two points of positive error.
    pub order: Option<f64>,
}

/// How long one timed batch of a setting runs at least, so that coarse browser timers still give
/// a usable mean.
pub const MIN_SECONDS_PER_BATCH: f64 = 0.002;
/// Timed batches per setting; the fastest batch's mean is reported.
pub const BATCHES: u32 = 3;
/// Upper bound on repetitions of one setting.
pub const MAX_REPEATS: u32 = 1000;

/// Runs the experiment: reference once, then each setting warmed up once, timed ([`BATCHES`]
/// batches, each repeated until [`MIN_SECONDS_PER_BATCH`] has passed; the fastest counts) and
/// compared with the reference.
pub fn run(e: &Experiment, clock: &dyn Clock) -> Curve {
    let mut progress = Progress::default();
    while !progress.is_done(e) {
        progress.step(e, clock);
    }
    progress.curve(e)
}

/// An experiment run in steps — the reference, then one setting per step — so that a widget
/// can show the curve as it grows and a newer request can preempt the run between steps.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Progress {
    reference: Option<Values>,
    points: Vec<Point>,
}

impl Progress {
    pub fn is_done(&self, e: &Experiment) -> bool {
        self.reference.is_some() && self.points.len() >= e.settings.len()
    }

    /// Does the next step: computes the reference if it is missing, otherwise measures the next
    /// setting. Does nothing once done.
    pub fn step(&mut self, e: &Experiment, clock: &dyn Clock) {
        let Some(reference) = &self.reference else {
            self.reference = Some((e.compute_reference)());
            return;
        };
        let Some(&setting) = e.settings.get(self.points.len()) else {
            return;
        };
        // One untimed run first, so allocation and (in the browser) JIT tier-up of a setting do
        // not land in its timing; then the fastest of a few batches, since noise (another
        // process, a garbage collection) only ever adds time.
        let mut values = (e.approximate)(setting);
        let mut seconds = f64::INFINITY;
        for _ in 0..BATCHES {
            let start = clock.now_seconds();
            let mut repeats = 0u32;
            loop {
                values = (e.approximate)(setting);
                repeats += 1;
                let elapsed = clock.now_seconds() - start;
                if elapsed >= MIN_SECONDS_PER_BATCH || repeats >= MAX_REPEATS {
                    break;
                }
            }
            let mean = (clock.now_seconds() - start) / repeats as f64;
            seconds = seconds.min(mean.max(0.0));
        }
        self.points.push(Point {
            setting,
            seconds,
            error: e.metric.error(&values, reference),
        });
    }

    /// The curve measured so far (all of it once done).
    pub fn curve(&self, e: &Experiment) -> Curve {
        Curve {
            name: e.name.clone(),
            knob: e.knob.clone(),
            reference: e.reference.clone(),
            metric: e.metric,
            points: self.points.clone(),
            order: log_log_slope(self.points.iter().map(|p| (p.setting, p.error))),
        }
    }
}

/// Least-squares slope of `log y` against `log x` over the pairs with `x, y > 0` and finite.
pub fn log_log_slope(pairs: impl Iterator<Item = (f64, f64)>) -> Option<f64> {
    let logs: Vec<(f64, f64)> = pairs
        .filter(|(x, y)| *x > 0.0 && *y > 0.0 && x.is_finite() && y.is_finite())
        .map(|(x, y)| (x.ln(), y.ln()))
        .collect();
    if logs.len() < 2 {
        return None;
    }
    let n = logs.len() as f64;
    let mx = logs.iter().map(|p| p.0).sum::<f64>() / n;
    let my = logs.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = logs.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = logs.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    if sxx == 0.0 {
        return None;
    }
    Some(sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A clock that advances by a fixed step on every reading, so timings are exact.
    struct StepClock(std::cell::Cell<f64>);
    impl Clock for StepClock {
        fn now_seconds(&self) -> f64 {
            let t = self.0.get();
            self.0.set(t + 0.001);
            t
        }
    }

    #[test]
    fn slope_of_a_power_law() {
        let s = log_log_slope([1.0, 2.0, 4.0, 8.0].iter().map(|&x| (x, 3.0 / (x * x)))).unwrap();
        assert!((s + 2.0).abs() < 1e-12);
        assert_eq!(log_log_slope([(1.0, 0.0), (2.0, 1.0)].into_iter()), None);
    }

    #[test]
    fn run_times_and_compares_every_setting() {
        let e = Experiment {
            name: "t".into(),
            knob: "n".into(),
            reference: "exact".into(),
            metric: Metric::MaxAbs,
            settings: vec![1.0, 10.0],
            compute_reference: Box::new(|| vec![1.0]),
            approximate: Box::new(|n| vec![1.0 + 1.0 / n]),
        };
        let c = run(&e, &StepClock(std::cell::Cell::new(0.0)));
        assert_eq!(c.points.len(), 2);
        assert!((c.points[0].error - 1.0).abs() < 1e-15);
        assert!((c.points[1].error - 0.1).abs() < 1e-15);
        // Each reading advances 1 ms: a batch stops after two evaluations (elapsed 2 ms).
        for p in &c.points {
            assert!(p.seconds > 0.0 && p.seconds < 0.01, "{}", p.seconds);
        }
        assert!((c.order.unwrap() + 1.0).abs() < 1e-12);
    }
}
