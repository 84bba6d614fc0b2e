//! The Whitted tracer and the path tracer: refraction against Snell's law and energy (no node
//! weight above 1, contributions adding up to the pixel, total internal reflection losing
//! nothing), the plan's counts, the depth limits 0 and 50, no self-shadowing, progressive blocks
//! and bands, and the path tracer against closed forms.

use glam::DVec3;
use illum::image::Rows;
use illum::ray::path::PathTracer;
use illum::ray::tree::RayNode;
use illum::ray::{Geometry, RayKind, TraceOptions, TraceWork, Tracer, World};
use illum::scene::Scene;
use illum::shading::Rgb;

fn scene(json: &str) -> Scene {
    Scene::from_json(json).unwrap()
}

/// Renders `s` at `w × h` with `o`: linear values and work.
fn trace(s: &Scene, o: TraceOptions, w: u32, h: u32) -> (Vec<glam::Vec3>, TraceWork) {
    let g = Geometry::from_scene(s).unwrap();
    let world = World::of_scene(&g, s);
    Tracer::new(&world, s, o).trace(w, h, Rows::all(h))
}

fn tree(s: &Scene, o: TraceOptions, w: u32, h: u32, x: u32, y: u32) -> RayNode {
    let g = Geometry::from_scene(s).unwrap();
    let world = World::of_scene(&g, s);
    Tracer::new(&world, s, o).tree(w, h, x, y).0
}

