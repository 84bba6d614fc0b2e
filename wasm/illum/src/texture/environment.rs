//! Environment (reflection) mapping: "defined over surface of an enclosing universe (sphere,
//! cube, cylinder)". A pixel's area is projected onto the surface and reflected onto the map:
//! the lookup direction is the reflection `R = 2(N·V)N − V` of the direction `V` towards the
//! viewer about the normal `N`.
//!
//! Three parametrizations of the directions, each with its inverse (texel → direction) so a map
//! can be built from any environment function:
//! - **sphere map**: the picture of a mirrored ball seen along −z (OpenGL's convention):
//!   `m = 2√(R_x² + R_y² + (R_z + 1)²)`, `s = R_x/m + ½`, `t = ½ − R_y/m` (rows grow downwards).
//!   The whole sphere of directions fits in the disc; `R = −z` is the singular rim. `m` is
//!   computed from all three components, not as the equal `2√(2(1 + R_z))` of a unit R, which
//!   cancels to nothing near the rim.
//! - **cube map**: six faces, the face of the largest |component| (ties: x before y before z),
//!   `s, t` from the other two over it, as in OpenGL's table. Bilinear within a face, clamped at
//!   the face's edges.
//! - **latitude-longitude** (the "cylinder"): `s = φ/2π` with `φ = atan2(y, x)`, `t = θ/π` with
//!   `θ = atan2(√(x² + y²), z)` from +z — atan2 rather than `cos⁻¹ z`, which loses half its
//!   digits at the poles (see [`super::cylinder`]).
//!
//! Directions are in the map's frame (z up for the latitude-longitude map and the procedural
//! environments). A zero or non-finite lookup direction reads the map at +z.

use super::sampling::bilinear;
use super::texels::{check_texture_size, Texture, Wrap};
use crate::error::{check_range, Error};
use glam::{DVec2, DVec3, Vec3};
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// `R = 2(N·V)N − V` with `N` and `V` normalized first. Degenerate input: a zero `N` gives
/// `−V` (no mirror), a zero `V` gives zero. For `V ⟂ N` (grazing) `R = −V`; `V = N` gives `N`.
pub fn reflect(n: DVec3, v: DVec3) -> DVec3 {
    let n = n.normalize_or_zero();
    let v = v.normalize_or_zero();
    2.0 * n.dot(v) * n - v
}

/// [`reflect`] in f32, for per-pixel use.
pub fn reflect_f32(n: Vec3, v: Vec3) -> Vec3 {
    let n = n.normalize_or_zero();
    let v = v.normalize_or_zero();
    2.0 * n.dot(v) * n - v
}

/// A usable lookup direction: unit length, or +z for a zero or non-finite one.
fn direction(d: DVec3) -> DVec3 {
    if d.is_finite() {
        d.try_normalize().unwrap_or(DVec3::Z)
    } else {
        DVec3::Z
    }
}

// ---------------------------------------------------------------------------------------------
// Sphere map

/// Texture coordinates of direction `r` in a sphere map (see the module comment). `r = −z`
/// exactly (the rim, every point of which shows that direction) gives `(1, ½)`.
pub fn sphere_map_st(r: DVec3) -> DVec2 {
    let r = direction(r);
    let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
    if m == 0.0 {
        return DVec2::new(1.0, 0.5);
    }
    DVec2::new(r.x / m + 0.5, 0.5 - r.y / m)
}

/// The direction a sphere-map point `(s, t)` shows: the ball's normal there is
/// `n = (a, b, √(1 − a² − b²))` with `(a, b) = (2s − 1, 1 − 2t)`, and the view direction +z
/// reflects to `2 n_z n − z`. Points outside the disc are pulled onto its rim.
pub fn sphere_map_direction(st: DVec2) -> DVec3 {
    let mut ab = DVec2::new(2.0 * st.x - 1.0, 1.0 - 2.0 * st.y);
    let len2 = ab.length_squared();
    if len2 > 1.0 {
        ab /= len2.sqrt();
    }
    let nz = (1.0 - ab.length_squared()).max(0.0).sqrt();
    let n = DVec3::new(ab.x, ab.y, nz);
    direction(2.0 * nz * n - DVec3::Z)
}

