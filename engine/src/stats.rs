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
