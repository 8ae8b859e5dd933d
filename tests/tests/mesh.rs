//! The observation mesh measures what the conservation laws say it must: the virial pressure at
//! equilibrium, the wall's heat input in a conducting gas, the wall's drag in a sheared gas, the weight
//! of the gas under gravity, and (for one particle with a known trajectory) the exact time it spends in
//! each cell.

use cross_tests::{gas_between_walls, square_box_disks};
use engine::mesh::{Block, over_blocks};
use engine::{
    Disk, Flight, Free, Gravity, Mesh, Outcome, Scene, Side, Simulation, Vec2, Wall, Walls,
};

/// Asserts |value − expected| < k·stderr, with the stderr required to be finite.
fn assert_within(label: &str, (value, stderr): (f64, Option<f64>), expected: f64, k: f64) {
    let s = stderr.expect("at least two blocks");
    assert!(
        (value - expected).abs() < k * s,
        "{label}: {value} ± {s}, expected {expected}"
    );
}

/// Runs `blocks` blocks of `per_block` collisions each through a mesh of `cells`.
fn measure<F: Flight>(
    sim: &mut Simulation<F>,
    cells: [usize; 2],
    blocks: usize,
    per_block: u64,
) -> Mesh<F> {
    let mut mesh = Mesh::new(cells, sim).unwrap();
    for _ in 0..blocks {
        sim.run_collisions(per_block, &mut mesh);
        mesh.close_block(sim);
    }
    mesh
}

#[test]
fn at_equilibrium_the_mesh_gives_the_virial_pressure_and_no_flows() {
    let (l, disks) = square_box_disks(400, 0.4, true, false, 5);
    let mut sim: Simulation =
        Simulation::new(&Scene::new(l, l, Walls::periodic()), &disks, Free, 1).unwrap();
    sim.run_collisions(100_000, &mut ());
    let (n, area) = (400.0, l * l);
    let mut mesh = Mesh::new([4, 4], &mut sim).unwrap();
    // the global virial pressure of each block, p A = N T + Σ r·Δp / (d τ)
    let mut virial_pressure = Vec::new();
    for _ in 0..20 {
        let (w0, t0) = (sim.virial(), sim.time());
        sim.run_collisions(25_000, &mut mesh);
        mesh.close_block(&mut sim);
        let tau = sim.time() - t0;
        virial_pressure.push((sim.kinetic_energy() + (sim.virial() - w0) / (2.0 * tau)) / area);
    }
    let blocks = mesh.blocks();
    let diffs: Vec<f64> = blocks
        .iter()
        .zip(&virial_pressure)
        .map(|(b, p)| b.region(0..4, 0..4).pressure() - p)
        .collect();
    let (d, s) = engine::stats::mean_stderr(&diffs);
    let p = engine::stats::mean_stderr(&virial_pressure).0;
    eprintln!(
        "equilibrium: virial p = {p:.6}, mesh − virial = {d:.2e} ± {:.2e}",
        s.unwrap()
    );
    assert!(
        d.abs() < 4.0 * s.unwrap() && s.unwrap() < 2e-3 * p,
        "mesh − virial pressure: {d} ± {s:?} (p = {p})"
    );
    // the kinetic part over the whole box is N T / A exactly: total momentum is zero
    let pk = blocks[0].region(0..4, 0..4).kinetic_pressure;
    assert!((0.5 * pk.trace() - sim.kinetic_energy() / area).abs() < 1e-12);
    for ix in 0..4 {
        for iy in 0..4 {
            let at = |f: fn(&engine::Fields) -> f64| over_blocks(blocks, |b| f(&b.cell(ix, iy)));
            let label = |what: &str| format!("{what} in cell ({ix}, {iy})");
            assert_within(&label("n"), at(|f| f.number_density), n / area, 5.0);
            assert_within(&label("v_x"), at(|f| f.velocity.x), 0.0, 5.0);
            assert_within(&label("v_y"), at(|f| f.velocity.y), 0.0, 5.0);
            assert_within(&label("q_x"), at(|f| f.heat_flux().x), 0.0, 5.0);
            assert_within(&label("q_y"), at(|f| f.heat_flux().y), 0.0, 5.0);
            assert_within(&label("T"), at(|f| f.temperature), 1.0, 5.0);
            let aniso = |f: &engine::Fields| {
                let p = f.pressure_tensor();
                p.xx - p.yy
            };
            assert_within(&label("P_xx − P_yy"), at(aniso), 0.0, 5.0);
            assert_within(&label("P_xy"), at(|f| f.pressure_tensor().xy), 0.0, 5.0);
        }
    }
}

