//! Objects cut open ("Solid Texturing": a texture defined in 3D shows inside an object as well
//! as on it, coherent across corners): a cube and a sphere with the octant `x, y, z > 0`
//! removed, so three cut faces look into the solid.

use super::mesh::Mesh;
use super::sphere::check_divisions;
use super::surface::{sphere_normal_at, Surface};
use crate::error::Error;
use glam::{Vec2, Vec3};

fn empty() -> Mesh {
    Mesh {
        positions: Vec::new(),
        normals: Vec::new(),
        uvs: Vec::new(),
        triangles: Vec::new(),
        parts: Vec::new(),
        surface: Surface::Polyhedron,
    }
}

/// Appends the quad `a, b, c, d` (counter-clockwise seen from the side `normal` points to) with
/// surface parameters over `[0, 1]²`.
fn quad(m: &mut Mesh, corners: [Vec3; 4], normal: Vec3, part: u32) {
    let base = m.positions.len() as u32;
    for (k, p) in corners.iter().enumerate() {
        m.positions.push(*p);
        m.normals.push(normal);
        m.uvs.push(Vec2::new(
            (k == 1 || k == 2) as u32 as f32,
            (k >= 2) as u32 as f32,
        ));
    }
    m.triangles
        .extend([[base, base + 1, base + 2], [base, base + 2, base + 3]]);
    m.parts.extend([part, part]);
}

/// The cube `[−h, h]³` without its octant `x, y, z > 0`, as the seven remaining cubes of side
/// `h`, each face that is not shared by two of them drawn: the outer faces (three of them
/// L-shaped) and the three faces of the notch. Each face of side `h` has its own surface
/// parameters over `[0, 1]²` (a 2D texture restarts on every face: its seams are the point of
/// the comparison). `h` must be positive.
pub fn cut_cube(h: f32) -> Result<Mesh, Error> {
    if !(h > 0.0 && h.is_finite()) {
        return Err(Error::param("size", format!("must be positive, got {h}")));
    }
    let present = |o: [i32; 3]| o.iter().all(|&c| c == 0 || c == 1) && o != [1, 1, 1];
    let mut m = empty();
    for ox in 0..2 {
        for oy in 0..2 {
            for oz in 0..2 {
                let o = [ox, oy, oz];
                if !present(o) {
                    continue;
                }
                let lo = Vec3::new(ox as f32 - 1.0, oy as f32 - 1.0, oz as f32 - 1.0) * h;
                for axis in 0..3 {
                    for side in [0, 1] {
                        let mut nb = o;
                        nb[axis] += if side == 1 { 1 } else { -1 };
                        if present(nb) {
                            continue; // shared with a neighbouring cube: inside the solid
                        }
                        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
                        let mut n = Vec3::ZERO;
                        n[axis] = if side == 1 { 1.0 } else { -1.0 };
                        let mut c = lo;
                        c[axis] += side as f32 * h;
                        let (mut du, mut dv) = (Vec3::ZERO, Vec3::ZERO);
                        du[u] = h;
                        dv[v] = h;
                        // (du × dv) points along +axis: reverse for the negative side.
                        let corners = if side == 1 {
                            [c, c + du, c + du + dv, c + dv]
                        } else {
                            [c, c + dv, c + du + dv, c + du]
                        };
                        quad(&mut m, corners, n, (2 * axis + side) as u32);
                    }
                }
            }
        }
    }
    Ok(m)
}

