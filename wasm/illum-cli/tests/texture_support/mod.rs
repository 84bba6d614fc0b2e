//! Helpers shared by the CLI tests of the texture subcommands (`texfilter`, `texmap`).

use std::process::Command;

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
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.trim().lines().count(), 1, "{text}");
    let v: serde_json::Value = serde_json::from_str(text.trim()).unwrap();
    assert!(v.is_object());
    v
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
