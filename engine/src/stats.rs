//! Error bars from block averages: a run is cut into blocks long enough to be nearly independent, and
//! the standard error of the mean is the spread of the block means over √(blocks).

/// Mean and standard error of the mean of `values` (treated as independent samples).
/// The standard error is `None` for fewer than two values.
///
/// ```
/// let (m, s) = engine::stats::mean_stderr(&[1.0, 2.0, 3.0, 4.0]);
/// assert_eq!(m, 2.5);
/// assert!((s.unwrap() - (5.0f64 / 12.0).sqrt()).abs() < 1e-12);
/// ```
pub fn mean_stderr(values: &[f64]) -> (f64, Option<f64>) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    if values.len() < 2 {
        return (mean, None);
    }
    let var = values.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, Some((var / n).sqrt()))
}

/// A straight line y = intercept + slope·x fitted by weighted least squares, and its χ².
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// Slope (0 when every x is the same).
    pub slope: f64,
    /// Value at x = 0.
    pub intercept: f64,
    /// Σ w (y − line)².
    pub chi2: f64,
}

/// Weighted least squares of a line through (x, y, weight) points (weights 1/σ², or 1 for an
/// unweighted fit).
///
/// ```
/// let l = engine::stats::line_fit(&[(0.0, 1.0, 1.0), (1.0, 3.0, 1.0), (2.0, 5.0, 1.0)]);
/// assert!((l.slope - 2.0).abs() < 1e-15 && (l.intercept - 1.0).abs() < 1e-15 && l.chi2 < 1e-28);
/// ```
pub fn line_fit(points: &[(f64, f64, f64)]) -> Line {
    let sw: f64 = points.iter().map(|p| p.2).sum();
    let mx = points.iter().map(|p| p.2 * p.0).sum::<f64>() / sw;
    let my = points.iter().map(|p| p.2 * p.1).sum::<f64>() / sw;
    let sxx: f64 = points.iter().map(|p| p.2 * (p.0 - mx).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| p.2 * (p.0 - mx) * (p.1 - my)).sum();
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    let intercept = my - slope * mx;
    let chi2 = points
        .iter()
        .map(|p| p.2 * (p.1 - intercept - slope * p.0).powi(2))
        .sum();
    Line {
        slope,
        intercept,
        chi2,
    }
}
