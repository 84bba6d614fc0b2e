//! `cargo bench --bench lambert`: the lambert sphere at 512×512, natively, per samples setting.
//! Prints median, min and max over many frames; asserts nothing.

use illum::image::Rows;
use illum::scene::lambert_sphere::{render, LambertSphere as Params};
use std::time::Instant;

fn main() {
    for (n, frames) in [(1u32, 200usize), (2, 100), (4, 30)] {
        let mut times = Vec::with_capacity(frames);
        let mut checksum = 0.0;
        for i in 0..frames {
            let p = Params {
                kd: 0.5 + 0.4 * (i as f64 / frames as f64),
                samples: n,
                ..Params::default()
            };
            let t = Instant::now();
            let out = render(&p, 512, 512, Rows::all(512)).expect("valid parameters");
            times.push(t.elapsed().as_secs_f64() * 1e3);
            checksum += out.values[512 * 256 + 256].x;
        }
        times.sort_by(f64::total_cmp);
        println!(
            "lambert-sphere 512x512 {n}x{n} spp: median {:.2} ms, min {:.2} ms, max {:.2} ms over {frames} frames (checksum {checksum:.3})",
            times[frames / 2],
            times[0],
            times[frames - 1]
        );
    }
}
