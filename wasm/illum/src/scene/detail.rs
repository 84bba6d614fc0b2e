//! Surface detail in the scene description (slides 99–134): a material's texture (an image the
//! core makes or decodes, its filter, wrap mode and texture-surface transformation `M_T`), solid
//! texture, bump map, environment map, the layers of multitexturing and a displacement map.
//!
//! ```json
//! "materials": {"wood": {"kd": 0.8, "ks": 0.3,
//!     "texture": {"image": {"type": "bricks"}, "filter": "mipmap", "wrap": "repeat",
//!                 "m_t": {"a_u": 0.25, "b_v": 0.25}},
//!     "bump": {"image": {"type": "grid", "cells": 8}, "scale": 0.02},
//!     "environment": {"source": {"type": "sky"}, "map": "cube", "blur": 1.5},
//!     "layers": [{"type": "dirt", "image": {"type": "noise"}, "amount": 0.5}]}}
//! ```
//!
//! Every field has a default; errors name the field's path (`materials.wood.texture.filter`).
//! An uploaded image travels as base64 text (`{"type": "upload", "data": "iVBOR…"}`) and is
//! decoded by the core under its limits; the CLI turns `{"type": "file", "path": "x.png"}` into
//! such an upload before the scene reaches the core.

use crate::error::Error;
use crate::raster::surface_detail::{
    BumpLayer, EnvironmentLayer, EnvironmentMap, LayerKind, SolidLayer, TextureLayer,
};
use crate::shading::{Material, Rgb};
use crate::spec::{
    choice, colour, field, integer, list, number, object, optional, positive, required, Field,
    Kind, Variant,
};
use crate::texture::environment::{CubeMap, DirectionMap, Environment, Parametrization, Room, Sky};
use crate::texture::horizon::{HorizonMap, HORIZON_STEPS, MAX_DIRECTIONS, MIN_DIRECTIONS};
use crate::texture::procedural;
use crate::texture::{
    decode, decode_base64, BumpMap, Method, Prepared, SolidTexture, Texture, TextureSurface, Wrap,
};
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// Longest accepted upload: 24 million base64 characters (an 18 MB file).
pub const MAX_UPLOAD_CHARS: u32 = 24_000_000;
/// Largest side of an image the core makes.
pub const MAX_PROCEDURAL_SIDE: u64 = 2048;

fn d256() -> u32 {
    256
}
fn d128() -> u32 {
    128
}

/// A raster image: one the core makes (`checker`, `bricks`, `text`, and the relief maps `grid`,
/// `dimples`, `coin`, the light map `spots`, the dirt `noise`) or a user's file (`upload`).
/// The procedural images are grey, in [0, 1] (`spots` up to 1.5: irradiance).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ImageSource {
    /// The checkerboard of `illum texfilter`: `size²` texels, squares of `check` texels.
    Checker {
        #[serde(default = "d256")]
        size: u32,
        #[serde(default = "d_check")]
        check: u32,
    },
    /// A brick wall, bricks of `size/4 × size/8` texels (grey level 0) with mortar joints (1).
    Bricks {
        #[serde(default = "d256")]
        size: u32,
    },
    /// Lines of dark "words" on light paper (the annotations of multitexturing).
    Text {
        #[serde(default = "d256")]
        size: u32,
        #[serde(default = "d_line")]
        line_height: u32,
        #[serde(default)]
        seed: u64,
    },
    /// Raised ridges between `cells × cells` cells (a bump map).
    Grid {
        #[serde(default = "d256")]
        size: u32,
        #[serde(default = "d_cells")]
        cells: u32,
        #[serde(default = "d_ridge")]
        line: f64,
    },
    /// One pit per cell at a seeded place (a strawberry's skin).
    Dimples {
        #[serde(default = "d256")]
        size: u32,
        #[serde(default = "d_dimples")]
        cells: u32,
        #[serde(default = "d_radius")]
        radius: f64,
        #[serde(default)]
        seed: u64,
    },
    /// A coin's relief: rim, beads, a star.
    Coin {
        #[serde(default = "d256")]
        size: u32,
    },
    /// Soft light spots (a light map).
    Spots {
        #[serde(default = "d128")]
        size: u32,
        #[serde(default = "d_spots")]
        count: u32,
        #[serde(default)]
        seed: u64,
    },
    /// Fractal noise (dirt).
    Noise {
        #[serde(default = "d256")]
        size: u32,
        #[serde(default = "d_scale")]
        scale: f64,
        #[serde(default = "d_octaves")]
        octaves: u32,
        #[serde(default)]
        seed: u64,
    },
    /// A solid texture on the plane z = 0 over `[−1, 1]²`: the same pattern as a 2D texture (the
    /// comparison of "Solid Texturing": on a surface it restarts on every face).
    Slice {
        #[serde(default)]
        solid: SolidSpec,
        #[serde(default = "d256")]
        size: u32,
    },
    /// A PNG, JPEG or Radiance HDR file as base64 text, decoded under the core's limits.
    Upload { data: String },
}

