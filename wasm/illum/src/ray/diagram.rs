//! The diagrams of slides 42–48 ("Shading: Diffuse Shading" to "Ray-Tracing: Transparency
//! Ray") as data, computed by the tracer itself: a side view of a small scene — a floor, an
//! opaque ball and a glass ball, all centred in the plane `y = 0`, so every ray of the diagram
//! stays in that plane — and one primary ray from the eye towards an aim point, traced by the
//! Whitted tracer with its tree recorded. Around each hit the diagram adds what the slides draw:
//! the unit vectors `N`, `V`, `L`, `H`, `R`, `T` with their angles, the shadow feeler
//! `P + s·(L − P)` with the ranges of `s` inside each object (the light counts only if none lies
//! in `0 < s < 1`), the local terms `k_a I_a`, `k_d (N·L)`, `k_s (H·N)^{n_s}`, and at a surface
//! the ray leaves glass through, the critical angle: incidence beyond it is totally reflected.
//!
//! Coordinates are `(x, z)` pairs of the diagram plane; a light and the eye are points of it.

use super::optics::{critical_angle, reflect, refract, Refraction};
use super::trace::{TraceOptions, Tracer};
use super::tree::RayNode;
use super::world::{Geometry, World};
use super::{Ray64, Sphere};
use crate::error::Error;
use crate::light::Light;
use crate::scene::{Object, Scene};
use crate::shading::{halfway, Material, Rgb};
use crate::spec::{choice, field, number, object, optional, Kind, Params};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Which slide the diagram is for (each has its own eye, aim and light to start from).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum DiagramSlide {
    #[default]
    Diffuse,
    Shadow,
    Shading,
    Reflection,
    ReflectionRay,
    Transparency,
    TransparencyRay,
}

/// The parameters of the diagram; absent points take the slide's own.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct DiagramRequest {
    pub slide: DiagramSlide,
    pub eye: Option<[f64; 2]>,
    pub aim: Option<[f64; 2]>,
    pub light: Option<[f64; 2]>,
    /// The glass ball's refractive index.
    pub eta: f64,
}

impl Default for DiagramRequest {
    fn default() -> Self {
        DiagramRequest {
            slide: DiagramSlide::Diffuse,
            eye: None,
            aim: None,
            light: None,
            eta: 1.5,
        }
    }
}

/// How far from the origin a diagram point may be.
pub const EXTENT: f64 = 10.0;

impl Params for DiagramRequest {
    fn spec() -> Kind {
        let p = || {
            optional(Kind::Vector {
                len: 2,
                min: -EXTENT,
                max: EXTENT,
                nonzero: false,
            })
        };
        object(vec![
            field(
                "slide",
                choice(&[
                    "diffuse",
                    "shadow",
                    "shading",
                    "reflection",
                    "reflection_ray",
                    "transparency",
                    "transparency_ray",
                ]),
            ),
            field("eye", p()),
            field("aim", p()),
            field("light", p()),
            field("eta", number(1.0, 3.0)),
        ])
    }
}

/// One object of the side view.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct DiagramShape {
    /// `floor`, `opaque` or `glass`.
    pub role: String,
    /// A circle's centre and radius, or for the floor its two ends and radius 0.
    pub centre: [f64; 2],
    pub radius: f64,
    pub ends: Option<[[f64; 2]; 2]>,
}

/// Where a feeler runs inside an object: `s` from `s_in` to `s_out` (clipped to `[0, 1]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct Occluded {
    pub object: u32,
    pub s_in: f64,
    pub s_out: f64,
}