/// The per-block values of `f` for rows `rows`, as (mean, stderr) pairs.
fn rows_over_blocks(
    blocks: &[Block],
    rows: std::ops::Range<usize>,
    f: impl Fn(&Block, usize) -> f64,
) -> Vec<(f64, Option<f64>)> {
    rows.map(|iy| over_blocks(blocks, |b| f(b, iy))).collect()
}

#[test]
fn heat_flux_in_the_bulk_equals_what_the_walls_exchange() {
    let hot = Wall::ThermalSlip { temperature: 2.0 };
    let cold = Wall::ThermalSlip { temperature: 1.0 };
    let mut sim = gas_between_walls(hot, cold, 1.5, Free, 11);
    sim.run_collisions(200_000, &mut ());
    let mesh = measure(&mut sim, [1, 8], 20, 40_000);
    let blocks = mesh.blocks();
    let input = over_blocks(blocks, |b| b.wall_flux(Side::Bottom).energy);
    let output = over_blocks(blocks, |b| -b.wall_flux(Side::Top).energy);
    assert!(input.0 > 0.0, "the hot wall heats the gas: {input:?}");
    assert_within("top vs bottom wall", output, input.0, 5.0);
    eprintln!("conduction: bottom wall gives {input:?}, top takes {output:?}");
    // through every line: energy carried by crossings plus energy handed over in collisions
    for k in 1..8 {
        let through = over_blocks(blocks, |b| b.line_flux(1, k).total_energy());
        assert_within(&format!("energy through line {k}"), through, input.0, 5.0);
    }
    // the heat flux field of each bulk row, kinetic plus collisional
    let q = rows_over_blocks(blocks, 2..6, |b, iy| b.row(iy).heat_flux().y);
    for (iy, q) in q.into_iter().enumerate() {
        eprintln!("conduction: q_y in row {} = {q:?}", iy + 2);
        assert_within(&format!("q_y in row {}", iy + 2), q, input.0, 5.0);
    }
    // and the gas is hotter below
    let t = |iy| over_blocks(blocks, |b| b.row(iy).temperature).0;
    assert!(t(1) > t(6) + 0.2, "T(1) = {}, T(6) = {}", t(1), t(6));
}

