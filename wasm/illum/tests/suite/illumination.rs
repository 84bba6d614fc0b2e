//! The illumination slides' catalog entries end to end, through a session as the CLI and the
//! browser call them, each against a derivation made here independently: the rows and tables of
//! spheres, the highlight over n_s from 0 to 10⁶, the Fresnel curves' total reflection and
//! Brewster angle, Lambert's law on both sides of 90°, the Blinn fit and the vectors at a point.

use glam::DVec3;
use illum::catalog::{Rendered, Screen, Session};
use illum::measure::InstantClock;
use serde_json::{json, Value};

fn session() -> Session {
    Session::new(Box::new(InstantClock::new()))
}

fn render(name: &str, params: Value, side: u32) -> Rendered {
    session()
        .render(name, &params.to_string(), &Screen::new(side, side))
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn trace(name: &str, params: Value) -> Value {
    session().trace(name, &params.to_string()).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn spheres(r: &Rendered) -> Vec<Value> {
    r.stats["spheres"].as_array().unwrap().clone()
}

#[test]
fn the_diffuse_row_has_six_spheres_of_increasing_brightness_and_a_black_night_side() {
    let r = render("diffuse-row", json!({}), 64);
    assert_eq!(r.images.len(), 6);
    let s = spheres(&r);
    let means: Vec<f64> = s.iter().map(|b| f(&b["mean"])).collect();
    assert!(means.windows(2).all(|w| w[0] < w[1]), "{means:?}");
    // k_d = 0 and I_a = 0: black; the brightest point of k_d is k_d·I_l (the light hits some pixel
    // almost head-on).
    assert_eq!(f(&s[0]["peak"]), 0.0);
    for b in &s[1..] {
        assert!((f(&b["peak"]) - f(&b["kd"])).abs() < 0.02, "{b}");
    }
    // The night side of every sphere is black: the pixel opposite the light has intensity 0.
    let img = &r.images[5];
    let (x, y) = (64 / 2 + 20, 64 / 2 + 18);
    let i = ((y * 64 + x) * 4) as usize;
    assert_eq!(&img.pixels[i..i + 3], &[0, 0, 0]);
    // I_a lifts it: the ambient term of the next slide.
    let lifted = render("diffuse-row", json!({"lighting": {"ia": 1.0}}), 64);
    assert!(lifted.images[5].pixels[i] > 40);
}

#[test]
fn the_specular_table_is_three_by_five_brighter_with_k_s_and_smaller_with_n_s() {
    let r = render("specular-table", json!({}), 48);
    assert_eq!(r.images.len(), 15);
    assert_eq!(
        (r.stats["rows"].as_u64(), r.stats["columns"].as_u64()),
        (Some(3), Some(5))
    );
    let s = spheres(&r);
    for c in 0..5 {
        // Down a column k_s falls 0.5 → 0.3 → 0.1: so does the peak of the specular term.
        let peaks: Vec<f64> = (0..3)
            .map(|row| f(&s[row * 5 + c]["peak_specular"]))
            .collect();
        assert!(peaks.windows(2).all(|w| w[0] > w[1]), "{peaks:?}");
    }
    for row in 0..3 {
        let areas: Vec<u64> = (0..5)
            .map(|c| s[row * 5 + c]["highlight_pixels"].as_u64().unwrap())
            .collect();
        assert!(
            areas.windows(2).all(|w| w[0] >= w[1]) && areas[0] > areas[4],
            "{areas:?}"
        );
        assert_eq!(f(&s[row * 5]["ks"]), [0.5, 0.3, 0.1][row]);
    }
}

#[test]
fn the_highlight_shrinks_monotonically_from_n_s_0_to_a_million_without_speckles() {
    let side = 96;
    let diffuse = render("highlight", json!({"specular_term": false}), side);
    let mut last = u64::MAX;
    for ns in [
        0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 50.0, 200.0, 1e3, 1e4, 1e5, 1e6,
    ] {
        for model in ["phong", "blinn"] {
            let r = render("highlight", json!({"shiny_ns": ns, "model": model}), side);
            let b = &spheres(&r)[1];
            for k in ["peak", "mean", "peak_specular"] {
                assert!(f(&b[k]).is_finite(), "{ns} {model}: {b}");
            }
            // No pixel of the sphere is darker than without the specular term: no NaN turned
            // black, no overflow.
            let (with, without) = (&r.images[1].pixels, &diffuse.images[1].pixels);
            assert!(
                with.iter().zip(without).all(|(a, b)| a >= b),
                "{ns} {model}"
            );
            if model == "phong" {
                let area = b["highlight_pixels"].as_u64().unwrap();
                assert!(area <= last, "n_s {ns}: {area} > {last}");
                last = area;
            }
        }
    }
    assert!(last <= 1, "{last}");
    // n_s = 0: the specular term is k_s·I_l on the whole lit side.
    let flat = render("highlight", json!({"shiny_ns": 0.0}), side);
    let b = &spheres(&flat)[1];
    assert!((f(&b["peak_specular"]) - 0.5).abs() < 1e-6);
}

#[test]
fn the_light_query_puts_the_highlight_under_the_pointer() {
    let side = 101;
    let (x, y) = (30.5, 62.5);
    let a = trace(
        "sphere-light",
        json!({"width": side, "height": side, "x": x, "y": y, "aim": "highlight"}),
    );
    assert_eq!(a["hit"], true);
    let light = a["light"].clone();
    // L = 2(N·V)N − V with V = +z, N the sphere's point under the pointer.
    let n = DVec3::new(f(&a["normal"][0]), f(&a["normal"][1]), f(&a["normal"][2]));
    let want = 2.0 * n.z * n - DVec3::Z;
    assert!((DVec3::new(f(&light[0]), f(&light[1]), f(&light[2])) - want).length() < 1e-12);
    let r = render(
        "highlight",
        json!({"shiny_ns": 2000.0, "lighting": {"direction": light}}),
        side,
    );
    // The brightest pixel of the shiny sphere is the pointer's.
    let img = &r.images[1].pixels;
    let best = (0..img.len() / 4)
        .max_by_key(|&k| img[4 * k] as u32 + img[4 * k + 1] as u32)
        .unwrap();
    assert_eq!((best % 101, best / 101), (x as usize, y as usize));
    // Off the sphere a highlight cannot be placed.
    let off = trace(
        "sphere-light",
        json!({"width": side, "height": side, "x": 1, "y": 1, "aim": "highlight"}),
    );
    assert_eq!(off["hit"], false);
}

#[test]
fn fresnel_curves_reflect_totally_past_the_critical_angle_and_vanish_at_brewster() {
    let t = trace("fresnel-curves", json!({"inside": true, "step_deg": 0.1}));
    let theta: Vec<f64> = t["theta_deg"].as_array().unwrap().iter().map(f).collect();
    for m in t["media"].as_array().unwrap() {
        let exact: Vec<f64> = m["exact"].as_array().unwrap().iter().map(f).collect();
        let schlick: Vec<f64> = m["schlick"].as_array().unwrap().iter().map(f).collect();
        assert!(
            exact
                .iter()
                .chain(&schlick)
                .all(|w| (0.0..=1.0).contains(w)),
            "{}",
            m["name"]
        );
        if m["metal"] == true {
            // Seen from air always; at 89.9° a metal reflects almost everything, and less than all.
            let w = exact[theta.iter().position(|&x| (x - 89.9).abs() < 1e-6).unwrap()];
            assert!(w > 0.97 && w < 1.0, "{}: {w}", m["name"]);
            continue;
        }
        let n: f64 = match m["name"].as_str().unwrap() {
            "glass" => 1.5,
            "water" => 1.333,
            "diamond" => 2.418,
            other => panic!("{other}"),
        };
        let critical = f(&m["critical_deg"]);
        assert!((critical - (1.0 / n).asin().to_degrees()).abs() < 1e-12);
        for (k, &th) in theta.iter().enumerate() {
            if th > critical + 1e-9 {
                assert_eq!(exact[k], 1.0, "{} at {th}°", m["name"]);
                assert_eq!(schlick[k], 1.0);
            } else {
                assert!(exact[k] < 1.0);
            }
        }
        // Brewster from inside: tan θ_B = 1/n, and the p-polarized amplitude vanishes there.
        let b = f(&m["brewster_deg"]);
        assert!((b.to_radians().tan() - 1.0 / n).abs() < 1e-12);
        let (_, rp) = illum::shading::fresnel::dielectric_polarized(b.to_radians().cos(), n, 1.0);
        assert!(rp.abs() < 1e-12);
    }
    // From air: W(0) = ((n − 1)/(n + 1))², Schlick and exact agree there, W(90°) = 1.
    let t = trace("fresnel-curves", json!({}));
    let glass = &t["media"][0];
    assert!((f(&glass["exact"][0]) - 0.04).abs() < 1e-12);
    assert!((f(&glass["schlick"][0]) - 0.04).abs() < 1e-12);
    assert!(f(&glass["exact"][90]) > 1.0 - 1e-12);
    assert!((f(&glass["brewster_deg"]) - 1.5f64.atan().to_degrees()).abs() < 1e-12);
    assert_eq!(t["media"].as_array().unwrap().len(), 6);
}

#[test]
fn w_theta_brightens_the_grazing_highlight_over_the_constant_k_s() {
    for medium in ["glass", "water", "diamond"] {
        let r = render("fresnel-sphere", json!({"medium": medium}), 80);
        let s = spheres(&r);
        assert_eq!(s[0]["fresnel"], medium);
        let (w, k) = (f(&s[0]["peak_specular"]), f(&s[1]["peak_specular"]));
        assert!(w > 1.5 * k, "{medium}: {w} vs {k}");
    }
    // For metals W(θ) hardly changes (slide "Simple Specular Reflection": W ≈ constant = k_s).
    for medium in ["gold", "silver", "aluminium"] {
        let r = render("fresnel-sphere", json!({"medium": medium}), 80);
        let s = spheres(&r);
        let (w, k) = (f(&s[0]["peak_specular"]), f(&s[1]["peak_specular"]));
        assert!((w / k - 1.0).abs() < 0.1, "{medium}: {w} vs {k}");
    }
}

#[test]
fn lamberts_law_goes_to_zero_from_both_sides_of_ninety_degrees() {
    let at = |theta: f64| {
        let r = render(
            "incidence",
            json!({"theta_deg": theta, "kd": 0.8, "il": 1.0}),
            64,
        );
        (f(&r.stats["intensity"]), r.stats["footprint"].clone())
    };
    for theta in [0.0, 30.0, 60.0, 89.0, 89.999] {
        let (i, fp) = at(theta);
        assert!((i - 0.8 * theta.to_radians().cos()).abs() < 1e-12);
        assert!((f(&fp) - 1.0 / theta.to_radians().cos()).abs() < 1e-6 * f(&fp));
        let (j, _) = at(-theta);
        assert!((i - j).abs() < 1e-15);
    }
    for theta in [90.001, 91.0, 135.0, 180.0, -180.0, -90.5] {
        let (i, fp) = at(theta);
        assert_eq!(i, 0.0, "{theta}");
        assert!(fp.is_null());
    }
    let (just_below, _) = at(90.0 - 1e-9);
    assert!(just_below > 0.0 && just_below < 1e-9);
    let curve = trace(
        "lambert-curve",
        json!({"kd": 0.5, "il": 2.0, "theta_deg": 60.0}),
    );
    for (t, i) in curve["theta_deg"]
        .as_array()
        .unwrap()
        .iter()
        .zip(curve["intensity"].as_array().unwrap())
    {
        let want = (0.5 * 2.0 * f(t).to_radians().cos()).max(0.0);
        assert!((f(i) - want).abs() < 1e-12);
    }
    assert!((f(&curve["at"]["y"]) - 0.5).abs() < 1e-12);
    // The pointer's angle, read back from the figure's own L label.
    let r = render("incidence", json!({"theta_deg": -50.0}), 200);
    let l = r.stats["labels"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["text"] == "L")
        .unwrap()
        .clone();
    let a = trace(
        "incidence-angle",
        json!({"width": 200, "height": 200, "x": l["x"], "y": l["y"]}),
    );
    assert!((f(&a["theta_deg"]) + 50.0).abs() < 1e-9);
}

#[test]
fn cos_power_lobes_narrow_as_n_grows() {
    let t = trace("cos-power", json!({"ns": [0, 1, 5, 20, 100, 1000, 1e6]}));
    let widths: Vec<f64> = t["curves"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| f(&c["half_width_deg"]))
        .collect();
    assert!(widths.windows(2).all(|w| w[0] > w[1]), "{widths:?}");
    // cos 60° = 1/2: for n = 1 the half width is 60°.
    assert!((widths[1] - 60.0).abs() < 1e-9);
    for c in t["curves"].as_array().unwrap() {
        let v: Vec<f64> = c["values"].as_array().unwrap().iter().map(f).collect();
        assert_eq!(v[0], 1.0);
        assert!(v.iter().all(|x| (0.0..=1.0).contains(x)));
        assert!(v.windows(2).all(|w| w[0] >= w[1]));
    }
}

#[test]
fn phong_blinn_uses_the_fit_and_the_fit_beats_the_classic_rule() {
    let r = render("phong-blinn", json!({"ns": 30}), 64);
    assert_eq!(r.images.len(), 3);
    let fit = &r.stats["fit"];
    assert_eq!(f(&r.stats["blinn_ns"]), f(&fit["blinn_ns"]));
    assert!(f(&fit["rmse"]) <= f(&fit["classic_rmse"]));
    assert!(f(&fit["factor"]) > 1.0);
    let classic = render("phong-blinn", json!({"ns": 30, "blinn": "classic"}), 64);
    assert_eq!(f(&classic.stats["blinn_ns"]), 120.0);
    let same = render("phong-blinn", json!({"ns": 30, "blinn": "same"}), 64);
    // The same exponent gives Blinn a much wider highlight: a larger image difference.
    assert!(f(&same.stats["rmse"]) > f(&r.stats["rmse"]));
    let custom = render(
        "phong-blinn",
        json!({"blinn": "custom", "blinn_ns": 77}),
        32,
    );
    assert_eq!(f(&custom.stats["blinn_ns"]), 77.0);
    // The query gives the same fit as the scene.
    let q = trace("blinn-fit", json!({"ns": 30}));
    assert_eq!(q["blinn_ns"], fit["blinn_ns"]);
}

#[test]
fn the_vectors_at_a_point_follow_the_slides_formulas() {
    let light = [-0.6, 0.45, 0.65];
    let r = render(
        "specular-vectors",
        json!({"scene": {"ns": 10, "blinn": "custom", "blinn_ns": 40, "lighting": {"direction": light}}, "side": 200, "x": 80.0, "y": 90.0}),
        160,
    );
    let s = &r.stats;
    assert_eq!(s["hit"], true);
    let v3 = |k: &str| DVec3::new(f(&s[k][0]), f(&s[k][1]), f(&s[k][2]));
    let (n, l, rr, v, h) = (v3("n"), v3("l"), v3("r"), v3("v"), v3("h"));
    let l_want = DVec3::from(light).normalize();
    assert!((l - l_want).length() < 1e-12 && (v - DVec3::Z).length() < 1e-15);
    assert!((rr - (2.0 * n.dot(l) * n - l)).length() < 1e-12);
    assert!((h - (l + v).normalize()).length() < 1e-12);
    let (ks, kd, ka) = (0.6, 0.35, 0.1);
    assert!((f(&s["ambient"]) - ka).abs() < 1e-12);
    assert!((f(&s["diffuse"]) - kd * n.dot(l)).abs() < 1e-12);
    assert!((f(&s["phong"]) - ks * v.dot(rr).max(0.0).powf(10.0)).abs() < 1e-9);
    assert!((f(&s["blinn"]) - ks * n.dot(h).max(0.0).powf(40.0)).abs() < 1e-9);
    assert!((f(&s["phi_deg"]) - v.dot(rr).acos().to_degrees()).abs() < 1e-9);
    assert_eq!(s["labels"].as_array().unwrap().len(), 5);
    // Off the sphere: no vectors.
    let miss = render("specular-vectors", json!({"x": 1, "y": 1}), 64);
    assert_eq!(miss.stats["hit"], false);
    assert!(miss.stats["n"].is_null());
}

#[test]
fn the_teapot_terms_switch_passes_and_the_tone_counts_clipped_pixels() {
    let all = render("illumination-teapot", json!({}), 96);
    let skipped = |r: &Rendered| -> Vec<String> {
        r.stats["skipped"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["pass"].as_str().unwrap().to_string())
            .collect()
    };
    assert!(!skipped(&all).contains(&"specular".to_string()));
    let no_spec = render("illumination-teapot", json!({"specular": false}), 96);
    assert!(skipped(&no_spec).contains(&"specular".to_string()));
    let none = render(
        "illumination-teapot",
        json!({"ambient": false, "diffuse": false, "specular": false}),
        96,
    );
    assert!(none.images[0].pixels.chunks(4).all(|p| p[..3] == [0, 0, 0]));
    // Bright lights: clamping clips many pixels, Reinhard's c/(1 + c) none at 255.
    let bright = json!({"scene": {"illumination": {"lights": [
        {"type": "directional", "direction": [-0.4, -1, 1.2], "intensity": 3},
        {"type": "directional", "direction": [1, -0.5, 0.4], "intensity": 2}]}}});
    let clamp = render("illumination-teapot", bright.clone(), 96);
    let clipped = clamp.stats["work"]["clipped_pixels"].as_u64().unwrap();
    assert!(clipped > 100, "{clipped}");
    let white = clamp.images[0]
        .pixels
        .chunks(4)
        .filter(|p| p[..3].contains(&255))
        .count() as u64;
    assert!(white >= clipped / 2);
    let mut soft = bright;
    soft["tone"] = json!("reinhard");
    let reinhard = render("illumination-teapot", soft, 96);
    assert_eq!(
        reinhard.stats["work"]["clipped_pixels"].as_u64(),
        Some(clipped)
    );
    assert!(reinhard.images[0]
        .pixels
        .chunks(4)
        .all(|p| !p[..3].contains(&255)));
}

#[test]
fn the_build_up_adds_diffuse_then_specular() {
    let r = render("build-up", json!({}), 96);
    assert_eq!(r.images.len(), 3);
    let sum = |k: usize| r.images[k].pixels.iter().map(|&b| b as u64).sum::<u64>();
    assert!(sum(0) < sum(1) && sum(1) < sum(2));
    // Each image is at least as bright as the one before, pixel by pixel.
    for k in 0..2 {
        assert!(r.images[k]
            .pixels
            .iter()
            .zip(&r.images[k + 1].pixels)
            .all(|(a, b)| a <= b));
    }
    assert_eq!(r.stats["lights"], 3);
}

#[test]
fn ambient_light_alone_gives_flat_silhouettes() {
    let r = render("ambient-scene", json!({}), 128);
    let mut colours: Vec<[u8; 3]> = r.images[0]
        .pixels
        .chunks(4)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    colours.sort();
    colours.dedup();
    // Background, the teapot's k_a·I_a and the cone's: nothing else.
    let want = |ka: f64| illum::image::to_byte((ka * 1.0) as f32);
    assert_eq!(colours, vec![[0; 3], [want(0.35); 3], [want(0.6); 3]]);
    let o = &r.stats["objects"];
    assert!((f(&o[0]["ambient"]) - 0.6).abs() < 1e-15);
    let mut n = r.images[1]
        .pixels
        .chunks(4)
        .map(|p| [p[0], p[1], p[2]])
        .collect::<Vec<_>>();
    n.sort();
    n.dedup();
    assert!(n.len() > 50);
}

#[test]
fn a_point_light_on_the_surface_renders_finite() {
    // The light sits exactly on the sphere's surface (d = 0 there; f(0) = 1).
    let scene = json!({"scene": {
        "lights": [{"type": "point", "position": [0, 0, 2.4], "intensity": 1, "attenuation": [0, 1, 1]}],
        "objects": [{"type": "sphere", "center": [0, 0, 1.4], "radius": 1}]}});
    let r = render("scene-file", scene, 64);
    assert!(r.images[0].pixels.chunks(4).any(|p| p[0] > 0));
}
