//! Parameters checked once, where they enter. An [`AreaDensity`] is a number in (0, close packing),
//! a [`DiskCount`] a number of disks N ≥ 1 that the event lists can address: a value of either type
//! is valid, so the builders that take one (`init::positions`, `init::square_box_gas`,
//! `init::periodic_lattice_gas`, `init::square_box_side`) do not check it again. A command line
//! parses it straight into the type (both implement `FromStr`), and a bad value is refused there,
//! in one line that names `density` or `n` and its range. A study's own narrower range (a box that
//! needs 16 disks, say) is the study's check, on `DiskCount::get`.
//!
//! A number density (disks per unit area, n = N/A) is a plain `f64` named `number_density`
//! everywhere: the two never share a name.

use crate::error::InputError;
use crate::fel::MAX_DISKS;
use crate::init::CLOSE_PACKING;
use serde::{Deserialize, Serialize};

/// The area density ρ_A = πNσ²/(4A) (eq 2): the fraction of the area the disks cover, in
/// (0, π/(2√3)).
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd, Serialize, Deserialize)]
#[serde(transparent)]
pub struct AreaDensity(f64);

impl AreaDensity {
    /// `rho`, if 0 < ρ_A < π/(2√3) (hexagonal close packing); else the error naming `density`.
    ///
    /// ```
    /// use engine::AreaDensity;
    /// assert_eq!(AreaDensity::new(0.3).unwrap().get(), 0.3);
    /// assert!(AreaDensity::new(0.95).unwrap_err().to_string().contains("close packing"));
    /// assert!("0.0".parse::<AreaDensity>().is_err());
    /// ```
    pub fn new(rho: f64) -> Result<Self, InputError> {
        if rho > 0.0 && rho < CLOSE_PACKING {
            Ok(AreaDensity(rho))
        } else {
            Err(InputError::range(
                "density",
                rho,
                format!("0 < ρ_A < {CLOSE_PACKING:.4} (close packing)"),
            ))
        }
    }

    /// The value.
    pub fn get(self) -> f64 {
        self.0
    }
}

impl std::str::FromStr for AreaDensity {
    type Err = InputError;
    fn from_str(s: &str) -> Result<Self, InputError> {
        let rho = s
            .trim()
            .parse::<f64>()
            .map_err(|_| InputError::range("density", s, "a number, 0 < ρ_A < close packing"))?;
        AreaDensity::new(rho)
    }
}

impl std::fmt::Display for AreaDensity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

/// A number of disks N: at least 1, and below the event lists' limit (`fel::MAX_DISKS`, about
/// 2·10⁹).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(transparent)]
pub struct DiskCount(usize);

impl DiskCount {
    /// `n`, if 1 ≤ n < `MAX_DISKS`; else the error naming `n`.
    ///
    /// ```
    /// use engine::DiskCount;
    /// assert_eq!(DiskCount::new(500).unwrap().get(), 500);
    /// assert!(DiskCount::new(0).unwrap_err().to_string().contains("n ≥ 1"));
    /// assert!("-3".parse::<DiskCount>().is_err());
    /// ```
    pub fn new(n: usize) -> Result<Self, InputError> {
        if (1..MAX_DISKS).contains(&n) {
            Ok(DiskCount(n))
        } else {
            Err(InputError::range(
                "n",
                n,
                format!("n ≥ 1 (and below {MAX_DISKS})"),
            ))
        }
    }

    /// The value.
    pub fn get(self) -> usize {
        self.0
    }

    /// N, or `cap` if that is smaller (and at least 1): the size of a reduced run.
    pub fn at_most(self, cap: usize) -> DiskCount {
        DiskCount(self.0.min(cap.max(1)))
    }
}

impl std::str::FromStr for DiskCount {
    type Err = InputError;
    fn from_str(s: &str) -> Result<Self, InputError> {
        let n = s
            .trim()
            .parse::<usize>()
            .map_err(|_| InputError::range("n", s, "a whole number of disks, n ≥ 1"))?;
        DiskCount::new(n)
    }
}

impl std::fmt::Display for DiskCount {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}
