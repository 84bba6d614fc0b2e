//! The one error type of the core. Every message names what was wrong, so the CLI can print it on
//! one line and a widget can show it next to the control that caused it.

use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A parameter outside its documented range; `path` names it (`kd`, `light.direction`, …).
    InvalidParameter { path: String, message: String },
    /// Something that is not a parameter value: an unknown scene, a malformed file.
    Invalid(String),
}

impl Error {
    pub fn param(path: impl Into<String>, message: impl Into<String>) -> Self {
        Error::InvalidParameter {
            path: path.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter { path, message } => write!(f, "{path}: {message}"),
            Error::Invalid(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for Error {}

/// The text of a panic's payload (`panic!` with a literal or a formatted message), for the panic
/// hooks of the CLI and of the wasm bindings, which turn a panic into one line for the user.
pub fn panic_message(info: &std::panic::PanicHookInfo<'_>) -> String {
    let payload = info.payload();
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// A number as a message shows it: short in every case (`1e308`, not 309 digits; `1e-9`, not a
/// string of zeros), exact for the short decimals a user types (`0.25`, `1.5`, `4096`).
pub fn fmt_num(v: f64) -> String {
    let a = v.abs();
    if v.is_finite() && a != 0.0 && !(1e-4..1e6).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Checks that `value` is finite and within `[lo, hi]`, naming `path` otherwise.
pub fn check_range(path: &str, value: f64, lo: f64, hi: f64) -> Result<(), Error> {
    if !value.is_finite() {
        return Err(Error::param(
            path,
            format!("must be a finite number, got {}", fmt_num(value)),
        ));
    }
    if value < lo || value > hi {
        return Err(Error::param(
            path,
            format!(
                "must lie in [{}, {}], got {}",
                fmt_num(lo),
                fmt_num(hi),
                fmt_num(value)
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_check_names_the_field() {
        let e = check_range("kd", 1.5, 0.0, 1.0).unwrap_err();
        assert_eq!(e.to_string(), "kd: must lie in [0, 1], got 1.5");
        assert!(check_range("kd", f64::NAN, 0.0, 1.0).is_err());
        assert!(check_range("kd", 1.0, 0.0, 1.0).is_ok());
        assert_eq!(
            check_range("x", 1e308, -1e6, 1e6).unwrap_err().to_string(),
            "x: must lie in [-1e6, 1e6], got 1e308"
        );
    }

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(fmt_num(0.25), "0.25");
        assert_eq!(fmt_num(4096.0), "4096");
        assert_eq!(fmt_num(0.0), "0");
        assert_eq!(fmt_num(1e308), "1e308");
        assert_eq!(fmt_num(-2.5e-9), "-2.5e-9");
        assert_eq!(fmt_num(f64::NAN), "NaN");
        assert_eq!(fmt_num(f64::INFINITY), "inf");
    }
}
