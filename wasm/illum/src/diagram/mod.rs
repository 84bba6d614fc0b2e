//! Explanatory 2D figures drawn by the core with tiny-skia: the incidence of a beam of light on a
//! surface (slide "Illumination and Shading") and the vectors N, L, R, V, H of the specular
//! terms (slides "Simple Specular Reflection" and "Simplified Specular Reflection"). A figure is
//! an image plus its labels as drawing data (text and position), since tiny-skia draws no text:
//! the front end writes the labels where the core placed them.

pub mod incidence;
pub mod vectors;

use crate::error::Error;
use crate::image::{check_size, RgbaImage};
use glam::DVec2;
use serde::Serialize;
use tiny_skia::{
    Color, FillRule, LineCap, Paint, PathBuilder, Pixmap, Stroke, StrokeDash, Transform,
};

/// A colour of a figure: RGBA bytes, and the CSS form for the labels written in it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ink(pub [u8; 4]);

impl Ink {
    pub const BACKGROUND: Ink = Ink([18, 20, 26, 255]);
    pub const SURFACE: Ink = Ink([150, 156, 170, 255]);
    pub const FAINT: Ink = Ink([90, 96, 110, 255]);
    /// The normal N.
    pub const NORMAL: Ink = Ink([235, 237, 242, 255]);
    /// The light direction L and the light itself.
    pub const LIGHT: Ink = Ink([255, 204, 77, 255]);
    /// The mirror direction R.
    pub const MIRROR: Ink = Ink([239, 131, 84, 255]);
    /// The view direction V.
    pub const VIEW: Ink = Ink([94, 200, 255, 255]);
    /// The halfway vector H.
    pub const HALFWAY: Ink = Ink([123, 216, 143, 255]);

    /// `#rrggbb`.
    pub fn css(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0[0], self.0[1], self.0[2])
    }

    /// The same colour with alpha `a`.
    pub fn alpha(self, a: u8) -> Ink {
        Ink([self.0[0], self.0[1], self.0[2], a])
    }
}

/// A label of a figure: `text` centred on `(x, y)` (pixels, y down), in `colour` (CSS).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Label {
    pub text: String,
    pub x: f64,
    pub y: f64,
    pub colour: String,
}

/// A figure being drawn: pixels (y down, in pixels of the image) and labels.
pub struct Figure {
    pixmap: Pixmap,
    pub labels: Vec<Label>,
}

fn paint(ink: Ink) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(ink.0[0], ink.0[1], ink.0[2], ink.0[3]);
    p.anti_alias = true;
    p
}

/// Whether every coordinate is finite and within a range tiny-skia handles (far outside the
/// image, a shape is simply not drawn).
fn drawable(points: &[DVec2]) -> bool {
    points
        .iter()
        .all(|p| p.is_finite() && p.abs().max_element() < 1e6)
}

impl Figure {
    /// A `width × height` figure on the background colour (each side 1 ..= 4096).
    pub fn new(width: u32, height: u32) -> Result<Figure, Error> {
        check_size(width, height)?;
        let mut pixmap = Pixmap::new(width, height)
            .ok_or_else(|| Error::Invalid(format!("a {width}×{height} figure")))?;
        let b = Ink::BACKGROUND.0;
        pixmap.fill(Color::from_rgba8(b[0], b[1], b[2], 255));
        Ok(Figure {
            pixmap,
            labels: Vec::new(),
        })
    }

    pub fn width(&self) -> f64 {
        self.pixmap.width() as f64
    }

    pub fn height(&self) -> f64 {
        self.pixmap.height() as f64
    }

    fn stroke(&mut self, points: &[DVec2], closed: bool, ink: Ink, width: f64, dash: bool) {
        if points.len() < 2 || !drawable(points) {
            return;
        }
        let mut pb = PathBuilder::new();
        pb.move_to(points[0].x as f32, points[0].y as f32);
        for p in &points[1..] {
            pb.line_to(p.x as f32, p.y as f32);
        }
        if closed {
            pb.close();
        }
        let Some(path) = pb.finish() else { return };
        let stroke = Stroke {
            width: width as f32,
            line_cap: LineCap::Round,
            dash: if dash {
                StrokeDash::new(vec![5.0, 4.0], 0.0)
            } else {
                None
            },
            ..Stroke::default()
        };
        self.pixmap
            .stroke_path(&path, &paint(ink), &stroke, Transform::identity(), None);
    }

    /// A straight line from `a` to `b`.
    pub fn line(&mut self, a: DVec2, b: DVec2, ink: Ink, width: f64) {
        self.stroke(&[a, b], false, ink, width, false);
    }

    /// A dashed line from `a` to `b`.
    pub fn dashed(&mut self, a: DVec2, b: DVec2, ink: Ink, width: f64) {
        self.stroke(&[a, b], false, ink, width, true);
    }

    /// An arrow from `a` to `b` with a filled head; a zero-length arrow draws nothing.
    pub fn arrow(&mut self, a: DVec2, b: DVec2, ink: Ink, width: f64) {
        let d = b - a;
        let len = d.length();
        if len.is_nan() || len <= 1e-9 || !drawable(&[a, b]) {
            return;
        }
        let u = d / len;
        let head = (4.0 * width + 4.0).min(0.45 * len);
        let base = b - u * head;
        self.line(a, base + u * 0.5, ink, width);
        let side = DVec2::new(-u.y, u.x) * head * 0.45;
        self.fill(&[b, base + side, base - side], ink);
    }

