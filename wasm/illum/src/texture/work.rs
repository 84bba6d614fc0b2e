//! Work left out, counted: every algorithm of the module that can skip a pass, a test or a level
//! says how often it did and why, so a widget can show it and a test can assert it.

use serde::Serialize;

/// One kind of skipped work, how often it was skipped, and the reason.
/// (In TypeScript `SkippedWork`: the scene's `Skipped` names a pass, this a counted kind.)
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, ts_rs::TS)]
#[ts(rename = "SkippedWork")]
pub struct Skipped {
    pub work: &'static str,
    pub reason: &'static str,
    pub count: u64,
}

/// The skipped work of one run, one entry per kind, in the order first seen.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, ts_rs::TS)]
#[serde(transparent)]
pub struct Skips(pub Vec<Skipped>);

impl Skips {
    /// Counts `n` more skips of `work` for `reason`.
    pub fn add(&mut self, work: &'static str, reason: &'static str, n: u64) {
        if n == 0 {
            return;
        }
        match self
            .0
            .iter_mut()
            .find(|s| s.work == work && s.reason == reason)
        {
            Some(s) => s.count += n,
            None => self.0.push(Skipped {
                work,
                reason,
                count: n,
            }),
        }
    }

    /// How often `work` was skipped, for any reason.
    pub fn count(&self, work: &str) -> u64 {
        self.0
            .iter()
            .filter(|s| s.work == work)
            .map(|s| s.count)
            .sum()
    }

    /// Adds every entry of `other`.
    pub fn merge(&mut self, other: &Skips) {
        for s in &other.0 {
            self.add(s.work, s.reason, s.count);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_accumulate_per_kind_and_reason() {
        let mut s = Skips::default();
        s.add("level", "magnification", 2);
        s.add("level", "coarsest", 1);
        s.add("level", "magnification", 3);
        s.add("table", "never", 0);
        assert_eq!(s.0.len(), 2);
        assert_eq!(s.count("level"), 6);
        let mut t = Skips::default();
        t.merge(&s);
        assert_eq!(t, s);
    }
}
