//! The flags the book's open exercises need, each doing what its exercise asks of it: non-slip floors
//! in `conduction` (Exercise 3), thermal sides in `convection` (Exercise 2), rods of two masses in
//! `hard-rods` (Exercise 2).

mod common;
use common::{assert_refused, quick, value};

#[test]
fn non_slip_floors_shrink_the_wall_jumps_of_conduction() {
    let bin = env!("CARGO_BIN_EXE_conduction");
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let slip = quick(bin, &[], a.path());
    let non_slip = quick(bin, &["--walls", "non-slip"], b.path());
    assert_eq!(non_slip["inputs"]["walls"], "nonslip");
    // a non-slip hit exchanges 3/2 k_B(T_wall − T_in): smaller jumps, a larger ΔT*/ΔT (quick runs:
    // 0.787 ± 0.023 slip, 0.833 ± 0.020 non-slip; eq 89 with each wall's factor and the measured hit
    // rates, 0.786 ± 0.008 and 0.830 ± 0.007)
    let (s, n) = (value(&slip, "dT_ratio"), value(&non_slip, "dT_ratio"));
    assert!(n.0 > s.0, "slip {s:?}, non-slip {n:?}");
    // the corrected eq 89 with the factor 3/2 follows the measurement, within three error bars
    let jumps = value(&non_slip, "dT_ratio_jumps");
    assert!((jumps.0 - n.0).abs() < 3.0 * n.1, "{jumps:?} against {n:?}");
    // and the two walls' predictions are told apart: the slip factor would not do for this wall
    let slip_jumps = value(&slip, "dT_ratio_jumps");
    assert!(
        jumps.0 - slip_jumps.0 > 2.0 * (jumps.1 * jumps.1 + slip_jumps.1 * slip_jumps.1).sqrt(),
        "{jumps:?} against the slip wall's {slip_jumps:?}"
    );
    assert_refused(bin, &["--walls", "sticky"], "walls");
}

#[test]
fn thermal_sides_are_recorded_and_change_the_convection_runs() {
    let bin = env!("CARGO_BIN_EXE_convection");
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let specular = quick(bin, &[], a.path());
    let thermal = quick(bin, &["--sides", "thermal"], b.path());
    assert_eq!(specular["inputs"]["sides"], "specular");
    assert_eq!(thermal["inputs"]["sides"], "thermal");
    assert!(b.path().join("circulation.csv").exists());
    assert_ne!(
        std::fs::read_to_string(a.path().join("circulation.csv")).unwrap(),
        std::fs::read_to_string(b.path().join("circulation.csv")).unwrap(),
        "the side walls changed nothing"
    );
    assert_refused(bin, &["--sides", "open"], "sides");
}

#[test]
fn rods_of_two_masses_keep_the_profile_and_stop_exchanging_energies() {
    let bin = env!("CARGO_BIN_EXE_hard-rods");
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let equal = quick(bin, &[], a.path());
    let unequal = quick(bin, &["--mass-ratio", "3"], b.path());
    assert_eq!(value(&equal, "energy_set_change").0, 0.0);
    assert!(value(&unequal, "energy_set_change").0 > 0.05);
    for s in [&equal, &unequal] {
        let chi2 = value(s, "density_chi2_per_dof").0;
        assert!(chi2 < 2.0, "density χ²/dof = {chi2}");
        let (p, e) = (
            &s["results"]["pressure"]["value"],
            &s["results"]["pressure"]["reference"],
        );
        let rel = (p.as_f64().unwrap() / e.as_f64().unwrap() - 1.0).abs();
        assert!(rel < 2e-4, "p off the Tonks value by {rel}");
    }
    assert_refused(bin, &["--mass-ratio", "0"], "mass-ratio");
}
