//! `cargo bench -p illum --bench texture`: the surface-detail core natively — each filter on a
//! 256 × 256 minified checkerboard (as `illum texfilter` runs it), pyramid and table builds,
//! bump normals, environment lookups, solid textures and displacement. Prints median, min and
//! max over repeated runs; asserts nothing.

use glam::{DVec3, Vec2, Vec3};
use illum::texture::bump::{bump_normal_at, BumpMap};
use illum::texture::displacement::{experiment_mesh, DisplaceStats};
use illum::texture::environment::{CubeMap, Environment, Sky};
use illum::texture::filter::{minified, FilterStats};
use illum::texture::procedural::checkerboard;
use illum::texture::solid::{Marble, Solid, SolidTexture, Wood};
use illum::texture::{Method, MipMap, Prepared, SummedAreaTable, Wrap};
use std::hint::black_box;
use std::time::Instant;

fn report(name: &str, runs: usize, mut f: impl FnMut() -> f64) {
    let mut ms = Vec::with_capacity(runs);
    let mut checksum = 0.0;
    for _ in 0..runs {
        let t = Instant::now();
        checksum += f();
        ms.push(t.elapsed().as_secs_f64() * 1e3);
    }
    ms.sort_by(f64::total_cmp);
    println!(
        "{name:<44} median {:9.3} ms   min {:9.3} ms   max {:9.3} ms   (checksum {checksum:.3})",
        ms[runs / 2],
        ms[0],
        ms[runs - 1]
    );
}

fn main() {
    let tex = checkerboard(512, 4).expect("checkerboard");
    for m in [4.0, 100.0] {
        for method in Method::ALL {
            let runs = if method == Method::Reference && m > 10.0 {
                3
            } else {
                20
            };
            let p = Prepared::new(tex.clone(), Wrap::Repeat, method);
            report(
                &format!("filter {} 256² at M = {m}", method.name()),
                runs,
                || {
                    let v = minified(&p, 256, 256, m, &mut FilterStats::default()).expect("valid");
                    v[1000]
                },
            );
        }
    }
    for side in [1024u32, 4096] {
        let t = checkerboard(side, 4).expect("checkerboard");
        report(&format!("mip pyramid build {side}²"), 5, || {
            MipMap::build(&t).levels().len() as f64
        });
        report(&format!("summed-area table build {side}²"), 5, || {
            SummedAreaTable::build(&t).entry(side as usize, side as usize)
        });
    }
    let bump = BumpMap::new(checkerboard(256, 8).expect("bump"), 0.05, Wrap::Repeat).expect("bump");
    report("bump normals, 10⁶ samples", 10, || {
        let mut s = 0.0;
        for k in 0..1_000_000u32 {
            let uv = Vec2::new((k % 1000) as f32 / 1000.0, (k / 1000) as f32 / 1000.0);
            s += bump_normal_at(&bump, Vec3::X, Vec3::Y, black_box(uv)).z as f64;
        }
        s
    });
    let sky = Environment::Sky(Sky::default());
    let cube = CubeMap::from_fn(128, |d| sky.radiance(d).as_vec3()).expect("cube");
    report("cube map lookups, 10⁶ directions", 10, || {
        let mut s = 0.0;
        for k in 0..1_000_000u32 {
            let a = k as f64 * 0.618_034;
            let d = DVec3::new(a.cos(), a.sin(), (k as f64 * 1e-6) * 2.0 - 1.0);
            s += cube.lookup(black_box(d)).x as f64;
        }
        s
    });
    for (name, solid) in [
        ("wood", Solid::Wood(Wood::default())),
        ("marble", Solid::Marble(Marble::default())),
    ] {
        let t = SolidTexture::new(solid, 1).expect("solid");
        report(&format!("solid {name}, 256² samples"), 10, || {
            let mut s = 0.0;
            for k in 0..65536u32 {
                let p = DVec3::new(
                    (k % 256) as f64 / 128.0 - 1.0,
                    (k / 256) as f64 / 128.0 - 1.0,
                    0.3,
                );
                s += t.eval(black_box(p)) as f64;
            }
            s
        });
    }
    report("displaced sphere, 128 slices", 10, || {
        let m = experiment_mesh(128, &mut DisplaceStats::default()).expect("mesh");
        m.triangles.len() as f64
    });
}
