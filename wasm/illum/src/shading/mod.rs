//! The basic illumination model of the lecture, one term per file: ambient light, Lambert's
//! diffuse reflection, the specular terms (Phong and Blinn), the materials, and the model that
//! sums them over the lights (`model`), written once for f32 and f64 (`real`).

pub mod ambient;
pub mod colour;
pub mod experiments;
pub mod fit;
pub mod fresnel;
pub mod lambert;
pub mod material;
pub mod model;
pub mod real;
pub mod soft_shadow;
pub mod specular;

pub use ambient::ambient;
pub use colour::{luminance, Rgb};
pub use fresnel::Medium;
pub use lambert::{ambient_plus_diffuse, lambert, lambert_cos};
pub use material::{Checker, Coefficients, Material, Specular, MAX_EXPONENT};
pub use model::{Lighting, Occlusion, Passes, ShadeWork, Terms, Unoccluded};
pub use real::{Real, Vector};
pub use specular::{halfway, lobe, lobe_with, reflect};
