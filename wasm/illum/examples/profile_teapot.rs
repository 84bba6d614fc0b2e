//! `cargo run --release -p illum --example profile_teapot`: ten teapot frames through the catalog,
//! as the browser asks for them (for callgrind or perf).
use illum::catalog::{Screen, Session};
use illum::image::Rows;
use illum::measure::InstantClock;

fn main() {
    let mut s = Session::new(Box::new(InstantClock::new()));
    let t = std::time::Instant::now();
    for i in 0..10 {
        let a = i as f64 * 0.05;
        let p = format!(
            r#"{{"mesh": "teapot", "tessellation": 10, "illumination": {{"lights": [{{"type": "directional", "direction": [{}, -1, {}]}}]}}}}"#,
            a.cos() - 0.4,
            1.2 + 0.3 * a.sin()
        );
        let screen = Screen {
            rows: Some(Rows { begin: 0, end: 256 }),
            ..Screen::new(512, 512)
        };
        let out = s.render("polygon-scene", &p, &screen).unwrap();
        assert!(out.images[0].pixels.len() == 512 * 256 * 4);
    }
    println!("{:.2} ms per half frame", t.elapsed().as_secs_f64() * 100.0);
}
