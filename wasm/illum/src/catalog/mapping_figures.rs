//! The figures of the mapping slides: single algorithms shown as several images of one
//! request (not banded) — the environment map itself, the five filters side by side with
//! their differences, facets against a texture, bump maps and their finite differences,
//! displacement against bump mapping, the solid texture on a slice. The figures of the
//! mapping chain (spaces, scanning, the cylinder) are in [`super::mapping_chain`].

use super::mapping::{draw, drawables, TexturedWork};
use super::mapping_presets::tiles;
use super::{Rendered, SceneEntry, Screen, Session};
use crate::error::Error;
use crate::geometry::Mesh;
use crate::image::{RgbaImage, Rows};
use crate::measure::compare::compare_frames;
use crate::raster::renderer::scene_lighting;
use crate::raster::surface_detail::{Detail, DetailWork, EnvironmentLayer};
use crate::raster::{Camera, Frame, Interpolation, Options, Renderer, Shading, Stats};
use crate::scene::detail::{
    key_of, BumpSpec, EnvironmentSpec, ImageSource, SceneMaterial, SolidSpec, TextureSpec,
};
use crate::scene::mapping::LightAngles;
use crate::scene::{Object, Scene};
use crate::shading::{Material, Rgb};
use crate::spec::{field, integer, list, number, object, Kind, Params};
use crate::texture::environment::{
    latlong_direction, latlong_st, sphere_map_direction, sphere_map_st,
};
use crate::texture::{Method, Texture};
use glam::{DVec2, DVec3, Vec3};
use serde::{Deserialize, Serialize};
use std::rc::Rc;

pub(super) fn scenes() -> Vec<SceneEntry> {
    let mut all = vec![
        SceneEntry::new::<EnvmapImage>(
            "envmap-image",
            "the environment map itself, unfolded (cube cross, sphere-map disc, latitude-longitude), at its blur",
            &["map"],
            false,
            envmap_image,
        ),
        SceneEntry::new::<TextureFilter>(
            "texture-filter",
            "a checkerboard plane seen at a tilt through each filter (nearest, bilinear, mip-map, summed-area table, exact), each with its difference from the exact area average",
            &["reference", "method", "difference", "…"],
            false,
            texture_filter,
        ),
        SceneEntry::new::<SurfaceDetail>(
            "surface-detail",
            "surface detail as polygon facets (one colour per facet) against one textured polygon",
            &["facets", "texture"],
            false,
            surface_detail,
        ),
        SceneEntry::new::<BumpMaps>(
            "bump-maps",
            "a bump map b(u, v) as a raster image and its finite differences b_u, b_v",
            &["b", "b_u", "b_v"],
            false,
            bump_maps,
        ),
        SceneEntry::new::<DisplacementCompare>(
            "displacement",
            "a sphere displaced by tessellation against the same sphere bump-mapped, seen from above, and where their outlines differ",
            &["bump", "displaced", "outline difference"],
            false,
            displacement,
        ),
        SceneEntry::new::<ProceduralSlice>(
            "procedural-slice",
            "a solid texture on the plane z = const, and the noise that disturbs it",
            &["slice", "noise"],
            false,
            procedural_slice,
        ),
    ];
    all.extend(super::mapping_chain::scenes());
    all
}

fn to_value(s: &impl Serialize) -> Result<serde_json::Value, Error> {
    serde_json::to_value(s).map_err(|e| Error::Invalid(e.to_string()))
}

/// The renderer's band as a frame (for the comparisons of [`crate::measure::compare`]).
fn frame_of(r: &Renderer, stats: Stats) -> Frame {
    Frame {
        width: r.width(),
        height: r.height(),
        rows: r.rows(),
        intensities: r.intensities().to_vec(),
        covered: (0..r.intensities().len())
            .map(|k| r.is_covered(k))
            .collect(),
        stats,
        skipped: Vec::new(),
    }
}

fn grey_image(w: u32, h: u32, v: impl Fn(u32, u32) -> f32) -> RgbaImage {
    let mut img = RgbaImage::new(w, h);
    for y in 0..h {
        for x in 0..w {
            img.set_grey(x, y, v(x, y));
        }
    }
    img
}

// ---------------------------------------------------------------------------------------------
// The environment map as a picture

/// The parameters of `envmap-image`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct EnvmapImage {
    pub environment: EnvironmentSpec,
}

impl Params for EnvmapImage {
    fn spec() -> Kind {
        object(vec![field("environment", EnvironmentSpec::spec())])
    }
    fn check(&self) -> Result<(), Error> {
        self.environment.check("environment")
    }
}

