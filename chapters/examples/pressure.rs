//! `pressure`: a study in one file, the template for a new one. The compressibility factor Z of
//! hard disks (the collisional virial, eq 3) against Henderson's equation of state (eq 4), with its
//! error bar from blocks. Run it with `cargo run --release -p chapters --example pressure --
//! --quick`.

use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::output::Headline;
use engine::{AreaDensity, DiskCount, Free, InputError, Simulation, init, stats, theory};

/// Z of hard disks in a periodic box against Henderson's equation of state (eqs 3–4).
#[derive(clap::Parser)]
struct Args {
    /// Number of disks.
    #[arg(long, default_value = "400")]
    n: DiskCount,
    /// Area density ρ_A = πNσ²/(4L²) (eq 2), 0 < ρ_A < 0.9069.
    #[arg(long, default_value = "0.3")]
    density: AreaDensity,
    /// Blocks for the error bar.
    #[arg(long, default_value_t = 20)]
    blocks: usize,
    #[command(flatten)]
    common: Common,
}

impl Study for Args {
    const NAME: &'static str = "pressure";

    fn check(&self) -> Result<(), InputError> {
        if !(2..=1000).contains(&self.blocks) {
            return Err(InputError::range("blocks", self.blocks, "2 … 1000"));
        }
        Ok(())
    }

    fn run(&self, driver: &Driver) -> RunResult {
        // the scene: N disks on a lattice, Maxwellian velocities at T = 1
        let (scene, disks) = init::periodic_lattice_gas(self.n, self.density, driver.seed())?;
        let mut sim: Simulation = Simulation::new(&scene, &disks, Free, driver.seed())?;
        let n = self.n.get() as u64;
        let per_block = if driver.quick() { 5 } else { 50 } * n;
        sim.run_collisions(20 * n, &mut ()); // relax: the lattice melts

        // the measurement: Z = 1 + (Σ r·Δp)/(2 K t) over each block (eq 3)
        let bar = driver.collisions(per_block * self.blocks as u64);
        let mut z = Vec::new();
        for _ in 0..self.blocks {
            let (w0, t0) = (sim.virial(), sim.time());
            sim.run_collisions(per_block, &mut ());
            let k = sim.kinetic_energy();
            z.push(1.0 + (sim.virial() - w0) / (2.0 * (sim.time() - t0) * k));
            bar.inc(per_block);
        }
        bar.finish_and_clear();

        // the analysis and the report: the value, its error bar, the theory beside it
        let (value, stderr) = stats::mean_stderr(&z);
        let henderson = theory::henderson_z(self.density.get());
        let mut summary = driver.summary();
        summary.input("n", self.n);
        summary.input("density", self.density.get());
        summary.input("blocks", self.blocks);
        summary.run("collisions", sim.counters().collisions);
        let measured = (value, stderr.unwrap_or(f64::NAN));
        summary.result(
            "Z",
            Headline::measured(measured, Some(henderson), "Henderson, eq 4"),
        );
        let path = driver.write_summary(&summary)?;
        println!(
            "Z = {value:.4} ± {:.4} against Henderson's {henderson:.4}; wrote {}",
            measured.1,
            path.display()
        );
        Ok(())
    }
}

fn main() {
    driver::main::<Args>()
}
