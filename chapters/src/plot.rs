//! Line and point charts with error bars, written as PNG and SVG with an embedded font (DejaVu Sans),
//! so no system font is needed: a fresh machine has none.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A continuous curve (theory).
    Line,
    /// Markers with optional error bars (data).
    Points,
    /// Single-pixel dots, for dense scatter plots (Poincaré sections, bifurcation diagrams).
    Dots,
}

/// One series of a chart.
pub struct Series {
    /// Legend label (an empty label leaves the series out of the legend).
    pub label: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Error bar (one standard error) per point, if any.
    pub errors: Option<Vec<f64>>,
    /// Drawing style.
    pub style: Style,
}

impl Series {
    /// A theory curve.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            errors: None,
            style: Style::Line,
        }
    }

    /// Measured points, with one-standard-error bars if `errors` is given.
    pub fn data(
        label: impl Into<String>,
        points: Vec<(f64, f64)>,
        errors: Option<Vec<f64>>,
    ) -> Self {
        Series {
            label: label.into(),
            points,
            errors,
            style: Style::Points,
        }
    }

    /// A dense scatter of dots.
    pub fn dots(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            errors: None,
            style: Style::Dots,
        }
    }
}

/// A chart: axes with labels (with units) and a legend.
pub struct Chart {
    /// Title.
    pub title: String,
    /// x axis label.
    pub x_label: String,
    /// y axis label.
    pub y_label: String,
    /// Series drawn in order.
    pub series: Vec<Series>,
}

pub(crate) fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

/// The ten colours of the "tab10" palette, in order.
const COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// A figure that can be drawn on any plotters backend, and so written as PNG and SVG alike.
pub trait Figure {
    /// Size in pixels.
    fn size(&self) -> (u32, u32) {
        (900, 600)
    }

    /// Draws the figure on `area`.
    fn draw<DB: DrawingBackend>(
        &self,
        area: DrawingArea<DB, Shift>,
    ) -> Result<(), Box<dyn std::error::Error>>
    where
        DB::ErrorType: 'static;

    /// Writes `<stem>.png` and `<stem>.svg` into `dir`.
    fn write(&self, dir: &Path, stem: &str) -> Result<(), Box<dyn std::error::Error>> {
        register_fonts();
        crate::output::ensure_dir(dir)?;
        let size = self.size();
        let png = dir.join(format!("{stem}.png"));
        let svg = dir.join(format!("{stem}.svg"));
        self.draw(BitMapBackend::new(&png, size).into_drawing_area())?;
        self.draw(SVGBackend::new(&svg, size).into_drawing_area())?;
        Ok(())
    }

    /// The figure drawn inline in a Rust notebook (plotters' evcxr support): evcxr displays the
    /// value of a cell's last expression.
    fn inline(&self) -> plotters::evcxr::SVGWrapper {
        register_fonts();
        plotters::evcxr::evcxr_figure(self.size(), |root| self.draw(root))
    }
}

impl Chart {
    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for s in &self.series {
            for (k, &(x, y)) in s.points.iter().enumerate() {
                let e = s.errors.as_ref().map_or(0.0, |e| e[k]);
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y - e);
                y1 = y1.max(y + e);
            }
        }
        let pad = |a: f64, b: f64| {
            let d = if b > a { 0.05 * (b - a) } else { 1.0 };
            (a - d, b + d)
        };
        (pad(x0, x1), pad(y0.min(0.0).max(y0 - (y1 - y0)), y1))
    }

    /// The corner of the plotting area (`width` × `height` pixels, spanning `ranges`) where the
    /// legend hides the fewest points: the upper right unless another corner hides fewer.
    fn legend_corner(
        &self,
        ((x0, x1), (y0, y1)): ((f64, f64), (f64, f64)),
        (width, height): (u32, u32),
    ) -> SeriesLabelPosition {
        let labelled = self.series.iter().filter(|s| !s.label.is_empty());
        let chars = labelled.clone().map(|s| s.label.chars().count()).max();
        // the legend's size, as drawn with 16-pixel labels, in fractions of the plotting area
        let w = (40.0 + 9.0 * chars.unwrap_or(0) as f64) / width.max(1) as f64;
        let h = (12.0 + 22.0 * labelled.count() as f64) / height.max(1) as f64;
        let hidden = |right: bool, upper: bool| {
            let points = self.series.iter().flat_map(|s| s.points.iter());
            points
                .filter(|&&(x, y)| {
                    let (u, v) = ((x - x0) / (x1 - x0), (y - y0) / (y1 - y0));
                    let across = if right { u > 1.0 - w } else { u < w };
                    let along = if upper { v > 1.0 - h } else { v < h };
                    across && along
                })
                .count()
        };
        [
            (SeriesLabelPosition::UpperRight, true, true),
            (SeriesLabelPosition::UpperLeft, false, true),
            (SeriesLabelPosition::LowerRight, true, false),
            (SeriesLabelPosition::LowerLeft, false, false),
        ]
        .into_iter()
        .min_by_key(|&(_, right, upper)| hidden(right, upper))
        .map_or(SeriesLabelPosition::UpperRight, |(corner, _, _)| corner)
    }
}

