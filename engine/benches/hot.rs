//! Criterion micro-benchmarks of the engine's hot functions: the disk–disk prediction (eq 19 in
//! stable form), a leaf update of each tournament tree (binary and four-ary), whole events of a gas
//! at ρ_A = 0.3 (prediction, cell crossings and list handling together), and cell crossings alone
//! (the events of a very dilute gas). `cargo bench -p engine`.

use criterion::{Criterion, criterion_group, criterion_main};
use engine::prediction::pair_time;
use engine::{AreaDensity, Cbt, Cbt4, DiskCount, EventQueue, Free, Simulation, Vec2, init};
use std::hint::black_box;

fn prediction(c: &mut Criterion) {
    let (r, v) = (Vec2::new(1.7, 0.4), Vec2::new(-1.1, -0.2));
    c.bench_function("pair_time", |b| {
        b.iter(|| pair_time(black_box(r), black_box(v), black_box(1.0)))
    });
}

/// One leaf update (early exit) and the root, at random leaves of a tree of 10⁴ leaves.
fn tree_update<Q: EventQueue>(c: &mut Criterion, name: &str) {
    let n = 10_000;
    let mut q = Q::with_leaves(n);
    for k in 0..n {
        q.set(k, k as f64 * 1e-3);
    }
    let mut k = 0usize;
    c.bench_function(name, |b| {
        b.iter(|| {
            k = (k * 7919 + 13) % n;
            q.set(k, (k % 97) as f64 * 0.01);
            black_box(q.peek())
        })
    });
}

fn trees(c: &mut Criterion) {
    tree_update::<Cbt>(c, "cbt_set_and_peek_n1e4");
    tree_update::<Cbt4>(c, "cbt4_set_and_peek_n1e4");
}

/// A periodic gas of `n` disks at density `rho` (cells of side `cell_side`, or the default),
/// relaxed for 10 collisions per disk.
fn gas(n: usize, rho: f64, cell_side: Option<f64>) -> Simulation {
    let (mut scene, disks) = init::periodic_lattice_gas(
        DiskCount::new(n).expect("N"),
        AreaDensity::new(rho).expect("ρ_A"),
        1,
    )
    .expect("placeable");
    scene.cell_side = cell_side;
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 1).expect("valid");
    sim.run_collisions(10 * n as u64, &mut ());
    sim
}

fn events(c: &mut Criterion) {
    let mut sim = gas(10_000, 0.3, None);
    c.bench_function("event_n1e4_rho0.3", |b| b.iter(|| black_box(sim.step())));
}

/// Cell crossings: at ρ_A = 0.002, with cells asked of the disk's size (which the cap of 4N cells
/// makes 16σ × 8σ here), 97 % of the events are crossings (each its list pop, the move between
/// cells, the prediction against the three new cells and the next boundary, and the tree update).
/// The default grid would be about 20σ wide at this density, with fewer crossings and more
/// candidates each, and is not what this measures.
fn crossings(c: &mut Criterion) {
    let mut sim = gas(10_000, 0.002, Some(1.0));
    let before = sim.counters();
    c.bench_function("crossing_n1e4_rho0.002", |b| {
        b.iter(|| black_box(sim.step()))
    });
    let done = sim.counters() - before;
    let share = done.crossings as f64 / (done.crossings + done.collisions + done.stale) as f64;
    assert!(share > 0.95, "crossings are {share} of the events");
}

criterion_group!(hot, prediction, trees, events, crossings);
criterion_main!(hot);
