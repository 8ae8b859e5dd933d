//! Two-dimensional vectors: positions, velocities and impulses of disks.

use derive_more::{Add, AddAssign, Neg, Sub, SubAssign};
use serde::{Deserialize, Serialize};
use std::ops::Mul;

/// A vector in the plane of the box; `x` is horizontal, `y` vertical (gravity points to −y).
/// Sums, differences and negation act on each component.
#[derive(
    Clone,
    Copy,
    Debug,
    Default,
    PartialEq,
    Serialize,
    Deserialize,
    Add,
    Sub,
    Neg,
    AddAssign,
    SubAssign,
)]
pub struct Vec2 {
    /// Horizontal component.
    pub x: f64,
    /// Vertical component.
    pub y: f64,
}

impl Vec2 {
    /// The zero vector.
    pub const ZERO: Vec2 = Vec2 { x: 0.0, y: 0.0 };

    /// A vector from its components.
    pub const fn new(x: f64, y: f64) -> Self {
        Vec2 { x, y }
    }

    /// Scalar product.
    #[inline]
    pub fn dot(self, o: Vec2) -> f64 {
        self.x * o.x + self.y * o.y
    }

    /// Squared length.
    #[inline]
    pub fn norm2(self) -> f64 {
        self.dot(self)
    }

    /// Length.
    #[inline]
    pub fn norm(self) -> f64 {
        self.norm2().sqrt()
    }

    /// Component along `axis` (0 = x, 1 = y).
    #[inline]
    pub fn get(self, axis: usize) -> f64 {
        if axis == 0 { self.x } else { self.y }
    }

    /// Mutable component along `axis` (0 = x, 1 = y).
    #[inline]
    pub fn get_mut(&mut self, axis: usize) -> &mut f64 {
        if axis == 0 { &mut self.x } else { &mut self.y }
    }
}

impl Mul<Vec2> for f64 {
    type Output = Vec2;
    #[inline]
    fn mul(self, v: Vec2) -> Vec2 {
        Vec2::new(self * v.x, self * v.y)
    }
}

/// A 2 × 2 tensor, such as a pressure tensor: `xy` is the flux in direction x of y-momentum.
/// Sums and differences act on each component.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Add, Sub, AddAssign)]
pub struct Tensor2 {
    /// Row x, column x.
    pub xx: f64,
    /// Row x, column y.
    pub xy: f64,
    /// Row y, column x.
    pub yx: f64,
    /// Row y, column y.
    pub yy: f64,
}

impl Tensor2 {
    /// The outer product a ⊗ b (components a_i b_j).
    #[inline]
    pub fn outer(a: Vec2, b: Vec2) -> Self {
        Tensor2 {
            xx: a.x * b.x,
            xy: a.x * b.y,
            yx: a.y * b.x,
            yy: a.y * b.y,
        }
    }

    /// Trace.
    pub fn trace(self) -> f64 {
        self.xx + self.yy
    }

    /// The tensor applied to a vector: (T·v)_i = Σ_j T_ij v_j.
    pub fn dot(self, v: Vec2) -> Vec2 {
        Vec2::new(self.xx * v.x + self.xy * v.y, self.yx * v.x + self.yy * v.y)
    }
}

impl Mul<Tensor2> for f64 {
    type Output = Tensor2;
    fn mul(self, t: Tensor2) -> Tensor2 {
        Tensor2 {
            xx: self * t.xx,
            xy: self * t.xy,
            yx: self * t.yx,
            yy: self * t.yy,
        }
    }
}
