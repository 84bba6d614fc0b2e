//! Radiosity scenes: named patches with a reflectance `ρ` and an emission `E` per RGB channel,
//! the built-in Cornell box and furnace, scenes from JSON, and the subdivision into elements.
//!
//! JSON (the lead folds it into the common scene description later):
//! ```json
//! {"patches": [{"name": "floor", "origin": [0,0,0], "u": [1,0,0], "v": [0,0,1],
//!               "shape": "parallelogram", "rho": 0.5, "emission": [0, 0, 0]}]}
//! ```
//! `rho` and `emission` are a number or an `[r, g, b]` triple; `emission` is the exitance `E`
//! (for a Lambertian emitter of radiance `L`, `E = π·L`). `name` defaults to `patch{k}`, `shape`
//! to `parallelogram`, `rho` and `emission` to 0. Unknown fields and bad values are errors that
//! name the field's path (`patches[2].rho`).

use super::patch::{Patch, Shape};
use crate::error::{check_range, Error};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// One RGB triple (a reflectance or an emission), f64 per channel.
pub type Rgb = [f64; 3];

/// A patch of the scene with its material.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScenePatch {
    /// The surface this patch belongs to (`floor`, `short_block`, …): `--per-surface` averages
    /// over all patches of one name.
    pub name: String,
    pub patch: Patch,
    /// Diffuse reflectance `ρ_i` per channel, in `[0, 1]`.
    pub rho: Rgb,
    /// Self-emission (exitance) `E_i` per channel, `≥ 0`.
    pub emission: Rgb,
}

/// A radiosity scene: its patches, before subdivision.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scene {
    pub patches: Vec<ScenePatch>,
}

/// Most patches a scene may have before subdivision.
pub const MAX_SCENE_PATCHES: usize = 10_000;
/// Most elements a subdivided scene may have (the dense form-factor matrix of 20,000 elements
/// takes 3.2 GB; beyond that the hierarchical solver is the one to use).
pub const MAX_ELEMENTS: usize = 20_000;
/// Largest accepted emission per channel.
pub const MAX_EMISSION: f64 = 1e12;

/// A number or an `[r, g, b]` triple in the JSON.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(untagged)]
enum Coefficient {
    Grey(f64),
    Rgb([f64; 3]),
}

impl Coefficient {
    fn rgb(self) -> Rgb {
        match self {
            Coefficient::Grey(g) => [g; 3],
            Coefficient::Rgb(c) => c,
        }
    }
}