const GLASS_SCENE: &str = r#"{
    "camera": {"position": [0, -6, 2.5], "look_at": [0, 0, 0.8], "fov_deg": 45},
    "lights": [{"type": "point", "position": [3, -3, 6], "intensity": 0.9},
               {"type": "directional", "direction": [-1, -0.5, 1], "intensity": 0.5}],
    "materials": {"glass": {"ka": 0.0, "kd": 0.1, "ks": 0.5, "ns": 60, "kr": 0.2, "kt": 0.9, "eta": 1.5},
                  "mirror": {"kd": 0.2, "kr": 0.8},
                  "floor": {"kd": 0.8, "checker": {"kd": 0.2, "size": 0.5}}},
    "objects": [{"type": "sphere", "center": [-0.6, 0, 1], "radius": 1, "material": "glass"},
                {"type": "sphere", "center": [1.4, 0.8, 0.7], "radius": 0.7, "material": "mirror"},
                {"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "size": 8, "material": "floor"}]}"#;

#[test]
fn weights_never_exceed_one_and_contributions_add_up() {
    let s = scene(GLASS_SCENE);
    let o = TraceOptions {
        max_depth: 8,
        cutoff: 0.0,
        ..TraceOptions::default()
    };
    let (values, _) = trace(&s, o, 24, 18);
    let mut trees = 0;
    for y in (0..18).step_by(2) {
        for x in (0..24).step_by(2) {
            let t = tree(&s, o, 24, 18, x, y);
            for n in t.nodes() {
                assert!(
                    n.weight.iter().all(|&w| (0.0..=1.0).contains(&w)),
                    "{:?}",
                    n.weight
                );
                for c in &n.children {
                    // A child's weight is its parent's times a coefficient ≤ 1.
                    assert!((0..3).all(|k| c.weight[k] <= n.weight[k] + 1e-15));
                }
            }
            let sum: f64 = t.nodes().iter().map(|n| n.contribution[0]).sum();
            assert!(
                (sum - t.radiance[0]).abs() < 1e-12,
                "{sum} vs {}",
                t.radiance[0]
            );
            // The tree is the pixel's own computation.
            let v = values[(y * 24 + x) as usize].x as f64;
            assert!((v - t.radiance[0]).abs() < 1e-5, "{v} vs {}", t.radiance[0]);
            trees += t.nodes().len();
        }
    }
    assert!(trees > 200, "{trees} nodes: the glass makes deep trees");
    // k_d + k_r + k_t = 1.2 on the glass: normalised.
    let g = Geometry::from_scene(&s).unwrap();
    assert_eq!(World::of_scene(&g, &s).normalised[0].material, "glass");
}

#[test]
fn the_refracted_ray_obeys_snell() {
    let s = scene(GLASS_SCENE);
    let o = TraceOptions::default();
    let mut checked = 0;
    for x in 0..24 {
        let t = tree(&s, o, 24, 18, x, 9);
        for n in t.nodes() {
            let (Some(h), Some(child)) = (
                &n.hit,
                n.children.iter().find(|c| c.kind == RayKind::Transmitted),
            ) else {
                continue;
            };
            if n.total_internal_reflection {
                continue;
            }
            let [ei, er] = h.eta.unwrap();
            let nn = DVec3::from(h.normal);
            let sin = |d: [f64; 3]| DVec3::from(d).cross(nn).length();
            assert!((ei * sin(n.direction) - er * sin(child.direction)).abs() < 1e-12);
            checked += 1;
        }
    }
    assert!(checked > 4, "{checked}");
}

#[test]
fn total_internal_reflection_keeps_all_the_light() {
    // A glass block (k_t = 1, nothing else) under a white sky, entered through its top at 60°:
    // inside, the ray meets a side wall at 54.7° > θ_c = 41.8° and is totally reflected. All
    // light that enters leaves again, so the pixel sees exactly the sky.
    let s = scene(
        r#"{"camera": {"position": [-4.4641, 0, 3], "look_at": [-1, 0, 1], "fov_deg": 4},
            "ambient": 0, "lights": [],
            "materials": {"glass": {"ka": 0, "kd": 0, "ks": 0, "kt": 1, "eta": 1.5}},
            "objects": [{"type": "box", "min": [-2, -2, -1], "max": [0, 2, 1], "material": "glass"}]}"#,
    );
    let o = TraceOptions {
        max_depth: 50,
        cutoff: 0.0,
        background: Rgb::grey(1.0),
        ..TraceOptions::default()
    };
    let t = tree(&s, o, 9, 9, 4, 4);
    let tir: Vec<&RayNode> = t
        .nodes()
        .into_iter()
        .filter(|n| n.total_internal_reflection)
        .collect();
    assert!(!tir.is_empty(), "a wall reflects totally");
    for n in &tir {
        let child = &n.children[0];
        assert_eq!(child.kind, RayKind::Transmitted);
        let nn = DVec3::from(n.hit.as_ref().unwrap().normal);
        let mirror = illum::ray::optics::reflect(DVec3::from(n.direction), nn);
        assert!((DVec3::from(child.direction) - mirror).length() < 1e-12);
    }
    assert!((t.radiance[0] - 1.0).abs() < 1e-12, "{}", t.radiance[0]);
    let (_, work) = trace(&s, o, 9, 9);
    assert!(work.total_internal_reflections > 0 && work.depth_limited == 0);
}

#[test]
fn the_plan_decides_which_rays_are_cast() {
    // Diffuse only, two objects: shadow feelers, no secondary rays.
    let diffuse = scene(
        r#"{"lights": [{"type": "point", "position": [2, -3, 5]}],
            "objects": [{"type": "sphere", "center": [0, 0, 1], "radius": 1},
                        {"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1]}]}"#,
    );
    let (_, w) = trace(&diffuse, TraceOptions::default(), 32, 24);
    assert_eq!((w.primary, w.reflection, w.refraction), (32 * 24, 0, 0));
    assert!(w.shadow > 0);
    // One sphere alone: nothing can block a light, no feelers at all.
    let one = scene(
        r#"{"lights": [{"type": "point", "position": [2, -3, 5]}], "objects": [{"type": "sphere", "center": [0, 0, 1], "radius": 1}]}"#,
    );
    let (_, w) = trace(&one, TraceOptions::default(), 32, 24);
    assert_eq!(w.shadow, 0);
    // The glass scene casts all four kinds; turning passes off in the options stops them.
    let glass = scene(GLASS_SCENE);
    let (_, w) = trace(&glass, TraceOptions::default(), 32, 24);
    assert!(w.reflection > 0 && w.refraction > 0 && w.shadow > 0);
    let off = TraceOptions {
        shadows: false,
        reflection: false,
        refraction: false,
        ..TraceOptions::default()
    };
    let (_, w) = trace(&glass, off, 32, 24);
    assert_eq!((w.shadow, w.reflection, w.refraction), (0, 0, 0));
    let g = Geometry::from_scene(&glass).unwrap();
    let world = World::of_scene(&g, &glass);
    let passes: Vec<String> = Tracer::new(&world, &glass, off)
        .skipped()
        .iter()
        .map(|s| s.pass.clone())
        .collect();
    for p in [
        "shadow feelers",
        "reflection rays",
        "refraction rays",
        "supersampling",
    ] {
        assert!(passes.iter().any(|x| x == p), "{p} in {passes:?}");
    }
}

#[test]
fn depth_limits_zero_and_fifty() {
    let glass = scene(GLASS_SCENE);
    let (_, w) = trace(
        &glass,
        TraceOptions {
            max_depth: 0,
            ..TraceOptions::default()
        },
        16,
        12,
    );
    assert_eq!((w.reflection, w.refraction), (0, 0));
    // Two parallel mirrors, the ray perpendicular to both: it bounces until the limit.
    let mirrors = scene(
        r#"{"camera": {"position": [0, 0, 0], "look_at": [1, 0, 0], "fov_deg": 1},
            "ambient": 0.5, "lights": [],
            "materials": {"m": {"ka": 0.2, "kd": 0, "ks": 0, "kr": 0.8}},
            "objects": [{"type": "box", "min": [2, -5, -5], "max": [3, 5, 5], "material": "m"},
                        {"type": "box", "min": [-3, -5, -5], "max": [-2, 5, 5], "material": "m"}]}"#,
    );
    let o = TraceOptions {
        max_depth: 50,
        cutoff: 0.0,
        ..TraceOptions::default()
    };
    let t = tree(&mirrors, o, 1, 1, 0, 0);
    let deepest = t.nodes().iter().map(|n| n.depth).max().unwrap();
    assert_eq!(deepest, 50);
    // I = k_a I_a (1 + k_r + k_r² + … + k_r^50), a geometric series.
    let want = 0.1 * (1.0 - 0.8f64.powi(51)) / (1.0 - 0.8);
    assert!(
        (t.radiance[0] - want).abs() < 1e-12,
        "{} vs {want}",
        t.radiance[0]
    );
    assert!(t.nodes().last().unwrap().stopped[0]
        .reason
        .contains("depth limit 50"));
    // With the default cutoff the tree stops where the weight 0.8^k falls below 1/256.
    let t = tree(
        &mirrors,
        TraceOptions {
            max_depth: 50,
            ..TraceOptions::default()
        },
        1,
        1,
        0,
        0,
    );
    assert_eq!(t.nodes().iter().map(|n| n.depth).max().unwrap(), 24);
}

#[test]
fn surfaces_do_not_shadow_themselves() {
    // A floor under a point light, a sphere far off: every floor pixel gets its full light.
    let s = scene(
        r#"{"camera": {"position": [0, -4, 3], "look_at": [0, 0, 0]}, "ambient": 0,
            "lights": [{"type": "point", "position": [0, 0, 1e3]}],
            "materials": {"m": {"ka": 0, "kd": 1, "ks": 0}},
            "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "size": 50, "material": "m"},
                        {"type": "sphere", "center": [0, 400, 0], "radius": 1}]}"#,
    );
    let (values, w) = trace(&s, TraceOptions::default(), 40, 30);
    assert!(w.shadow > 1000);
    for v in &values[40 * 15..] {
        assert!(v.x > 0.99, "{v}");
    }
}