fn d_check() -> u32 {
    32
}
fn d_line() -> u32 {
    16
}
fn d_cells() -> u32 {
    8
}
fn d_ridge() -> f64 {
    8.0
}
fn d_dimples() -> u32 {
    12
}
fn d_radius() -> f64 {
    0.32
}
fn d_spots() -> u32 {
    5
}
fn d_scale() -> f64 {
    6.0
}
fn d_octaves() -> u32 {
    4
}

impl Default for ImageSource {
    fn default() -> Self {
        ImageSource::Checker {
            size: 256,
            check: 32,
        }
    }
}

impl ImageSource {
    pub fn spec() -> Kind {
        let side = || field("size", integer(2, MAX_PROCEDURAL_SIDE));
        let seed = || field("seed", integer(0, u32::MAX as u64));
        let v = |name: &str, fields| Variant {
            name: name.into(),
            fields,
        };
        Kind::Tagged {
            tag: "type".into(),
            variants: vec![
                v(
                    "checker",
                    vec![side(), field("check", integer(1, MAX_PROCEDURAL_SIDE))],
                ),
                v("bricks", vec![side()]),
                v(
                    "text",
                    vec![side(), field("line_height", integer(2, 512)), seed()],
                ),
                v(
                    "grid",
                    vec![
                        side(),
                        field("cells", integer(1, 512)),
                        field("line", positive(1024.0)),
                    ],
                ),
                v(
                    "dimples",
                    vec![
                        side(),
                        field("cells", integer(1, 512)),
                        field("radius", positive(0.5)),
                        seed(),
                    ],
                ),
                v("coin", vec![side()]),
                v("slice", vec![field("solid", SolidSpec::spec()), side()]),
                v(
                    "spots",
                    vec![side(), field("count", integer(0, 64)), seed()],
                ),
                v(
                    "noise",
                    vec![
                        side(),
                        field("scale", positive(1e3)),
                        field("octaves", integer(1, 8)),
                        seed(),
                    ],
                ),
                v(
                    "upload",
                    vec![required(
                        "data",
                        Kind::Text {
                            max_len: MAX_UPLOAD_CHARS,
                        },
                    )],
                ),
            ],
        }
    }

    /// Whether the image has colours of its own (an upload) rather than grey levels.
    pub fn is_upload(&self) -> bool {
        matches!(self, ImageSource::Upload { .. })
    }

    /// The image's grey levels (an upload's luminance), errors naming the field under `path`.
    pub fn grey(&self, path: &str) -> Result<Texture<f32>, Error> {
        let named = |e: Error| match e {
            Error::InvalidParameter { path: p, message } => {
                Error::param(format!("{path}.{p}"), message)
            }
            Error::Invalid(m) => Error::param(path, m),
        };
        match self {
            ImageSource::Checker { size, check } => procedural::checkerboard(*size, *check),
            // Bricks 0 and mortar 1 (the procedural image's 0.55 and 0.85 stretched).
            ImageSource::Bricks { size } => procedural::bricks(
                *size,
                *size,
                (*size / 4).max(2),
                (*size / 8).max(2),
                (*size / 64).clamp(1, (*size / 8).max(2) - 1),
            )
            .map(|t| t.map(|l| (l - 0.55) / 0.3)),
            ImageSource::Text {
                size,
                line_height,
                seed,
            } => procedural::text_stripes(*size, *size, *line_height, *seed),
            ImageSource::Grid { size, cells, line } => {
                procedural::grid_ridges(*size, *cells, *line)
            }
            ImageSource::Dimples {
                size,
                cells,
                radius,
                seed,
            } => procedural::dimples(*size, *cells, *radius, *seed),
            ImageSource::Coin { size } => procedural::coin_relief(*size),
            ImageSource::Slice { solid, size } => {
                let layer = solid.build(&format!("{path}.solid"))?;
                let n = *size as f64;
                Texture::from_fn(*size, *size, |i, j| {
                    let x = 2.0 * (i as f64 + 0.5) / n - 1.0;
                    let y = 1.0 - 2.0 * (j as f64 + 0.5) / n;
                    layer
                        .texture
                        .eval(glam::DVec3::new(x, y, 0.0) * layer.scale)
                })
            }
            ImageSource::Spots { size, count, seed } => {
                procedural::light_spots(*size, *count, *seed)
            }
            ImageSource::Noise {
                size,
                scale,
                octaves,
                seed,
            } => procedural::noise_image(*size, *scale, *octaves, *seed),
            ImageSource::Upload { .. } => return Ok(self.colour(path, None)?.luminance()),
        }
        .map_err(named)
    }

