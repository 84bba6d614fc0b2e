//! The hemicube of one element ("Radiosity: Form Factors", the hemicube approach), as pictures:
//! the five faces unfolded into a cross around the top face — the item buffer in patch colours,
//! and the delta form factors as a heat map — with the row `F_ij` they give, per surface and for
//! the largest targets.

use super::problem::Problem;
use crate::error::Error;
use crate::image::{RgbaImage, Rows};
use crate::radiosity::form_factor::hemicube::{
    pixel_of, Hemicube, HemicubeOptions, HemicubeStats, HemicubeView,
};
use crate::radiosity::scene::{Elements, Scene};
use crate::spec::{field, integer, object, Kind, Params};
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};

/// The parameters of the `hemicube` scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct HemicubeRequest {
    /// The scene and its subdivision (the other fields do not matter here).
    pub solve: Problem,
    /// The element whose hemicube is shown.
    pub patch: u32,
    /// Pixels per side of the top face (even).
    pub resolution: u32,
}

impl Default for HemicubeRequest {
    fn default() -> Self {
        HemicubeRequest {
            solve: Problem::default(),
            // On the floor at the front: it sees the ceiling with the light, both blocks and the
            // walls, and out of the open front.
            patch: 4,
            resolution: 32,
        }
    }
}

