//! What the stages give (the slip velocity next to the side walls against −q/(8p), eq 58; the
//! profiles; Table 5) and how it is written.
use super::*;

/// What Table 5 reports for one system, and the profiles behind it.
pub(crate) struct Outcome {
    pub(crate) system: System,
    pub(crate) a: Stage,
    pub(crate) b: Stage,
    pub(crate) v_slip: (f64, f64),
    pub(crate) q: (f64, f64),
    pub(crate) p: (f64, f64),
    pub(crate) q_over_8p: (f64, f64),
}

// ANCHOR: slip
/// Rows in the middle of the height (20 % … 80 %), away from the floor and ceiling corners.
pub(crate) fn middle_rows(m: usize) -> std::ops::Range<usize> {
    (m as f64 * 0.2).round() as usize..(m as f64 * 0.8).round() as usize
}

/// v_z of the gas in the columns next to the side walls, in the middle rows.
pub(crate) fn v_slip(b: &Block) -> f64 {
    let m = b.grid.cells[0];
    let rows = middle_rows(b.grid.cells[1]);
    0.5 * (b.region(0..1, rows.clone()).velocity.y + b.region(m - 1..m, rows).velocity.y)
}

/// The bulk's fields: all columns, the middle rows.
pub(crate) fn bulk(b: &Block) -> engine::Fields {
    b.region(0..b.grid.cells[0], middle_rows(b.grid.cells[1]))
}

// ANCHOR_END: slip

impl Outcome {
    pub(crate) fn new(system: System, a: Stage, b: Stage) -> Self {
        let q = over(&b.blocks, |b| bulk(b).heat_flux().y);
        let p = over(&b.blocks, |b| bulk(b).pressure());
        Outcome {
            system,
            v_slip: over(&b.blocks, v_slip),
            q,
            p,
            q_over_8p: over(&b.blocks, |b| {
                let f = bulk(b);
                f.heat_flux().y / (8.0 * f.pressure())
            }),
            a,
            b,
        }
    }
}

pub(crate) fn write_system(o: &Outcome, dir: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let grid = o.b.blocks[0].grid;
    let m = grid.cells[1];
    let wall_v = |k: usize| {
        over(&o.b.blocks, |b| {
            let mx = b.grid.cells[0];
            0.5 * (b.cell(0, k).velocity.y + b.cell(mx - 1, k).velocity.y)
        })
    };
    let rows: Vec<Vec<f64>> = (0..m)
        .map(|k| {
            let (v, ve) = wall_v(k);
            let (t, te) = over(&o.a.blocks, |b| b.row(k).temperature);
            let (tb, tbe) = over(&o.b.blocks, |b| b.row(k).temperature);
            vec![grid.centre(1, k), t, v, te, ve, tb, tbe]
        })
        .collect();
    write_csv(
        dir,
        "profile.csv",
        &[
            "z",
            "T",
            "v_z_wall",
            "T_stderr",
            "v_z_wall_stderr",
            "T_B",
            "T_B_stderr",
        ],
        &rows,
    )?;
    // v_z across the box, in the middle rows: slip down along the walls, return flow up the middle
    let mx = grid.cells[0];
    let across: Vec<Vec<f64>> = (0..mx)
        .map(|ix| {
            let (v, e) = over(&o.b.blocks, |b| {
                b.region(ix..ix + 1, middle_rows(m)).velocity.y
            });
            vec![grid.centre(0, ix), v, e]
        })
        .collect();
    write_csv(
        dir,
        "velocity_across.csv",
        &["x", "v_z", "v_z_stderr"],
        &across,
    )?;
    write_profile(dir, "rows_A.csv", 1, &o.a.blocks)?;
    write_cells(dir, "cells_B.csv", &o.b.blocks)?;
    let l = grid.size[0];
    Chart {
        title: format!(
            "v_z across the box, rows at 20–80 % of the height (N = {}, n = {:.3})",
            o.system.n,
            o.system.number_density()
        ),
        x_label: "x (σ)".into(),
        y_label: "v_z (σ √(k_BT_b/m))".into(),
        series: vec![
            Series::data(
                "measured [B]",
                across.iter().map(|r| (r[0], r[1])).collect(),
                Some(across.iter().map(|r| r[2]).collect()),
            ),
            Series::line(
                "−q/(8p), eq 58 (at the walls)",
                vec![(0.0, -o.q_over_8p.0), (l, -o.q_over_8p.0)],
            ),
            Series::line("0", vec![(0.0, 0.0), (l, 0.0)]),
        ],
    }
    .write(dir, "velocity_across")?;
    Chart {
        title: "Temperature profile of [A], imposed on the side walls of [B]".into(),
        x_label: "z (σ)".into(),
        y_label: "k_BT/k_BT_b".into(),
        series: vec![
            Series::data(
                "[A], periodic sides",
                rows.iter().map(|r| (r[0], r[1])).collect(),
                Some(rows.iter().map(|r| r[3]).collect()),
            ),
            Series::data(
                "[B], rows over the whole width",
                rows.iter().map(|r| (r[0], r[5])).collect(),
                Some(rows.iter().map(|r| r[6]).collect()),
            ),
        ],
    }
    .write(dir, "temperature")?;
    FieldMap {
        title: format!("Thermal slip (Fig. 7 left), N = {}", o.system.n),
        grid,
        scalar_label: "k_BT/k_BT_b".into(),
        scalar: cell_means(&o.b.blocks, |f| f.temperature),
        arrow_label: "velocity".into(),
        arrows: {
            let vx = cell_means(&o.b.blocks, |f| f.velocity.x);
            let vy = cell_means(&o.b.blocks, |f| f.velocity.y);
            vx.iter().zip(&vy).map(|(&x, &y)| Vec2::new(x, y)).collect()
        },
    }
    .write(dir, "velocity_field")?;
    Ok(())
}

/// Table 5's numbers for the system, |v_z| = 0.015 ± 0.002 and |q/8p| = 0.016 ± 0.003 (N = 1444), and
/// 0.014 ± 0.003, 0.020 ± 0.001 (N = 8100).
pub(crate) fn notes_row(n: DiskCount) -> Option<(f64, f64)> {
    match n.get() {
        1444 => Some((0.015, 0.016)),
        8100 => Some((0.014, 0.020)),
        _ => None,
    }
}

pub(crate) fn summarize(s: &mut Summary, o: &Outcome, suffix: &str) {
    let notes = notes_row(o.system.n);
    s.result(
        &format!("v_slip{suffix}"),
        Headline::measured(
            o.v_slip,
            Some(-o.q_over_8p.0),
            "v_z in the mesh columns next to the side walls, rows at 20–80 % of the height; reference: −q/(8p) (eq 58); block errors",
        ),
    );
    s.result(
        &format!("q_over_8p{suffix}"),
        Headline::measured(
            o.q_over_8p,
            notes.map(|r| r.1),
            "q_z/(8p) in the bulk of [B] (rows at 20–80 % of the height); reference: Table 5's |q/8p|",
        ),
    );
    s.result(
        &format!("v_slip_magnitude{suffix}"),
        Headline::measured(
            (o.v_slip.0.abs(), o.v_slip.1),
            notes.map(|r| r.0),
            "|v_z| next to the side walls; reference: Table 5's |v_z|",
        ),
    );
    s.result(
        &format!("pressure{suffix}"),
        Headline::measured(o.p, None, "p = tr P/2 in the bulk of [B]"),
    );
    s.result(
        &format!("q{suffix}"),
        Headline::measured(o.q, None, "q_z in the bulk of [B]"),
    );
}
