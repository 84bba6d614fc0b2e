//! `bump-horizon-compare`: the horizon map's bump shadows (Max 1988) against the march's over
//! the whole height field of a bump-shadow scene, for the light the picture is lit by, with the
//! cost of both (slide "Bump Mapping: Missing Bump Shadows").

use super::mapping_probes::{probe, BumpProbe};
use super::{Session, TraceEntry};
use crate::error::Error;
use crate::scene::detail::{key_of, ShadowMethod};
use crate::texture::horizon::{
    self, HorizonMap, ShadowComparison, HORIZON_STEPS, MAX_DIRECTIONS, MIN_DIRECTIONS,
};
use glam::{Vec2, Vec3};
use serde::Serialize;
use std::rc::Rc;

pub(super) fn traces() -> Vec<TraceEntry> {
    vec![TraceEntry::new::<BumpProbe, _>(
        "bump-horizon-compare",
        "query: the horizon map's bump shadows (k azimuths, from the scene's repairs) against the per-pixel march at every texel corner of the bump map, for the light as the height field sees it at a pixel; with the build and shading times",
        horizon_compare,
    )]
}

/// What `bump-horizon-compare` found.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct HorizonAnswer {
    /// Whether the pixel shows the bump-mapped surface (else nothing was compared).
    pub hit: bool,
    pub directions: u32,
    /// The light in height-field coordinates `(Δs, Δt, Δheight)`, and its elevation and
    /// azimuth there (where the horizon angles are measured: height against texture
    /// coordinates, not the scene's angles).
    pub light_st: Option<[f32; 3]>,
    pub elevation_deg: Option<f64>,
    pub azimuth_deg: Option<f64>,
    pub comparison: Option<ShadowComparison>,
    /// Building the horizon map (once per height field and k), shading every comparison point
    /// from it, and marching every point.
    pub build_ms: f64,
    pub horizon_ms: f64,
    pub march_ms: f64,
    /// Why nothing was compared, when nothing was.
    pub message: Option<String>,
}

/// The parameters are `bump-probe`'s: a bump-mapped scene (its
/// `material.bump.repairs.horizon_directions` is k) and the pixel whose tangent frame turns the
/// scene's light into height-field coordinates.
fn horizon_compare(session: &mut Session, p: BumpProbe) -> Result<HorizonAnswer, Error> {
    let mut scene = p.scene.0.clone();
    let Some(bump) = scene.material.bump.as_mut() else {
        return Ok(miss(0, "the scene has no bump map"));
    };
    let k = bump.repairs.horizon_directions;
    if !(MIN_DIRECTIONS..=MAX_DIRECTIONS).contains(&k) {
        return Err(Error::param(
            "scene.material.bump.repairs.horizon_directions",
            format!("must be {MIN_DIRECTIONS} to {MAX_DIRECTIONS}"),
        ));
    }
    // The probe marches (it only needs the light as the repair sees it): no map is built there.
    bump.repairs.bump_shadows = true;
    bump.repairs.shadow_method = ShadowMethod::March;
    let spec = bump.clone();
    let Some(hit) = probe(session, &scene, p.width, p.height, p.x, p.y)? else {
        return Ok(miss(k, "the pixel is off the picture"));
    };
    let Some(light) = hit.normals.and_then(|n| n.light_st).map(Vec3::from) else {
        return Ok(miss(
            k,
            "the pixel shows no bump-mapped surface lit by the light",
        ));
    };
    let layer = spec.build("scene.material.bump")?;
    let field_key = key_of("horizon-map", &(&spec.image, spec.scale, spec.wrap, k));
    let (map, build_seconds) = match session.peek::<(HorizonMap, f64)>(&field_key) {
        Some(m) => (m, None),
        None => {
            let t0 = session.now();
            let built = HorizonMap::build(&layer.map, k, HORIZON_STEPS)?;
            let secs = session.now() - t0;
            (
                session.cached(&field_key, || Ok((built, secs)))?,
                Some(secs),
            )
        }
    };
    let map: Rc<(HorizonMap, f64)> = map;
    let t0 = session.now();
    let march = horizon::march_at_corners(&layer.map, light);
    let march_seconds = session.now() - t0;
    let t1 = session.now();
    let h = horizon::horizon_at_corners(&layer.map, &map.0, light);
    let horizon_seconds = session.now() - t1;
    let comparison = horizon::compare_values(&march, &h);
    let len = Vec2::new(light.x, light.y).length() as f64;
    Ok(HorizonAnswer {
        hit: !h.is_empty(),
        directions: k,
        light_st: Some(light.to_array()),
        elevation_deg: Some((light.z as f64).atan2(len).to_degrees()),
        azimuth_deg: Some((light.y as f64).atan2(light.x as f64).to_degrees()),
        comparison: Some(comparison),
        build_ms: build_seconds.unwrap_or(map.1) * 1e3,
        horizon_ms: horizon_seconds * 1e3,
        march_ms: march_seconds * 1e3,
        message: None,
    })
}

