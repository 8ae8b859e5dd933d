//! A gas between two thermal walls at the same temperature must take that temperature. This fails if
//! the normal velocity is drawn from |N(0, T)| instead of the flux-weighted Maxwellian (DESIGN.md).

use cross_tests::gas_between_walls;
use engine::stats::mean_stderr;
use engine::{Observer, Particle, Wall};

/// Time integral of the kinetic energy of all disks: exact, since speeds only change at events.
#[derive(Default)]
struct KineticIntegral(f64);

impl Observer for KineticIntegral {
    fn flight(&mut self, _i: usize, p: &Particle, dt: f64) {
        self.0 += 0.5 * p.v.norm2() * dt;
    }
}

fn measured_temperature(wall: Wall) -> (f64, f64) {
    // start hot, so that relaxing to T = 1 is something the walls must do
    let mut sim = gas_between_walls(wall, wall, 2.0, engine::Free, 9);
    sim.run_collisions(200_000, &mut ());
    let mut blocks = Vec::new();
    for _ in 0..20 {
        let mut k = KineticIntegral::default();
        sim.sync(&mut k);
        let (k0, t0) = (k.0, sim.time());
        sim.run_collisions(20_000, &mut k);
        sim.sync(&mut k);
        blocks.push((k.0 - k0) / ((sim.time() - t0) * sim.len() as f64)); // 2K/(dN), d = 2
    }
    let (t, s) = mean_stderr(&blocks);
    (t, s.unwrap())
}

#[test]
fn thermal_slip_walls_at_t1_give_a_gas_at_t1() {
    let (t, s) = measured_temperature(Wall::ThermalSlip { temperature: 1.0 });
    assert!((t - 1.0).abs() < 4.0 * s && s < 0.01, "T = {t} ± {s}");
}

#[test]
fn thermal_non_slip_walls_at_t1_give_a_gas_at_t1() {
    let (t, s) = measured_temperature(Wall::ThermalNonSlip { temperature: 1.0 });
    assert!((t - 1.0).abs() < 4.0 * s && s < 0.01, "T = {t} ± {s}");
}

#[test]
fn moving_thermal_walls_exchange_momentum_along_the_wall() {
    let bottom = Wall::MovingThermal {
        temperature: 1.0,
        velocity: -1.0,
    };
    let top = Wall::MovingThermal {
        temperature: 1.0,
        velocity: 1.0,
    };
    let mut sim = gas_between_walls(bottom, top, 1.0, engine::Free, 3);
    sim.run_collisions(300_000, &mut ());
    let tally = sim.wall_tally();
    // a sheared gas: the top wall drags it along +x, the bottom along −x
    assert!(tally[engine::Side::Top as usize].momentum.x > 0.0);
    assert!(tally[engine::Side::Bottom as usize].momentum.x < 0.0);
}
