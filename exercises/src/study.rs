//! `exercises run`: a study with the student's pieces in it.
//!
//! A straightforward event-driven gas of hard disks (one next event per disk, every pair tested, as in
//! Problem 1.4) whose every prediction calls the student's `hard_disks::contact_time`, every collision
//! the student's `hard_disks::collision_rule`, and, with thermal walls, every wall hit the student's
//! `thermal_slip::thermal_wall`. It measures what the `hard-disks` study measures (Z from the virial
//! against Henderson's eq 4, the time-weighted speed distribution against Maxwell's), or the gas
//! temperature between two thermal walls, and writes the speed figure. With a wrong piece the numbers
//! and the figure move away from the theory; with `--solutions` the worked pieces run instead.
use std::path::PathBuf;
use std::process::ExitCode;

use chapters::plot::{Chart, Figure, Series};
use engine::{Vec2, theory};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// Which study to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Scene {
    /// A periodic box: Z against Henderson, speeds against Maxwell (your contact time and collision rule).
    HardDisks,
    /// Thermal walls at T = 1 left and right, specular floor and ceiling: the gas takes the walls'
    /// temperature (your contact time, collision rule and thermal wall).
    ThermalWalls,
}

/// The flags of `exercises run`.
#[derive(Clone, Debug, clap::Args)]
pub struct RunArgs {
    /// The study.
    #[arg(value_enum)]
    pub scene: Scene,
    /// Number of disks (4 … 2000).
    #[arg(long, default_value_t = 100)]
    pub n: usize,
    /// Area density ρ_A (0 < ρ_A ≤ 0.6).
    #[arg(long, default_value_t = 0.3)]
    pub density: f64,
    /// Collisions to measure over (after as many again to relax).
    #[arg(long, default_value_t = 100_000)]
    pub collisions: u64,
    /// A run of seconds: 64 disks, 20 000 collisions.
    #[arg(long)]
    pub quick: bool,
    /// Use the worked solutions' pieces instead of yours.
    #[arg(long)]
    pub solutions: bool,
    /// Seed of the initial state and the walls.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output folder.
    #[arg(long, default_value = "out/exercises")]
    pub out: PathBuf,
}

/// The pieces a run uses.
#[derive(Clone, Copy)]
pub struct Pieces {
    /// Contact time of a pair.
    pub contact_time: fn(Vec2, Vec2, f64) -> Option<f64>,
    /// Velocities after a collision.
    pub collide: fn(Vec2, Vec2, Vec2, f64, f64) -> (Vec2, Vec2),
    /// Normal speed leaving a thermal wall from a uniform number.
    pub normal_speed: fn(f64, f64, f64) -> f64,
    /// Tangential velocity leaving a thermal wall from two uniform numbers.
    pub tangential: fn(f64, f64, f64, f64) -> f64,
}

impl Pieces {
    /// The student's pieces, or the worked ones.
    pub fn of(solutions: bool) -> Self {
        if solutions {
            use crate::worked::{hard_disks as h, thermal_slip as w};
            Pieces {
                contact_time: h::contact_time::contact_time,
                collide: h::collision_rule::collide,
                normal_speed: w::thermal_wall::normal_speed,
                tangential: w::thermal_wall::tangential_velocity,
            }
        } else {
            use crate::track::{hard_disks as h, thermal_slip as w};
            Pieces {
                contact_time: h::contact_time::contact_time,
                collide: h::collision_rule::collide,
                normal_speed: w::thermal_wall::normal_speed,
                tangential: w::thermal_wall::tangential_velocity,
            }
        }
    }
}

/// What a run measured.
#[derive(Clone, Debug)]
pub struct Measured {
    /// Z from the collision virial (periodic box only).
    pub z: Option<f64>,
    /// Time-averaged kinetic energy per disk, k_B T in 2D.
    pub temperature: f64,
    /// Time-weighted speed histogram, bin width [`SPEED_BIN`], normalised to a density.
    pub speeds: Vec<f64>,
    /// Largest |ΔE|/E over the run (periodic box; with thermal walls energy is exchanged).
    pub energy_drift: f64,
    /// Seconds of wall time.
    pub seconds: f64,
}

