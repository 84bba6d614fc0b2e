//! Illum core: the algorithms of the lecture *Illumination Models and Surface Rendering Methods*
//! as plain Rust. One module per part of the lecture; no browser, no wasm-bindgen.
//!
//! Conventions: f32 for pixels and interactive rendering, f64 for solvers and for anything that is
//! compared against a reference. Every public function has a finite answer or an [`Error`].

pub mod catalog;
pub mod diagram;
pub mod error;
pub mod geometry;
pub mod image;
pub mod light;
pub mod measure;
pub mod radiosity;
pub mod raster;
pub mod ray;
pub mod sample;
pub mod scene;
pub mod shading;
pub mod spec;
pub mod texture;

pub use error::Error;
