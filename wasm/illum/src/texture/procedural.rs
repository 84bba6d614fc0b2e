//! Procedural raster images made by the core: the checkerboard of the anti-aliasing experiments,
//! bricks (the "brick walls" of "Adding Surface Detail") and text-like stripes (the
//! "photo + annotations" of multitexturing, and a texture with fine horizontal detail).

use super::texels::Texture;
use crate::error::Error;
use crate::sample::Rng;

/// The checkerboard of `illum texfilter`: `size × size` texels in squares of `check × check`
/// texels, values 0 and 1, square (0, 0) dark: texel `(i, j)` is `(⌊i/K⌋ + ⌊j/K⌋) mod 2`. When
/// `2·check` does not divide `size`, repeating the texture repeats this pattern with a seam.
/// `size` must be a valid texture side, `check ≥ 1`.
pub fn checkerboard(size: u32, check: u32) -> Result<Texture<f32>, Error> {
    if check == 0 {
        return Err(Error::param("check", "must be an integer ≥ 1, got 0"));
    }
    Texture::from_fn(size, size, |i, j| ((i / check + j / check) % 2) as f32)
        .map_err(|e| rename(e, "size"))
}

/// A brick wall: bricks of `brick_w × brick_h` texels (mortar included) in rows shifted by half
/// a brick every other row, mortar joints `mortar` texels wide at the top and left of each
/// brick. Bricks have luminance 0.55, mortar 0.85. Requires `brick_w, brick_h ≥ 2` and
/// `mortar < min(brick_w, brick_h)`.
pub fn bricks(
    width: u32,
    height: u32,
    brick_w: u32,
    brick_h: u32,
    mortar: u32,
) -> Result<Texture<f32>, Error> {
    for (name, v) in [("brick_w", brick_w), ("brick_h", brick_h)] {
        if v < 2 {
            return Err(Error::param(name, format!("must be ≥ 2, got {v}")));
        }
    }
    if mortar >= brick_w.min(brick_h) {
        return Err(Error::param(
            "mortar",
            format!("must be smaller than the brick, got {mortar}"),
        ));
    }
    Texture::from_fn(width, height, |i, j| {
        let row = j / brick_h;
        let shift = if row % 2 == 1 { brick_w / 2 } else { 0 };
        let x = (i + shift) % brick_w;
        let y = j % brick_h;
        if x < mortar || y < mortar {
            0.85
        } else {
            0.55
        }
    })
}

/// Text-like stripes: light paper (luminance 1) with lines of dark "words" (luminance 0.1),
/// `line_height` texels per line of which the upper 60 % carries ink; words are 2 to 9 "letters"
/// of `line_height / 2` texels (at least one) with a one-letter space between them, their
/// lengths drawn from the seeded generator, so a seed reproduces the page. `line_height ≥ 2`.
pub fn text_stripes(
    width: u32,
    height: u32,
    line_height: u32,
    seed: u64,
) -> Result<Texture<f32>, Error> {
    if line_height < 2 {
        return Err(Error::param(
            "line_height",
            format!("must be ≥ 2, got {line_height}"),
        ));
    }
    let letter = (line_height / 2).max(1);
    let lines = height.div_ceil(line_height);
    // Ink runs per line: (start, end) columns.
    let mut runs: Vec<Vec<(u32, u32)>> = Vec::with_capacity(lines as usize);
    for line in 0..lines {
        let mut rng = Rng::with_stream(seed, line as u64);
        let mut x = letter; // a margin of one letter
        let mut line_runs = Vec::new();
        while x < width {
            let len = (2 + rng.below(8)) * letter;
            line_runs.push((x, (x + len).min(width)));
            x += len + letter;
        }
        runs.push(line_runs);
    }
    let ink_rows = (line_height * 3).div_ceil(5);
    Texture::from_fn(width, height, |i, j| {
        let (line, y) = (j / line_height, j % line_height);
        let inked = y < ink_rows
            && runs[line as usize]
                .iter()
                .any(|&(a, b)| (a..b).contains(&i));
        if inked {
            0.1
        } else {
            1.0
        }
    })
}

