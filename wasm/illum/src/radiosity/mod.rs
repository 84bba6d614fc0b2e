//! Radiosity (slides 71–96): the scene discretized into patches with constant radiosity `B_i`,
//! form factors `F_ij`, and the radiosity equation `B_i = E_i + ρ_i Σ_j F_ij B_j` solved for `B`.
//!
//! - [`patch`] — parallelogram and triangle patches, subdivision into elements;
//! - [`scene`] — named patches with `ρ` and `E`, the Cornell box, the furnace, JSON scenes;
//! - [`visibility`] — occluders and shadow rays (the one place to swap for `ray::`);
//! - [`form_factor`] — analytic, hemicube and Monte Carlo form factors and the matrix;
//! - [`solve`] — direct, Jacobi, Gauss–Seidel and progressive refinement on `(I − ρF)B = E`;
//! - [`hierarchical`] — Hanrahan–Salzman–Aupperle links and push-pull;
//! - [`stochastic`] — stochastic Jacobi radiosity with rays, no form factors;
//! - [`display`] — vertex radiosities by averaging, for Gouraud display;
//! - [`run`] — scene to solution in one call (the CLI and the catalog);
//! - [`experiments`] — error against run time for the report and the widgets.

pub mod display;
pub mod experiments;
pub mod form_factor;
pub mod hierarchical;
pub mod patch;
pub mod run;
pub mod scene;
pub mod solve;
pub mod stochastic;
pub mod visibility;

pub use experiments::experiments;
pub use patch::{Patch, Shape};
pub use run::{run, Params, Run, SolverKind};
pub use scene::{cornell_box, furnace, Element, Elements, Rgb, Scene, ScenePatch};
