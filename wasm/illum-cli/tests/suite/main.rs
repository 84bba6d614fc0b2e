//! The `illum` binary's tests, a module per subcommand family, built as one test binary (a
//! binary per file linked each anew).

mod cast;
mod cli;
mod formfactor;
mod illumination;
mod intersect;
mod radiosity;
mod render_rays;
mod run;
mod shade;
mod texfilter;
mod texmap;
