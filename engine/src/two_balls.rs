//! Problem 1.1: two point masses on a vertical line under gravity. Ball 1 (mass m₁) is below ball 2
//! (mass m₂ = R m₁); they collide elastically with each other, and ball 1 bounces elastically off the
//! floor at x = 0.
//!
//! Units: m₁ = 1, g = 1, and the total energy E = ½v₁² + ½Rv₂² + x₁ + Rx₂ = 1. At a floor hit x₁ = 0,
//! so ½Rv₂² + Rx₂ ≤ 1: the Poincaré section (x₂, v₂) lies under the parabola x₂ = 1/R − v₂²/2.
//!
//! Both balls fall with the same acceleration, so their separation changes linearly and the collision
//! time is a division. The floor time is the stable root of a quadratic ([`fall_time`]). The flights are
//! exact, and energy is conserved to round-off. [`Stepped`] is the alternative that the chapter
//! compares with: a fixed time step with contact detection, by explicit Euler or by velocity Verlet.

use crate::error::InputError;
use crate::prediction::fall_time;

/// What the next event is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Event {
    /// Ball 1 hits the floor.
    Floor,
    /// The balls collide.
    Collision,
}

/// The bounding parabola of the section: the highest x₂ reachable at a floor hit with velocity v₂.
pub fn parabola(r: f64, v2: f64) -> f64 {
    1.0 / r - 0.5 * v2 * v2
}

/// Checks R = m₂/m₁.
pub fn check_mass_ratio(r: f64) -> Result<(), InputError> {
    if r.is_finite() && r > 0.0 && (1e-6..=1e6).contains(&r) {
        Ok(())
    } else {
        Err(InputError::range("r", r, "1e-6 ≤ R = m₂/m₁ ≤ 1e6"))
    }
}

/// The state of the two balls: heights, velocities and time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoBalls {
    /// Heights x₁ ≤ x₂.
    pub x: [f64; 2],
    /// Velocities.
    pub v: [f64; 2],
    /// Mass ratio R = m₂/m₁.
    pub r: f64,
    /// Time.
    pub t: f64,
}

impl TwoBalls {
    /// Ball 1 leaving the floor upwards, ball 2 at height `x2` with velocity `v2`; ball 1's speed makes
    /// E = 1. The point (x₂, v₂) must lie strictly under the parabola, with x₂ ≥ 0.
    pub fn leaving_floor(r: f64, x2: f64, v2: f64) -> Result<Self, InputError> {
        check_mass_ratio(r)?;
        let top = parabola(r, v2);
        if !(x2 >= 0.0 && x2 < top) {
            return Err(InputError::range(
                "x2",
                x2,
                format!("0 ≤ x₂ < 1/R − v₂²/2 = {top} (E = 1)"),
            ));
        }
        let v1 = (2.0 * (1.0 - r * x2) - r * v2 * v2).sqrt();
        Ok(TwoBalls {
            x: [0.0, x2],
            v: [v1, v2],
            r,
            t: 0.0,
        })
    }

    /// Total energy (m₁ = g = 1).
    pub fn energy(&self) -> f64 {
        0.5 * self.v[0] * self.v[0]
            + 0.5 * self.r * self.v[1] * self.v[1]
            + self.x[0]
            + self.r * self.x[1]
    }

    /// The energy the section point stands for: ball 1 on the floor with its present velocity, ball 2
    /// where it is, ½v₁² + ½Rv₂² + Rx₂. Equal to E when ball 1 is exactly at the floor; a contact
    /// detected late (ball 1 below the floor) shows here as an error.
    pub fn section_energy(&self) -> f64 {
        0.5 * self.v[0] * self.v[0] + 0.5 * self.r * self.v[1] * self.v[1] + self.r * self.x[1]
    }

    // ANCHOR: next_event
    /// Time to the next event, and which.
    pub fn next_event(&self) -> (f64, Event) {
        let floor = fall_time(self.x[0], self.v[0], 1.0);
        let closing = self.v[0] - self.v[1];
        let gap = self.x[1] - self.x[0];
        if closing > 0.0 && gap / closing < floor {
            (gap / closing, Event::Collision)
        } else {
            (floor, Event::Floor)
        }
    }

    // ANCHOR_END: next_event

    /// Moves both balls by `dt` along their parabolas.
    fn fly(&mut self, dt: f64) {
        for k in 0..2 {
            self.x[k] += (self.v[k] - 0.5 * dt) * dt;
            self.v[k] -= dt;
        }
        self.t += dt;
    }

