//! Running the `illum` binary, for every test of the suite.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Once;

/// The folder for the files of the tests named `name`, fresh for this run: under cargo's
/// scratch folder for integration tests (in the target folder, not the system's temporary
/// one), in a folder of this process. The first call removes the folders of earlier runs.
pub fn scratch(name: &str) -> PathBuf {
    static EARLIER_RUNS_REMOVED: Once = Once::new();
    let root = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let mine = format!("illum-cli-tests-{}", std::process::id());
    EARLIER_RUNS_REMOVED.call_once(|| {
        for entry in std::fs::read_dir(root).into_iter().flatten().flatten() {
            let file = entry.file_name();
            let file = file.to_string_lossy();
            if file.starts_with("illum-cli-tests-") && file != mine {
                std::fs::remove_dir_all(entry.path()).ok();
            }
        }
    });
    let dir = root.join(mine).join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the `illum` binary with `args`.
pub fn illum(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_illum"))
        .args(args)
        .output()
        .expect("run illum")
}

/// Runs `illum` expecting success and exactly one JSON object on stdout.
pub fn json(args: &[&str]) -> serde_json::Value {
    let out = illum(args);
    // The arguments and what the run said, not only that it failed.
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    one_json(&out)
}

/// The one JSON object a successful run printed.
pub fn one_json(out: &std::process::Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout.clone()).unwrap();
    assert_eq!(text.trim().lines().count(), 1, "{text}");
    let v: serde_json::Value = serde_json::from_str(text.trim()).unwrap();
    assert!(v.is_object());
    v
}

/// Runs `illum`: its exit status, what it printed as JSON (null if not JSON) and its stderr.
pub fn outcome(args: &[&str]) -> (Option<i32>, serde_json::Value, String) {
    let out = illum(args);
    let stdout = String::from_utf8(out.stdout).unwrap();
    let v = serde_json::from_str(stdout.trim()).unwrap_or(serde_json::Value::Null);
    (out.status.code(), v, String::from_utf8(out.stderr).unwrap())
}

/// Runs `illum` expecting exit status 2, nothing on stdout and one line on stderr; returns it.
pub fn refused(args: &[&str]) -> String {
    let out = illum(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    assert!(out.stdout.is_empty(), "{args:?}");
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    assert!(
        err.starts_with("illum: ") && !err.contains("panicked"),
        "{err}"
    );
    err
}