// ---------------------------------------------------------------------------------------------
// Cube map

/// The cube faces in OpenGL's order.
pub const FACES: [&str; 6] = ["+x", "-x", "+y", "-y", "+z", "-z"];

/// The face of `r` and its `(s, t)` in [0, 1]² (see the module comment).
pub fn cube_face_st(r: DVec3) -> (usize, DVec2) {
    let r = direction(r);
    let a = r.abs();
    let (face, sc, tc, ma) = if a.x >= a.y && a.x >= a.z {
        if r.x >= 0.0 {
            (0, -r.z, -r.y, a.x)
        } else {
            (1, r.z, -r.y, a.x)
        }
    } else if a.y >= a.z {
        if r.y >= 0.0 {
            (2, r.x, r.z, a.y)
        } else {
            (3, r.x, -r.z, a.y)
        }
    } else if r.z >= 0.0 {
        (4, r.x, -r.y, a.z)
    } else {
        (5, -r.x, -r.y, a.z)
    };
    (
        face,
        DVec2::new(0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)),
    )
}

/// The (unnormalized) direction of face `face` at face coordinates `(a, b) = (2s−1, 2t−1)`,
/// inverse of [`cube_face_st`].
pub fn cube_direction(face: usize, a: f64, b: f64) -> DVec3 {
    match face {
        0 => DVec3::new(1.0, -b, -a),
        1 => DVec3::new(-1.0, -b, a),
        2 => DVec3::new(a, 1.0, b),
        3 => DVec3::new(a, -1.0, -b),
        4 => DVec3::new(a, -b, 1.0),
        _ => DVec3::new(-a, -b, -1.0),
    }
}

/// The solid angle of the face rectangle `[a0, a1] × [b0, b1]` (face coordinates in [−1, 1]),
/// exactly: with `A(a, b) = atan2(a·b, √(a² + b² + 1))`,
/// `Ω = A(a1, b1) − A(a0, b1) − A(a1, b0) + A(a0, b0)`. A whole face is `4π/6`.
pub fn cube_solid_angle(a0: f64, a1: f64, b0: f64, b1: f64) -> f64 {
    let area = |a: f64, b: f64| (a * b).atan2((a * a + b * b + 1.0).sqrt());
    area(a1, b1) - area(a0, b1) - area(a1, b0) + area(a0, b0)
}

/// A cube map: six square faces of RGB radiance, level 0 first, then box-prefiltered levels
/// (each texel the average of 2 × 2 of the level above, down to 1 × 1) for blurred lookups.
#[derive(Debug, Clone, PartialEq)]
pub struct CubeMap {
    levels: Vec<[Texture<Vec3>; 6]>,
}

impl CubeMap {
    /// A cube map from six user images (in [`FACES`] order), square and of one size.
    pub fn from_faces(faces: [Texture<Vec3>; 6]) -> Result<CubeMap, Error> {
        let n = faces[0].width();
        for (k, f) in faces.iter().enumerate() {
            if f.width() != n || f.height() != n {
                return Err(Error::param(
                    format!("faces[{k}]"),
                    format!(
                        "must be square and {n} × {n} like face 0, got {} × {}",
                        f.width(),
                        f.height()
                    ),
                ));
            }
        }
        Ok(CubeMap::with_levels(faces))
    }

    /// A cube map of `size × size` texels per face sampling `radiance` at each texel centre's
    /// direction.
    pub fn from_fn(size: u32, mut radiance: impl FnMut(DVec3) -> Vec3) -> Result<CubeMap, Error> {
        check_texture_size(size, size)?;
        let mut faces = Vec::with_capacity(6);
        for face in 0..6 {
            faces.push(Texture::from_fn(size, size, |i, j| {
                let a = 2.0 * (i as f64 + 0.5) / size as f64 - 1.0;
                let b = 2.0 * (j as f64 + 0.5) / size as f64 - 1.0;
                radiance(cube_direction(face, a, b).normalize())
            })?);
        }
        let faces: [Texture<Vec3>; 6] = faces.try_into().expect("six faces");
        Ok(CubeMap::with_levels(faces))
    }

