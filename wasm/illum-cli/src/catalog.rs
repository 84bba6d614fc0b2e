//! `illum catalog [--json]`: every scene, trace and experiment, with defaults and parameter specs.

use crate::Output;
use illum::catalog::catalog;

#[derive(clap::Args)]
pub struct Args {
    /// Print one JSON object (`{"scenes": [...], "traces": [...], "experiments": [...]}`).
    #[arg(long)]
    pub json: bool,
}

pub fn run(_: &Args) -> Result<Output, String> {
    let listing = catalog().listing();
    let mut text = String::new();
    for (title, entries) in [("scenes", &listing.scenes), ("traces", &listing.traces)] {
        text += &format!("{title}:\n");
        for e in entries {
            text += &format!("  {:<18} {}\n", e.name, e.about);
        }
    }
    text += "experiments:\n";
    for e in &listing.experiments {
        text += &format!("  {:<28} {}\n", e.name, e.knob);
    }
    Ok(Output {
        json: serde_json::to_value(&listing).map_err(|e| e.to_string())?,
        text,
    })
}
