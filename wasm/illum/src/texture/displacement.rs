//! Displacement mapping, "the correct version of bump mapping": the surface is tessellated and
//! its points are moved along the normal, `P' = P + b(u, v)·n`, so the outline changes too — the
//! wrong silhouette of bump mapping disappears, at the price of triangles. How many triangles
//! is the knob of the experiment `displacement-tessellation`: the silhouette's error against the
//! exact displaced outline, and the time to tessellate and displace.

use super::work::Skips;
use crate::error::Error;
use crate::geometry::{uv_sphere, vertex_normals, Mesh, Surface};
use crate::measure::{Experiment, Metric, Values};
use glam::{DVec2, Vec2, Vec3};
use serde::Serialize;
use std::collections::HashMap;
use std::f64::consts::{PI, TAU};

/// The work of a displacement.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct DisplaceStats {
    pub vertices: u64,
    /// Distinct positions (vertices duplicated along seams and at poles share one).
    pub positions: u64,
    pub height_evaluations: u64,
    pub skipped: Skips,
}

/// Displaces every vertex of `mesh` along its normal by `height(uv)`: `P' = P + h·n`.
///
/// Vertices that share a position (the copies a UV sphere keeps along its seam and at its
/// poles, so each has one `(u, v)`) are moved once, by the height and the normal of the first
/// of them, so the displaced mesh stays watertight; the height is not evaluated for the others
/// (counted as skipped). The new normals are the averages of slide 24 over each shared
/// position's faces, so the seam does not show in shading. The result has no smooth
/// [`Surface`] (its exact normals are unknown): [`Surface::Polyhedron`].
///
/// Errors: a mesh whose normals or uvs do not match its positions, or whose triangles refer
/// to missing vertices; a non-finite height or normal at some vertex (naming it).
pub fn displace(
    mesh: &Mesh,
    height: impl Fn(Vec2) -> f32,
    stats: &mut DisplaceStats,
) -> Result<Mesh, Error> {
    let n = mesh.positions.len();
    if mesh.normals.len() != n || mesh.uvs.len() != n {
        return Err(Error::Invalid(format!(
            "mesh: {n} positions but {} normals and {} uvs",
            mesh.normals.len(),
            mesh.uvs.len()
        )));
    }
    if let Some(t) = mesh
        .triangles
        .iter()
        .find(|t| t.iter().any(|&i| i as usize >= n))
    {
        return Err(Error::Invalid(format!(
            "mesh: triangle {t:?} refers to a vertex beyond {n}"
        )));
    }
    let mut group_of = Vec::with_capacity(n);
    let mut moved: Vec<Vec3> = Vec::new();
    let mut index: HashMap<[u32; 3], u32> = HashMap::new();
    let mut shared = 0u64;
    for (k, (&p, &normal)) in mesh.positions.iter().zip(&mesh.normals).enumerate() {
        let key = p.to_array().map(f32::to_bits);
        if let Some(&g) = index.get(&key) {
            group_of.push(g);
            shared += 1;
            continue;
        }
        let h = height(mesh.uvs[k]);
        stats.height_evaluations += 1;
        if !h.is_finite() || !normal.is_finite() || !p.is_finite() {
            return Err(Error::param(
                format!("vertex[{k}]"),
                "has a non-finite position, normal or height",
            ));
        }
        let g = moved.len() as u32;
        index.insert(key, g);
        group_of.push(g);
        moved.push(p + h * normal.normalize_or_zero());
    }
    stats.vertices += n as u64;
    stats.positions += moved.len() as u64;
    stats.skipped.add(
        "evaluating the height at a vertex",
        "the vertex shares its position with an earlier one (a seam or pole copy)",
        shared,
    );
    // Normals per shared position, then handed to each copy.
    let grouped: Vec<[u32; 3]> = mesh
        .triangles
        .iter()
        .map(|t| t.map(|i| group_of[i as usize]))
        .collect();
    let group_normals = vertex_normals(&moved, &grouped);
    Ok(Mesh {
        positions: group_of.iter().map(|&g| moved[g as usize]).collect(),
        normals: group_of
            .iter()
            .map(|&g| group_normals[g as usize])
            .collect(),
        uvs: mesh.uvs.clone(),
        triangles: mesh.triangles.clone(),
        parts: mesh.parts.clone(),
        surface: Surface::Polyhedron,
    })
}

