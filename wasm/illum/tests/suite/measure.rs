//! The harness on a problem whose convergence is known in closed form: the midpoint rule for
//! ∫₀^π sin x dx = 2 gives h/sin(h/2) with h = π/n, an error of h²/12 + O(h⁴), so the fitted
//! order must be −2.

use illum::measure::{self, Experiment, InstantClock, Metric};
use std::f64::consts::PI;

fn midpoint(n: f64) -> f64 {
    let n = n as usize;
    let h = PI / n as f64;
    (0..n).map(|i| ((i as f64 + 0.5) * h).sin()).sum::<f64>() * h
}

#[test]
fn midpoint_rule_converges_at_second_order() {
    let e = Experiment {
        name: "midpoint-sine".into(),
        knob: "intervals".into(),
        reference: "closed form 2".into(),
        metric: Metric::MaxAbs,
        settings: vec![4.0, 8.0, 16.0, 32.0, 64.0],
        compute_reference: Box::new(|| vec![2.0]),
        approximate: Box::new(|n| vec![midpoint(n)]),
    };
    let c = measure::run(&e, &InstantClock::new());
    // The leading error term h²/12 = π²/(12 n²).
    for p in &c.points {
        let leading = PI * PI / (12.0 * p.setting * p.setting);
        assert!(
            (p.error - leading).abs() / leading < 0.05,
            "{p:?} vs {leading}"
        );
        assert!(p.seconds > 0.0);
    }
    let order = c.order.unwrap();
    assert!((order + 2.0).abs() < 0.02, "order {order}");
}