/// A smooth step from 0 at `a` to 1 at `b` (`3x² − 2x³`), for the soft edges of the relief
/// images below: a bump map needs slopes, and a hard edge has none but one infinite one.
fn smoothstep(a: f64, b: f64, x: f64) -> f64 {
    let t = ((x - a) / (b - a)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The bump map of a grid (the first "Bump Mapping Examples" picture): `cells × cells` square
/// cells on a `size × size` map, separated by raised ridges `line` texels wide, 1 on the ridge's
/// crest falling smoothly to 0 at its sides. Periodic: the map tiles without a seam when `size`
/// is a multiple of `cells`. Requires `cells ≥ 1` and `0 < line < size / cells`.
pub fn grid_ridges(size: u32, cells: u32, line: f64) -> Result<Texture<f32>, Error> {
    if cells == 0 || cells > size {
        return Err(Error::param(
            "cells",
            format!("must be an integer in [1, {size}], got {cells}"),
        ));
    }
    let period = size as f64 / cells as f64;
    if !(line > 0.0 && line < period) {
        return Err(Error::param(
            "line",
            format!("must lie in (0, {period}), got {line}"),
        ));
    }
    Texture::from_fn(size, size, |i, j| {
        // Distance from the texel centre to the nearest ridge line (cell border), in texels.
        let d = |k: u32| {
            let x = (k as f64 + 0.5) % period;
            x.min(period - x)
        };
        let dist = d(i).min(d(j));
        (1.0 - smoothstep(0.0, 0.5 * line, dist)) as f32
    })
}

/// A strawberry-like skin: a `size × size` map of `cells × cells` cells, each with one round pit
/// (depth 1, radius `radius` of the cell) at a seeded jittered place; 1 between the pits, 0 at
/// their bottom, with smooth walls. Periodic like [`grid_ridges`]. `radius` in (0, 0.5].
pub fn dimples(size: u32, cells: u32, radius: f64, seed: u64) -> Result<Texture<f32>, Error> {
    if cells == 0 || cells > size {
        return Err(Error::param(
            "cells",
            format!("must be an integer in [1, {size}], got {cells}"),
        ));
    }
    if !(radius > 0.0 && radius <= 0.5) {
        return Err(Error::param(
            "radius",
            format!("must lie in (0, 0.5], got {radius}"),
        ));
    }
    let period = size as f64 / cells as f64;
    // Each cell's pit centre, jittered within the part of the cell that keeps the pit inside it.
    let n = cells as usize;
    let mut centres = Vec::with_capacity(n * n);
    let mut rng = Rng::new(seed);
    let room = 0.5 - radius;
    for _ in 0..n * n {
        let jx = 0.5 + room * (2.0 * rng.next_f64() - 1.0);
        let jy = 0.5 + room * (2.0 * rng.next_f64() - 1.0);
        centres.push((jx, jy));
    }
    Texture::from_fn(size, size, |i, j| {
        let (x, y) = ((i as f64 + 0.5) / period, (j as f64 + 0.5) / period);
        let (ci, cj) = (x.floor() as usize % n, y.floor() as usize % n);
        let (cx, cy) = centres[cj * n + ci];
        let r = (x.fract() - cx).hypot(y.fract() - cy) / radius;
        // A rounded pit: 0 at the centre, rising to 1 at the rim.
        smoothstep(0.0, 1.0, r) as f32
    })
}

/// A coin-like relief on a `size × size` map: a raised rim near the edge of the inscribed disc,
/// a ring of beads inside it and a five-pointed star in the middle, all of height 1 on a
/// ground of 0, edges softened over about two texels. Not periodic (a coin is one picture).
pub fn coin_relief(size: u32) -> Result<Texture<f32>, Error> {
    let soft = 2.0 / size.max(1) as f64;
    Texture::from_fn(size, size, |i, j| {
        let x = (i as f64 + 0.5) / size as f64 - 0.5;
        let y = (j as f64 + 0.5) / size as f64 - 0.5;
        let r = x.hypot(y);
        let phi = y.atan2(x);
        let band = |lo: f64, hi: f64| {
            smoothstep(lo - soft, lo + soft, r) * (1.0 - smoothstep(hi - soft, hi + soft, r))
        };
        let rim = band(0.42, 0.48);
        // 24 beads on the circle r = 0.36.
        let k = (phi / std::f64::consts::TAU * 24.0).round() * std::f64::consts::TAU / 24.0;
        let bead_d = (x - 0.36 * k.cos()).hypot(y - 0.36 * k.sin());
        let bead = 1.0 - smoothstep(0.018 - soft, 0.018 + soft, bead_d);
        // The star's outline: radius between 0.12 and 0.28 as the angle passes its five points.
        let a = (phi - std::f64::consts::FRAC_PI_2).rem_euclid(std::f64::consts::TAU / 5.0)
            / (std::f64::consts::TAU / 5.0);
        let outline = 0.12 + 0.16 * (1.0 - (2.0 * a - 1.0).abs());
        let star = 1.0 - smoothstep(outline - soft, outline + soft, r);
        rim.max(bead).max(star) as f32
    })
}

/// A light map look-alike (precomputed irradiance): `count` soft round light spots (Gaussians of
/// a sixth of the map's side, seeded positions, periodic) over a base of 0.35, clamped to
/// [0, 1.5].
pub fn light_spots(size: u32, count: u32, seed: u64) -> Result<Texture<f32>, Error> {
    if count > 64 {
        return Err(Error::param(
            "count",
            format!("must be an integer in [0, 64], got {count}"),
        ));
    }
    let mut rng = Rng::new(seed);
    let spots: Vec<(f64, f64, f64)> = (0..count)
        .map(|_| (rng.next_f64(), rng.next_f64(), 0.6 + 0.6 * rng.next_f64()))
        .collect();
    let sigma = 1.0 / 6.0;
    Texture::from_fn(size, size, |i, j| {
        let (x, y) = (
            (i as f64 + 0.5) / size as f64,
            (j as f64 + 0.5) / size as f64,
        );
        let mut e = 0.35;
        for &(sx, sy, w) in &spots {
            // The nearest periodic copy of the spot.
            let dx = (x - sx + 0.5).rem_euclid(1.0) - 0.5;
            let dy = (y - sy + 0.5).rem_euclid(1.0) - 0.5;
            e += w * (-(dx * dx + dy * dy) / (2.0 * sigma * sigma)).exp();
        }
        e.min(1.5) as f32
    })
}

/// Fractal gradient noise on a `size × size` map (`scale` lattice cells across it, `octaves`
/// octaves), mapped from [−1, 1] to [0, 1]: the dirt layer of "texture + dirt".
pub fn noise_image(size: u32, scale: f64, octaves: u32, seed: u64) -> Result<Texture<f32>, Error> {
    if !(scale > 0.0 && scale <= 1e3) {
        return Err(Error::param(
            "scale",
            format!("must lie in (0, 1000], got {scale}"),
        ));
    }
    if !(1..=8).contains(&octaves) {
        return Err(Error::param(
            "octaves",
            format!("must be an integer in [1, 8], got {octaves}"),
        ));
    }
    let noise = super::noise::GradientNoise::new(seed);
    Texture::from_fn(size, size, |i, j| {
        let p = glam::DVec3::new(
            (i as f64 + 0.5) / size as f64 * scale,
            (j as f64 + 0.5) / size as f64 * scale,
            0.37,
        );
        (0.5 + 0.5 * noise.fractal(p, octaves, 2.0, 0.5)).clamp(0.0, 1.0) as f32
    })
}

/// Renames the `width` error of a square texture to the caller's parameter.
fn rename(e: Error, name: &str) -> Error {
    match e {
        Error::InvalidParameter { message, .. } => Error::param(name, message),
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checkerboard_by_hand() {
        let c = checkerboard(8, 2).unwrap();
        let row0: Vec<f32> = (0..8).map(|i| c.get(i, 0)).collect();
        assert_eq!(row0, [0., 0., 1., 1., 0., 0., 1., 1.]);
        assert_eq!(c.get(0, 2), 1.0);
        assert_eq!(c.get(2, 2), 0.0);
        assert!(checkerboard(8, 0).is_err());
        assert!(checkerboard(0, 2)
            .unwrap_err()
            .to_string()
            .starts_with("size"));
    }

    #[test]
    fn relief_maps_by_hand() {
        let g = grid_ridges(64, 4, 4.0).unwrap();
        // The cell border at x = 16 is a crest; the cell centres are flat ground.
        assert!(g.get(15, 8) > 0.5 && g.get(8, 8) == 0.0);
        assert_eq!(g.get(0, 30), g.get(63, 30), "periodic");
        assert!(grid_ridges(64, 0, 1.0).is_err() && grid_ridges(64, 4, 16.0).is_err());
        let d = dimples(64, 4, 0.3, 1).unwrap();
        assert!(d.texels().iter().any(|&v| v < 0.05) && d.texels().contains(&1.0));
        assert_eq!(d, dimples(64, 4, 0.3, 1).unwrap());
        let c = coin_relief(128).unwrap();
        assert!(c.get(64, 64) > 0.9, "the star's middle is raised");
        assert_eq!(c.get(0, 0), 0.0, "outside the coin");
        let l = light_spots(32, 3, 2).unwrap();
        assert!(l.texels().iter().all(|&v| (0.35..=1.5).contains(&v)));
        let n = noise_image(32, 4.0, 3, 1).unwrap();
        assert!(n.texels().iter().all(|&v| (0.0..=1.0).contains(&v)));
        assert!(noise_image(32, 0.0, 3, 1).is_err());
    }

    #[test]
    fn bricks_and_text_are_two_valued() {
        let b = bricks(32, 16, 8, 4, 1).unwrap();
        assert_eq!(b.get(0, 1), 0.85); // the left joint
        assert_eq!(b.get(3, 2), 0.55);
        // The second row is shifted by half a brick: its joint is at x = 4.
        assert_eq!(b.get(4, 5), 0.85);
        assert_eq!(b.get(1, 5), 0.55);
        assert!(bricks(8, 8, 1, 4, 0).is_err());
        assert!(bricks(8, 8, 4, 4, 4).is_err());
        let t = text_stripes(64, 20, 10, 3).unwrap();
        assert!(t.texels().iter().all(|&v| v == 0.1 || v == 1.0));
        assert!(t.texels().contains(&0.1));
        // The bottom 40 % of each line is blank paper.
        assert!((0..64).all(|i| t.get(i, 8) == 1.0 && t.get(i, 9) == 1.0));
        assert_eq!(t, text_stripes(64, 20, 10, 3).unwrap());
        assert_ne!(t, text_stripes(64, 20, 10, 4).unwrap());
    }
}
