//! Observing never changes the trajectory. Closing a block of the mesh, or any other measurement
//! that reads the flights up to the present, tells the observers where each disk is without
//! writing the present positions back, so a run observed in 1, 7 or 40 blocks follows the run that
//! nobody watched, bit for bit, and the time integrals of its blocks add up to those of one block.
//! A film does the same: it runs to each frame time, stopping before the next event, and reads
//! the disks there.
use cross_tests::{engine_for, square_box_disks};
use engine::{Mesh, Simulation};

const COLLISIONS: u64 = 200_000;

fn gas() -> Simulation {
    let (l, disks) = square_box_disks(400, 0.4, true, false, 3);
    engine_for(l, &disks, true)
}

/// The run observed by a 6 × 6 mesh in `blocks` blocks; its fingerprint, and the disk-time that the
/// blocks integrated (the number density times area and duration, summed over cells and blocks).
fn observed(blocks: u64) -> (u64, f64) {
    let mut sim = gas();
    let mut mesh = Mesh::new([6, 6], &mut sim).unwrap();
    for k in 0..blocks {
        // the last block takes the remainder
        let n = if k + 1 == blocks {
            COLLISIONS - (blocks - 1) * (COLLISIONS / blocks)
        } else {
            COLLISIONS / blocks
        };
        sim.run_collisions(n, &mut mesh);
        mesh.close_block(&mut sim);
    }
    let disk_time = mesh
        .blocks()
        .iter()
        .map(|b| {
            let all = b.region(0..6, 0..6);
            all.number_density * sim.box_size()[0] * sim.box_size()[1] * b.duration
        })
        .sum();
    (sim.fingerprint(), disk_time)
}

#[test]
fn blocks_of_a_mesh_leave_the_trajectory_alone() {
    let mut plain = gas();
    plain.run_collisions(COLLISIONS, &mut ());
    let (one, time_one) = observed(1);
    assert_eq!(one, plain.fingerprint(), "one block changed the run");
    for blocks in [7, 40] {
        let (f, disk_time) = observed(blocks);
        assert_eq!(f, plain.fingerprint(), "{blocks} blocks changed the run");
        // the same flights, cut at different times: equal to round-off
        assert!(
            (disk_time / time_one - 1.0).abs() < 1e-12,
            "{blocks} blocks integrate {disk_time}, one block {time_one}"
        );
    }
    // and the integral is the whole run's: 400 disks for the simulated time since the mesh began
    assert!((time_one / (400.0 * plain.time()) - 1.0).abs() < 0.01);
}

#[test]
fn a_measurement_that_moves_the_disks_would_be_seen() {
    // the wrong variant: bringing every disk to the present for real at each block (as a velocity
    // rescaling by 1 does, which also predicts every event again) changes the bits of the run
    let mut plain = gas();
    plain.run_collisions(COLLISIONS, &mut ());
    let mut moved = gas();
    for _ in 0..40 {
        moved.run_collisions(COLLISIONS / 40, &mut ());
        moved.rescale_velocities(1.0);
    }
    assert_ne!(moved.fingerprint(), plain.fingerprint());
}

#[test]
fn frames_at_any_times_leave_the_trajectory_alone() {
    let mut plain = gas();
    plain.run_collisions(COLLISIONS, &mut ());
    let (end, l) = (plain.time(), plain.box_size()[0]);
    let mut filmed = gas();
    let mut between = 0;
    // 60 frames at irregular times (offsets from a golden-ratio stride), each read at its time
    for k in 1..=60 {
        let t = end * (k as f64 + (k as f64 * 0.618_033_988_749_895).fract()) / 62.0;
        filmed.run_before(t, &mut ());
        assert!(filmed.time() <= t, "the run went past frame {k}");
        let r: Vec<_> = (0..filmed.len()).map(|i| filmed.state_at(i, t).0).collect();
        // at the frame's time the disks are in the box and apart (nearest images)
        for (i, a) in r.iter().enumerate() {
            assert!(
                (0.0..=l).contains(&a.x) && (0.0..=l).contains(&a.y),
                "{a:?}"
            );
            for b in &r[i + 1..] {
                let d = *a - *b;
                let wrap = |x: f64| x - l * (x / l).round();
                let d2 = wrap(d.x).powi(2) + wrap(d.y).powi(2);
                assert!(d2 > 1.0 - 1e-9, "overlap at frame {k}: {d2}");
            }
        }
        // and they are read between events, not at them: nearly every disk has moved since its last
        between += (0..filmed.len())
            .filter(|&i| filmed.state_at(i, t) != filmed.state(i))
            .count();
    }
    assert!(
        between > 60 * 390,
        "{between} of {} disk readings between events",
        60 * 400
    );
    let left = COLLISIONS - filmed.counters().collisions;
    filmed.run_collisions(left, &mut ());
    assert_eq!(
        filmed.fingerprint(),
        plain.fingerprint(),
        "the frames changed the run"
    );
}