impl Figure for Chart {
    fn draw<DB: DrawingBackend>(
        &self,
        area: DrawingArea<DB, Shift>,
    ) -> Result<(), Box<dyn std::error::Error>>
    where
        DB::ErrorType: 'static,
    {
        area.fill(&WHITE)?;
        let ((x0, x1), (y0, y1)) = self.ranges();
        let mut chart = ChartBuilder::on(&area)
            .caption(&self.title, ("sans-serif", 24))
            .margin(15)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .draw()?;
        for (k, s) in self.series.iter().enumerate() {
            let colour = COLOURS[k % COLOURS.len()];
            let drawn = match s.style {
                Style::Line => chart.draw_series(LineSeries::new(
                    s.points.iter().copied(),
                    colour.stroke_width(2),
                ))?,
                Style::Points => {
                    if let Some(errors) = &s.errors {
                        chart.draw_series(s.points.iter().zip(errors).map(|(&(x, y), &e)| {
                            ErrorBar::new_vertical(x, y - e, y, y + e, colour.filled(), 6)
                        }))?;
                    }
                    chart
                        .draw_series(s.points.iter().map(|&p| Circle::new(p, 3, colour.filled())))?
                }
                Style::Dots => {
                    chart.draw_series(s.points.iter().map(|&p| Pixel::new(p, colour.filled())))?
                }
            };
            if s.label.is_empty() {
                continue;
            }
            let style = s.style;
            drawn.label(&s.label).legend(move |(x, y)| match style {
                Style::Line => {
                    PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2)).into_dyn()
                }
                _ => Circle::new((x + 10, y), 4, colour.filled()).into_dyn(),
            });
        }
        if self.series.iter().any(|s| !s.label.is_empty()) {
            let ranges = ((x0, x1), (y0, y1));
            let corner = self.legend_corner(ranges, chart.plotting_area().dim_in_pixel());
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .label_font(("sans-serif", 16))
                .position(corner)
                .draw()?;
        }
        area.present()?;
        Ok(())
    }
}

/// Several charts side by side, in rows of `columns`.
pub struct Panels {
    /// The charts, row by row.
    pub charts: Vec<Chart>,
    /// Charts per row.
    pub columns: usize,
}

impl Figure for Panels {
    fn size(&self) -> (u32, u32) {
        let rows = self.charts.len().div_ceil(self.columns);
        (600 * self.columns as u32, 450 * rows as u32)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        area: DrawingArea<DB, Shift>,
    ) -> Result<(), Box<dyn std::error::Error>>
    where
        DB::ErrorType: 'static,
    {
        let rows = self.charts.len().div_ceil(self.columns);
        for (chart, cell) in self
            .charts
            .iter()
            .zip(area.split_evenly((rows, self.columns)))
        {
            chart.draw(cell)?;
        }
        area.present()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chart(points: Vec<(f64, f64)>) -> Chart {
        Chart {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: vec![
                Series::data("falling", points, None),
                Series::data("", vec![(0.0, 0.0), (1.0, 1.0)], None),
            ],
        }
    }

    #[test]
    fn the_legend_goes_to_the_corner_that_hides_the_fewest_points() {
        let at = |c: &Chart| c.legend_corner(c.ranges(), (800, 500));
        // a falling curve leaves the upper right free, where the legend goes by default
        let falling = chart((0..50).map(|k| (k as f64, 50.0 - k as f64)).collect());
        assert!(matches!(at(&falling), SeriesLabelPosition::UpperRight));
        // points in the right corners and the lower left send it to the upper left, which has
        // one
        let crowded: Vec<(f64, f64)> = (0..20)
            .flat_map(|k| {
                let x = 0.1 * k as f64;
                [(45.0 + x, 49.0), (45.0 + x, 1.0), (x, 0.5)]
            })
            .chain([(0.0, 50.0)])
            .collect();
        assert!(matches!(
            at(&chart(crowded)),
            SeriesLabelPosition::UpperLeft
        ));
    }
}