/// The UV sphere of radius `r` (as [`super::uv_sphere`], `slices` a multiple of 4 and `stacks`
/// even, so the octant's borders are grid lines) without the octant `x, y, z > 0`, closed by
/// three quarter discs in the planes `z = 0`, `y = 0`, `x = 0` whose rims are the sphere's own
/// boundary vertices (bit for bit, so no crack opens along them). The sphere keeps its exact
/// vertex normals, the discs their plane's; the discs' surface parameters are their in-plane
/// coordinates over `r`.
pub fn cut_sphere(r: f32, slices: u32, stacks: u32) -> Result<Mesh, Error> {
    if !(r > 0.0 && r.is_finite()) {
        return Err(Error::param("radius", format!("must be positive, got {r}")));
    }
    check_divisions("slices", slices, 4)?;
    check_divisions("stacks", stacks, 2)?;
    if !slices.is_multiple_of(4) || !stacks.is_multiple_of(2) {
        return Err(Error::param(
            "slices",
            format!("must be a multiple of 4 with stacks even, got {slices} and {stacks}"),
        ));
    }
    let sphere = super::uv_sphere(Vec3::ZERO, r, slices, stacks)?;
    let mut m = empty();
    m.positions = sphere.positions.clone();
    m.normals = sphere.normals.clone();
    m.uvs = sphere.uvs.clone();
    for (t, part) in sphere.triangles.iter().zip(&sphere.parts) {
        let c = t.iter().map(|&i| sphere.uvs[i as usize]).sum::<Vec2>() / 3.0;
        if c.x < 0.25 && c.y < 0.5 {
            continue; // the removed octant: φ < π/2, θ < π/2
        }
        m.triangles.push(*t);
        m.parts.push(*part);
    }
    // The sphere point at (u, v), computed as uv_sphere computes its vertices.
    let on_sphere = |u: f32, v: f32| {
        if v == 0.0 {
            r * Vec3::Z
        } else {
            r * sphere_normal_at(Vec2::new(u, v))
        }
    };
    let (q, h) = (slices / 4, stacks / 2);
    // Each disc: its normal, its rim from one axis to the other (counter-clockwise seen from
    // the normal), and the in-plane axes of its surface parameters.
    let discs: [(Vec3, Vec<Vec3>, Vec3, Vec3); 3] = [
        (
            Vec3::Z,
            (0..=q)
                .map(|j| on_sphere(j as f32 / slices as f32, 0.5))
                .collect(),
            Vec3::X,
            Vec3::Y,
        ),
        (
            Vec3::Y,
            (0..=h)
                .map(|k| on_sphere(0.0, k as f32 / stacks as f32))
                .collect(),
            Vec3::X,
            Vec3::Z,
        ),
        (
            Vec3::X,
            (0..=h)
                .rev()
                .map(|k| on_sphere(0.25, k as f32 / stacks as f32))
                .collect(),
            Vec3::Y,
            Vec3::Z,
        ),
    ];
    for (part, (n, rim, a, b)) in discs.into_iter().enumerate() {
        let centre = m.positions.len() as u32;
        m.positions.push(Vec3::ZERO);
        m.normals.push(n);
        m.uvs.push(Vec2::ZERO);
        for p in &rim {
            m.positions.push(*p);
            m.normals.push(n);
            m.uvs.push(Vec2::new(p.dot(a), p.dot(b)) / r);
        }
        for k in 0..rim.len() as u32 - 1 {
            let (i, j) = (centre + 1 + k, centre + 2 + k);
            // Orient each fan triangle so that it faces along n.
            let (pi, pj) = (m.positions[i as usize], m.positions[j as usize]);
            if pi.cross(pj).dot(n) >= 0.0 {
                m.triangles.push([centre, i, j]);
            } else {
                m.triangles.push([centre, j, i]);
            }
            m.parts.push(1 + part as u32);
        }
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The signed volume `Σ (a · (b × c))/6` of a closed, outward-oriented mesh.
    fn volume(m: &Mesh) -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize].as_dvec3());
                a.dot(b.cross(c)) / 6.0
            })
            .sum()
    }

    #[test]
    fn cut_cube_has_seven_eighths_of_the_volume() {
        let m = cut_cube(1.0).unwrap();
        // 7 cubes × 6 faces − 2 × 9 shared faces = 24 quads.
        assert_eq!(m.triangles.len(), 48);
        assert!((volume(&m) - 7.0).abs() < 1e-9, "{}", volume(&m));
        assert!(cut_cube(0.0).is_err());
    }

    #[test]
    fn cut_sphere_is_closed_and_outward() {
        let m = cut_sphere(1.0, 64, 32).unwrap();
        let v = volume(&m);
        let want = 7.0 / 8.0 * 4.0 / 3.0 * std::f64::consts::PI;
        assert!((v - want).abs() < 0.02 * want, "{v} vs {want}");
        assert!(cut_sphere(1.0, 30, 16).is_err());
    }
}
