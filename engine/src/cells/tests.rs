use super::side::{cost_model_side, free_path};
use super::*;

fn walk(cells: &Cells, cell: usize) -> Vec<u32> {
    let mut disks = Vec::new();
    let mut k = cells.first(cell);
    while k != NONE {
        disks.push(k);
        k = cells.after(k);
    }
    disks
}

#[test]
fn the_walk_past_a_list_end_reads_none_and_visits_what_for_each_in_does() {
    let mut cells = Cells::new([10.0, 10.0], [true, true], 1.0, 5).expect("a valid grid");
    for (k, cell) in [(0, 7), (1, 3), (2, 7), (4, 7)] {
        cells.insert(k, cell);
    }
    cells.remove(2, 7);
    cells.insert(3, 7);
    for cell in 0..cells.len() {
        let mut seen = Vec::new();
        cells.for_each_in(cell, |k| seen.push(k as u32));
        assert_eq!(walk(&cells, cell), seen, "cell {cell}");
    }
    assert_eq!(walk(&cells, 7), [3, 4, 0]);
    assert_eq!(cells.first(0), NONE);
    assert_eq!(cells.after(NONE), NONE);
    // a grid for more disks than a head can name is refused, before anything is allocated
    let refused = Cells::new([10.0, 10.0], [true, true], 1.0, MAX_DISKS + 1);
    assert!(refused.is_err_and(|e| e.to_string().contains("n ≤ 268435455")));
}

proptest::proptest! {
    /// Moves between cells, from any place in a list (head, middle, end, alone), leave every
    /// cell's list holding exactly the disks put there, walked both ways along the links and
    /// by the gathering walk, which trusts the length in the head. The 20 disks start in one
    /// cell, past the longest length a head records.
    #[test]
    fn moves_keep_every_list_exactly_its_disks(
        moves in proptest::collection::vec((0usize..20, 0usize..9), 1..300)
    ) {
        let mut cells = Cells::new([3.5, 3.5], [true, true], 1.0, 20).expect("a valid grid");
        let mut home = [0usize; 20];
        for k in 0..20 {
            cells.insert(k, 0);
        }
        let records = [0u8; 20];
        let mut near = Candidates::default();
        for (k, to) in moves {
            cells.remove(k, home[k]);
            cells.insert(k, to);
            home[k] = to;
            for cell in 0..cells.len() {
                let mut listed = walk(&cells, cell);
                // backwards from the end along `prev`, which must mirror `next`
                let mut back = Vec::new();
                let mut k = listed.last().copied().unwrap_or(NONE);
                while k != NONE {
                    back.push(k);
                    k = cells.prev[k as usize];
                }
                back.reverse();
                proptest::prop_assert_eq!(&back, &listed, "cell {}", cell);
                near.clear();
                cells.gather(&mut near, [NONE, NONE], &records, |w| {
                    w.cell(Neighbour::unshifted(cell));
                });
                let gathered: Vec<u32> = near.as_slice().iter().map(|&(k, _)| k).collect();
                proptest::prop_assert_eq!(&gathered, &listed, "cell {}", cell);
                listed.sort_unstable();
                let mut expected: Vec<u32> =
                    (0..20).filter(|&d| home[d] == cell).map(|d| d as u32).collect();
                expected.sort_unstable();
                proptest::prop_assert_eq!(listed, expected, "cell {}", cell);
            }
        }
    }
}

/// The default side for N = 10⁴ unit disks at area density `rho_a` in a periodic square box.
fn side_at(rho_a: f64) -> f64 {
    let l = (10_000.0 * std::f64::consts::FRAC_PI_4 / rho_a).sqrt();
    Cells::default_side([l, l], [true, true], 1.0, 10_000)
}

#[test]
fn dense_gases_keep_cells_of_the_range_and_dilute_ones_get_the_cost_models_side() {
    for rho_a in [0.9, 0.6, 0.3, 0.2, 0.16, 0.14] {
        assert_eq!(side_at(rho_a), 1.0, "ρ_A = {rho_a}");
    }
    let (s05, s10) = (side_at(0.05), side_at(0.1));
    assert!((2.7..2.95).contains(&s05), "ρ_A = 0.05: {s05}");
    assert!((1.7..1.9).contains(&s10), "ρ_A = 0.1: {s10}");
    // wider as the gas thins, and the same in every unit of length
    let sides: Vec<f64> = [0.12, 0.1, 0.05, 0.02, 0.01].map(side_at).into();
    assert!(sides.windows(2).all(|w| w[0] < w[1]), "{sides:?}");
    // the model's optimum passes 1.5 σ near ρ_A = 0.13; at 0.16 it is 1.28 σ, too close to σ
    assert!(side_at(0.125) > 1.5 && side_at(0.135) == 1.0);
    let n = |rho_a: f64| rho_a / std::f64::consts::FRAC_PI_4;
    let at_016 = cost_model_side(n(0.16), 1.0);
    assert!((1.27..1.29).contains(&at_016), "{at_016}");
    let l = (10_000.0 * std::f64::consts::FRAC_PI_4 / 0.05).sqrt();
    let scaled = Cells::default_side([3.0 * l, 3.0 * l], [true, true], 3.0, 10_000);
    assert!((scaled / 3.0 - s05).abs() < 1e-12 * s05);
}