#[test]
fn shear_stress_is_uniform_and_equals_the_drag_of_the_walls() {
    let wall = |velocity| Wall::MovingThermal {
        temperature: 1.0,
        velocity,
    };
    let mut sim = gas_between_walls(wall(-1.0), wall(1.0), 1.0, Free, 13);
    sim.run_collisions(200_000, &mut ());
    let mesh = measure(&mut sim, [1, 8], 20, 40_000);
    let blocks = mesh.blocks();
    // x-momentum flows down from the top wall: the flux in +y of x-momentum is −(top's drag)
    let drag = over_blocks(blocks, |b| -b.wall_flux(Side::Top).momentum.x);
    let bottom = over_blocks(blocks, |b| b.wall_flux(Side::Bottom).momentum.x);
    assert!(
        drag.0 < 0.0,
        "the top wall drags the gas along +x: {drag:?}"
    );
    assert_within("bottom vs top wall", bottom, drag.0, 5.0);
    eprintln!("couette: drag of the top wall {drag:?}, of the bottom {bottom:?}");
    for k in 1..8 {
        let through = over_blocks(blocks, |b| b.line_flux(1, k).total_momentum().x);
        assert_within(
            &format!("x-momentum through line {k}"),
            through,
            drag.0,
            5.0,
        );
    }
    let pyx = rows_over_blocks(blocks, 1..7, |b, iy| b.row(iy).pressure_tensor().yx);
    let pxy = rows_over_blocks(blocks, 1..7, |b, iy| b.row(iy).pressure_tensor().xy);
    for (iy, (yx, xy)) in pyx.into_iter().zip(pxy).enumerate() {
        eprintln!("couette: row {}: P_yx = {yx:?}, P_xy = {xy:?}", iy + 1);
        assert_within(&format!("P_yx in row {}", iy + 1), yx, drag.0, 5.0);
        assert_within(&format!("P_xy in row {}", iy + 1), xy, drag.0, 5.0);
    }
    // energy: the walls' work comes in at both walls and the heat it makes leaves through both, so the
    // energy flux is uniform: heat flux plus the work of the stress, q_y + (P·v)_y (co-moving algebra)
    let input = over_blocks(blocks, |b| b.wall_flux(Side::Bottom).energy);
    for iy in 1..7 {
        let flux = over_blocks(blocks, |b| {
            let f = b.row(iy);
            f.heat_flux().y + f.pressure_tensor().dot(f.velocity).y
        });
        assert_within(&format!("energy flux in row {iy}"), flux, input.0, 5.0);
    }
    let q = |iy| over_blocks(blocks, |b| b.row(iy).heat_flux().y).0;
    assert!(
        q(1) < 0.0 && q(6) > 0.0,
        "viscous heat flows out to both walls"
    );
    // the flow follows the walls: v_x increases with y
    let v = |iy| over_blocks(blocks, |b| b.row(iy).velocity.x).0;
    assert!(v(0) < -0.2 && v(7) > 0.2, "v_x: {} … {}", v(0), v(7));
}

#[test]
fn under_gravity_the_pressure_holds_up_the_weight_of_the_gas() {
    let g = 0.02;
    let mut sim = gas_between_walls(Wall::Specular, Wall::Specular, 1.0, Gravity { g }, 17);
    sim.run_collisions(200_000, &mut ());
    let rows = 8;
    let mesh = measure(&mut sim, [1, rows], 20, 40_000);
    let blocks = mesh.blocks();
    let h = mesh.grid().h(1);
    // exact balance of each slab between lines k and k+1: flux in − flux out = weight per length
    for k in 1..rows - 1 {
        let residual = over_blocks(blocks, |b| {
            let (below, above) = (b.line_flux(1, k), b.line_flux(1, k + 1));
            below.total_momentum().y - above.total_momentum().y - g * b.row(k).mass_density * h
        });
        eprintln!("gravity: slab {k} momentum residual {residual:?}");
        assert_within(&format!("slab {k}"), residual, 0.0, 5.0);
    }
    // the pressure field: dP_yy/dy = −ρ g between neighbouring rows
    for k in 1..rows - 2 {
        let residual = over_blocks(blocks, |b| {
            let (lo, hi) = (b.row(k), b.row(k + 1));
            let dp = hi.pressure_tensor().yy - lo.pressure_tensor().yy;
            dp / h + g * 0.5 * (lo.mass_density + hi.mass_density)
        });
        eprintln!("gravity: dP/dy + ρg at row {k}: {residual:?}");
        assert_within(&format!("dP/dy at row {k}"), residual, 0.0, 5.0);
    }
    // the atmosphere is denser below
    let n = |iy| over_blocks(blocks, |b| b.row(iy).number_density).0;
    assert!(n(0) > 1.2 * n(rows - 1));
}

/// Time spent by a coordinate bouncing elastically off a floor at `floor` (launched from it upward
/// at speed `v` under gravity `g`) above the height `y`, during [0, t].
fn time_above(y: f64, floor: f64, v: f64, g: f64, t: f64) -> f64 {
    let period = 2.0 * v / g;
    let apex = floor + v * v / (2.0 * g);
    if y >= apex {
        return 0.0;
    }
    let y = y.max(floor);
    // above y during (t1, period − t1) of every period
    let t1 = (v - (v * v - 2.0 * g * (y - floor)).sqrt()) / g;
    let (whole, rest) = ((t / period).floor(), t % period);
    whole * (period - 2.0 * t1) + (rest.min(period - t1) - t1).max(0.0)
}

