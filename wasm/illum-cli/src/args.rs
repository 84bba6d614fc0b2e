//! Parsing of the flag values several subcommands share: numbers and `x,y,z` vectors, with
//! one-line messages that name the flag and quote at most a short piece of what was given.

use glam::DVec3;

/// A user's text shortened for a message (a megabyte-long argument stays one short line).
pub fn clip(text: &str) -> String {
    const MAX: usize = 40;
    if text.chars().count() <= MAX {
        text.to_string()
    } else {
        format!("{}…", text.chars().take(MAX).collect::<String>())
    }
}

/// Parses one number of flag `flag`.
pub fn parse_number(flag: &str, text: &str) -> Result<f64, String> {
    text.trim()
        .parse::<f64>()
        .map_err(|_| format!("{flag}: '{}' is not a number", clip(text)))
}

/// Parses `x,y,z` for flag `flag` (finite components).
pub fn parse_vec3(flag: &str, text: &str) -> Result<DVec3, String> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("{flag}: expected x,y,z, got '{}'", clip(text)));
    }
    let mut v = [0.0; 3];
    for (slot, p) in v.iter_mut().zip(&parts) {
        *slot = parse_number(flag, p)?;
    }
    let v = DVec3::from(v);
    if !v.is_finite() {
        return Err(format!("{flag}: must be finite, got '{}'", clip(text)));
    }
    Ok(v)
}