    /// The image in colour: an upload's own RGB, a procedural image's grey level `L` as
    /// `c₀ + L·(c₁ − c₀)` with `colours = [c₀, c₁]` (grey itself without them).
    pub fn colour(&self, path: &str, colours: Option<&[Rgb; 2]>) -> Result<Texture<Vec3>, Error> {
        if let ImageSource::Upload { data } = self {
            let bytes = decode_base64(data).map_err(|e| Error::param(path, e.to_string()))?;
            return Ok(decode(&bytes)
                .map_err(|e| Error::param(path, e.to_string()))?
                .rgb);
        }
        let grey = self.grey(path)?;
        let [c0, c1] = colours.map_or([Vec3::ZERO, Vec3::ONE], |c| c.map(rgb));
        Ok(grey.map(|l| c0 + (c1 - c0) * l))
    }
}

fn rgb(c: Rgb) -> Vec3 {
    glam::DVec3::from(c.0).as_vec3()
}

fn m_t_spec() -> Kind {
    let c = || number(-1e6, 1e6);
    object(vec![
        field("a_u", c()),
        field("b_u", c()),
        field("c_u", c()),
        field("a_v", c()),
        field("b_v", c()),
        field("c_v", c()),
    ])
}

fn filter_spec() -> Kind {
    choice(&["nearest", "bilinear", "mipmap", "sat", "reference"])
}

fn wrap_spec() -> Kind {
    choice(&["repeat", "clamp"])
}

/// `M_T⁻¹`, naming the field when `M_T` is singular.
fn inverse(m_t: &TextureSurface, path: &str) -> Result<TextureSurface, Error> {
    m_t.inverse().map_err(|e| match e {
        Error::InvalidParameter { path: p, message } => {
            Error::param(format!("{path}.{p}"), message)
        }
        other => other,
    })
}

/// A material's texture: the image, its anti-aliasing filter (slide "Texture Mapping:
/// Anti-aliasing"), its wrap mode and `M_T` (slide "Texture Mapping: Transformation"):
/// `u = a_u·s + b_u·t + c_u`, `v = a_v·s + b_v·t + c_v`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct TextureSpec {
    pub image: ImageSource,
    pub filter: Method,
    pub wrap: Wrap,
    pub m_t: TextureSurface,
    /// The colours a procedural image's grey levels 0 and 1 become.
    pub colours: Option<[Rgb; 2]>,
}

impl Default for TextureSpec {
    fn default() -> Self {
        TextureSpec {
            image: ImageSource::default(),
            filter: Method::Mipmap,
            wrap: Wrap::Repeat,
            m_t: TextureSurface::default(),
            colours: None,
        }
    }
}

impl TextureSpec {
    pub fn spec() -> Kind {
        object(vec![
            field("image", ImageSource::spec()),
            field("filter", filter_spec()),
            field("wrap", wrap_spec()),
            field("m_t", m_t_spec()),
            field("colours", optional(list(colour(0.0, 1.0), 2))),
        ])
    }

    pub fn check(&self, path: &str) -> Result<(), Error> {
        if self.image.is_upload() && self.colours.is_some() {
            return Err(Error::param(
                format!("{path}.colours"),
                "an uploaded image has colours of its own (leave colours out)",
            ));
        }
        inverse(&self.m_t, path).map(|_| ())
    }

    /// The texture prepared for its filter (the pyramid or table built once, when the filter
    /// reads it).
    pub fn build(&self, path: &str) -> Result<TextureLayer, Error> {
        let image = self
            .image
            .colour(&format!("{path}.image"), self.colours.as_ref())?;
        Ok(TextureLayer {
            prepared: Prepared::new(image, self.wrap, self.filter),
            st_of_uv: inverse(&self.m_t, path)?,
        })
    }
}

/// A solid texture (slides "Solid Texturing", "Procedural Texturing"): the pattern evaluated at
/// `scale · P` for the object-space point `P`, times `tint`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct SolidSpec {
    pub pattern: crate::texture::Solid,
    pub seed: u64,
    pub scale: f64,
    pub tint: Rgb,
}

impl Default for SolidSpec {
    fn default() -> Self {
        SolidSpec {
            pattern: crate::texture::Solid::Wood(Default::default()),
            seed: 1,
            scale: 1.0,
            tint: Rgb([1.0, 0.72, 0.45]),
        }
    }
}