/// A flat `n × n`-quad grid over `[0, size]²` at z = 0 with `uv = (x, y)/size` and normal +z:
/// the patch the bump and displacement examples draw on. `n` in 1 ..= 1024, `size` positive.
pub fn grid(n: u32, size: f32) -> Result<Mesh, Error> {
    if n == 0 || n > crate::geometry::sphere::MAX_DIVISIONS {
        return Err(Error::param(
            "n",
            format!("must be an integer in [1, 1024], got {n}"),
        ));
    }
    if !(size > 0.0 && size.is_finite()) {
        return Err(Error::param(
            "size",
            format!("must be positive and finite, got {size}"),
        ));
    }
    let row = n + 1;
    let mut positions = Vec::with_capacity((row * row) as usize);
    let mut uvs = Vec::with_capacity(positions.capacity());
    for j in 0..row {
        for i in 0..row {
            let uv = Vec2::new(i as f32 / n as f32, j as f32 / n as f32);
            positions.push((uv * size).extend(0.0));
            uvs.push(uv);
        }
    }
    let mut triangles = Vec::with_capacity(2 * (n * n) as usize);
    for j in 0..n {
        for i in 0..n {
            let a = j * row + i;
            // Counter-clockwise seen from +z.
            triangles.push([a, a + 1, a + row + 1]);
            triangles.push([a, a + row + 1, a + row]);
        }
    }
    let mut m = Mesh::from_triangles(positions, triangles);
    m.uvs = uvs;
    Ok(m)
}

/// The outline of `mesh` seen along −z (orthographic): for `samples` directions
/// `φ_j = 2πj/samples` in the xy-plane, the largest distance from the z axis at which the
/// projected mesh still covers the ray at angle `φ_j` — the farthest crossing of that ray with
/// a projected triangle edge. Each edge is tested only against the rays within the angle it
/// subtends. A direction no edge crosses gets 0; triangles referring to missing vertices and
/// non-finite positions are skipped.
pub fn silhouette_radii(mesh: &Mesh, samples: usize) -> Vec<f64> {
    let mut radii = vec![0.0f64; samples];
    if samples == 0 {
        return radii;
    }
    let step = TAU / samples as f64;
    let project = |i: u32| {
        let p = mesh.positions[i as usize];
        DVec2::new(p.x as f64, p.y as f64)
    };
    let n = mesh.positions.len();
    for t in &mesh.triangles {
        if t.iter().any(|&i| i as usize >= n) {
            continue;
        }
        for k in 0..3 {
            let (a, b) = (project(t[k]), project(t[(k + 1) % 3]));
            if !(a.is_finite() && b.is_finite()) {
                continue;
            }
            let e = b - a;
            let cross = a.perp_dot(e);
            // An edge on a line through the axis subtends no angle (and reaches no farther
            // than its ends, which neighbouring edges cover).
            if cross.abs() <= 1e-12 * a.length() * e.length() {
                continue;
            }
            let (pa, pb) = (a.y.atan2(a.x), b.y.atan2(b.x));
            let mut span = pb - pa;
            if span > PI {
                span -= TAU;
            } else if span < -PI {
                span += TAU;
            }
            let (lo, hi) = if span >= 0.0 {
                (pa, pa + span)
            } else {
                (pa + span, pa)
            };
            let first = (lo / step).ceil() as i64;
            let last = (hi / step).floor() as i64;
            for j in first..=last {
                let phi = j as f64 * step;
                let d = DVec2::new(phi.cos(), phi.sin());
                // a + s e = r d: r = (a × e)/(d × e), s = (a × d)/(d × e).
                let de = d.perp_dot(e);
                if de == 0.0 {
                    continue;
                }
                let r = cross / de;
                let s = a.perp_dot(d) / de;
                if (-1e-12..=1.0 + 1e-12).contains(&s) && r > 0.0 {
                    let slot = &mut radii[j.rem_euclid(samples as i64) as usize];
                    *slot = slot.max(r);
                }
            }
        }
    }
    radii
}

/// The displacement of the experiment on the unit sphere: `b(u, v) = A·cos(2πk·u)·sin²(πv)`
/// (`φ = 2πu`, `θ = πv`), zero at the poles so it is continuous there.
pub const EXPERIMENT_AMPLITUDE: f64 = 0.15;
pub const EXPERIMENT_LOBES: f64 = 6.0;
/// Directions at which the outline is compared.
pub const OUTLINE_SAMPLES: usize = 720;
/// Sphere slices measured (stacks = slices / 2, so a ring lies on the equator).
pub const TESSELLATION_LADDER: [u32; 9] = [8, 12, 16, 24, 32, 48, 64, 96, 128];