/// What the slides draw at one hit of the tree.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct DiagramHit {
    /// The tree node whose ray hit here.
    pub node: u32,
    pub point: [f64; 2],
    /// Unit vectors: the normal facing the ray, towards the ray's origin, towards the light,
    /// halfway, the mirror direction `R = u − 2(u·N)N` and the transmitted `T` if any.
    pub n: [f64; 2],
    pub v: [f64; 2],
    pub l: [f64; 2],
    pub h: Option<[f64; 2]>,
    pub r: [f64; 2],
    pub t: Option<[f64; 2]>,
    /// Angle of incidence (between N and V), of reflection (N, R) and of refraction, degrees.
    pub theta_i: f64,
    pub theta_reflect: f64,
    pub theta_t: Option<f64>,
    /// The indices `η_i`, `η_r` at a transparent surface, its critical angle when the ray leaves
    /// the denser medium, and whether this ray is past it.
    pub eta: Option<[f64; 2]>,
    pub critical: Option<f64>,
    pub total_internal_reflection: bool,
    /// The shadow feeler to the light and where it runs inside objects; the light counts only
    /// if no range lies in `0 < s < 1`.
    pub feeler: [[f64; 2]; 2],
    pub occluded: Vec<Occluded>,
    pub light_visible: bool,
    /// The local terms (grey): `k_a I_a`, `k_d (N·L)`, `k_s (H·N)^{n_s}` (0 where shadowed),
    /// and the dot products they use.
    pub ambient: f64,
    pub diffuse: f64,
    pub specular: f64,
    pub n_dot_l: f64,
    pub h_dot_n: f64,
}

/// The diagram.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Diagram {
    pub slide: DiagramSlide,
    pub eye: [f64; 2],
    pub aim: [f64; 2],
    pub light: [f64; 2],
    pub shapes: Vec<DiagramShape>,
    /// The materials' coefficients of the glass ball, the opaque ball and the floor, in the
    /// order of `shapes`: `[k_a, k_d, k_s, n_s, k_r, k_t]`.
    pub coefficients: Vec<[f64; 6]>,
    pub tree: RayNode,
    pub hits: Vec<DiagramHit>,
    /// The box `[x_min, z_min, x_max, z_max]` worth showing.
    pub bounds: [f64; 4],
}

const GLASS: (f64, f64, f64) = (1.4, 1.3, 1.0);
const BALL: (f64, f64, f64) = (-1.3, 0.8, 0.8);

/// The slide's own eye, aim and light.
fn preset(slide: DiagramSlide) -> ([f64; 2], [f64; 2], [f64; 2]) {
    use DiagramSlide::*;
    match slide {
        Diffuse | Shading => ([-3.6, 3.2], [-1.5, 1.2], [0.8, 4.2]),
        Shadow => ([-3.8, 3.0], [-2.6, 0.0], [0.4, 4.2]),
        Reflection | ReflectionRay => ([-3.8, 1.2], [-1.6, 1.0], [-3.0, 4.2]),
        Transparency | TransparencyRay => ([-3.8, 1.9], [1.0, 1.5], [-2.0, 4.2]),
    }
}

fn xz(v: DVec3) -> [f64; 2] {
    [v.x, v.z]
}

fn p3(p: [f64; 2]) -> DVec3 {
    DVec3::new(p[0], 0.0, p[1])
}

/// The diagram's scene: a point light, the glass and the opaque ball, the floor.
pub fn scene(light: [f64; 2], eta: f64) -> Scene {
    let mut s = Scene {
        ambient: Rgb::grey(1.0),
        lights: vec![Light::Point {
            position: p3(light).to_array(),
            intensity: Rgb::grey(1.0),
            attenuation: Default::default(),
        }],
        objects: vec![
            Object::Sphere {
                center: [GLASS.0, 0.0, GLASS.1],
                radius: GLASS.2,
                material: "glass".into(),
                tessellation: 32,
                normals: Default::default(),
            },
            Object::Sphere {
                center: [BALL.0, 0.0, BALL.1],
                radius: BALL.2,
                material: "opaque".into(),
                tessellation: 32,
                normals: Default::default(),
            },
            Object::Plane {
                point: [0.0; 3],
                normal: [0.0, 0.0, 1.0],
                size: 12.0,
                tessellation: 1,
                material: "floor".into(),
            },
        ],
        ..Scene::default()
    };
    let m = |ka: f64, kd: f64, ks: f64, ns: f64, kr: f64, kt: f64| Material {
        ka: Rgb::grey(ka),
        kd: Rgb::grey(kd),
        ks: Rgb::grey(ks),
        ns,
        kr: Rgb::grey(kr),
        kt: Rgb::grey(kt),
        eta,
        ..Material::default()
    };
    s.materials
        .insert("glass".into(), m(0.05, 0.1, 0.6, 80.0, 0.15, 0.75).into());
    s.materials
        .insert("opaque".into(), m(0.1, 0.5, 0.4, 24.0, 0.4, 0.0).into());
    s.materials
        .insert("floor".into(), m(0.1, 0.7, 0.1, 8.0, 0.0, 0.0).into());
    s
}