/// Time spent by a coordinate bouncing between `lo` and `hi` at constant speed `v > 0` (starting at
/// `x0`) below the level `x`, during [0, t]: unfold the bounces into a line of period 2(hi − lo).
fn time_below(x: f64, lo: f64, hi: f64, x0: f64, v: f64, t: f64) -> f64 {
    let w = hi - lo;
    let x = x.clamp(lo, hi);
    // length of the unfolded path in [lo, lo + s] whose folded image is below x
    let below = |s: f64| {
        let (whole, rest) = ((s / (2.0 * w)).floor(), s % (2.0 * w));
        let out = rest.min(x - lo) + (rest - (2.0 * w - (x - lo))).max(0.0);
        whole * 2.0 * (x - lo) + out
    };
    let s0 = x0 - lo;
    (below(s0 + v * t) - below(s0)) / v
}

#[test]
fn one_disk_spends_in_each_cell_exactly_the_time_its_trajectory_says() {
    let (lx, ly, g) = (10.0, 12.0, 1.0);
    let (v0, floor) = (Vec2::new(0.7390851332151607, 4.0), 0.5);
    let disk = Disk {
        r: Vec2::new(1.3, floor),
        v: v0,
        species: 0,
    };
    let mut scene = Scene::new(lx, ly, Walls::specular());
    scene.timers = 1;
    let mut sim: Simulation<Gravity> = Simulation::new(&scene, &[disk], Gravity { g }, 1).unwrap();
    let horizon = 123.456;
    sim.set_timer(0, horizon);
    let (mx, my) = (7, 9);
    let mut mesh = Mesh::new([mx, my], &mut sim).unwrap();
    while sim.step_observed(&mut mesh) != Outcome::Timer(0) {}
    mesh.close_block(&mut sim);
    let b = &mesh.blocks()[0];
    assert_eq!(b.duration, horizon);
    let (hx, hy) = (lx / mx as f64, ly / my as f64);
    for iy in 0..my {
        let row: f64 = (0..mx).map(|ix| b.cells[iy * mx + ix].time).sum();
        let (y0, y1) = (iy as f64 * hy, (iy + 1) as f64 * hy);
        let exact =
            time_above(y0, floor, v0.y, g, horizon) - time_above(y1, floor, v0.y, g, horizon);
        assert!((row - exact).abs() < 1e-9, "row {iy}: {row} vs {exact}");
    }
    for ix in 0..mx {
        let column: f64 = (0..my).map(|iy| b.cells[iy * mx + ix].time).sum();
        let (x0, x1) = (ix as f64 * hx, (ix + 1) as f64 * hx);
        let (lo, hi) = (0.5, lx - 0.5);
        let exact =
            time_below(x1, lo, hi, 1.3, v0.x, horizon) - time_below(x0, lo, hi, 1.3, v0.x, horizon);
        assert!(
            (column - exact).abs() < 1e-9,
            "column {ix}: {column} vs {exact}"
        );
    }
    let total: f64 = b.cells.iter().map(|c| c.time).sum();
    assert!((total - horizon).abs() < 1e-9);
    // the kinetic energy density integrates exactly along the parabolas: ½ m ⟨c²⟩ over the run
    let kinetic: f64 = b.cells.iter().map(|c| 0.5 * c.stress.trace()).sum();
    let period = 2.0 * v0.y / g;
    let (whole, rest) = ((horizon / period).floor(), horizon % period);
    // ∫ ½ v_y² dt over one flight from v to v − g t
    let flight = |t: f64| (v0.y.powi(3) - (v0.y - g * t).powi(3)) / (6.0 * g);
    let exact = 0.5 * v0.x * v0.x * horizon + whole * flight(period) + flight(rest);
    assert!(
        (kinetic - exact).abs() < 1e-9 * exact,
        "{kinetic} vs {exact}"
    );
}

