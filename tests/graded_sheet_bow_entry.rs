//! The graded ice sheet of the `ship` scenario (`fe.sheet.growth`, docs/fe-model.md "Grading")
//! against the uniform one, on the bow entry of the CI-sized hull of ship_level_ice_small.rs
//! (1:5 parametric Uikku, L 30 m, B 4.2 m, towed at 1 m/s for 0.6 s into 0.5 m level ice,
//! 0.5 m bricks, 2 layers, seed 002 Table 3 ice).
//!
//! The sheet is 20 m x 36 m (l_c = 9.0 m): across, B + 3.5 l_c, near the default extent
//! B + 4 l_c; along x about two l_c, so that both directions have a graded part: the core
//! reaches bow_gap + v T + l_c = 9.65 m along x and B/2 + l_c/2 = 6.6 m across; outside it the
//! bricks grow by the default 1.2 up to the default cap 4 h = 2.0 m. Reference: the same run on the uniform sheet
//! (`fe.sheet.growth = 1`). Tolerance on the mean resistance over the steady window: 5 %, the
//! change seed 002 accepted between its 0.8 m and 0.7 m meshes (its mesh check): grading must
//! not move the result by more than a mesh refinement may.
//! Measured (session 11, growth 1.2 and cap 4 h, the defaults since): uniform 5,760 bricks,
//! 4.2722e5 N; graded 2,240 bricks, 4.2929e5 N (+0.48 %). With growth 1.1 and cap 2 h (sessions
//! 8-10): graded 3,456 bricks, 4.283e5 N (+0.26 %; 0.1 s bins within 0.6 %); with a core of l_c
//! beyond the hull's sides +0.13 %. On a
//! 24 m wide sheet, its fixed sides 1.1 l_c from the hull's, the graded sheet gave +3.1 % (0.1 s
//! bins up to +6 %; grading along x alone under 0.5 %): coarse bricks between the core and
//! near fixed sides stiffen the sheet, so keep the default width when grading. On test 301 at
//! 0.8 m (0.2 m/s, 1-2 s) the change was -0.9 % (docs/fe-model.md "Grading").
//!
//! Second test: the graded sheet with the thickness stretch's inertia raised 8 times
//! (`fe.sheet.thickness_inertia`) against the lumped mass, same tolerance. Measured (session 12):
//! 4.2953e5 against 4.2929e5 N (+0.06 %), 5,715 steps against 9,380 (the 0.5 x 0.5 x 0.25 m
//! bricks' step 1.64 times as long).

#[path = "common/small_hull.rs"]
mod small_hull;

use small_hull::{run_case, write_hull};

fn run(hull_file: &std::path::Path, growth: f64, thickness_inertia: f64) -> serde_json::Value {
    let text = format!(
        r#"mode = "fe"
[ice]
thickness = 0.5
flexural_strength = 540e3
[ship]
speed = 1.0
hull_file = "{}"
draught = 1.9
[fe]
scenario = "ship"
element_size = 0.5
layers = 2
max_energy_error = 0.10
[fe.hourglass]
form = "physical"
[fe.sheet]
length = 20.0
width = 36.0
growth = {growth}
thickness_inertia = {thickness_inertia}
[run]
end_time = 0.6
output_interval = 10.0
history_interval = 0.001
threads = 2
"#,
        hull_file.display()
    );
    run_case(&text, "graded_sheet_bow_entry.toml", &format!("graded_sheet_{growth}_{thickness_inertia}"))
}

/// The summaries of two bow entries on one hull file, given (growth, thickness inertia) each.
fn pair(tag: &str, a: (f64, f64), b: (f64, f64)) -> (serde_json::Value, serde_json::Value) {
    let dir = std::env::temp_dir().join(format!("shipice_{tag}_hull_{}", std::process::id()));
    let hull_file = write_hull(&dir);
    let (first, second) = (run(&hull_file, a.0, a.1), run(&hull_file, b.0, b.1));
    let _ = std::fs::remove_dir_all(&dir);
    (first, second)
}

fn get(s: &serde_json::Value, k: &str) -> f64 {
    s[k].as_f64().unwrap_or_else(|| panic!("summary has no {k}: {s}"))
}

#[test]
fn graded_sheet_gives_the_uniform_sheets_bow_entry_resistance() {
    let (uniform, graded) = pair("graded_sheet", (1.0, 1.0), (1.2, 1.0));
    let elements = |s: &serde_json::Value| s["elements"].as_u64().unwrap();
    let (r_u, r_g) = (get(&uniform, "ice_resistance_mean_N"), get(&graded, "ice_resistance_mean_N"));
    eprintln!(
        "uniform: {} bricks, R {r_u:.4e} N, {} s; graded: {} bricks, R {r_g:.4e} N ({:+.2} %), {} s",
        elements(&uniform),
        get(&uniform, "wall_time_s"),
        elements(&graded),
        (r_g / r_u - 1.0) * 100.0,
        get(&graded, "wall_time_s"),
    );
    // 40 x 72 x 2 uniform; the graded sheet must be coarser in both directions.
    assert_eq!(elements(&uniform), 40 * 72 * 2);
    assert!(elements(&graded) < 40 * 72 * 2 * 3 / 4, "graded sheet of {} bricks", elements(&graded));
    assert!(r_u > 0.0, "no resistance on the uniform sheet");
    assert!((r_g / r_u - 1.0).abs() < 0.05, "graded {r_g:.4e} N vs uniform {r_u:.4e} N");
}

/// The same bow entry on the graded sheet with the bricks' thickness stretch 8 times as heavy
/// (`fe.sheet.thickness_inertia`, `fe::thickness_inertia`) against the lumped mass: the step is
/// longer (fewer steps), and the mean resistance within the same 5 % (a numerical device must
/// not move the result by more than a mesh refinement may).
#[test]
fn thickness_inertia_keeps_the_bow_entry_resistance() {
    let (lumped, scaled) = pair("thickness_inertia", (1.2, 1.0), (1.2, 8.0));
    let (r_l, r_s) = (get(&lumped, "ice_resistance_mean_N"), get(&scaled, "ice_resistance_mean_N"));
    let (n_l, n_s) = (get(&lumped, "steps"), get(&scaled, "steps"));
    eprintln!("lumped: R {r_l:.4e} N, {n_l} steps, {} s; thickness inertia 8: R {r_s:.4e} N ({:+.2} %), {n_s} steps, {} s", get(&lumped, "wall_time_s"), (r_s / r_l - 1.0) * 100.0, get(&scaled, "wall_time_s"));
    assert!(r_l > 0.0, "no resistance");
    assert!(n_s < 0.8 * n_l, "{n_s} steps with the thickness inertia against {n_l}");
    assert!((r_s / r_l - 1.0).abs() < 0.05, "thickness inertia {r_s:.4e} N vs lumped {r_l:.4e} N");
}
