//! Looking at a radiosity solution ("Radiosity Aspects (1)": it is viewpoint-independent and
//! needs a rendering step): the camera as an orbit around the scene (the Cornell box's published
//! camera at the orbit's origin), radiosities mapped to display values, and the element mesh
//! drawn through the polygon renderer with given colours — vertex radiosities Gouraud-
//! interpolated, or one colour per element — with the mesh and a highlighted element as lines.

use super::problem::RadiosityScene;
use crate::error::Error;
use crate::radiosity::display::DisplayMesh;
use crate::radiosity::scene::{
    Rgb, Scene, CORNELL_CAMERA_POSITION, CORNELL_FILM_MM, CORNELL_FOCAL_MM,
};
use crate::raster::{Camera, ColouredMesh, Colours, EdgeStyle, Options, Renderer, Stats};
use crate::spec::{field, number, object, Kind, Params};
use glam::{DMat3, DVec3, Vec3};
use serde::{Deserialize, Serialize};

/// The camera as an orbit around the scene's centre: yaw about the vertical, pitch up or down,
/// zoom towards the centre. The origin of the orbit (0°, 0°, 1×) is the scene's own camera.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Orbit {
    pub yaw: f64,
    pub pitch: f64,
    pub zoom: f64,
}

impl Default for Orbit {
    fn default() -> Self {
        Orbit {
            yaw: 0.0,
            pitch: 0.0,
            zoom: 1.0,
        }
    }
}

impl Params for Orbit {
    fn spec() -> Kind {
        object(vec![
            field("yaw", number(-180.0, 180.0)),
            field("pitch", number(-85.0, 85.0)),
            field("zoom", number(0.25, 4.0)),
        ])
    }
}

/// The vertical field of view of the Cornell box's camera: `2·atan(film / 2 / focal)`.
pub fn cornell_fov_deg() -> f64 {
    2.0 * (0.5 * CORNELL_FILM_MM / CORNELL_FOCAL_MM)
        .atan()
        .to_degrees()
}

/// The camera for `scene` seen along `orbit`. The Cornell box's origin is its published camera
/// (at (278, 273, −800) looking along +z, pivoting about the box's centre at the same height);
/// any other scene is framed the same way from its bounding box: looking along +z at its
/// centre, its front face filling the picture's height.
pub fn camera(kind: RadiosityScene, scene: &Scene, orbit: &Orbit) -> Camera {
    let fov = cornell_fov_deg();
    let (pivot, offset) = match kind {
        RadiosityScene::Cornell => {
            let eye = DVec3::from_array(CORNELL_CAMERA_POSITION);
            let pivot = DVec3::new(eye.x, eye.y, 279.6);
            (pivot, eye - pivot)
        }
        RadiosityScene::Furnace => {
            let (lo, hi) = bounds(scene);
            let half = 0.5 * (hi - lo);
            let d = half.y * 1.04 / (0.5 * fov).to_radians().tan() + half.z;
            (0.5 * (lo + hi), DVec3::new(0.0, 0.0, -d))
        }
    };
    let turn = DMat3::from_rotation_y(orbit.yaw.to_radians())
        * DMat3::from_rotation_x(orbit.pitch.to_radians());
    let eye = pivot + turn * offset / orbit.zoom.max(1e-3);
    Camera {
        position: eye.to_array(),
        look_at: pivot.to_array(),
        up: [0.0, 1.0, 0.0],
        fov_deg: fov,
        near: 1e-3 * offset.length(),
    }
}

fn bounds(scene: &Scene) -> (DVec3, DVec3) {
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    for p in &scene.patches {
        for v in p.patch.vertices().as_slice() {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
    }
    if lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (DVec3::ZERO, DVec3::ONE)
    }
}

/// The display gamma: display value `(exposure · B)^(1/2.2)` per channel, clamped to [0, 1]
/// when turned into pixels.
pub const GAMMA: f64 = 2.2;

