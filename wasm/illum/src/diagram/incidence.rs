//! The figure of slide "Illumination and Shading": a beam of parallel light of width `w` falling
//! on a surface at the angle of incidence θ between the normal N and the direction L towards the
//! light. The beam's light spreads over a strip of width `w / cos θ`: the flatter the light falls,
//! the larger the strip and the darker each point of it (Lambert's `cos θ`). Past θ = 90° the light
//! reaches the surface from behind and the front stays unlit.

use super::{Figure, Ink, Label};
use crate::error::Error;
use crate::image::RgbaImage;
use glam::DVec2;

/// The figure and what it shows.
pub struct Incidence {
    pub image: RgbaImage,
    pub labels: Vec<Label>,
    /// The lit strip's width in beam widths, `1/cos θ`; `None` when the light comes from behind
    /// (`cos θ ≤ 0`, where the strip's width is unbounded or the front is unlit).
    pub footprint: Option<f64>,
}

/// Where the figure puts the point of incidence P, and the length of the N and L arrows.
fn layout(width: f64, height: f64) -> (DVec2, f64) {
    let p = DVec2::new(0.5 * width, 0.68 * height);
    let arm = 0.55 * (0.5 * width).min(0.62 * height);
    (p, arm)
}

/// The unit direction towards the light on the figure (y down) for the angle θ from N.
fn towards_light(theta: f64) -> DVec2 {
    DVec2::new(theta.sin(), -theta.cos())
}

/// The angle of incidence in degrees, in (−180, 180], that a pointer at `(x, y)` on a `width ×
/// height` figure points at: the direction from P to the pointer, measured from N (positive to the
/// right). The point P itself gives 0.
pub fn angle_at(width: u32, height: u32, x: f64, y: f64) -> f64 {
    let (p, _) = layout(width as f64, height as f64);
    let d = DVec2::new(x, y) - p;
    if !d.is_finite() || d == DVec2::ZERO {
        return 0.0;
    }
    d.x.atan2(-d.y).to_degrees()
}

/// Draws the figure for the angle `theta_deg` (any finite value; taken modulo 360°).
pub fn draw(width: u32, height: u32, theta_deg: f64) -> Result<Incidence, Error> {
    let mut f = Figure::new(width, height)?;
    let (w, h) = (f.width(), f.height());
    let (p, arm) = layout(w, h);
    let theta = if theta_deg.is_finite() {
        theta_deg.to_radians()
    } else {
        0.0
    };
    let (sin, cos) = theta.sin_cos();
    let left = DVec2::new(0.06 * w, p.y);
    let right = DVec2::new(0.94 * w, p.y);
    // The material below the surface, and the surface itself.
    f.fill(
        &[left, right, DVec2::new(right.x, h), DVec2::new(left.x, h)],
        Ink::FAINT.alpha(70),
    );
    f.line(left, right, Ink::SURFACE, 2.0);

    // The beam: five parallel rays a beam width `2·half` apart, each ending on the surface at
    // P.x + offset/cos θ (the line through the ray's offset point along L meets y = P.y there).
    let l = towards_light(theta);
    let half = 0.16 * arm;
    let lit = cos > 1e-9;
    let ray_ink = if lit {
        Ink::LIGHT.alpha(200)
    } else {
        Ink::LIGHT.alpha(90)
    };
    for k in -2..=2 {
        let offset = k as f64 / 2.0 * half;
        let across = DVec2::new(cos, sin) * offset;
        // Where the ray meets the surface, or, for rays parallel to it, its closest approach.
        let hit = if cos.abs() > 1e-9 {
            DVec2::new(p.x + offset / cos, p.y)
        } else {
            p + across
        };
        let start = if cos.abs() > 1e-9 {
            hit + l * (1.55 * arm)
        } else {
            p + across + l * (1.55 * arm)
        };
        if lit {
            f.arrow(start, hit, ray_ink, 1.3);
        } else {
            f.dashed(start, hit, ray_ink, 1.2);
        }
    }

    // The lit strip, clipped to the drawn surface.
    let footprint = lit.then(|| 1.0 / cos);
    if let Some(k) = footprint {
        let a = (p.x - half * k).max(left.x);
        let b = (p.x + half * k).min(right.x);
        f.line(
            DVec2::new(a, p.y),
            DVec2::new(b, p.y),
            Ink::LIGHT.alpha(230),
            5.0,
        );
        f.label(
            &format!("lit width w/cos θ = {k:.2} w").replace("inf", "∞"),
            DVec2::new(0.5 * w, p.y + 0.14 * h),
            Ink::LIGHT,
        );
    } else {
        f.label(
            "N·L ≤ 0: the light reaches only the back",
            DVec2::new(0.5 * w, p.y + 0.14 * h),
            Ink::LIGHT,
        );
    }

    // N, L and the angle θ between them.
    let top = p + DVec2::new(0.0, -arm);
    f.arrow(p, top, Ink::NORMAL, 2.2);
    f.arrow(p, p + l * arm, Ink::LIGHT, 2.2);
    f.label("N", top + DVec2::new(0.0, -12.0), Ink::NORMAL);
    f.label("L", p + l * (arm + 13.0), Ink::LIGHT);
    let (from, to) = (90f64.to_radians(), 90f64.to_radians() - wrap(theta));
    f.arc(p, 0.34 * arm, from, to, Ink::NORMAL.alpha(200), 1.5);
    let mid = 0.5 * (from + to);
    f.label(
        "θ",
        p + DVec2::new(mid.cos(), -mid.sin()) * (0.48 * arm),
        Ink::NORMAL,
    );
    f.dot(p, 3.0, Ink::NORMAL);
    let (image, labels) = f.finish();
    Ok(Incidence {
        image,
        labels,
        footprint,
    })
}

