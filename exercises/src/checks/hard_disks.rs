//! Checks of the hard-disk exercises (Problem 1.4).
use engine::{Contact, Free, Observer, Scene, Simulation, Vec2, Walls, init, theory};
use rand::{RngExt, SeedableRng};

use crate::registry::{Exercise, exercise};
use crate::verdict::{Verdict, close, mean_err, number, rng, within};

/// The exercises of Problem 1.4.
pub static EXERCISES: &[Exercise] = &[
    exercise! {
        hard_disks / contact_time,
        title: "the pair contact time in the stable form (eq 19)",
        notes: "§1.5 Problem 4, eq 19",
        teaches: "the prediction at the heart of every event-driven code, written so that no digits cancel",
        hints: [
            "Solve |r + v t| = σ for t. Which root is the contact, and when is there none?",
            "The disks meet iff b = r·v < 0 and Δ = b² − v²(r² − σ²) > 0. Multiply −(b + √Δ)/v² above and below by (−b + √Δ).",
            "t = (r² − σ²)/(−b + √Δ), clamped to be ≥ 0; None when b ≥ 0 or Δ ≤ 0.",
        ],
        check: |m| contact_time(m::contact_time),
    },
    exercise! {
        hard_disks / collision_rule,
        title: "the elastic collision rule of two disks",
        notes: "§1.3, Fig. 2",
        teaches: "the impulse along the line of centres, with the reduced mass",
        hints: [
            "Only the component of the velocities along r̂ = r/|r| changes. Why?",
            "Give disk 1 the impulse J r̂ and disk 2 −J r̂. Momentum is conserved for any J; energy picks one.",
            "J = −2 μ (v₁ − v₂)·r̂ with μ = m₁m₂/(m₁ + m₂); v₁' = v₁ + (J/m₁) r̂, v₂' = v₂ − (J/m₂) r̂.",
        ],
        check: |m| collision_rule(m::collide),
    },
    exercise! {
        hard_disks / virial_pressure,
        title: "Z from the collision virial",
        notes: "§1.4, eqs 3–4",
        teaches: "the pressure of hard disks as a sum over collisions, and the factor 1/d",
        hints: [
            "The virial theorem: pA = N k_B T + (1/d)⟨Σ r·F⟩. What is the time integral of r·F over one collision?",
            "It is r_ij·Δp_i. In 2D, d = 2 and N k_B T is the kinetic energy K.",
            "Z = 1 + Σ r·Δp / (2 K τ).",
        ],
        check: |m| virial_pressure(m::compressibility),
    },
];

/// The exact contact time, from the cancellation-free root.
fn exact_time(r: Vec2, v: Vec2, sigma: f64) -> Option<f64> {
    let b = r.dot(v);
    let gap = r.norm2() - sigma * sigma;
    let delta = b * b - v.norm2() * gap;
    (b < 0.0 && delta > 0.0).then(|| (gap / (-b + delta.sqrt())).max(0.0))
}

/// The contact time in the cases where eq 19 as printed fails.
pub fn contact_time(f: fn(Vec2, Vec2, f64) -> Option<f64>) -> Verdict {
    let v = Vec2::new;
    let named = [
        (
            "head-on at distance 3 closing at 2",
            v(3.0, 0.0),
            v(-2.0, 0.0),
            Some(1.0),
        ),
        ("receding", v(3.0, 0.0), v(2.0, 0.0), None),
        (
            "passing by at an impact parameter 2σ",
            v(3.0, 2.0),
            v(-1.0, 0.0),
            None,
        ),
        (
            "at rest relative to each other",
            v(3.0, 0.0),
            v(0.0, 0.0),
            None,
        ),
        (
            "overlapping by 10⁻¹⁴ while approaching",
            v(1.0 - 1e-14, 0.0),
            v(-1.0, 0.0),
            Some(0.0),
        ),
    ];
    for (case, r, w, want) in named {
        match (f(r, w, 1.0), want) {
            (None, None) => {}
            (Some(t), Some(e)) => close("the contact time", t, e, 1e-12, case)?,
            (got, want) => {
                return Err(format!(
                    "{case}: the contact time is {want:?}, yours is {got:?}"
                ));
            }
        }
    }
    let mut g = rng(19);
    for k in 0..400 {
        let (sigma, r) = if k % 2 == 0 {
            // 10⁻¹² σ from contact along an axis, with σ a power of two: every way of writing
            // |r|² − σ² then gives the same gap, and only a cancelling root loses digits
            let sigma = [0.5, 1.0, 2.0][k / 2 % 3];
            let d = sigma * (1.0 + 2f64.powi(-40));
            (
                sigma,
                [v(d, 0.0), v(-d, 0.0), v(0.0, d), v(0.0, -d)][k / 6 % 4],
            )
        } else {
            let sigma = g.random_range(0.5..2.0);
            let angle = g.random_range(0.0..std::f64::consts::TAU);
            (
                sigma,
                g.random_range(sigma..10.0) * v(angle.cos(), angle.sin()),
            )
        };
        let w = v(g.random_range(-3.0..3.0), g.random_range(-3.0..3.0));
        let case = format!(
            "σ = {}, r = ({}, {}), v = ({}, {})",
            number(sigma),
            r.x,
            r.y,
            number(w.x),
            number(w.y)
        );
        match (f(r, w, sigma), exact_time(r, w, sigma)) {
            (None, None) => {}
            (Some(t), Some(e)) => {
                if (t - e).abs() > 1e-9 * e {
                    return Err(format!(
                        "{case}: the disks touch at t = {}, your contact time is {} (are digits cancelling?)",
                        number(e),
                        number(t)
                    ));
                }
            }
            (got, want) => {
                return Err(format!(
                    "{case}: the contact time is {want:?}, yours is {got:?}"
                ));
            }
        }
    }
    Ok("exact to 10⁻⁹ for 405 pairs, half of them 10⁻¹² σ from contact; None for receding and missing pairs".into())
}

