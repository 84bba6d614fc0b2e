//! General quadrics `xᵀ Q x = 0` with `x = (x, y, z, 1)` and `Q` a symmetric 4×4 matrix, or
//! in the ten coefficients `A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0`
//! (slide 62: "parametric ray equation inserted into surface definition").
//!
//! Inserting the ray `x(t) = o + t·d` (homogeneous `o = (P_0, 1)`, `d = (u, 0)`) gives the
//! quadratic `a t² + b t + c` with `a = dᵀQd`, `b = 2 dᵀQo`, `c = oᵀQo`, solved by the stable
//! form of [`super::quadratic`]. When the ray is parallel to an asymptotic direction (along a
//! cylinder's axis, a cone's generator, a paraboloid's axis) `a` vanishes exactly and the
//! linear root `−c/b` is the one intersection.
//!
//! The coefficient `c = oᵀQo` is the value of `Q` at the ray's origin and carries the rounding of
//! terms as large as `|Q|·|P_0|²`: for an origin far from the quadric compared with its size the
//! near root loses digits in proportion (the sphere's stable form has the same limit in its
//! `|ΔP|² − r²`); [`Quadric::refine`] takes the hit point back onto the surface afterwards.
//!
//! The *solid* of a quadric is `Q(x) ≤ 0` (inside the ellipsoid, the cylinder, the double cone,
//! the paraboloid's bowl, the one-sheet hyperboloid's waist, the two-sheet hyperboloid's bowls);
//! the normal `∇Q = 2·(Q x)_{xyz}` points out of it. Unbounded quadrics can be clipped to a box:
//! as a surface ([`Quadric::intersect`]) only the part inside the box counts, as a CSG solid the
//! box also closes it with flat caps.

use super::aabb::Aabb;
use super::hit::Hit;
use super::quadratic::{solve_quadratic, QuadraticRoots};
use super::ray::Ray64;
use crate::error::Error;
use glam::{DAffine3, DMat3, DMat4, DVec3, DVec4};
use serde::Serialize;

/// A quadric surface with an optional clipping box.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quadric {
    /// The symmetric matrix `Q`.
    pub q: DMat4,
    /// Only the part inside this box is the surface (and, in CSG, the box caps the solid).
    pub clip: Option<Aabb>,
}

/// Where the line is inside the solid `Q ≤ 0`: up to two intervals, ascending; `±∞` marks an
/// unbounded end.
pub type Intervals = Vec<[f64; 2]>;

impl Quadric {
    /// The quadric of a 4×4 matrix (rows as given). Only the symmetric part `(M + Mᵀ)/2` enters
    /// `xᵀ M x`, so that is what is kept. A non-finite entry or the zero matrix is an error
    /// naming `q`.
    pub fn from_matrix(m: [[f64; 4]; 4]) -> Result<Quadric, Error> {
        let m = DMat4::from_cols_array_2d(&m).transpose();
        let q = (m + m.transpose()) * 0.5;
        Quadric::checked(q, "q")
    }

    /// The quadric `A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0` from
    /// `[A, B, C, D, E, F, G, H, I, J]`. Errors name `coefficients`.
    pub fn from_coefficients(k: [f64; 10]) -> Result<Quadric, Error> {
        let [a, b, c, d, e, f, g, h, i, j] = k;
        let q = DMat4::from_cols(
            DVec4::new(a, d / 2.0, e / 2.0, g / 2.0),
            DVec4::new(d / 2.0, b, f / 2.0, h / 2.0),
            DVec4::new(e / 2.0, f / 2.0, c, i / 2.0),
            DVec4::new(g / 2.0, h / 2.0, i / 2.0, j),
        );
        Quadric::checked(q, "coefficients")
    }

    fn checked(q: DMat4, field: &str) -> Result<Quadric, Error> {
        if !q.is_finite() {
            return Err(Error::param(field, "must be finite"));
        }
        if q.to_cols_array().iter().all(|&x| x == 0.0) {
            return Err(Error::param(field, "must not all be zero"));
        }
        Ok(Quadric { q, clip: None })
    }