/// The spec of [`crate::texture::Solid`]'s JSON form (its ranges as `Solid::validate` checks
/// them).
pub fn solid_pattern_spec() -> Kind {
    let v = |name: &str, fields| Variant {
        name: name.into(),
        fields,
    };
    let unit = || number(0.0, 1.0);
    Kind::Tagged {
        tag: "type".into(),
        variants: vec![
            v(
                "wood",
                vec![
                    field("ring_frequency", positive(1000.0)),
                    field("turbulence", number(0.0, 10.0)),
                    field("noise_scale", positive(1000.0)),
                    field("octaves", integer(0, 8)),
                    field("sharpness", number(0.1, 10.0)),
                    field("light", unit()),
                    field("dark", unit()),
                ],
            ),
            v(
                "marble",
                vec![
                    field("frequency", positive(1000.0)),
                    field("amount", number(0.0, 100.0)),
                    field("noise_scale", positive(1000.0)),
                    field("octaves", integer(1, 8)),
                    field("light", unit()),
                    field("dark", unit()),
                ],
            ),
            v(
                "foam",
                vec![
                    field("scale", positive(1000.0)),
                    field("wall", positive(1.0)),
                    field("light", unit()),
                    field("dark", unit()),
                ],
            ),
        ],
    }
}

impl SolidSpec {
    pub fn spec() -> Kind {
        object(vec![
            field("pattern", solid_pattern_spec()),
            field("seed", integer(0, u32::MAX as u64)),
            field("scale", positive(1e4)),
            field("tint", colour(0.0, 4.0)),
        ])
    }

    pub fn build(&self, path: &str) -> Result<SolidLayer, Error> {
        let texture = SolidTexture::new(self.pattern, self.seed).map_err(|e| match e {
            Error::InvalidParameter { path: p, message } => Error::param(
                format!("{path}.pattern.{}", p.split('.').next_back().unwrap_or(&p)),
                message,
            ),
            other => other,
        })?;
        Ok(SolidLayer {
            texture,
            scale: self.scale,
            tint: rgb(self.tint),
        })
    }
}

/// A bump map (slides "Bump Mapping Calculation" and "Representation"): `b(u, v)` is the
/// image's grey level times `scale` (surface units), looked up at `(s, t) = M_T⁻¹(u, v)`; the
/// repairs of "Bump Mapping Problems" switched on one by one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct BumpSpec {
    pub image: ImageSource,
    pub scale: f64,
    pub wrap: Wrap,
    pub m_t: TextureSurface,
    pub repairs: BumpRepairs,
}

impl Default for BumpSpec {
    fn default() -> Self {
        BumpSpec {
            image: ImageSource::Grid {
                size: 256,
                cells: 8,
                line: 8.0,
            },
            scale: 0.02,
            wrap: Wrap::Repeat,
            m_t: TextureSurface::default(),
            repairs: BumpRepairs::default(),
        }
    }
}

impl BumpSpec {
    pub fn spec() -> Kind {
        object(vec![
            field("image", ImageSource::spec()),
            field("scale", number(-1e3, 1e3)),
            field("wrap", wrap_spec()),
            field("m_t", m_t_spec()),
            field(
                "repairs",
                object(vec![
                    field("parallax", Kind::Boolean),
                    field("face_viewer", Kind::Boolean),
                    field("bump_shadows", Kind::Boolean),
                    field("back_side", Kind::Boolean),
                    field("shadow_method", choice(&["march", "horizon_map"])),
                    field("relief", Kind::Boolean),
                    field(
                        "horizon_directions",
                        integer(MIN_DIRECTIONS as u64, MAX_DIRECTIONS as u64),
                    ),
                ]),
            ),
        ])
    }

    pub fn build(&self, path: &str) -> Result<BumpLayer, Error> {
        let grey = self.image.grey(&format!("{path}.image"))?;
        let map = BumpMap::new(grey, self.scale as f32, self.wrap)
            .map_err(|e| Error::param(format!("{path}.scale"), e.to_string()))?;
        let r = self.repairs;
        // The horizon map is built once with the layer (the session keeps it while the light
        // moves) and only when its shadows are asked for.
        let horizon = if r.bump_shadows && r.shadow_method == ShadowMethod::HorizonMap {
            Some(
                HorizonMap::build(&map, r.horizon_directions, HORIZON_STEPS).map_err(|e| {
                    Error::param(format!("{path}.repairs.horizon_directions"), e.to_string())
                })?,
            )
        } else {
            None
        };
        Ok(BumpLayer {
            map,
            st_of_uv: inverse(&self.m_t, path)?,
            repairs: self.repairs,
            horizon,
        })
    }
}

/// The repairs of "Bump Mapping Problems", each switched on by itself: `parallax` (grazing
/// angles: the lookup moved along the view ray to the height field's level), `face_viewer`
/// (near the silhouette a perturbed normal turned away from the viewer is bent back),
/// `bump_shadows` (the height field marched towards the light: bumps shadow each other),
/// `back_side` (no bump-lit light where the geometric surface faces away from it). The wrong
/// silhouette has no repair here: it needs displacement mapping. The bump shadows come from
/// `shadow_method`: the per-pixel `march`, or a `horizon_map` of `horizon_directions` azimuths
/// (Max 1988) built once per height field.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct BumpRepairs {
    pub parallax: bool,
    pub face_viewer: bool,
    pub bump_shadows: bool,
    pub back_side: bool,
    pub shadow_method: ShadowMethod,
    pub horizon_directions: u32,
    /// With `parallax`: march the view ray through the height field (steep parallax / relief
    /// mapping) instead of the one-lookup offset, so that bumps hide each other.
    pub relief: bool,
}

