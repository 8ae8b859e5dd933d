//! Criterion micro-benchmarks of the engine's hot functions: the disk–disk prediction (eq 19 in
//! stable form), a CBT leaf update, and whole events of a gas at ρ_A = 0.3 (prediction, cell
//! crossings and list handling together). `cargo bench -p engine`.

use criterion::{Criterion, criterion_group, criterion_main};
use engine::prediction::pair_time;
use engine::{Cbt, EventQueue, Free, Simulation, Vec2, Walls, init};
use rand::SeedableRng;
use std::hint::black_box;

fn prediction(c: &mut Criterion) {
    let (r, v) = (Vec2::new(1.7, 0.4), Vec2::new(-1.1, -0.2));
    c.bench_function("pair_time", |b| {
        b.iter(|| pair_time(black_box(r), black_box(v), black_box(1.0)))
    });
}

fn cbt(c: &mut Criterion) {
    let n = 10_000;
    let mut q = Cbt::with_leaves(n);
    for k in 0..n {
        q.set(k, k as f64 * 1e-3);
    }
    let mut k = 0usize;
    c.bench_function("cbt_set_and_peek_n1e4", |b| {
        b.iter(|| {
            k = (k * 7919 + 13) % n;
            q.set(k, (k % 97) as f64 * 0.01);
            black_box(q.peek())
        })
    });
}

fn events(c: &mut Criterion) {
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
    let (scene, disks) = init::square_box_gas(
        10_000,
        0.3,
        Walls::periodic(),
        init::Placement::Triangular,
        1.0,
        &mut rng,
    )
    .expect("placeable");
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 1).expect("valid");
    sim.run_collisions(100_000, &mut ());
    c.bench_function("event_n1e4_rho0.3", |b| b.iter(|| black_box(sim.step())));
}

criterion_group!(hot, prediction, cbt, events);
criterion_main!(hot);