/// The walls of the unfolded cube, left to right as seen from inside (each wall's outward
/// direction and its right-hand neighbour's), then the ceiling above and the floor below the
/// second wall: the cross
/// ```text
///        +z
///   −x   +y   +x   −y
///        −z
/// ```
const WALLS: [DVec3; 4] = [DVec3::NEG_X, DVec3::Y, DVec3::X, DVec3::NEG_Y];

/// Where the parts of an environment map sit in a `w × h` picture of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapLayout {
    pub kind: crate::scene::detail::MapKind,
    pub w: f64,
    pub h: f64,
}

impl MapLayout {
    /// Face side of the cube cross.
    fn face(&self) -> f64 {
        (self.w / 4.0).min(self.h / 3.0)
    }

    /// The cross's origin, centring it in the picture.
    fn origin(&self) -> DVec2 {
        let f = self.face();
        DVec2::new((self.w - 4.0 * f) / 2.0, (self.h - 3.0 * f) / 2.0)
    }

    /// The square the sphere-map disc fills.
    fn disc(&self) -> (DVec2, f64) {
        let s = self.w.min(self.h);
        (DVec2::new((self.w - s) / 2.0, (self.h - s) / 2.0), s)
    }

    /// The direction shown at picture point `p` (pixel units, y down), or `None` off the map.
    pub fn direction(&self, p: DVec2) -> Option<DVec3> {
        use crate::scene::detail::MapKind;
        match self.kind {
            MapKind::Latlong => Some(latlong_direction(DVec2::new(p.x / self.w, p.y / self.h))),
            MapKind::Sphere => {
                let (o, s) = self.disc();
                let st = (p - o) / s;
                let ab = DVec2::new(2.0 * st.x - 1.0, 1.0 - 2.0 * st.y);
                (ab.length_squared() <= 1.0).then(|| sphere_map_direction(st))
            }
            MapKind::Cube => {
                let f = self.face();
                let q = (p - self.origin()) / f;
                let (col, row) = (q.x.floor(), q.y.floor());
                let (a, b) = (2.0 * (q.x - col) - 1.0, 1.0 - 2.0 * (q.y - row));
                match (row as i64, col as i64) {
                    (1, c @ 0..=3) => {
                        let out = WALLS[c as usize];
                        let right = out.cross(DVec3::Z);
                        Some(out + a * right + b * DVec3::Z)
                    }
                    (0, 1) => Some(DVec3::new(a, -b, 1.0)),
                    (2, 1) => Some(DVec3::new(a, b, -1.0)),
                    _ => None,
                }
            }
        }
    }

    /// The picture point that shows direction `d` (the inverse of [`MapLayout::direction`]).
    pub fn position(&self, d: DVec3) -> DVec2 {
        use crate::scene::detail::MapKind;
        let d = d.try_normalize().unwrap_or(DVec3::Z);
        match self.kind {
            MapKind::Latlong => latlong_st(d) * DVec2::new(self.w, self.h),
            MapKind::Sphere => {
                let (o, s) = self.disc();
                o + sphere_map_st(d) * s
            }
            MapKind::Cube => {
                let f = self.face();
                let o = self.origin();
                let at = |col: f64, row: f64, a: f64, b: f64| {
                    o + DVec2::new((col + 0.5 * (a + 1.0)) * f, (row + 0.5 * (1.0 - b)) * f)
                };
                let m = d.abs();
                if m.z >= m.x && m.z >= m.y {
                    let (a, b) = (d.x / m.z, d.y / m.z);
                    if d.z > 0.0 {
                        at(1.0, 0.0, a, -b)
                    } else {
                        at(1.0, 2.0, a, b)
                    }
                } else {
                    let c = WALLS
                        .iter()
                        .position(|w| w.dot(d) >= m.x.max(m.y) - 1e-12)
                        .unwrap_or(0);
                    let out = WALLS[c];
                    let right = out.cross(DVec3::Z);
                    let depth = out.dot(d);
                    at(c as f64, 1.0, right.dot(d) / depth, d.z / depth)
                }
            }
        }
    }
}

