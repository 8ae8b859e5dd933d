//! Initial states: where the disks start and how fast they move.
//!
//! Positions on a triangular or square lattice (any density the box can hold), or random sequential
//! placement at low density; velocities from the Maxwellian at temperature T (eq 25), shifted to zero
//! total momentum and scaled so the kinetic temperature 2K/(dN) is exactly T.

use crate::error::InputError;
use crate::params::{AreaDensity, DiskCount};
use crate::simulation::{Disk, Scene};
use crate::vec2::Vec2;
use crate::walls::Walls;
use rand::seq::SliceRandom;
use rand::{Rng, RngExt};
use rand_distr::{Distribution, StandardNormal};

/// Hexagonal close packing of disks, π/(2√3): no density can exceed it.
pub const CLOSE_PACKING: f64 = 0.906_899_682_117_108_9;

/// How to place the disks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Placement {
    /// Rows offset by half a spacing: packs up to close packing in a box of the right shape.
    Triangular,
    /// A rectangular grid.
    Square,
    /// Random sequential insertion (dilute states only).
    Random,
}

/// Side L of the square box holding `n` disks of diameter `sigma` at area density `density` (eq 2).
pub fn square_box_side(n: DiskCount, density: AreaDensity, sigma: f64) -> f64 {
    (std::f64::consts::PI * n.get() as f64 * sigma * sigma / (4.0 * density.get())).sqrt()
}

/// Checks a temperature: T > 0 and finite.
pub fn check_temperature(t: f64) -> Result<(), InputError> {
    if t > 0.0 && t.is_finite() {
        Ok(())
    } else {
        Err(InputError::range("temperature", t, "T > 0 (finite)"))
    }
}

/// The lattice with the largest spacing, as (columns, rows), or the error naming the density that the
/// box cannot hold.
fn fitting_lattice(
    n: usize,
    l: [f64; 2],
    periodic: [bool; 2],
    sigma: f64,
    tri: bool,
) -> Result<(usize, usize), InputError> {
    let (cols, rows, spacing) = best_lattice(n, l, periodic, sigma, tri);
    if spacing >= sigma * (1.0 + 1e-12) {
        return Ok((cols, rows));
    }
    // The density the same lattice would reach with spacing σ, to tell the user the limit.
    let rho = std::f64::consts::PI * n as f64 * sigma * sigma / (4.0 * l[0] * l[1]);
    let limit = rho * (spacing / sigma).powi(2);
    Err(InputError::range(
        "density",
        format!("{rho:.4}"),
        format!("≤ {limit:.4} for {n} disks on a lattice in this box"),
    ))
}

/// Positions of `n` disks of diameter `sigma` in an `l[0] × l[1]` box; `periodic[a]` says whether axis
/// `a` is periodic (sites may then sit anywhere) or walled (centres at least σ/2 from the walls).
pub fn positions<R: Rng>(
    n: DiskCount,
    l: [f64; 2],
    periodic: [bool; 2],
    sigma: f64,
    placement: Placement,
    rng: &mut R,
) -> Result<Vec<Vec2>, InputError> {
    let n = n.get();
    match placement {
        Placement::Random => random_positions(n, l, periodic, sigma, rng),
        Placement::Triangular | Placement::Square => {
            let tri = placement == Placement::Triangular;
            let (cols, rows) = fitting_lattice(n, l, periodic, sigma, tri)?;
            let sites = lattice_sites(cols, rows, l, periodic, sigma, tri);
            // Leave the vacancies at random places, then restore row order: disks near in space are then
            // near in memory, which the event loop's cache traffic rewards.
            let mut keep: Vec<usize> = (0..sites.len()).collect();
            keep.shuffle(rng);
            keep.truncate(n);
            keep.sort_unstable();
            Ok(keep.into_iter().map(|k| sites[k]).collect())
        }
    }
}

/// Lattice spacing along each axis for `k` sites per line.
fn spacing(k: usize, l: f64, periodic: bool, sigma: f64, stagger: bool) -> f64 {
    let extra = if stagger { 0.5 } else { 0.0 };
    if periodic {
        l / k as f64
    } else if k == 1 && !stagger {
        f64::INFINITY
    } else {
        (l - sigma) / (k as f64 - 1.0 + extra)
    }
}

