//! The radiosity equation as a matrix ("Radiosity Equation", "Radiosity Equation: Form
//! Factors"): `(I − ρF) B = E` of a small scene for one colour channel, drawn cell by cell with
//! the selected row and column, and as numbers: the matrix, `E`, `ρ` and the solution `B`.

use super::hemicube::heat;
use super::problem::Problem;
use crate::error::Error;
use crate::image::{RgbaImage, Rows};
use crate::radiosity::form_factor::compute;
use crate::radiosity::solve::{direct, SolveOptions, System};
use crate::spec::{field, integer, object, Kind, Params};
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// Most patches the matrix view shows.
pub const MAX_MATRIX: usize = 100;

/// The parameters of the `radiosity-matrix` scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct MatrixRequest {
    pub solve: Problem,
    /// 0 red, 1 green, 2 blue.
    pub channel: u32,
    pub row: u32,
    pub column: u32,
}

impl Default for MatrixRequest {
    fn default() -> Self {
        MatrixRequest {
            solve: Problem {
                subdivide: 1,
                ..Problem::default()
            },
            channel: 0,
            row: 3,
            column: 5,
        }
    }
}

impl Params for MatrixRequest {
    fn spec() -> Kind {
        object(vec![
            field("solve", Problem::spec()),
            field("channel", integer(0, 2)),
            field("row", integer(0, MAX_MATRIX as u64 - 1)),
            field("column", integer(0, MAX_MATRIX as u64 - 1)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.solve
            .check()
            .map_err(|e| crate::radiosity::form_factor::prefix("solve", e))?;
        let n = self.solve.scene()?.elements(self.solve.subdivide)?.len();
        if n > MAX_MATRIX {
            return Err(Error::param(
                "solve.subdivide",
                format!("the matrix view shows at most {MAX_MATRIX} patches, this scene has {n}"),
            ));
        }
        for (name, v) in [("row", self.row), ("column", self.column)] {
            if v as usize >= n {
                return Err(Error::param(
                    name,
                    format!("must be a patch of the scene, 0 ..= {}, got {v}", n - 1),
                ));
            }
        }
        Ok(())
    }
}

/// The system's numbers for one channel.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct MatrixStats {
    pub n: u32,
    pub channel: u32,
    /// The surface of each patch (row).
    pub names: Vec<String>,
    pub areas: Vec<f64>,
    pub rho: Vec<f64>,
    pub e: Vec<f64>,
    /// The solution `B` of this channel (Gaussian elimination).
    pub b: Vec<f64>,
    /// `I − ρF`, row-major.
    pub matrix: Vec<f64>,
    /// `Σ_j F_ij` per row.
    pub row_sums: Vec<f64>,
    pub row: u32,
    pub column: u32,
    /// For the selected row `i`: `Σ_j F_ij B_j` (what patch `i` gathers) and `((I − ρF) B)_i`,
    /// which is `E_i` up to rounding.
    pub gathered: f64,
    pub lhs: f64,
    /// `F_ij` and `F_ji` of the selected cell, and `A_i F_ij − A_j F_ji` (reciprocity).
    pub f_ij: f64,
    pub f_ji: f64,
    pub reciprocity: f64,
}

/// The matrix of `p`'s problem and its solution.
pub fn matrix(p: &MatrixRequest) -> Result<MatrixStats, Error> {
    let scene = p.solve.scene()?;
    let elements = scene.elements(p.solve.subdivide)?;
    let n = elements.len();
    let ff = compute(&scene, &elements, &p.solve.method())?;
    let (rho, emission) = super::problem::materials(&elements);
    let system = System {
        n,
        f: ff.f,
        rho,
        emission,
        area: elements.areas(),
    };
    let solution = direct::solve(&system, &SolveOptions::default())?;
    let c = p.channel.min(2) as usize;
    let (i, j) = (p.row as usize, p.column as usize);
    let (fij, fji) = (system.f[i * n + j], system.f[j * n + i]);
    let m = system.matrix(c);
    let gathered: f64 = (0..n).map(|k| system.f[i * n + k] * solution.b[k][c]).sum();
    let lhs: f64 = (0..n).map(|k| m[i * n + k] * solution.b[k][c]).sum();
    Ok(MatrixStats {
        n: n as u32,
        channel: c as u32,
        names: elements
            .elements
            .iter()
            .map(|e| scene.patches[e.source].name.clone())
            .collect(),
        areas: system.area.clone(),
        rho: system.rho.iter().map(|r| r[c]).collect(),
        e: system.emission.iter().map(|e| e[c]).collect(),
        b: solution.b.iter().map(|b| b[c]).collect(),
        matrix: m,
        gathered,
        lhs,
        row_sums: (0..n).map(|i| system.row(i).iter().sum()).collect(),
        row: p.row,
        column: p.column,
        f_ij: fij,
        f_ji: fji,
        reciprocity: system.area[i] * fij - system.area[j] * fji,
    })
}

/// The matrix as a picture for the band `rows` of `width × height`: each cell's `|m_ij|` on the
/// heat scale (square root, so small couplings show), the diagonal's ones white, the selected
/// row and column lighter and the selected cell outlined.
pub fn picture(m: &MatrixStats, width: u32, height: u32, rows: Rows) -> RgbaImage {
    let n = m.n as usize;
    let mut img = RgbaImage::new(width, rows.len());
    let largest = m
        .matrix
        .iter()
        .enumerate()
        .filter(|(k, _)| k / n != k % n)
        .map(|(_, v)| v.abs())
        .fold(0.0f64, f64::max)
        .max(1e-300);
    let cell = |x: u32, y: u32| {
        (
            (x as usize * n / width as usize).min(n - 1),
            (y as usize * n / height as usize).min(n - 1),
        )
    };
    for y in rows.range() {
        for x in 0..width {
            let (j, i) = cell(x, y);
            let v = m.matrix[i * n + j];
            let mut c = if i == j {
                Vec3::splat(0.95)
            } else {
                heat((v.abs() / largest).sqrt())
            };
            let (sel_i, sel_j) = (m.row as usize, m.column as usize);
            if i == sel_i || j == sel_j {
                c = c.lerp(Vec3::new(0.35, 0.75, 1.0), 0.3);
            }
            // The selected cell's border: a pixel whose neighbour is in another cell.
            let border = [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)]
                .iter()
                .any(|&(dx, dy)| {
                    let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                    nx < 0
                        || ny < 0
                        || nx >= width as i64
                        || ny >= height as i64
                        || cell(nx as u32, ny as u32) != (j, i)
                });
            if i == sel_i && j == sel_j && border {
                c = Vec3::new(0.35, 0.85, 1.0);
            }
            img.set_rgb(x, y - rows.begin, c.to_array());
        }
    }
    img
}
