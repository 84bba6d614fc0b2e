//! Integration tests of the geometry module: the teapot's patch evaluation against its control
//! points and independent Bézier sums, normals against finite differences, the averaged vertex
//! normals of slide 24 by hand, and the tessellated primitives.

use glam::{DVec3, Vec2, Vec3};
use illum::geometry::teapot::teapot_patch_groups;
use illum::geometry::{
    cylinder, face_normal, teapot, teapot_patches, uv_sphere, vertex_normals, BicubicPatch, Mesh,
    Surface,
};

/// The teapot data, read here independently of the core's loader.
fn data() -> (Vec<[usize; 16]>, Vec<DVec3>) {
    let v: serde_json::Value =
        serde_json::from_str(include_str!("../../data/utah-teapot.json")).unwrap();
    let patches = v["patches"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let ids: Vec<usize> = p
                .as_array()
                .unwrap()
                .iter()
                .map(|i| i.as_u64().unwrap() as usize)
                .collect();
            ids.try_into().unwrap()
        })
        .collect();
    let vertices = v["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let c: Vec<f64> = p
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            DVec3::new(c[0], c[1], c[2])
        })
        .collect();
    (patches, vertices)
}

/// Data point (row r, column c) of patch k, as the file lists it.
fn cp(ids: &[usize; 16], verts: &[DVec3], r: usize, c: usize) -> DVec3 {
    verts[ids[4 * r + c]]
}

#[test]
fn patch_corners_are_the_corner_control_points() {
    let (patches, verts) = data();
    let core = teapot_patches();
    assert_eq!(core.len(), 32);
    for (k, ids) in patches.iter().enumerate() {
        let p = &core[k];
        // The core transposes the data grid (u runs along the data's columns), so the corner at
        // (u, v) = (1, 0) is the data's row 0, column 3.
        assert_eq!(p.point(0.0, 0.0), cp(ids, &verts, 0, 0), "patch {k}");
        assert_eq!(p.point(1.0, 0.0), cp(ids, &verts, 0, 3), "patch {k}");
        assert_eq!(p.point(0.0, 1.0), cp(ids, &verts, 3, 0), "patch {k}");
        assert_eq!(p.point(1.0, 1.0), cp(ids, &verts, 3, 3), "patch {k}");
    }
}

#[test]
fn patch_points_match_the_bernstein_sums_computed_by_hand() {
    // At t = ½ the cubic Bernstein weights are (1, 3, 3, 1)/8, so the patch centre is
    // Σ_rc w_r w_c P_rc / 64 and an edge midpoint is (P0 + 3P1 + 3P2 + P3)/8 of its boundary row.
    let (patches, verts) = data();
    let core = teapot_patches();
    let w = [1.0, 3.0, 3.0, 1.0];
    for (k, ids) in patches.iter().enumerate() {
        let mut centre = DVec3::ZERO;
        for r in 0..4 {
            for c in 0..4 {
                centre += w[r] * w[c] * cp(ids, &verts, r, c);
            }
        }
        centre /= 64.0;
        assert!(
            (core[k].point(0.5, 0.5) - centre).length() < 1e-12,
            "patch {k}"
        );
        // The data's row 0 is the core's v = 0 edge, run along u.
        let edge: DVec3 = (0..4).map(|c| w[c] * cp(ids, &verts, 0, c)).sum::<DVec3>() / 8.0;
        assert!(
            (core[k].point(0.5, 0.0) - edge).length() < 1e-12,
            "patch {k}"
        );
        // A general point, by the Bernstein polynomials written out.
        let (u, v) = (0.3, 0.8);
        let b = |t: f64| {
            [
                (1.0 - t).powi(3),
                3.0 * t * (1.0 - t).powi(2),
                3.0 * t * t * (1.0 - t),
                t.powi(3),
            ]
        };
        let (bu, bv) = (b(u), b(v));
        let mut want = DVec3::ZERO;
        for (r, wv) in bv.iter().enumerate() {
            for (c, wu) in bu.iter().enumerate() {
                // Core control[i][j] = data (row j, column i): weight B_i(u) B_j(v).
                want += wu * wv * cp(ids, &verts, r, c);
            }
        }
        assert!((core[k].point(u, v) - want).length() < 1e-12, "patch {k}");
    }
}

