//! Bad case input must give a clear error that names the dotted key and, for keys in the
//! file, the line (`case.toml:N:`); never a panic and never a silent default. Users edit
//! case files by hand and pass `--set` overrides on the command line, so typos, wrong
//! types, values out of range and unit mistakes (MPa for Pa) are the expected failures.
//! Each test feeds one such mistake to `shipice::case::load_str` / `load` and checks the
//! message; the last tests feed garbage and check that loading returns instead of panicking.

use shipice::case::{load, load_str, CaseError, DEFAULT_CASE_TOML};
use std::path::Path;

/// The error message for `text` loaded as "case.toml" (the test fails if it loads).
fn error_of(text: &str) -> String {
    error_with(text, &[])
}

fn error_with(text: &str, overrides: &[&str]) -> String {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    match load_str(text, "case.toml", &overrides) {
        Ok(_) => panic!("case should have been rejected:\n{text}\n--set {overrides:?}"),
        Err(e) => e.to_string(),
    }
}

/// Asserts that `message` contains every one of `parts`.
fn assert_mentions(message: &str, parts: &[&str]) {
    for part in parts {
        assert!(message.contains(part), "expected `{part}` in: {message}");
    }
}

#[test]
fn unknown_key_names_key_line_and_the_valid_keys() {
    let msg = error_of("title = \"t\"\n[ice]\nthickness = 1.0\nthicknes = 2.0\n");
    assert_mentions(
        &msg,
        &[
            "case.toml:4:",
            "unknown key `ice.thicknes`",
            "thickness",
            "flexural_strength",
        ],
    );
}

#[test]
fn unknown_table_is_rejected() {
    let msg = error_of("[ice]\nthickness = 1.0\n\n[icee]\nthickness = 1.0\n");
    assert_mentions(&msg, &["case.toml:4:", "unknown key `icee`", "ice"]);
}

#[test]
fn negative_thickness() {
    let msg = error_of("[ice]\nthickness = -1\n");
    assert_eq!(msg, "case.toml:2: ice.thickness = -1: must be > 0 m");
}

#[test]
fn zero_element_size() {
    let msg = error_of("[fe]\nlayers = 2\nelement_size = 0.0\n");
    assert_mentions(&msg, &["case.toml:3:", "fe.element_size", "> 0"]);
}

#[test]
fn element_size_larger_than_plate() {
    let msg = error_of("[fe]\nelement_size = 3.0\n");
    assert_mentions(
        &msg,
        &[
            "case.toml:2:",
            "fe.element_size = 3",
            "fe.plate.width = 2 m",
        ],
    );
}

#[test]
fn friction_above_one() {
    let msg = error_of("[ice]\nfriction = 1.5\n");
    assert_mentions(&msg, &["case.toml:2:", "ice.friction = 1.5", "<= 1"]);
}

#[test]
fn channel_width_ratio_above_one() {
    let msg = error_of("mode = \"reduced\"\n\n[channel]\nwidth_ratio = 1.5\n");
    assert_mentions(&msg, &["case.toml:4:", "channel.width_ratio = 1.5", "<= 1"]);
}

#[test]
fn toml_syntax_error_gives_line() {
    let msg = error_of("[ice]\nthickness = 1.0\ndensity = = 910\n");
    assert_mentions(&msg, &["case.toml:3:", "TOML syntax error"]);
}

#[test]
fn duplicate_key_is_a_syntax_error() {
    let msg = error_of("[ice]\nthickness = 1.0\nthickness = 2.0\n");
    assert_mentions(&msg, &["case.toml:3:", "duplicate key", "thickness"]);
}

#[test]
fn string_where_a_number_is_expected() {
    let msg = error_of("[ice]\n\nthickness = \"thick\"\n");
    assert_mentions(
        &msg,
        &[
            "case.toml:3:",
            "expected a number (float) for `ice.thickness`",
            "\"thick\"",
        ],
    );
}

#[test]
fn array_where_a_table_is_expected() {
    let msg = error_of("title = \"t\"\nice = [1.0, 910.0]\n");
    assert_mentions(
        &msg,
        &["case.toml:2:", "expected a table for `ice`, found array"],
    );
    let msg = error_of("[[fe.plate]]\nlength = 1.0\n");
    assert_mentions(
        &msg,
        &[
            "case.toml:1:",
            "expected a table for `fe.plate`, found array",
        ],
    );
}

#[test]
fn negative_integer_for_a_count() {
    let msg = error_of("[fe]\nlayers = -1\n");
    assert_mentions(
        &msg,
        &["case.toml:2:", "non-negative integer", "`fe.layers`"],
    );
}

#[test]
fn strength_given_in_mpa_gets_a_unit_hint() {
    let msg = error_of("[ice]\nthickness = 1.0\ncrushing_strength = 2.5\n");
    assert_mentions(
        &msg,
        &[
            "case.toml:3:",
            "ice.crushing_strength = 2.5",
            "Pa",
            "2.5e6 (MPa)",
        ],
    );
}

#[test]
fn modulus_given_in_gpa_gets_a_unit_hint() {
    let msg = error_of("[fe.material]\nshear_modulus = 2.2\n");
    assert_mentions(
        &msg,
        &["case.toml:2:", "fe.material.shear_modulus", "2.2e9 (GPa)"],
    );
}

#[test]
fn positive_cutoff_pressure() {
    let msg = error_of("[fe.material]\ncutoff_pressure = 4e6\n");
    assert_mentions(
        &msg,
        &[
            "case.toml:2:",
            "fe.material.cutoff_pressure = 4e6",
            "<= 0 Pa",
        ],
    );
}

