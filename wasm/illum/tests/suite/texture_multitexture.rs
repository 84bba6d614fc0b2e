//! Multitexturing: bump + environment + texture against its parts composed by hand, with the
//! reflection direction written out here and the skipped lookups counted.

use glam::{DVec2, DVec3, Vec2, Vec3};
use illum::texture::bump::BumpMap;
use illum::texture::environment::CubeMap;
use illum::texture::multitexture::{
    with_annotation, with_dirt, with_light_map, BumpEnvTexture, Fragment, MultiStats,
};
use illum::texture::{Footprint, Method, Prepared, Texture, Wrap};

fn setup(bump_slope: f32) -> (Prepared<Vec3>, BumpMap, CubeMap) {
    let tex =
        Texture::from_fn(8, 8, |i, j| Vec3::new(i as f32 / 8.0, j as f32 / 8.0, 0.5)).unwrap();
    let bump = BumpMap::new(
        Texture::from_fn(16, 16, |i, _| i as f32 / 16.0).unwrap(),
        bump_slope,
        Wrap::Repeat,
    )
    .unwrap();
    // An environment that is +x-ish red, +z-ish blue: the lookup direction shows in the colour.
    let env = CubeMap::from_fn(16, |d| {
        Vec3::new(d.x.max(0.0) as f32, 0.1, d.z.max(0.0) as f32)
    })
    .unwrap();
    (
        Prepared::new(tex, Wrap::Repeat, Method::Bilinear),
        bump,
        env,
    )
}

#[test]
fn flat_bump_gives_texture_times_diffuse_plus_mirror() {
    let (tex, bump, env) = setup(0.0);
    let m = BumpEnvTexture {
        texture: &tex,
        bump: &bump,
        environment: &env,
        k_a: 0.2,
        i_a: 1.0,
        k_d: 0.6,
        i_l: 1.0,
        k_r: 0.3,
    };
    let (pu, pv) = (Vec3::X, Vec3::Y);
    let v = Vec3::new(0.3, -0.2, 1.0).normalize();
    let l = Vec3::new(0.0, 0.6, 0.8);
    let uv = Vec2::new(0.3, 0.6);
    let fp = Footprint::square(DVec2::new(0.3 * 8.0, 0.6 * 8.0), 1.0);
    let mut stats = MultiStats::default();
    let frag = Fragment {
        uv,
        footprint: fp,
        p_u: pu,
        p_v: pv,
        v,
        l,
    };
    let c = m.shade(&frag, &mut stats);
    // By hand: N = z, N·L = 0.8, R = 2(N·V)N − V.
    let albedo = tex.sample(&fp, &mut Default::default());
    let n = DVec3::Z;
    let vd = v.as_dvec3();
    let r = 2.0 * n.dot(vd) * n - vd;
    let want = albedo * (0.2 + 0.6 * 0.8) + env.lookup(r) * 0.3;
    assert!((c - want).length() < 1e-6, "{c} vs {want}");
    assert_eq!((stats.texture_lookups, stats.environment_lookups), (1, 1));
}

#[test]
fn a_bump_moves_the_reflection_and_skipped_lookups_are_counted() {
    let (tex, bump, env) = setup(0.5);
    let m = BumpEnvTexture {
        texture: &tex,
        bump: &bump,
        environment: &env,
        k_a: 0.0,
        i_a: 1.0,
        k_d: 0.0,
        i_l: 1.0,
        k_r: 1.0,
    };
    let fp = Footprint::square(DVec2::splat(4.0), 1.0);
    let mut stats = MultiStats::default();
    let frag = Fragment {
        uv: Vec2::splat(0.5),
        footprint: fp,
        p_u: Vec3::X,
        p_v: Vec3::Y,
        v: Vec3::Z,
        l: Vec3::Z,
    };
    let c = m.shade(&frag, &mut stats);
    // b = 0.5·u (slope 0.5 per unit u): N' = (−0.5, 0, 1), so the viewer straight above sees
    // the environment towards R = 2(N'·V)N' − V = (−0.8, 0, 0.6): no red, blue 0.6.
    let np = DVec3::new(-0.5, 0.0, 1.0).normalize();
    let r = 2.0 * np.z * np - DVec3::Z;
    assert!((r - DVec3::new(-0.8, 0.0, 0.6)).length() < 1e-12);
    assert!((c - env.lookup(r)).length() < 1e-5, "{c}");
    assert_eq!(stats.texture_lookups, 0);
    assert_eq!(stats.skipped.count("texture lookup"), 1);
    let m = BumpEnvTexture {
        k_r: 0.0,
        k_d: 1.0,
        ..m
    };
    m.shade(&frag, &mut stats);
    assert_eq!(stats.skipped.count("environment lookup"), 1);
}

#[test]
fn layers_compose_in_order() {
    // Photo, then a light map, then dirt, then an annotation on top: each layer by hand.
    let photo = Vec3::new(0.9, 0.7, 0.5);
    let lit = with_light_map(photo, Vec3::new(0.5, 0.5, 1.0));
    let dirty = with_dirt(lit, 0.4, 0.5);
    let out = with_annotation(dirty, Vec3::ZERO, 0.25);
    let want = Vec3::new(0.45, 0.35, 0.5) * 0.8 * 0.75;
    assert!((out - want).length() < 1e-6, "{out}");
}