#[test]
fn the_default_side_leaves_three_cells_on_a_periodic_axis_and_takes_any_box() {
    // 50 disks in a 200 × 15 box: the cost model wants cells of about 6.7
    let d = Cells::default_side([200.0, 15.0], [true, true], 1.0, 50);
    assert!((d - 5.0).abs() < 1e-9, "{d}");
    assert_eq!(
        Cells::new([200.0, 15.0], [true, true], d, 50).map(|c| c.m),
        Ok([40, 3])
    );
    // a walled short axis does not limit it
    let walled = Cells::default_side([200.0, 15.0], [true, false], 1.0, 50);
    assert!((6.5..7.0).contains(&walled), "{walled}");
    assert_eq!(Cells::default_side([10.0, 10.0], [true, true], 1.0, 0), 1.0);
    assert_eq!(Cells::default_side([0.5, 0.5], [false, false], 1.0, 3), 1.0);
}

#[test]
fn interior_cells_name_the_same_neighbours_in_the_same_order_as_the_general_lines() {
    // periodic and walled grids, down to three cells along an axis (one interior column)
    for (l, periodic) in [
        ([7.0, 4.0], [true, true]),
        ([3.0, 9.0], [false, true]),
        ([5.0, 5.0], [false, false]),
        ([6.0, 2.0], [true, false]),
    ] {
        let cells = Cells::new(l, periodic, 1.0, 10).expect("a valid grid");
        for y in 0..cells.m[1] as u32 {
            for x in 0..cells.m[0] as u32 {
                let c = [x, y];
                let edge = |a: usize| c[a] == 0 || c[a] as usize + 1 == cells.m[a];
                let (xs, ys) = (cells.line_through(0, x), cells.line_through(1, y));
                let around: Vec<Neighbour> = ys
                    .steps()
                    .iter()
                    .flat_map(|&yy| xs.steps().iter().map(move |&xx| (xx, yy)))
                    .map(|(xx, yy)| cells.neighbour(xx, yy))
                    .collect();
                let Some(block) = cells.interior_block(c) else {
                    assert!(edge(0) || edge(1), "cell {c:?} of {:?}", cells.m);
                    for (axis, upper) in [(0, false), (0, true), (1, false), (1, true)] {
                        assert_eq!(cells.interior_line_beyond(c, axis, upper), None);
                    }
                    continue;
                };
                assert!(!edge(0) && !edge(1));
                assert_eq!(around.len(), 9);
                for (nb, cell) in around.iter().zip(block) {
                    assert_eq!((nb.cell, nb.shift), (cell, Vec2::ZERO), "around {c:?}");
                }
                for (axis, upper) in [(0, false), (0, true), (1, false), (1, true)] {
                    let ahead = cells.line_through(axis, c[axis]).beyond(upper);
                    let ahead = ahead.expect("an interior cell has cells beyond");
                    let beside = cells.line_through(1 - axis, c[1 - axis]);
                    let general: Vec<usize> = beside
                        .steps()
                        .iter()
                        .map(|&b| {
                            let nb = if axis == 0 {
                                cells.neighbour(ahead, b)
                            } else {
                                cells.neighbour(b, ahead)
                            };
                            assert_eq!(nb.shift, Vec2::ZERO);
                            nb.cell
                        })
                        .collect();
                    let line = cells.interior_line_beyond(c, axis, upper);
                    assert_eq!(line.map(Vec::from), Some(general), "beyond {c:?}");
                }
            }
        }
    }
}

