//! `illum`: the command-line face of the Illum core. Every subcommand takes `--json` and then
//! prints exactly one JSON object on stdout; bad input exits with status 2 and one line on stderr.

mod args;
mod cast;
mod catalog;
mod formfactor;
mod fresnel;
mod gouraud;
mod intersect;
mod memory;
mod radiosity;
mod raybench;
mod raydef;
mod render;
mod report;
mod shade;
mod texfilter;
mod texmap;
mod trace;

use clap::{Parser, Subcommand};

#[global_allocator]
static ALLOCATOR: memory::ExitOnFailure = memory::ExitOnFailure;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "illum",
    version,
    about = "Illum: the lecture's algorithms from a shell"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The illumination model at one point (ambient, diffuse, specular), in f64.
    Shade(shade::Args),
    /// The Fresnel reflectance of an interface, exact and by Schlick, in f64.
    Fresnel(fresnel::Args),
    /// Render a scene of the catalog or a scene file to a PNG file.
    Render(render::Args),
    /// Run a step trace of the catalog and print its steps.
    Trace(trace::Args),
    /// List every scene, trace and experiment with its defaults.
    Catalog(catalog::Args),
    /// Run every error-against-run-time experiment and print the table.
    Report(report::Args),
    /// Gouraud-shade one screen triangle as the slides do (direct or incremental), in f64.
    Gouraud(gouraud::Args),
    /// The form factor from one patch to another (analytic, hemicube or Monte Carlo), in f64.
    Formfactor(formfactor::Args),
    /// Solve a radiosity scene (the Cornell box, the furnace or a JSON file).
    Radiosity(radiosity::Args),
    /// Intersect one ray with one object by the slides' formulas (naive or stable, f32 or f64).
    Intersect(intersect::Args),
    /// The closest hit of every ray of a rays file with a scene's objects.
    Cast(cast::Args),
    /// Rays per second of casting a rays file into a scene (best of several runs).
    Raybench(raybench::Args),
    /// Write the bunny scene and the rays of raydef.json, the benchmark of ray casting.
    Raydef(raydef::Args),
    /// Filter a minified texture (nearest, bilinear, mip-map, summed-area table or the exact
    /// reference) and report its RMSE against the exact area average and its time.
    Texfilter(texfilter::Args),
    /// Map between a surface point and texture space on the quarter cylinder of the slides.
    Texmap(texmap::Args),
}

/// What a subcommand hands back: its JSON object, and the human-readable text for the terminal.
pub struct Output {
    pub json: serde_json::Value,
    pub text: String,
}

/// The message as one short line for stderr: its first line, at most 300 characters (an
/// error about a megabyte-long argument stays readable).
fn one_line(msg: &str) -> String {
    const MAX: usize = 300;
    let first = msg.lines().next().unwrap_or("error");
    if first.chars().count() <= MAX {
        first.to_string()
    } else {
        format!("{}…", first.chars().take(MAX).collect::<String>())
    }
}

fn main() -> ExitCode {
    // A panic is a bug, but the user still gets one line and status 2, not a backtrace.
    std::panic::set_hook(Box::new(|info| {
        let msg = illum::error::panic_message(info);
        eprintln!("illum: internal error: {}", one_line(&msg));
    }));
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                print!("{e}");
                return ExitCode::SUCCESS;
            }
            let rendered = e.to_string();
            // clap's message spans several lines; the first one or two (when the first ends in
            // a colon, the list that follows) say what is wrong.
            let mut lines = rendered.lines().map(str::trim).filter(|l| !l.is_empty());
            let mut line = lines.next().unwrap_or("invalid arguments").to_string();
            if line.ends_with(':') {
                if let Some(next) = lines.next() {
                    line = format!("{line} {next}");
                }
            }
            eprintln!("illum: {}", one_line(line.trim_start_matches("error: ")));
            return ExitCode::from(2);
        }
    };
    let json = match &cli.command {
        Command::Render(a) => a.json,
        Command::Shade(a) => a.json,
        Command::Fresnel(a) => a.json,
        Command::Trace(a) => a.json,
        Command::Catalog(a) => a.json,
        Command::Report(a) => a.json,
        Command::Gouraud(a) => a.json,
        Command::Formfactor(a) => a.json,
        Command::Radiosity(a) => a.json,
        Command::Intersect(a) => a.json(),
        Command::Cast(a) => a.json,
        Command::Raybench(a) => a.json,
        Command::Raydef(a) => a.json,
        Command::Texfilter(a) => a.json,
        Command::Texmap(a) => a.json(),
    };
    let outcome = std::panic::catch_unwind(|| match &cli.command {
        Command::Render(a) => render::run(a),
        Command::Shade(a) => shade::run(a),
        Command::Fresnel(a) => fresnel::run(a),
        Command::Trace(a) => trace::run(a),
        Command::Catalog(a) => catalog::run(a),
        Command::Report(a) => report::run(a),
        Command::Gouraud(a) => gouraud::run(a),
        Command::Formfactor(a) => formfactor::run(a),
        Command::Radiosity(a) => radiosity::run(a),
        Command::Intersect(a) => intersect::run(a),
        Command::Cast(a) => cast::run(a),
        Command::Raybench(a) => raybench::run(a),
        Command::Raydef(a) => raydef::run(a),
        Command::Texfilter(a) => texfilter::run(a),
        Command::Texmap(a) => texmap::run(a),
    });
    match outcome {
        Ok(Ok(out)) => {
            use std::io::Write;
            let mut stdout = std::io::stdout().lock();
            let written = if json {
                writeln!(stdout, "{}", out.json)
            } else {
                write!(stdout, "{}", out.text)
            };
            // A write that fails (a full disk, a closed pipe) is an error, never a success.
            match written.and_then(|_| stdout.flush()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("illum: could not write the output: {e}");
                    ExitCode::from(2)
                }
            }
        }
        Ok(Err(msg)) => {
            eprintln!("illum: {}", one_line(&msg));
            ExitCode::from(2)
        }
        Err(_) => ExitCode::from(2),
    }
}