/// The lattice with the largest nearest-neighbour distance: (columns, rows, that distance).
fn best_lattice(
    n: usize,
    l: [f64; 2],
    periodic: [bool; 2],
    sigma: f64,
    tri: bool,
) -> (usize, usize, f64) {
    let mut best = (1, n, 0.0);
    for cols in 1..=n {
        let rows = n.div_ceil(cols);
        let ax = spacing(cols, l[0], periodic[0], sigma, tri && rows > 1);
        let ay = spacing(rows, l[1], periodic[1], sigma, false);
        let mut d = ax.min(ay);
        if tri && rows > 1 {
            // same row, adjacent (shifted) rows, and the next unshifted row two spacings up
            d = ax.min((0.25 * ax * ax + ay * ay).sqrt()).min(2.0 * ay);
            // An odd number of rows across a periodic boundary puts two unshifted rows side by side.
            if periodic[1] && rows % 2 == 1 {
                d = d.min(ay);
            }
        }
        if d > best.2 {
            best = (cols, rows, d);
        }
        if rows == 1 {
            break;
        }
    }
    best
}

fn lattice_sites(
    cols: usize,
    rows: usize,
    l: [f64; 2],
    periodic: [bool; 2],
    sigma: f64,
    tri: bool,
) -> Vec<Vec2> {
    let stagger = tri && rows > 1;
    let ax = spacing(cols, l[0], periodic[0], sigma, stagger);
    let ay = spacing(rows, l[1], periodic[1], sigma, false);
    let origin = |a: usize, step: f64| if periodic[a] { 0.5 * step } else { 0.5 * sigma };
    let centre = |a: usize| 0.5 * l[a];
    let mut sites = Vec::with_capacity(cols * rows);
    for row in 0..rows {
        let shift = if stagger && row % 2 == 1 { 0.5 } else { 0.0 };
        for col in 0..cols {
            let x = if ax.is_finite() {
                origin(0, ax) + (col as f64 + shift) * ax
            } else {
                centre(0)
            };
            let y = if ay.is_finite() {
                origin(1, ay) + row as f64 * ay
            } else {
                centre(1)
            };
            sites.push(Vec2::new(x, y));
        }
    }
    sites
}

fn random_positions<R: Rng>(
    n: usize,
    l: [f64; 2],
    periodic: [bool; 2],
    sigma: f64,
    rng: &mut R,
) -> Result<Vec<Vec2>, InputError> {
    // A grid of side ≥ σ: a new disk can only overlap disks in its own or the 8 neighbouring squares.
    let m = [
        (l[0] / sigma).floor().max(1.0) as usize,
        (l[1] / sigma).floor().max(1.0) as usize,
    ];
    let d = [l[0] / m[0] as f64, l[1] / m[1] as f64];
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); m[0] * m[1]];
    let mut out: Vec<Vec2> = Vec::with_capacity(n);
    let range = |a: usize| {
        if periodic[a] {
            (0.0, l[a])
        } else {
            (0.5 * sigma, l[a] - 0.5 * sigma)
        }
    };
    let attempts_max = 1000 * n as u64 + 10_000;
    let mut attempts = 0u64;
    while out.len() < n {
        attempts += 1;
        if attempts > attempts_max {
            let rho = std::f64::consts::PI * n as f64 * sigma * sigma / (4.0 * l[0] * l[1]);
            return Err(InputError::range(
                "density",
                format!("{rho:.4}"),
                "≤ about 0.5 for random placement (use a lattice for denser states)",
            ));
        }
        let (x0, x1) = range(0);
        let (y0, y1) = range(1);
        if x1 < x0 || y1 < y0 {
            return Err(InputError::range(
                "box",
                format!("{} × {}", l[0], l[1]),
                "larger than one disk",
            ));
        }
        let r = Vec2::new(
            x0 + (x1 - x0) * rng.random::<f64>(),
            y0 + (y1 - y0) * rng.random::<f64>(),
        );
        let c = [
            ((r.x / d[0]) as usize).min(m[0] - 1),
            ((r.y / d[1]) as usize).min(m[1] - 1),
        ];
        let mut free = true;
        'search: for oy in -1isize..=1 {
            for ox in -1isize..=1 {
                let (cx, cy) = (c[0] as isize + ox, c[1] as isize + oy);
                let wrap = |k: isize, a: usize| {
                    if periodic[a] {
                        Some(k.rem_euclid(m[a] as isize) as usize)
                    } else if k < 0 || k >= m[a] as isize {
                        None
                    } else {
                        Some(k as usize)
                    }
                };
                let (Some(cx), Some(cy)) = (wrap(cx, 0), wrap(cy, 1)) else {
                    continue;
                };
                for &k in &grid[cx + m[0] * cy] {
                    let mut dr = r - out[k];
                    for a in 0..2 {
                        if periodic[a] {
                            let x = dr.get_mut(a);
                            *x -= l[a] * (*x / l[a]).round();
                        }
                    }
                    if dr.norm2() < sigma * sigma {
                        free = false;
                        break 'search;
                    }
                }
            }
        }
        if free {
            grid[c[0] + m[0] * c[1]].push(out.len());
            out.push(r);
        }
    }
    Ok(out)
}