impl Default for BumpRepairs {
    fn default() -> Self {
        BumpRepairs {
            parallax: false,
            face_viewer: false,
            bump_shadows: false,
            back_side: false,
            shadow_method: ShadowMethod::March,
            horizon_directions: 8,
            relief: false,
        }
    }
}

/// How the bump-shadow repair finds whether the height field hides the light.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum ShadowMethod {
    /// March the ray towards the light over the height field at every pixel.
    #[default]
    March,
    /// Look the horizon angle up in a precomputed horizon map.
    HorizonMap,
}

/// Where an environment map's radiance comes from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum EnvironmentSource {
    Sky(Sky),
    Room(Room),
    /// A latitude-longitude panorama (z up) as base64 text: a PNG, JPEG or Radiance HDR file.
    Upload {
        data: String,
    },
}

/// The parametrization an environment is stored in (slide "Environment Mapping Principle":
/// the surface of an enclosing sphere, cube or cylinder).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum MapKind {
    #[default]
    Cube,
    Sphere,
    Latlong,
}

/// An environment (reflection) map looked up at `R = 2(N·V)N − V`, weighted by the material's
/// `k_r`. `blur` reads a box-filtered level of the cube map (slide "Environment Mapping
/// Filtering"), `prefilter` (an exponent `n`) a cube map filtered by the glossy lobe
/// `max(0, R·ω)ⁿ` instead; `area` picks the level from the pixel's area reflected onto the map
/// (slide "Environment Mapping Calculation"), at least `blur`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct EnvironmentSpec {
    pub source: EnvironmentSource,
    pub map: MapKind,
    /// Face side of the cube map, height of a sphere or latitude-longitude map.
    pub size: u32,
    pub blur: f64,
    pub prefilter: Option<u32>,
    pub area: bool,
}

impl Default for EnvironmentSpec {
    fn default() -> Self {
        EnvironmentSpec {
            source: EnvironmentSource::Sky(Sky::default()),
            map: MapKind::Cube,
            size: 64,
            blur: 0.0,
            prefilter: None,
            area: false,
        }
    }
}

/// Face side of a cosine-prefiltered cube map (the prefilter costs faces² × source texels).
pub const PREFILTER_SIDE: u32 = 16;
/// Largest source face side the cosine prefilter reads (larger maps are reduced first).
pub const PREFILTER_SOURCE_SIDE: u32 = 32;

impl EnvironmentSpec {
    pub fn spec() -> Kind {
        let c = || Kind::Vector {
            len: 3,
            min: 0.0,
            max: 1e4,
            nonzero: false,
        };
        let v = |name: &str, fields| Variant {
            name: name.into(),
            fields,
        };
        let source = Kind::Tagged {
            tag: "type".into(),
            variants: vec![
                v(
                    "sky",
                    vec![
                        field("zenith", c()),
                        field("horizon", c()),
                        field("ground", c()),
                        field("sun_direction", crate::spec::direction(1e6)),
                        field("sun", c()),
                        field("sun_width_deg", number(0.5, 45.0)),
                    ],
                ),
                v(
                    "room",
                    vec![
                        field("walls", list(c(), 4)),
                        field("floor", list(c(), 2)),
                        field("ceiling", c()),
                        field("window", c()),
                        field("checks", number(0.0, 1e3)),
                    ],
                ),
                v(
                    "upload",
                    vec![required(
                        "data",
                        Kind::Text {
                            max_len: MAX_UPLOAD_CHARS,
                        },
                    )],
                ),
            ],
        };
        object(vec![
            field("source", source),
            field("map", choice(&["cube", "sphere", "latlong"])),
            field("size", integer(2, 512)),
            field("blur", number(0.0, 16.0)),
            field("prefilter", optional(integer(0, 10_000))),
            field("area", Kind::Boolean),
        ])
    }

    pub fn check(&self, path: &str) -> Result<(), Error> {
        if self.map != MapKind::Cube {
            for (name, used) in [
                ("blur", self.blur > 0.0),
                ("prefilter", self.prefilter.is_some()),
                ("area", self.area),
            ] {
                if used {
                    return Err(Error::param(
                        format!("{path}.{name}"),
                        "only the cube map has prefiltered levels (set map to cube)",
                    ));
                }
            }
        }
        Ok(())
    }