    /// The arc of radius `r` around `c` from angle `from` to angle `to` (radians, measured from
    /// +x towards −y on the image, i.e. counter-clockwise as seen).
    pub fn arc(&mut self, c: DVec2, r: f64, from: f64, to: f64, ink: Ink, width: f64) {
        let steps = ((to - from).abs() / 0.05).ceil().clamp(1.0, 400.0) as usize;
        let points: Vec<DVec2> = (0..=steps)
            .map(|k| {
                let t = from + (to - from) * k as f64 / steps as f64;
                c + DVec2::new(t.cos(), -t.sin()) * r
            })
            .collect();
        self.stroke(&points, false, ink, width, false);
    }

    /// A filled polygon.
    pub fn fill(&mut self, points: &[DVec2], ink: Ink) {
        if points.len() < 3 || !drawable(points) {
            return;
        }
        let mut pb = PathBuilder::new();
        pb.move_to(points[0].x as f32, points[0].y as f32);
        for p in &points[1..] {
            pb.line_to(p.x as f32, p.y as f32);
        }
        pb.close();
        if let Some(path) = pb.finish() {
            self.pixmap.fill_path(
                &path,
                &paint(ink),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    /// A filled dot of radius `r`.
    pub fn dot(&mut self, c: DVec2, r: f64, ink: Ink) {
        if !drawable(&[c]) {
            return;
        }
        if let Some(path) = PathBuilder::from_circle(c.x as f32, c.y as f32, r as f32) {
            self.pixmap.fill_path(
                &path,
                &paint(ink),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    /// Places `text` centred at `at` (written by the front end).
    pub fn label(&mut self, text: &str, at: DVec2, ink: Ink) {
        if !at.is_finite() {
            return;
        }
        self.labels.push(Label {
            text: text.into(),
            x: at.x,
            y: at.y,
            colour: ink.css(),
        });
    }

    /// The pixels and the labels. The background is opaque, so tiny-skia's premultiplied
    /// pixels are the straight RGBA the rest of the core uses.
    pub fn finish(self) -> (RgbaImage, Vec<Label>) {
        let (width, height) = (self.pixmap.width(), self.pixmap.height());
        (
            RgbaImage {
                width,
                height,
                pixels: self.pixmap.take(),
            },
            self.labels,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(img: &RgbaImage, x: u32, y: u32) -> [u8; 4] {
        let i = ((y * img.width + x) * 4) as usize;
        img.pixels[i..i + 4].try_into().unwrap()
    }

    #[test]
    fn shapes_land_where_they_are_drawn_and_degenerate_ones_draw_nothing() {
        let mut f = Figure::new(40, 30).unwrap();
        f.line(
            DVec2::new(0.0, 10.5),
            DVec2::new(40.0, 10.5),
            Ink::LIGHT,
            3.0,
        );
        f.dot(DVec2::new(30.0, 25.0), 3.0, Ink::VIEW);
        // Nothing for a zero-length arrow, non-finite or far-off points.
        f.arrow(DVec2::splat(5.0), DVec2::splat(5.0), Ink::NORMAL, 2.0);
        f.line(DVec2::new(f64::NAN, 0.0), DVec2::ZERO, Ink::NORMAL, 2.0);
        f.fill(
            &[DVec2::ZERO, DVec2::new(1e300, 0.0), DVec2::new(0.0, 1.0)],
            Ink::NORMAL,
        );
        f.label("N", DVec2::new(f64::INFINITY, 0.0), Ink::NORMAL);
        f.label("L", DVec2::new(3.0, 4.0), Ink::LIGHT);
        let (img, labels) = f.finish();
        assert_eq!((img.width, img.height, img.pixels.len()), (40, 30, 4800));
        assert_eq!(at(&img, 20, 10), Ink::LIGHT.0);
        assert_eq!(at(&img, 30, 25), Ink::VIEW.0);
        assert_eq!(at(&img, 5, 5), Ink::BACKGROUND.0);
        assert_eq!(at(&img, 20, 20), Ink::BACKGROUND.0);
        assert!(img.pixels.chunks(4).all(|p| p[3] == 255), "opaque");
        assert_eq!(labels.len(), 1);
        assert_eq!(labels[0].colour, "#ffcc4d");
        assert!(Figure::new(0, 10).is_err());
    }

    #[test]
    fn an_arrow_ends_in_its_head() {
        let mut f = Figure::new(50, 50).unwrap();
        f.arrow(
            DVec2::new(5.0, 25.0),
            DVec2::new(45.0, 25.0),
            Ink::MIRROR,
            2.0,
        );
        let (img, _) = f.finish();
        assert_eq!(at(&img, 20, 25), Ink::MIRROR.0);
        // The head is wider than the shaft.
        assert_ne!(at(&img, 36, 28), Ink::BACKGROUND.0);
        assert_eq!(at(&img, 20, 28), Ink::BACKGROUND.0);
    }
}