    /// Advances to the next event and applies it.
    pub fn step(&mut self) -> Event {
        let (dt, event) = self.next_event();
        self.fly(dt);
        match event {
            Event::Floor => {
                self.x[0] = 0.0;
                self.v[0] = -self.v[0];
            }
            Event::Collision => {
                self.x[0] = self.x[1];
                self.v = collide(self.v, self.r);
            }
        }
        event
    }

    /// Runs until ball 1 has hit the floor `hits` times, returning (x₂, v₂) at each hit.
    pub fn section(&mut self, hits: usize) -> Vec<(f64, f64)> {
        let mut points = Vec::with_capacity(hits);
        while points.len() < hits {
            if self.step() == Event::Floor {
                points.push((self.x[1], self.v[1]));
            }
        }
        points
    }
}

/// Velocities after an elastic collision of masses 1 and R.
fn collide([v1, v2]: [f64; 2], r: f64) -> [f64; 2] {
    let m = 1.0 + r;
    [
        ((1.0 - r) * v1 + 2.0 * r * v2) / m,
        ((r - 1.0) * v2 + 2.0 * v1) / m,
    ]
}

/// How a fixed-step integrator moves the balls through one step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    /// x += v dt, then v −= g dt: the first thing one writes. Gains ½g²dt² of energy per step.
    Euler,
    /// Velocity Verlet, exact for a uniform field: only the contacts are approximate.
    Verlet,
}

/// The same two balls integrated with a fixed time step, with contacts found at the end of each step
/// and resolved there. Ball 1 below the floor moving down is reflected; balls that have passed each
/// other while approaching collide. A contact is late by up to one step.
#[derive(Clone, Copy, Debug)]
pub struct Stepped {
    /// The state (time advances in steps of `dt`).
    pub balls: TwoBalls,
    /// Time step.
    pub dt: f64,
    /// Integrator of the flights.
    pub scheme: Scheme,
    /// Steps taken.
    pub steps: u64,
}

impl Stepped {
    /// Starts from `balls` with time step `dt`.
    pub fn new(balls: TwoBalls, dt: f64, scheme: Scheme) -> Result<Self, InputError> {
        if !(dt > 0.0 && dt <= 1.0) {
            return Err(InputError::range("dt", dt, "0 < dt ≤ 1"));
        }
        Ok(Stepped {
            balls,
            dt,
            scheme,
            steps: 0,
        })
    }

    /// One step; true when ball 1 hit the floor during it.
    pub fn step(&mut self) -> bool {
        let b = &mut self.balls;
        match self.scheme {
            Scheme::Verlet => b.fly(self.dt),
            Scheme::Euler => {
                for k in 0..2 {
                    b.x[k] += b.v[k] * self.dt;
                    b.v[k] -= self.dt;
                }
                b.t += self.dt;
            }
        }
        self.steps += 1;
        if b.x[0] > b.x[1] && b.v[0] > b.v[1] {
            b.v = collide(b.v, b.r);
        }
        if b.x[0] < 0.0 && b.v[0] < 0.0 {
            b.v[0] = -b.v[0];
            return true;
        }
        false
    }

    /// Runs until `hits` floor hits, returning (x₂, v₂) at each.
    pub fn section(&mut self, hits: usize) -> Vec<(f64, f64)> {
        let mut points = Vec::with_capacity(hits);
        while points.len() < hits {
            if self.step() {
                points.push((self.balls.x[1], self.balls.v[1]));
            }
        }
        points
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_collision_conserves_momentum_and_energy() {
        let (v, r) = ([1.3, -0.4], 3.0);
        let w = collide(v, r);
        assert!((v[0] + r * v[1] - w[0] - r * w[1]).abs() < 1e-15);
        let e = |v: [f64; 2]| v[0] * v[0] + r * v[1] * v[1];
        assert!((e(v) - e(w)).abs() < 1e-14);
    }

    #[test]
    fn a_start_above_the_parabola_is_refused() {
        assert!(TwoBalls::leaving_floor(3.0, 0.34, 0.0).is_err());
        assert!(TwoBalls::leaving_floor(3.0, 0.3, 0.0).is_ok());
        assert!(TwoBalls::leaving_floor(0.0, 0.1, 0.0).is_err());
    }
}