/// Width of the speed histogram's bins (units of √(k_B T/m)).
pub const SPEED_BIN: f64 = 0.1;
const SPEED_BINS: usize = 50;

/// The gas: positions at time `since[i]`, one predicted event per disk.
struct Gas {
    r: Vec<Vec2>,
    v: Vec<Vec2>,
    since: Vec<f64>,
    next: Vec<(f64, Partner)>,
    t: f64,
    l: f64,
    walls: bool,
}

#[derive(Clone, Copy, PartialEq)]
enum Partner {
    Disk(usize),
    Wall(usize),
    Nothing,
}

impl Gas {
    fn position(&self, i: usize) -> Vec2 {
        self.r[i] + (self.t - self.since[i]) * self.v[i]
    }

    /// Time from now until disks `i` and `j` touch, the nearest of the periodic images.
    fn pair_time(&self, i: usize, j: usize, p: &Pieces) -> Option<f64> {
        let (r, v) = (self.position(i) - self.position(j), self.v[i] - self.v[j]);
        let shifts: &[f64] = if self.walls {
            &[0.0]
        } else {
            &[-1.0, 0.0, 1.0]
        };
        let mut best: Option<f64> = None;
        for &sx in shifts {
            for &sy in shifts {
                let image = r + Vec2::new(sx * self.l, sy * self.l);
                if let Some(t) = (p.contact_time)(image, v, 1.0) {
                    best = Some(best.map_or(t, |b| b.min(t)));
                }
            }
        }
        best
    }

    /// r_i − r_j now, to the nearest periodic image.
    fn separation(&self, i: usize, j: usize) -> Vec2 {
        let mut d = self.position(i) - self.position(j);
        if !self.walls {
            d.x -= self.l * (d.x / self.l).round();
            d.y -= self.l * (d.y / self.l).round();
        }
        d
    }

    /// The next event of disk `i`, from now.
    fn predict(&mut self, i: usize, p: &Pieces) {
        let mut best = (f64::INFINITY, Partner::Nothing);
        for j in (0..self.r.len()).filter(|&j| j != i) {
            if let Some(dt) = self.pair_time(i, j, p)
                && self.t + dt < best.0
            {
                best = (self.t + dt, Partner::Disk(j));
            }
        }
        if self.walls {
            let ri = self.position(i);
            for axis in 0..2 {
                let (x, u) = (ri.get(axis), self.v[i].get(axis));
                let to_wall = if u > 0.0 {
                    ((self.l - 0.5 - x) / u).max(0.0)
                } else if u < 0.0 {
                    ((0.5 - x) / u).max(0.0)
                } else {
                    f64::INFINITY
                };
                if self.t + to_wall < best.0 {
                    best = (
                        self.t + to_wall,
                        Partner::Wall(2 * axis + usize::from(u > 0.0)),
                    );
                }
            }
        }
        self.next[i] = best;
    }

    /// Brings disk `i` to the present, adding its flight to the speed histogram.
    fn bring(&mut self, i: usize, hist: &mut [f64]) {
        let bin = (self.v[i].norm() / SPEED_BIN) as usize;
        if let Some(h) = hist.get_mut(bin) {
            *h += self.t - self.since[i];
        }
        self.r[i] = self.position(i);
        if !self.walls {
            self.r[i].x = self.r[i].x.rem_euclid(self.l);
            self.r[i].y = self.r[i].y.rem_euclid(self.l);
        }
        self.since[i] = self.t;
    }

    fn kinetic_energy(&self) -> f64 {
        self.v.iter().map(|v| 0.5 * v.norm2()).sum()
    }
}

