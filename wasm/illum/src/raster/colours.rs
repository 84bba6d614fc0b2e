//! Drawing given colours instead of evaluating the illumination model — the rendering step of
//! "Radiosity Aspects (1)": a radiosity solution is viewpoint-independent, a colour per vertex
//! (Gouraud-interpolated, the averaged vertex radiosities) or per triangle (flat, one `B_i` per
//! patch), and the renderer only has to put it on the screen. The same scanline traversal,
//! z-buffer, near clipping and bands as [`Renderer::draw`].
//!
//! Optionally lines along chosen edges of each triangle (the patch mesh, a highlighted patch):
//! every vertex carries, for each edge, its screen distance to that edge's line (0 at the edge's
//! own endpoints, `2·area / |edge|` at the opposite vertex). The distance is affine in screen
//! space, so the renderer's linear interpolation along edges and scanlines gives each pixel
//! centre its exact distance in pixels, and a pixel within half the line width of a marked edge
//! takes the line's colour (blended over one pixel at the line's border). Triangles cut by the
//! near plane draw no lines.

use super::camera::Camera;
use super::clip::ClipVertex;
use super::renderer::{Options, Renderer, Stats, Target};
use crate::error::Error;
use glam::{DVec2, Vec3};

/// Where the colours come from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Colours<'a> {
    /// One per vertex, interpolated along edges and scanlines (Gouraud).
    Vertex(&'a [Vec3]),
    /// One per triangle (flat).
    Face(&'a [Vec3]),
}

/// Lines along the edges of one triangle: bit `k` of `mask` marks the edge from its vertex `k` to
/// vertex `k + 1 (mod 3)`; `width` in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeStyle {
    pub mask: u8,
    pub colour: Vec3,
    pub width: f32,
}

impl EdgeStyle {
    /// No lines.
    pub const NONE: EdgeStyle = EdgeStyle {
        mask: 0,
        colour: Vec3::ZERO,
        width: 0.0,
    };
}

/// A triangle mesh with its colours, and the lines to draw over it (one style per triangle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColouredMesh<'a> {
    pub positions: &'a [Vec3],
    pub triangles: &'a [[u32; 3]],
    pub colours: Colours<'a>,
    pub edges: Option<&'a [EdgeStyle]>,
}

/// A vertex's distance to an edge's line when the triangle draws no lines: far from every line,
/// and finite, so that interpolation never meets `0 · ∞`.
const FAR: f32 = 1e9;

impl ColouredMesh<'_> {
    /// Lengths that agree, indices in range, finite positions; errors say what is wrong.
    pub fn check(&self) -> Result<(), Error> {
        let (n, t) = (self.positions.len(), self.triangles.len());
        let (what, have, want) = match self.colours {
            Colours::Vertex(c) => ("vertex colours", c.len(), n),
            Colours::Face(c) => ("face colours", c.len(), t),
        };
        if have != want {
            return Err(Error::Invalid(format!(
                "coloured mesh: {have} {what} for {want}"
            )));
        }
        if let Some(e) = self.edges {
            if e.len() != t {
                return Err(Error::Invalid(format!(
                    "coloured mesh: {} edge styles for {t} triangles",
                    e.len()
                )));
            }
        }
        super::renderer::check_triangles("coloured mesh", self.positions, self.triangles)
    }
}

/// Each vertex's distance to the lines of edges 0, 1, 2 of the screen triangle `p`.
fn edge_distances(p: [DVec2; 3]) -> [[f32; 3]; 3] {
    let area2 = (p[1] - p[0]).perp_dot(p[2] - p[0]).abs();
    let mut d = [[0.0f32; 3]; 3];
    for k in 0..3 {
        let len = (p[(k + 1) % 3] - p[k]).length();
        let h = if len > 0.0 { area2 / len } else { 0.0 };
        // Edge k runs from vertex k to vertex k + 1: only the opposite vertex is off its line.
        d[(k + 2) % 3][k] = h as f32;
    }
    d
}

/// The colour `c` with the lines of `style` over it at distances `d` (pixels) from its edges.
fn with_lines(c: Vec3, d: [f32; 3], style: &EdgeStyle) -> Vec3 {
    let mut out = c;
    for (k, &dk) in d.iter().enumerate() {
        if style.mask & (1 << k) != 0 {
            let alpha = (0.5 * style.width - dk + 0.5).clamp(0.0, 1.0);
            out = out.lerp(style.colour, alpha);
        }
    }
    out
}

