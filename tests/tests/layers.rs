//! The engine in layers: the simulator (the event loop, prediction, cells, queues, walls, flights,
//! observers and the mesh) uses neither the continuum theory the studies compare with nor the small
//! worlds of Chapter 1, which sit beside it; and the engine uses none of the chapter library.
use std::path::{Path, PathBuf};

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let path = entry.path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The modules beside the simulator: the continuum theory and the small worlds.
const BESIDE: [&str; 9] = [
    "theory",
    "hydrostatics",
    "grad_couette",
    "soft",
    "two_balls",
    "rods",
    "tonks",
    "bouncer",
    "maxwellization",
];

#[test]
fn the_simulator_uses_neither_the_theory_nor_the_small_worlds() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../engine/src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let simulator: Vec<&PathBuf> = files
        .iter()
        .filter(|f| {
            let stem = f.file_stem().unwrap().to_str().unwrap();
            let top = f
                .strip_prefix(&src)
                .unwrap()
                .components()
                .next()
                .unwrap()
                .as_os_str()
                .to_str()
                .unwrap()
                .trim_end_matches(".rs")
                .to_string();
            !BESIDE.contains(&top.as_str()) && stem != "lib" && stem != "tests"
        })
        .collect();
    assert!(
        simulator.len() > 20,
        "only {} simulator files",
        simulator.len()
    );
    for f in simulator {
        let text = std::fs::read_to_string(f).unwrap();
        for m in BESIDE {
            for pattern in [
                format!("crate::{m}::"),
                format!("crate::{m};"),
                format!("super::{m}::"),
            ] {
                assert!(!text.contains(&pattern), "{} uses {m}", f.display());
            }
        }
        assert!(
            !text.contains("chapters::"),
            "{} uses the chapter library",
            f.display()
        );
    }
}
