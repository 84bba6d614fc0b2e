//! Surface detail (slides 99–134): texture mapping and its anti-aliasing, procedural and solid
//! textures, environment maps, bump and displacement mapping, multitexturing.
//!
//! The mapping chain of "Texture Mapping: Principle" is texture space `(s, t)` → surface
//! parameters `(u, v)` (the texture-surface transformation `M_T`) → pixel `(x, y)` (viewing and
//! projection, `M_VP`). Conventions of the whole module are in [`texels`].

pub mod decode;
pub mod procedural;
pub mod texels;

pub use decode::{decode, decode_luminance, decode_with_limits, DecodeLimits, Decoded};
pub use texels::{Texel, Texture, Wrap, MAX_TEXTURE_SIDE};
