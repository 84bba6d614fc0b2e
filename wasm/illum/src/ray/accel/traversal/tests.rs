//! The traversal's cells against an independent computation: for every cell of the grid, the
//! interval of `t` where the ray is strictly inside the cell (the overlap of three open slab
//! intervals), kept when it overlaps the traversed range; the cells sorted by entry. This is
//! the supercover of the open ray segment without the cells it only touches (see the module's
//! conventions), and the DDA must visit exactly these cells, in this order.

use super::*;
use crate::sample::Rng;

/// The reference: cells whose interior the ray crosses for `t ∈ (t_a, t_b)`, in order.
fn crossed(o: DVec3, d: DVec3, dims: [i64; 3], t_a: f64, t_b: f64) -> Vec<[i64; 3]> {
    let mut out: Vec<(f64, [i64; 3])> = Vec::new();
    for i in 0..dims[0] {
        for j in 0..dims[1] {
            for k in 0..dims[2] {
                let c = [i, j, k];
                let (mut lo, mut hi) = (t_a, t_b);
                for a in 0..3 {
                    let (l, h) = (c[a] as f64, c[a] as f64 + 1.0);
                    if d[a] == 0.0 {
                        // In-plane rays belong to the cell above; the top face to the top cell.
                        let inside = (o[a] >= l && o[a] < h) || (o[a] == h && c[a] == dims[a] - 1);
                        if !inside {
                            lo = f64::INFINITY;
                        }
                        continue;
                    }
                    let (p, q) = ((l - o[a]) / d[a], (h - o[a]) / d[a]);
                    let (p, q) = if p < q { (p, q) } else { (q, p) };
                    lo = lo.max(p);
                    hi = hi.min(q);
                }
                if lo < hi {
                    out.push((lo, c));
                }
            }
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    out.into_iter().map(|(_, c)| c).collect()
}

fn walked(o: DVec3, d: DVec3, dims: [i64; 3]) -> Vec<[i64; 3]> {
    Dda::new(o, d, dims, 0.0, f64::INFINITY)
        .map(|dda| dda.map(|v| v.cell).collect())
        .unwrap_or_default()
}

fn reference(o: DVec3, d: DVec3, dims: [i64; 3]) -> Vec<[i64; 3]> {
    match grid_slab(o, d, dims) {
        Some((t0, t1)) => crossed(o, d, dims, t0.max(0.0), t1),
        None => Vec::new(),
    }
}

#[test]
fn random_rays_cross_exactly_the_supercover() {
    let mut rng = Rng::new(17);
    let dims = [7, 5, 4];
    let mut cells = 0;
    for n in 0..4000 {
        let r = |rng: &mut Rng, lo: f64, hi: f64| lo + (hi - lo) * rng.next_f64();
        let mut o = DVec3::new(
            r(&mut rng, -3.0, 10.0),
            r(&mut rng, -3.0, 8.0),
            r(&mut rng, -3.0, 7.0),
        );
        let mut d = DVec3::new(
            r(&mut rng, -1.0, 1.0),
            r(&mut rng, -1.0, 1.0),
            r(&mut rng, -1.0, 1.0),
        );
        // Every fourth ray has a zero component, every fifth starts on a boundary plane.
        if n % 4 == 0 {
            d[n / 4 % 3] = 0.0;
        }
        if n % 5 == 0 {
            o[n / 5 % 3] = o[n / 5 % 3].round();
        }
        if d.abs().max_element() == 0.0 {
            continue;
        }
        let want = reference(o, d, dims);
        assert_eq!(walked(o, d, dims), want, "ray {n}: o {o} d {d}");
        cells += want.len();
    }
    assert!(cells > 3_000, "{cells}");
}

#[test]
fn corners_edges_and_planes() {
    let dims = [6, 6, 6];
    // Through the corners (1,1,1), (2,2,2), …: diagonal steps, one cell per unit.
    let c = walked(DVec3::splat(0.5), DVec3::ONE, dims);
    assert_eq!(c, (0..6).map(|i| [i, i, i]).collect::<Vec<_>>());
    assert_eq!(c, reference(DVec3::splat(0.5), DVec3::ONE, dims));
    // Through edges only (x and y tie, z does not).
    let (o, d) = (DVec3::new(0.5, 0.5, 0.25), DVec3::new(1.0, 1.0, 0.5));
    assert_eq!(walked(o, d, dims), reference(o, d, dims));
    // Lying in the plane y = 2 (u_y = 0): the row above it.
    let (o, d) = (DVec3::new(-1.0, 2.0, 3.5), DVec3::X);
    assert_eq!(
        walked(o, d, dims),
        (0..6).map(|i| [i, 2, 3]).collect::<Vec<_>>()
    );
    // Starting on x = 2 and moving down: the cell below first.
    let (o, d) = (DVec3::new(2.0, 0.5, 0.5), DVec3::new(-1.0, 0.25, 0.0));
    assert_eq!(walked(o, d, dims)[0], [1, 0, 0]);
    assert_eq!(walked(o, d, dims), reference(o, d, dims));
    // From outside, entering through a face; and a miss.
    let (o, d) = (DVec3::new(-2.0, 3.2, 3.3), DVec3::new(1.0, 0.1, 0.0));
    assert_eq!(walked(o, d, dims)[0], [0, 3, 3]);
    assert!(walked(DVec3::new(-2.0, 7.0, 1.0), DVec3::X, dims).is_empty());
    // Pointing away from the grid.
    assert!(walked(DVec3::new(-2.0, 3.0, 3.0), -DVec3::X, dims).is_empty());
}

#[test]
fn t_max_grows_by_t_delta() {
    let (o, d) = (DVec3::new(0.3, 0.6, 0.5), DVec3::new(0.7, 0.2, 0.0));
    let mut dda = Dda::new(o, d, [8, 8, 1], 0.0, f64::INFINITY).unwrap();
    assert_eq!(dda.t_delta[2], f64::INFINITY);
    let mut prev = dda.t_max;
    while let Some(v) = dda.next() {
        for (k, &crossed) in v.exit.iter().enumerate() {
            if crossed {
                assert!((dda.t_max[k] - prev[k] - dda.t_delta[k]).abs() < 1e-12);
            }
        }
        prev = dda.t_max;
    }
}