    /// The ten coefficients `[A, …, J]`.
    pub fn coefficients(&self) -> [f64; 10] {
        let q = &self.q;
        [
            q.x_axis.x,
            q.y_axis.y,
            q.z_axis.z,
            2.0 * q.y_axis.x,
            2.0 * q.z_axis.x,
            2.0 * q.z_axis.y,
            2.0 * q.w_axis.x,
            2.0 * q.w_axis.y,
            2.0 * q.w_axis.z,
            q.w_axis.w,
        ]
    }

    /// The ellipsoid `Σ ((x − c)/r)² = 1` with semi-axes `radii` along x, y, z.
    pub fn ellipsoid(center: DVec3, radii: DVec3) -> Result<Quadric, Error> {
        positive("radii", radii)?;
        let k = DVec3::ONE / (radii * radii);
        Quadric::from_coefficients([k.x, k.y, k.z, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0])?
            .translated(center)
    }

    /// The infinite circular cylinder `(x − c_x)² + (y − c_y)² = r²` around the z axis through
    /// `center`.
    pub fn cylinder(center: DVec3, radius: f64) -> Result<Quadric, Error> {
        positive("radius", DVec3::splat(radius))?;
        Quadric::from_coefficients([
            1.0,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            -radius * radius,
        ])?
        .translated(center)
    }

    /// The double cone `x² + y² = k² z²` (relative to `apex`, opening along ±z) with slope
    /// `k = tan(half-angle)`.
    pub fn cone(apex: DVec3, slope: f64) -> Result<Quadric, Error> {
        positive("slope", DVec3::splat(slope))?;
        Quadric::from_coefficients([1.0, 1.0, -slope * slope, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])?
            .translated(apex)
    }

    /// The paraboloid `x² + y² = a·z` (relative to `vertex`), opening towards +z for `a > 0`.
    pub fn paraboloid(vertex: DVec3, a: f64) -> Result<Quadric, Error> {
        if !(a.is_finite() && a != 0.0) {
            return Err(Error::param("a", "must be finite and non-zero"));
        }
        Quadric::from_coefficients([1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -a, 0.0])?
            .translated(vertex)
    }

    /// The hyperboloid of one sheet `(x/a)² + (y/b)² − (z/c)² = 1` around `center`.
    pub fn hyperboloid_one_sheet(center: DVec3, radii: DVec3) -> Result<Quadric, Error> {
        Quadric::hyperboloid(center, radii, -1.0)
    }

    /// The hyperboloid of two sheets `(x/a)² + (y/b)² − (z/c)² = −1` around `center`.
    pub fn hyperboloid_two_sheets(center: DVec3, radii: DVec3) -> Result<Quadric, Error> {
        Quadric::hyperboloid(center, radii, 1.0)
    }

    fn hyperboloid(center: DVec3, radii: DVec3, j: f64) -> Result<Quadric, Error> {
        positive("radii", radii)?;
        let k = DVec3::ONE / (radii * radii);
        Quadric::from_coefficients([k.x, k.y, -k.z, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, j])?
            .translated(center)
    }

    /// The same quadric with its surface moved by `offset`.
    pub fn translated(&self, offset: DVec3) -> Result<Quadric, Error> {
        if !offset.is_finite() {
            return Err(Error::param("center", "must be finite"));
        }
        self.transformed(DAffine3::from_translation(offset))
    }

    /// The quadric carried by the affine map `m` (points `p ↦ m(p)`): `Q' = M⁻ᵀ Q M⁻¹`. A
    /// singular or non-finite map is an error naming `transform`. The clip box, if any, is
    /// dropped unless `m` is a pure translation (a moved box is no longer axis-aligned in
    /// general); set a new one with [`Quadric::clipped`].
    pub fn transformed(&self, m: DAffine3) -> Result<Quadric, Error> {
        let det = m.matrix3.determinant();
        if !(det.is_finite() && det != 0.0 && m.translation.is_finite()) {
            return Err(Error::param("transform", "must be finite and invertible"));
        }
        let inv = DMat4::from(m.inverse());
        let q = inv.transpose() * self.q * inv;
        let clip = match self.clip {
            Some(b) if m.matrix3 == DMat3::IDENTITY => Some(Aabb {
                min: b.min + m.translation,
                max: b.max + m.translation,
            }),
            _ => None,
        };
        Ok(Quadric { q, clip })
    }

