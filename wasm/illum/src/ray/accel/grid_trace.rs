//! The step trace of the incremental grid traversal (slides 67–69) for the stepper widget: per
//! cell the entry point `P_in`, the six faces with `u·N_k` (potential exit faces: `> 0`), each
//! potential face's `s_k = (−D_k − N_k·P_in)/(N_k·u)`, the exit (smallest `s_k`), Amanatides and
//! Woo's `tMax`/`tDelta`, and the trial exit plane of slide 69 with its sector.
//!
//! The grid is the one of [`super::traversal`]: unit cells `[i, i+1] × [j, j+1] × [k, k+1]` over
//! `[0, n_x] × [0, n_y] × [0, n_z]`; a grid one cell deep in z with `u_z = 0` is the 2D grid of the
//! slides' pictures.
//!
//! **The trial exit plane.** Instead of all potential faces, intersect only the face across the
//! axis `m` of `u`'s largest component, at `s_m`, and look where `P = P_in + s_m·u` lies in that
//! plane relative to the face: the plane is cut by the lines of the face's edges into nine
//! sectors, numbered here with `a, b` the two other axes in cyclic order (`a = m + 1`):
//! `0` the face itself, `1` beyond its `+a` edge, `2` beyond `+b`, `3` beyond `−a`, `4` beyond
//! `−b`, and the corners `5 (+a +b)`, `6 (−a +b)`, `7 (−a −b)`, `8 (+a −b)`. In 0 the ray leaves
//! through the face (done); in 1–4 it left before, through the side face of that sector, which
//! is then clear; in 5–8 it left through one of two side faces, and the extra calculation is
//! their two `s_k`, the smaller one winning. A point exactly on an edge of the face is in 0 and
//! the ray leaves through that edge (both faces).

use super::traversal::{grid_slab, Dda};
use crate::error::Error;
use crate::spec::{choice, direction, field, integer, list, object, point, Kind, Params};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Most cells per axis of the widget's grid.
pub const MAX_CELLS: u32 = 16;

/// The edge cases the widget offers, or a ray of one's own.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "kebab-case")]
pub enum GridCase {
    #[default]
    Custom,
    /// A direction component of zero: the ray never crosses that axis's boundaries.
    ZeroComponent,
    /// A start exactly on a cell boundary, moving into the cell below it.
    OnBoundary,
    /// A start outside the grid: the slab test finds where it enters.
    Outside,
    /// Through the grid's corners: equal `s_k`, a diagonal step.
    Corner,
    /// (3D) a ray whose trial exit points fall into the corner sectors 5–8.
    CornerSectors,
}

/// The parameters of the `grid-traversal` trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct GridTraversalRequest {
    pub case: GridCase,
    /// Cells along x, y, z.
    pub dims: [u32; 3],
    /// The ray of the custom case, in grid units.
    pub origin: [f64; 3],
    pub direction: [f64; 3],
}

impl Default for GridTraversalRequest {
    fn default() -> Self {
        GridTraversalRequest {
            case: GridCase::Custom,
            dims: [8, 6, 1],
            origin: [0.4, 1.3, 0.5],
            direction: [1.0, 0.55, 0.0],
        }
    }
}

impl Params for GridTraversalRequest {
    fn spec() -> Kind {
        object(vec![
            field(
                "case",
                choice(&[
                    "custom",
                    "zero-component",
                    "on-boundary",
                    "outside",
                    "corner",
                    "corner-sectors",
                ]),
            ),
            field("dims", list(integer(1, MAX_CELLS as u64), 3)),
            field("origin", point(100.0)),
            field("direction", direction(100.0)),
        ])
    }
}

/// One face of the current cell: its plane `N_k·P = −D_k` and the slide's numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct GridFace {
    pub axis: u32,
    /// `N_k`: `(±1, 0, 0)`, `(0, ±1, 0)` or `(0, 0, ±1)`.
    pub normal: [f64; 3],
    pub d: f64,
    pub u_dot_n: f64,
    pub n_dot_p: f64,
    /// `u·N_k > 0`: the ray can leave through it.
    pub potential: bool,
    /// `s_k = (−D_k − N_k·P_in)/(N_k·u)` for a potential face.
    pub s: Option<f64>,
}