    /// The environment's radiance function (an upload as a latitude-longitude panorama).
    pub fn radiance(&self, path: &str) -> Result<Box<dyn Fn(glam::DVec3) -> Vec3>, Error> {
        Ok(match &self.source {
            EnvironmentSource::Sky(s) => {
                let e = Environment::Sky(*s);
                e.validate()
                    .map_err(|x| prefix(x, &format!("{path}.source")))?;
                Box::new(move |d| e.radiance(d).as_vec3())
            }
            EnvironmentSource::Room(r) => {
                let e = Environment::Room(*r);
                e.validate()
                    .map_err(|x| prefix(x, &format!("{path}.source")))?;
                Box::new(move |d| e.radiance(d).as_vec3())
            }
            EnvironmentSource::Upload { data } => {
                let image = ImageSource::Upload { data: data.clone() }
                    .colour(&format!("{path}.source"), None)?;
                let map = DirectionMap::new(Parametrization::LatLong, image)
                    .map_err(|e| prefix(e, &format!("{path}.source")))?;
                Box::new(move |d| map.lookup(d))
            }
        })
    }

    /// The map in its parametrization, sampled from the source at every texel centre.
    pub fn build(&self, path: &str) -> Result<EnvironmentLayer, Error> {
        self.check(path)?;
        let radiance = self.radiance(path)?;
        let sized = |e: Error| prefix(e, &format!("{path}.size"));
        let map = match self.map {
            MapKind::Cube => {
                let cube = CubeMap::from_fn(self.size, &radiance).map_err(sized)?;
                match self.prefilter {
                    None => EnvironmentMap::Cube(cube),
                    Some(n) => {
                        // The prefilter reads every source texel per output texel: from a
                        // source of at most 32² per face.
                        let source = if cube.size() > PREFILTER_SOURCE_SIDE {
                            CubeMap::from_fn(PREFILTER_SOURCE_SIDE, &radiance).map_err(sized)?
                        } else {
                            cube
                        };
                        let mut stats = Default::default();
                        let side = PREFILTER_SIDE.min(self.size);
                        EnvironmentMap::Cube(
                            crate::texture::prefilter::cosine_prefilter(
                                &source, n, side, &mut stats,
                            )
                            .map_err(|e| prefix(e, &format!("{path}.prefilter")))?,
                        )
                    }
                }
            }
            MapKind::Sphere => EnvironmentMap::Direction(
                DirectionMap::from_fn(Parametrization::Sphere, self.size, self.size, &radiance)
                    .map_err(sized)?,
            ),
            MapKind::Latlong => EnvironmentMap::Direction(
                DirectionMap::from_fn(
                    Parametrization::LatLong,
                    2 * self.size,
                    self.size,
                    &radiance,
                )
                .map_err(sized)?,
            ),
        };
        Ok(EnvironmentLayer {
            map,
            blur: self.blur,
            area: self.area,
        })
    }
}

fn prefix(e: Error, path: &str) -> Error {
    match e {
        Error::InvalidParameter { path: p, message } => {
            // The texture module names its own fields (`sky.sun`, `width`): keep the last part.
            let last = p.split('.').next_back().unwrap_or(&p).to_string();
            Error::param(format!("{path}.{last}"), message)
        }
        Error::Invalid(m) => Error::param(path, m),
    }
}

/// One layer of multitexturing (slide "Multitexturing: Combination of Mappings"), applied to
/// the albedo after the texture, in the order given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Layer {
    /// Texture + dirt: the albedo darkened by `amount · dirt`.
    Dirt {
        #[serde(default = "noise")]
        image: ImageSource,
        #[serde(default = "half")]
        amount: f64,
        #[serde(default)]
        m_t: TextureSurface,
    },
    /// Texture + light map: the albedo times the stored irradiance (times `strength`).
    LightMap {
        #[serde(default = "spots")]
        image: ImageSource,
        #[serde(default = "one")]
        strength: f64,
        #[serde(default)]
        m_t: TextureSurface,
    },
    /// Photo + annotations: ink laid over the albedo where the image is dark (coverage
    /// `1 − grey level`).
    Annotation {
        #[serde(default = "text")]
        image: ImageSource,
        #[serde(default = "ink")]
        ink: Rgb,
        #[serde(default)]
        m_t: TextureSurface,
    },
}

fn noise() -> ImageSource {
    ImageSource::Noise {
        size: 256,
        scale: 6.0,
        octaves: 4,
        seed: 0,
    }
}
fn spots() -> ImageSource {
    ImageSource::Spots {
        size: 128,
        count: 5,
        seed: 0,
    }
}
fn text() -> ImageSource {
    ImageSource::Text {
        size: 256,
        line_height: 16,
        seed: 0,
    }
}
fn half() -> f64 {
    0.5
}
fn one() -> f64 {
    1.0
}
fn ink() -> Rgb {
    Rgb([0.75, 0.05, 0.05])
}

