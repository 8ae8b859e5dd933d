//! Building a simulation: every parameter and the initial state checked, the future event list
//! initialised (Fig. 2, steps 0a and 0b).
use super::*;

impl<F: Flight, Q: EventQueue> Simulation<F, Q> {
    /// Builds the simulation from a scene, the disks in it, the law of flight and a seed for the
    /// random numbers of thermal walls. Checks every parameter and the initial state (inside the box,
    /// no overlaps) and initialises the future event list (Fig. 2, steps 0a and 0b).
    pub fn new(scene: &Scene, disks: &[Disk], flight: F, seed: u64) -> Result<Self, InputError> {
        let n = disks.len();
        if n == 0 {
            return Err(InputError::range("n", 0, "n ≥ 1"));
        }
        // (the cells' heads bound the disks more tightly: `Cells::new` refuses more, below)
        if n + scene.timers >= MAX_DISKS {
            return Err(InputError::range("n", n, format!("n < {MAX_DISKS}")));
        }
        for (name, l) in [("box width", scene.lx), ("box height", scene.ly)] {
            if !(l > 0.0 && l.is_finite()) {
                return Err(InputError::range(name, l, "a finite length > 0"));
            }
        }
        scene.walls.validate()?;
        validate_profiles(&scene.walls, &scene.profiles)?;
        let g = flight.g();
        if !(g >= 0.0 && g.is_finite()) {
            return Err(InputError::range("g", g, "g ≥ 0 (finite), pointing to −y"));
        }
        if g > 0.0 && scene.walls.periodic_axis(1) {
            return Err(InputError::Contradiction(
                "walls: gravity along y needs a floor and a ceiling, not periodic bottom/top"
                    .into(),
            ));
        }
        if scene.species.is_empty() {
            return Err(InputError::range("species", 0, "at least one species"));
        }
        for s in &scene.species {
            if !(s.mass > 0.0 && s.mass.is_finite()) {
                return Err(InputError::range("mass", s.mass, "m > 0 (finite)"));
            }
            if !(s.sigma > 0.0 && s.sigma.is_finite()) {
                return Err(InputError::range("sigma", s.sigma, "σ > 0 (finite)"));
            }
        }
        let ns = scene.species.len();
        let mut contact = vec![0.0; ns * ns];
        for a in 0..ns {
            for b in 0..ns {
                contact[a * ns + b] = 0.5 * (scene.species[a].sigma + scene.species[b].sigma);
            }
        }
        // left empty for a scene of plain hard disks, so the prediction loop never looks at it
        let mut steps: Vec<Option<Steps>> = Vec::new();
        if !scene.potentials.is_empty() {
            steps = vec![None; ns * ns];
        }
        for pp in &scene.potentials {
            let [a, b] = pp.species;
            if a >= ns || b >= ns {
                return Err(InputError::range(
                    "potential species",
                    format!("{a}, {b}"),
                    format!("indices below {ns}"),
                ));
            }
            pp.steps.validate()?;
            if steps[a * ns + b].is_some() {
                return Err(InputError::Contradiction(format!(
                    "potentials: species pair ({a}, {b}) is given twice"
                )));
            }
            for (x, y) in [(a, b), (b, a)] {
                steps[x * ns + y] = Some(pp.steps.clone());
                contact[x * ns + y] = pp.steps.core.unwrap_or(0.0);
            }
        }
        let range = contact
            .iter()
            .copied()
            .chain(steps.iter().flatten().map(Steps::range))
            .fold(0.0, f64::max);
        let l = [scene.lx, scene.ly];
        let periodic = [scene.walls.periodic_axis(0), scene.walls.periodic_axis(1)];
        let side = scene
            .cell_side
            .unwrap_or_else(|| Cells::default_side(l, periodic, range, n));
        if !(side >= range && side.is_finite()) {
            return Err(InputError::range(
                "cell side",
                side,
                format!("≥ the interaction range {range} (finite)"),
            ));
        }
        if !(1..=255).contains(&scene.list_capacity) {
            return Err(InputError::range(
                "list capacity",
                scene.list_capacity,
                "1 … 255 events per disk",
            ));
        }
        let mut cells = Cells::new(l, periodic, side, n)?;

        let mut particles = crate::memory::with_capacity(n);
        for (i, d) in disks.iter().enumerate() {
            let s = scene.species.get(d.species).ok_or_else(|| {
                InputError::range("species", d.species, format!("an index below {ns}"))
            })?;
            if !(d.v.x.is_finite() && d.v.y.is_finite()) {
                return Err(InputError::range(
                    "velocity",
                    format!("{:?} (disk {i})", d.v),
                    "finite",
                ));
            }
            let mut r = d.r;
            for a in 0..2 {
                let x = r.get_mut(a);
                let ok = if periodic[a] {
                    *x = x.rem_euclid(l[a]);
                    x.is_finite()
                } else {
                    *x >= 0.5 * s.sigma && *x <= l[a] - 0.5 * s.sigma
                };
                if !ok {
                    return Err(InputError::range(
                        "position",
                        format!("{:?} (disk {i})", d.r),
                        "inside the box, at least σ/2 from every wall",
                    ));
                }
            }
            let cell = cells.locate(r);
            cells.insert(i, cells.index(cell));
            particles.push(Particle {
                r,
                v: d.v,
                t: 0.0,
                seen: 0.0,
                counter: 0,
                cell,
                species: d.species as u32,
            });
        }
        let mut sim = Simulation {
            flight,
            walls: scene.walls,
            profiles: scene.profiles.clone(),
            l,
            periodic,
            species: scene.species.clone(),
            contact,
            steps,
            well_energy: 0.0,
            particles,
            ids: (0..n as u32).collect(),
            slots: (0..n as u32).collect(),
            lists: EventLists::new(n, scene.list_capacity),
            cells,
            queue: Q::with_leaves(n + scene.timers),
            timers: vec![f64::INFINITY; scene.timers],
            now: 0.0,
            origin: 0.0,
            rng: Xoshiro256PlusPlus::seed_from_u64(seed),
            counters: Counters::default(),
            virial: 0.0,
            closest_contact2: f64::INFINITY,
            tally: [WallTally::default(); 4],
            events_since_rebase: 0,
            near: Candidates::default(),
        };
        let closest = sim.min_contact_ratio();
        if closest < 1.0 - 1e-12 {
            return Err(InputError::range(
                "initial state",
                format!("closest pair at {closest:.6} × contact distance"),
                "no overlapping disks",
            ));
        }
        sim.well_energy = sim.stepped_energy();
        sim.sort_by_cell();
        for i in 0..n {
            sim.predict_all(i, None);
            sim.queue.set(i, sim.lists.min_time(i));
        }
        Ok(sim)
    }
}
