//! Initial states: every placement puts N disks inside the box without overlaps (checked by brute
//! force over periodic images), and the velocities have zero momentum and kinetic temperature exactly T.

use cross_tests::rng;
use engine::{AreaDensity, DiskCount, Vec2, init};

fn closest_pair(r: &[Vec2], l: [f64; 2], periodic: [bool; 2]) -> f64 {
    let mut best = f64::INFINITY;
    for i in 0..r.len() {
        for k in 0..i {
            let mut d = r[i] - r[k];
            for (a, (&p, &la)) in periodic.iter().zip(&l).enumerate() {
                if p {
                    let x = d.get_mut(a);
                    *x -= la * (*x / la).round();
                }
            }
            best = best.min(d.norm());
        }
    }
    best
}

#[test]
fn every_placement_fits_n_disks_without_overlap_inside_the_box() {
    let cases = [
        (init::Placement::Triangular, 0.80, [true, true]),
        (init::Placement::Triangular, 0.70, [false, false]),
        (init::Placement::Triangular, 0.60, [true, false]),
        (init::Placement::Square, 0.70, [true, true]),
        (init::Placement::Square, 0.60, [false, false]),
        (init::Placement::Random, 0.30, [true, true]),
        (init::Placement::Random, 0.20, [false, true]),
    ];
    for (placement, rho, periodic) in cases {
        let n = 300;
        let l = init::square_box_side(
            DiskCount::new(n).unwrap(),
            AreaDensity::new(rho).unwrap(),
            1.0,
        );
        let r = init::positions(
            DiskCount::new(n).unwrap(),
            [l, l],
            periodic,
            1.0,
            placement,
            &mut rng(8),
        )
        .unwrap();
        assert_eq!(r.len(), n);
        let closest = closest_pair(&r, [l, l], periodic);
        assert!(
            closest >= 1.0 - 1e-12,
            "{placement:?} at {rho}: closest pair {closest}"
        );
        for p in &r {
            for (a, &wrapped) in periodic.iter().enumerate() {
                let x = p.get(a);
                let ok = if wrapped {
                    (0.0..=l).contains(&x)
                } else {
                    x >= 0.5 - 1e-12 && x <= l - 0.5 + 1e-12
                };
                assert!(
                    ok,
                    "{placement:?} at {rho}: {p:?} outside the box of side {l}"
                );
            }
        }
    }
}

#[test]
fn square_lattice_cannot_exceed_its_own_close_packing() {
    // a square lattice packs at most π/4 ≈ 0.785
    let n = 400;
    let l = init::square_box_side(
        DiskCount::new(n).unwrap(),
        AreaDensity::new(0.80).unwrap(),
        1.0,
    );
    let e = init::positions(
        DiskCount::new(n).unwrap(),
        [l, l],
        [true, true],
        1.0,
        init::Placement::Square,
        &mut rng(1),
    );
    assert!(e.unwrap_err().to_string().contains("density"));
}

#[test]
fn maxwellian_has_zero_momentum_and_exact_temperature() {
    let masses: Vec<f64> = (0..1000)
        .map(|k| if k % 3 == 0 { 2.0 } else { 1.0 })
        .collect();
    let v = init::maxwellian(&masses, 1.7, &mut rng(4));
    let p = masses
        .iter()
        .zip(&v)
        .fold(Vec2::ZERO, |acc, (&m, &vi)| acc + m * vi);
    let k: f64 = masses
        .iter()
        .zip(&v)
        .map(|(&m, vi)| 0.5 * m * vi.norm2())
        .sum();
    assert!(p.norm() < 1e-10, "total momentum {p:?}");
    assert!(
        (k / masses.len() as f64 - 1.7).abs() < 1e-12,
        "2K/(dN) = {}",
        k / masses.len() as f64
    );
}
