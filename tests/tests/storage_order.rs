//! The engine keeps its disks in cell order, renumbering its storage at every clock rebase; the
//! order must be invisible: the disks keep their indices in every outcome, observer call and
//! accessor, and the dynamics does not depend on the order the disks were given in.

use cross_tests::{engine_for, square_box_disks};
use engine::{Contact, Observer, Outcome, Particle, Side, Vec2};
use rand::seq::SliceRandom;

/// Records, per disk index, every flight the observer is told about and every impulse received.
#[derive(Default)]
struct PerDisk {
    flight_time: Vec<f64>,
    impulse: Vec<Vec2>,
}

impl Observer for PerDisk {
    fn flight(&mut self, i: usize, _p: &Particle, dt: f64) {
        self.flight_time[i] += dt;
    }
    fn collision(&mut self, c: &Contact) {
        self.impulse[c.i] += c.dp;
        self.impulse[c.j] -= c.dp;
    }
    fn wall(&mut self, i: usize, _p: &Particle, _side: Side, dp: Vec2, _de: f64) {
        self.impulse[i] += dp;
    }
}

#[test]
fn a_permuted_start_gives_the_same_run_disk_for_disk() {
    let n = 300;
    let (l, disks) = square_box_disks(n, 0.35, true, true, 5);
    let mut order: Vec<usize> = (0..n).collect();
    order.shuffle(&mut cross_tests::rng(9));
    // disk k of the permuted start is disk order[k] of the original
    let permuted: Vec<_> = order.iter().map(|&k| disks[k]).collect();
    let mut a = engine_for(l, &disks, true);
    let mut b = engine_for(l, &permuted, true);
    let mut seen = [
        PerDisk {
            flight_time: vec![0.0; n],
            impulse: vec![Vec2::ZERO; n],
        },
        PerDisk {
            flight_time: vec![0.0; n],
            impulse: vec![Vec2::ZERO; n],
        },
    ];
    // 100 collisions per disk: about 15 rebases, each renumbering the storage
    let mut event = 0;
    while a.counters().collisions < 100 * n as u64 {
        event += 1;
        let (oa, ob) = (a.step_observed(&mut seen[0]), b.step_observed(&mut seen[1]));
        let mapped = match ob {
            Outcome::Collision(i, j) => Outcome::Collision(order[i], order[j]),
            Outcome::Crossing(i) => Outcome::Crossing(order[i]),
            Outcome::Wall(i, side) => Outcome::Wall(order[i], side),
            other => other,
        };
        // a pair is the same collision whichever of its two disks' lists held it
        let same = match (oa, mapped) {
            (Outcome::Collision(i, j), Outcome::Collision(k, l)) => {
                (i.min(j), i.max(j)) == (k.min(l), k.max(l))
            }
            (x, y) => x == y,
        };
        assert!(same, "event {event}: {oa:?} against {mapped:?}");
    }
    assert!(a.counters().crossings > 0 && b.counters() == a.counters());
    a.sync(&mut seen[0]);
    b.sync(&mut seen[1]);
    for (k, &i) in order.iter().enumerate() {
        assert_eq!(a.state(i), b.state(k), "disk {i}");
        assert_eq!(seen[0].flight_time[i], seen[1].flight_time[k], "disk {i}");
        assert_eq!(seen[0].impulse[i], seen[1].impulse[k], "disk {i}");
        assert_eq!(a.particle(i).counter, b.particle(k).counter);
    }
    assert_eq!(a.virial(), b.virial());
    assert!((a.time() - b.time()).abs() == 0.0);
}
