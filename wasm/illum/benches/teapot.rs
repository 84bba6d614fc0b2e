//! `cargo bench -p illum --bench teapot`: the Utah teapot (tessellation 10 → 6,320 triangles)
//! Phong-shaded at 512 × 512, frame by frame into one kept renderer (as the widget draws), with
//! flat and Gouraud for comparison. Prints median, min and max over the frames.

use glam::Vec3;
use illum::geometry::teapot;
use illum::image::Rows;
use illum::raster::{Options, Renderer, Shading};
use illum::scene::plan;
use illum::scene::polygon::PolygonScene;
use std::time::Instant;

const FRAMES: usize = 120;
const SIDE: u32 = 512;

fn main() {
    let mesh = teapot(10).expect("teapot");
    assert!(mesh.triangles.len() >= 6000);
    let scene = PolygonScene::default().scene();
    let lighting = plan(&scene).lighting::<Vec3>(&scene);
    let material = scene.material_of(0).coefficients::<Vec3>();
    let mut renderer = Renderer::new(SIDE, SIDE, Rows::all(SIDE)).expect("renderer");
    println!(
        "teapot: {} triangles, {SIDE}×{SIDE}, {FRAMES} frames each",
        mesh.triangles.len()
    );
    for shading in [Shading::Phong, Shading::Gouraud, Shading::Flat] {
        let mut ms = Vec::with_capacity(FRAMES);
        let mut written = 0;
        for _ in 0..FRAMES {
            let start = Instant::now();
            renderer.clear();
            let stats = renderer
                .draw(
                    &mesh,
                    &material,
                    &scene.camera,
                    &lighting,
                    shading,
                    &Options::default(),
                )
                .expect("draw");
            ms.push(start.elapsed().as_secs_f64() * 1e3);
            written = stats.fragments - stats.depth_rejected;
        }
        ms.sort_by(f64::total_cmp);
        println!(
            "{:<8} median {:7.3} ms   min {:7.3} ms   max {:7.3} ms   ({written} pixels written)",
            shading.name(),
            ms[FRAMES / 2],
            ms[0],
            ms[FRAMES - 1]
        );
    }
}
