use super::*;
use crate::measure::InstantClock;
use serde_json::json;

fn session() -> Session {
    Session::new(Box::new(InstantClock::new()))
}

#[test]
fn every_scene_renders_with_its_defaults() {
    let mut s = session();
    for e in &catalog().scenes {
        let out = s.render(e.name, "{}", &Screen::new(40, 30)).unwrap();
        assert!(!out.images.is_empty(), "{}", e.name);
        for img in &out.images {
            assert_eq!((img.width, img.height), (40, 30), "{}", e.name);
        }
        // One picture of a row may be black by design (diffuse-row's k_d = 0 sphere without
        // ambient light), but not all of them.
        let lit = |img: &crate::image::RgbaImage| img.pixels.chunks(4).any(|p| p[0] > 0);
        assert!(out.images.iter().any(lit), "{}: black", e.name);
        assert!(out.stats["cache"].is_object(), "{}", e.name);
    }
}

#[test]
fn bands_assemble_into_the_frame_with_additive_work() {
    let mut s = session();
    for e in catalog().scenes.iter().filter(|e| e.bands) {
        let (w, h) = (48u32, 37u32);
        let full = s.render(e.name, "{}", &Screen::new(w, h)).unwrap();
        let mut pixels = Vec::new();
        let mut work: Option<Value> = None;
        for (b, end) in [(0, 5), (5, 6), (6, 30), (30, 37)] {
            let screen = Screen {
                rows: Some(Rows { begin: b, end }),
                ..Screen::new(w, h)
            };
            let band = s.render(e.name, "{}", &screen).unwrap();
            assert_eq!(band.images[0].height, end - b);
            pixels.extend_from_slice(&band.images[0].pixels);
            let this = band.stats["work"].clone();
            work = Some(match work {
                None => this,
                Some(acc) => add_counts(&acc, &this),
            });
        }
        assert!(pixels == full.images[0].pixels, "{}: bands differ", e.name);
        let (work, whole) = (work.unwrap(), &full.stats["work"]);
        if e.name == "raycast" {
            // Ray casting traces tiles of 16×4 pixels as packets, and a band that cuts through
            // a tile casts it as two smaller packets: the rays, the hits and their digest add up; the box and
            // triangle tests are the work the bands' packets did, near the whole frame's.
            for key in ["rays", "hits", "hit_digest"] {
                assert_eq!(work[key], whole[key], "raycast: {key}");
            }
            for key in ["tests", "node_boxes"] {
                let (a, b) = (work[key].as_f64().unwrap(), whole[key].as_f64().unwrap());
                assert!((a - b).abs() <= 0.1 * b, "raycast: {key} {a} against {b}");
            }
        } else {
            assert_eq!(work, *whole, "{}", e.name);
        }
    }
}

/// Work counts added up: numbers, and lists or objects of them, element by element.
fn add_counts(a: &Value, b: &Value) -> Value {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => Value::Object(
            x.iter()
                .map(|(k, v)| (k.clone(), add_counts(v, &y[k])))
                .collect(),
        ),
        (Value::Array(x), Value::Array(y)) => {
            Value::Array(x.iter().zip(y).map(|(p, q)| add_counts(p, q)).collect())
        }
        _ => json!(a.as_u64().unwrap() + b.as_u64().unwrap()),
    }
}

