//! Brute force, bounding volumes, BVH, grid and octree side by side on the scene of
//! [`super::objects`] (slides 63–66): for each, the intersection tests a ray needs, the
//! traversal steps (boxes, cells), the time, and an image of the tests per pixel.
//!
//! Brute force tests `8n` triangles per ray and bounding volumes `n` spheres, which at 100,000
//! objects would take seconds a frame: above a budget of tests they cast an evenly spaced
//! subset of the rays (each standing for a block of pixels in its image), and their time per
//! ray is measured on that subset. Every method's hits are checked against the BVH's on the
//! rays it cast (`agree`).

use super::objects::Objects;
use super::{choose, Aggregate, Bvh, Choice, Grid, Octree};
use crate::image::RgbaImage;
use crate::measure::Clock;
use crate::ray::counts::Counts;
use crate::ray::hit::Hit;
use crate::ray::ray::Ray64;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// The object counts of the log-log plot.
pub const LADDER: [u32; 9] = [10, 30, 100, 300, 1000, 3000, 10_000, 30_000, 100_000];
/// Triangle tests (or their cost: a bounding-sphere test counts two) a brute-force method may
/// spend on one frame before it samples rays, so that a frame stays interactive.
pub const BUDGET: f64 = 1.5e6;
/// The camera: on the z axis looking at the cube's centre.
const EYE: DVec3 = DVec3::new(0.0, 0.0, 3.4);
const FOV_DEG: f64 = 44.0;

/// The methods compared, in the widget's order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    BruteForce,
    BoundingVolumes,
    Bvh,
    Grid,
    Octree,
}

pub const METHODS: [Method; 5] = [
    Method::BruteForce,
    Method::BoundingVolumes,
    Method::Bvh,
    Method::Grid,
    Method::Octree,
];

/// One method's figures.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct MethodFigures {
    pub method: Method,
    /// Ray–primitive and bounding-volume tests per ray.
    pub tests_per_ray: f64,
    /// Node boxes and cells per ray.
    pub steps_per_ray: f64,
    /// The frame's casting time (of the rays cast) and per ray.
    pub ms: f64,
    pub us_per_ray: f64,
    /// Building the structure (0 for the brute forces), as long as it took in this session.
    pub build_ms: f64,
    pub rays_cast: u64,
    pub hits: u64,
    /// Every hit equal to the BVH's.
    pub agree: bool,
}

/// What one comparison found.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct CompareFigures {
    pub objects: u64,
    pub triangles: u64,
    pub rays: u64,
    pub methods: Vec<MethodFigures>,
    /// The tests per ray that the heat images show at full brightness.
    pub heat_max: f64,
    pub ladder: Vec<u32>,
    /// What the plan would build for this many objects.
    pub plan: Choice,
}

/// The scene with its three structures (built once and kept by the caller) and their build
/// times, each 0 when it was not built for this request.
pub struct Scene<'a> {
    pub objects: &'a Objects,
    pub bvh: &'a Bvh<Objects>,
    pub grid: &'a Grid<Objects>,
    pub octree: &'a Octree<Objects>,
    pub build_ms: [f64; 3],
}

impl Scene<'_> {
    fn cast(&self, m: Method, ray: &Ray64, c: &mut Counts) -> Option<Hit> {
        let inf = f64::INFINITY;
        match m {
            Method::BruteForce => self.objects.every_face(ray, c),
            Method::BoundingVolumes => self.objects.bounding_volumes(ray, c),
            Method::Bvh => self.bvh.closest_hit(ray, 0.0, inf, c),
            Method::Grid => self.grid.closest_hit(ray, 0.0, inf, c),
            Method::Octree => self.octree.closest_hit(ray, 0.0, inf, c),
        }
    }

    /// Tests per ray a method spends at most, for the sampling budget.
    fn cost(&self, m: Method) -> f64 {
        let n = self.objects.items.len() as f64;
        match m {
            Method::BruteForce => 8.0 * n,
            Method::BoundingVolumes => 2.0 * n,
            _ => 1.0,
        }
    }
}

/// The primary ray through pixel `(x, y)`.
pub fn camera_ray(x: u32, y: u32, width: u32, height: u32) -> Ray64 {
    let t = (FOV_DEG.to_radians() / 2.0).tan();
    let (w, h) = (width as f64, height as f64);
    let sx = (2.0 * (x as f64 + 0.5) / w - 1.0) * t * (w / h);
    let sy = (1.0 - 2.0 * (y as f64 + 0.5) / h) * t;
    Ray64 {
        origin: EYE,
        direction: DVec3::new(sx, sy, -1.0).normalize(),
    }
}

