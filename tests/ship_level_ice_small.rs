//! CI-sized ship-in-level-ice run of the `ship` FE scenario (docs/fe-model.md "Ship in ice"):
//! a 1:5 parametric Uikku (L 30 m, B 4.2 m, T 1.9 m; Uikku's stem angle 30 deg, entrance angle
//! 21 deg, Cb 0.72, midbody fraction 0.25; coarse surface) towed at 1 m/s for 0.6 s into 0.5 m
//! level ice (2 layers of 0.5 m bricks, a 10 m x 14 m sheet with fixed far edges, seed 002
//! Table 3 ice, hull-ice friction 0.1, ice-ice self-contact 0.25), through the case loader, the
//! scenario builder and the driver that writes summary.json. (The sheet is about one
//! characteristic length, 9 m, each way: big enough to bend under the stem instead of being
//! pushed under as a floe, which a 7 m x 10 m sheet is.)
//!
//! Checks:
//! - the bow meets the ice within 1 s (it starts `fe.sheet.bow_gap` = 0.05 m before the edge);
//! - the ice resistance over the steady window (the second half after first contact) is
//!   positive and below sigma_y / sigma_f = 2.12 / 0.54 = 3.9 times Lindqvist's (1989) steady
//!   level-ice resistance of this hull (`empirical::lindqvist` with the tank ice of test 301).
//!   Why that bound: the FE ice (seed 002 Table 3) does not break in bending at sigma_f, it
//!   yields at sigma_y and erodes at 35 % plastic strain; Lindqvist's crushing and bending
//!   terms scale with the strength, so an FE bow in this ice can need up to sigma_y / sigma_f
//!   times the tank ice's breaking force, and during the entry only the stem acts, which is
//!   less than the whole bow. A mean above that means the contact, not the ice, sets the force;
//! - the peak stays below 10 Lindqvist (the tank tests' peak/mean is 1.6; a single coarse
//!   element crushed at the stem may reach a few times the mean);
//! - the split is consistent: only the bow (forward of the fore shoulder) has touched the ice;
//! - the run is repeatable: 1 and 2 threads give bit-identical summaries of the resistance;
//! - with the smeared crack (`fe.material.tensile_failure = "crack"`) the sheet cracks and
//!   resists less than without, repeatably over threads;
//! - with the discrete crack (`"separate"`, `fe::separation`) faces open and nodes split, the
//!   sheet resists less than without, the energy balance holds within 1 % (the watchdog's limit
//!   here is 10 %), and 1 and 2 threads give the same run.

#[path = "common/small_hull.rs"]
mod small_hull;

use shipice::empirical::{lindqvist, LindqvistInput};
use small_hull::{particulars as hull, run_case, write_hull};

const SPEED: f64 = 1.0;
const THICKNESS: f64 = 0.5;

fn run(hull_file: &std::path::Path, threads: usize, tensile_failure: &str) -> serde_json::Value {
    let text = format!(
        r#"mode = "fe"
[ice]
thickness = {THICKNESS}
flexural_strength = 540e3
[ship]
speed = {SPEED}
hull_file = "{}"
draught = 1.9
[fe]
scenario = "ship"
element_size = 0.5
layers = 2
max_energy_error = 0.10
[fe.hourglass]
form = "physical"
[fe.material]
tensile_failure = "{tensile_failure}"
[fe.sheet]
length = 10.0
width = 14.0
[run]
end_time = 0.6
output_interval = 10.0
history_interval = 0.001
threads = {threads}
"#,
        hull_file.display()
    );
    run_case(&text, "ship_level_ice_small.toml", &format!("ship_level_ice_small_{threads}_{tensile_failure}"))
}

