//! The core's integration tests, a module per part of the lecture, built as one test binary:
//! a binary per file had each link the core anew, which took most of `cargo test`'s time.

mod common;
mod generated;
mod geometry;
mod illumination;
mod lambert;
mod measure;
mod radiosity_form_factor;
mod radiosity_solve;
mod raster;
mod ray_accel;
mod ray_csg;
mod ray_patch;
mod ray_polygon;
mod ray_quadric;
mod ray_shape;
mod ray_sphere;
mod ray_trace;
mod ray_triangle;
mod shading;
mod shading_props;
mod texture_bump;
mod texture_decode;
mod texture_degenerate;
mod texture_environment;
mod texture_filter;
mod texture_mapping;
mod texture_multitexture;
mod texture_png_crafted;
mod texture_solid;
