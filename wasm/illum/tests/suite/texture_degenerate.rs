//! Degenerate inputs across the texture module: NaN and infinite coordinates, zero vectors,
//! out-of-range indices, broken meshes, unvalidated views — each has a defined, finite answer
//! or an error, never a NaN or a panic.

use glam::{DVec2, DVec3, Vec2, Vec3};
use illum::geometry::Mesh;
use illum::texture::bump::{back_side_factor, face_viewer, parallax_uv, BumpMap};
use illum::texture::displacement::{displace, silhouette_radii, DisplaceStats};
use illum::texture::filter::FilterStats;
use illum::texture::scanning::View;
use illum::texture::{
    Footprint, Method, MipMap, PerspectiveSpan, Prepared, QuarterCylinder, SpanEnd,
    SummedAreaTable, Texture, Wrap,
};

const BAD: [f64; 4] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300];

fn ramp() -> Texture<f32> {
    Texture::from_fn(5, 3, |i, j| (i + 5 * j) as f32 / 15.0).unwrap()
}

#[test]
fn texel_indices_beyond_the_texture_are_clamped() {
    let t = ramp();
    assert_eq!(t.get(99, 0), t.get(4, 0));
    assert_eq!(t.get(0, 99), t.get(0, 2));
    let s = SummedAreaTable::build(&t);
    assert_eq!(s.entry(99, 99), s.entry(5, 3));
}

#[test]
fn every_filter_is_finite_on_broken_footprints() {
    for wrap in [Wrap::Repeat, Wrap::Clamp] {
        for method in Method::ALL {
            let p = Prepared::new(ramp(), wrap, method);
            let mut stats = FilterStats::default();
            for &bad in &BAD {
                // A struct literal bypasses Footprint::new's cleaning on purpose.
                for fp in [
                    Footprint {
                        center: DVec2::new(bad, 1.0),
                        dx: DVec2::X,
                        dy: DVec2::Y,
                    },
                    Footprint {
                        center: DVec2::ONE,
                        dx: DVec2::new(bad, 0.0),
                        dy: DVec2::Y,
                    },
                    Footprint {
                        center: DVec2::ONE,
                        dx: DVec2::ZERO,
                        dy: DVec2::ZERO,
                    },
                ] {
                    let v = p.sample_wide(&fp, &mut stats);
                    assert!(v.is_finite(), "{method:?} {wrap:?} {fp:?}: {v}");
                }
            }
        }
        let m = MipMap::build(&ramp());
        let fp = Footprint {
            center: DVec2::splat(f64::NAN),
            dx: DVec2::splat(f64::NAN),
            dy: DVec2::new(3.0, 0.5),
        };
        assert!(m
            .sample_anisotropic(wrap, &fp, 8, &mut FilterStats::default())
            .is_finite());
        let s = SummedAreaTable::build(&ramp());
        for &bad in &BAD {
            let v = s.box_average(wrap, DVec2::new(bad, 0.0), DVec2::new(2.0, bad));
            assert!(v.is_finite(), "{v}");
        }
    }
}

#[test]
fn mappings_are_finite_on_non_finite_parameters() {
    let c = QuarterCylinder::new(1.0, 2.0).unwrap();
    for &bad in &BAD {
        assert!(c.point(bad, bad).is_finite());
        assert!(c.to_texture([bad, 0.0, 0.0]).is_err());
        assert!(c.from_texture(bad, 0.5).is_err());
    }
    let span = PerspectiveSpan::new(
        &SpanEnd {
            x: 0.0,
            st: DVec2::ZERO,
            w: 1.0,
        },
        &SpanEnd {
            x: 4.0,
            st: DVec2::ONE,
            w: 3.0,
        },
    )
    .unwrap();
    assert_eq!(span.at(f64::NAN), DVec2::ZERO);
    assert_eq!(span.at_with_derivative(f64::INFINITY).0, DVec2::ZERO);
    // An unvalidated view with a zero field of view and a zero-length view direction.
    let v = View {
        fov_deg: 0.0,
        look_at: [0.0; 3],
        eye: [0.0; 3],
        ..View::default()
    };
    assert!(v.validate().is_err());
    let (o, d) = v.ray(DVec2::splat(3.0));
    assert!(o.is_finite() && d.is_finite());
    assert!(v.project(DVec3::ONE).is_none());
}

#[test]
fn bump_repairs_are_finite_on_zero_and_nan_vectors() {
    assert_eq!(back_side_factor(Vec3::splat(f32::NAN), Vec3::Z, 0.1), 0.0);
    assert_eq!(back_side_factor(Vec3::ZERO, Vec3::Z, 0.1), 0.0);
    assert_eq!(back_side_factor(Vec3::Z, Vec3::Z, f32::NAN), 1.0);
    assert_eq!(face_viewer(Vec3::ZERO, Vec3::X, 0.1), Vec3::ZERO);
    assert_eq!(face_viewer(Vec3::Z, Vec3::ZERO, 0.1), Vec3::Z);
    let b = BumpMap::new(ramp(), 1.0, Wrap::Repeat).unwrap();
    assert_eq!(
        parallax_uv(&b, Vec2::splat(0.5), Vec3::splat(f32::NAN)),
        Vec2::splat(0.5)
    );
    assert!(b.height(Vec2::splat(f32::NAN)).is_finite());
    assert!(b.gradient(Vec2::new(f32::INFINITY, 0.0)).0.is_finite());
    assert!(BumpMap::new(ramp(), f32::NAN, Wrap::Repeat).is_err());
}

#[test]
fn broken_meshes_are_refused_or_skipped() {
    let mut m = Mesh::from_triangles(vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![[0, 1, 2]]);
    m.triangles.push([0, 1, 7]);
    m.parts.push(0);
    let e = displace(&m, |_| 0.1, &mut DisplaceStats::default()).unwrap_err();
    assert!(e.to_string().contains("beyond"), "{e}");
    let r = silhouette_radii(&m, 8);
    assert!(r.iter().all(|v| v.is_finite()));
    assert!(silhouette_radii(&m, 0).is_empty());
    let mut short = m.clone();
    short.normals.pop();
    assert!(displace(&short, |_| 0.0, &mut DisplaceStats::default()).is_err());
}
