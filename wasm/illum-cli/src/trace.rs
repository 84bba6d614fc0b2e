//! `illum trace --name NAME [--params JSON] [--json]`: a step trace of the catalog (what a
//! stepper widget replays), e.g. `gouraud`, `phong-normals`, `scanline-profile`.

use crate::Output;
use illum::catalog::Session;
use illum::measure::InstantClock;
use serde_json::json;

#[derive(clap::Args)]
pub struct Args {
    /// The trace (`illum catalog` lists them).
    #[arg(long)]
    pub name: String,
    /// Its parameters as a JSON object (`illum catalog --json` lists the defaults).
    #[arg(long, default_value = "{}")]
    pub params: String,
    /// Print one JSON object instead of indented JSON text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: &Args) -> Result<Output, String> {
    let mut session = Session::new(Box::new(InstantClock::new()));
    let trace = session
        .trace(&a.name, &a.params)
        .map_err(|e| e.to_string())?;
    let object = json!({"name": a.name, "trace": trace});
    let text = serde_json::to_string_pretty(&object).unwrap_or_default() + "\n";
    Ok(Output { json: object, text })
}
