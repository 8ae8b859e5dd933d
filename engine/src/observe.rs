//! Observers: what measurements see of the dynamics, without the event loop knowing about them.
//!
//! The loop calls an [`Observer`] at the three moments that carry information (notes §1.3,
//! "Measurements"): a free flight ends (a particle is brought to the present), two disks exchange an
//! impulse, a disk exchanges momentum and energy with a wall. Between those moments nothing changes but
//! positions along known flights, so time averages integrated over the flights are exact (eq 10), and
//! sums over the exchanges are the integrated fluxes of eq 11. The observer is a type parameter: the
//! unit observer `()` compiles to nothing.
use serde::{Deserialize, Serialize};

use crate::particles::Particle;
use crate::vec2::Vec2;
use crate::walls::Side;

/// Receives the events of the dynamics. Every method has an empty default.
pub trait Observer {
    /// Particle `i` flew freely for a time `dt` from the state `p` (position, velocity and clock at the
    /// start of the flight). Called for every stretch of every trajectory, exactly once.
    fn flight(&mut self, _i: usize, _p: &Particle, _dt: f64) {}

    /// Two disks exchanged an impulse at contact.
    fn collision(&mut self, _c: &Contact) {}

    /// Disk `i`, now in the state `p` (on the wall, velocity after the bounce), hit the wall on `side`,
    /// which gave it momentum `dp` and kinetic energy `de`.
    fn wall(&mut self, _i: usize, _p: &Particle, _side: Side, _dp: Vec2, _de: f64) {}
}

/// One collision as an observer sees it: where it happened and what crossed the line of centres.
#[derive(Clone, Copy, Debug)]
pub struct Contact {
    /// The disk that received `dp`.
    pub i: usize,
    /// Its partner, which received −`dp`.
    pub j: usize,
    /// Centre of `i` at contact.
    pub ri: Vec2,
    /// r_i − r_j at contact (nearest periodic image), so the centre of `j` is `ri − r`.
    pub r: Vec2,
    /// Impulse on `i`.
    pub dp: Vec2,
    /// Kinetic energy gained by `i`; `j` gained −`de` − `du` (energy is conserved).
    pub de: f64,
    /// Change of the pair's potential energy (nonzero only when a stepped potential is crossed).
    pub du: f64,
}

impl Observer for () {}

/// Time-weighted histogram of disk speeds: each bin accumulates the particle-time spent at speeds in
/// it. Exact for straight flights (speed constant between events); not for flights under gravity.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SpeedHistogram {
    /// Bin width.
    pub width: f64,
    /// Particle-time per bin; speeds beyond the last bin go to `overflow`.
    pub bins: Vec<f64>,
    /// Particle-time at speeds past the last bin.
    pub overflow: f64,
}

impl SpeedHistogram {
    /// `n` bins of width `width` from speed 0.
    pub fn new(n: usize, width: f64) -> Self {
        SpeedHistogram {
            width,
            bins: vec![0.0; n],
            overflow: 0.0,
        }
    }

    /// Total particle-time recorded.
    pub fn total(&self) -> f64 {
        self.bins.iter().sum::<f64>() + self.overflow
    }

    /// Probability density per bin (normalised over all recorded time, overflow included).
    pub fn density(&self) -> Vec<f64> {
        let norm = self.total() * self.width;
        self.bins.iter().map(|b| b / norm).collect()
    }
}

impl Observer for SpeedHistogram {
    #[inline]
    fn flight(&mut self, _i: usize, p: &Particle, dt: f64) {
        let k = (p.v.norm() / self.width) as usize;
        match self.bins.get_mut(k) {
            Some(b) => *b += dt,
            None => self.overflow += dt,
        }
    }
}
