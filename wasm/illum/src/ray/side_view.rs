//! A 2D side view of a scene and of one pixel's ray tree (the left picture of slide
//! "Ray-Tracing: Rays & Ray Tree"): everything projected orthographically onto the vertical
//! plane through the primary ray — across it the primary ray's horizontal direction, up the
//! camera's up — so the primary ray lies in the view and the secondary rays show their course
//! as seen from the side. Spheres are circles, other objects the outline of their projected
//! bounds (a polygon's own vertices), lights points or outlines.

use super::shape::Shape;
use super::tree::{RayKind, RayNode};
use super::world::Geometry;
use crate::light::Light;
use crate::scene::Scene;
use glam::{DVec2, DVec3};
use serde::Serialize;

/// One object of the side view.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SideShape {
    pub object: u32,
    /// A circle (`radius > 0`) or else the outline.
    pub centre: [f64; 2],
    pub radius: f64,
    pub outline: Vec<[f64; 2]>,
}

/// A light in the side view: a point, an outline (area light) or a direction (directional).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SideLight {
    pub light: u32,
    pub at: Option<[f64; 2]>,
    pub outline: Vec<[f64; 2]>,
    pub direction: Option<[f64; 2]>,
}

/// A ray segment of the tree, from its origin to its hit (or out of the view).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SideRay {
    pub node: u32,
    pub kind: RayKind,
    pub from: [f64; 2],
    pub to: [f64; 2],
    pub hit: bool,
}

/// A shadow feeler of the tree.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SideFeeler {
    pub node: u32,
    pub light: u32,
    pub from: [f64; 2],
    pub to: [f64; 2],
    pub blocked: bool,
}

/// The side view.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SideView {
    /// The view plane: its origin (the eye) and its unit axes in world coordinates.
    pub origin: [f64; 3],
    pub across: [f64; 3],
    pub up: [f64; 3],
    pub shapes: Vec<SideShape>,
    pub lights: Vec<SideLight>,
    pub rays: Vec<SideRay>,
    pub feelers: Vec<SideFeeler>,
    /// `[x_min, y_min, x_max, y_max]` of everything drawn.
    pub bounds: [f64; 4],
}

/// The convex hull of `pts` (Andrew's monotone chain), counter-clockwise.
fn hull(mut pts: Vec<DVec2>) -> Vec<DVec2> {
    pts.retain(|p| p.is_finite());
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let mut h: Vec<DVec2> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &DVec2>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], p) <= 0.0 {
                h.pop();
            }
            h.push(p);
        }
        h.pop();
    }
    h
}

/// The side view of `scene` (its shapes `geometry`) with the tree `root` of one pixel.
pub fn side_view(scene: &Scene, geometry: &Geometry, root: &RayNode) -> SideView {
    let (eye, _, cam_up, forward) = scene.camera.frame();
    let u = DVec3::from(root.direction);
    let mut across = (u - cam_up * u.dot(cam_up)).normalize_or_zero();
    if across == DVec3::ZERO {
        across =
            (forward - cam_up * forward.dot(cam_up)).normalize_or(cam_up.any_orthonormal_vector());
    }
    let to2 = |p: DVec3| DVec2::new((p - eye).dot(across), (p - eye).dot(cam_up));
    let arr = |p: DVec2| p.to_array();
    let mut extent: Vec<DVec2> = vec![DVec2::ZERO];
    let mut shapes = Vec::new();
    for (k, shape) in geometry.shapes.iter().enumerate() {
        let s = match shape {
            Shape::Sphere(s) => {
                let c = to2(s.center);
                extent.extend([c - DVec2::splat(s.radius), c + DVec2::splat(s.radius)]);
                SideShape {
                    object: k as u32,
                    centre: arr(c),
                    radius: s.radius,
                    outline: Vec::new(),
                }
            }
            other => {
                let pts: Vec<DVec3> = match other {
                    Shape::Polygon(p) => p.vertices.clone(),
                    _ => {
                        let b = other.bounds();
                        if !b.is_finite() || b.is_empty() {
                            continue;
                        }
                        (0..8)
                            .map(|i| {
                                DVec3::new(
                                    [b.min.x, b.max.x][i & 1],
                                    [b.min.y, b.max.y][(i >> 1) & 1],
                                    [b.min.z, b.max.z][i >> 2],
                                )
                            })
                            .collect()
                    }
                };
                let outline = hull(pts.into_iter().map(to2).collect());
                extent.extend(outline.iter().copied());
                SideShape {
                    object: k as u32,
                    centre: [0.0; 2],
                    radius: 0.0,
                    outline: outline.into_iter().map(arr).collect(),
                }
            }
        };
        shapes.push(s);
    }
    let lights = scene
        .lights
        .iter()
        .enumerate()
        .map(|(k, l)| {
            let mut s = SideLight {
                light: k as u32,
                at: None,
                outline: Vec::new(),
                direction: None,
            };
            match *l {
                Light::Directional { direction, .. } => {
                    let d = DVec3::from(direction).normalize_or_zero();
                    s.direction = Some(arr(DVec2::new(d.dot(across), d.dot(cam_up))));
                }
                Light::Area { corner, u, v, .. } => {
                    let (c, u, v) = (DVec3::from(corner), DVec3::from(u), DVec3::from(v));
                    let outline = hull([c, c + u, c + u + v, c + v].into_iter().map(to2).collect());
                    extent.extend(outline.iter().copied());
                    s.outline = outline.into_iter().map(arr).collect();
                    s.at = l.position().map(|p| arr(to2(DVec3::from(p))));
                }
                _ => {
                    let p = to2(DVec3::from(l.position().unwrap_or_default()));
                    extent.push(p);
                    s.at = Some(arr(p));
                }
            }
            s
        })
        .collect();
    let mut rays = Vec::new();
    let mut feelers = Vec::new();
    for n in root.nodes() {
        let from = to2(DVec3::from(n.origin));
        let to = match &n.hit {
            Some(h) => to2(DVec3::from(h.point)),
            None => to2(DVec3::from(n.origin) + DVec3::from(n.direction) * 4.0),
        };
        extent.extend([from, to]);
        rays.push(SideRay {
            node: n.id,
            kind: n.kind,
            from: arr(from),
            to: arr(to),
            hit: n.hit.is_some(),
        });
        for l in &n.lights {
            for f in &l.shown {
                // A directional light's feeler runs far: show its first stretch only.
                let (o, t) = (DVec3::from(f.origin), DVec3::from(f.target));
                let t = if (t - o).length() > 50.0 {
                    o + (t - o).normalize() * 3.0
                } else {
                    t
                };
                feelers.push(SideFeeler {
                    node: n.id,
                    light: l.light,
                    from: arr(to2(o)),
                    to: arr(to2(t)),
                    blocked: f.blocked,
                });
            }
        }
    }
    let (lo, hi) = extent
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(*p), hi.max(*p))
        });
    let margin = 0.05 * (hi - lo).max_element().max(1.0);
    SideView {
        origin: eye.to_array(),
        across: across.to_array(),
        up: cam_up.to_array(),
        shapes,
        lights,
        rays,
        feelers,
        bounds: [lo.x - margin, lo.y - margin, hi.x + margin, hi.y + margin],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hull_of_a_square_and_its_inner_points() {
        let h = hull(vec![
            DVec2::ZERO,
            DVec2::X,
            DVec2::ONE,
            DVec2::Y,
            DVec2::splat(0.5),
            DVec2::X,
        ]);
        assert_eq!(h, [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y]);
        assert_eq!(hull(vec![DVec2::ZERO, DVec2::X]).len(), 2);
    }
}
