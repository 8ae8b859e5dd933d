//! Hydrodynamic fields measured on the observation mesh (engine::mesh), as the studies write them:
//! CSV tables of cells and of row or column profiles (mean and block standard error of every field),
//! and maps of a scalar field with the arrows of a vector field over it.

use crate::output::write_csv;
use crate::plot::Figure;
use engine::Vec2;
use engine::mesh::{Block, Fields, Grid, over_blocks};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;
use std::path::{Path, PathBuf};

/// A field and how to read it from [`Fields`].
pub type Quantity = (&'static str, fn(&Fields) -> f64);

/// The fields every table carries, in order (CSV column names). Tensor components follow
/// P_ij = flux in direction i of j-momentum.
pub const QUANTITIES: [Quantity; 17] = [
    ("n", |f| f.number_density),
    ("rho_A", |f| f.area_density),
    ("T", |f| f.temperature),
    ("v_x", |f| f.velocity.x),
    ("v_y", |f| f.velocity.y),
    ("p", |f| f.pressure()),
    ("P_xx", |f| f.pressure_tensor().xx),
    ("P_xy", |f| f.pressure_tensor().xy),
    ("P_yx", |f| f.pressure_tensor().yx),
    ("P_yy", |f| f.pressure_tensor().yy),
    ("P_coll_xx", |f| f.collisional_pressure.xx),
    ("P_coll_yy", |f| f.collisional_pressure.yy),
    ("P_coll_yx", |f| f.collisional_pressure.yx),
    ("q_x", |f| f.heat_flux().x),
    ("q_y", |f| f.heat_flux().y),
    ("q_coll_x", |f| f.collisional_heat_flux.x),
    ("q_coll_y", |f| f.collisional_heat_flux.y),
];

/// Header: the leading coordinate columns, then each quantity followed by its `_stderr`.
fn header(coordinates: &[&str]) -> Vec<String> {
    let mut h: Vec<String> = coordinates.iter().map(|c| c.to_string()).collect();
    for (name, _) in QUANTITIES {
        h.push(name.to_string());
        h.push(format!("{name}_stderr"));
    }
    h
}

/// Mean and standard error over the blocks of every quantity of the region `region(block)`.
fn statistics(blocks: &[Block], region: impl Fn(&Block) -> Fields) -> Vec<f64> {
    let fields: Vec<Fields> = blocks.iter().map(region).collect();
    let mut row = Vec::with_capacity(2 * QUANTITIES.len());
    for (_, q) in QUANTITIES {
        let values: Vec<f64> = fields.iter().map(q).collect();
        let (m, s) = engine::stats::mean_stderr(&values);
        row.push(m);
        row.push(s.unwrap_or(f64::NAN));
    }
    row
}

fn write(dir: &Path, name: &str, header: &[String], rows: &[Vec<f64>]) -> std::io::Result<PathBuf> {
    let h: Vec<&str> = header.iter().map(String::as_str).collect();
    write_csv(dir, name, &h, rows)
}

/// Writes the profile along `axis` as `name`: each mesh row (axis 1, first column `y`) or column (axis
/// 0, first column `x`) averaged over the other direction, for scenes invariant along it.
pub fn write_profile(
    dir: &Path,
    name: &str,
    axis: usize,
    blocks: &[Block],
) -> std::io::Result<PathBuf> {
    let grid = blocks[0].grid;
    let rows: Vec<Vec<f64>> = (0..grid.cells[axis])
        .map(|k| {
            let mut r = vec![grid.centre(axis, k)];
            r.extend(statistics(blocks, |b| {
                if axis == 1 { b.row(k) } else { b.column(k) }
            }));
            r
        })
        .collect();
    write(dir, name, &header(&[["x", "y"][axis]]), &rows)
}

/// Writes every cell as `name`: columns `x`, `y` (cell centre), then the quantities.
pub fn write_cells(dir: &Path, name: &str, blocks: &[Block]) -> std::io::Result<PathBuf> {
    let grid = blocks[0].grid;
    let mut rows = Vec::new();
    for iy in 0..grid.cells[1] {
        for ix in 0..grid.cells[0] {
            let mut r = vec![grid.centre(0, ix), grid.centre(1, iy)];
            r.extend(statistics(blocks, |b| b.cell(ix, iy)));
            rows.push(r);
        }
    }
    write(dir, name, &header(&["x", "y"]), &rows)
}

/// Mean over blocks of a scalar of each cell, row-major.
pub fn cell_means(blocks: &[Block], f: impl Fn(&Fields) -> f64) -> Vec<f64> {
    let grid = blocks[0].grid;
    let mut out = Vec::with_capacity(grid.cells[0] * grid.cells[1]);
    for iy in 0..grid.cells[1] {
        for ix in 0..grid.cells[0] {
            out.push(over_blocks(blocks, |b| f(&b.cell(ix, iy))).0);
        }
    }
    out
}

/// A map of the mesh: each cell coloured by a scalar field, with an arrow per cell for a vector field.
pub struct FieldMap {
    /// Title.
    pub title: String,
    /// The mesh.
    pub grid: Grid,
    /// Name (with units) of the scalar, for the colour bar.
    pub scalar_label: String,
    /// Scalar per cell, row-major from the bottom left.
    pub scalar: Vec<f64>,
    /// Name of the vector field; its arrows are scaled so the longest is 0.9 of a cell.
    pub arrow_label: String,
    /// Vector per cell, row-major (empty for no arrows).
    pub arrows: Vec<Vec2>,
}

impl Figure for FieldMap {
    fn size(&self) -> (u32, u32) {
        let [lx, ly] = self.grid.size;
        let width = 900u32;
        let height = ((width as f64 - 200.0) * ly / lx + 120.0).clamp(300.0, 1400.0) as u32;
        (width, height)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        area: DrawingArea<DB, Shift>,
    ) -> Result<(), Box<dyn std::error::Error>>
    where
        DB::ErrorType: 'static,
    {
        area.fill(&WHITE)?;
        let (map_area, bar_area) = area.split_horizontally(area.dim_in_pixel().0 - 130);
        let [lx, ly] = self.grid.size;
        let [mx, my] = self.grid.cells;
        let (hx, hy) = (self.grid.h(0), self.grid.h(1));
        let finite = self.scalar.iter().copied().filter(|v| v.is_finite());
        let lo = finite.clone().fold(f64::INFINITY, f64::min);
        let hi = finite.fold(f64::NEG_INFINITY, f64::max);
        let hi = if hi > lo { hi } else { lo + 1.0 };
        let longest = self.arrows.iter().map(|a| a.norm()).fold(0.0, f64::max);
        let caption = if self.arrows.is_empty() {
            self.title.clone()
        } else {
            format!(
                "{} (arrows: {}, longest {:.3e})",
                self.title, self.arrow_label, longest
            )
        };
        let mut chart = ChartBuilder::on(&map_area)
            .caption(caption, ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(55)
            .build_cartesian_2d(0.0..lx, 0.0..ly)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("x (σ)")
            .y_desc("y (σ)")
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .draw()?;
        chart.draw_series((0..my).flat_map(|iy| {
            (0..mx).map(move |ix| {
                let v = self.scalar[iy * mx + ix];
                let colour = ViridisRGB.get_color_normalized(v, lo, hi);
                let (x0, y0) = (ix as f64 * hx, iy as f64 * hy);
                Rectangle::new([(x0, y0), (x0 + hx, y0 + hy)], colour.filled())
            })
        }))?;
        if longest > 0.0 {
            let scale = 0.9 * hx.min(hy) / longest;
            for (k, a) in self.arrows.iter().enumerate() {
                let (cx, cy) = (self.grid.centre(0, k % mx), self.grid.centre(1, k / mx));
                let d = scale * *a;
                let (tail, tip) = (
                    (cx - 0.5 * d.x, cy - 0.5 * d.y),
                    (cx + 0.5 * d.x, cy + 0.5 * d.y),
                );
                // two barbs at ±25° behind the tip, a third of the arrow long
                let barb = |angle: f64| {
                    let (s, c) = angle.sin_cos();
                    let b = Vec2::new(-(c * d.x - s * d.y), -(s * d.x + c * d.y));
                    (tip.0 + b.x / 3.0, tip.1 + b.y / 3.0)
                };
                let style = WHITE.stroke_width(2);
                chart.draw_series([
                    PathElement::new([tail, tip], style),
                    PathElement::new([barb(0.44), tip, barb(-0.44)], style),
                ])?;
            }
        }
        self.draw_colour_bar(&bar_area, lo, hi)?;
        area.present()?;
        Ok(())
    }
}

impl FieldMap {
    fn draw_colour_bar<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        lo: f64,
        hi: f64,
    ) -> Result<(), Box<dyn std::error::Error>>
    where
        DB::ErrorType: 'static,
    {
        let mut bar = ChartBuilder::on(area)
            .margin_top(50)
            .margin_bottom(60)
            .margin_right(10)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..1.0, lo..hi)?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&self.scalar_label)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .draw()?;
        let steps = 100;
        bar.draw_series((0..steps).map(|k| {
            let (a, b) = (
                lo + (hi - lo) * k as f64 / steps as f64,
                lo + (hi - lo) * (k + 1) as f64 / steps as f64,
            );
            let colour = ViridisRGB.get_color_normalized(0.5 * (a + b), lo, hi);
            Rectangle::new([(0.0, a), (1.0, b)], colour.filled())
        }))?;
        Ok(())
    }
}