fn envmap_image(session: &mut Session, p: EnvmapImage, screen: &Screen) -> Result<Rendered, Error> {
    let env: Rc<EnvironmentLayer> = session
        .cached(&key_of("environment", &p.environment), || {
            p.environment.build("environment")
        })?;
    let (w, h) = (screen.width, screen.height);
    let layout = MapLayout {
        kind: p.environment.map,
        w: w as f64,
        h: h as f64,
    };
    let mut img = RgbaImage::new(w, h);
    for y in 0..h {
        for x in 0..w {
            let c = match layout.direction(DVec2::new(x as f64 + 0.5, y as f64 + 0.5)) {
                Some(d) => env.lookup(d.as_vec3(), env.blur).to_array(),
                None => [0.12, 0.12, 0.14],
            };
            img.set_rgb(x, y, c);
        }
    }
    #[derive(Serialize)]
    struct Stats {
        map: crate::scene::detail::MapKind,
        size: u32,
        blur: f64,
        prefilter: Option<u32>,
    }
    Ok(Rendered {
        images: vec![img],
        stats: to_value(&Stats {
            map: p.environment.map,
            size: p.environment.size,
            blur: p.environment.blur,
            prefilter: p.environment.prefilter,
        })?,
    })
}

// ---------------------------------------------------------------------------------------------
// The five filters on a tilted checkerboard

/// The parameters of `texture-filter`: a `size²` checkerboard (squares of `check` texels,
/// repeated `repeat` times across) on a plane seen at `tilt_deg` from its normal, through the
/// approximate filters `methods`; the exact reference is always drawn (the first image), each
/// method then with its difference from it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct TextureFilter {
    pub tilt_deg: f64,
    pub size: u32,
    pub check: u32,
    pub repeat: f64,
    pub methods: Vec<Method>,
    /// A difference of `1/gain` shows at full colour.
    pub gain: f64,
    /// Whether to draw the exact reference and the differences from it. Off, a frame while a
    /// control is dragged: the filtered pictures alone, unless the reference of this view is
    /// already kept (then everything, as with it on).
    pub exact: bool,
}

impl Default for TextureFilter {
    fn default() -> Self {
        TextureFilter {
            tilt_deg: 72.0,
            size: 512,
            check: 4,
            repeat: 4.0,
            methods: crate::texture::filter::MEASURED.to_vec(),
            gain: 2.0,
            exact: true,
        }
    }
}

impl Params for TextureFilter {
    fn spec() -> Kind {
        object(vec![
            field("tilt_deg", number(0.0, 85.0)),
            field("size", integer(8, 2048)),
            field("check", integer(1, 512)),
            field("repeat", number(0.25, 64.0)),
            field(
                "methods",
                list(
                    crate::spec::choice(&["nearest", "bilinear", "mipmap", "sat", "reference"]),
                    5,
                ),
            ),
            field("gain", number(0.0, 1000.0)),
            field("exact", Kind::Boolean),
        ])
    }
    fn check(&self) -> Result<(), Error> {
        if self.methods.is_empty() {
            return Err(Error::param(
                "methods",
                "give one to four filters (the reference is always shown)",
            ));
        }
        if self.check > self.size {
            return Err(Error::param(
                "check",
                format!("must be at most size = {}", self.size),
            ));
        }
        Ok(())
    }
}

/// One filter's numbers in [`FilterCompareStats`].
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct FilterMethodStats {
    pub method: Method,
    /// Against the exact area average, over the covered pixels (none without the reference).
    pub rmse: Option<f64>,
    pub ms: f64,
    pub work: DetailWork,
    /// Mip levels (of those built) this frame never read.
    pub levels_never_sampled: Option<u32>,
}

/// What `texture-filter` did.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct FilterCompareStats {
    /// Whether the exact reference (first picture) and the differences are in the images:
    /// then they are `[exact, m₀, m₀ − exact, m₁, …]`, else the filtered `[m₀, m₁, …]` alone.
    pub exact: bool,
    /// The time the reference took when it was made (it is kept per view).
    pub reference_ms: Option<f64>,
    pub covered_pixels: u64,
    pub methods: Vec<FilterMethodStats>,
    /// The minification at the picture's centre: `ρ = max(|dx|, |dy|)` of its footprint in
    /// texels per pixel (the knob of the filters' error curves).
    pub centre_minification: Option<f64>,
}

