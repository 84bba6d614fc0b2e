//! `cargo bench -p illum --bench teapot`: the Utah teapot (tessellation 10 → 6,320 triangles)
//! Phong-shaded at 512 × 512, frame by frame into one kept renderer (as the widget draws), with
//! flat and Gouraud for comparison. Prints median, min and max over the frames. Then the Phong
//! frame split into 2, 4 and 8 bands of rows drawn one after another (as the workers draw them):
//! the sum over the bands against the whole frame is the cost of splitting, the slowest band
//! what a frame waits for when each band has a worker of its own.

use glam::Vec3;
use illum::catalog::{Screen, Session};
use illum::geometry::teapot;
use illum::image::Rows;
use illum::measure::InstantClock;
use illum::raster::{Options, Renderer, Shading};
use illum::scene::plan;
use illum::scene::polygon::PolygonScene;
use std::time::Instant;

/// Frames per case; `TEAPOT_FRAMES` overrides (a few frames under a profiler).
const FRAMES_DEFAULT: usize = 120;
const SIDE: u32 = 512;

fn main() {
    let frames: usize = std::env::var("TEAPOT_FRAMES")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|&n| n > 0)
        .unwrap_or(FRAMES_DEFAULT);
    let mesh = teapot(10).expect("teapot");
    assert!(mesh.triangles.len() >= 6000);
    let scene = PolygonScene::default().scene();
    let lighting = plan(&scene).lighting::<Vec3>(&scene);
    let material = scene.material_of(0).coefficients::<Vec3>();
    let mut renderer = Renderer::new(SIDE, SIDE, Rows::all(SIDE)).expect("renderer");
    // The teapot into `r` with `shading` (after `r.clear()`).
    let draw_teapot = |r: &mut Renderer, shading: Shading| {
        r.draw(
            &mesh,
            &material,
            &scene.camera,
            &lighting,
            shading,
            &Options::default(),
        )
        .expect("draw")
    };
    println!(
        "teapot: {} triangles, {SIDE}×{SIDE}, {frames} frames each",
        mesh.triangles.len()
    );
    for shading in [Shading::Phong, Shading::Gouraud, Shading::Flat] {
        let mut ms = Vec::with_capacity(frames);
        let mut written = 0;
        let mut shaded = 0;
        for _ in 0..frames {
            let start = Instant::now();
            renderer.clear();
            let stats = draw_teapot(&mut renderer, shading);
            ms.push(start.elapsed().as_secs_f64() * 1e3);
            written = stats.fragments - stats.depth_rejected;
            shaded = stats.pixel_shadings;
        }
        ms.sort_by(f64::total_cmp);
        println!(
            "{:<8} median {:7.3} ms   min {:7.3} ms   max {:7.3} ms   ({written} pixels written, {shaded} shaded)",
            shading.name(),
            ms[frames / 2],
            ms[0],
            ms[frames - 1]
        );
    }
    // Where a Phong frame's time goes besides the triangles: clearing the buffers and turning
    // the intensities into pixels.
    let (mut clear, mut draw, mut pixels) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..frames {
        let t0 = Instant::now();
        renderer.clear();
        let t1 = Instant::now();
        draw_teapot(&mut renderer, Shading::Phong);
        let t2 = Instant::now();
        std::hint::black_box(renderer.to_image());
        let t3 = Instant::now();
        clear.push((t1 - t0).as_secs_f64() * 1e3);
        draw.push((t2 - t1).as_secs_f64() * 1e3);
        pixels.push((t3 - t2).as_secs_f64() * 1e3);
    }
    for v in [&mut clear, &mut draw, &mut pixels] {
        v.sort_by(f64::total_cmp);
    }
    println!(
        "phong frame: clear {:.3} ms, draw {:.3} ms, to pixels {:.3} ms (medians)",
        clear[frames / 2],
        draw[frames / 2],
        pixels[frames / 2]
    );
    for count in [2u32, 4, 8] {
        let bands: Vec<Rows> = (0..count)
            .map(|k| Rows {
                begin: SIDE * k / count,
                end: SIDE * (k + 1) / count,
            })
            .collect();
        let mut renderers: Vec<Renderer> = bands
            .iter()
            .map(|&rows| Renderer::new(SIDE, SIDE, rows).expect("band renderer"))
            .collect();
        let mut per_band = vec![Vec::with_capacity(frames); bands.len()];
        let mut sums = Vec::with_capacity(frames);
        for _ in 0..frames {
            let mut sum = 0.0;
            for (k, r) in renderers.iter_mut().enumerate() {
                let start = Instant::now();
                r.clear();
                draw_teapot(r, Shading::Phong);
                let ms = start.elapsed().as_secs_f64() * 1e3;
                per_band[k].push(ms);
                sum += ms;
            }
            sums.push(sum);
        }
        let median = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let bands_ms: Vec<String> = per_band
            .iter_mut()
            .map(|v| format!("{:.2}", median(v)))
            .collect();
        println!(
            "phong in {count} bands: sum median {:7.3} ms; bands {} ms",
            median(&mut sums),
            bands_ms.join(", ")
        );
    }

    // The whole request as a worker runs it: the catalog entry with the bench's parameters
    // (parse, check, the kept mesh and renderer, draw, pixels, stats), at the full screen and
    // as the top half.
    let mut session = Session::new(Box::new(InstantClock::new()));
    let params = r#"{"mesh":"teapot","tessellation":10,"shading":"phong","illumination":{"ia":1,"material":{"ka":0.1,"kd":0.6,"ks":0.4,"ns":40},"lights":[{"type":"directional","direction":[0.6,-1,1.2],"intensity":1}]}}"#;
    for (what, rows) in [
        ("whole", None),
        (
            "top half",
            Some(Rows {
                begin: 0,
                end: SIDE / 2,
            }),
        ),
    ] {
        let screen = Screen {
            width: SIDE,
            height: SIDE,
            rows,
        };
        let mut ms: Vec<f64> = (0..frames)
            .map(|_| {
                let start = Instant::now();
                std::hint::black_box(
                    session
                        .render("polygon-scene", params, &screen)
                        .expect("render"),
                );
                start.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        ms.sort_by(f64::total_cmp);
        println!(
            "catalog request polygon-scene, {what}: median {:.3} ms, min {:.3} ms",
            ms[frames / 2],
            ms[0]
        );
    }
}
