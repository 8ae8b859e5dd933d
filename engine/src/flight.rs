//! Free flight between events: straight lines, or parabolas under uniform gravity (the second box of the notes' Fig. 2).
//!
//! The law of flight is a type parameter of the simulation, so a scene without gravity carries no trace
//! of it on the hot path: [`Free`] is a zero-sized type whose methods compile to the straight-line forms.
use serde::{Deserialize, Serialize};

use crate::prediction::{fall_time, linear_exit_time, rise_time};
use crate::vec2::Vec2;

/// How a disk moves between events.
pub trait Flight: Copy + Send + Sync + 'static {
    /// Acceleration of gravity along −y (zero for free flight).
    fn g(&self) -> f64;

    /// Position and velocity after a time `dt` of flight.
    fn advance(&self, r: Vec2, v: Vec2, dt: f64) -> (Vec2, Vec2);

    /// Time for the vertical coordinate to leave [`lo`, `hi`], and whether through `hi`.
    fn exit_time_y(&self, y: f64, vy: f64, lo: f64, hi: f64) -> Option<(f64, bool)>;
}

/// Straight-line flight: no external field.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct Free;

impl Flight for Free {
    #[inline]
    fn g(&self) -> f64 {
        0.0
    }

    #[inline]
    fn advance(&self, r: Vec2, v: Vec2, dt: f64) -> (Vec2, Vec2) {
        (r + dt * v, v)
    }

    #[inline]
    fn exit_time_y(&self, y: f64, vy: f64, lo: f64, hi: f64) -> Option<(f64, bool)> {
        linear_exit_time(y, vy, lo, hi)
    }
}

/// Parabolic flight under a uniform acceleration `g > 0` pointing to −y.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Gravity {
    /// Acceleration of gravity (positive; it points to −y).
    pub g: f64,
}

impl Flight for Gravity {
    #[inline]
    fn g(&self) -> f64 {
        self.g
    }

    #[inline]
    fn advance(&self, r: Vec2, v: Vec2, dt: f64) -> (Vec2, Vec2) {
        let r = Vec2::new(r.x + v.x * dt, r.y + (v.y - 0.5 * self.g * dt) * dt);
        (r, Vec2::new(v.x, v.y - self.g * dt))
    }

    #[inline]
    fn exit_time_y(&self, y: f64, vy: f64, lo: f64, hi: f64) -> Option<(f64, bool)> {
        if let Some(t) = rise_time(hi - y, vy, self.g) {
            return Some((t, true));
        }
        Some((fall_time(y - lo, vy, self.g), false))
    }
}