/// The plane of `texture-filter`: a 16 × 16 square at z = 0 (one quad: the footprints come
/// from the perspective-correct derivatives, not from tessellation), and a camera 1.6 above
/// its near edge looking `tilt` away from straight down.
fn filter_scene(p: &TextureFilter, method: Method) -> (Scene, Mesh) {
    let mut m: SceneMaterial = Material {
        ka: Rgb::grey(1.0),
        kd: Rgb::grey(0.0),
        ks: Rgb::grey(0.0),
        ..Material::default()
    }
    .into();
    m.texture = Some(TextureSpec {
        image: ImageSource::Checker {
            size: p.size,
            check: p.check,
        },
        filter: method,
        m_t: tiles(p.repeat, p.repeat),
        ..TextureSpec::default()
    });
    let t = p.tilt_deg.to_radians();
    let eye = DVec3::new(0.0, -7.5, 2.0);
    let look = eye + DVec3::new(0.0, t.sin(), -t.cos());
    let mut s = Scene {
        camera: Camera {
            position: eye.to_array(),
            look_at: look.to_array(),
            up: [0.0, 0.0, 1.0],
            fov_deg: 50.0,
            near: 0.01,
        },
        ambient: Rgb::grey(1.0),
        lights: Vec::new(),
        objects: vec![Object::Plane {
            point: [0.0; 3],
            normal: [0.0, 0.0, 1.0],
            size: 8.0,
            tessellation: 1,
            material: "checker".into(),
        }],
        ..Scene::default()
    };
    s.materials.insert("checker".into(), m);
    let mut mesh = crate::texture::displacement::grid(1, 16.0).expect("a valid grid");
    mesh.positions
        .iter_mut()
        .for_each(|q| *q -= Vec3::new(8.0, 8.0, 0.0));
    (s, mesh)
}

/// The frontmost fragment at pixel `(x, y)` of the filter plane (a band of that one row), and
/// the plane's texture (with `method`).
pub(super) fn filter_probe(
    session: &mut Session,
    p: &TextureFilter,
    method: Method,
    (width, height): (u32, u32),
    (x, y): (u32, u32),
) -> Result<(Option<crate::raster::texturing::Probed>, TextureSpec), Error> {
    let (scene, mesh) = filter_scene(p, method);
    let spec = scene.materials["checker"]
        .texture
        .clone()
        .unwrap_or_default();
    if x >= width || y >= height {
        return Ok((None, spec));
    }
    let mut skipped = Vec::new();
    let objects = drawables(
        session,
        &scene,
        vec![(Rc::new(mesh), String::new())],
        &mut skipped,
    )?;
    let mut r = Renderer::new(
        width,
        height,
        Rows {
            begin: y,
            end: y + 1,
        },
    )?;
    let mut probe = crate::raster::texturing::Probe { x, hit: None };
    draw(
        &mut r,
        &scene,
        &objects,
        Shading::Phong,
        &Options::default(),
        Interpolation::Perspective,
        None,
        Some(&mut probe),
    )?;
    Ok((probe.hit, spec))
}

/// Renders the filter plane with one method: the frame, the time and the work.
fn filter_frame(
    session: &mut Session,
    p: &TextureFilter,
    method: Method,
    screen: &Screen,
) -> Result<(Frame, f64, DetailWork), Error> {
    let (scene, mesh) = filter_scene(p, method);
    let mut skipped = Vec::new();
    let objects = drawables(
        session,
        &scene,
        vec![(Rc::new(mesh), String::new())],
        &mut skipped,
    )?;
    let mut r = Renderer::new(screen.width, screen.height, Rows::all(screen.height))?;
    let t0 = session.now();
    let (work, _) = draw(
        &mut r,
        &scene,
        &objects,
        Shading::Phong,
        &Options::default(),
        Interpolation::Perspective,
        None,
        None,
    )?;
    let ms = (session.now() - t0) * 1e3;
    Ok((frame_of(&r, work.raster), ms, work.detail))
}

fn texture_filter(
    session: &mut Session,
    p: TextureFilter,
    screen: &Screen,
) -> Result<Rendered, Error> {
    // The exact reference costs the most and depends only on the view and the texture: kept
    // (with the time it took when it was made).
    let view = TextureFilter {
        methods: Vec::new(),
        gain: 0.0,
        exact: true,
        ..p.clone()
    };
    let key = format!(
        "filter-reference:{}x{}:{}",
        screen.width,
        screen.height,
        key_of("p", &view)
    );
    let reference: Option<Rc<(Frame, f64)>> = match session.peek(&key) {
        Some(r) => Some(r),
        None if p.exact => {
            let (f, ms, _) = filter_frame(session, &p, Method::Reference, screen)?;
            Some(session.cached(&key, || Ok((f, ms)))?)
        }
        None => None,
    };
    let mut images: Vec<RgbaImage> = reference.iter().map(|r| r.0.to_image()).collect();
    let mut methods = Vec::new();
    let mut covered = reference
        .as_ref()
        .map(|r| r.0.covered.iter().filter(|&&c| c).count() as u64);
    for &method in &p.methods {
        let (f, ms, work) = filter_frame(session, &p, method, screen)?;
        // The pyramid of a size × size texture has ⌊log₂ size⌋ + 1 levels.
        let levels = (method == Method::Mipmap).then(|| {
            let built = (p.size as f64).log2().floor() as usize + 1;
            work.mip_level_reads[..built.min(work.mip_level_reads.len())]
                .iter()
                .filter(|&&n| n == 0)
                .count() as u32
        });
        let rmse = match &reference {
            Some(r) => {
                let c = compare_frames(f, r.0.clone());
                images.push(c.frame.to_image());
                images.push(c.difference_image(p.gain as f32));
                Some(c.rmse)
            }
            None => {
                covered.get_or_insert(f.covered.iter().filter(|&&c| c).count() as u64);
                images.push(f.to_image());
                None
            }
        };
        methods.push(FilterMethodStats {
            method,
            rmse,
            ms,
            work,
            levels_never_sampled: levels,
        });
    }
    let centre = (screen.width / 2, screen.height / 2);
    let centre_minification =
        super::mapping_probes::footprint_at(session, &p, (screen.width, screen.height), centre)?
            .map(|(_, fp, _)| fp.size());
    Ok(Rendered {
        images,
        stats: to_value(&FilterCompareStats {
            exact: reference.is_some(),
            reference_ms: reference.as_ref().map(|r| r.1),
            covered_pixels: covered.unwrap_or(0),
            methods,
            centre_minification,
        })?,
    })
}