/// A dark-blue-to-yellow ramp for `v ∈ [0, 1]`.
fn heat(v: f64) -> [f32; 3] {
    const STOPS: [[f32; 3]; 5] = [
        [0.07, 0.06, 0.2],
        [0.23, 0.18, 0.55],
        [0.13, 0.56, 0.55],
        [0.52, 0.83, 0.29],
        [0.99, 0.91, 0.15],
    ];
    let x = v.clamp(0.0, 1.0) as f32 * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f32;
    std::array::from_fn(|c| STOPS[i][c] * (1.0 - f) + STOPS[i + 1][c] * f)
}

/// Runs every method on a `width × height` frame: images `[scene, one heat image per
/// method]` and the figures.
pub fn compare(
    scene: &Scene,
    width: u32,
    height: u32,
    clock: &dyn Clock,
) -> (Vec<RgbaImage>, CompareFigures) {
    let rays = (width * height) as usize;
    let mut reference: Vec<Option<Hit>> = vec![None; rays];
    let mut results: Vec<Option<MethodFigures>> = vec![None; METHODS.len()];
    // Per method the blocks of pixels its rays stand for: (x, y, side, tests).
    let mut heats: Vec<Vec<(u32, u32, u32, f64)>> = vec![Vec::new(); METHODS.len()];
    // The BVH first: it is the reference of the others.
    for i in [2, 0, 1, 3, 4] {
        let m = METHODS[i];
        let stride = ((rays as f64 * scene.cost(m) / BUDGET).sqrt().ceil() as u32)
            .clamp(1, width.max(height));
        let mut counts = Counts::default();
        let (mut hits, mut agree, mut cast) = (0u64, true, 0u64);
        let mut cells = Vec::new();
        let t0 = clock.now_seconds();
        for by in (0..height).step_by(stride as usize) {
            for bx in (0..width).step_by(stride as usize) {
                let (x, y) = (
                    (bx + stride / 2).min(width - 1),
                    (by + stride / 2).min(height - 1),
                );
                let before = counts;
                let h = scene.cast(m, &camera_ray(x, y, width, height), &mut counts);
                let k = (y * width + x) as usize;
                if m == Method::Bvh {
                    reference[k] = h;
                } else {
                    agree &= h.map(|h| (h.t, h.object, h.primitive))
                        == reference[k].map(|h| (h.t, h.object, h.primitive));
                }
                hits += h.is_some() as u64;
                cast += 1;
                let tests = counts.primitive_tests() + counts.bounding_sphere
                    - before.primitive_tests()
                    - before.bounding_sphere;
                cells.push((bx, by, stride, tests as f64));
            }
        }
        let ms = (clock.now_seconds() - t0) * 1e3;
        let n = cast.max(1) as f64;
        let build_ms = if i >= 2 { scene.build_ms[i - 2] } else { 0.0 };
        results[i] = Some(MethodFigures {
            method: m,
            tests_per_ray: (counts.primitive_tests() + counts.bounding_sphere) as f64 / n,
            steps_per_ray: (counts.node_box + counts.cell) as f64 / n,
            ms,
            us_per_ray: ms * 1e3 / n,
            build_ms,
            rays_cast: cast,
            hits,
            agree,
        });
        heats[i] = cells;
    }
    // Brute force tests every face: the hottest pixel of any method.
    let heat_max = scene.cost(Method::BruteForce).max(1.0);
    let mut images = vec![RgbaImage::new(width, height)];
    for (k, h) in reference.iter().enumerate() {
        let (x, y) = (k as u32 % width, k as u32 / width);
        let rgb = match h {
            Some(h) => {
                let shade = (0.2
                    + 0.8 * h.normal.dot(EYE - h.point).abs() / (EYE - h.point).length())
                    as f32;
                let hue = (h.object.wrapping_mul(2_654_435_761) >> 24) as f32 / 255.0;
                [
                    shade * (0.75 + 0.25 * hue),
                    shade * 0.85,
                    shade * (1.0 - 0.25 * hue),
                ]
            }
            None => [0.06, 0.07, 0.1],
        };
        images[0].set_rgb(x, y, rgb);
    }
    for cells in &heats {
        let mut img = RgbaImage::new(width, height);
        for &(bx, by, s, tests) in cells {
            let c = heat((1.0 + tests).ln() / (1.0 + heat_max).ln());
            for y in by..(by + s).min(height) {
                for x in bx..(bx + s).min(width) {
                    img.set_rgb(x, y, c);
                }
            }
        }
        images.push(img);
    }
    let figures = CompareFigures {
        objects: scene.objects.items.len() as u64,
        triangles: scene.objects.triangles() as u64,
        rays: rays as u64,
        methods: results.into_iter().flatten().collect(),
        heat_max,
        ladder: LADDER.to_vec(),
        plan: choose(scene.objects.items.len()),
    };
    (images, figures)
}