#[test]
fn unknown_mode() {
    let msg = error_of("mode = \"fast\"\n");
    assert_mentions(&msg, &["case.toml:1:", "`mode`", "fast", "fe, reduced"]);
}

#[test]
fn unknown_enum_value_in_a_nested_table() {
    let msg = error_of("[fe]\nhourglass = { form = \"stiff\" }\n");
    assert_mentions(
        &msg,
        &["case.toml:2:", "`fe.hourglass.form`", "viscous, stiffness"],
    );
}

#[test]
fn missing_hull_file() {
    let msg = error_of("[ship]\nspeed = 1.0\nhull_file = \"no_such_hull_3f9a.stl\"\n");
    assert_mentions(
        &msg,
        &[
            "case.toml:3:",
            "ship.hull_file",
            "no_such_hull_3f9a.stl",
            "not found",
        ],
    );
}

#[test]
fn hull_file_with_wrong_extension() {
    let msg = error_of("[ship]\nhull_file = \"hull.step\"\n");
    assert_mentions(
        &msg,
        &[
            "case.toml:2:",
            "ship.hull_file",
            "hull.step",
            ".stl or .obj",
        ],
    );
}

#[test]
fn not_a_number_is_rejected() {
    let msg = error_of("[water]\nlevel = nan\n");
    assert_mentions(&msg, &["case.toml:2:", "water.level", "finite"]);
}

#[test]
fn dotted_keys_and_inline_tables_get_their_own_line() {
    let msg = error_of("fe.layers = 2\nfe.material.failure_strain = 0.0\n");
    assert_mentions(&msg, &["case.toml:2:", "fe.material.failure_strain"]);
    let msg = error_of("[fe]\nplate = { length = 12.0,\n  width = -2.0 }\n");
    assert_mentions(&msg, &["case.toml:3:", "fe.plate.width = -2"]);
}

#[test]
fn override_with_unknown_key() {
    let msg = error_with("", &["ice.foo=1"]);
    assert!(
        msg.starts_with("--set ice.foo=1: unknown key `ice.foo`"),
        "{msg}"
    );
}

#[test]
fn override_with_wrong_type() {
    let msg = error_with("", &["ice.thickness=abc"]);
    assert!(
        msg.starts_with("--set ice.thickness=abc: expected a number (float) for `ice.thickness`"),
        "{msg}"
    );
}

#[test]
fn override_out_of_range_names_the_override() {
    let msg = error_with("[ice]\nfriction = 0.2\n", &["ice.friction=2"]);
    assert_eq!(msg, "--set ice.friction=2: ice.friction = 2: must be <= 1");
}

#[test]
fn malformed_overrides() {
    assert_mentions(
        &error_with("", &["ice.thickness"]),
        &["--set ice.thickness:", "KEY=VALUE"],
    );
    assert_mentions(
        &error_with("", &["ice..thickness=1"]),
        &["--set ice..thickness=1:", "dotted"],
    );
    let file = "[ice]\nthickness = 1.0\n";
    assert_mentions(
        &error_with(file, &["ice.thickness.x=1"]),
        &["--set ice.thickness.x=1:", "`ice.thickness`", "not a table"],
    );
    assert_mentions(
        &error_with("", &["x.y.z=1"]),
        &["--set x.y.z=1:", "unknown key `x`"],
    );
}

#[test]
fn unreadable_file() {
    let err: CaseError = load(Some(Path::new("no_such_dir_3f9a/case.toml")), &[]).unwrap_err();
    assert_mentions(
        &err.to_string(),
        &["no_such_dir_3f9a/case.toml: cannot read file:"],
    );
}

#[test]
fn hull_file_is_found_next_to_the_case_file() {
    let dir = std::env::temp_dir().join(format!("shipice_case_test_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::copy("meshes/uikku.stl", dir.join("hull.STL")).expect("hull file");
    std::fs::write(dir.join("case.toml"), "[ship]\nhull_file = \"hull.STL\"\ndraught = 9.5\n").expect("case file");
    let loaded = load(Some(&dir.join("case.toml")), &[]);
    std::fs::remove_dir_all(&dir).ok();
    let loaded = loaded.expect("hull next to the case file must be found");
    assert_eq!(loaded.hull_path(), Some(dir.join("hull.STL")));
}

#[test]
fn truncated_default_case_never_panics() {
    // Every prefix of the default case: each must load or give an error, not panic.
    let text = DEFAULT_CASE_TOML;
    for end in (0..=text.len()).filter(|&i| text.is_char_boundary(i)) {
        let _ = load_str(&text[..end], "case.toml", &[]);
    }
}

#[test]
fn garbage_never_panics() {
    let inputs = [
        "\u{0}",
        "[",
        "]]",
        "[[ice]]\nthickness = 1",
        "ice = 5",
        "ice = [1, 2]",
        "fe.plate = \"x\"",
        "run.threads = 1e99",
        "run.threads = -0",
        "fe.layers = 99999999999999999999",
        "ice.thickness = inf",
        "ice.thickness = 1979-05-27",
        "\"\" = 1",
        "a.\"b.c\" = 1",
        "ship.hull_file = 3",
        "title = [\"a\"]",
        "ship.hull_file = \"\"",
        "ship.hull_file = \"/\"",
        "fe.material.density = -inf",
    ];
    for input in inputs {
        let result = load_str(input, "case.toml", &[]);
        if let Err(e) = result {
            assert!(e.to_string().starts_with("case.toml"), "{e}");
        }
    }
    for set in [
        "=",
        "==",
        "a=b=c",
        ".=1",
        "ice=",
        "ice.thickness=",
        "fe=1",
        "x.y.z=[[",
        "title=\"unclosed",
    ] {
        let _ = load(None, &[set.to_string()]);
    }
}
