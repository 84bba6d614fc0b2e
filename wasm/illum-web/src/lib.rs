//! Thin wasm-bindgen bindings of the Illum core for the browser worker: one [`Engine`] per
//! worker holds a session of the core's catalog; requests come in as a catalog name and JSON
//! parameters, pixels go out as RGBA bytes (the worker transfers the buffer), stats, traces and
//! curves as JSON text. No algorithm and no dispatch table live here: every name is looked up in
//! `illum::catalog`.

use illum::catalog::{catalog, Screen, Session};
use illum::image::{RgbaImage, Rows};
use illum::measure::Clock;
use std::sync::Mutex;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    /// `performance.now()` in milliseconds; exists in windows and in workers.
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn performance_now() -> f64;
}

/// The message of the last panic, kept for the worker to read after the trap.
static LAST_PANIC: Mutex<String> = Mutex::new(String::new());

#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        let msg = illum::error::panic_message(info);
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        if let Ok(mut last) = LAST_PANIC.lock() {
            *last = format!("{msg}{place}");
        }
    }));
}

/// The message of the panic that trapped the module, or "" when there was none.
#[wasm_bindgen]
pub fn take_panic_message() -> String {
    LAST_PANIC
        .lock()
        .map(|mut m| std::mem::take(&mut *m))
        .unwrap_or_default()
}

/// A test-only request: panics with the given message so that the recovery path can be tested.
#[wasm_bindgen]
pub fn test_panic(message: &str) {
    panic!("test panic: {message}");
}

/// The catalog's listing (names, defaults, parameter specs) as JSON.
#[wasm_bindgen]
pub fn catalog_json() -> String {
    serde_json::to_string(&catalog().listing()).unwrap_or_default()
}

/// One rendered frame (or band of one): one or more RGBA images plus the stats as JSON.
#[wasm_bindgen]
pub struct Frame {
    images: Vec<RgbaImage>,
    stats: String,
}

#[wasm_bindgen]
impl Frame {
    pub fn image_count(&self) -> usize {
        self.images.len()
    }
    /// Width of image `i` (0 when there is no such image).
    pub fn width(&self, i: usize) -> u32 {
        self.images.get(i).map_or(0, |m| m.width)
    }
    pub fn height(&self, i: usize) -> u32 {
        self.images.get(i).map_or(0, |m| m.height)
    }
    /// Moves the pixels of image `i` out (a `Uint8Array` on the JS side, ready to transfer).
    pub fn take_pixels(&mut self, i: usize) -> Vec<u8> {
        self.images
            .get_mut(i)
            .map(|m| std::mem::take(&mut m.pixels))
            .unwrap_or_default()
    }
    pub fn stats_json(&self) -> String {
        self.stats.clone()
    }
}

struct PerformanceClock;

impl Clock for PerformanceClock {
    fn now_seconds(&self) -> f64 {
        performance_now() / 1000.0
    }
}

/// The core's session for one worker: it keeps built meshes and experiment runs between
/// requests.
#[wasm_bindgen]
pub struct Engine {
    session: Session,
}

fn js_err(e: String) -> JsError {
    JsError::new(&e)
}

#[wasm_bindgen]
impl Engine {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Engine {
        Engine::with_clock(Box::new(PerformanceClock))
    }

    /// Renders catalog scene `name` with its JSON parameters on a `width × height` screen,
    /// the rows `row_begin .. row_end` of it (`row_end = 0`: all rows).
    pub fn render(
        &mut self,
        name: &str,
        params_json: &str,
        width: u32,
        height: u32,
        row_begin: u32,
        row_end: u32,
    ) -> Result<Frame, JsError> {
        self.render_frame(name, params_json, width, height, row_begin, row_end)
            .map_err(js_err)
    }

    /// Runs catalog trace `name` and returns the recorded steps as JSON.
    pub fn trace(&mut self, name: &str, params_json: &str) -> Result<String, JsError> {
        self.trace_json(name, params_json).map_err(js_err)
    }

    /// Runs the next step of an experiment (timed in the browser); returns `{curve, done}` JSON.
    pub fn experiment_step(&mut self, name: &str, params_json: &str) -> Result<String, JsError> {
        self.experiment_step_json(name, params_json).map_err(js_err)
    }

    /// A link's state for entry `name` restored by the core: `{value, problems}` JSON.
    pub fn sanitize(&self, name: &str, raw_json: &str) -> Result<String, JsError> {
        sanitize_json(name, raw_json).map_err(js_err)
    }
}

impl Default for Engine {
    fn default() -> Self {
        Engine::new()
    }
}

