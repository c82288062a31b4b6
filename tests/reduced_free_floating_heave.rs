//! Reduced mode, free-floating MT Uikku with no ice in reach: it stays at its draught, and
//! released 0.2 m down it heaves with the period 2 pi sqrt((M + A33) / C33) (uncoupled heave,
//! pitch fixed; C33 = rho_w g A_wp from the hull's hydrostatics). Tolerance 0.5 %: the
//! trapezoidal rule's period error (omega dt)^2 / 12 is 1e-5 at dt = 0.02 s; the rest is the
//! zero-crossing interpolation. Also the reduced-order variants: fixed DOFs do not move.

use shipice::case;
use shipice::reduced::setup::build;
use shipice::reduced::ship::{HEAVE, PITCH, ROLL, SWAY, YAW};

fn floating(free: &str) -> shipice::reduced::simulation::Simulation {
    let sets = vec![
        "mode=reduced".to_string(),
        "ship.speed=0".into(),
        format!("reduced.free_dofs={free}"),
        "reduced.damping_ratio=0".into(),
        "reduced.time_step=0.02".into(),
        "reduced.start_gap=500".into(),
    ];
    let loaded = case::load(None, &sets).expect("case loads");
    build(&loaded).expect("set-up").sim
}

#[test]
fn stays_at_its_draught_without_ice() {
    let mut sim = floating("[\"heave\", \"pitch\", \"roll\"]");
    for _ in 0..500 {
        sim.step().expect("step");
    }
    for dof in [HEAVE, ROLL, PITCH] {
        assert_eq!(sim.state.position[dof], 0.0, "DOF {dof} moved");
    }
}

#[test]
fn heave_period_matches_mass_added_mass_and_waterplane_stiffness() {
    let mut sim = floating("[\"heave\"]");
    let expected = sim.ship.natural_period(HEAVE);
    let c33 = sim.ship.restoring[HEAVE][HEAVE];
    assert!(c33 > 0.0 && (8.0..20.0).contains(&expected), "C33 {c33}, period {expected}");
    sim.state.position[HEAVE] = -0.2;
    sim.last = sim.evaluate(&sim.state);
    let mut ups = Vec::new();
    let mut z_prev = sim.state.position[HEAVE];
    while ups.len() < 3 {
        let t_prev = sim.time;
        sim.step().expect("step");
        let z = sim.state.position[HEAVE];
        if z_prev < 0.0 && z >= 0.0 {
            ups.push(t_prev + (sim.time - t_prev) * (-z_prev) / (z - z_prev));
        }
        z_prev = z;
    }
    let measured = ups[2] - ups[1];
    assert!((measured - expected).abs() / expected < 5e-3, "period {measured:.4} s vs {expected:.4} s");
}

#[test]
fn fixed_dofs_hold_under_asymmetric_ice_load() {
    // Towed into a channel half the breadth wide: the bow shoulders load the ice.
    let sets = vec!["mode=reduced".to_string(), "ship.speed=1".into(), "channel.width_ratio=0.5".into(), "reduced.free_dofs=[\"heave\"]".into()];
    let loaded = case::load(Some(std::path::Path::new("validation/uikku_level_ice/303.toml")), &sets).expect("case loads");
    let mut sim = build(&loaded).expect("set-up").sim;
    for _ in 0..2000 {
        sim.step().expect("step");
    }
    assert!(sim.last.ice[2].abs() > 0.0 || !sim.breaks.is_empty(), "no ice contact in the test");
    for dof in [SWAY, ROLL, PITCH, YAW] {
        assert_eq!(sim.state.position[dof], 0.0, "fixed DOF {dof} moved");
    }
    assert!(sim.state.position[HEAVE] != 0.0, "the free heave did not respond to the ice");
}