#[test]
fn blocks_and_bands_show_the_pixels_of_the_full_frame() {
    let s = scene(GLASS_SCENE);
    let o = TraceOptions {
        samples: 2,
        ..TraceOptions::default()
    };
    let (full, fw) = trace(&s, o, 20, 15);
    let g = Geometry::from_scene(&s).unwrap();
    let world = World::of_scene(&g, &s);
    let b = Tracer::new(&world, &s, TraceOptions { block: 4, ..o });
    let (coarse, cw) = b.trace(20, 15, Rows::all(15));
    for y in 0..15u32 {
        for x in 0..20u32 {
            let (sx, sy) = ((x - x % 4 + 2).min(19), (y - y % 4 + 2).min(14));
            assert_eq!(coarse[(y * 20 + x) as usize], full[(sy * 20 + sx) as usize]);
        }
    }
    assert!(cw.primary * 10 < fw.primary);
    // Bands of the coarse frame: the same pixels, work adding up.
    let (top, tw) = b.trace(20, 15, Rows { begin: 0, end: 6 });
    let (bottom, bw) = b.trace(20, 15, Rows { begin: 6, end: 15 });
    assert_eq!([top, bottom].concat(), coarse);
    assert_eq!(tw.primary + bw.primary, cw.primary);
}

#[test]
fn fresnel_moves_transmitted_light_into_the_reflection() {
    let s = scene(GLASS_SCENE);
    // The pixel at the glass ball's centre: near normal incidence F ≈ 0.04.
    let t = tree(
        &s,
        TraceOptions {
            fresnel: true,
            ..TraceOptions::default()
        },
        24,
        18,
        8,
        9,
    );
    let plain = tree(&s, TraceOptions::default(), 24, 18, 8, 9);
    assert_eq!(t.hit.as_ref().unwrap().object, 0, "the glass ball");
    let (kr, kt) = (t.k_r[0], t.k_t[0]);
    assert!((kr + kt - plain.k_r[0] - plain.k_t[0]).abs() < 1e-15);
    assert!(kr > plain.k_r[0] + 0.02 && kr < plain.k_r[0] + 0.2, "{kr}");
}