/// A square surface patch seen obliquely, filled with the grey of `intensity` (clamped to [0, 1]
/// as a display shows it), and its intensity as a label: the patch of the slide lit uniformly at
/// `I = k_d·I_l·cos θ`.
pub fn patch(width: u32, height: u32, intensity: f64) -> Result<(RgbaImage, Vec<Label>), Error> {
    let mut f = Figure::new(width, height)?;
    let (w, h) = (f.width(), f.height());
    let corners = [
        DVec2::new(0.14 * w, 0.74 * h),
        DVec2::new(0.86 * w, 0.74 * h),
        DVec2::new(0.72 * w, 0.22 * h),
        DVec2::new(0.28 * w, 0.22 * h),
    ];
    let g = crate::image::to_byte(intensity as f32);
    f.fill(&corners, Ink([g, g, g, 255]));
    for k in 0..4 {
        f.line(corners[k], corners[(k + 1) % 4], Ink::SURFACE, 1.5);
    }
    let shown = if intensity.is_finite() {
        intensity
    } else {
        0.0
    };
    f.label(
        &format!("I = {shown:.3}"),
        DVec2::new(0.5 * w, 0.88 * h),
        Ink::NORMAL,
    );
    Ok(f.finish())
}

/// The angle in (−π, π].
fn wrap(t: f64) -> f64 {
    let t = t.rem_euclid(std::f64::consts::TAU);
    if t > std::f64::consts::PI {
        t - std::f64::consts::TAU
    } else {
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pointer_names_the_angle_it_points_at() {
        let (w, h) = (300, 200);
        let (p, _) = layout(300.0, 200.0);
        assert_eq!(angle_at(w, h, p.x, p.y - 50.0), 0.0);
        assert!((angle_at(w, h, p.x + 50.0, p.y - 50.0) - 45.0).abs() < 1e-12);
        assert!((angle_at(w, h, p.x - 50.0, p.y) + 90.0).abs() < 1e-12);
        assert!((angle_at(w, h, p.x, p.y + 10.0) - 180.0).abs() < 1e-12);
        assert_eq!(angle_at(w, h, p.x, p.y), 0.0);
        assert_eq!(angle_at(w, h, f64::NAN, 0.0), 0.0);
        // Drawing at the angle a pointer names puts the L label on the pointer's side.
        for deg in [-60.0, 30.0, 80.0] {
            let fig = draw(w, h, deg).unwrap();
            let l = fig.labels.iter().find(|l| l.text == "L").unwrap();
            assert!((angle_at(w, h, l.x, l.y) - deg).abs() < 1e-9, "{deg}");
        }
    }

    #[test]
    fn the_lit_strip_widens_as_one_over_cos_theta() {
        assert_eq!(draw(200, 150, 0.0).unwrap().footprint, Some(1.0));
        let k = draw(200, 150, 60.0).unwrap().footprint.unwrap();
        assert!((k - 2.0).abs() < 1e-12, "{k}");
        // Towards 90° from either side: unbounded, then unlit.
        assert!(draw(200, 150, 89.999).unwrap().footprint.unwrap() > 1e4);
        assert_eq!(draw(200, 150, 90.001).unwrap().footprint, None);
        assert_eq!(draw(200, 150, 180.0).unwrap().footprint, None);
        assert_eq!(draw(200, 150, -120.0).unwrap().footprint, None);
        // Degenerate angles still draw.
        for t in [f64::NAN, 1e300, 90.0, -90.0] {
            let fig = draw(64, 48, t).unwrap();
            assert_eq!(fig.image.pixels.len(), 64 * 48 * 4);
        }
    }

    #[test]
    fn the_patch_shows_its_intensity() {
        let (img, labels) = patch(100, 80, 0.5).unwrap();
        let centre = ((40 * 100 + 50) * 4) as usize;
        assert_eq!(&img.pixels[centre..centre + 3], &[128, 128, 128]);
        assert_eq!(labels[0].text, "I = 0.500");
        let (img, _) = patch(100, 80, f64::NAN).unwrap();
        assert_eq!(img.pixels[centre], 0);
    }
}
