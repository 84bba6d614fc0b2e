//! Polygon rendering (slides 22–35): a camera with perspective projection, near-plane clipping, a
//! scanline triangle rasterizer with a z-buffer and the top-left fill rule, and the shading
//! methods of the lecture — flat, Gouraud (intensities interpolated along edges by y, then along
//! scanlines by x, directly or incrementally) and Phong (normals interpolated and renormalised,
//! the model per pixel) — plus the exact-normal reference they are measured against.
//!
//! [`gouraud`] is the f64 form of Gouraud shading on one screen triangle with its step trace (the
//! stepper widget and `illum gouraud`), [`phong`] the same for Phong's interpolated normals (the
//! normal-arrows widget); [`renderer`] draws whole meshes in f32 (the comparison widgets,
//! `illum render --scene teapot`); [`colours`] draws given vertex or face colours instead of the
//! model (the radiosity display); [`scanline`] is the traversal all of them share.

pub mod camera;
pub mod clip;
pub mod colours;
pub mod gouraud;
pub mod phong;
mod phong4;
pub mod profile;
pub mod renderer;
pub mod scanline;
pub mod surface_detail;
pub mod texturing;

pub use camera::{Camera, Projection};
pub use colours::{ColouredMesh, Colours, EdgeStyle};
pub use renderer::{
    draw_scene, probe_surface, render, render_meshes, Frame, Options, Renderer, Shading, Stats,
};
pub use surface_detail::{Detail, DetailWork};
pub use texturing::Interpolation;
