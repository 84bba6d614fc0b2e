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