impl Params for HemicubeRequest {
    fn spec() -> Kind {
        object(vec![
            field("solve", Problem::spec()),
            field("patch", integer(0, 100_000)),
            field("resolution", integer(2, 256)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.solve
            .check()
            .map_err(|e| crate::radiosity::form_factor::prefix("solve", e))?;
        HemicubeOptions {
            resolution: self.resolution,
            hemicubes: 1,
        }
        .validate()?;
        let n = self.solve.scene()?.elements(self.solve.subdivide)?.len();
        if self.patch as usize >= n {
            return Err(Error::param(
                "patch",
                format!(
                    "must be an element of the scene, 0 ..= {}, got {}",
                    n - 1,
                    self.patch
                ),
            ));
        }
        Ok(())
    }
}

/// One target's share of the row.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct FormFactorShare {
    pub element: u32,
    pub surface: String,
    pub form_factor: f64,
}

/// What the `hemicube` scene reports.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct HemicubeStatsView {
    pub patch: u32,
    pub surface: String,
    pub elements: u64,
    pub resolution: u32,
    pub area: f64,
    pub centroid: [f64; 3],
    pub normal: [f64; 3],
    /// `Σ_j F_ij`: 1 in a closed scene, less where the hemicube sees out of the open box.
    pub row_sum: f64,
    /// `F_ij` summed over each surface's elements.
    pub per_surface: Vec<FormFactorShare>,
    /// The largest `F_ij`.
    pub top: Vec<FormFactorShare>,
    pub back_facing: u64,
    /// Each surface's colour in the item buffer (display values in [0, 1]).
    pub palette: Vec<[f32; 3]>,
    pub work: HemicubeStats,
}

/// The hemicube of `p.patch` over the elements of `scene`.
pub fn render_view(elements: &Elements, p: &HemicubeRequest) -> Result<HemicubeView, Error> {
    let n = elements.len();
    if p.patch as usize >= n {
        return Err(Error::param(
            "patch",
            format!(
                "must be an element of the scene, 0 ..= {}, got {}",
                n - 1,
                p.patch
            ),
        ));
    }
    let i = p.patch as usize;
    let patches: Vec<_> = elements.elements.iter().map(|e| e.patch).collect();
    let source = patches[i];
    let mut cube = Hemicube::new(p.resolution)?;
    cube.render(
        source.centroid(),
        source.normal(),
        source.u,
        &patches,
        Some(i),
    );
    Ok(cube.view(n))
}

/// The stats of a view.
pub fn stats(
    scene: &Scene,
    elements: &Elements,
    p: &HemicubeRequest,
    v: &HemicubeView,
) -> HemicubeStatsView {
    let i = p.patch as usize;
    let name = |j: usize| scene.patches[elements.elements[j].source].name.clone();
    let names = scene.surface_names();
    let per_surface = names
        .iter()
        .map(|s| FormFactorShare {
            element: 0,
            surface: s.clone(),
            form_factor: (0..elements.len())
                .filter(|&j| name(j) == *s)
                .map(|j| v.form_factors[j])
                .sum(),
        })
        .collect();
    let mut order: Vec<usize> = (0..elements.len())
        .filter(|&j| v.form_factors[j] > 0.0)
        .collect();
    order.sort_by(|&a, &b| v.form_factors[b].total_cmp(&v.form_factors[a]));
    let e = &elements.elements[i];
    HemicubeStatsView {
        patch: p.patch,
        surface: name(i),
        elements: elements.len() as u64,
        resolution: p.resolution,
        area: e.area,
        centroid: e.patch.centroid().to_array(),
        normal: e.patch.normal().to_array(),
        row_sum: v.form_factors.iter().sum(),
        per_surface,
        top: order
            .iter()
            .take(8)
            .map(|&j| FormFactorShare {
                element: j as u32,
                surface: name(j),
                form_factor: v.form_factors[j],
            })
            .collect(),
        back_facing: v.back_facing.len() as u64,
        palette: (0..names.len())
            .map(|k| PALETTE[k % PALETTE.len()])
            .collect(),
        work: v.stats,
    }
}

/// The point of the unfolded cross at picture coordinates `(s, t)` (each in [−2, 2], t up) as a
/// direction in the patch's frame: the top face is the square |s|, |t| ≤ 1 at height 1, each side
/// face is folded out from its edge of the top face (its rim at the edge, its foot at the
/// picture's border); the corners of the picture lie on no face.
fn unfold(s: f64, t: f64) -> Option<DVec3> {
    let (a, b) = (s.abs(), t.abs());
    if a > 2.0 || b > 2.0 || (a > 1.0 && b > 1.0) {
        return None;
    }
    Some(if a <= 1.0 && b <= 1.0 {
        DVec3::new(s, t, 1.0)
    } else if a > 1.0 {
        DVec3::new(s.signum(), t, 2.0 - a)
    } else {
        DVec3::new(s, t.signum(), 2.0 - b)
    })
}

/// Whether picture point `(s, t)` lies within `eps` of a face's border (the net's outline).
fn on_fold(s: f64, t: f64, eps: f64) -> bool {
    let near = |x: f64, to: f64| (x.abs() - to).abs() <= eps;
    let (a, b) = (s.abs(), t.abs());
    (near(s, 1.0) && b <= 2.0) || (near(t, 1.0) && a <= 2.0)
}

/// The surfaces' colours in the item buffer, by surface index (the Cornell box's order: floor,
/// ceiling, back, left, right, light, short block, tall block; other scenes reuse them).
pub const PALETTE: [[f32; 3]; 8] = [
    [0.80, 0.66, 0.45],
    [0.55, 0.72, 0.90],
    [0.70, 0.60, 0.88],
    [0.85, 0.18, 0.15],
    [0.25, 0.70, 0.25],
    [1.00, 0.92, 0.35],
    [0.25, 0.75, 0.75],
    [0.95, 0.55, 0.20],
];

/// A target's colour: its surface's, lighter or darker per element so that neighbours stay
/// apart.
fn item_colour(surface: &[usize], j: usize) -> Vec3 {
    let jitter = 0.6 + 0.4 * ((j as f64 * 0.618_034).fract()) as f32;
    Vec3::from_array(PALETTE[surface[j] % PALETTE.len()]) * jitter
}

/// A heat map from black through red and orange to pale yellow, `v` in [0, 1].
pub fn heat(v: f64) -> Vec3 {
    let v = v.clamp(0.0, 1.0) as f32;
    let stops = [
        Vec3::new(0.02, 0.02, 0.06),
        Vec3::new(0.45, 0.05, 0.35),
        Vec3::new(0.9, 0.3, 0.1),
        Vec3::new(1.0, 0.95, 0.6),
    ];
    let x = v * 3.0;
    let k = (x.floor() as usize).min(2);
    stops[k].lerp(stops[k + 1], x - k as f32)
}

/// The two pictures of the view for the band `rows` of a `width × height` screen: the item
/// buffer and the delta form factors (relative to the largest, on a square-root scale).
pub fn pictures(
    surface: &[usize],
    v: &HemicubeView,
    width: u32,
    height: u32,
    rows: Rows,
) -> [RgbaImage; 2] {
    let mut items = RgbaImage::new(width, rows.len());
    let mut deltas = RgbaImage::new(width, rows.len());
    let max_delta = v
        .faces
        .iter()
        .flat_map(|f| f.delta.iter())
        .copied()
        .fold(0.0f64, f64::max)
        .max(1e-300);
    let back: std::collections::HashSet<usize> = v.back_facing.iter().copied().collect();
    // Within about half a picture pixel of a fold.
    let eps = 2.4 / width.min(height) as f64;
    for y in rows.range() {
        for x in 0..width {
            let s = 4.0 * (x as f64 + 0.5) / width as f64 - 2.0;
            let t = 2.0 - 4.0 * (y as f64 + 0.5) / height as f64;
            let (mut item, mut delta) = (Vec3::splat(0.11), Vec3::splat(0.11));
            if let Some(d) = unfold(s, t) {
                if let Some((face, idx)) = pixel_of(v.resolution, d) {
                    let f = &v.faces[face];
                    item = match f.item[idx] {
                        j if j < 0 => Vec3::new(0.03, 0.03, 0.05),
                        j if back.contains(&(j as usize)) => Vec3::new(0.25, 0.08, 0.08),
                        j => item_colour(surface, j as usize),
                    };
                    delta = heat((f.delta[idx] / max_delta).sqrt());
                }
                if on_fold(s, t, eps) {
                    item = Vec3::splat(0.9);
                    delta = Vec3::splat(0.9);
                }
            }
            let row = y - rows.begin;
            items.set_rgb(x, row, item.to_array());
            deltas.set_rgb(x, row, delta.to_array());
        }
    }
    [items, deltas]
}