/// The diagram for `r` (points outside the scene's reach are errors naming the field).
pub fn diagram(r: &DiagramRequest) -> Result<Diagram, Error> {
    crate::spec::validate(r)?;
    let (e0, a0, l0) = preset(r.slide);
    let (eye, aim, light) = (
        r.eye.unwrap_or(e0),
        r.aim.unwrap_or(a0),
        r.light.unwrap_or(l0),
    );
    let scene = scene(light, r.eta);
    let geometry = Geometry::from_scene(&scene)?;
    let world = World::of_scene(&geometry, &scene);
    let options = TraceOptions {
        max_depth: 4,
        ..TraceOptions::default()
    };
    let tracer = Tracer::new(&world, &scene, options);
    let ray = Ray64::new(p3(eye), p3(aim) - p3(eye))
        .map_err(|_| Error::param("aim", "must differ from eye"))?;
    let ray = Ray64 {
        origin: ray.origin,
        direction: ray.direction.normalize(),
    };
    let (tree, _) = tracer.tree_of_ray(&ray);
    let hits = tree
        .nodes()
        .into_iter()
        .filter_map(|node| hit_of(node, &scene, &geometry, p3(light)))
        .collect();
    let coefficients = ["glass", "opaque", "floor"]
        .iter()
        .map(|k| {
            let m = scene.material(k);
            [m.ka.0[0], m.kd.0[0], m.ks.0[0], m.ns, m.kr.0[0], m.kt.0[0]]
        })
        .collect();
    let circle = |role: &str, (x, z, r): (f64, f64, f64)| DiagramShape {
        role: role.into(),
        centre: [x, z],
        radius: r,
        ends: None,
    };
    Ok(Diagram {
        slide: r.slide,
        eye,
        aim,
        light,
        shapes: vec![
            circle("glass", GLASS),
            circle("opaque", BALL),
            DiagramShape {
                role: "floor".into(),
                centre: [0.0, 0.0],
                radius: 0.0,
                ends: Some([[-6.0, 0.0], [6.0, 0.0]]),
            },
        ],
        coefficients,
        tree,
        hits,
        bounds: [-4.5, -0.6, 4.5, 4.8],
    })
}

