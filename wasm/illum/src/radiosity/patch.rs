//! Patches: the plane polygons `P_i` of "Radiosity: Subdivision into Patches", each with a
//! constant radiosity `B_i`.
//!
//! A patch is spanned by an `origin` and two edges `u`, `v`: a parallelogram `o + a·u + b·v`
//! with `a, b ∈ [0, 1]` (the CLI's `ox,oy,oz;ux,uy,uz;vx,vy,vz`), or a triangle with `a, b ≥ 0`,
//! `a + b ≤ 1`. Triangles are needed for the measured Cornell box, whose floor, back wall, left
//! wall and block tops are not parallelograms (the left wall is not even planar), so each of
//! those quads is split along a diagonal into two exact triangles. The front side, the one that
//! emits and receives, faces along `normalize(u × v)`.

use crate::error::Error;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Which of the two spans of `origin, u, v` the patch covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    /// `o + a·u + b·v`, `a, b ∈ [0, 1]`.
    #[default]
    Parallelogram,
    /// `o + a·u + b·v`, `a, b ≥ 0`, `a + b ≤ 1`.
    Triangle,
}

/// A planar patch (see the module comment).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Patch {
    pub origin: DVec3,
    pub u: DVec3,
    pub v: DVec3,
    pub shape: Shape,
}

/// Largest accepted |coordinate| of a patch: beyond it the squared distances of the form-factor
/// kernel would overflow f64.
pub const MAX_COORDINATE: f64 = 1e100;

/// The vertices of a patch: 3 or 4 points in order around the front normal (counter-clockwise
/// seen from the front).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vertices {
    pub points: [DVec3; 4],
    pub len: usize,
}

impl Vertices {
    pub fn as_slice(&self) -> &[DVec3] {
        &self.points[..self.len]
    }
}

impl Patch {
    /// The parallelogram `origin + a·u + b·v`, `a, b ∈ [0, 1]`.
    pub fn parallelogram(origin: DVec3, u: DVec3, v: DVec3) -> Patch {
        Patch {
            origin,
            u,
            v,
            shape: Shape::Parallelogram,
        }
    }

    /// The triangle `origin, origin + u, origin + v`.
    pub fn triangle(origin: DVec3, u: DVec3, v: DVec3) -> Patch {
        Patch {
            origin,
            u,
            v,
            shape: Shape::Triangle,
        }
    }

    /// Checks that every coordinate is finite and at most [`MAX_COORDINATE`] in size and that the
    /// patch has an area: `u` and `v` non-zero and not parallel (`|u × v| > 10⁻¹² |u| |v|`).
    /// `path` names the patch in the message (`patches[3]`).
    pub fn validate(&self, path: &str) -> Result<(), Error> {
        for (name, p) in [("origin", self.origin), ("u", self.u), ("v", self.v)] {
            if !p.is_finite() || p.abs().max_element() > MAX_COORDINATE {
                return Err(Error::param(
                    format!("{path}.{name}"),
                    format!("must be finite with |x| ≤ {MAX_COORDINATE:e}, got {p}"),
                ));
            }
        }
        let (lu, lv) = (self.u.length(), self.v.length());
        if lu == 0.0 {
            return Err(Error::param(
                format!("{path}.u"),
                "must not be the zero vector",
            ));
        }
        if lv == 0.0 {
            return Err(Error::param(
                format!("{path}.v"),
                "must not be the zero vector",
            ));
        }
        // The relative test keeps huge and tiny patches alike: only the angle between u and v
        // decides whether the patch is degenerate.
        if self.u.cross(self.v).length() <= 1e-12 * lu * lv {
            return Err(Error::param(
                format!("{path}.v"),
                "is parallel to u: the patch has zero area",
            ));
        }
        Ok(())
    }

