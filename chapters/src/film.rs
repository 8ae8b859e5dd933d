//! Films of a running simulation (`--animate FILE.gif`): the disks drawn to scale, coloured by
//! something physical, at frames sampled at exact times between events.
//!
//! A frame at time t runs the simulation up to its last event before t
//! ([`Simulation::run_before`]) and reads every disk there ([`Simulation::state_at`]), so a frame
//! falls wherever the film wants it, and filming never changes the run: the events that follow are
//! those of the run nobody watched. A study films a copy of its simulation, so its results are the
//! same bits with or without `--animate`.

use engine::{EventQueue, Flight, Simulation, Vec2};
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// The flag of a study that can film its scene.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct Flags {
    /// Also write a film of the scene, as this GIF file in the output folder (or at this absolute
    /// path): the disks to scale, at frames between events. The results are the same without it.
    #[arg(long, value_name = "FILE.gif")]
    pub animate: Option<PathBuf>,
}

impl Flags {
    /// Checks, before the run, that the film's folder can be written (the output folder itself
    /// is checked by the driver).
    pub fn check(&self) -> Result<(), engine::InputError> {
        match self.animate.as_deref().and_then(Path::parent) {
            Some(dir) if dir.is_absolute() => crate::check_writable("animate", dir),
            _ => Ok(()),
        }
    }

    /// Where the film goes, if one is asked for: `--animate` within `out`.
    pub fn path(&self, out: &Path) -> Option<PathBuf> {
        self.animate.as_ref().map(|f| out.join(f))
    }
}

/// When the frames fall: `frames` of them, `every` time units apart (σ√(m/k_BT) in the notes'
/// units), the first `every` after the start.
#[derive(Clone, Copy, Debug)]
pub struct Schedule {
    pub frames: usize,
    pub every: f64,
}

impl Schedule {
    /// The films of the studies: 120 frames (24 for a `--quick` run) a quarter of a mean free
    /// time apart, with Enskog's collision frequency (Table 4) at area density `rho` and
    /// temperature `t`.
    pub fn quarter_free_times(quick: bool, rho: f64, t: f64) -> Schedule {
        let nu = engine::theory::collision_frequency(
            rho,
            engine::theory::chi_henderson(rho),
            1.0,
            t,
            1.0,
        );
        Schedule {
            frames: if quick { 24 } else { 120 },
            every: 0.25 / nu,
        }
    }
}

/// One disk as a frame draws it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drawn {
    pub centre: Vec2,
    pub radius: f64,
    pub colour: RGBColor,
}

/// One frame: its time, the collisions so far, and every disk.
#[derive(Clone, Debug)]
pub struct Frame {
    pub time: f64,
    pub collisions: u64,
    pub disks: Vec<Drawn>,
}

/// Films `sim` (run forward: film a copy) on `schedule`, keeping the disks seen in the region
/// `view` = [0, Lx] × [0, Ly] of the box, disk `i` of velocity `v` coloured `colour(i, v)`.
pub fn record<F: Flight, Q: EventQueue>(
    sim: &mut Simulation<F, Q>,
    schedule: Schedule,
    view: [f64; 2],
    colour: impl Fn(usize, Vec2) -> RGBColor,
) -> Vec<Frame> {
    let start = sim.time();
    (1..=schedule.frames)
        .map(|k| {
            let t = start + k as f64 * schedule.every;
            sim.run_before(t, &mut ());
            let disks = (0..sim.len())
                .filter_map(|i| {
                    let ((centre, v), radius) = (sim.state_at(i, t), 0.5 * sim.species_of(i).sigma);
                    let seen = centre.x < view[0] + radius && centre.y < view[1] + radius;
                    seen.then(|| Drawn {
                        centre,
                        radius,
                        colour: colour(i, v),
                    })
                })
                .collect();
            Frame {
                time: t,
                collisions: sim.counters().collisions,
                disks,
            }
        })
        .collect()
}

/// The colour of a disk moving at `speed` in a gas at temperature `t` (k_B = m = 1): eight bands of
/// the viridis map, each of 3/8 of a thermal speed √(k_BT/m), from at rest (dark blue) to three
/// thermal speeds and beyond (yellow). Few colours keep a film of many disks small.
pub fn speed_colour(speed: f64, t: f64) -> RGBColor {
    let band = (8.0 * speed / (3.0 * t.sqrt())).floor().min(7.0);
    let (r, g, b) = ViridisRGB::get_color(band / 7.0).rgb();
    RGBColor(r, g, b)
}

/// Pixels per unit length for a region `l` drawn `width` pixels wide at most and as many high.
pub fn scale(l: [f64; 2], width: u32) -> f64 {
    width as f64 / l[0].max(l[1])
}

/// The pixel of the point `r` in a region `l` drawn at `scale` pixels per unit (y up).
pub fn pixel(r: Vec2, l: [f64; 2], scale: f64) -> (i32, i32) {
    let height = (l[1] * scale).round() as i32;
    (
        (r.x * scale).round() as i32,
        height - (r.y * scale).round() as i32,
    )
}

/// Writes the frames, recorded for the region `view` = [0, Lx] × [0, Ly] of the box (all of it, or
/// a corner where the disks are many), as an animated GIF `width` pixels wide at most, `delay`
/// milliseconds per frame, each frame captioned with `title`, its time and its collisions.
pub fn write_gif(
    path: &Path,
    view: [f64; 2],
    frames: &[Frame],
    title: &str,
    width: u32,
    delay: u32,
) -> Result<(), Box<dyn std::error::Error>> {
    crate::plot::register_fonts();
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    let l = view;
    let s = scale(l, width);
    let (w, h) = ((l[0] * s).round() as u32, (l[1] * s).round() as u32);
    let caption = 22;
    let root = BitMapBackend::gif(path, (w, h + caption), delay)?.into_drawing_area();
    for frame in frames {
        root.fill(&WHITE)?;
        let (top, picture) = root.split_vertically(caption);
        top.draw(&Text::new(
            format!(
                "{title}   t = {:.2}   {} collisions",
                frame.time, frame.collisions
            ),
            (6, 4),
            ("sans-serif", 14).into_font(),
        ))?;
        picture.draw(&Rectangle::new(
            [(0, 0), (w as i32 - 1, h as i32 - 1)],
            BLACK.stroke_width(1),
        ))?;
        for d in &frame.disks {
            let radius = ((d.radius * s).round() as u32).max(1);
            picture.draw(&Circle::new(
                pixel(d.centre, l, s),
                radius,
                d.colour.filled(),
            ))?;
        }
        root.present()?;
    }
    Ok(())
}