/// What the trial exit plane decides in one cell.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct TrialPlane {
    /// `m`: the axis of `u`'s largest component; the plane is its potential exit face.
    pub axis: u32,
    /// The two other axes `a, b`.
    pub axes: [u32; 2],
    pub s: f64,
    /// `P_in + s_m·u`, in the plane.
    pub point: [f64; 3],
    /// 0–8 (see the module comment).
    pub sector: u32,
    /// `done` (sector 0), `side clear` (1–4) or `extra calculation` (5–8).
    pub verdict: String,
    /// Sectors 5–8: the two side faces whose `s_k` decide.
    pub extra: Vec<GridFace>,
    /// The exit axes it finds.
    pub exit: Vec<u32>,
}

/// One cell of the traversal.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct GridStep {
    pub cell: [i64; 3],
    pub t_in: f64,
    pub t_out: f64,
    pub p_in: [f64; 3],
    pub p_out: [f64; 3],
    /// The six faces, `−x, +x, −y, +y, −z, +z`.
    pub faces: Vec<GridFace>,
    /// The axes of the exit face(s): the smallest `s_k` (several through an edge or corner).
    pub exit: Vec<u32>,
    /// The ray leaves the grid here.
    pub last: bool,
    /// `tMax` and `tDelta` per axis on entering the cell (`null`: `∞`, a zero component).
    pub t_max: [Option<f64>; 3],
    pub t_delta: [Option<f64>; 3],
    pub trial: Option<TrialPlane>,
}

/// The `grid-traversal` trace.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct GridTraversal {
    pub case: GridCase,
    pub dims: [u32; 3],
    /// The ray traversed (the case's, or the request's own).
    pub origin: [f64; 3],
    pub direction: [f64; 3],
    /// Where the ray enters and leaves the grid (`t`), when it meets it at all.
    pub enter: Option<f64>,
    pub leave: Option<f64>,
    pub steps: Vec<GridStep>,
    /// Cells whose trial exit point fell into a corner sector (5–8).
    pub extra_calculations: u32,
    /// The sector numbers by position: `sectors[1 + side_b][1 + side_a]`, side −1 below the
    /// face's extent, 0 within, +1 above.
    pub sectors: [[u32; 3]; 3],
    /// The trial plane found the smallest `s_k`'s faces in every cell.
    pub agree: bool,
}

/// The ray of a case in a grid of `dims` (a 2D one when `dims[2] == 1`).
pub fn case_ray(case: GridCase, dims: [u32; 3], own: ([f64; 3], [f64; 3])) -> ([f64; 3], [f64; 3]) {
    let flat = dims[2] == 1;
    let z = |v: f64| if flat { 0.5 } else { v };
    let dz = |v: f64| if flat { 0.0 } else { v };
    match case {
        GridCase::Custom => own,
        GridCase::ZeroComponent => ([0.3, 1.5, z(1.5)], [1.0, 0.0, dz(0.3)]),
        GridCase::OnBoundary => ([3.0, 1.4, z(0.6)], [-0.8, 0.5, dz(0.35)]),
        GridCase::Outside => ([-2.0, -1.2, z(-1.5)], [1.0, 0.6, dz(0.55)]),
        GridCase::Corner => ([0.5, 0.5, z(0.5)], [1.0, 1.0, dz(1.0)]),
        GridCase::CornerSectors => ([0.2, 0.35, z(0.3)], [1.0, 0.85, dz(0.7)]),
    }
}

/// The sectors of the trial exit plane by position (see [`GridTraversal::sectors`]):
/// counter-clockwise from `+a`, the sides first, then the corners.
pub const SECTORS: [[u32; 3]; 3] = [[7, 4, 8], [3, 0, 1], [6, 2, 5]];

fn face(axis: usize, upper: bool, cell: [i64; 3], p: DVec3, u: DVec3) -> GridFace {
    let sign = if upper { 1.0 } else { -1.0 };
    let mut n = DVec3::ZERO;
    n[axis] = sign;
    let x = cell[axis] as f64 + if upper { 1.0 } else { 0.0 };
    // The plane x = x_k as N·P = −D: D = −x for N = +e, D = x for N = −e.
    let d = -sign * x;
    let (u_dot_n, n_dot_p) = (u.dot(n), n.dot(p));
    let potential = u_dot_n > 0.0;
    GridFace {
        axis: axis as u32,
        normal: n.to_array(),
        d,
        u_dot_n,
        n_dot_p,
        potential,
        s: potential.then(|| (-d - n_dot_p) / u_dot_n),
    }
}