    fn with_levels(faces: [Texture<Vec3>; 6]) -> CubeMap {
        let mut levels = vec![faces];
        while levels.last().expect("level 0")[0].width() > 1 {
            let prev = levels.last().expect("level 0");
            let n = prev[0].width() / 2;
            let next = prev.clone().map(|f| {
                Texture::from_fn(n, n, |i, j| {
                    let (i, j) = (2 * i as usize, 2 * j as usize);
                    (f.get(i, j) + f.get(i + 1, j) + f.get(i, j + 1) + f.get(i + 1, j + 1)) * 0.25
                })
                .expect("a smaller level")
            });
            levels.push(next);
        }
        CubeMap { levels }
    }

    /// The face side of level 0.
    pub fn size(&self) -> u32 {
        self.levels[0][0].width()
    }

    /// The levels, level 0 (full resolution) first. A face side that is not a power of two
    /// stops at the first odd side.
    pub fn levels(&self) -> &[[Texture<Vec3>; 6]] {
        &self.levels
    }

    /// The radiance towards `r` at level 0, bilinear within the face.
    pub fn lookup(&self, r: DVec3) -> Vec3 {
        self.lookup_at(0, r)
    }

    fn lookup_at(&self, level: usize, r: DVec3) -> Vec3 {
        let (face, st) = cube_face_st(r);
        let f = &self.levels[level.min(self.levels.len() - 1)][face];
        bilinear(
            f,
            Wrap::Clamp,
            DVec2::new(st.x * f.width() as f64, st.y * f.height() as f64),
        )
    }

    /// A blurred lookup at a continuous `level` (0 = sharp), blending the two box levels around
    /// it (the "environment mapping filtering" for less reflective surfaces). A level beyond the
    /// coarsest reads the coarsest; a negative or non-finite one reads level 0.
    pub fn lookup_blurred(&self, r: DVec3, level: f64) -> Vec3 {
        let last = (self.levels.len() - 1) as f64;
        let level = if level.is_finite() {
            level.clamp(0.0, last)
        } else {
            0.0
        };
        let k = level.floor();
        let f = (level - k) as f32;
        let fine = self.lookup_at(k as usize, r);
        if f == 0.0 {
            return fine;
        }
        fine * (1.0 - f) + self.lookup_at(k as usize + 1, r) * f
    }
}

// ---------------------------------------------------------------------------------------------
// Sphere and latitude-longitude maps over one texture

/// Which parametrization a [`DirectionMap`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Parametrization {
    Sphere,
    LatLong,
}

/// A sphere map or a latitude-longitude map: one RGB texture indexed by direction.
#[derive(Debug, Clone, PartialEq)]
pub struct DirectionMap {
    pub kind: Parametrization,
    pub texture: Texture<Vec3>,
}

/// `(s, t)` of `r` in a latitude-longitude map (see the module comment).
pub fn latlong_st(r: DVec3) -> DVec2 {
    let r = direction(r);
    let phi = r.y.atan2(r.x).rem_euclid(TAU);
    let theta = r.x.hypot(r.y).atan2(r.z);
    DVec2::new(phi / TAU, theta / PI)
}

/// The direction at `(s, t)` of a latitude-longitude map.
pub fn latlong_direction(st: DVec2) -> DVec3 {
    let (phi, theta) = (st.x * TAU, st.y.clamp(0.0, 1.0) * PI);
    DVec3::new(
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    )
}

impl DirectionMap {
    /// A map over a user image (e.g. a decoded Radiance HDR panorama). A latitude-longitude
    /// map needs at least 2 × 1 texels, a sphere map is best square (the ball's disc); any
    /// valid texture is accepted.
    pub fn new(kind: Parametrization, texture: Texture<Vec3>) -> Result<DirectionMap, Error> {
        if kind == Parametrization::LatLong && texture.width() < 2 {
            return Err(Error::param(
                "texture",
                "a latitude-longitude map needs at least 2 texels around",
            ));
        }
        Ok(DirectionMap { kind, texture })
    }

