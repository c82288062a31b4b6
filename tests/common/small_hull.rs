//! The CI-sized hull of the ship-in-ice tests: a 1:5 parametric MT Uikku (L 30 m, B 4.2 m,
//! T 1.9 m; Uikku's stem angle 30 deg, entrance angle 21 deg, Cb 0.72, midbody fraction 0.25)
//! on a coarse surface, and a driver that runs a case text to its summary.

#![allow(dead_code)] // each test uses part of it

use shipice::hull::{generate, write_obj, HullParticulars, HullResolution};

pub fn particulars() -> HullParticulars {
    HullParticulars::new(30.0, 4.2, 1.9, 30.0, 21.0, 0.72, 0.25)
}

/// Writes the hull to `dir/hull.obj` (creating `dir`) and returns the path.
pub fn write_hull(dir: &std::path::Path) -> std::path::PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let hull_file = dir.join("hull.obj");
    let surface = generate(&particulars(), HullResolution { stations: 48, points_per_section: 16 }).unwrap();
    write_obj(&surface, &hull_file).unwrap();
    hull_file
}

/// Runs the FE case `text` (source name `name`) into a temporary directory named by `tag`,
/// removed afterwards, and returns its summary.
pub fn run_case(text: &str, name: &str, tag: &str) -> serde_json::Value {
    let loaded = shipice::case::load_str(text, name, &[]).expect("the case loads");
    let out = std::env::temp_dir().join(format!("shipice_{tag}_{}", std::process::id()));
    let summary = shipice::fe::run::run(&loaded, &out, false).expect("the run completes");
    let _ = std::fs::remove_dir_all(&out);
    summary
}