/// The collision rule: conservation, the tangential components, and the exact result.
pub fn collision_rule(f: fn(Vec2, Vec2, Vec2, f64, f64) -> (Vec2, Vec2)) -> Verdict {
    let mut g = rng(41);
    for k in 0..200 {
        let (m1, m2) = if k % 2 == 0 {
            (1.0, 1.0)
        } else {
            (g.random_range(0.1..10.0), g.random_range(0.1..10.0))
        };
        let angle = g.random_range(0.0..std::f64::consts::TAU);
        let n = Vec2::new(angle.cos(), angle.sin());
        let (v1, v2) = (
            Vec2::new(g.random_range(-2.0..2.0), g.random_range(-2.0..2.0)),
            Vec2::new(g.random_range(-2.0..2.0), g.random_range(-2.0..2.0)),
        );
        let (a, b) = f(n, v1, v2, m1, m2);
        let case = format!(
            "masses {} and {}, line of centres at angle {}",
            number(m1),
            number(m2),
            number(angle)
        );
        let (p0, p1) = (m1 * v1 + m2 * v2, m1 * a + m2 * b);
        close("the momentum (x)", p1.x, p0.x, 1e-12, &case)?;
        close("the momentum (y)", p1.y, p0.y, 1e-12, &case)?;
        close(
            "the kinetic energy",
            0.5 * (m1 * a.norm2() + m2 * b.norm2()),
            0.5 * (m1 * v1.norm2() + m2 * v2.norm2()),
            1e-12,
            &case,
        )?;
        let t = Vec2::new(-n.y, n.x);
        close(
            "the velocity of disk 1 along the tangent (it must not change)",
            a.dot(t),
            v1.dot(t),
            1e-12,
            &case,
        )?;
        close(
            "the velocity of disk 2 along the tangent (it must not change)",
            b.dot(t),
            v2.dot(t),
            1e-12,
            &case,
        )?;
        let u = (v1 - v2).dot(n);
        close(
            "the normal velocity of disk 1 after",
            a.dot(n),
            v1.dot(n) - 2.0 * m2 / (m1 + m2) * u,
            1e-12,
            &case,
        )?;
    }
    Ok("200 collisions, equal and unequal masses: momentum and energy conserved, tangents unchanged".into())
}

/// Collects the engine's collisions as (r, Δp).
#[derive(Default)]
struct Contacts(Vec<(Vec2, Vec2)>);

impl Observer for Contacts {
    fn collision(&mut self, c: &Contact) {
        self.0.push((c.r, c.dp));
    }
}

/// Z from an engine run, against the exact virial sum and Henderson.
pub fn virial_pressure(f: fn(&[(Vec2, Vec2)], f64, f64) -> f64) -> Verdict {
    let (n, rho) = (engine::DiskCount::new(400).expect("n ≥ 1"), 0.3);
    let l = init::square_box_side(
        n,
        engine::AreaDensity::new(rho).expect("below close packing"),
        1.0,
    );
    let mut seeder = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(3);
    let r = init::positions(
        n,
        [l, l],
        [true, true],
        1.0,
        init::Placement::Triangular,
        &mut seeder,
    )
    .map_err(|e| e.to_string())?;
    let disks = init::disks_of_one_species(&r, 1.0, 1.0, &mut seeder);
    let mut sim: Simulation =
        Simulation::new(&Scene::new(l, l, Walls::periodic()), &disks, Free, 1)
            .map_err(|e| e.to_string())?;
    sim.run_collisions(100_000, &mut ());
    let mut blocks = Vec::new();
    for b in 0..10 {
        let mut obs = Contacts::default();
        let t0 = sim.time();
        sim.run_collisions(40_000, &mut obs);
        let (k, tau) = (sim.kinetic_energy(), sim.time() - t0);
        let exact = 1.0 + obs.0.iter().map(|(r, dp)| r.dot(*dp)).sum::<f64>() / (2.0 * k * tau);
        let z = f(&obs.0, k, tau);
        close(
            "Z",
            z,
            exact,
            1e-9,
            &format!("400 disks at ρ_A = 0.3, block {}", b + 1),
        )?;
        blocks.push(z);
    }
    let (z, err) = mean_err(&blocks);
    let henderson = theory::henderson_z(rho);
    within(
        "Z (Henderson, eq 4)",
        z,
        henderson,
        err.max(0.003 * henderson),
        4.0,
        "400 disks at ρ_A = 0.3",
    )?;
    Ok(format!(
        "Z = {} ± {} against Henderson's {}",
        number(z),
        number(err),
        number(henderson)
    ))
}