/// The experiment's displacement `b(u, v)` (see [`EXPERIMENT_AMPLITUDE`]).
pub fn experiment_height(uv: Vec2) -> f32 {
    let (u, v) = (uv.x as f64, uv.y as f64);
    (EXPERIMENT_AMPLITUDE * (TAU * EXPERIMENT_LOBES * u).cos() * (PI * v).sin().powi(2)) as f32
}

/// The exact outline of the experiment's displaced sphere seen along −z:
/// `ρ(φ) = 1 + A cos(kφ)`. (The surface point at `(θ, φ)` projects to radius
/// `sin θ·(1 + A cos(kφ) sin²θ)` at angle φ, which grows with `sin θ` while `1 + 3A cos kφ > 0`,
/// so the equator carries the outline.) Bump mapping the same sphere leaves the unit circle,
/// off by `A cos(kφ)`: an RMSE of `A/√2`.
pub fn exact_outline(samples: usize) -> Vec<f64> {
    (0..samples)
        .map(|j| {
            1.0 + EXPERIMENT_AMPLITUDE * (EXPERIMENT_LOBES * TAU * j as f64 / samples as f64).cos()
        })
        .collect()
}

/// The displaced unit sphere of the experiment at `slices` (stacks = slices/2, rounded up to
/// an even number ≥ 2).
pub fn experiment_mesh(slices: u32, stats: &mut DisplaceStats) -> Result<Mesh, Error> {
    let stacks = (slices / 2).max(2).next_multiple_of(2);
    let sphere = uv_sphere(Vec3::ZERO, 1.0, slices, stacks)?;
    displace(&sphere, experiment_height, stats)
}

/// `displacement-tessellation`: the outline error (RMSE over 720 directions) of the displaced
/// sphere against [`exact_outline`], by sphere slices; the time is tessellation, displacement
/// and the outline measurement.
pub fn experiment() -> Experiment {
    Experiment {
        name: "displacement-tessellation".into(),
        knob: "tessellation (sphere slices; stacks = slices/2)".into(),
        reference: format!(
            "the exact outline 1 + A·cos(kφ) of the unit sphere displaced by \
             A·cos(kφ)·sin²θ (A = {EXPERIMENT_AMPLITUDE}, k = {EXPERIMENT_LOBES}) seen along −z, \
             at {OUTLINE_SAMPLES} directions; bump mapping leaves an RMSE of A/√2 = {:.4}",
            EXPERIMENT_AMPLITUDE / 2f64.sqrt()
        ),
        metric: Metric::Rmse,
        settings: TESSELLATION_LADDER.iter().map(|&n| n as f64).collect(),
        compute_reference: Box::new(|| exact_outline(OUTLINE_SAMPLES)),
        approximate: Box::new(|slices| -> Values {
            let slices = slices.round().clamp(3.0, 1024.0) as u32;
            match experiment_mesh(slices, &mut DisplaceStats::default()) {
                Ok(mesh) => silhouette_radii(&mesh, OUTLINE_SAMPLES),
                Err(_) => Vec::new(),
            }
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_by_hand() {
        let g = grid(2, 4.0).unwrap();
        assert_eq!(g.positions.len(), 9);
        assert_eq!(g.triangles.len(), 8);
        assert_eq!(g.positions[4], Vec3::new(2.0, 2.0, 0.0));
        assert_eq!(g.uvs[4], Vec2::splat(0.5));
        assert!(g.normals.iter().all(|n| *n == Vec3::Z));
        assert!(grid(0, 1.0).is_err() && grid(2, 0.0).is_err());
    }

    #[test]
    fn outline_of_a_square() {
        // The square [−1, 1]² as two triangles: the outline is 1/max(|cos φ|, |sin φ|).
        let m = Mesh::from_triangles(
            vec![
                Vec3::new(-1.0, -1.0, 0.0),
                Vec3::new(1.0, -1.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(-1.0, 1.0, 0.0),
            ],
            vec![[0, 1, 2], [0, 2, 3]],
        );
        let r = silhouette_radii(&m, 16);
        for (j, r) in r.iter().enumerate() {
            let phi = TAU * j as f64 / 16.0;
            let want = 1.0 / phi.cos().abs().max(phi.sin().abs());
            assert!((r - want).abs() < 1e-12, "{j}: {r} vs {want}");
        }
    }
}