impl Layer {
    pub fn spec() -> Kind {
        let v = |name: &str, mut fields: Vec<Field>| {
            fields.insert(0, field("image", ImageSource::spec()));
            fields.push(field("m_t", m_t_spec()));
            Variant {
                name: name.into(),
                fields,
            }
        };
        Kind::Tagged {
            tag: "type".into(),
            variants: vec![
                v("dirt", vec![field("amount", number(0.0, 1.0))]),
                v("light_map", vec![field("strength", number(0.0, 16.0))]),
                v("annotation", vec![field("ink", colour(0.0, 1.0))]),
            ],
        }
    }

    fn parts(&self) -> (&ImageSource, &TextureSurface) {
        match self {
            Layer::Dirt { image, m_t, .. }
            | Layer::LightMap { image, m_t, .. }
            | Layer::Annotation { image, m_t, .. } => (image, m_t),
        }
    }

    pub fn build(&self, path: &str) -> Result<crate::raster::surface_detail::Layer, Error> {
        let (image, m_t) = self.parts();
        let kind = match self {
            Layer::Dirt { amount, .. } => LayerKind::Dirt(*amount as f32),
            Layer::LightMap { strength, .. } => LayerKind::LightMap(*strength as f32),
            Layer::Annotation { ink, .. } => LayerKind::Annotation(rgb(*ink)),
        };
        Ok(crate::raster::surface_detail::Layer {
            prepared: Prepared::new(
                image.colour(&format!("{path}.image"), None)?,
                Wrap::Repeat,
                Method::Bilinear,
            ),
            st_of_uv: inverse(m_t, path)?,
            kind,
        })
    }
}

/// A displacement map (slide "Displacement Mapping"): each vertex of the tessellation moved
/// along its normal by the image's grey level times `scale`, at `(s, t) = M_T⁻¹(u, v)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct DisplacementSpec {
    pub image: ImageSource,
    pub scale: f64,
    pub wrap: Wrap,
    pub m_t: TextureSurface,
}

impl Default for DisplacementSpec {
    fn default() -> Self {
        DisplacementSpec {
            image: BumpSpec::default().image,
            scale: 0.05,
            wrap: Wrap::Repeat,
            m_t: TextureSurface::default(),
        }
    }
}

impl DisplacementSpec {
    pub fn spec() -> Kind {
        object(vec![
            field("image", ImageSource::spec()),
            field("scale", number(-1e3, 1e3)),
            field("wrap", wrap_spec()),
            field("m_t", m_t_spec()),
        ])
    }

    /// `mesh` displaced by this map (see [`crate::texture::displacement::displace`]).
    pub fn apply(
        &self,
        mesh: &crate::geometry::Mesh,
        path: &str,
    ) -> Result<crate::geometry::Mesh, Error> {
        let map = BumpMap::new(
            self.image.grey(&format!("{path}.image"))?,
            self.scale as f32,
            self.wrap,
        )
        .map_err(|e| Error::param(format!("{path}.scale"), e.to_string()))?;
        let st = inverse(&self.m_t, path)?;
        let mut stats = Default::default();
        crate::texture::displacement::displace(
            mesh,
            |uv| {
                let (s, t) = st.apply(uv.x as f64, uv.y as f64);
                map.height(glam::Vec2::new(s as f32, t as f32))
            },
            &mut stats,
        )
    }
}

/// A material of the scene description: the illumination model's coefficients ([`Material`])
/// and its surface detail.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(default)]
pub struct SceneMaterial {
    #[serde(flatten)]
    pub model: Material,
    pub texture: Option<TextureSpec>,
    pub solid: Option<SolidSpec>,
    pub bump: Option<BumpSpec>,
    pub environment: Option<EnvironmentSpec>,
    pub layers: Vec<Layer>,
    pub displacement: Option<DisplacementSpec>,
}

impl From<Material> for SceneMaterial {
    fn from(model: Material) -> Self {
        SceneMaterial {
            model,
            ..SceneMaterial::default()
        }
    }
}

/// Most layers a material may have.
pub const MAX_LAYERS: u32 = 8;

impl SceneMaterial {
    /// [`Material::spec`]'s fields and the surface detail's.
    pub fn spec() -> Kind {
        let mut fields = match Material::spec() {
            Kind::Object { fields } => fields,
            _ => Vec::new(),
        };
        fields.extend([
            field("texture", optional(TextureSpec::spec())),
            field("solid", optional(SolidSpec::spec())),
            field("bump", optional(BumpSpec::spec())),
            field("environment", optional(EnvironmentSpec::spec())),
            field("layers", list(Layer::spec(), MAX_LAYERS)),
            field("displacement", optional(DisplacementSpec::spec())),
        ]);
        object(fields)
    }

