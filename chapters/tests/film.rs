//! Films: the frames fall at the times asked for, between events; each disk is drawn where the
//! simulation has it at that time, in its colour; and a study's results are the same bits with or
//! without `--animate`.
mod common;
use chapters::film::{self, Schedule};
use common::{assert_refused, quick};
use engine::{AreaDensity, DiskCount, Free, Simulation, init};
use std::path::Path;

fn gas() -> Simulation {
    let n = DiskCount::new(300).unwrap();
    let (scene, disks) = init::periodic_lattice_gas(n, AreaDensity::new(0.3).unwrap(), 4).unwrap();
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 4).unwrap();
    sim.run_collisions(3000, &mut ());
    sim
}

/// The frames of a GIF: (width, height, RGBA pixels) each.
fn frames_of(path: &Path) -> Vec<(u16, u16, Vec<u8>)> {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options
        .read_info(std::fs::File::open(path).unwrap())
        .unwrap();
    let mut frames = Vec::new();
    while let Some(f) = decoder.read_next_frame().unwrap() {
        frames.push((f.width, f.height, f.buffer.to_vec()));
    }
    frames
}

#[test]
fn a_film_draws_every_disk_where_the_simulation_has_it_at_the_frame_time() {
    let schedule = Schedule {
        frames: 12,
        every: 0.37,
    };
    let colour = |_: usize, v: engine::Vec2| film::speed_colour(v.norm(), 1.0);
    let mut copy = gas();
    let l = copy.box_size();
    let frames = film::record(&mut copy, schedule, l, colour);
    assert_eq!(frames.len(), 12);
    // the same times on another copy: each frame holds the disks as they are at its time
    let mut check = gas();
    let start = check.time();
    for (k, f) in frames.iter().enumerate() {
        let t = start + (k + 1) as f64 * 0.37;
        assert!((f.time - t).abs() < 1e-12);
        check.run_before(t, &mut ());
        assert!(check.time() <= t);
        assert_eq!(f.disks.len(), 300, "the whole box is in view");
        for (i, d) in f.disks.iter().enumerate() {
            assert_eq!(d.centre, check.state_at(i, t).0, "frame {k}, disk {i}");
        }
    }
    // and the frames fall between events: few disks sit where they were at their last event
    let moved = (0..check.len())
        .filter(|&i| check.state_at(i, check.time() + 0.01) != check.state(i))
        .count();
    assert!(moved > 290, "{moved}");

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("gas.gif");
    film::write_gif(&path, l, &frames, "test", 400, 100).unwrap();
    let decoded = frames_of(&path);
    assert_eq!(decoded.len(), 12);
    let s = film::scale(l, 400);
    for ((w, h, pixels), f) in decoded.iter().zip(&frames) {
        // the caption strip (22 pixels) above the box
        let caption = *h as i32 - (l[1] * s).round() as i32;
        assert_eq!(caption, 22);
        for d in &f.disks {
            let (x, y) = film::pixel(d.centre, l, s);
            let (x, y) = (
                x.clamp(0, *w as i32 - 1),
                (y + caption).clamp(0, *h as i32 - 1),
            );
            let at = 4 * (y as usize * *w as usize + x as usize);
            let drawn = &pixels[at..at + 3];
            let want = [d.colour.0, d.colour.1, d.colour.2];
            // a GIF frame keeps at most 256 colours, so a pixel may move by a few tens; it is
            // still far from the white background (every viridis colour is)
            let off = |c: [u8; 3]| {
                drawn
                    .iter()
                    .zip(c)
                    .map(|(a, b)| a.abs_diff(b))
                    .max()
                    .unwrap()
            };
            assert!(off(want) <= 40, "{drawn:?} for {want:?} at {:?}", d.centre);
            assert!(off([255, 255, 255]) > 100, "{drawn:?} is background");
        }
    }
}

#[test]
fn hard_disks_films_its_gas_and_finds_the_same_results() {
    let bin = env!("CARGO_BIN_EXE_hard-disks");
    let (plain, filmed) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let a = quick(bin, &[], plain.path());
    let b = quick(bin, &["--animate", "film.gif"], filmed.path());
    let gif = filmed.path().join("film.gif");
    assert_eq!(a["results"], b["results"], "the film changed the run");
    let frames = frames_of(&gif);
    assert_eq!(frames.len(), 24);
    assert!(std::fs::metadata(&gif).unwrap().len() < 6_000_000);
    assert_refused(bin, &["--sweep", "--animate", "x.gif"], "animate");
    assert_refused(bin, &["--animate", "/proc/x.gif"], "animate");
    // an absolute path is taken as it is
    let elsewhere = tempfile::tempdir().unwrap();
    let at = elsewhere.path().join("gas.gif");
    quick(bin, &["--animate", at.to_str().unwrap()], plain.path());
    assert_eq!(frames_of(&at).len(), 24);
}

#[test]
fn conduction_films_its_column_and_finds_the_same_results() {
    let bin = env!("CARGO_BIN_EXE_conduction");
    let (plain, filmed) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let a = quick(bin, &[], plain.path());
    let b = quick(bin, &["--animate", "film.gif"], filmed.path());
    assert_eq!(a["results"], b["results"], "the film changed the run");
    assert_eq!(frames_of(&filmed.path().join("film.gif")).len(), 24);
    assert_refused(bin, &["--sweep", "ct", "--animate", "x.gif"], "animate");
}