// ---------------------------------------------------------------------------------------------
// Facets against a texture

/// The parameters of `surface-detail`: a square of `checks × checks` squares, seen at
/// `tilt_deg`, once as that many polygon facets with a colour each and once as one polygon
/// with a checkerboard texture.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct SurfaceDetail {
    pub checks: u32,
    pub tilt_deg: f64,
    pub light: LightAngles,
}

impl Default for SurfaceDetail {
    fn default() -> Self {
        SurfaceDetail {
            checks: 8,
            tilt_deg: 55.0,
            light: LightAngles::new(-40.0, 52.0),
        }
    }
}

impl Params for SurfaceDetail {
    fn spec() -> Kind {
        object(vec![
            field("checks", integer(1, 256)),
            field("tilt_deg", number(0.0, 80.0)),
            field("light", LightAngles::spec()),
        ])
    }
}

/// One side of [`SurfaceStats`].
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SideStats {
    pub triangles: u64,
    pub vertices: u64,
    pub ms: f64,
    pub work: TexturedWork,
}

#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SurfaceStats {
    pub facets: SideStats,
    pub texture: SideStats,
}

fn surface_detail(
    session: &mut Session,
    p: SurfaceDetail,
    screen: &Screen,
) -> Result<Rendered, Error> {
    let n = p.checks;
    let t = p.tilt_deg.to_radians();
    let d = 6.0;
    let camera = Camera {
        position: [0.0, -d * t.sin(), d * t.cos()],
        look_at: [0.0, 0.0, 0.0],
        up: [0.0, 0.0, 1.0],
        fov_deg: 40.0,
        near: 0.01,
    };
    let material = Material {
        ka: Rgb::grey(0.2),
        kd: Rgb::grey(0.8),
        ks: Rgb::grey(0.3),
        ns: 30.0,
        ..Material::default()
    };
    let scene = Scene {
        camera,
        lights: vec![crate::light::Light::Directional {
            direction: p.light.direction(),
            intensity: Rgb::grey(1.0),
        }],
        ..Scene::default()
    };
    let (lighting, _) = scene_lighting(&Scene {
        objects: vec![Object::Plane {
            point: [0.0; 3],
            normal: [0.0, 0.0, 1.0],
            size: 2.0,
            tessellation: 1,
            material: "default".into(),
        }],
        materials: [("default".to_string(), material.into())].into(),
        ..scene.clone()
    });
    let coefficients = material.coefficients::<Vec3>();
    let colours = [Vec3::new(0.15, 0.15, 0.18), Vec3::new(0.95, 0.92, 0.85)];
    let side = |session: &mut Session, facets: bool| -> Result<(RgbaImage, SideStats), Error> {
        let mut mesh = crate::texture::displacement::grid(if facets { n } else { 1 }, 4.0)?;
        mesh.positions
            .iter_mut()
            .for_each(|q| *q -= Vec3::new(2.0, 2.0, 0.0));
        let facet_colours: Vec<Vec3> = (0..mesh.triangles.len())
            .map(|k| {
                let quad = k as u32 / 2;
                colours[((quad % n + quad / n) % 2) as usize]
            })
            .collect();
        let texture = session.cached(&format!("surface-detail-texture:{n}"), || {
            TextureSpec {
                image: ImageSource::Checker {
                    size: 8 * n,
                    check: 8,
                },
                filter: Method::Mipmap,
                colours: Some([Rgb([0.15, 0.15, 0.18]), Rgb([0.95, 0.92, 0.85])]),
                ..TextureSpec::default()
            }
            .build("texture")
        })?;
        let detail = Detail {
            texture: (!facets).then_some(texture.as_ref()),
            facets: facets.then_some(facet_colours.as_slice()),
            ..Detail::default()
        };
        let mut r = Renderer::new(screen.width, screen.height, Rows::all(screen.height))?;
        let mut work = TexturedWork::default();
        let t0 = session.now();
        work.raster = r.draw_textured(
            &mesh,
            &coefficients,
            &detail,
            &scene.camera,
            &lighting,
            &Options::default(),
            Interpolation::Perspective,
            &mut work.detail,
            None,
        )?;
        let ms = (session.now() - t0) * 1e3;
        Ok((
            r.to_image(),
            SideStats {
                triangles: mesh.triangles.len() as u64,
                vertices: mesh.positions.len() as u64,
                ms,
                work,
            },
        ))
    };
    let (fi, fs) = side(session, true)?;
    let (ti, ts) = side(session, false)?;
    Ok(Rendered {
        images: vec![fi, ti],
        stats: to_value(&SurfaceStats {
            facets: fs,
            texture: ts,
        })?,
    })
}