/// The path tracer in the white furnace: inside a closed diffuse sphere of albedo a with a
/// point light of intensity I at its centre, every wall point gets a·I directly and a·L back
/// from the rest of the wall, so L = a·I/(1 − a).
#[test]
fn the_path_tracer_converges_to_the_furnace() {
    let s = scene(
        r#"{"camera": {"position": [0, 0, 0], "look_at": [0, 1, 0], "fov_deg": 60}, "ambient": 0,
            "lights": [{"type": "point", "position": [0, 0, 0.001], "intensity": 1}],
            "materials": {"wall": {"ka": 0, "kd": 0.6, "ks": 0}},
            "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 5, "material": "wall"}]}"#,
    );
    let g = Geometry::from_scene(&s).unwrap();
    let world = World::of_scene(&g, &s);
    let p = PathTracer::new(&world, &s, TraceOptions::default());
    let (values, work) = p.trace(4, 4, Rows::all(4), 4096);
    let mean = values.iter().map(|v| v.x as f64).sum::<f64>() / 16.0;
    let want = 0.6 / (1.0 - 0.6);
    assert!((mean - want).abs() < 0.02 * want, "{mean} vs {want}");
    assert!(work.reflection > work.primary, "paths bounce");
    // Whitted sees the direct light only.
    let (w, _) = Tracer::new(&world, &s, TraceOptions::default()).trace(4, 4, Rows::all(4));
    assert!((w[5].x as f64 - 0.6).abs() < 1e-3);
}

/// A white diffuse plane (k_d = 1: no path ends early) under a uniform sky L and no lights:
/// every bounce escapes, so every path brings exactly k_d·L.
#[test]
fn the_path_tracer_under_a_uniform_sky() {
    let s = scene(
        r#"{"camera": {"position": [0, -3, 3], "look_at": [0, 0, 0]}, "ambient": 0, "lights": [],
            "materials": {"m": {"ka": 0, "kd": 1, "ks": 0}},
            "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "size": 100, "material": "m"}]}"#,
    );
    let g = Geometry::from_scene(&s).unwrap();
    let world = World::of_scene(&g, &s);
    let o = TraceOptions {
        background: Rgb::grey(0.8),
        ..TraceOptions::default()
    };
    let (values, _) = PathTracer::new(&world, &s, o).trace(8, 8, Rows::all(8), 64);
    for v in &values[32..] {
        assert!((v.x - 0.8).abs() < 1e-6, "{v}");
    }
}