#[test]
fn the_famous_points_of_the_teapot() {
    // The rim's outer lip starts at (1.5, 0, 2.4), the body's widest ring has radius 2 at
    // z = 0.9, the lid's knob tops out at (0, 0, 3.15) and the bottom centre is the origin.
    let core = teapot_patches();
    let groups = teapot_patch_groups();
    assert_eq!(groups[0], "rim");
    assert_eq!(core[4].point(0.0, 0.0), DVec3::new(1.5, 0.0, 2.4));
    assert_eq!(core[8].point(0.0, 0.0), DVec3::new(2.0, 0.0, 0.9));
    assert_eq!(core[20].point(0.0, 0.0), DVec3::new(0.0, 0.0, 3.15));
    // Along a collapsed edge every point is the same point (up to the weights' rounding).
    assert!((core[20].point(0.5, 0.0) - DVec3::new(0.0, 0.0, 3.15)).length() < 1e-14);
    assert_eq!(core[28].point(0.7, 0.0), DVec3::ZERO);
}

#[test]
fn patch_normals_match_finite_differences_and_face_outwards() {
    let core = teapot_patches();
    let groups = teapot_patch_groups();
    let h = 1e-6;
    for (k, p) in core.iter().enumerate() {
        for &(u, v) in &[(0.3, 0.4), (0.5, 0.5), (0.8, 0.2), (0.1, 0.9)] {
            // Central differences: an independent derivative.
            let du = (p.point(u + h, v) - p.point(u - h, v)) / (2.0 * h);
            let dv = (p.point(u, v + h) - p.point(u, v - h)) / (2.0 * h);
            let want = du.cross(dv).normalize();
            let n = p.normal(u, v);
            assert!((n.length() - 1.0).abs() < 1e-12);
            assert!(
                n.dot(want) > 1.0 - 1e-6,
                "patch {k} at ({u}, {v}): {n} vs {want}"
            );
            // Outwards: away from the body's axis on the body, rim and lower lid, down on the
            // bottom.
            let q = p.point(u, v);
            let radial = DVec3::new(q.x, q.y, 0.0);
            match groups[k] {
                "body" => assert!(n.dot(radial) > 0.0, "patch {k}"),
                "bottom" => assert!(n.z < 0.0, "patch {k}"),
                // The rim is a lip curled over from radius 1.4 to 1.5 at z ≈ 2.4: its normal
                // points away from the lip's own centre line.
                "rim" => {
                    let lip = radial.normalize() * 1.45 + DVec3::new(0.0, 0.0, 2.4);
                    assert!(n.dot(q - lip) > 0.0, "patch {k}");
                }
                _ => {}
            }
        }
    }
}

#[test]
fn collapsed_edges_get_the_limit_normal() {
    // Lid patches 20–23 collapse their v = 0 edge to the knob's top, bottom patches 28–31 to the
    // bottom centre; there ∂P/∂u = 0 and the cross product vanishes. The defined normal is the
    // limit from inside the patch: straight up on the knob, straight down at the bottom.
    let core = teapot_patches();
    for (k, patch) in core.iter().enumerate().take(24).skip(20) {
        for u in [0.0, 0.25, 0.5, 1.0] {
            let n = patch.normal(u, 0.0);
            assert!((n - DVec3::Z).length() < 1e-9, "patch {k} u {u}: {n}");
            // And it is the limit: a tiny step inside gives nearly the same normal.
            assert!(n.dot(patch.normal(u, 1e-5)) > 0.999);
        }
    }
    for (k, patch) in core.iter().enumerate().skip(28) {
        for u in [0.0, 0.5, 1.0] {
            let n = patch.normal(u, 0.0);
            assert!((n + DVec3::Z).length() < 1e-9, "patch {k} u {u}: {n}");
        }
    }
}

#[test]
fn the_tessellated_teapot() {
    let m = teapot(10).unwrap();
    assert!(m.triangles.len() >= 6000);
    // 32 · 2 · 10² triangles less one per collapsed quad (10 per lid-top and bottom patch).
    assert_eq!(m.triangles.len(), 32 * 200 - 8 * 10);
    assert_eq!(m.parts.len(), m.triangles.len());
    assert_eq!(m.uvs.len(), m.positions.len());
    for n in &m.normals {
        assert!((n.length() - 1.0).abs() < 1e-5);
    }
    // Winding and vertex normals agree: the face normal points along the vertex normals. A few
    // triangles at the spout's and handle's strongly bent ends may disagree slightly at one
    // vertex, so compare with the sum.
    let mut agree = 0;
    for t in &m.triangles {
        let [a, b, c] = t.map(|i| m.positions[i as usize]);
        let f = face_normal(a, b, c);
        assert_ne!(f, Vec3::ZERO);
        let s: Vec3 = t.iter().map(|&i| m.normals[i as usize]).sum();
        if f.dot(s) > 0.0 {
            agree += 1;
        }
    }
    assert_eq!(agree, m.triangles.len());
    // The surface gives the exact normal at each vertex's parameter, equal to its normal.
    for (k, t) in m.triangles.iter().enumerate().step_by(37) {
        for &i in t {
            let n = m.surface.normal(m.parts[k], m.uvs[i as usize]).unwrap();
            assert!((n - m.normals[i as usize]).length() < 1e-5);
        }
    }
    assert!(teapot(0).is_err());
    assert!(teapot(65).is_err());
    // At n = 1 a few more quads are flat triangles through collinear corners, and go too.
    let coarse = teapot(1).unwrap();
    assert!(coarse.triangles.len() <= 32 * 2 - 8 && coarse.triangles.len() >= 48);
    for t in &coarse.triangles {
        let [a, b, c] = t.map(|i| coarse.positions[i as usize]);
        assert_ne!(face_normal(a, b, c), Vec3::ZERO);
    }
}

