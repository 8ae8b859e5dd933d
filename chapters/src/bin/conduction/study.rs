//! A study: the independent initial conditions of one state run in parallel, checkpointed, and the
//! states of a sweep.
use super::*;

/// One state, its initial conditions advanced under a checkpoint session: new, or resumed from
/// `--resume` and measured up to `--collisions` per initial condition in blocks of the saved size.
pub(crate) fn checkpointed_study(
    base: State,
    args: &Args,
    driver: &Driver,
) -> Result<(Outcome, Plan), Box<dyn std::error::Error>> {
    let resumed = driver.resumed::<(State, Plan), Initial>();
    let resuming = resumed.is_some();
    let ((state, mut plan), mut runs) = resumed.unwrap_or_else(|| {
        let state = if args.fr_star {
            with_fr_star(base, args, driver.seed())
        } else {
            base
        };
        let plan = plan_for(&state, args);
        let runs = replicas(args.schedule.runs, driver.seed(), |seed| {
            Initial::new(&state, plan, args.mesh, seed)
        });
        ((state, plan), runs)
    });
    if let (true, Some(c)) = (resuming, args.schedule.collisions) {
        let blocks = (c / plan.per_block) as usize;
        if blocks < plan.blocks {
            return Err(Box::new(InputError::range(
                "collisions",
                c,
                format!(
                    "≥ {} (the saved plan measures {} blocks of {})",
                    plan.blocks as u64 * plan.per_block,
                    plan.blocks,
                    plan.per_block
                ),
            )));
        }
        plan.blocks = blocks;
        for r in &mut runs {
            r.measure_blocks(blocks);
        }
    }
    let runs = driver.advance(&(state, plan), runs)?;
    if let Some(path) = args.film.path(driver.out()) {
        // from the end of the run, at the mean state's mean free time
        let (rho, t) = (state.gas.density.get(), state.mean_temperature());
        let schedule = film::Schedule::quarter_free_times(driver.quick(), rho, t);
        let (frames, l) = runs[0].film(schedule);
        let title = format!(
            "N = {}, C_t = {}, Fr = {:.2}: colour: speed",
            state.gas.n, state.ct, state.fr
        );
        film::write_gif(&path, l, &frames, &title, 480, 100)?;
        println!(
            "wrote the film {} ({} frames)",
            path.display(),
            frames.len()
        );
    }
    Ok((
        Outcome::new(state, runs.into_iter().map(Initial::finish).collect()),
        plan,
    ))
}

pub(crate) fn study(state: State, plan: Plan, args: &Args, seed: u64) -> Outcome {
    let runs = (0..args.schedule.runs as u64)
        .into_par_iter()
        .map(|k| run(&state, plan, args.mesh, seed + k))
        .collect();
    Outcome::new(state, runs)
}

/// The state whose Fr* = g L/ΔT* is `state.fr`: a pilot run of one initial condition (5 τ of
/// relaxation, 5 τ measured) gives ΔT*/ΔT at the requested g, and Fr = Fr* ΔT*/ΔT.
pub(crate) fn with_fr_star(state: State, args: &Args, seed: u64) -> State {
    let pilot = Plan {
        relax: state.collisions_in(5.0 * state.tau()),
        blocks: 4,
        per_block: state.collisions_in(1.25 * state.tau()),
    };
    let o = Outcome::new(state, vec![run(&state, pilot, args.mesh, seed + 1_000_000)]);
    State {
        fr: state.fr * o.dt_ratio().0,
        ..state
    }
}

/// The plan of a state; a `--quick` run relaxes for at most 5 τ and measures at most 20.
pub(crate) fn plan_for(state: &State, args: &Args) -> Plan {
    args.schedule
        .plan(state, args.common.quick.then_some((5.0, 20.0)))
}

/// The states a sweep visits.
pub(crate) fn sweep_states(
    sweep: Sweep,
    base: State,
    values: &[f64],
) -> Result<Vec<State>, InputError> {
    let defaults: Vec<f64> = match sweep {
        Sweep::Ct => (1..=9).map(|k| k as f64 / 10.0).collect(),
        Sweep::Density => vec![0.1, 0.2, 0.3, 0.4, 0.5],
        Sweep::N => vec![100.0, 300.0, 900.0, 1521.0, 2500.0],
    };
    let values = if values.is_empty() { &defaults } else { values };
    values
        .iter()
        .map(|&x| {
            let s = match sweep {
                Sweep::Ct => State { ct: x, ..base },
                Sweep::Density => State {
                    gas: Gas {
                        density: AreaDensity::new(x)?,
                        ..base.gas
                    },
                    fr: theory::henderson_z(x),
                    ..base
                },
                Sweep::N => {
                    if !(x >= 2.0 && x.fract() == 0.0) {
                        return Err(InputError::range("values", x, "whole numbers of disks ≥ 2"));
                    }
                    State {
                        gas: Gas {
                            n: DiskCount::new(x as usize)?,
                            ..base.gas
                        },
                        ..base
                    }
                }
            };
            s.check().map(|_| s)
        })
        .collect()
}
