//! The numerical watchdog's limits come from the case (fe.max_energy_error,
//! fe.min_time_step_fraction): a run whose stable step falls below the fraction stops with exit
//! status 3 and a message naming the key, the controlling element and the time; summary.json
//! records the same message and results.h5 is kept, ending with a frame of the state it stopped at.

use std::process::Command;

/// The FE plate-bending case: its stable step shrinks as the root yields.
const PLATE: &str = "sweeps/plate_bending.toml";

#[test]
fn time_step_collapse_limit_is_read_from_the_case() {
    let out = std::env::temp_dir().join(format!("shipice-watchdog-dt-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let o = Command::new(env!("CARGO_BIN_EXE_shipice"))
        .args(["run", PLATE, "--quiet", "--out", out.to_str().unwrap(), "--set", "run.end_time=0.05", "--set", "fe.min_time_step_fraction=0.99"])
        .output()
        .unwrap();
    let msg = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{msg}");
    for part in ["time step collapsed", "below 0.99 (fe.min_time_step_fraction)", "at t = ", "element "] {
        assert!(msg.contains(part), "missing {part:?} in {msg}");
    }
    let s: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["status"], "failed");
    assert!(s["error"].as_str().unwrap().contains("fe.min_time_step_fraction"));
    assert!(out.join("results.h5").is_file());
    // The last frame is the state the watchdog stopped at (frames every 0.02 s: only the
    // initial one would be due).
    assert_eq!(s["frames"], 2, "{s}");
    // The default fraction lets the same run complete.
    let o = Command::new(env!("CARGO_BIN_EXE_shipice")).args(["run", PLATE, "--quiet", "--out", out.to_str().unwrap(), "--set", "run.end_time=0.05"]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}
