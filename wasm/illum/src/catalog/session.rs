//! A session: the state that outlives one request. It keeps what is expensive to build —
//! tessellated meshes, experiments with their references and measured points — under a key, so
//! that while only a light, the camera or a material changes nothing is rebuilt. The browser
//! worker holds one session per wasm instance, the CLI one per run.

use super::{catalog, Rendered, Screen};
use crate::error::Error;
use crate::measure::{experiments, Clock, Curve, Experiment, Progress};
use serde::Serialize;
use serde_json::Value;
use std::any::Any;
use std::cell::RefCell;
use std::rc::Rc;

/// How many built things a session keeps (least recently used ones go first).
pub const CAPACITY: usize = 12;

/// What a request found in the session's store and what it had to build.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, ts_rs::TS)]
pub struct CacheUse {
    pub built: u32,
    pub reused: u32,
}

/// One step of an experiment run in steps, and the curve so far.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct ExperimentStep {
    pub curve: Curve,
    pub done: bool,
}

pub struct Session {
    store: Vec<(String, Rc<dyn Any>)>,
    clock: Box<dyn Clock>,
    used: CacheUse,
}

impl Session {
    /// A session timing with `clock` (`InstantClock` natively, `performance.now()` in the
    /// browser).
    pub fn new(clock: Box<dyn Clock>) -> Session {
        Session {
            store: Vec::new(),
            clock,
            used: CacheUse::default(),
        }
    }

    /// Seconds on the session's clock.
    pub fn now(&self) -> f64 {
        self.clock.now_seconds()
    }

    pub fn clock(&self) -> &dyn Clock {
        self.clock.as_ref()
    }

    /// The thing stored under `key`, or `build()`'s result, stored for the next request. A
    /// failed build stores nothing.
    pub fn cached<T: 'static>(
        &mut self,
        key: &str,
        build: impl FnOnce() -> Result<T, Error>,
    ) -> Result<Rc<T>, Error> {
        if let Some(pos) = self.store.iter().position(|(k, _)| k == key) {
            let entry = self.store.remove(pos);
            if let Ok(t) = entry.1.clone().downcast::<T>() {
                self.store.push(entry);
                self.used.reused += 1;
                return Ok(t);
            }
        }
        let t = Rc::new(build()?);
        self.used.built += 1;
        if self.store.len() >= CAPACITY {
            self.store.remove(0);
        }
        self.store.push((key.to_string(), t.clone()));
        Ok(t)
    }

    /// The thing stored under `key`, if there is one of type `T` (counted as reused): for a
    /// build that needs the session itself, which [`Session::cached`]'s closure cannot borrow.
    pub fn peek<T: 'static>(&mut self, key: &str) -> Option<Rc<T>> {
        let pos = self.store.iter().position(|(k, _)| k == key)?;
        let t = self.store[pos].1.clone().downcast::<T>().ok()?;
        let entry = self.store.remove(pos);
        self.store.push(entry);
        self.used.reused += 1;
        Some(t)
    }

    /// Forgets everything built.
    pub fn clear(&mut self) {
        self.store.clear();
    }

    /// Renders catalog scene `name` with its parameters (a JSON text) on `screen`. The stats
    /// gain a field `cache` with what this request built and reused.
    pub fn render(&mut self, name: &str, params: &str, screen: &Screen) -> Result<Rendered, Error> {
        let entry = catalog().scene(name)?;
        let value = parse_object(name, params)?;
        self.used = CacheUse::default();
        let mut out = entry.render(self, value, screen)?;
        if let Value::Object(o) = &mut out.stats {
            o.insert(
                "cache".into(),
                serde_json::to_value(self.used).unwrap_or_default(),
            );
        }
        Ok(out)
    }

    /// Runs catalog trace `name` with its parameters (a JSON text) and returns the trace.
    pub fn trace(&mut self, name: &str, params: &str) -> Result<Value, Error> {
        let entry = catalog().trace(name)?;
        let value = parse_object(name, params)?;
        (entry.run)(self, value)
    }

    /// Runs the next step of experiment `name` built on `params` (the widget's state): the
    /// reference first, then one setting per call; the experiment and its points so far are kept
    /// under the name and parameters, so the calls continue one run. Once done, the next call
    /// starts a fresh run (a re-measurement).
    pub fn experiment_step(&mut self, name: &str, params: &str) -> Result<ExperimentStep, Error> {
        type Run = RefCell<(Experiment, Progress)>;
        let key = format!("experiment:{name}:{params}");
        let run: Rc<Run> = self.cached(&key, || {
            Ok(RefCell::new((
                experiments::by_name(name, params)?,
                Progress::default(),
            )))
        })?;
        let mut guard = run.borrow_mut();
        let (e, progress) = &mut *guard;
        if progress.is_done(e) {
            *progress = Progress::default();
        }
        progress.step(e, self.clock.as_ref());
        Ok(ExperimentStep {
            curve: progress.curve(e),
            done: progress.is_done(e),
        })
    }

    /// The whole experiment at once (the CLI's report, a test).
    pub fn experiment(&mut self, name: &str, params: &str) -> Result<Curve, Error> {
        let e = experiments::by_name(name, params)?;
        Ok(crate::measure::run(&e, self.clock.as_ref()))
    }
}

fn parse_object(name: &str, text: &str) -> Result<Value, Error> {
    let v: Value = serde_json::from_str(text).map_err(|e| {
        let s = e.to_string();
        let s = s.split(" at line ").next().unwrap_or(&s).to_string();
        Error::Invalid(format!("{name} parameters: not valid JSON ({s})"))
    })?;
    if !v.is_object() {
        return Err(Error::Invalid(format!(
            "{name} parameters: must be a JSON object"
        )));
    }
    Ok(v)
}
