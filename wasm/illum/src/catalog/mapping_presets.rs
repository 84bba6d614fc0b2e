//! The presets of the mapping scene: each example of the slides as one object, material and
//! view (the defaults of `envmap`, `bump-strawberry`, `multitexture-dirt`, …).

use super::mapping::MappingScene;
use crate::scene::detail::{
    BumpSpec, EnvironmentSpec, ImageSource, Layer, SceneMaterial, SolidSpec, TextureSpec,
};
use crate::scene::mapping::{LightAngles, MappingObject, Orbit};
use crate::shading::{Material, Rgb};
use crate::texture::{TextureSurface, Wrap};

fn material(ka: f64, kd: Rgb, ks: f64, ns: f64) -> SceneMaterial {
    Material {
        ka: Rgb::grey(ka),
        kd,
        ks: Rgb::grey(ks),
        ns,
        ..Material::default()
    }
    .into()
}

fn grey(v: f64) -> Rgb {
    Rgb::grey(v)
}

/// `M_T` that repeats the texture `ku` times along u and `kv` times along v: `u = s/ku`,
/// `v = t/kv`.
pub fn tiles(ku: f64, kv: f64) -> TextureSurface {
    TextureSurface {
        a_u: 1.0 / ku,
        b_v: 1.0 / kv,
        ..TextureSurface::default()
    }
}

fn orbit(azimuth_deg: f64, elevation_deg: f64, zoom: f64) -> Orbit {
    Orbit {
        azimuth_deg,
        elevation_deg,
        zoom,
        ..Orbit::default()
    }
}

fn scene(object: MappingObject, material: SceneMaterial) -> MappingScene {
    MappingScene {
        object,
        material,
        ..MappingScene::default()
    }
}

fn bricks(k: f64) -> TextureSpec {
    TextureSpec {
        image: ImageSource::Bricks { size: 256 },
        m_t: tiles(k, k),
        colours: Some([Rgb([0.62, 0.22, 0.14]), Rgb([0.86, 0.84, 0.8])]),
        ..TextureSpec::default()
    }
}

fn bump(image: ImageSource, scale: f64, m_t: TextureSurface) -> BumpSpec {
    BumpSpec {
        image,
        scale,
        m_t,
        ..BumpSpec::default()
    }
}

fn grid(cells: u32, line: f64) -> ImageSource {
    ImageSource::Grid {
        size: 256,
        cells,
        line,
    }
}

fn dimples(cells: u32, radius: f64) -> ImageSource {
    ImageSource::Dimples {
        size: 256,
        cells,
        radius,
        seed: 3,
    }
}

fn sky() -> EnvironmentSpec {
    EnvironmentSpec::default()
}

pub fn envmap() -> MappingScene {
    let mut m = material(0.02, grey(0.12), 0.3, 80.0);
    m.model.kr = grey(0.85);
    m.environment = Some(sky());
    MappingScene {
        light: LightAngles::new(120.0, 45.0),
        background: true,
        ..scene(MappingObject::Teapot, m)
    }
}

pub fn texture_samples() -> MappingScene {
    let mut m = material(0.2, grey(0.8), 0.2, 20.0);
    m.texture = Some(bricks(2.0));
    scene(MappingObject::Teapot, m)
}

pub fn solid() -> MappingScene {
    let mut m = material(0.25, grey(0.8), 0.15, 20.0);
    m.solid = Some(SolidSpec::default());
    MappingScene {
        orbit: orbit(140.0, 28.0, 1.0),
        light: LightAngles::new(-17.0, 53.0),
        ..scene(MappingObject::CutCube, m)
    }
}

fn bumped(
    object: MappingObject,
    kd: Rgb,
    b: BumpSpec,
    view: Orbit,
    light: LightAngles,
) -> MappingScene {
    let mut m = material(0.1, kd, 0.35, 40.0);
    m.bump = Some(b);
    MappingScene {
        orbit: view,
        light,
        ..scene(object, m)
    }
}

pub fn bump_grid() -> MappingScene {
    bumped(
        MappingObject::Plane,
        grey(0.75),
        bump(grid(8, 10.0), 0.05, tiles(2.0, 2.0)),
        orbit(15.0, 55.0, 1.0),
        LightAngles::new(-63.0, 46.0),
    )
}

pub fn bump_sphere() -> MappingScene {
    bumped(
        MappingObject::Sphere,
        grey(0.75),
        bump(grid(8, 12.0), 0.03, tiles(4.0, 2.0)),
        Orbit::default(),
        LightAngles::default(),
    )
}

pub fn bump_strawberry() -> MappingScene {
    let mut s = bumped(
        MappingObject::Sphere,
        Rgb([0.8, 0.08, 0.06]),
        bump(dimples(12, 0.3), 0.03, tiles(3.0, 1.5)),
        Orbit::default(),
        LightAngles::default(),
    );
    s.material.model.ks = grey(0.5);
    s.material.model.ns = 60.0;
    s
}

