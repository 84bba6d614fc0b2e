//! The catalog's entries for reducing intersection calculations (slides 63–69): the bunny ray
//! cast by a structure of choice (in bands, so the worker pool shares a frame), the side-by-side
//! comparison of brute force, bounding volumes, BVH, grid and octree, and the step traces of the
//! grid traversal and the octree.

use super::{Rendered, SceneEntry, Screen, Session, TraceEntry};
use crate::error::Error;
use crate::image::{to_byte, RgbaImage};
use crate::ray::accel::bvh::packet::TILE;
use crate::ray::accel::compare::{self, CompareFigures};
use crate::ray::accel::grid_trace::{self, GridTraversalRequest};
use crate::ray::accel::objects::Objects;
use crate::ray::accel::octree_view::{self, OctreeViewRequest};
use crate::ray::accel::raydef::{bunny, RayDef};
use crate::ray::accel::{choose, Accelerated, Aggregate, Bvh, Choice, Grid, Octree, Structure};
use crate::ray::counts::Counts;
use crate::ray::shape::Shape;
use crate::scene::Skipped;
use crate::spec::{choice, field, integer, object, Kind, Params};
use serde::{Deserialize, Serialize};
use std::cell::Cell;
use std::rc::Rc;

pub(super) fn scenes() -> Vec<SceneEntry> {
    vec![
        SceneEntry::new::<Raycast>(
            "raycast",
            "the Stanford bunny under the primary rays of data/raydef.json, cast through a BVH, grid or octree or by brute force",
            &["image"],
            true,
            raycast,
        ),
        SceneEntry::new::<AccelCompare>(
            "accel-compare",
            "brute force, bounding volumes, BVH, grid and octree on n small objects: tests per ray, time and a heat image of the tests per pixel each",
            &["scene", "brute-force", "bounding-volumes", "bvh", "grid", "octree"],
            false,
            accel_compare,
        ),
    ]
}

pub(super) fn traces() -> Vec<TraceEntry> {
    vec![
        TraceEntry::new::<GridTraversalRequest, _>(
            "grid-traversal",
            "the incremental grid traversal of slides 67–69 cell by cell: potential exit faces, s_k, tMax/tDelta and the trial exit plane's sectors",
            |_, r| grid_trace::trace(&r),
        ),
        TraceEntry::new::<OctreeViewRequest, _>(
            "octree-view",
            "the octree of a scene of objects and the leaves one ray visits front to back",
            |_, r| octree_view::trace(&r),
        ),
    ]
}

/// How `raycast` picks its structure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Pick {
    /// What the plan chooses for the scene's size.
    #[default]
    Plan,
    None,
    Bvh,
    Grid,
    Octree,
}

/// The parameters of `raycast`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Raycast {
    pub structure: Pick,
}

impl Params for Raycast {
    fn spec() -> Kind {
        object(vec![field(
            "structure",
            choice(&["plan", "none", "bvh", "grid", "octree"]),
        )])
    }
}

/// Work of one band of `raycast` (summed over the bands of a frame: the rays and hits are the
/// frame's; the tests are those the bands' packets made, and a band that cuts through a tile
/// casts it as two smaller packets).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, ts_rs::TS)]
pub struct RaycastWork {
    pub rays: u64,
    pub hits: u64,
    /// Ray–primitive tests.
    pub tests: u64,
    /// Slab tests of node boxes: a ray's own, and a BVH packet's interval tests (one per box
    /// for the whole packet).
    pub node_boxes: u64,
    pub cells: u64,
    /// Over the hits, the sum of 20 bits of a hash of the ray's pixel, the primitive hit and the
    /// bits of its `t`: two casts with the same digest found, but for a chance of about one in
    /// a million, the same primitive at the same `t`, to the last bit, for every ray. (A sum,
    /// so that it adds up over bands.)
    pub hit_digest: u64,
}

/// 20 bits of a hash (splitmix64's finaliser) of one hit, for [`RaycastWork::hit_digest`].
fn hit_hash(pixel: u64, primitive: u32, t: f64) -> u64 {
    let mut z = (pixel << 32 | primitive as u64) ^ t.to_bits().rotate_left(17);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    (z ^ (z >> 31)) & 0xF_FFFF
}

/// What `raycast` did.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct RaycastStats {
    pub structure: Structure,
    pub plan: Choice,
    pub primitives: u64,
    /// Building the structure, in this worker's session (kept for the next frames).
    pub build_ms: f64,
    pub memory_bytes: u64,
    pub work: RaycastWork,
    pub skipped: Vec<Skipped>,
}

/// A structure kept in the session with the time its build took.
struct Timed<T> {
    value: T,
    ms: Cell<f64>,
}

/// `build()` under `key` in the session, timed when it is built now.
fn timed<T: 'static>(
    session: &mut Session,
    key: &str,
    build: impl FnOnce() -> T,
) -> Result<Rc<Timed<T>>, Error> {
    let t0 = session.now();
    let fresh = Cell::new(false);
    let out = session.cached(key, || {
        fresh.set(true);
        Ok(Timed {
            value: build(),
            ms: Cell::new(0.0),
        })
    })?;
    if fresh.get() {
        out.ms.set((session.now() - t0) * 1e3);
    }
    Ok(out)
}