/// A radiosity (or a reflectance, or an emission) as a display colour.
pub fn tone(b: Rgb, exposure: f64) -> Vec3 {
    let t = |x: f64| (exposure * x).max(0.0).powf(1.0 / GAMMA) as f32;
    Vec3::new(t(b[0]), t(b[1]), t(b[2]))
}

/// How the element colours reach the pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Interpolation {
    /// Vertex values (each the mean of its elements') interpolated across the triangles.
    #[default]
    Gouraud,
    /// One value per element.
    Flat,
}

/// Lines over the picture: the element mesh, one highlighted element.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Lines {
    pub mesh: bool,
    pub highlight: Option<usize>,
}

/// The mesh's colour and the highlight's.
const MESH_LINE: Vec3 = Vec3::new(0.08, 0.08, 0.1);
const HIGHLIGHT_LINE: Vec3 = Vec3::new(1.0, 0.55, 0.1);

/// Draws `mesh` with element values `values` (already display colours: one per element for
/// flat, per vertex for Gouraud) into `renderer` (cleared first).
pub fn draw(
    renderer: &mut Renderer,
    mesh: &DisplayMesh,
    vertex: &[Vec3],
    element: &[Vec3],
    interpolation: Interpolation,
    lines: Lines,
    camera: &Camera,
) -> Result<Stats, Error> {
    let positions: Vec<Vec3> = mesh
        .positions
        .iter()
        .map(|p| Vec3::from_array(*p))
        .collect();
    let face: Vec<Vec3>;
    let colours = match interpolation {
        Interpolation::Gouraud => Colours::Vertex(vertex),
        Interpolation::Flat => {
            face = mesh
                .triangle_element
                .iter()
                .map(|&e| element.get(e as usize).copied().unwrap_or(Vec3::ZERO))
                .collect();
            Colours::Face(&face)
        }
    };
    let styles: Vec<EdgeStyle> = mesh
        .triangle_element
        .iter()
        .zip(&mesh.element_edges)
        .map(|(&e, &mask)| {
            if lines.highlight == Some(e as usize) {
                EdgeStyle {
                    mask,
                    colour: HIGHLIGHT_LINE,
                    width: 3.0,
                }
            } else if lines.mesh {
                EdgeStyle {
                    mask,
                    colour: MESH_LINE,
                    width: 1.0,
                }
            } else {
                EdgeStyle::NONE
            }
        })
        .collect();
    let any_lines = lines.mesh || lines.highlight.is_some();
    renderer.clear();
    renderer.draw_colours(
        &ColouredMesh {
            positions: &positions,
            triangles: &mesh.triangles,
            colours,
            edges: any_lines.then_some(&styles[..]),
        },
        camera,
        &Options::default(),
    )
}

/// The element under pixel `(x, y)` of a `width × height` picture of `mesh` (the nearest one
/// the pixel's centre shows), or `None`: the mesh is drawn into a one-row band with each
/// element's index as its colour (f32 holds integers up to 2²⁴ exactly).
pub fn pick(
    mesh: &DisplayMesh,
    camera: &Camera,
    width: u32,
    height: u32,
    x: u32,
    y: u32,
) -> Result<Option<usize>, Error> {
    if x >= width || y >= height {
        return Ok(None);
    }
    let rows = crate::image::Rows {
        begin: y,
        end: y + 1,
    };
    let mut r = Renderer::new(width, height, rows)?;
    let ids: Vec<Vec3> = mesh
        .triangle_element
        .iter()
        .map(|&e| Vec3::new(e as f32 + 1.0, 0.0, 0.0))
        .collect();
    let positions: Vec<Vec3> = mesh
        .positions
        .iter()
        .map(|p| Vec3::from_array(*p))
        .collect();
    r.draw_colours(
        &ColouredMesh {
            positions: &positions,
            triangles: &mesh.triangles,
            colours: Colours::Face(&ids),
            edges: None,
        },
        camera,
        &Options::default(),
    )?;
    let id = r.intensities()[x as usize].x;
    Ok((r.is_covered(x as usize) && id >= 1.0).then(|| id as usize - 1))
}