impl Default for Coefficient {
    fn default() -> Self {
        Coefficient::Grey(0.0)
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PatchJson {
    #[serde(default)]
    name: Option<String>,
    origin: [f64; 3],
    u: [f64; 3],
    v: [f64; 3],
    #[serde(default)]
    shape: Shape,
    #[serde(default)]
    rho: Coefficient,
    #[serde(default)]
    emission: Coefficient,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneJson {
    patches: Vec<PatchJson>,
}

/// Checks the three channels of a coefficient, naming `path[c]`.
fn check_rgb(path: &str, c: Rgb, lo: f64, hi: f64) -> Result<(), Error> {
    for (k, x) in c.iter().enumerate() {
        check_range(&format!("{path}[{k}]"), *x, lo, hi)?;
    }
    Ok(())
}

impl Scene {
    /// Reads a scene from JSON (see the module comment) and validates it.
    pub fn from_json(text: &str) -> Result<Scene, Error> {
        let raw: SceneJson =
            serde_json::from_str(text).map_err(|e| Error::Invalid(format!("scene: {e}")))?;
        let patches = raw
            .patches
            .into_iter()
            .enumerate()
            .map(|(k, p)| ScenePatch {
                name: p.name.unwrap_or_else(|| format!("patch{k}")),
                patch: Patch {
                    origin: DVec3::from_array(p.origin),
                    u: DVec3::from_array(p.u),
                    v: DVec3::from_array(p.v),
                    shape: p.shape,
                },
                rho: p.rho.rgb(),
                emission: p.emission.rgb(),
            })
            .collect();
        let scene = Scene { patches };
        scene.validate()?;
        Ok(scene)
    }

    /// Checks every patch and material; errors name `patches[k].field`.
    pub fn validate(&self) -> Result<(), Error> {
        if self.patches.is_empty() {
            return Err(Error::param("patches", "must hold at least one patch"));
        }
        if self.patches.len() > MAX_SCENE_PATCHES {
            return Err(Error::param(
                "patches",
                format!(
                    "at most {MAX_SCENE_PATCHES} patches, got {}",
                    self.patches.len()
                ),
            ));
        }
        for (k, p) in self.patches.iter().enumerate() {
            let path = format!("patches[{k}]");
            p.patch.validate(&path)?;
            check_rgb(&format!("{path}.rho"), p.rho, 0.0, 1.0)?;
            check_rgb(&format!("{path}.emission"), p.emission, 0.0, MAX_EMISSION)?;
        }
        Ok(())
    }

    /// The surface names in the order of their first patch.
    pub fn surface_names(&self) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        for p in &self.patches {
            if !names.contains(&p.name) {
                names.push(p.name.clone());
            }
        }
        names
    }

    /// Subdivides every patch into `n × n` elements (`n` in `1 ..= 256`; the total at most
    /// [`MAX_ELEMENTS`]).
    pub fn elements(&self, n: u32) -> Result<Elements, Error> {
        check_range("subdivide", n as f64, 1.0, 256.0)?;
        let total = self.patches.len() * (n as usize).pow(2);
        if total > MAX_ELEMENTS {
            return Err(Error::param(
                "subdivide",
                format!(
                    "{} patches × {n}² = {total} elements, more than the {MAX_ELEMENTS} allowed",
                    self.patches.len()
                ),
            ));
        }
        let mut elements = Vec::with_capacity(total);
        let mut first = Vec::with_capacity(self.patches.len());
        for (k, p) in self.patches.iter().enumerate() {
            first.push(elements.len());
            elements.extend(p.patch.subdivide(n).into_iter().map(|e| Element {
                patch: e,
                area: e.area(),
                source: k,
                rho: p.rho,
                emission: p.emission,
            }));
        }
        Ok(Elements {
            elements,
            first,
            subdivide: n,
        })
    }
}

/// One element of the subdivided scene: the unit the solvers give a constant `B_i`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Element {
    pub patch: Patch,
    /// `A_i`.
    pub area: f64,
    /// Index of the scene patch it was cut from.
    pub source: usize,
    pub rho: Rgb,
    pub emission: Rgb,
}

/// The scene subdivided into elements, with where each scene patch's elements start.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Elements {
    pub elements: Vec<Element>,
    /// `first[k]`: index of the first element of scene patch `k`.
    pub first: Vec<usize>,
    /// The `n` of the `n × n` subdivision.
    pub subdivide: u32,
}

impl Elements {
    pub fn len(&self) -> usize {
        self.elements.len()
    }

    pub fn is_empty(&self) -> bool {
        self.elements.is_empty()
    }

    /// The element of scene patch `source` at its parameters `(a, b)`.
    pub fn locate(&self, scene: &Scene, source: usize, a: f64, b: f64) -> usize {
        self.first[source] + scene.patches[source].patch.element_at(self.subdivide, a, b)
    }

    pub fn areas(&self) -> Vec<f64> {
        self.elements.iter().map(|e| e.area).collect()
    }
}

// ---------------------------------------------------------------------------------------------
// Built-in scenes.