/// A square-well gas (ε = ½ k_BT, range 1.5σ) between a hot bottom and a cold top, periodic sideways.
fn square_well_gas_between(bottom: Wall, top: Wall) -> Simulation {
    let mut sim = gas_between_walls(bottom, top, 1.0, Free, 21);
    let (l, disks): (f64, Vec<Disk>) = (
        sim.box_size()[0],
        (0..sim.len())
            .map(|i| {
                let (r, v) = sim.state(i);
                Disk { r, v, species: 0 }
            })
            .collect(),
    );
    let mut scene = Scene::new(
        l,
        l,
        Walls::new(Wall::Periodic, Wall::Periodic, bottom, top),
    );
    scene.potentials = vec![engine::PairPotential {
        species: [0, 0],
        steps: engine::Steps::square_well(1.0, 1.5, 0.5),
    }];
    sim = Simulation::new(&scene, &disks, Free, 21).unwrap();
    sim
}

/// Kinetic energy plus potential shares of the disks with lo ≤ y < hi, at the present.
fn slab_energy(sim: &Simulation, lo: f64, hi: f64) -> f64 {
    let shares = sim.well_energy_shares();
    (0..sim.len())
        .filter(|&i| (lo..hi).contains(&sim.state(i).0.y))
        .map(|i| 0.5 * sim.state(i).1.norm2() + shares[i])
        .sum()
}

#[test]
fn with_wells_the_mesh_holds_the_potential_energy_and_its_flux() {
    let hot = Wall::ThermalSlip { temperature: 2.0 };
    let cold = Wall::ThermalSlip { temperature: 1.0 };
    let mut sim = square_well_gas_between(hot, cold);
    sim.run_collisions(200_000, &mut ());
    let mut mesh = Mesh::new([2, 8], &mut sim).unwrap();
    // ∫U dt by stepping: U is constant between events
    let mut u_time = Vec::new();
    let mut slab_gain = Vec::new();
    for _ in 0..20 {
        let e0 = slab_energy(&sim, 15.0, 25.0);
        let (mut total, mut last) = (0.0, sim.time());
        let target = sim.counters().collisions + 40_000;
        while sim.counters().collisions < target {
            let u = sim.well_energy();
            sim.step_observed(&mut mesh);
            total += u * (sim.time() - last);
            last = sim.time();
        }
        mesh.close_block(&mut sim);
        u_time.push(total);
        slab_gain.push(slab_energy(&sim, 15.0, 25.0) - e0);
    }
    let blocks = mesh.blocks();
    let area = sim.box_size()[0] * sim.box_size()[1];
    // exact balance: what the fluxes say entered the slab between lines 3 and 5 is what its energy
    // (kinetic plus shares of potential) gained, block by block
    for (k, (b, de)) in blocks.iter().zip(&slab_gain).enumerate() {
        let (below, above) = (b.line_flux(1, 3), b.line_flux(1, 5));
        let inflow = (below.total_energy() - above.total_energy()) * b.duration * sim.box_size()[0];
        assert!(
            (inflow - de).abs() < 1e-8,
            "block {k}: fluxes {inflow} vs slab gain {de}"
        );
    }
    for (b, u) in blocks.iter().zip(&u_time) {
        let density = b.region(0..2, 0..8).potential_energy_density;
        assert!(
            (density * area * b.duration - u).abs() < 1e-9 * u.abs(),
            "{density} vs {u}"
        );
    }
    assert!(u_time[0] < 0.0, "bonds form");
    // energy balance with bonds: kinetic, potential and collisional parts through every line
    let input = over_blocks(blocks, |b| b.wall_flux(Side::Bottom).energy);
    assert!(input.0 > 0.0);
    for k in 1..8 {
        let through = over_blocks(blocks, |b| b.line_flux(1, k).total_energy());
        assert_within(&format!("energy through line {k}"), through, input.0, 5.0);
    }
    let q = rows_over_blocks(blocks, 2..6, |b, iy| b.row(iy).heat_flux().y);
    for (iy, q) in q.into_iter().enumerate() {
        assert_within(&format!("q_y in row {}", iy + 2), q, input.0, 5.0);
    }
}