/// Velocities for disks of the given masses, Maxwellian at temperature `t`, with zero total momentum
/// (for two or more disks) and kinetic energy exactly N k_B T (d = 2).
pub fn maxwellian<R: Rng>(masses: &[f64], t: f64, rng: &mut R) -> Vec<Vec2> {
    let mut v: Vec<Vec2> = masses
        .iter()
        .map(|&m| {
            let s = (t / m).sqrt();
            let (a, b): (f64, f64) = (StandardNormal.sample(rng), StandardNormal.sample(rng));
            Vec2::new(s * a, s * b)
        })
        .collect();
    if masses.len() >= 2 {
        let total: f64 = masses.iter().sum();
        let p = masses
            .iter()
            .zip(&v)
            .fold(Vec2::ZERO, |acc, (&m, &vi)| acc + m * vi);
        let vcm = (1.0 / total) * p;
        for vi in &mut v {
            *vi -= vcm;
        }
    }
    let k: f64 = masses
        .iter()
        .zip(&v)
        .map(|(&m, vi)| 0.5 * m * vi.norm2())
        .sum();
    if k > 0.0 {
        let scale = (masses.len() as f64 * t / k).sqrt();
        for vi in &mut v {
            *vi = scale * *vi;
        }
    }
    v
}

/// Disks of one species (index 0) at the given positions with Maxwellian velocities at `t`.
pub fn disks_of_one_species<R: Rng>(
    positions: &[Vec2],
    mass: f64,
    t: f64,
    rng: &mut R,
) -> Vec<Disk> {
    let v = maxwellian(&vec![mass; positions.len()], t, rng);
    positions
        .iter()
        .zip(v)
        .map(|(&r, v)| Disk { r, v, species: 0 })
        .collect()
}

/// The usual starting state: `n` unit disks at area `density` in a square box with `walls`, placed by
/// `placement`, Maxwellian at `temperature`. Returns the scene (no timers) and the disks.
///
/// ```
/// use engine::{AreaDensity, DiskCount, init, Walls};
/// let mut rng = <rand_xoshiro::Xoshiro256PlusPlus as rand::SeedableRng>::seed_from_u64(1);
/// let (n, rho) = (DiskCount::new(500).unwrap(), AreaDensity::new(0.3).unwrap());
/// let (scene, disks) = init::square_box_gas(n, rho, Walls::periodic(), init::Placement::Triangular, 1.0, &mut rng).unwrap();
/// assert_eq!(disks.len(), 500);
/// assert!((scene.lx - init::square_box_side(n, rho, 1.0)).abs() < 1e-12);
/// ```
pub fn square_box_gas<R: Rng>(
    n: DiskCount,
    density: AreaDensity,
    walls: Walls,
    placement: Placement,
    temperature: f64,
    rng: &mut R,
) -> Result<(Scene, Vec<Disk>), InputError> {
    check_temperature(temperature)?;
    let l = square_box_side(n, density, 1.0);
    let periodic = [walls.periodic_axis(0), walls.periodic_axis(1)];
    let r = positions(n, [l, l], periodic, 1.0, placement, rng)?;
    Ok((
        Scene::new(l, l, walls),
        disks_of_one_species(&r, 1.0, temperature, rng),
    ))
}

/// The scene of the speed measurements (the `bench` binary, the criterion benchmarks and the
/// `speed` and `fingerprint` examples): `n` unit disks at area `density` in a periodic square box,
/// on a triangular lattice, Maxwellian at T = 1, drawn from a Xoshiro256++ generator seeded with
/// `seed`.
pub fn periodic_lattice_gas(
    n: DiskCount,
    density: AreaDensity,
    seed: u64,
) -> Result<(Scene, Vec<Disk>), InputError> {
    let mut rng = <rand_xoshiro::Xoshiro256PlusPlus as rand::SeedableRng>::seed_from_u64(seed);
    square_box_gas(
        n,
        density,
        Walls::periodic(),
        Placement::Triangular,
        1.0,
        &mut rng,
    )
}