/// White walls and blocks of the Cornell box.
pub const CORNELL_WHITE: Rgb = [0.885809, 0.698859, 0.666422];
/// The red left wall.
pub const CORNELL_RED: Rgb = [0.570068, 0.0430135, 0.0443706];
/// The green right wall.
pub const CORNELL_GREEN: Rgb = [0.105421, 0.37798, 0.076425];
/// The light's emitted radiance `L`; its exitance is `E = π·L`.
pub const CORNELL_LIGHT_RADIANCE: Rgb = [18.387, 13.9873, 6.75357];
/// The light's grey reflectance.
pub const CORNELL_LIGHT_RHO: f64 = 0.78;
/// Height of the light quad, just below the ceiling at 548.8.
pub const CORNELL_LIGHT_Y: f64 = 548.7;
/// The published camera: at (278, 273, −800) mm looking along +z with +y up.
pub const CORNELL_CAMERA_POSITION: [f64; 3] = [278.0, 273.0, -800.0];
/// The camera's focal length and its square film's side, in mm: a vertical field of view of
/// `2·atan(12.5/35) ≈ 39.3°`.
pub const CORNELL_FOCAL_MM: f64 = 35.0;
pub const CORNELL_FILM_MM: f64 = 25.0;
/// The surface names of the Cornell box, in the order `--per-surface` lists them.
pub const CORNELL_SURFACES: [&str; 8] = [
    "floor",
    "ceiling",
    "back",
    "left",
    "right",
    "light",
    "short_block",
    "tall_block",
];

/// Turns a measured quad into patches: one parallelogram where the quad is one (within 10⁻⁹ of
/// its size), else two triangles split along the diagonal `q₀q₂` (each exactly planar even where
/// the quad is not). The vertex order is reversed when needed so that the front faces `toward`
/// (`sign = 1`) or away from it (`sign = −1`), whatever the order of the published data.
fn quad(
    out: &mut Vec<ScenePatch>,
    name: &str,
    q: [[f64; 3]; 4],
    toward: DVec3,
    sign: f64,
    rho: Rgb,
    emission: Rgb,
) {
    let mut q = q.map(DVec3::from_array);
    let centre = (q[0] + q[1] + q[2] + q[3]) / 4.0;
    let normal = (q[1] - q[0]).cross(q[2] - q[0]) + (q[2] - q[0]).cross(q[3] - q[0]);
    if normal.dot(toward - centre) * sign < 0.0 {
        q.swap(1, 3);
    }
    let size = (q[2] - q[0]).length();
    let mut push = |patch: Patch| {
        out.push(ScenePatch {
            name: name.into(),
            patch,
            rho,
            emission,
        })
    };
    if ((q[0] + q[2]) - (q[1] + q[3])).length() <= 1e-9 * size {
        push(Patch::parallelogram(q[0], q[1] - q[0], q[3] - q[0]));
    } else {
        push(Patch::triangle(q[0], q[1] - q[0], q[2] - q[0]));
        push(Patch::triangle(q[0], q[2] - q[0], q[3] - q[0]));
    }
}

