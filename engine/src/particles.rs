//! Disks and their species.
//!
//! Particles are updated lazily (the second box of the notes' Fig. 2): each stores the time `t` at which its position
//! and velocity are exact, and is moved to the present only when one of its events, or a measurement,
//! needs it.
use serde::{Deserialize, Serialize};

use crate::vec2::Vec2;

/// A kind of disk: its mass and diameter.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Species {
    /// Mass m.
    pub mass: f64,
    /// Diameter σ of the hard core.
    pub sigma: f64,
}

impl Species {
    /// The unit disk: m = 1, σ = 1.
    pub const UNIT: Species = Species {
        mass: 1.0,
        sigma: 1.0,
    };
}

/// One disk, as the event loop sees it. Kept small and contiguous: the loop touches little else.
///
/// Its 64 bytes are aligned to a cache line, so that every disk lies in one line: unaligned, most
/// records would straddle two lines, and a load or a prefetch of a disk (the lookahead's, the
/// candidates') would bring only part of it.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[repr(align(64))]
pub struct Particle {
    /// Position at time `t`.
    pub r: Vec2,
    /// Velocity at time `t`.
    pub v: Vec2,
    /// Local clock: the time (relative to the simulation's clock origin) at which `r` and `v` hold.
    pub t: f64,
    /// The time (relative to the same origin) up to which observers have been told of this disk's
    /// flight: later than `t` when a measurement read the flight without moving the disk, so that
    /// observing never changes the stored state, and so never the trajectory.
    pub seen: f64,
    /// Number of velocity changes so far; an event predicted with another disk stores this number and
    /// is stale once it changed.
    pub counter: u32,
    /// Column and row of the algorithm cell the disk belongs to (its centre's cell, kept logically).
    pub cell: [u32; 2],
    /// Index into the species table.
    pub species: u32,
}
