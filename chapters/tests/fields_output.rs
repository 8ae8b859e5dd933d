//! The field tables and maps the studies write from the observation mesh.

use chapters::fields::{FieldMap, QUANTITIES, cell_means, write_cells, write_profile};
use chapters::plot::Figure;
use engine::mesh::over_blocks;
use engine::{Free, Mesh, Wall};

fn sheared_gas_blocks() -> Vec<engine::mesh::Block> {
    let wall = |velocity| Wall::MovingThermal {
        temperature: 1.0,
        velocity,
    };
    let mut sim = cross_tests::gas_between_walls(wall(-1.0), wall(1.0), 1.0, Free, 3);
    sim.run_collisions(20_000, &mut ());
    let mut mesh = Mesh::new([3, 5], &mut sim).unwrap();
    for _ in 0..4 {
        sim.run_collisions(5_000, &mut mesh);
        mesh.close_block(&mut sim);
    }
    mesh.blocks().to_vec()
}

#[test]
fn profiles_and_cells_are_written_with_every_field_and_its_error_bar() {
    let blocks = sheared_gas_blocks();
    let dir = tempfile::tempdir().unwrap();
    let path = write_profile(dir.path(), "profile.csv", 1, &blocks).unwrap();
    let mut reader = csv::Reader::from_path(&path).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(header.len(), 1 + 2 * QUANTITIES.len());
    assert_eq!(header[0], "y");
    let t = header.iter().position(|h| h == "T").unwrap();
    assert_eq!(header[t + 1], "T_stderr");
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 5);
    for (iy, row) in rows.iter().enumerate() {
        let written: f64 = row[t].parse().unwrap();
        let measured = over_blocks(&blocks, |b| b.row(iy).temperature).0;
        assert_eq!(written, measured);
        assert!(row[t + 1].parse::<f64>().unwrap() > 0.0);
    }
    let cells = write_cells(dir.path(), "cells.csv", &blocks).unwrap();
    let mut reader = csv::Reader::from_path(&cells).unwrap();
    assert_eq!(&reader.headers().unwrap()[1], "y");
    assert_eq!(reader.records().count(), 15);
    let columns = write_profile(dir.path(), "columns.csv", 0, &blocks).unwrap();
    let mut reader = csv::Reader::from_path(&columns).unwrap();
    assert_eq!(&reader.headers().unwrap()[0], "x");
    assert_eq!(reader.records().count(), 3);
}

#[test]
fn a_field_map_is_drawn_as_png_and_svg() {
    let blocks = sheared_gas_blocks();
    let grid = blocks[0].grid;
    let map = FieldMap {
        title: "sheared gas".into(),
        grid,
        scalar_label: "T".into(),
        scalar: cell_means(&blocks, |f| f.temperature),
        arrow_label: "v".into(),
        arrows: {
            let vx = cell_means(&blocks, |f| f.velocity.x);
            let vy = cell_means(&blocks, |f| f.velocity.y);
            vx.into_iter()
                .zip(vy)
                .map(|(x, y)| engine::Vec2::new(x, y))
                .collect()
        },
    };
    let dir = tempfile::tempdir().unwrap();
    map.write(dir.path(), "map").unwrap();
    for ext in ["png", "svg"] {
        let size = std::fs::metadata(dir.path().join(format!("map.{ext}")))
            .unwrap()
            .len();
        assert!(size > 5_000, "map.{ext} is {size} bytes");
    }
}