    /// Rules beyond single fields; `path` names the material (`materials.wood`).
    pub fn check(&self, path: &str) -> Result<(), Error> {
        if let Some(t) = &self.texture {
            t.check(&format!("{path}.texture"))?;
        }
        if let Some(s) = &self.solid {
            s.pattern
                .validate()
                .map_err(|e| prefix(e, &format!("{path}.solid.pattern")))?;
        }
        if let Some(b) = &self.bump {
            inverse(&b.m_t, &format!("{path}.bump"))?;
        }
        if let Some(e) = &self.environment {
            e.check(&format!("{path}.environment"))?;
        }
        for (k, l) in self.layers.iter().enumerate() {
            inverse(l.parts().1, &format!("{path}.layers[{k}]"))?;
        }
        if let Some(d) = &self.displacement {
            inverse(&d.m_t, &format!("{path}.displacement"))?;
        }
        Ok(())
    }

    /// Whether the material has any surface detail the textured renderer draws.
    pub fn has_detail(&self) -> bool {
        self.texture.is_some()
            || self.solid.is_some()
            || self.bump.is_some()
            || self.environment.is_some()
            || !self.layers.is_empty()
    }
}

/// A stable key for a part of the description (its JSON, hashed), under which what is built
/// from it is kept between frames: an upload's megabytes become 16 hex digits.
pub fn key_of(what: &str, part: &impl Serialize) -> String {
    let text = serde_json::to_string(part).unwrap_or_default();
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for b in text.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{what}:{}:{h:016x}", text.len())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    fn err(text: &str) -> String {
        Scene::from_json(text).unwrap_err().to_string()
    }

    #[test]
    fn detail_fields_parse_with_defaults_and_name_their_paths() {
        let s = Scene::from_json(
            r#"{"materials": {"m": {"kd": 0.5, "texture": {"image": {"type": "bricks"}},
                 "bump": {"scale": 0.1}, "layers": [{"type": "dirt"}]}},
                "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]}"#,
        )
        .unwrap();
        let m = &s.materials["m"];
        assert_eq!(m.model.kd, Rgb::grey(0.5));
        assert_eq!(m.texture.as_ref().unwrap().filter, Method::Mipmap);
        assert_eq!(m.bump.as_ref().unwrap().scale, 0.1);
        assert!(m.has_detail());
        assert!(
            err(r#"{"materials": {"m": {"texture": {"filter": "cubic"}}}, "objects": []}"#)
                .starts_with("materials.m.texture.filter: unknown value 'cubic'")
        );
        assert!(err(r#"{"materials": {"m": {"texture": {"image": {"type": "checker", "size": 0}}}}, "objects": []}"#)
            .starts_with("materials.m.texture.image.size: must lie in [2, 2048]"));
        assert!(
            err(r#"{"materials": {"m": {"bump": {"scael": 1}}}, "objects": []}"#)
                .starts_with("materials.m.bump.scael: unknown field")
        );
        assert!(err(
            r#"{"materials": {"m": {"texture": {"m_t": {"a_u": 0, "b_v": 0}}}}, "objects": []}"#
        )
        .starts_with("materials.m.texture.m_t: is singular"));
        assert!(err(
            r#"{"materials": {"m": {"environment": {"map": "sphere", "blur": 1}}}, "objects": []}"#
        )
        .starts_with("materials.m.environment.blur: only the cube map"));
        assert!(
            err(r#"{"materials": {"m": {"layers": [{"type": "graffiti"}]}}, "objects": []}"#)
                .starts_with("materials.m.layers[0].type: unknown type 'graffiti'")
        );
        assert!(err(r#"{"materials": {"m": {"solid": {"pattern": {"type": "wood", "octaves": 9}}}}, "objects": []}"#)
            .starts_with("materials.m.solid.pattern.octaves: must lie in [0, 8]"));
        // A material without detail stays the plain model.
        let plain =
            Scene::from_json(r#"{"materials": {"p": {"ks": 0.5}}, "objects": []}"#).unwrap();
        assert!(!plain.materials["p"].has_detail());
    }

    #[test]
    fn uploads_are_refused_with_one_line_messages() {
        let e = ImageSource::Upload {
            data: "no base64!".into(),
        }
        .colour("texture.image", None)
        .unwrap_err()
        .to_string();
        assert!(
            e.starts_with("texture.image: image: ") && e.contains("not base64"),
            "{e}"
        );
        let e = ImageSource::Upload {
            data: encode(b"GIF89a-nothing"),
        }
        .colour("x", None)
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("x: image: ") && !e.contains('\n'), "{e}");
        assert_eq!(decode_base64("data:image/png;base64,SGk=").unwrap(), b"Hi");
        assert_eq!(decode_base64(&encode(b"any bytes")).unwrap(), b"any bytes");
    }

    fn encode(bytes: &[u8]) -> String {
        const A: &[u8] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        let mut s = String::new();
        for c in bytes.chunks(3) {
            let n = (c[0] as u32) << 16
                | (*c.get(1).unwrap_or(&0) as u32) << 8
                | *c.get(2).unwrap_or(&0) as u32;
            for k in 0..=c.len() {
                s.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            }
        }
        s
    }
}
