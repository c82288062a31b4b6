//! Reduced mode in a straight open channel (`channel.width_ratio` gamma; new for this model
//! family): with gamma = 1 the channel is as wide as the ship, so the bow finds no ice to break
//! and the breaking resistance is near zero. Reference: the level-ice breaking resistance of
//! the same run; tolerance: below 5 % of it (the parallel midbody runs exactly along the
//! channel edges, which may give a few grazing contacts). (Seed 002's trend, resistance
//! falling with gamma, is not checked here: the reduced mode does not follow it between
//! gamma = 0 and 0.5, see validation/REPORT.md.)

use shipice::case;
use shipice::reduced::setup::build;

fn breaking_resistance(gamma: f64) -> f64 {
    let sets = vec!["mode=reduced".to_string(), format!("channel.width_ratio={gamma}"), "reduced.clearing=false".into()];
    let loaded = case::load(Some(std::path::Path::new("validation/uikku_level_ice/303.toml")), &sets).expect("case loads");
    let mut sim = build(&loaded).expect("set-up").sim;
    let (mut sum, mut n) = (0.0, 0);
    while sim.travel_in_ice(&sim.state) < 150.0 {
        sim.step().expect("step");
        if sim.travel_in_ice(&sim.state) > 60.0 {
            sum += sim.last.resistance();
            n += 1;
        }
    }
    sum / n as f64
}

#[test]
fn channel_as_wide_as_the_ship_has_almost_no_breaking_resistance() {
    // Window: 60 to 150 m of stem travel, clearing (Lindqvist) off: breaking only.
    let level = breaking_resistance(0.0);
    let full = breaking_resistance(1.0);
    assert!(level > 0.0, "level ice: {level}");
    assert!(full.abs() < 0.05 * level, "gamma = 1: {full:.0} N vs level ice {level:.0} N");
}
