//! The vectors of the specular terms at one surface point, drawn in a small oblique view of the
//! point's tangent plane: the normal N, the direction L towards the light, its mirror direction
//! R = (2N·L)N − L, the direction V towards the viewer and the halfway vector H = (L + V)/|L + V|
//! (slides "Simple Specular Reflection" and "Simplified Specular Reflection").
//!
//! The drawing frame has N up and the tangent part of L to the right, so that L, N and R lie in
//! the plane of the page; V and H leave it wherever the viewer is off that plane, which the
//! oblique view shows as depth.

use super::{Figure, Ink, Label};
use crate::error::Error;
use crate::image::RgbaImage;
use glam::{DVec2, DVec3};

/// The vectors to draw (any lengths; each is drawn at unit length). `h` is `None` where the
/// halfway vector does not exist (`L = −V`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vectors {
    pub n: DVec3,
    pub l: DVec3,
    pub r: DVec3,
    pub v: DVec3,
    pub h: Option<DVec3>,
}

/// The drawing frame at the point: tangent `t` (along L's tangent part), bitangent `b`, normal
/// `n`. A light along N (no tangent part) takes V's tangent part, then any perpendicular.
fn frame(n: DVec3, l: DVec3, v: DVec3) -> (DVec3, DVec3, DVec3) {
    let n = n.try_normalize().unwrap_or(DVec3::Z);
    let tangent = |a: DVec3| (a - n * n.dot(a)).try_normalize();
    let t = tangent(l)
        .or_else(|| tangent(v))
        .unwrap_or_else(|| n.any_orthonormal_vector());
    (t, n.cross(t), n)
}

/// The oblique projection of frame coordinates `(t, b, n)` onto the figure (y down): a view
/// from slightly in front of the page and above the tangent plane.
fn project(c: DVec3, origin: DVec2, scale: f64) -> DVec2 {
    let (yaw, pitch) = (0.42f64, 0.32f64);
    let x = c.x * yaw.cos() + c.y * yaw.sin();
    let depth = -c.x * yaw.sin() + c.y * yaw.cos();
    let up = c.z * pitch.cos() + depth * pitch.sin();
    origin + DVec2::new(x, -up) * scale
}

/// Draws the vectors on a `width × height` figure.
pub fn draw(width: u32, height: u32, vs: &Vectors) -> Result<(RgbaImage, Vec<Label>), Error> {
    let mut f = Figure::new(width, height)?;
    let (w, h) = (f.width(), f.height());
    let origin = DVec2::new(0.5 * w, 0.66 * h);
    let scale = 0.52 * (0.5 * w).min(0.62 * h);
    let (t, b, n) = frame(vs.n, vs.l, vs.v);
    let local = |a: DVec3| {
        let a = a.try_normalize().unwrap_or(DVec3::ZERO);
        DVec3::new(a.dot(t), a.dot(b), a.dot(n))
    };
    let at = |c: DVec3| project(c, origin, scale);
    // The tangent plane as a parallelogram, and the plane of incidence's trace on it.
    let s = 1.15;
    let corners = [
        DVec3::new(-s, -s, 0.0),
        DVec3::new(s, -s, 0.0),
        DVec3::new(s, s, 0.0),
        DVec3::new(-s, s, 0.0),
    ]
    .map(at);
    f.fill(&corners, Ink::FAINT.alpha(90));
    f.dashed(
        at(DVec3::new(-s, 0.0, 0.0)),
        at(DVec3::new(s, 0.0, 0.0)),
        Ink::SURFACE.alpha(160),
        1.0,
    );
    let mut arrows = vec![
        ("N", local(n), Ink::NORMAL),
        ("L", local(vs.l), Ink::LIGHT),
        ("R", local(vs.r), Ink::MIRROR),
        ("V", local(vs.v), Ink::VIEW),
    ];
    if let Some(hw) = vs.h {
        arrows.push(("H", local(hw), Ink::HALFWAY));
    }
    // Drop lines from V's and H's tips to the tangent plane show how far they leave the page.
    for (_, c, ink) in &arrows[3..] {
        if c.length_squared() > 0.0 {
            f.dashed(at(*c), at(DVec3::new(c.x, c.y, 0.0)), ink.alpha(110), 1.0);
        }
    }
    for (name, c, ink) in &arrows {
        if c.length_squared() == 0.0 {
            continue;
        }
        let (o, tip) = (at(DVec3::ZERO), at(*c));
        f.arrow(o, tip, *ink, 2.2);
        let away = (tip - o).try_normalize().unwrap_or(DVec2::new(0.0, -1.0));
        f.label(name, tip + away * 12.0, *ink);
    }
    if vs.h.is_none() {
        f.label(
            "H undefined: L = −V",
            DVec2::new(0.5 * w, 0.93 * h),
            Ink::HALFWAY,
        );
    }
    f.dot(at(DVec3::ZERO), 3.0, Ink::NORMAL);
    Ok(f.finish())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn l_n_and_r_lie_in_the_page_and_labels_sit_beyond_the_tips() {
        let n = DVec3::Z;
        let l = DVec3::new(1.0, 0.5, 1.0).normalize();
        let r = crate::shading::reflect(l, n);
        let v = DVec3::new(-0.2, 0.9, 0.6).normalize();
        let h = crate::shading::halfway(l, v);
        let (t, b, nn) = frame(n, l, v);
        assert!(l.dot(b).abs() < 1e-12 && r.dot(b).abs() < 1e-12);
        assert!(l.dot(t) > 0.0 && nn == n);
        let (img, labels) = draw(240, 180, &Vectors { n, l, r, v, h }).unwrap();
        assert_eq!(img.pixels.len(), 240 * 180 * 4);
        let names: Vec<&str> = labels.iter().map(|l| l.text.as_str()).collect();
        assert_eq!(names, ["N", "L", "R", "V", "H"]);
        // L to the right of N, R to its left, N straight up.
        let x = |k: usize| labels[k].x;
        assert!(x(1) > x(0) && x(2) < x(0));
        assert!(labels[0].y < 0.66 * 180.0);
    }

    #[test]
    fn degenerate_vectors_still_draw() {
        let n = DVec3::Z;
        // Light along N, the halfway vector missing, zero and non-finite vectors.
        for (l, v) in [
            (DVec3::Z, DVec3::Z),
            (DVec3::X, -DVec3::X),
            (DVec3::ZERO, DVec3::Y),
            (DVec3::splat(f64::NAN), DVec3::Z),
        ] {
            let vs = Vectors {
                n,
                l,
                r: crate::shading::reflect(l, n),
                v,
                h: crate::shading::halfway(l, v),
            };
            let (img, labels) = draw(80, 60, &vs).unwrap();
            assert_eq!(img.pixels.len(), 80 * 60 * 4);
            assert!(labels.iter().all(|l| l.x.is_finite() && l.y.is_finite()));
        }
        let (_, labels) = draw(
            80,
            60,
            &Vectors {
                n,
                l: DVec3::X,
                r: -DVec3::X,
                v: -DVec3::X,
                h: None,
            },
        )
        .unwrap();
        assert!(labels.iter().any(|l| l.text.starts_with("H undefined")));
    }
}