#[test]
fn teapot_seams_are_bit_identical() {
    // Where two patches meet, their boundary vertices coincide exactly (so the fill rule sees a
    // shared edge). Count positions that are close but not identical: there must be none.
    let m = teapot(7).unwrap();
    let mut sorted: Vec<Vec3> = m.positions.clone();
    sorted.sort_by(|a, b| a.x.total_cmp(&b.x));
    for (i, a) in sorted.iter().enumerate() {
        for b in sorted[i + 1..].iter().take_while(|b| b.x - a.x < 1e-4) {
            let d = a.distance(*b);
            assert!(d == 0.0 || d > 1e-4, "{a} vs {b}");
        }
    }
}

#[test]
fn averaged_vertex_normals_by_hand() {
    // Vertex 0 is shared by a face with normal +z and a face with normal +x (slide 24's N_v for
    // n = 2): N_v = (z + x)/|z + x| = (1, 0, 1)/√2 — regardless of the faces' areas.
    let pos = vec![
        Vec3::ZERO,
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(0.0, 0.0, -100.0), // a much larger face
        Vec3::new(0.0, 100.0, 0.0),
    ];
    // Face 0 (0, 1, 2): normal x̂ × ŷ = +z. Face 1 (0, 4, 3): (0,100,0) × (0,0,−100) = −10⁴ x̂…
    // wound the other way, (0, 3, 4): (0,0,−100) × (0,100,0) = +10⁴ x̂.
    let n = vertex_normals(&pos, &[[0, 1, 2], [0, 3, 4]]);
    let want = Vec3::new(1.0, 0.0, 1.0) / 2f32.sqrt();
    assert!((n[0] - want).length() < 1e-6, "{}", n[0]);
    assert!((n[1] - Vec3::Z).length() < 1e-6);
    assert!((n[3] - Vec3::X).length() < 1e-6);

    // Three faces around a vertex of a cube corner: N_v = (1, 1, 1)/√3.
    let pos = vec![
        Vec3::ONE,
        Vec3::new(0.0, 1.0, 1.0),
        Vec3::new(1.0, 0.0, 1.0),
        Vec3::new(1.0, 1.0, 0.0),
    ];
    let n = vertex_normals(&pos, &[[0, 1, 2], [0, 2, 3], [0, 3, 1]]);
    assert!((n[0] - Vec3::ONE / 3f32.sqrt()).length() < 1e-6, "{}", n[0]);
}

#[test]
fn vertex_normals_of_degenerate_input_are_defined() {
    let pos = vec![
        Vec3::ZERO,
        Vec3::X,
        Vec3::Y,
        Vec3::new(2.0, 0.0, 0.0), // collinear with 0 and 1
        Vec3::new(5.0, 5.0, 5.0), // used by no triangle
    ];
    // The same triangle twice with opposite windings: the normals cancel (zero sum), so each
    // vertex takes the first face's normal, +z. The zero-area triangle (0, 1, 3) adds nothing.
    let n = vertex_normals(&pos, &[[0, 1, 2], [0, 2, 1], [0, 1, 3], [0, 1, 9]]);
    assert_eq!(n[0], Vec3::Z);
    assert_eq!(n[2], Vec3::Z);
    // Vertex 3 has only a zero-area face, vertex 4 none: zero, as documented.
    assert_eq!(n[3], Vec3::ZERO);
    assert_eq!(n[4], Vec3::ZERO);
    assert!(n.iter().all(|v| v.is_finite()));
    // A mesh built from such triangles keeps only the valid ones.
    let m = Mesh::from_triangles(pos, vec![[0, 1, 2], [7, 8, 9]]);
    assert_eq!(m.triangles.len(), 1);
    assert_eq!(face_normal(Vec3::ZERO, Vec3::X, Vec3::X * 2.0), Vec3::ZERO);
}