// The bodies of the bindings, as plain Rust so that they are tested natively.
impl Engine {
    pub fn with_clock(clock: Box<dyn Clock>) -> Engine {
        Engine {
            session: Session::new(clock),
        }
    }

    pub fn render_frame(
        &mut self,
        name: &str,
        params_json: &str,
        width: u32,
        height: u32,
        row_begin: u32,
        row_end: u32,
    ) -> Result<Frame, String> {
        let rows = (row_end != 0).then_some(Rows {
            begin: row_begin,
            end: row_end,
        });
        let screen = Screen {
            width,
            height,
            rows,
        };
        let out = self
            .session
            .render(name, params_json, &screen)
            .map_err(|e| e.to_string())?;
        Ok(Frame {
            images: out.images,
            stats: out.stats.to_string(),
        })
    }

    pub fn trace_json(&mut self, name: &str, params_json: &str) -> Result<String, String> {
        self.session
            .trace(name, params_json)
            .map(|v| v.to_string())
            .map_err(|e| e.to_string())
    }

    pub fn experiment_step_json(
        &mut self,
        name: &str,
        params_json: &str,
    ) -> Result<String, String> {
        let step = self
            .session
            .experiment_step(name, params_json)
            .map_err(|e| e.to_string())?;
        serde_json::to_string(&step).map_err(|e| e.to_string())
    }
}

pub fn sanitize_json(name: &str, raw_json: &str) -> Result<String, String> {
    // A link that is not JSON at all is sanitized like any other non-object: defaults, named.
    let raw = serde_json::from_str(raw_json).unwrap_or(serde_json::Value::String(String::new()));
    let out = catalog().sanitize(name, &raw).map_err(|e| e.to_string())?;
    serde_json::to_string(&out).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use illum::measure::InstantClock;

    fn engine() -> Engine {
        Engine::with_clock(Box::new(InstantClock::new()))
    }

    #[test]
    fn render_moves_pixels_out_once() {
        let mut e = engine();
        let mut f = e
            .render_frame("lambert-sphere", "{}", 16, 12, 0, 0)
            .unwrap();
        assert_eq!((f.image_count(), f.width(0), f.height(0)), (1, 16, 12));
        assert_eq!(f.take_pixels(0).len(), 16 * 12 * 4);
        assert!(f.take_pixels(0).is_empty());
        assert_eq!((f.width(7), f.take_pixels(7).len()), (0, 0));
        let stats: serde_json::Value = serde_json::from_str(&f.stats_json()).unwrap();
        assert!(stats["work"]["shaded_samples"].as_u64().unwrap() > 0);
    }

    #[test]
    fn a_band_has_the_band_height() {
        let mut e = engine();
        let f = e
            .render_frame("polygon-scene", "{}", 32, 24, 8, 20)
            .unwrap();
        assert_eq!((f.width(0), f.height(0)), (32, 12));
        assert!(e
            .render_frame("polygon-scene", "{}", 32, 24, 20, 8)
            .is_err());
    }

    #[test]
    fn errors_are_one_line_messages() {
        let mut e = engine();
        let msg = e.render_frame("nope", "{}", 8, 8, 0, 0).err().unwrap();
        assert!(msg.starts_with("unknown scene 'nope'"), "{msg}");
        let msg = e.trace_json("gouraud", "{").unwrap_err();
        assert!(
            msg.contains("not valid JSON") && !msg.contains('\n'),
            "{msg}"
        );
    }

    #[test]
    fn traces_experiments_and_links_are_json() {
        let mut e = engine();
        let t: serde_json::Value =
            serde_json::from_str(&e.trace_json("gouraud", "{}").unwrap()).unwrap();
        assert!(t["pixels"].as_array().unwrap().len() > 10);
        let s: serde_json::Value = serde_json::from_str(
            &e.experiment_step_json("lambert-supersampling", "{}")
                .unwrap(),
        )
        .unwrap();
        assert_eq!(s["done"], false);
        let l: serde_json::Value =
            serde_json::from_str(&sanitize_json("lambert-sphere", "{\"kd\": 9}").unwrap()).unwrap();
        assert_eq!(l["value"]["kd"], 0.8);
        assert_eq!(l["problems"].as_array().unwrap().len(), 1);
        let junk: serde_json::Value =
            serde_json::from_str(&sanitize_json("lambert-sphere", "not json").unwrap()).unwrap();
        assert_eq!(junk["problems"].as_array().unwrap().len(), 1);
        let listing: serde_json::Value = serde_json::from_str(&catalog_json()).unwrap();
        assert!(listing["scenes"].as_array().unwrap().len() >= 4);
    }
}