fn miss(directions: u32, why: &str) -> HorizonAnswer {
    HorizonAnswer {
        hit: false,
        directions,
        light_st: None,
        elevation_deg: None,
        azimuth_deg: None,
        comparison: None,
        build_ms: 0.0,
        horizon_ms: 0.0,
        march_ms: 0.0,
        message: Some(why.into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catalog::mapping::{BumpShadows, BumpSphere};
    use crate::catalog::{Rendered, Screen};

    fn session() -> Session {
        Session::new(Box::new(crate::measure::InstantClock::new()))
    }

    fn with(method: &str, k: u32) -> String {
        format!(
            r#"{{"light": {{"azimuth_deg": -70, "elevation_deg": 25}},
                "material": {{"bump": {{"repairs": {{"bump_shadows": true,
                "shadow_method": "{method}", "horizon_directions": {k}}}}}}}}}"#
        )
    }

    /// The pictures by horizon map and by march differ only along shadow edges, and each
    /// counts its own work.
    #[test]
    fn the_horizon_map_renders_the_marched_shadows() {
        let mut s = session();
        let screen = Screen::new(96, 96);
        let march = s
            .render("bump-shadows", &with("march", 16), &screen)
            .unwrap();
        let horizon = s
            .render("bump-shadows", &with("horizon_map", 16), &screen)
            .unwrap();
        let work = |r: &Rendered, k: &str| r.stats["work"][k].as_u64().unwrap();
        assert!(work(&march, "shadow_marches") > 1000);
        assert_eq!(work(&march, "horizon_lookups"), 0);
        assert_eq!(work(&horizon, "shadow_marches"), 0);
        assert_eq!(
            work(&horizon, "horizon_lookups"),
            work(&march, "shadow_marches")
        );
        let (a, b) = (&march.images[0].pixels, &horizon.images[0].pixels);
        let differ = a
            .chunks(4)
            .zip(b.chunks(4))
            .filter(|(p, q)| p.iter().zip(q.iter()).any(|(x, y)| x.abs_diff(*y) > 24))
            .count();
        let off = s.render(
            "bump-shadows",
            &with("march", 16).replace("true", "false"),
            &screen,
        );
        let off = off.unwrap();
        let shadowed = a
            .chunks(4)
            .zip(off.images[0].pixels.chunks(4))
            .filter(|(p, q)| p.iter().zip(q.iter()).any(|(x, y)| x.abs_diff(*y) > 24))
            .count();
        // The march darkens many pixels; the horizon map misses or adds only a few of them.
        assert!(shadowed > 300, "{shadowed}");
        assert!(differ * 10 < shadowed, "{differ} of {shadowed}");
    }

    #[test]
    fn the_comparison_over_the_height_field() {
        let mut s = session();
        let scene: BumpShadows = serde_json::from_str(&with("horizon_map", 8)).unwrap();
        let q = |k: u32, scene: &BumpShadows| {
            let mut scene = scene.0.clone();
            if let Some(b) = scene.material.bump.as_mut() {
                b.repairs.horizon_directions = k;
            }
            BumpProbe {
                scene: BumpSphere(scene),
                ..BumpProbe::default()
            }
        };
        let a = horizon_compare(&mut s, q(4, &scene)).unwrap();
        let b = horizon_compare(&mut s, q(32, &scene)).unwrap();
        let (ca, cb) = (a.comparison.unwrap(), b.comparison.unwrap());
        assert_eq!(ca.points, 256 * 256);
        // The light above the plane, as the height field sees it.
        let e = a.elevation_deg.unwrap();
        assert!(e > 0.0 && e < 90.0, "{a:?}");
        assert!(ca.lit > 0 && ca.lit < ca.points);
        assert!(cb.disagree < ca.disagree, "{ca:?} {cb:?}");
        assert!((cb.disagree as f64) < 0.05 * cb.points as f64, "{cb:?}");
        assert!(b.build_ms > a.build_ms && a.build_ms > 0.0);
        // Kept: asking again does not build again (the time it took is reported).
        let again = horizon_compare(&mut s, q(32, &scene)).unwrap();
        assert_eq!(again.build_ms, b.build_ms);
        // No bump map, no comparison (and no panic); a bad k is refused.
        let mut flat = scene.clone();
        flat.0.material.bump = None;
        let none = BumpProbe {
            scene: BumpSphere(flat.0),
            ..BumpProbe::default()
        };
        let a = horizon_compare(&mut s, none).unwrap();
        assert!(!a.hit && a.comparison.is_none() && a.message.is_some());
        assert!(horizon_compare(&mut s, q(1, &scene)).is_err());
    }
}