pub fn bump_coin() -> MappingScene {
    let mut b = bump(
        ImageSource::Coin { size: 256 },
        0.06,
        TextureSurface::default(),
    );
    b.wrap = Wrap::Clamp;
    let mut s = bumped(
        MappingObject::Plane,
        Rgb([0.85, 0.65, 0.25]),
        b,
        orbit(10.0, 60.0, 0.8),
        LightAngles::new(-55.0, 43.0),
    );
    s.material.model.ks = grey(0.6);
    s.material.model.ns = 50.0;
    s
}

pub fn bump_grazing() -> MappingScene {
    // Raised buttons: the pits of `dimples`, upside down.
    bumped(
        MappingObject::Plane,
        Rgb([0.85, 0.1, 0.1]),
        bump(dimples(6, 0.35), -0.08, tiles(2.0, 2.0)),
        orbit(0.0, 8.0, 0.8),
        LightAngles::new(-32.0, 32.0),
    )
}

pub fn bump_silhouette() -> MappingScene {
    let mut s = bumped(
        MappingObject::Sphere,
        Rgb([0.95, 0.5, 0.1]),
        bump(dimples(10, 0.35), 0.08, tiles(6.0, 3.0)),
        Orbit::default(),
        LightAngles::default(),
    );
    s.tessellation = Some(160);
    s
}

pub fn bump_shadows() -> MappingScene {
    bumped(
        MappingObject::Plane,
        grey(0.8),
        bump(grid(6, 12.0), 0.1, tiles(2.0, 2.0)),
        orbit(20.0, 45.0, 1.0),
        LightAngles::new(-90.0, 10.0),
    )
}

pub fn bump_back_side() -> MappingScene {
    bumped(
        MappingObject::Sphere,
        grey(0.8),
        bump(grid(8, 14.0), 0.06, tiles(4.0, 2.0)),
        orbit(0.0, 10.0, 1.0),
        LightAngles::new(121.0, 10.0),
    )
}

fn layered(
    object: MappingObject,
    texture: TextureSpec,
    layers: Vec<Layer>,
    view: Orbit,
) -> MappingScene {
    let mut m = material(0.25, grey(0.8), 0.2, 30.0);
    m.texture = Some(texture);
    m.layers = layers;
    MappingScene {
        orbit: view,
        ..scene(object, m)
    }
}

pub fn multi_dirt() -> MappingScene {
    layered(
        MappingObject::Cube,
        bricks(2.0),
        vec![Layer::Dirt {
            image: ImageSource::Noise {
                size: 256,
                scale: 6.0,
                octaves: 4,
                seed: 0,
            },
            amount: 0.7,
            m_t: TextureSurface::default(),
        }],
        orbit(30.0, 25.0, 1.0),
    )
}

pub fn multi_light_map() -> MappingScene {
    let checker = TextureSpec {
        image: ImageSource::Checker {
            size: 256,
            check: 32,
        },
        colours: Some([Rgb([0.35, 0.35, 0.4]), Rgb([0.9, 0.88, 0.8])]),
        ..TextureSpec::default()
    };
    layered(
        MappingObject::Plane,
        checker,
        vec![Layer::LightMap {
            image: ImageSource::Spots {
                size: 128,
                count: 5,
                seed: 0,
            },
            strength: 1.0,
            m_t: TextureSurface::default(),
        }],
        orbit(15.0, 50.0, 1.0),
    )
}

pub fn multi_bump() -> MappingScene {
    let mut s = layered(
        MappingObject::Teapot,
        bricks(2.0),
        Vec::new(),
        Orbit::default(),
    );
    // The mortar (1 in the image) sunk between the bricks.
    s.material.bump = Some(bump(
        ImageSource::Bricks { size: 256 },
        -0.015,
        tiles(2.0, 2.0),
    ));
    s
}

pub fn multi_annotations() -> MappingScene {
    // A stand-in "photo" (coloured noise) until one is uploaded.
    let photo = TextureSpec {
        image: ImageSource::Noise {
            size: 256,
            scale: 3.0,
            octaves: 5,
            seed: 7,
        },
        colours: Some([Rgb([0.1, 0.35, 0.15]), Rgb([0.55, 0.75, 0.95])]),
        ..TextureSpec::default()
    };
    let mut s = layered(
        MappingObject::Plane,
        photo,
        vec![Layer::Annotation {
            image: ImageSource::Text {
                size: 256,
                line_height: 16,
                seed: 0,
            },
            ink: Rgb([0.85, 0.05, 0.05]),
            m_t: TextureSurface::default(),
        }],
        orbit(0.0, 70.0, 0.85),
    );
    s.material.model.ks = grey(0.05);
    s
}

pub fn multi_bump_env_texture() -> MappingScene {
    let mut s = layered(
        MappingObject::Teapot,
        TextureSpec {
            image: ImageSource::Checker {
                size: 256,
                check: 32,
            },
            m_t: tiles(2.0, 2.0),
            colours: Some([Rgb([0.2, 0.3, 0.6]), Rgb([0.9, 0.85, 0.6])]),
            ..TextureSpec::default()
        },
        Vec::new(),
        Orbit::default(),
    );
    s.material.bump = Some(bump(dimples(8, 0.3), 0.01, tiles(2.0, 2.0)));
    s.material.model.kr = grey(0.35);
    s.material.environment = Some(sky());
    s.background = true;
    s.light = LightAngles::new(120.0, 45.0);
    s
}