#[test]
fn the_session_keeps_the_mesh_while_the_light_moves() {
    let mut s = session();
    let screen = Screen::new(32, 32);
    let a = s
        .render("polygon-scene", r#"{"tessellation": 3}"#, &screen)
        .unwrap();
    // The mesh and the renderer's buffers.
    assert_eq!(a.stats["cache"], json!({"built": 2, "reused": 0}));
    let b = s
        .render(
            "polygon-scene",
            r#"{"tessellation": 3, "illumination": {"lights": [{"type": "directional", "direction": [1, 0, 1]}]}}"#,
            &screen,
        )
        .unwrap();
    assert_eq!(b.stats["cache"], json!({"built": 0, "reused": 2}));
    assert_ne!(a.images[0], b.images[0]);
    let c = s
        .render("polygon-scene", r#"{"tessellation": 4}"#, &screen)
        .unwrap();
    assert_eq!(c.stats["cache"], json!({"built": 1, "reused": 1}));
}

#[test]
fn every_trace_runs_with_its_defaults() {
    let mut s = session();
    for t in &catalog().traces {
        let v = s.trace(t.name, "{}").unwrap();
        assert!(!v.is_null(), "{}", t.name);
    }
    let g = s.trace("gouraud", "{}").unwrap();
    assert!(g["trace"]["scanlines"].as_array().unwrap().len() > 3);
}

#[test]
fn bad_requests_are_errors_that_name_what_is_wrong() {
    let mut s = session();
    let screen = Screen::new(8, 8);
    let mut err = |name: &str, p: &str| s.render(name, p, &screen).unwrap_err().to_string();
    assert_eq!(
        err("lambert-sphere", r#"{"light": [1e7, 0, 0]}"#),
        "light[0]: must lie in [-1e6, 1e6], got 1e7"
    );
    assert!(err("nope", "{}").starts_with("unknown scene 'nope' (known: lambert-sphere"));
    assert!(err("teapot", r#"{"mesh": "sphere"}"#).starts_with("mesh: must be \"teapot\""));
    assert_eq!(
        err("lambert-sphere", "[]"),
        "lambert-sphere parameters: must be a JSON object"
    );
    assert!(err(
        "polygon-scene",
        r#"{"illumination": {"material": {"kdd": 1}}}"#
    )
    .starts_with("illumination.material.kdd: unknown field"));
    let bad_rows = Screen {
        rows: Some(Rows { begin: 3, end: 3 }),
        ..screen
    };
    assert!(s.render("lambert-sphere", "{}", &bad_rows).is_err());
    assert!(s.trace("gouraud", r#"{"width": 0}"#).is_err());
}

#[test]
fn links_are_restored_by_the_core_field_by_field() {
    let c = catalog();
    let out = c
        .sanitize(
            "lambert-sphere",
            &json!({"kd": 0.4, "light": [1e7, 0, 0], "x": 1}),
        )
        .unwrap();
    assert_eq!(out.value["kd"], json!(0.4));
    assert_eq!(
        out.value["light"],
        c.scene("lambert-sphere").unwrap().defaults["light"]
    );
    assert_eq!(out.problems.len(), 2, "{:?}", out.problems);
    // Every accepted state renders.
    let mut s = session();
    s.render("lambert-sphere", &out.value.to_string(), &Screen::new(8, 8))
        .unwrap();
    // The alias keeps its fixed field.
    let t = c.sanitize("teapot", &json!({"mesh": "sphere"})).unwrap();
    assert_eq!(t.value["mesh"], json!("teapot"));
}

/// Every field of every entry's defaults is described by its spec, so nothing a link or a scene
/// file can set goes unchecked.
#[test]
fn specs_cover_every_default_field() {
    fn walk(path: &str, kind: &Kind, v: &Value) {
        match (kind, v) {
            (Kind::Object { fields }, Value::Object(o)) => {
                for (k, x) in o {
                    let f = fields
                        .iter()
                        .find(|f| &f.name == k)
                        .unwrap_or_else(|| panic!("{path}.{k} has no spec"));
                    walk(&format!("{path}.{k}"), &f.kind, x);
                }
            }
            (Kind::Optional { inner }, v) if !v.is_null() => walk(path, inner, v),
            _ => {}
        }
        kind.check(path, v)
            .unwrap_or_else(|e| panic!("default {path} fails its spec: {e}"));
    }
    let l = catalog().listing();
    for e in l.scenes.iter().chain(&l.traces) {
        walk(&e.name, &e.spec, &e.defaults);
    }
}

#[test]
fn experiments_run_in_steps() {
    let mut s = session();
    let name = "lambert-supersampling";
    let n = catalog()
        .experiments
        .iter()
        .find(|e| e.name == name)
        .unwrap()
        .settings
        .len();
    let mut steps = 0;
    loop {
        let step = s.experiment_step(name, "{}").unwrap();
        steps += 1;
        if step.done {
            assert_eq!(step.curve.points.len(), n);
            break;
        }
        assert!(steps <= n + 1);
    }
    // One step for the reference, one per setting.
    assert_eq!(steps, n + 1);
}

/// The light the `highlight-light` query returns for a pixel puts the brightest point of a
/// Phong-shaded sphere on that pixel (found here by scanning the rendered image).
#[test]
fn a_highlight_lands_where_the_pointer_asks() {
    let mut s = session();
    let scene = json!({"mesh": "sphere", "tessellation": 64,
        "illumination": {"material": {"kd": 0.0, "ks": 1.0, "ns": 400}}});
    for (x, y) in [(60.5, 70.5), (50.5, 60.5), (72.5, 80.5)] {
        let q = json!({"scene": scene, "width": 128, "height": 128, "x": x, "y": y});
        let a = s.trace("highlight-light", &q.to_string()).unwrap();
        assert_eq!(a["hit"], true, "({x}, {y}): {a}");
        let mut params = scene.clone();
        params["illumination"]["lights"] =
            json!([{"type": "directional", "direction": a["light"]}]);
        let img = &s
            .render("polygon-scene", &params.to_string(), &Screen::new(128, 128))
            .unwrap()
            .images[0];
        let brightest = (0..128 * 128).max_by_key(|&k| img.pixels[4 * k]).unwrap();
        let (bx, by) = (
            (brightest % 128) as f64 + 0.5,
            (brightest / 128) as f64 + 0.5,
        );
        assert!(
            (bx - x).abs() <= 2.0 && (by - y).abs() <= 2.0,
            "asked for ({x}, {y}), brightest at ({bx}, {by})"
        );
    }
    // Off the object: no light.
    let off = json!({"scene": scene, "width": 128, "height": 128, "x": 2.5, "y": 2.5});
    assert_eq!(
        s.trace("highlight-light", &off.to_string()).unwrap()["hit"],
        false
    );
}