/// The trial exit plane of a cell (`faces` of [`face`], `m` the largest axis of `u`).
fn trial(cell: [i64; 3], p: DVec3, u: DVec3, faces: &[GridFace]) -> Option<TrialPlane> {
    let m = (0..3).fold(0, |m, k| if u[k].abs() > u[m].abs() { k } else { m });
    let f = faces.iter().find(|f| f.axis as usize == m && f.potential)?;
    let s = f.s?;
    let q = p + u * s;
    let (a, b) = ((m + 1) % 3, (m + 2) % 3);
    // −1 below the face's extent along the axis, +1 above, 0 within (edges included).
    let side = |k: usize| {
        let (lo, hi) = (cell[k] as f64, cell[k] as f64 + 1.0);
        if q[k] < lo {
            -1
        } else if q[k] > hi {
            1
        } else {
            0
        }
    };
    let (sa, sb) = (side(a), side(b));
    let sector = SECTORS[(1 + sb) as usize][(1 + sa) as usize];
    let on_edge = |k: usize| {
        let dir_edge = if u[k] > 0.0 {
            cell[k] as f64 + 1.0
        } else {
            cell[k] as f64
        };
        u[k] != 0.0 && q[k] == dir_edge
    };
    let face_of = |k: usize| {
        faces
            .iter()
            .find(|f| f.axis as usize == k && f.potential)
            .copied()
    };
    let (verdict, exit, extra) = match sector {
        0 => {
            let mut exit = vec![m as u32];
            exit.extend([a, b].into_iter().filter(|&k| on_edge(k)).map(|k| k as u32));
            exit.sort();
            ("done", exit, Vec::new())
        }
        1 | 3 => ("side clear", vec![a as u32], Vec::new()),
        2 | 4 => ("side clear", vec![b as u32], Vec::new()),
        _ => {
            let extra: Vec<GridFace> = [a, b].into_iter().filter_map(face_of).collect();
            let best = extra
                .iter()
                .filter_map(|f| f.s)
                .fold(f64::INFINITY, f64::min);
            let mut exit: Vec<u32> = extra
                .iter()
                .filter(|f| f.s == Some(best))
                .map(|f| f.axis)
                .collect();
            exit.sort();
            ("extra calculation", exit, extra)
        }
    };
    Some(TrialPlane {
        axis: m as u32,
        axes: [a as u32, b as u32],
        s,
        point: q.to_array(),
        sector,
        verdict: verdict.into(),
        extra,
        exit,
    })
}