#[test]
fn a_crossing_reaches_the_next_cell_wraps_on_a_periodic_axis_and_stops_at_a_wall() {
    // periodic along x (5 cells), walled along y (4 cells)
    let cells = Cells::new([10.5, 8.5], [true, false], 2.0, 10).expect("a valid grid");
    assert_eq!(cells.m, [5, 4]);
    for cx in 0..5u32 {
        for cy in 0..4u32 {
            let c = [cx, cy];
            assert_eq!(
                cells.across(c, 0, true),
                Some(([(cx + 1) % 5, cy], cx == 4))
            );
            assert_eq!(
                cells.across(c, 0, false),
                Some(([(cx + 4) % 5, cy], cx == 0))
            );
            let up = (cy < 3).then_some(([cx, cy + 1], false));
            let down = (cy > 0).then(|| ([cx, cy - 1], false));
            assert_eq!(
                (cells.across(c, 1, true), cells.across(c, 1, false)),
                (up, down)
            );
        }
    }
}

#[test]
fn the_row_beyond_a_crossing_holds_the_disks_ahead_and_never_the_crossing_disk() {
    // what lets `Simulation::cross` walk that row with no disk to leave out: down to three
    // cells on a periodic axis, where the row beyond the new cell wraps onto the old one's
    for (l, periodic) in [
        ([3.5, 3.5], [true, true]),
        ([4.5, 3.5], [true, false]),
        ([3.5, 5.5], [false, true]),
    ] {
        // (16 disks, so that the cap of 4N cells leaves cells of side 1)
        let mut cells = Cells::new(l, periodic, 1.0, 16).expect("a valid grid");
        assert_eq!(cells.m, l.map(|x| x.floor() as usize));
        let records = [0u8; 16];
        let mut near = Candidates::default();
        for y in 0..cells.m[1] as u32 {
            for x in 0..cells.m[0] as u32 {
                for (axis, upper) in [(0, false), (0, true), (1, false), (1, true)] {
                    let new = [x, y];
                    cells.refill(|_| new);
                    // every disk in the new cell but disk 1, one cell further on, where the
                    // row beyond lies (none past a wall)
                    let ahead = cells.across(new, axis, upper).map(|(c, _)| c);
                    if let Some(c) = ahead {
                        cells.remove(1, cells.index(new));
                        cells.insert(1, cells.index(c));
                    }
                    near.clear();
                    cells.gather_beyond(&mut near, (new, axis, upper), [NONE, NONE], &records);
                    let found: Vec<u32> = near.as_slice().iter().map(|&(k, _)| k).collect();
                    let expected = if ahead.is_some() { vec![1] } else { vec![] };
                    assert_eq!(
                        found, expected,
                        "{new:?} along {axis}, upper {upper}, {l:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn gathering_keeps_every_disk_of_the_cells_but_the_excluded_and_reuses_its_storage() {
    // 12 disks in a 5 × 5 grid: cells 6 and 7 hold three each, 12 holds two, 8 one, 0 three
    let mut cells = Cells::new([10.0, 10.0], [true, true], 2.0, 12).expect("a valid grid");
    let homes = [6, 7, 6, 12, 7, 6, 0, 8, 12, 7, 0, 0];
    for (k, &cell) in homes.iter().enumerate() {
        cells.insert(k, cell);
    }
    let records = [0u8; 12];
    let shift = |c: usize| Vec2::new(c as f64, -(c as f64));
    let block = [6, 7, 8, 11, 12, 13, 0];
    let mut near = Candidates::default();
    for (round, not) in [[NONE, NONE], [2, NONE], [6, 9], [NONE, NONE]]
        .iter()
        .enumerate()
    {
        near.clear();
        let nbs = block.map(|cell| Neighbour {
            cell,
            shift: shift(cell),
        });
        // (the first round starts with no storage: the walk is done again once it has grown)
        cells.gather(&mut near, *not, &records, |w| {
            for nb in nbs {
                w.cell(nb);
            }
        });
        let expected: Vec<(u32, Vec2)> = (block.iter())
            .flat_map(|&c| walk(&cells, c).into_iter().map(move |k| (k, shift(c))))
            .filter(|(k, _)| !not.contains(k))
            .collect();
        assert_eq!(near.as_slice(), expected.as_slice(), "round {round}");
    }
    // a slot is written only at the count kept so far, at most 12
    assert!(near.buf.len() <= 13, "{}", near.buf.len());
}

#[test]
fn the_cost_models_free_path_is_the_theorys_to_the_bit() {
    for rho_a in [0.001, 0.01, 0.05, 0.1, 0.13, 0.3] {
        let theory = crate::theory::mean_free_path(rho_a, crate::theory::chi_henderson(rho_a), 1.0);
        assert_eq!(
            free_path(rho_a, 1.0).to_bits(),
            theory.to_bits(),
            "ρ_A = {rho_a}"
        );
        assert_eq!(
            free_path(rho_a, 1.5).to_bits(),
            crate::theory::mean_free_path(rho_a, crate::theory::chi_henderson(rho_a), 1.5)
                .to_bits()
        );
    }
}
