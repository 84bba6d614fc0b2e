//! Step traces: the numbers a step-by-step widget shows, recorded while the real algorithm runs.
//!
//! An algorithm that can be traced takes a `&mut impl Recorder<Step>` and hands it each step as a
//! closure. [`NoTrace`] drops the closures unevaluated (the interactive path pays nothing); a
//! `Vec<Step>` evaluates and keeps them.

/// Receives the steps of a traced algorithm.
pub trait Recorder<S> {
    fn record(&mut self, step: impl FnOnce() -> S);
}

/// The recorder of an untraced run.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoTrace;

impl<S> Recorder<S> for NoTrace {
    #[inline(always)]
    fn record(&mut self, _step: impl FnOnce() -> S) {}
}

impl<S> Recorder<S> for Vec<S> {
    fn record(&mut self, step: impl FnOnce() -> S) {
        self.push(step());
    }
}