    /// A map of `width × height` texels sampling `radiance` at each texel centre's direction
    /// (sphere map texels outside the ball's disc show the rim direction).
    pub fn from_fn(
        kind: Parametrization,
        width: u32,
        height: u32,
        radiance: impl Fn(DVec3) -> Vec3,
    ) -> Result<DirectionMap, Error> {
        let texture = Texture::from_fn(width, height, |i, j| {
            let st = DVec2::new(
                (i as f64 + 0.5) / width as f64,
                (j as f64 + 0.5) / height as f64,
            );
            radiance(match kind {
                Parametrization::Sphere => sphere_map_direction(st),
                Parametrization::LatLong => latlong_direction(st),
            })
        })?;
        Ok(DirectionMap { kind, texture })
    }

    /// The radiance towards `r`, bilinear (repeating in s for the latitude-longitude map, whose
    /// left and right edges meet; clamped otherwise).
    pub fn lookup(&self, r: DVec3) -> Vec3 {
        let (st, wrap) = match self.kind {
            Parametrization::Sphere => (sphere_map_st(r), Wrap::Clamp),
            Parametrization::LatLong => (latlong_st(r), Wrap::Repeat),
        };
        let (w, h) = (self.texture.width() as f64, self.texture.height() as f64);
        let mut p = DVec2::new(st.x * w, st.y * h);
        if wrap == Wrap::Repeat {
            // Repeat across the s seam only; clamp at the poles.
            p.y = p.y.clamp(0.5, h - 0.5);
        }
        bilinear(&self.texture, wrap, p)
    }
}

// ---------------------------------------------------------------------------------------------
// Procedural environments

/// A sky: zenith to horizon gradient, a darker ground below the horizon, and a sun as a
/// Gaussian lobe in angle. Every term is analytic in the direction, so the experiments'
/// reference integrals over it converge fast.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Sky {
    pub zenith: [f32; 3],
    pub horizon: [f32; 3],
    pub ground: [f32; 3],
    /// Direction towards the sun (any non-zero length).
    pub sun_direction: [f64; 3],
    pub sun: [f32; 3],
    /// The sun lobe's angular width (standard deviation) in degrees, [0.5, 45].
    pub sun_width_deg: f64,
}

impl Default for Sky {
    fn default() -> Self {
        Sky {
            zenith: [0.25, 0.45, 0.9],
            horizon: [0.85, 0.9, 1.0],
            ground: [0.3, 0.25, 0.2],
            sun_direction: [0.5, 0.3, 0.6],
            sun: [6.0, 5.5, 4.5],
            sun_width_deg: 6.0,
        }
    }
}

/// A box room seen from its centre: coloured walls, a floor checkerboard, a bright window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Room {
    pub walls: [[f32; 3]; 4],
    pub floor: [[f32; 3]; 2],
    pub ceiling: [f32; 3],
    pub window: [f32; 3],
    /// Floor checks per unit (the room spans [−1, 1]³).
    pub checks: f64,
}

impl Default for Room {
    fn default() -> Self {
        Room {
            walls: [
                [0.8, 0.3, 0.25],
                [0.3, 0.7, 0.35],
                [0.3, 0.4, 0.8],
                [0.85, 0.8, 0.4],
            ],
            floor: [[0.9, 0.9, 0.9], [0.15, 0.15, 0.15]],
            ceiling: [0.95, 0.95, 0.9],
            window: [4.0, 4.0, 3.6],
            checks: 2.0,
        }
    }
}

/// A procedural environment.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Environment {
    Sky(Sky),
    Room(Room),
}

impl Environment {
    /// Checks the parameters, naming the field (`sky.sun_direction`).
    pub fn validate(&self) -> Result<(), Error> {
        let colour = |name: &str, c: [f32; 3]| -> Result<(), Error> {
            for (i, v) in c.iter().enumerate() {
                check_range(&format!("{name}[{i}]"), *v as f64, 0.0, 1e4)?;
            }
            Ok(())
        };
        match self {
            Environment::Sky(s) => {
                colour("sky.zenith", s.zenith)?;
                colour("sky.horizon", s.horizon)?;
                colour("sky.ground", s.ground)?;
                colour("sky.sun", s.sun)?;
                for (i, v) in s.sun_direction.iter().enumerate() {
                    check_range(&format!("sky.sun_direction[{i}]"), *v, -1e6, 1e6)?;
                }
                if DVec3::from(s.sun_direction).length_squared() == 0.0 {
                    return Err(Error::param("sky.sun_direction", "must not be zero"));
                }
                check_range("sky.sun_width_deg", s.sun_width_deg, 0.5, 45.0)
            }
            Environment::Room(r) => {
                for (k, w) in r.walls.iter().enumerate() {
                    colour(&format!("room.walls[{k}]"), *w)?;
                }
                colour("room.floor[0]", r.floor[0])?;
                colour("room.floor[1]", r.floor[1])?;
                colour("room.ceiling", r.ceiling)?;
                colour("room.window", r.window)?;
                check_range("room.checks", r.checks, 0.0, 1e3)
            }
        }
    }

