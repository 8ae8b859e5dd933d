//! The four sides of the box and what a disk meeting one of them does (notes §1.3, "The Simulations").
//!
//! - specular: the normal velocity is reversed (adiabatic slip wall);
//! - thermal slip: tangential velocity kept, normal speed drawn from the *flux-weighted* Maxwellian
//!   v_n = √(−2 (k_B T/m) ln U), U uniform in (0, 1]. Particles leaving a wall at temperature T carry the
//!   distribution of those crossing a plane in a gas at T, which is weighted by |v_n|; drawing |N(0, T/m)|
//!   instead imposes a lower temperature (the classic bug, tested in `tests/`);
//! - thermal non-slip: normal as above, tangential drawn from N(0, k_B T/m);
//! - moving thermal non-slip: as non-slip, plus the wall's own velocity on the tangential component;
//! - profiled thermal non-slip: as non-slip, at a temperature that varies along the wall (the lateral
//!   walls of the thermal-slip experiment, §2.7), tabulated in the scene (see [`profile_temperature`]);
//! - periodic: the disk re-enters through the opposite side; collisions across the boundary are real.
use serde::{Deserialize, Serialize};

use crate::error::InputError;
use crate::vec2::Vec2;
use rand::{Rng, RngExt};
use rand_distr::{Distribution, StandardNormal};

/// A side of the box. The box is [0, L_X] × [0, L_Y]; bottom is y = 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Side {
    /// x = 0.
    Left = 0,
    /// x = L_X.
    Right = 1,
    /// y = 0.
    Bottom = 2,
    /// y = L_Y.
    Top = 3,
}

impl Side {
    /// All four sides, in index order.
    pub const ALL: [Side; 4] = [Side::Left, Side::Right, Side::Bottom, Side::Top];

    /// The side of `axis` (0 = x, 1 = y), lower or upper.
    pub fn of(axis: usize, upper: bool) -> Side {
        Side::ALL[2 * axis + usize::from(upper)]
    }

    /// 0 for the vertical sides (normal along x), 1 for bottom and top.
    pub fn axis(self) -> usize {
        self as usize / 2
    }

    /// Whether this is the side at the far end of its axis (right or top).
    pub fn is_upper(self) -> bool {
        self as usize % 2 == 1
    }

    /// The opposite side.
    pub fn opposite(self) -> Side {
        Side::ALL[self as usize ^ 1]
    }
}

/// What a side of the box does to a disk that reaches it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Wall {
    /// Normal velocity reversed.
    Specular,
    /// Tangential velocity kept, normal speed thermalised at `temperature`.
    ThermalSlip {
        /// Wall temperature k_B T (in units of the reference temperature).
        temperature: f64,
    },
    /// Both components thermalised at `temperature`.
    ThermalNonSlip {
        /// Wall temperature.
        temperature: f64,
    },
    /// Both components thermalised in the frame of a wall sliding with tangential `velocity`.
    MovingThermal {
        /// Wall temperature.
        temperature: f64,
        /// Tangential velocity of the wall (along +x for bottom/top, +y for left/right).
        velocity: f64,
    },
    /// Both components thermalised at the temperature the scene's profile for this side gives at the
    /// point of the hit ([`profile_temperature`]).
    ProfiledNonSlip,
    /// Opposite sides identified.
    Periodic,
}

impl Wall {
    /// The wall temperature, if the wall is thermal.
    pub fn temperature(self) -> Option<f64> {
        match self {
            Wall::ThermalSlip { temperature }
            | Wall::ThermalNonSlip { temperature }
            | Wall::MovingThermal { temperature, .. } => Some(temperature),
            Wall::Specular | Wall::ProfiledNonSlip | Wall::Periodic => None,
        }
    }

    /// Velocity of a disk of mass `m` leaving this wall, which it reached with velocity `v` on `side`.
    /// Not called for periodic sides.
    pub fn bounce<R: Rng>(self, side: Side, v: Vec2, m: f64, rng: &mut R) -> Vec2 {
        let n = side.axis();
        let t = 1 - n;
        let inward = if side.is_upper() { -1.0 } else { 1.0 };
        let mut out = v;
        match self {
            Wall::Specular => *out.get_mut(n) = inward * v.get(n).abs(),
            Wall::ThermalSlip { temperature } => {
                *out.get_mut(n) = inward * flux_weighted_speed(temperature / m, rng);
            }
            Wall::ThermalNonSlip { temperature } => {
                *out.get_mut(n) = inward * flux_weighted_speed(temperature / m, rng);
                *out.get_mut(t) = gaussian(temperature / m, rng);
            }
            Wall::MovingThermal {
                temperature,
                velocity,
            } => {
                *out.get_mut(n) = inward * flux_weighted_speed(temperature / m, rng);
                *out.get_mut(t) = velocity + gaussian(temperature / m, rng);
            }
            Wall::ProfiledNonSlip => {
                unreachable!("a profiled wall bounces as ThermalNonSlip at its local temperature")
            }
            Wall::Periodic => unreachable!("a periodic side has no bounce"),
        }
        out
    }
}