// ---------------------------------------------------------------------------------------------
// A bump map and its finite differences

/// The parameters of `bump-maps`: the bump map to show (one tile of it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct BumpMaps {
    pub bump: BumpSpec,
}

impl Params for BumpMaps {
    fn spec() -> Kind {
        object(vec![field("bump", BumpSpec::spec())])
    }
}

/// The ranges of the three maps.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct BumpMapStats {
    pub width: u32,
    pub height: u32,
    /// `[min, max]` of `b` (surface units) and of `b_u`, `b_v` (per unit of texture space).
    pub b: [f32; 2],
    pub b_u: [f32; 2],
    pub b_v: [f32; 2],
}

fn bump_maps(session: &mut Session, p: BumpMaps, screen: &Screen) -> Result<Rendered, Error> {
    let layer = session.cached(&key_of("bump", &p.bump), || p.bump.build("bump"))?;
    let map = &layer.map;
    let (w, h) = (screen.width, screen.height);
    let at =
        |x: u32, y: u32| glam::Vec2::new((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32);
    let mut b = Vec::with_capacity((w * h) as usize);
    let mut d = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            b.push(map.height(at(x, y)));
            d.push(map.gradient(at(x, y)));
        }
    }
    let range = |v: &mut dyn Iterator<Item = f32>| {
        v.fold([f32::INFINITY, f32::NEG_INFINITY], |[lo, hi], x| {
            [lo.min(x), hi.max(x)]
        })
    };
    let rb = range(&mut b.iter().copied());
    let ru = range(&mut d.iter().map(|g| g.0));
    let rv = range(&mut d.iter().map(|g| g.1));
    let span = |r: [f32; 2]| (r[1] - r[0]).max(1e-12);
    let slope = ru[0]
        .abs()
        .max(ru[1].abs())
        .max(rv[0].abs())
        .max(rv[1].abs())
        .max(1e-12);
    let images = vec![
        grey_image(w, h, |x, y| (b[(y * w + x) as usize] - rb[0]) / span(rb)),
        grey_image(w, h, |x, y| 0.5 + 0.5 * d[(y * w + x) as usize].0 / slope),
        grey_image(w, h, |x, y| 0.5 + 0.5 * d[(y * w + x) as usize].1 / slope),
    ];
    let t = map.texture();
    Ok(Rendered {
        images,
        stats: to_value(&BumpMapStats {
            width: t.width(),
            height: t.height(),
            b: rb,
            b_u: ru,
            b_v: rv,
        })?,
    })
}

// ---------------------------------------------------------------------------------------------
// Displacement against bump mapping

/// The parameters of `displacement`: the displaced sphere's tessellation (slices; stacks =
/// slices/2) and the light.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct DisplacementCompare {
    pub slices: u32,
    pub light: LightAngles,
}

impl Default for DisplacementCompare {
    fn default() -> Self {
        DisplacementCompare {
            slices: 48,
            light: LightAngles::new(-50.0, 55.0),
        }
    }
}

