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

/// What χ²/dof is expected to be when each of `terms` residuals is divided by an error bar from
/// `blocks` block means, and the model is right: each term ((mean − truth)/stderr)² is Student's t²
/// with ν = blocks − 1 degrees of freedom, of mean ν/(ν − 2) and variance
/// 2ν²(ν − 1)/((ν − 2)²(ν − 4)). Returns the mean and the spread of the average of `terms`
/// independent terms (the spread is infinite below 6 blocks, the mean below 4). With exact error
/// bars it would be 1 ± √(2/terms); with 20 blocks it is 1.118 ± 1.73/√terms.
///
/// ```
/// let (m, s) = engine::stats::block_chi2_expected(20, 100);
/// assert!((m - 19.0 / 17.0).abs() < 1e-12 && (s - 0.173).abs() < 1e-3);
/// ```
pub fn block_chi2_expected(blocks: usize, terms: usize) -> (f64, f64) {
    let nu = blocks as f64 - 1.0;
    let mean = if nu > 2.0 {
        nu / (nu - 2.0)
    } else {
        f64::INFINITY
    };
    let variance = if nu > 4.0 {
        2.0 * nu * nu * (nu - 1.0) / ((nu - 2.0).powi(2) * (nu - 4.0))
    } else {
        f64::INFINITY
    };
    (mean, (variance / terms as f64).sqrt())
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

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};

    #[test]
    fn block_error_bars_make_the_chi2_of_the_right_law_student_like() {
        // 400 histograms of 100 bins, each bin's mean and error bar from 20 blocks of unit
        // Gaussian noise about the truth, 0
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(5);
        let (blocks, bins, trials) = (20, 100, 400);
        let per_trial: Vec<f64> = (0..trials)
            .map(|_| {
                (0..bins)
                    .map(|_| {
                        let x: Vec<f64> = (0..blocks)
                            .map(|_| StandardNormal.sample(&mut rng))
                            .collect();
                        let (m, e) = mean_stderr(&x);
                        (m / e.unwrap()).powi(2)
                    })
                    .sum::<f64>()
                    / bins as f64
            })
            .collect();
        let (mean, stderr) = mean_stderr(&per_trial);
        let (expected, spread) = block_chi2_expected(blocks, bins);
        // the mean over trials: 1.118 within 4 of its error bars (spread/√trials = 0.009)
        assert!(
            (mean - expected).abs() < 4.0 * spread / (trials as f64).sqrt(),
            "{mean}"
        );
        // the naive 1 ± √(2/bins) is rejected: 1 lies 13 error bars below
        assert!((mean - 1.0) / stderr.unwrap() > 8.0, "{mean} ± {stderr:?}");
        // and the spread of one trial is the Student one, not √(2/bins) = 0.14
        let sd = stderr.unwrap() * (trials as f64).sqrt();
        assert!(
            (sd / spread - 1.0).abs() < 0.2,
            "spread {sd} against {spread}"
        );
    }
}
