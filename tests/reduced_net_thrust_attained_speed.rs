//! Reduced mode, self-propelled Tor Viking II (models.md 2 step 11; Juva & Riska 2002): the
//! net thrust T_net(v) = T_B (1 - v/(3 v_ow) - 2/3 (v/v_ow)^2) drives the free surge until it
//! balances the ice resistance. Checks: the attained speed lies in (0, v_ow); over the steady
//! window the mean net thrust equals the mean ice resistance within 10 % (the remaining
//! acceleration of a ship still settling, and the speed's scatter through the cycles).
//! The ship starts at 5 m/s and is measured from 300 to 600 m into the ice (settling time
//! (M + A11) / (dT/dv + dR/dv) is about 20 s). T_B = 2 MN is unverified (models.md 1); v_ow = 16 kn = 8.23 m/s.

use shipice::case;
use shipice::reduced::setup::build;

#[test]
fn net_thrust_balances_the_ice_resistance_at_the_attained_speed() {
    let sets: Vec<String> = [
        "mode=reduced",
        "ship.hull=\"tor_viking_ii\"",
        "ship.propulsion=\"net_thrust\"",
        "ship.bollard_pull=2.0e6",
        "ship.open_water_speed=8.23",
        "ship.speed=5.0",
        "ice.thickness=0.8",
        "reduced.free_dofs=[\"surge\", \"heave\", \"pitch\"]",
        "reduced.time_step=0.01",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let loaded = case::load(None, &sets).expect("case loads");
    let mut sim = build(&loaded).expect("set-up").sim;
    let (mut thrust, mut resistance, mut speed, mut n) = (0.0, 0.0, 0.0, 0);
    while sim.travel_in_ice(&sim.state) < 600.0 && sim.time < 600.0 {
        sim.step().expect("step");
        if sim.travel_in_ice(&sim.state) > 300.0 {
            thrust += sim.last.thrust;
            resistance += sim.last.resistance();
            speed += sim.state.velocity[0];
            n += 1;
        }
    }
    assert!(n > 0, "the ship did not get 300 m into the ice in {} s", sim.time);
    let (thrust, resistance, speed) = (thrust / n as f64, resistance / n as f64, speed / n as f64);
    assert!(speed > 0.0 && speed < 8.23, "attained speed {speed}");
    assert!((thrust - resistance).abs() < 0.1 * resistance, "mean net thrust {thrust:.0} N vs ice resistance {resistance:.0} N at {speed:.2} m/s");
}