    /// The same quadric restricted to `clip`.
    pub fn clipped(self, clip: Aabb) -> Quadric {
        Quadric {
            clip: Some(clip),
            ..self
        }
    }

    /// `Q(p) = xᵀQx`: negative inside the solid, zero on the surface (finite for finite `p`
    /// short of overflow).
    pub fn value(&self, p: DVec3) -> f64 {
        let x = p.extend(1.0);
        x.dot(self.q * x)
    }

    /// `∇Q(p) = 2·(Q x)_{xyz}`, pointing out of the solid (zero at a cone's apex).
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        2.0 * (self.q * p.extend(1.0)).truncate()
    }

    /// `(a, b, c)` of the ray's quadratic `a t² + b t + c`.
    pub fn ray_coefficients(&self, ray: &Ray64) -> (f64, f64, f64) {
        let o = ray.origin.extend(1.0);
        let d = ray.direction.extend(0.0);
        let qo = self.q * o;
        (d.dot(self.q * d), 2.0 * d.dot(qo), o.dot(qo))
    }

    /// The nearest point of the surface (inside the clip box) in `(t_min, t_max)`, with the
    /// gradient normal (at a cone's apex, where it vanishes, the vector against the ray). A ray
    /// lying in the surface (`a = b = c = 0`) has no isolated hit and returns `None`.
    pub fn intersect(&self, ray: &Ray64, t_min: f64, t_max: f64) -> Option<Hit> {
        let (a, b, c) = self.ray_coefficients(ray);
        let roots = match solve_quadratic(a, b, c) {
            QuadraticRoots::Two(r) => r.to_vec(),
            QuadraticRoots::Linear(t) => vec![t],
            QuadraticRoots::None | QuadraticRoots::Everywhere => return None,
        };
        roots.into_iter().find_map(|t| {
            if !(t > t_min && t < t_max && t.is_finite()) {
                return None;
            }
            let p = self.refine(ray.at(t));
            if self.clip.is_some_and(|b| !b.contains(p)) {
                return None;
            }
            Some(Hit::at_point(ray, t, p, self.gradient(p), 0, None))
        })
    }

    /// One Newton step from `p` along the gradient towards `Q = 0`, which takes the rounding
    /// of `P_0 + t·u` off the point (a point accurate to ulps of its own magnitude, see
    /// [`super::offset_origin`]). Returns `p` where the gradient vanishes or the step is not
    /// finite.
    pub fn refine(&self, p: DVec3) -> DVec3 {
        let g = self.gradient(p);
        let g2 = g.length_squared();
        let step = g * (self.value(p) / g2);
        if g2 > 0.0 && step.is_finite() {
            p - step
        } else {
            p
        }
    }

    /// The parts of the line `P_0 + t·u` inside the solid `Q ≤ 0`, ignoring the clip box (see
    /// the module comment). From the sign of `a`: `a > 0` is inside between the roots, `a < 0`
    /// outside them; `a = 0` gives a half-line. Zero-length parts (a tangent) are dropped, and a
    /// line lying in the surface counts as outside: both are boundary without interior.
    pub fn intervals(&self, ray: &Ray64) -> Intervals {
        let (a, b, c) = self.ray_coefficients(ray);
        let inf = f64::INFINITY;
        match solve_quadratic(a, b, c) {
            QuadraticRoots::Two([t0, t1]) => {
                if a > 0.0 {
                    if t0 < t1 {
                        vec![[t0, t1]]
                    } else {
                        vec![]
                    }
                } else if t0 < t1 {
                    vec![[-inf, t0], [t1, inf]]
                } else {
                    vec![[-inf, inf]]
                }
            }
            QuadraticRoots::Linear(t) => {
                if b > 0.0 {
                    vec![[-inf, t]]
                } else {
                    vec![[t, inf]]
                }
            }
            QuadraticRoots::None => {
                // No sign change along the line: the sign of Q at one point decides (a when the
                // quadratic is genuine, c when it is constant).
                let sign = if a != 0.0 { a } else { c };
                if sign < 0.0 {
                    vec![[-inf, inf]]
                } else {
                    vec![]
                }
            }
            QuadraticRoots::Everywhere => vec![],
        }
    }

    /// Whether `p` lies in the solid `Q ≤ 0` (and in the clip box, if any).
    pub fn contains(&self, p: DVec3) -> bool {
        self.value(p) <= 0.0 && self.clip.is_none_or(|b| b.contains(p))
    }

    /// A box containing the surface: the clip box, intersected with the exact box of an
    /// ellipsoid (from the dual quadric `Q⁻¹`: the plane `x = s` touches where
    /// `Q*₀₀ − 2s·Q*₀₃ + s²·Q*₃₃ = 0`); [`Aabb::EVERYTHING`] for an unclipped unbounded quadric.
    pub fn bounds(&self) -> Aabb {
        let natural = self.ellipsoid_bounds().unwrap_or(Aabb::EVERYTHING);
        match self.clip {
            Some(c) => c.intersection(&natural),
            None => natural,
        }
    }

    fn ellipsoid_bounds(&self) -> Option<Aabb> {
        let a = DMat3::from_mat4(self.q);
        // Bounded solid ⇔ the quadratic part is positive definite (leading minors > 0).
        let m1 = a.x_axis.x;
        let m2 = a.x_axis.x * a.y_axis.y - a.x_axis.y * a.y_axis.x;
        if !(m1 > 0.0 && m2 > 0.0 && a.determinant() > 0.0) {
            return None;
        }
        let d = self.q.inverse();
        if !d.is_finite() {
            return None;
        }
        let mut min = DVec3::ZERO;
        let mut max = DVec3::ZERO;
        for axis in 0..3 {
            let (daa, dan, dnn) = (d.col(axis)[axis], d.col(3)[axis], d.col(3)[3]);
            let disc = dan * dan - daa * dnn;
            if disc.is_nan() || disc < 0.0 || dnn == 0.0 {
                return Some(Aabb::EMPTY);
            }
            let (s0, s1) = ((dan - disc.sqrt()) / dnn, (dan + disc.sqrt()) / dnn);
            let pad = 1e-12 * (s0.abs() + s1.abs());
            min[axis] = s0.min(s1) - pad;
            max[axis] = s0.max(s1) + pad;
        }
        Some(Aabb { min, max })
    }
}