    /// Parses the CLI's `ox,oy,oz;ux,uy,uz;vx,vy,vz` into a validated parallelogram; `path` names
    /// the flag in messages (`--from`).
    pub fn parse(text: &str, path: &str) -> Result<Patch, Error> {
        let groups: Vec<&str> = text.split(';').collect();
        if groups.len() != 3 {
            return Err(Error::param(
                path,
                format!(
                    "expected 'ox,oy,oz;ux,uy,uz;vx,vy,vz' (three groups separated by ';'), got {} group(s)",
                    groups.len()
                ),
            ));
        }
        let mut vecs = [DVec3::ZERO; 3];
        for (k, (g, name)) in groups.iter().zip(["origin", "u", "v"]).enumerate() {
            let nums: Vec<&str> = g.split(',').collect();
            if nums.len() != 3 {
                return Err(Error::param(
                    format!("{path}.{name}"),
                    format!("expected three numbers 'x,y,z', got '{}'", g.trim()),
                ));
            }
            let mut xyz = [0.0; 3];
            for (slot, s) in xyz.iter_mut().zip(&nums) {
                *slot = s.trim().parse::<f64>().map_err(|_| {
                    Error::param(
                        format!("{path}.{name}"),
                        format!("'{}' is not a number", s.trim()),
                    )
                })?;
            }
            vecs[k] = DVec3::from_array(xyz);
        }
        let p = Patch::parallelogram(vecs[0], vecs[1], vecs[2]);
        p.validate(path)?;
        Ok(p)
    }

    /// `u × v`: the front normal scaled by the parallelogram's area.
    pub fn cross(&self) -> DVec3 {
        self.u.cross(self.v)
    }

    /// The unit front normal `normalize(u × v)` (zero for a degenerate patch).
    pub fn normal(&self) -> DVec3 {
        self.cross().normalize_or_zero()
    }

    /// The area `A_i`: `|u × v|`, halved for a triangle.
    pub fn area(&self) -> f64 {
        let a = self.cross().length();
        match self.shape {
            Shape::Parallelogram => a,
            Shape::Triangle => 0.5 * a,
        }
    }

    /// The centroid (the hemicube's centre and the point of point-rule form factors).
    pub fn centroid(&self) -> DVec3 {
        match self.shape {
            Shape::Parallelogram => self.origin + 0.5 * (self.u + self.v),
            Shape::Triangle => self.origin + (self.u + self.v) / 3.0,
        }
    }

    /// The vertices in order around the front normal.
    pub fn vertices(&self) -> Vertices {
        let o = self.origin;
        match self.shape {
            Shape::Parallelogram => Vertices {
                points: [o, o + self.u, o + self.u + self.v, o + self.v],
                len: 4,
            },
            Shape::Triangle => Vertices {
                points: [o, o + self.u, o + self.v, o + self.v],
                len: 3,
            },
        }
    }

    /// A point with uniform density over the patch from two uniform numbers in `[0, 1)`. For a
    /// triangle the square is folded by the square-root warp (`a = √ξ₁(1 − ξ₂)`, `b = √ξ₁ ξ₂`),
    /// which keeps the density uniform.
    pub fn sample(&self, xi1: f64, xi2: f64) -> DVec3 {
        match self.shape {
            Shape::Parallelogram => self.origin + xi1 * self.u + xi2 * self.v,
            Shape::Triangle => {
                let r = xi1.sqrt();
                self.origin + r * (1.0 - xi2) * self.u + r * xi2 * self.v
            }
        }
    }

    /// The patch's parameters `(a, b)` of a point `q` in its plane (`q = o + a·u + b·v`), and
    /// whether they lie on the patch. Computed as `a = ((q − o) × v)·N / |N|²`,
    /// `b = (u × (q − o))·N / |N|²` with `N = u × v`; `None` for a degenerate patch.
    pub fn parameters(&self, q: DVec3) -> Option<(f64, f64)> {
        let n = self.cross();
        let nn = n.length_squared();
        if nn.is_nan() || nn <= 0.0 || !nn.is_finite() {
            return None;
        }
        let d = q - self.origin;
        Some((d.cross(self.v).dot(n) / nn, self.u.cross(d).dot(n) / nn))
    }

    /// Whether parameters `(a, b)` lie on the patch (closed: the boundary counts).
    pub fn contains_parameters(&self, a: f64, b: f64) -> bool {
        match self.shape {
            Shape::Parallelogram => (0.0..=1.0).contains(&a) && (0.0..=1.0).contains(&b),
            Shape::Triangle => a >= 0.0 && b >= 0.0 && a + b <= 1.0,
        }
    }