/// Runs `scene` with `pieces`: relaxes for `collisions`, then measures over as many.
pub fn simulate(
    scene: Scene,
    n: usize,
    rho: f64,
    collisions: u64,
    seed: u64,
    pieces: &Pieces,
) -> Result<Measured, String> {
    let start = std::time::Instant::now();
    let walls = scene == Scene::ThermalWalls;
    let rho = engine::AreaDensity::new(rho).map_err(|e| e.to_string())?;
    let count = engine::DiskCount::new(n).map_err(|e| e.to_string())?;
    let l = engine::init::square_box_side(count, rho, 1.0);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let placed = engine::init::positions(
        count,
        [l, l],
        [!walls, !walls],
        1.0,
        engine::init::Placement::Triangular,
        &mut rng,
    )
    .map_err(|e| e.to_string())?;
    let disks = engine::init::disks_of_one_species(&placed, 1.0, 1.0, &mut rng);
    let mut gas = Gas {
        r: disks.iter().map(|d| d.r).collect(),
        v: disks.iter().map(|d| d.v).collect(),
        since: vec![0.0; n],
        next: vec![(f64::INFINITY, Partner::Nothing); n],
        t: 0.0,
        l,
        walls,
    };
    for i in 0..n {
        gas.predict(i, pieces);
    }
    let e0 = gas.kinetic_energy();
    let (mut hist, mut virial, mut energy_time, mut drift) =
        (vec![0.0; SPEED_BINS], 0.0, 0.0, 0.0f64);
    let (mut done, mut t_measure) = (0u64, 0.0);
    while done < 2 * collisions {
        let i = (0..n)
            .min_by(|&a, &b| gas.next[a].0.total_cmp(&gas.next[b].0))
            .unwrap_or(0);
        let (t, partner) = gas.next[i];
        if !t.is_finite() {
            return Err("no disk has an event ahead: check your contact time".into());
        }
        let measuring = done >= collisions;
        if measuring && t_measure == 0.0 {
            // the flights so far belong to the relaxation
            t_measure = gas.t;
            let mut relaxation = vec![0.0; SPEED_BINS];
            for k in 0..n {
                gas.bring(k, &mut relaxation);
            }
        }
        energy_time += if measuring {
            gas.kinetic_energy() * (t - gas.t)
        } else {
            0.0
        };
        gas.t = t;
        let scratch = &mut vec![0.0; SPEED_BINS];
        let h = if measuring { &mut hist } else { scratch };
        let mut changed = vec![i];
        match partner {
            Partner::Disk(j) => {
                gas.bring(i, h);
                gas.bring(j, h);
                let r = gas.separation(i, j);
                let (a, b) = (pieces.collide)(r, gas.v[i], gas.v[j], 1.0, 1.0);
                if measuring {
                    virial += r.dot(a - gas.v[i]);
                }
                (gas.v[i], gas.v[j]) = (a, b);
                changed.push(j);
                done += 1;
            }
            Partner::Wall(w) => {
                gas.bring(i, h);
                if walls {
                    let (axis, upper) = (w / 2, w % 2 == 1);
                    let inward = if upper { -1.0 } else { 1.0 };
                    let v = &mut gas.v[i];
                    if axis == 0 {
                        let u: [f64; 3] = [
                            1.0 - rng.random::<f64>(),
                            1.0 - rng.random::<f64>(),
                            1.0 - rng.random::<f64>(),
                        ];
                        v.x = inward * (pieces.normal_speed)(1.0, 1.0, u[0]);
                        v.y = (pieces.tangential)(1.0, 1.0, u[1], u[2]);
                    } else {
                        v.y = inward * v.y.abs();
                    }
                }
            }
            Partner::Nothing => return Err("a disk has no event ahead".into()),
        }
        for k in 0..n {
            let stale = matches!(gas.next[k].1, Partner::Disk(j) if changed.contains(&j));
            if changed.contains(&k) || stale {
                gas.predict(k, pieces);
            } else {
                for &c in &changed {
                    if let Some(dt) = gas.pair_time(k, c, pieces)
                        && gas.t + dt < gas.next[k].0
                    {
                        gas.next[k] = (gas.t + dt, Partner::Disk(c));
                    }
                }
            }
        }
        if !walls {
            drift = drift.max((gas.kinetic_energy() - e0).abs() / e0);
        }
    }
    for k in 0..n {
        gas.bring(k, &mut hist);
    }
    let tau = gas.t - t_measure;
    let total: f64 = hist.iter().sum();
    Ok(Measured {
        z: (!walls).then(|| 1.0 + virial / (2.0 * gas.kinetic_energy() * tau)),
        temperature: energy_time / (n as f64 * tau),
        speeds: hist.iter().map(|h| h / (total * SPEED_BIN)).collect(),
        energy_drift: drift,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// `exercises run`: checks the flags, runs, prints against the theory, writes the figure.
pub fn run(args: &RunArgs) -> ExitCode {
    let (n, collisions) = if args.quick {
        (64, 20_000)
    } else {
        (args.n, args.collisions)
    };
    if !(4..=2000).contains(&n) {
        eprintln!("error: --n {n} is out of range: 4 … 2000 disks");
        return ExitCode::from(2);
    }
    if !(args.density > 0.0 && args.density <= 0.6) {
        eprintln!(
            "error: --density {} is out of range: 0 < ρ_A ≤ 0.6",
            args.density
        );
        return ExitCode::from(2);
    }
    if !(1_000..=100_000_000).contains(&collisions) {
        eprintln!("error: --collisions {collisions} is out of range: 1000 … 100000000");
        return ExitCode::from(2);
    }
    let name = match args.scene {
        Scene::HardDisks => "hard-disks",
        Scene::ThermalWalls => "thermal-walls",
    };
    let dir = args.out.join(name);
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!(
            "error: --out {}: cannot create the folder ({e})",
            dir.display()
        );
        return ExitCode::from(2);
    }
    let pieces = Pieces::of(args.solutions);
    let (scene, density, seed) = (args.scene, args.density, args.seed);
    let m = match crate::grading::run_contained(move || {
        simulate(scene, n, density, collisions, seed, &pieces)
    }) {
        Ok(Ok(m)) => m,
        Ok(Err(e)) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
        Err(outcome) => {
            eprintln!(
                "error: a piece of yours stopped the run: {}",
                outcome.reason()
            );
            return ExitCode::FAILURE;
        }
    };
    let whose = if args.solutions {
        "the worked solutions'"
    } else {
        "your"
    };
    println!(
        "{name}: {n} disks at ρ_A = {}, {} collisions measured after {collisions} to relax, with {whose} pieces ({:.1} s)",
        args.density, collisions, m.seconds
    );
    if let Some(z) = m.z {
        println!(
            "  Z = pA/(N k_B T) = {z:.4}; Henderson's eq 4 gives {:.4}",
            theory::henderson_z(args.density)
        );
        println!(
            "  largest relative energy drift {:.1e} (round-off is 1e-13)",
            m.energy_drift
        );
    }
    println!(
        "  k_B T of the gas = {:.4}; {}",
        m.temperature,
        if m.z.is_some() {
            "the start's is 1"
        } else {
            "the walls' is 1"
        }
    );
    let bins: Vec<(f64, f64)> = m
        .speeds
        .iter()
        .enumerate()
        .map(|(k, &h)| ((k as f64 + 0.5) * SPEED_BIN, h))
        .collect();
    let maxwell: Vec<(f64, f64)> = bins
        .iter()
        .map(|&(c, _)| {
            (
                c,
                theory::maxwell_speed_bin(c - 0.5 * SPEED_BIN, c + 0.5 * SPEED_BIN, 1.0, 1.0)
                    / SPEED_BIN,
            )
        })
        .collect();
    let deviation = bins
        .iter()
        .zip(&maxwell)
        .map(|(a, b)| (a.1 - b.1).abs())
        .fold(0.0, f64::max);
    println!(
        "  speed density: largest deviation from Maxwell's at k_B T = 1 is {deviation:.3} (its peak is {:.3})",
        (-0.5f64).exp()
    );
    let chart = Chart {
        title: format!(
            "{name} with {whose} pieces: N = {n}, ρ_A = {}",
            args.density
        ),
        x_label: "speed c (units of √(k_B T/m))".into(),
        y_label: "probability density of c".into(),
        series: vec![
            Series::line("2D Maxwell at k_B T = 1", maxwell),
            Series::data("your run (time average)", bins, None),
        ],
    };
    if let Err(e) = chart.write(&dir, "speeds") {
        eprintln!(
            "error: --out {}: cannot write the figure ({e})",
            dir.display()
        );
        return ExitCode::from(2);
    }
    println!("  wrote {}", dir.join("speeds.png").display());
    ExitCode::SUCCESS
}