/// The temperature of a profiled wall at fraction `s` ∈ [0, 1] of its length (from the bottom for the
/// left and right sides, from the left for the bottom and top): `samples` are the temperatures at the
/// centres of equal segments of the wall (e.g. the rows of a measured profile), interpolated linearly
/// between centres and held constant beyond the first and the last.
///
/// ```
/// use engine::walls::profile_temperature;
/// let t = [1.0, 0.5];
/// assert_eq!(profile_temperature(&t, 0.1), 1.0);
/// assert_eq!(profile_temperature(&t, 0.5), 0.75);
/// assert_eq!(profile_temperature(&t, 0.9), 0.5);
/// ```
pub fn profile_temperature(samples: &[f64], s: f64) -> f64 {
    let x = s * samples.len() as f64 - 0.5;
    if x <= 0.0 {
        return samples[0];
    }
    let k = x.floor() as usize;
    if k + 1 >= samples.len() {
        return samples[samples.len() - 1];
    }
    let w = x - k as f64;
    (1.0 - w) * samples[k] + w * samples[k + 1]
}

/// Checks the temperature profiles of a scene against its walls: a profiled side needs at least one
/// temperature, each > 0 and finite; any other side takes none.
pub fn validate_profiles(walls: &Walls, profiles: &[Vec<f64>; 4]) -> Result<(), InputError> {
    for side in Side::ALL {
        let p = &profiles[side as usize];
        if walls.side(side) == Wall::ProfiledNonSlip {
            if p.is_empty() {
                return Err(InputError::range(
                    "wall temperature profile",
                    format!("none on {side:?}"),
                    "at least one temperature",
                ));
            }
            if let Some(&t) = p.iter().find(|t| !(**t > 0.0 && t.is_finite())) {
                return Err(InputError::range(
                    "wall temperature profile",
                    t,
                    "T > 0 (finite)",
                ));
            }
        } else if !p.is_empty() {
            return Err(InputError::Contradiction(format!(
                "walls: a temperature profile is given for {side:?}, which is {:?}, not ProfiledNonSlip",
                walls.side(side)
            )));
        }
    }
    Ok(())
}

/// Speed normal to a thermal wall: density ∝ v exp(−v²/2θ) on v > 0, θ = k_B T/m.
fn flux_weighted_speed<R: Rng>(theta: f64, rng: &mut R) -> f64 {
    // 1 − U is uniform in (0, 1], so the logarithm is finite.
    let u: f64 = 1.0 - rng.random::<f64>();
    (-2.0 * theta * u.ln()).sqrt()
}

fn gaussian<R: Rng>(theta: f64, rng: &mut R) -> f64 {
    let z: f64 = StandardNormal.sample(rng);
    theta.sqrt() * z
}

/// The four sides of the box, indexed by [`Side`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Walls(pub [Wall; 4]);

impl Walls {
    /// All four sides periodic.
    pub fn periodic() -> Self {
        Walls([Wall::Periodic; 4])
    }

    /// All four sides specular.
    pub fn specular() -> Self {
        Walls([Wall::Specular; 4])
    }

    /// Sides given as left, right, bottom, top.
    pub fn new(left: Wall, right: Wall, bottom: Wall, top: Wall) -> Self {
        Walls([left, right, bottom, top])
    }

    /// The wall on `side`.
    pub fn side(&self, side: Side) -> Wall {
        self.0[side as usize]
    }

    /// Whether the axis (0 = x, 1 = y) is periodic.
    pub fn periodic_axis(&self, axis: usize) -> bool {
        self.0[2 * axis] == Wall::Periodic
    }

    /// Checks that periodic sides come in opposite pairs and that thermal walls have T > 0.
    pub fn validate(&self) -> Result<(), InputError> {
        for axis in 0..2 {
            let (lo, hi) = (self.0[2 * axis], self.0[2 * axis + 1]);
            if (lo == Wall::Periodic) != (hi == Wall::Periodic) {
                let pair = if axis == 0 {
                    "left/right"
                } else {
                    "bottom/top"
                };
                return Err(InputError::Contradiction(format!(
                    "walls: a periodic side needs a periodic opposite side ({pair} are {lo:?} and {hi:?})"
                )));
            }
        }
        for wall in self.0 {
            if let Some(t) = wall.temperature()
                && !(t > 0.0 && t.is_finite())
            {
                return Err(InputError::range("wall temperature", t, "T > 0 (finite)"));
            }
            if let Wall::MovingThermal { velocity, .. } = wall
                && !velocity.is_finite()
            {
                return Err(InputError::range(
                    "wall velocity",
                    velocity,
                    "a finite number",
                ));
            }
        }
        Ok(())
    }
}