#[test]
fn the_uv_sphere() {
    let c = Vec3::new(1.0, -2.0, 0.5);
    let (s, t) = (24, 12);
    let m = uv_sphere(c, 2.0, s, t).unwrap();
    assert_eq!(m.triangles.len(), (2 * s * (t - 1)) as usize);
    for (p, n) in m.positions.iter().zip(&m.normals) {
        assert!(((*p - c).length() - 2.0).abs() < 1e-5);
        assert!((*n - (*p - c) / 2.0).length() < 1e-5);
    }
    for (k, tri) in m.triangles.iter().enumerate() {
        let [a, b, cc] = tri.map(|i| m.positions[i as usize]);
        let f = face_normal(a, b, cc);
        assert!(
            f.dot((a + b + cc) / 3.0 - c) > 0.0,
            "triangle {k} faces inwards"
        );
        for &i in tri {
            let n = m.surface.normal(0, m.uvs[i as usize]).unwrap();
            assert!((n - m.normals[i as usize]).length() < 1e-5);
        }
    }
    // Slide 24's averages approach the exact normals as the sphere gets finer: compare them on
    // a sphere with shared vertices (the pole and seam copies average over fewer faces).
    let mut avg = uv_sphere(c, 2.0, 64, 32).unwrap();
    let exact = avg.normals.clone();
    avg.average_normals();
    let mut inner = 0;
    for (k, (a, e)) in avg.normals.iter().zip(&exact).enumerate() {
        let uv = avg.uvs[k];
        if uv.x > 0.0 && uv.x < 1.0 && uv.y > 0.0 && uv.y < 1.0 {
            inner += 1;
            assert!(a.dot(*e) > 0.999, "{a} vs {e}");
        }
    }
    assert!(inner > 1000);
    assert!(uv_sphere(c, 0.0, 8, 4).is_err());
    assert!(uv_sphere(c, f32::NAN, 8, 4).is_err());
    assert!(uv_sphere(c, 1.0, 2, 4).is_err());
    assert!(uv_sphere(c, 1.0, 8, 1).is_err());
    assert!(uv_sphere(c, 1.0, 2000, 4).is_err());
    assert_eq!(uv_sphere(c, 1.0, 3, 2).unwrap().triangles.len(), 6);
}

#[test]
fn the_cylinder() {
    let m = cylinder(1.5, 3.0, 16, 3, true).unwrap();
    assert_eq!(m.triangles.len(), 2 * 16 * 3 + 2 * 16);
    for (k, tri) in m.triangles.iter().enumerate() {
        let [a, b, c] = tri.map(|i| m.positions[i as usize]);
        let f = face_normal(a, b, c);
        let centroid = (a + b + c) / 3.0;
        let outward = match m.parts[k] {
            0 => Vec3::new(centroid.x, centroid.y, 0.0),
            1 => Vec3::Z,
            _ => -Vec3::Z,
        };
        assert!(f.dot(outward) > 0.0, "triangle {k}");
        for &i in tri {
            let n = m.surface.normal(m.parts[k], m.uvs[i as usize]).unwrap();
            assert!((n - m.normals[i as usize]).length() < 1e-5);
        }
    }
    assert_eq!(m.surface.normal(7, Vec2::ZERO), None);
    assert!(cylinder(1.0, 0.0, 8, 1, true).is_err());
    assert!(cylinder(1.0, 1.0, 2, 1, true).is_err());
    assert!(cylinder(1.0, 1.0, 8, 0, true).is_err());
    assert_eq!(cylinder(1.0, 1.0, 8, 1, false).unwrap().triangles.len(), 16);
}

#[test]
fn surfaces_answer_degenerate_parameters() {
    assert_eq!(Surface::Polyhedron.normal(0, Vec2::ZERO), None);
    let s = Surface::Sphere {
        center: Vec3::ZERO,
        radius: 1.0,
    };
    assert_eq!(s.normal(0, Vec2::new(f32::NAN, 0.0)), None);
    let flat = BicubicPatch {
        control: [[DVec3::ONE; 4]; 4],
    };
    let p = Surface::Patches(vec![flat]);
    assert_eq!(p.normal(0, Vec2::splat(0.5)), None); // degenerate everywhere
    assert_eq!(p.normal(5, Vec2::splat(0.5)), None); // no such patch
}