    /// The `n²` elements of the subdivision into `n × n` (a parallelogram into a grid of smaller
    /// parallelograms; a triangle into `n(n+1)/2` upright and `n(n−1)/2` inverted triangles, all
    /// facing the same way). `n = 0` is treated as 1. The order is the one [`Patch::element_at`]
    /// inverts.
    pub fn subdivide(&self, n: u32) -> Vec<Patch> {
        let n = n.max(1);
        let (du, dv) = (self.u / n as f64, self.v / n as f64);
        let at = |i: u32, j: u32| self.origin + i as f64 * du + j as f64 * dv;
        let mut out = Vec::with_capacity((n * n) as usize);
        match self.shape {
            Shape::Parallelogram => {
                for i in 0..n {
                    for j in 0..n {
                        out.push(Patch::parallelogram(at(i, j), du, dv));
                    }
                }
            }
            Shape::Triangle => {
                for i in 0..n {
                    for j in 0..n - i {
                        out.push(Patch::triangle(at(i, j), du, dv));
                    }
                }
                // Inverted triangles: origin at the far corner, edges reversed, so that
                // (−u) × (−v) = u × v keeps the front side.
                for i in 0..n - 1 {
                    for j in 0..n - 1 - i {
                        out.push(Patch::triangle(at(i + 1, j + 1), -du, -dv));
                    }
                }
            }
        }
        out
    }

    /// The index in [`Patch::subdivide`]`(n)` of the element holding parameters `(a, b)` (points
    /// on an element boundary go to either neighbour; parameters outside the patch are clamped
    /// to it).
    pub fn element_at(&self, n: u32, a: f64, b: f64) -> usize {
        let n = n.max(1);
        let nf = n as f64;
        let cell = |x: f64| ((x * nf).floor().max(0.0) as u32).min(n - 1);
        match self.shape {
            Shape::Parallelogram => (cell(a) * n + cell(b)) as usize,
            Shape::Triangle => {
                let i = cell(a);
                let j = cell(b).min(n - 1 - i);
                let (fa, fb) = (a * nf - i as f64, b * nf - j as f64);
                let (n, i, j) = (n as usize, i as usize, j as usize);
                if fa + fb <= 1.0 || i + j + 1 >= n {
                    // Upright row i starts after Σ_{k<i} (n − k) elements.
                    i * n - i * i.saturating_sub(1) / 2 + j
                } else {
                    // Inverted rows follow the n(n+1)/2 upright ones; row i has n − 1 − i.
                    n * (n + 1) / 2 + i * (n - 1) - i * i.saturating_sub(1) / 2 + j
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_and_reject() {
        let p = Patch::parse("0,0,0; 1,0,0; 0,2,0", "--from").unwrap();
        assert_eq!(p.area(), 2.0);
        assert_eq!(p.normal(), DVec3::Z);
        for (text, needle) in [
            ("0,0,0;1,0,0", "--from"),
            ("0,0;1,0,0;0,1,0", "--from.origin"),
            ("0,0,x;1,0,0;0,1,0", "--from.origin"),
            ("0,0,0;0,0,0;0,1,0", "--from.u"),
            ("0,0,0;1,0,0;2,0,0", "--from.v"),
            ("0,0,nan;1,0,0;0,1,0", "--from.origin"),
        ] {
            let e = Patch::parse(text, "--from").unwrap_err().to_string();
            assert!(e.starts_with(needle), "{text}: {e}");
        }
    }

    #[test]
    fn subdivision_tiles_the_patch_and_element_at_inverts_it() {
        for shape in [Shape::Parallelogram, Shape::Triangle] {
            let p = Patch {
                origin: DVec3::new(1.0, 2.0, 3.0),
                u: DVec3::new(2.0, 0.5, 0.0),
                v: DVec3::new(-0.3, 1.0, 0.2),
                shape,
            };
            for n in [1, 2, 3, 5] {
                let e = p.subdivide(n);
                assert_eq!(e.len(), (n * n) as usize);
                let total: f64 = e.iter().map(Patch::area).sum();
                assert!((total - p.area()).abs() < 1e-12 * p.area());
                for (k, el) in e.iter().enumerate() {
                    assert!((el.normal() - p.normal()).length() < 1e-12);
                    let (a, b) = p.parameters(el.centroid()).unwrap();
                    assert_eq!(p.element_at(n, a, b), k, "{shape:?} n={n} k={k}");
                }
            }
        }
    }

    #[test]
    fn triangle_sampling_stays_inside() {
        let t = Patch::triangle(DVec3::ZERO, DVec3::X, DVec3::Y);
        let mut rng = crate::sample::Rng::new(3);
        let mut mean = DVec3::ZERO;
        for _ in 0..20000 {
            let q = t.sample(rng.next_f64(), rng.next_f64());
            let (a, b) = t.parameters(q).unwrap();
            assert!(t.contains_parameters(a, b));
            mean += q / 20000.0;
        }
        // A uniform density has the centroid as its mean.
        assert!((mean - t.centroid()).length() < 0.01, "{mean}");
    }
}