impl Renderer {
    /// Draws `mesh` with its given colours into the buffers (call [`Renderer::clear`] first for a
    /// new frame): no illumination model is evaluated. Back faces are culled as `options` says,
    /// zero-area triangles skipped, triangles behind the camera clipped at the near plane. An
    /// inconsistent mesh or an invalid camera is an [`Error`] and draws nothing.
    pub fn draw_colours(
        &mut self,
        mesh: &ColouredMesh,
        camera: &Camera,
        options: &Options,
    ) -> Result<Stats, Error> {
        mesh.check()?;
        camera.validate()?;
        let rows = self.rows();
        let proj = camera.projection(self.width(), self.height());
        let first = rows.is_first() as u64;
        let view: Vec<Vec3> = mesh.positions.iter().map(|&p| proj.to_view(p)).collect();
        let screen: Vec<Option<(DVec2, f32)>> = view
            .iter()
            .map(|&v| {
                (v.z <= -proj.near).then(|| {
                    let (x, y, depth) = proj.to_screen(v);
                    (DVec2::new(x, y), depth)
                })
            })
            .collect();
        let mut stats = Stats {
            triangles: mesh.triangles.len() as u64 * first,
            ..Stats::default()
        };
        let mut target = Target {
            proj: &proj,
            rows,
            intensity: &mut self.intensity,
            depth: &mut self.depth,
            stats: &mut stats,
        };
        for (t, tri) in mesh.triangles.iter().enumerate() {
            let idx = tri.map(|i| i as usize);
            let [va, vb, vc] = idx.map(|i| view[i]);
            let n_view = (vb - va).cross(vc - va);
            if n_view == Vec3::ZERO || !n_view.is_finite() {
                target.stats.degenerate += first;
                continue;
            }
            if options.cull_back_faces && n_view.dot(va) >= 0.0 {
                target.stats.back_facing_culled += first;
                continue;
            }
            let style = mesh.edges.map_or(EdgeStyle::NONE, |e| e[t]);
            let on_screen = idx.map(|i| screen[i]);
            let d = match on_screen {
                [Some(a), Some(b), Some(c)] if style.mask != 0 => edge_distances([a.0, b.0, c.0]),
                _ => [[FAR; 3]; 3],
            };
            let colour = |k: usize| match mesh.colours {
                Colours::Vertex(c) => c[idx[k]],
                Colours::Face(c) => c[t],
            };
            let v: [ClipVertex<7>; 3] = std::array::from_fn(|k| {
                let c = colour(k);
                ClipVertex {
                    view: view[idx[k]],
                    attr: [0.0, c.x, c.y, c.z, d[k][0], d[k][1], d[k][2]],
                }
            });
            let face = colour(0);
            let flat = matches!(mesh.colours, Colours::Face(_));
            target.fill(v, on_screen, &mut |_, a: &[f32; 7]| {
                // Flat: the face's own colour, not an interpolation of three copies of it.
                let c = if flat {
                    face
                } else {
                    Vec3::new(a[1], a[2], a[3])
                };
                if style.mask == 0 {
                    c
                } else {
                    with_lines(c, [a[4], a[5], a[6]], &style)
                }
            });
        }
        Ok(stats)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::image::Rows;

    /// A camera at z = 5 looking down −z with a 90° field of view: a point (x, y, 0) lands at
    /// screen ((1 + x/5)·w/2, (1 − y/5)·h/2) on a square screen (derived by hand, not by the
    /// renderer's projection).
    fn camera() -> Camera {
        Camera {
            position: [0.0, 0.0, 5.0],
            look_at: [0.0, 0.0, 0.0],
            up: [0.0, 1.0, 0.0],
            fov_deg: 90.0,
            near: 0.01,
        }
    }

    const SIDE: u32 = 40;

    fn to_screen(p: Vec3) -> DVec2 {
        let s = SIDE as f64;
        DVec2::new(
            (1.0 + p.x as f64 / 5.0) * s / 2.0,
            (1.0 - p.y as f64 / 5.0) * s / 2.0,
        )
    }

    fn triangle() -> ([Vec3; 3], [[u32; 3]; 1], [Vec3; 3]) {
        (
            [
                Vec3::new(-4.0, -3.5, 0.0),
                Vec3::new(4.5, -2.0, 0.0),
                Vec3::new(-1.0, 4.0, 0.0),
            ],
            [[0, 1, 2]],
            [Vec3::X, Vec3::Y, Vec3::Z],
        )
    }

    fn draw(mesh: &ColouredMesh, rows: Rows) -> Renderer {
        let mut r = Renderer::new(SIDE, SIDE, rows).unwrap();
        r.draw_colours(mesh, &camera(), &Options::default())
            .unwrap();
        r
    }

    /// Screen-space barycentric coordinates of pixel centre q.
    fn barycentric(p: [DVec2; 3], q: DVec2) -> [f64; 3] {
        let a = (p[1] - p[0]).perp_dot(p[2] - p[0]);
        let l1 = (q - p[0]).perp_dot(p[2] - p[0]) / a;
        let l2 = (p[1] - p[0]).perp_dot(q - p[0]) / a;
        [1.0 - l1 - l2, l1, l2]
    }

    #[test]
    fn vertex_colours_interpolate_linearly_on_screen() {
        let (pos, tris, col) = triangle();
        let mesh = ColouredMesh {
            positions: &pos,
            triangles: &tris,
            colours: Colours::Vertex(&col),
            edges: None,
        };
        let r = draw(&mesh, Rows::all(SIDE));
        let p = pos.map(to_screen);
        let mut covered = 0;
        for y in 0..SIDE {
            for x in 0..SIDE {
                let k = (y * SIDE + x) as usize;
                if !r.is_covered(k) {
                    continue;
                }
                covered += 1;
                let l = barycentric(p, DVec2::new(x as f64 + 0.5, y as f64 + 0.5));
                assert!(l.iter().all(|&w| w > -1e-9), "({x}, {y}) outside: {l:?}");
                let want = Vec3::new(l[0] as f32, l[1] as f32, l[2] as f32);
                let got = r.intensities()[k];
                assert!(
                    (got - want).abs().max_element() < 1e-5,
                    "({x}, {y}): {got} vs {want}"
                );
            }
        }
        // The triangle's screen area in pixels, within its perimeter's worth of pixels.
        let area = 0.5 * (p[1] - p[0]).perp_dot(p[2] - p[0]).abs();
        assert!((covered as f64 - area).abs() < 40.0, "{covered} vs {area}");
    }

    #[test]
    fn face_colours_are_exact_and_lines_follow_the_marked_edges() {
        let (pos, tris, _) = triangle();
        let face = [Vec3::new(0.25, 0.5, 0.75)];
        let red = Vec3::X;
        // Only edge 0 (vertex 0 → vertex 1) is marked.
        let style = [EdgeStyle {
            mask: 0b001,
            colour: red,
            width: 2.0,
        }];
        let plain = draw(
            &ColouredMesh {
                positions: &pos,
                triangles: &tris,
                colours: Colours::Face(&face),
                edges: None,
            },
            Rows::all(SIDE),
        );
        let lined = draw(
            &ColouredMesh {
                positions: &pos,
                triangles: &tris,
                colours: Colours::Face(&face),
                edges: Some(&style),
            },
            Rows::all(SIDE),
        );
        let p = pos.map(to_screen);
        let (a, b) = (p[0], p[1]);
        let (mut on_line, mut off_line) = (0, 0);
        for k in 0..(SIDE * SIDE) as usize {
            if !plain.is_covered(k) {
                continue;
            }
            assert_eq!(plain.intensities()[k], face[0]);
            let q = DVec2::new(
                (k as u32 % SIDE) as f64 + 0.5,
                (k as u32 / SIDE) as f64 + 0.5,
            );
            let dist = (b - a).perp_dot(q - a).abs() / (b - a).length();
            let got = lined.intensities()[k];
            if dist <= 0.45 {
                on_line += 1;
                assert!((got - red).length() < 1e-4, "{q}: {got} at {dist}");
            } else if dist >= 1.55 {
                off_line += 1;
                assert_eq!(got, face[0], "{q} at {dist}");
            }
        }
        assert!(on_line > 5 && off_line > 100, "{on_line} {off_line}");
    }

    #[test]
    fn bands_make_the_frame_and_bad_meshes_are_errors() {
        let (pos, tris, col) = triangle();
        let style = [EdgeStyle {
            mask: 0b111,
            colour: Vec3::ONE,
            width: 1.0,
        }];
        let mesh = ColouredMesh {
            positions: &pos,
            triangles: &tris,
            colours: Colours::Vertex(&col),
            edges: Some(&style),
        };
        let full = draw(&mesh, Rows::all(SIDE));
        let mut assembled = Vec::new();
        for (begin, end) in [(0, 7), (7, 8), (8, 31), (31, SIDE)] {
            assembled.extend_from_slice(draw(&mesh, Rows { begin, end }).intensities());
        }
        assert!(assembled == full.intensities());
        let short = [Vec3::ONE; 2];
        let mut r = Renderer::new(8, 8, Rows::all(8)).unwrap();
        let bad = |m: &ColouredMesh, r: &mut Renderer| {
            r.draw_colours(m, &camera(), &Options::default())
                .unwrap_err()
                .to_string()
        };
        let m = ColouredMesh {
            colours: Colours::Vertex(&short),
            ..mesh
        };
        assert!(bad(&m, &mut r).contains("2 vertex colours for 3"));
        let far = [[0, 1, 7]];
        let m = ColouredMesh {
            triangles: &far,
            ..mesh
        };
        assert!(bad(&m, &mut r).contains("beyond 3"));
    }
}