/// The slide's quantities at the hit of `node`.
fn hit_of(node: &RayNode, scene: &Scene, geometry: &Geometry, light: DVec3) -> Option<DiagramHit> {
    let h = node.hit.as_ref()?;
    let (p, n, u) = (
        DVec3::from(h.point),
        DVec3::from(h.normal),
        DVec3::from(node.direction),
    );
    let v = -u;
    let l = (light - p).normalize_or_zero();
    let hv = halfway(l, v);
    let r = reflect(u, n);
    let deg = |c: f64| c.clamp(-1.0, 1.0).acos().to_degrees();
    let (mut t, mut theta_t, mut tir, mut critical) = (None, None, false, None);
    if let Some([ei, er]) = h.eta {
        critical = critical_angle(ei, er).map(f64::to_degrees);
        match refract(u, n, ei, er) {
            Refraction::Transmitted { t: dir, cos_r, .. } => {
                t = Some(xz(dir));
                theta_t = Some(deg(cos_r));
            }
            Refraction::TotalInternalReflection { .. } => tir = true,
        }
    }
    // The feeler P + s·(L − P) and where it runs inside the objects.
    let d = light - p;
    let mut occluded = Vec::new();
    if let Ok(feeler) = Ray64::new(p, d) {
        for (k, o) in scene.objects.iter().enumerate() {
            let span = match o {
                Object::Sphere { center, radius, .. } => Sphere::new(DVec3::from(*center), *radius)
                    .ok()
                    .and_then(|s| s.interval(&feeler)),
                _ => geometry
                    .hit_object(k, &feeler, 1e-9, 1.0, &mut Default::default())
                    .map(|x| [x.t, x.t]),
            };
            if let Some([a, b]) = span {
                let (a, b) = (a.max(0.0), b.min(1.0));
                // The surface the point lies on touches s = 0: only what lies beyond counts.
                if b > 1e-9 && a <= b {
                    occluded.push(Occluded {
                        object: k as u32,
                        s_in: a,
                        s_out: b,
                    });
                }
            }
        }
    }
    let light_visible = occluded.is_empty();
    let m = scene.material_of(h.object as usize);
    let n_dot_l = n.dot(l);
    let h_dot_n = hv.map_or(0.0, |x| x.dot(n));
    let lit = light_visible && n_dot_l > 0.0;
    Some(DiagramHit {
        node: node.id,
        point: xz(p),
        n: xz(n),
        v: xz(v),
        l: xz(l),
        h: hv.map(xz),
        r: xz(r),
        t,
        theta_i: deg(n.dot(v)),
        theta_reflect: deg(n.dot(r)),
        theta_t,
        eta: h.eta,
        critical,
        total_internal_reflection: tir,
        feeler: [xz(p), xz(light)],
        occluded,
        light_visible,
        ambient: m.ka.0[0] * scene.ambient.0[0],
        diffuse: if lit { m.kd.0[0] * n_dot_l } else { 0.0 },
        specular: if lit {
            m.ks.0[0] * crate::shading::lobe(h_dot_n, m.ns)
        } else {
            0.0
        },
        n_dot_l,
        h_dot_n,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_slide_shows_what_it_is_about() {
        let d = |slide| {
            diagram(&DiagramRequest {
                slide,
                ..DiagramRequest::default()
            })
            .unwrap()
        };
        // Shadows: the feeler from the floor runs through the opaque ball.
        let s = d(DiagramSlide::Shadow);
        let first = &s.hits[0];
        assert_eq!(s.tree.hit.as_ref().unwrap().object, 2, "the floor");
        assert!(
            !first.light_visible
                && first
                    .occluded
                    .iter()
                    .any(|o| o.object == 1 && o.s_in > 0.0 && o.s_out < 1.0)
        );
        assert_eq!(first.diffuse, 0.0);
        // Reflection: R makes the same angle with N as V.
        let r = d(DiagramSlide::ReflectionRay);
        let h = &r.hits[0];
        assert!((h.theta_i - h.theta_reflect).abs() < 1e-9);
        assert_eq!(r.tree.children[0].kind, super::super::RayKind::Reflected);
        // Transparency: into the glass by Snell, out again.
        let t = d(DiagramSlide::TransparencyRay);
        let g = &t.hits[0];
        let [ei, er] = g.eta.unwrap();
        let s_i = g.theta_i.to_radians().sin() * ei;
        assert!((s_i - g.theta_t.unwrap().to_radians().sin() * er).abs() < 1e-12);
        assert!(
            t.hits.iter().any(|h| h.critical.is_some()),
            "a hit leaves the glass"
        );
        // Everything finite for a light inside the ball and an aim at the eye's height.
        let odd = diagram(&DiagramRequest {
            light: Some([-1.3, 0.8]),
            ..DiagramRequest::default()
        })
        .unwrap();
        assert!(odd.hits.iter().all(|h| h.diffuse.is_finite()));
        assert!(diagram(&DiagramRequest {
            eye: Some([0.0, 1.0]),
            aim: Some([0.0, 1.0]),
            ..DiagramRequest::default()
        })
        .is_err());
    }
}