fn raycast(session: &mut Session, p: Raycast, screen: &Screen) -> Result<Rendered, Error> {
    let rows = screen.rows()?;
    let mesh = session.cached("raycast:bunny", bunny)?;
    let plan = choose(mesh.triangles.len());
    let structure = match p.structure {
        Pick::Plan => plan.structure,
        Pick::None => Structure::None,
        Pick::Bvh => Structure::Bvh,
        Pick::Grid => Structure::Grid,
        Pick::Octree => Structure::Octree,
    };
    let scene = timed(
        session,
        &format!("raycast:bunny:{}", structure.name()),
        || Accelerated::build(vec![Shape::Mesh((*mesh).clone())], structure),
    )?;
    let camera = RayDef::get().screen(screen.width, screen.height);
    let mut img = RgbaImage::new(screen.width, rows.len());
    let mut counts = Counts::default();
    let (mut hits, mut digest) = (0, 0);
    // Strips of rows, each cast tile by tile: neighbouring rays, which the BVH traces as one
    // packet.
    let ((tw, th), range) = (TILE, rows.range());
    let mut rays = Vec::new();
    let mut found = Vec::new();
    // The rays of a column share `s_x`, those of a row `s_y`: each is worked out once.
    let sx: Vec<f64> = (0..screen.width).map(|col| camera.sx(col)).collect();
    let mut sy = Vec::new();
    let miss = [0.07f32, 0.08, 0.11].map(to_byte);
    let width = screen.width as usize;
    for top in range.clone().step_by(th as usize) {
        rays.clear();
        let rows = top..(top + th).min(range.end);
        sy.clear();
        sy.extend(rows.clone().map(|row| camera.sy(row)));
        for left in (0..screen.width).step_by(tw as usize) {
            for &sy in &sy {
                for col in left..(left + tw).min(screen.width) {
                    rays.push(camera.ray_at(sx[col as usize], sy));
                }
            }
        }
        found.clear();
        // Only `t`, the triangle and the normal are drawn: the hits cut down to those.
        scene
            .value
            .closest_briefs(&rays, 0.0, f64::INFINITY, &mut counts, &mut found);
        // The pixels in the rays' order: tile by tile, row by row within a tile.
        let mut k = 0;
        for left in (0..screen.width).step_by(tw as usize) {
            for row in rows.clone() {
                let line = (row - range.start) as usize * width;
                for col in left..(left + tw).min(screen.width) {
                    let rgb = match &found[k] {
                        Some(h) => {
                            hits += 1;
                            let pixel = row as u64 * screen.width as u64 + col as u64;
                            digest += hit_hash(pixel, h.primitive, h.t);
                            let s = (0.15 + 0.85 * h.normal.dot(rays[k].direction).abs()) as f32;
                            [s, s * 0.93, s * 0.84].map(to_byte)
                        }
                        None => miss,
                    };
                    k += 1;
                    let i = 4 * (line + col as usize);
                    img.pixels[i..i + 4].copy_from_slice(&[rgb[0], rgb[1], rgb[2], 255]);
                }
            }
        }
    }
    let stats = RaycastStats {
        structure,
        primitives: mesh.triangles.len() as u64,
        build_ms: scene.ms.get(),
        memory_bytes: scene.value.memory_bytes() as u64,
        work: RaycastWork {
            rays: (rows.len() * screen.width) as u64,
            hits,
            tests: counts.primitive_tests(),
            node_boxes: counts.node_box,
            cells: counts.cell,
            hit_digest: digest,
        },
        skipped: if p.structure == Pick::Plan {
            plan.skipped.clone()
        } else {
            Vec::new()
        },
        plan,
    };
    Ok(Rendered {
        images: vec![img],
        stats: serde_json::to_value(stats).map_err(|e| Error::Invalid(e.to_string()))?,
    })
}

/// The parameters of `accel-compare`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct AccelCompare {
    /// Objects in the scene (eight triangles each).
    pub objects: u32,
    pub seed: u32,
}

impl Default for AccelCompare {
    fn default() -> Self {
        AccelCompare {
            objects: 1000,
            seed: 1,
        }
    }
}

impl Params for AccelCompare {
    fn spec() -> Kind {
        object(vec![
            field("objects", integer(10, 100_000)),
            field("seed", integer(0, 1_000_000)),
        ])
    }
}

fn accel_compare(
    session: &mut Session,
    p: AccelCompare,
    screen: &Screen,
) -> Result<Rendered, Error> {
    screen.rows()?;
    let (n, seed) = (p.objects as usize, p.seed as u64);
    let key = |what: &str| format!("accel-compare:{what}:{n}:{seed}");
    let objects = session.cached(&key("objects"), || Ok(Objects::random(n, seed, false)))?;
    let bvh = timed(session, &key("bvh"), || Bvh::build((*objects).clone()))?;
    let grid = timed(session, &key("grid"), || Grid::build((*objects).clone()))?;
    let octree = timed(session, &key("octree"), || {
        Octree::build((*objects).clone())
    })?;
    let scene = compare::Scene {
        objects: &objects,
        bvh: &bvh.value,
        grid: &grid.value,
        octree: &octree.value,
        build_ms: [bvh.ms.get(), grid.ms.get(), octree.ms.get()],
    };
    let (images, figures): (Vec<RgbaImage>, CompareFigures) =
        compare::compare(&scene, screen.width, screen.height, session.clock());
    Ok(Rendered {
        images,
        stats: serde_json::to_value(figures).map_err(|e| Error::Invalid(e.to_string()))?,
    })
}