impl Params for DisplacementCompare {
    fn spec() -> Kind {
        object(vec![
            field("slices", integer(8, 512)),
            field("light", LightAngles::spec()),
        ])
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct DisplacementStats {
    pub bump: SideStats,
    pub displaced: SideStats,
    /// Pixels covered by one of the two outlines only.
    pub outline_pixels: u64,
    /// RMSE of the displaced mesh's outline against the exact displaced outline (720
    /// directions), and of the bump-mapped sphere's (its circle: `A/√2`).
    pub outline_rmse: f64,
    pub bump_outline_rmse: f64,
}

fn displacement(
    session: &mut Session,
    p: DisplacementCompare,
    screen: &Screen,
) -> Result<Rendered, Error> {
    use crate::texture::displacement as disp;
    let camera = Camera {
        position: [0.0, -0.35, 4.2],
        look_at: [0.0; 3],
        up: [0.0, 1.0, 0.0],
        fov_deg: 38.0,
        near: 0.01,
    };
    let scene = Scene {
        camera,
        lights: vec![crate::light::Light::Directional {
            direction: p.light.direction(),
            intensity: Rgb::grey(1.0),
        }],
        objects: vec![Object::Sphere {
            center: [0.0; 3],
            radius: 1.15,
            material: "default".into(),
            tessellation: 8,
            normals: Default::default(),
        }],
        ..Scene::default()
    };
    let (lighting, _) = scene_lighting(&scene);
    let material = Material {
        ka: Rgb::grey(0.15),
        kd: Rgb([0.85, 0.55, 0.2]),
        ks: Rgb::grey(0.3),
        ns: 30.0,
        ..Material::default()
    }
    .coefficients::<Vec3>();
    let slices = p.slices;
    let displaced = session.cached(&format!("displaced-sphere:{slices}"), || {
        disp::experiment_mesh(slices, &mut Default::default())
    })?;
    let smooth = session.cached("displacement-bump-sphere", || {
        crate::geometry::uv_sphere(Vec3::ZERO, 1.0, 128, 64)
    })?;
    let bump = session.cached("displacement-bump-map", || {
        let t = Texture::from_fn(1024, 512, |i, j| {
            disp::experiment_height(glam::Vec2::new(
                (i as f32 + 0.5) / 1024.0,
                (j as f32 + 0.5) / 512.0,
            ))
        })?;
        Ok(crate::raster::surface_detail::BumpLayer {
            map: crate::texture::BumpMap::new(t, 1.0, crate::texture::Wrap::Repeat)?,
            st_of_uv: Default::default(),
            repairs: Default::default(),
            horizon: None,
        })
    })?;
    let draw_one = |mesh: &Mesh, detail: Detail| -> Result<(Renderer, SideStats), Error> {
        let mut r = Renderer::new(screen.width, screen.height, Rows::all(screen.height))?;
        let mut work = TexturedWork::default();
        let t0 = session.now();
        work.raster = r.draw_textured(
            mesh,
            &material,
            &detail,
            &camera,
            &lighting,
            &Options::default(),
            Interpolation::Perspective,
            &mut work.detail,
            None,
        )?;
        let ms = (session.now() - t0) * 1e3;
        let stats = SideStats {
            triangles: mesh.triangles.len() as u64,
            vertices: mesh.positions.len() as u64,
            ms,
            work,
        };
        Ok((r, stats))
    };
    let (rb, sb) = draw_one(
        &smooth,
        Detail {
            bump: Some(bump.as_ref()),
            ..Detail::default()
        },
    )?;
    let (rd, sd) = draw_one(&displaced, Detail::default())?;
    let (w, h) = (screen.width, screen.height);
    let mut diff = RgbaImage::new(w, h);
    let mut outline_pixels = 0;
    for k in 0..(w * h) as usize {
        let (a, b) = (rd.is_covered(k), rb.is_covered(k));
        let c = match (a, b) {
            (true, false) => [1.0, 0.35, 0.25],
            (false, true) => [0.3, 0.5, 1.0],
            (true, true) => [0.22, 0.22, 0.25],
            _ => [0.0; 3],
        };
        if a != b {
            outline_pixels += 1;
        }
        diff.set_rgb(k as u32 % w, k as u32 / w, c);
    }
    let exact = disp::exact_outline(disp::OUTLINE_SAMPLES);
    let got = disp::silhouette_radii(&displaced, disp::OUTLINE_SAMPLES);
    let rmse = crate::measure::Metric::Rmse.error(&got, &exact);
    Ok(Rendered {
        images: vec![rb.to_image(), rd.to_image(), diff],
        stats: to_value(&DisplacementStats {
            bump: sb,
            displaced: sd,
            outline_pixels,
            outline_rmse: rmse,
            bump_outline_rmse: disp::EXPERIMENT_AMPLITUDE / 2f64.sqrt(),
        })?,
    })
}

// ---------------------------------------------------------------------------------------------
// A solid texture on a slice

/// The parameters of `procedural-slice`: the solid texture on the plane `z` over
/// `[−extent, extent]²` (object space, before the texture's scale).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct ProceduralSlice {
    pub solid: SolidSpec,
    pub z: f64,
    pub extent: f64,
}

impl Default for ProceduralSlice {
    fn default() -> Self {
        ProceduralSlice {
            solid: SolidSpec::default(),
            z: 0.3,
            extent: 1.2,
        }
    }
}

impl Params for ProceduralSlice {
    fn spec() -> Kind {
        object(vec![
            field("solid", SolidSpec::spec()),
            field("z", number(-100.0, 100.0)),
            field("extent", crate::spec::positive(100.0)),
        ])
    }
}

fn procedural_slice(
    session: &mut Session,
    p: ProceduralSlice,
    screen: &Screen,
) -> Result<Rendered, Error> {
    let solid = session.cached(&key_of("solid", &p.solid), || p.solid.build("solid"))?;
    let (w, h) = (screen.width, screen.height);
    let point = |x: u32, y: u32| {
        let e = p.extent;
        DVec3::new(
            -e + 2.0 * e * (x as f64 + 0.5) / w as f64,
            e - 2.0 * e * (y as f64 + 0.5) / h as f64,
            p.z,
        )
    };
    let mut slice = RgbaImage::new(w, h);
    let mut noise = RgbaImage::new(w, h);
    for y in 0..h {
        for x in 0..w {
            let q = point(x, y) * solid.scale;
            slice.set_rgb(x, y, (solid.tint * solid.texture.eval(q)).to_array());
            let n = solid.texture.noise().fractal(q * 2.0, 4, 2.0, 0.5);
            noise.set_grey(x, y, (0.5 + 0.5 * n) as f32);
        }
    }
    Ok(Rendered {
        images: vec![slice, noise],
        stats: to_value(&serde_json::json!({"width": w, "height": h}))?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn session() -> Session {
        Session::new(Box::new(crate::measure::InstantClock::new()))
    }

    /// The quick frame draws the four filters alone; once the view's exact average is kept, a
    /// quick request gets everything, with the same numbers as the full frame.
    #[test]
    fn the_quick_frame_leaves_the_reference_out_until_it_is_kept() {
        let mut s = session();
        let screen = Screen::new(48, 48);
        let quick = TextureFilter {
            exact: false,
            ..TextureFilter::default()
        };
        let q = texture_filter(&mut s, quick.clone(), &screen).unwrap();
        assert_eq!(q.images.len(), 4);
        assert_eq!(q.stats["exact"], false);
        assert!(q.stats["methods"][0]["rmse"].is_null());
        assert!(q.stats["covered_pixels"].as_u64().unwrap() > 100);
        let full = texture_filter(&mut s, TextureFilter::default(), &screen).unwrap();
        assert_eq!(full.images.len(), 9);
        assert!(full.stats["methods"][0]["rmse"].as_f64().unwrap() > 0.0);
        // The nearest picture of the quick frame is the full frame's.
        assert_eq!(q.images[0].pixels, full.images[1].pixels);
        let again = texture_filter(&mut s, quick, &screen).unwrap();
        assert_eq!(again.images.len(), 9);
        assert_eq!(
            again.stats["methods"][2]["rmse"],
            full.stats["methods"][2]["rmse"]
        );
    }

    /// The ringed minification is the footprint's ρ at the picture's centre: for the plane
    /// seen straight down it is the texels per pixel of the view, which a steeper tilt raises.
    #[test]
    fn the_centre_minification_grows_with_the_tilt() {
        let mut s = session();
        let screen = Screen::new(48, 48);
        let at = |s: &mut Session, tilt: f64| {
            let p = TextureFilter {
                tilt_deg: tilt,
                exact: false,
                ..TextureFilter::default()
            };
            let r = texture_filter(s, p, &screen).unwrap();
            r.stats["centre_minification"].as_f64().unwrap()
        };
        // Straight down from 2 above the plane through a 50° field of view: the 48 pixels
        // span 2·2·tan 25° of the plane, which carries 512·4/16 texels per unit.
        let down = at(&mut s, 0.0);
        let texels_per_unit = 512.0 * 4.0 / 16.0;
        let want = 2.0 * 2.0 * 25f64.to_radians().tan() / 48.0 * texels_per_unit;
        assert!((down - want).abs() < 0.02 * want, "{down} vs {want}");
        assert!(at(&mut s, 60.0) > 2.0 * down);
    }
}