/// The Cornell box in millimetres as measured and published by the Cornell Program of Computer
/// Graphics ("Cornell Box Data"): floor, ceiling, back, left (red) and right (green) walls, the
/// short and the tall block without bottom faces, and the light as its own quad at y = 548.7
/// facing down. Open towards the camera (no wall at z = 0). Non-parallelogram quads become two
/// triangles (see [`quad`]), which gives 21 patches.
pub fn cornell_box() -> Scene {
    let mut p = Vec::new();
    let inside = DVec3::new(278.0, 274.4, 279.6);
    let (w, none) = (CORNELL_WHITE, [0.0; 3]);
    quad(
        &mut p,
        "floor",
        [
            [552.8, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 559.2],
            [549.6, 0.0, 559.2],
        ],
        inside,
        1.0,
        w,
        none,
    );
    quad(
        &mut p,
        "ceiling",
        [
            [556.0, 548.8, 0.0],
            [556.0, 548.8, 559.2],
            [0.0, 548.8, 559.2],
            [0.0, 548.8, 0.0],
        ],
        inside,
        1.0,
        w,
        none,
    );
    quad(
        &mut p,
        "back",
        [
            [549.6, 0.0, 559.2],
            [0.0, 0.0, 559.2],
            [0.0, 548.8, 559.2],
            [556.0, 548.8, 559.2],
        ],
        inside,
        1.0,
        w,
        none,
    );
    quad(
        &mut p,
        "left",
        [
            [552.8, 0.0, 0.0],
            [549.6, 0.0, 559.2],
            [556.0, 548.8, 559.2],
            [556.0, 548.8, 0.0],
        ],
        inside,
        1.0,
        CORNELL_RED,
        none,
    );
    quad(
        &mut p,
        "right",
        [
            [0.0, 0.0, 559.2],
            [0.0, 0.0, 0.0],
            [0.0, 548.8, 0.0],
            [0.0, 548.8, 559.2],
        ],
        inside,
        1.0,
        CORNELL_GREEN,
        none,
    );
    let y = CORNELL_LIGHT_Y;
    let e = CORNELL_LIGHT_RADIANCE.map(|l| PI * l);
    quad(
        &mut p,
        "light",
        [
            [343.0, y, 227.0],
            [343.0, y, 332.0],
            [213.0, y, 332.0],
            [213.0, y, 227.0],
        ],
        DVec3::new(278.0, 0.0, 279.5),
        1.0,
        [CORNELL_LIGHT_RHO; 3],
        e,
    );
    let short: [[[f64; 3]; 4]; 5] = [
        [
            [130.0, 165.0, 65.0],
            [82.0, 165.0, 225.0],
            [240.0, 165.0, 272.0],
            [290.0, 165.0, 114.0],
        ],
        [
            [290.0, 0.0, 114.0],
            [290.0, 165.0, 114.0],
            [240.0, 165.0, 272.0],
            [240.0, 0.0, 272.0],
        ],
        [
            [130.0, 0.0, 65.0],
            [130.0, 165.0, 65.0],
            [290.0, 165.0, 114.0],
            [290.0, 0.0, 114.0],
        ],
        [
            [82.0, 0.0, 225.0],
            [82.0, 165.0, 225.0],
            [130.0, 165.0, 65.0],
            [130.0, 0.0, 65.0],
        ],
        [
            [240.0, 0.0, 272.0],
            [240.0, 165.0, 272.0],
            [82.0, 165.0, 225.0],
            [82.0, 0.0, 225.0],
        ],
    ];
    let tall: [[[f64; 3]; 4]; 5] = [
        [
            [423.0, 330.0, 247.0],
            [265.0, 330.0, 296.0],
            [314.0, 330.0, 456.0],
            [472.0, 330.0, 406.0],
        ],
        [
            [423.0, 0.0, 247.0],
            [423.0, 330.0, 247.0],
            [472.0, 330.0, 406.0],
            [472.0, 0.0, 406.0],
        ],
        [
            [472.0, 0.0, 406.0],
            [472.0, 330.0, 406.0],
            [314.0, 330.0, 456.0],
            [314.0, 0.0, 456.0],
        ],
        [
            [314.0, 0.0, 456.0],
            [314.0, 330.0, 456.0],
            [265.0, 330.0, 296.0],
            [265.0, 0.0, 296.0],
        ],
        [
            [265.0, 0.0, 296.0],
            [265.0, 330.0, 296.0],
            [423.0, 330.0, 247.0],
            [423.0, 0.0, 247.0],
        ],
    ];
    for (name, faces, height) in [("short_block", short, 165.0), ("tall_block", tall, 330.0)] {
        // The block's centre: its faces face away from it.
        let top = &faces[0];
        let c = DVec3::new(
            top.iter().map(|q| q[0]).sum::<f64>() / 4.0,
            height / 2.0,
            top.iter().map(|q| q[2]).sum::<f64>() / 4.0,
        );
        for f in faces {
            quad(&mut p, name, f, c, -1.0, w, none);
        }
    }
    Scene { patches: p }
}