/// Runs the traversal of the request's ray (or its case's) and records every cell.
pub fn trace(r: &GridTraversalRequest) -> Result<GridTraversal, Error> {
    crate::spec::validate(r)?;
    let (origin, dir) = case_ray(r.case, r.dims, (r.origin, r.direction));
    let (o, u) = (DVec3::from_array(origin), DVec3::from_array(dir));
    let dims = r.dims.map(|d| d as i64);
    let slab = grid_slab(o, u, dims).filter(|&(_, t1)| t1 > 0.0);
    let mut steps = Vec::new();
    let (mut extra_calculations, mut agree) = (0, true);
    if let Some(mut dda) = Dda::new(o, u, dims, 0.0, f64::INFINITY) {
        loop {
            let (t_max, t_delta) = (dda.t_max, dda.t_delta);
            let Some(v) = dda.next() else { break };
            let p_in = o + u * v.t_in;
            let faces: Vec<GridFace> = (0..6)
                .map(|i| face(i / 2, i % 2 == 1, v.cell, p_in, u))
                .collect();
            let smallest = faces
                .iter()
                .filter_map(|f| f.s)
                .fold(f64::INFINITY, f64::min);
            let mut exit: Vec<u32> = faces
                .iter()
                .filter(|f| f.s == Some(smallest))
                .map(|f| f.axis)
                .collect();
            exit.sort();
            let trial = trial(v.cell, p_in, u, &faces);
            if let Some(t) = &trial {
                extra_calculations += (t.sector >= 5) as u32;
                agree &= t.exit == exit;
            }
            let dda_exit: Vec<u32> = (0..3).filter(|&k| v.exit[k]).map(|k| k as u32).collect();
            let last = dda_exit.is_empty();
            agree &= last || dda_exit == exit;
            let finite = |x: f64| x.is_finite().then_some(x);
            steps.push(GridStep {
                cell: v.cell,
                t_in: v.t_in,
                t_out: v.t_out,
                p_in: p_in.to_array(),
                p_out: (p_in + u * smallest.min(v.t_out - v.t_in)).to_array(),
                faces,
                exit,
                last,
                t_max: t_max.map(finite),
                t_delta: t_delta.map(finite),
                trial,
            });
        }
    }
    Ok(GridTraversal {
        case: r.case,
        dims: r.dims,
        origin,
        direction: dir,
        enter: slab.map(|s| s.0.max(0.0)),
        leave: slab.map(|s| s.1),
        steps,
        extra_calculations,
        sectors: SECTORS,
        agree,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(case: GridCase, dims: [u32; 3]) -> GridTraversal {
        trace(&GridTraversalRequest {
            case,
            dims,
            ..GridTraversalRequest::default()
        })
        .unwrap()
    }

    #[test]
    fn the_slide_formula_and_t_max_agree() {
        let t = trace(&GridTraversalRequest::default()).unwrap();
        assert!(t.agree && t.steps.len() > 5);
        for s in &t.steps {
            // Potential exit faces: one per non-zero component of u, facing along it.
            let potential: Vec<&GridFace> = s.faces.iter().filter(|f| f.potential).collect();
            assert_eq!(potential.len(), 2);
            // s_k from P_in is tMax_k − t_in.
            for f in potential {
                let tm = s.t_max[f.axis as usize].unwrap();
                assert!((f.s.unwrap() - (tm - s.t_in)).abs() < 1e-12, "{s:?}");
            }
        }
        // Example of slide 68: N = (1, 0, 0) gives s = (x_k − x_0)/u_x.
        let f = &t.steps[0].faces[1];
        assert_eq!(f.normal, [1.0, 0.0, 0.0]);
        assert_eq!(f.s.unwrap(), (1.0 - 0.4) / 1.0);
    }

    #[test]
    fn edge_cases() {
        let t = run(GridCase::ZeroComponent, [8, 6, 1]);
        assert!(t
            .steps
            .iter()
            .all(|s| s.exit == [0] && s.t_delta[1].is_none()));
        assert_eq!(t.steps.len(), 8);
        let t = run(GridCase::OnBoundary, [8, 6, 1]);
        assert_eq!(t.steps[0].cell, [2, 1, 0], "starts on x = 3 moving left");
        let t = run(GridCase::Outside, [8, 6, 1]);
        assert!(t.enter.unwrap() > 0.0);
        assert_eq!(t.steps[0].t_in, t.enter.unwrap());
        let t = run(GridCase::Corner, [8, 6, 1]);
        assert!(
            t.steps.iter().take(5).all(|s| s.exit == [0, 1]),
            "diagonal steps"
        );
        assert_eq!(t.steps[1].cell, [1, 1, 0]);
        assert!(t.steps[0].trial.as_ref().unwrap().verdict == "done");
        assert!(t.agree);
        // In 3D the corner sectors need the extra calculation; every decision agrees.
        let t = run(GridCase::CornerSectors, [6, 5, 4]);
        assert!(t.extra_calculations > 0 && t.agree);
        let sectors: Vec<u32> = t
            .steps
            .iter()
            .filter_map(|s| s.trial.as_ref().map(|p| p.sector))
            .collect();
        assert!(sectors.iter().any(|&s| (1..=4).contains(&s)) && sectors.contains(&0));
        let t = run(GridCase::Corner, [5, 5, 5]);
        assert!(t.steps.iter().take(4).all(|s| s.exit == [0, 1, 2]));
    }

    #[test]
    fn trial_plane_agrees_on_random_rays() {
        let mut rng = crate::sample::Rng::new(9);
        let mut extra = 0;
        for _ in 0..500 {
            let v = |rng: &mut crate::sample::Rng| {
                [
                    rng.next_f64() * 6.0,
                    rng.next_f64() * 5.0,
                    rng.next_f64() * 4.0,
                ]
            };
            let o = v(&mut rng);
            let d = v(&mut rng).map(|x| x - 2.0);
            let t = trace(&GridTraversalRequest {
                case: GridCase::Custom,
                dims: [6, 5, 4],
                origin: o,
                direction: d,
            })
            .unwrap();
            assert!(t.agree, "{o:?} {d:?}");
            extra += t.extra_calculations;
        }
        assert!(extra > 50);
    }
}
