//! # engine: event-driven molecular dynamics of hard disks
//!
//! The simulator of Marín, Risso & Cordero (1993) described in §1.3 of Cordero & Risso, *Microscopic
//! Computer Simulation of Fluids*: disks that fly freely (or fall, under gravity) between discrete
//! events, a future event list made of one short list per disk and a complete binary tree over their
//! minima, algorithm cells with cell-crossing events, and lazily updated particle clocks.
//!
//! ```
//! use engine::{init, AreaDensity, DiskCount, Free, Scene, Simulation, Walls};
//! use rand::SeedableRng;
//! let n = DiskCount::new(100).unwrap();
//! let l = init::square_box_side(n, AreaDensity::new(0.3).unwrap(), 1.0);
//! let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
//! let r = init::positions(n, [l, l], [true, true], 1.0, init::Placement::Triangular, &mut rng).unwrap();
//! let disks = init::disks_of_one_species(&r, 1.0, 1.0, &mut rng);
//! let mut sim: Simulation = Simulation::new(&Scene::new(l, l, Walls::periodic()), &disks, Free, 1).unwrap();
//! sim.run_collisions(10_000, &mut ());
//! assert!((sim.kinetic_energy() - 100.0).abs() < 1e-9);
//! ```
#![warn(missing_docs)]

pub mod bouncer;
pub mod cells;
pub mod error;
pub mod fel;
pub mod flight;
pub mod grad_couette;
pub mod hydrostatics;
pub mod init;
pub mod maxwellization;
pub mod memory;
pub mod mesh;
pub mod observe;
pub mod params;
pub mod particles;
pub mod potential;
pub mod prediction;
mod reorder;
pub mod rods;
pub mod simulation;
pub mod soft;
pub mod stats;
pub mod theory;
pub mod tonks;
pub mod two_balls;
pub mod vec2;
pub mod walls;

pub use error::InputError;
pub use fel::{Calendar, Cbt, Cbt4, EventQueue, LazyHeap, LinearScan};
pub use flight::{Flight, Free, Gravity};
pub use mesh::{Block, Fields, Mesh};
pub use observe::{Contact, Observer, SpeedHistogram};
pub use params::{AreaDensity, DiskCount};
pub use particles::{Particle, Species};
pub use potential::{PairPotential, Shell, Steps};
pub use simulation::{Counters, Disk, Outcome, Scene, Simulation, WallTally};
pub use vec2::{Tensor2, Vec2};
pub use walls::{Side, Wall, Walls};