#[test]
fn small_hull_in_level_ice_resists_boundedly_and_repeatably() {
    let dir = std::env::temp_dir().join(format!("shipice_small_hull_{}", std::process::id()));
    let hull_file = write_hull(&dir);

    let one = run(&hull_file, 1, "none");
    let two = run(&hull_file, 2, "none");
    let cracking = [1, 2].map(|threads| run(&hull_file, threads, "crack"));
    let separating = [1, 2].map(|threads| run(&hull_file, threads, "separate"));
    let _ = std::fs::remove_dir_all(&dir);

    let get = |s: &serde_json::Value, k: &str| s[k].as_f64().unwrap_or_else(|| panic!("summary has no {k}: {s}"));
    let p = hull();
    let reference = lindqvist(&LindqvistInput {
        thickness: THICKNESS,
        flexural_strength: 540e3,
        elastic_modulus: 1.474e9,
        poisson_ratio: 0.3,
        ice_density: 910.0,
        water_density: 1025.0,
        gravity: 9.81,
        friction: 0.1,
        speed: SPEED,
        length: p.length,
        breadth: p.breadth,
        draught: p.draught,
        stem_angle_rad: p.stem_angle_deg.to_radians(),
        waterline_angle_rad: p.entrance_angle_deg.to_radians(),
    })
    .total;
    let (mean, max, bow, rest) = (
        get(&one, "ice_resistance_mean_N"),
        get(&one, "ice_resistance_max_N"),
        get(&one, "ice_resistance_bow_mean_N"),
        get(&one, "ice_resistance_rest_mean_N"),
    );
    eprintln!(
        "mean {mean:.4e} N, std {:.4e} N, max {max:.4e} N, bow {bow:.4e} N, Lindqvist {reference:.4e} N, first contact {} s, eroded {}, wall {} s + {} s",
        get(&one, "ice_resistance_std_N"),
        get(&one, "first_contact_s"),
        one["eroded_elements"],
        get(&one, "wall_time_s"),
        get(&two, "wall_time_s"),
    );
    assert!(get(&one, "first_contact_s") < 1.0, "the bow met the ice only at {} s", one["first_contact_s"]);
    assert!(mean > 0.0, "no resistance: {mean} N");
    // sigma_y of the FE ice over sigma_f of the tank ice (module header).
    let strength_ratio = 2.12e6 / 540e3;
    assert!(mean < strength_ratio * reference, "mean resistance {mean:.3e} N above {strength_ratio:.2} x Lindqvist's {reference:.3e} N");
    assert!(max < 10.0 * reference, "peak {max:.3e} N above 10 x Lindqvist's {reference:.3e} N");
    assert_eq!(rest, mean - bow);
    assert!(rest.abs() < 1e-9 * mean, "the hull aft of the shoulder touched the ice: {rest} N");
    for key in ["ice_resistance_mean_N", "ice_resistance_std_N", "ice_resistance_max_N", "ice_resistance_bow_mean_N", "steps", "eroded_elements"] {
        assert_eq!(one[key], two[key], "{key} differs between 1 and 2 threads");
    }

    // With the smeared crack (`tensile_failure = "crack"`, sigma_f = 540 kPa, docs/fe-model.md)
    // the sheet cracks, and a sheet that can crack resists less than one that cannot: positive,
    // below the uncracked mean, and repeatable over threads.
    let [crack_one, crack_two] = &cracking;
    let crack_mean = get(crack_one, "ice_resistance_mean_N");
    eprintln!(
        "with cracks: mean {crack_mean:.4e} N, max {:.4e} N, cracked {}, eroded {}",
        get(crack_one, "ice_resistance_max_N"),
        crack_one["cracked_elements"],
        crack_one["eroded_elements"]
    );
    assert!(get(crack_one, "cracked_elements") > 0.0, "no crack: {crack_one}");
    assert!(crack_mean > 0.0 && crack_mean < mean, "mean with cracks {crack_mean:.3e} N vs {mean:.3e} N without");
    for key in ["ice_resistance_mean_N", "ice_resistance_max_N", "steps", "eroded_elements", "cracked_elements"] {
        assert_eq!(crack_one[key], crack_two[key], "{key} differs between 1 and 2 threads with cracks");
    }

    // With the discrete crack (`tensile_failure = "separate"`) the sheet breaks into pieces.
    let [sep_one, sep_two] = &separating;
    let sep_mean = get(sep_one, "ice_resistance_mean_N");
    eprintln!(
        "with discrete cracks: mean {sep_mean:.4e} N, max {:.4e} N, opened faces {}, split nodes {}, energy error {:.2e}",
        get(sep_one, "ice_resistance_max_N"),
        sep_one["opened_faces"],
        sep_one["split_nodes"],
        get(sep_one, "energy_error")
    );
    assert!(get(sep_one, "opened_faces") > 0.0 && get(sep_one, "split_nodes") > 0.0, "nothing opened: {sep_one}");
    assert!(sep_mean > 0.0 && sep_mean < mean, "mean with discrete cracks {sep_mean:.3e} N vs {mean:.3e} N without");
    assert!(get(sep_one, "energy_error") < 0.01, "energy error {}", sep_one["energy_error"]);
    for key in ["ice_resistance_mean_N", "ice_resistance_max_N", "steps", "opened_faces", "split_nodes", "energy"] {
        assert_eq!(sep_one[key], sep_two[key], "{key} differs between 1 and 2 threads with discrete cracks");
    }
}