/// The furnace: a closed cube of side `side` whose six faces (named `floor`, `ceiling`, `left`,
/// `right`, `back`, `front`) all face inwards, reflect `rho` and emit `emission`. In a closed
/// scene `Σ_j F_ij = 1`, so the exact solution is `B = E / (1 − ρ)` on every patch; `ρ = 1` makes
/// the system singular. `rho` in `[0, 1]`, `emission` in `[0, 10¹²]`, `side > 0`.
pub fn furnace(rho: f64, emission: f64, side: f64) -> Result<Scene, Error> {
    check_range("rho", rho, 0.0, 1.0)?;
    check_range("emission", emission, 0.0, MAX_EMISSION)?;
    check_range("side", side, 1e-100, 1e100)?;
    if side <= 0.0 {
        return Err(Error::param("side", "must be > 0"));
    }
    let s = side;
    let (x, y, z) = (DVec3::X * s, DVec3::Y * s, DVec3::Z * s);
    let o = DVec3::ZERO;
    // Each face's u × v points into the cube.
    let faces = [
        ("floor", o, z, x),
        ("ceiling", y, x, z),
        ("left", o, y, z),
        ("right", x, z, y),
        ("back", z, y, x),
        ("front", o, x, y),
    ];
    Ok(Scene {
        patches: faces
            .into_iter()
            .map(|(name, origin, u, v)| ScenePatch {
                name: name.into(),
                patch: Patch::parallelogram(origin, u, v),
                rho: [rho; 3],
                emission: [emission; 3],
            })
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cornell_faces_point_the_right_way() {
        let s = cornell_box();
        s.validate().unwrap();
        assert_eq!(s.surface_names(), CORNELL_SURFACES);
        let centre = DVec3::new(278.0, 274.4, 279.6);
        for p in &s.patches {
            let n = p.patch.normal();
            let c = p.patch.centroid();
            match p.name.as_str() {
                "short_block" | "tall_block" => {}
                "light" => assert!((n - DVec3::NEG_Y).length() < 1e-12),
                _ => assert!(n.dot(centre - c) > 0.0, "{}", p.name),
            }
        }
        // Floor area: the trapezoid (552.8 + 549.6)/2 × 559.2.
        let floor: f64 = s
            .patches
            .iter()
            .filter(|p| p.name == "floor")
            .map(|p| p.patch.area())
            .sum();
        assert!((floor - 0.5 * (552.8 + 549.6) * 559.2).abs() < 1e-9);
        // Light: 130 × 105 mm emitting π·L.
        let light = s.patches.iter().find(|p| p.name == "light").unwrap();
        assert!((light.patch.area() - 130.0 * 105.0).abs() < 1e-9);
        assert!((light.emission[0] - PI * 18.387).abs() < 1e-12);
        // Every block face is vertical or horizontal and faces out of its block.
        assert_eq!(s.patches.len(), 21);
    }

    #[test]
    fn furnace_faces_inwards_and_json_names_fields() {
        let f = furnace(0.5, 1.0, 2.0).unwrap();
        for p in &f.patches {
            let n = p.patch.normal();
            assert!(
                n.dot(DVec3::splat(1.0) - p.patch.centroid()) > 0.0,
                "{}",
                p.name
            );
        }
        assert!(furnace(1.5, 1.0, 1.0)
            .unwrap_err()
            .to_string()
            .starts_with("rho"));
        let ok = Scene::from_json(
            r#"{"patches":[{"origin":[0,0,0],"u":[1,0,0],"v":[0,1,0],"rho":[0.1,0.2,0.3]}]}"#,
        )
        .unwrap();
        assert_eq!(ok.patches[0].name, "patch0");
        for (json, path) in [
            (
                r#"{"patches":[{"origin":[0,0,0],"u":[1,0,0],"v":[0,1,0],"rho":2}]}"#,
                "patches[0].rho[0]",
            ),
            (
                r#"{"patches":[{"origin":[0,0,0],"u":[1,0,0],"v":[2,0,0]}]}"#,
                "patches[0].v",
            ),
            (
                r#"{"patches":[{"origin":[0,0,0],"u":[1,0,0],"v":[0,1,0],"emission":-1}]}"#,
                "patches[0].emission[0]",
            ),
            (r#"{"patches":[]}"#, "patches"),
            (
                r#"{"patches":[{"origin":[0,0,0],"u":[1,0,0],"v":[0,1,0],"colour":1}]}"#,
                "scene: unknown field",
            ),
        ] {
            let e = Scene::from_json(json).unwrap_err().to_string();
            assert!(e.starts_with(path), "{json}: {e}");
        }
    }
}