fn positive(field: &str, v: DVec3) -> Result<(), Error> {
    if v.is_finite() && v.cmpgt(DVec3::ZERO).all() {
        Ok(())
    } else {
        Err(Error::param(field, "must be > 0 and finite"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_round_trip_and_matrix_is_symmetrised() {
        let k = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0];
        let q = Quadric::from_coefficients(k).unwrap();
        assert_eq!(q.coefficients(), k);
        let m = Quadric::from_matrix([
            [1.0, 4.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, -1.0],
        ])
        .unwrap();
        // x² + y² + z² + 4xy − 1.
        assert_eq!(m.coefficients()[3], 4.0);
        assert!(Quadric::from_coefficients([0.0; 10]).is_err());
        assert!(Quadric::ellipsoid(DVec3::ZERO, DVec3::new(1.0, 0.0, 1.0)).is_err());
    }

    #[test]
    fn ellipsoid_box_is_exact() {
        let e = Quadric::ellipsoid(DVec3::new(1.0, 2.0, 3.0), DVec3::new(1.0, 2.0, 3.0)).unwrap();
        let b = e.bounds();
        assert!((b.min - DVec3::ZERO).length() < 1e-9, "{b:?}");
        assert!((b.max - DVec3::new(2.0, 4.0, 6.0)).length() < 1e-9, "{b:?}");
        let c = Quadric::cylinder(DVec3::ZERO, 1.0).unwrap();
        assert_eq!(c.bounds(), Aabb::EVERYTHING);
    }
}