    /// The radiance arriving from direction `d` (z up; zero or non-finite reads +z).
    pub fn radiance(&self, d: DVec3) -> DVec3 {
        let d = direction(d);
        let c = |v: [f32; 3]| Vec3::from(v).as_dvec3();
        match self {
            Environment::Sky(s) => {
                // Analytic in the direction (no kink at the horizon): the sky colour from
                // horizon to zenith linear in z, blended into the ground by a tanh step a few
                // degrees wide.
                let up = 0.5 * (1.0 + (6.0 * d.z).tanh());
                let sky = c(s.horizon) + (c(s.zenith) - c(s.horizon)) * (0.5 * (1.0 + d.z));
                let base = c(s.ground) + (sky - c(s.ground)) * up;
                let sun = DVec3::from(s.sun_direction).normalize();
                // Angle from the sun by atan2 of |d × sun| and d·sun (accurate near 0).
                let angle = d.cross(sun).length().atan2(d.dot(sun));
                let sigma = s.sun_width_deg.to_radians();
                base + c(s.sun) * (-0.5 * (angle / sigma).powi(2)).exp()
            }
            Environment::Room(r) => {
                // The room [−1, 1]³: the ray from the centre leaves through the face of its
                // largest component, at the point d / max|d_i|.
                let p = d / d.abs().max_element();
                let a = d.abs();
                if a.z >= a.x && a.z >= a.y {
                    if d.z > 0.0 {
                        c(r.ceiling)
                    } else {
                        let k = ((p.x + 1.0) * r.checks).floor() + ((p.y + 1.0) * r.checks).floor();
                        c(r.floor[(k as i64).rem_euclid(2) as usize])
                    }
                } else {
                    let wall = if a.x >= a.y {
                        if d.x > 0.0 {
                            0
                        } else {
                            1
                        }
                    } else if d.y > 0.0 {
                        2
                    } else {
                        3
                    };
                    // A window in the middle of wall 0 (+x).
                    if wall == 0 && p.y.abs() < 0.45 && p.z > -0.1 && p.z < 0.6 {
                        c(r.window)
                    } else {
                        c(r.walls[wall])
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflection_by_hand() {
        let n = DVec3::Z;
        assert!(
            (reflect(n, DVec3::new(1.0, 0.0, 1.0)) - DVec3::new(-1.0, 0.0, 1.0) / 2f64.sqrt())
                .length()
                < 1e-15
        );
        assert_eq!(reflect(n, DVec3::Z), DVec3::Z);
        assert_eq!(reflect(n, DVec3::X), -DVec3::X);
        assert_eq!(reflect(DVec3::ZERO, DVec3::X), -DVec3::X);
        assert_eq!(reflect(n, DVec3::ZERO), DVec3::ZERO);
    }

    #[test]
    fn cube_faces_by_hand() {
        assert_eq!(cube_face_st(DVec3::X), (0, DVec2::splat(0.5)));
        assert_eq!(cube_face_st(-DVec3::Z), (5, DVec2::splat(0.5)));
        assert_eq!(cube_face_st(DVec3::ZERO).0, 4);
        // Ties go to x, then y.
        assert_eq!(cube_face_st(DVec3::new(1.0, 1.0, 1.0)).0, 0);
        assert_eq!(cube_face_st(DVec3::new(0.0, -1.0, 1.0)).0, 3);
        let whole = cube_solid_angle(-1.0, 1.0, -1.0, 1.0);
        assert!((whole - 4.0 * PI / 6.0).abs() < 1e-15);
    }
}
