//! End-to-end behaviour of the `shipice` binary (DEVELOPERS.md "Bad input" and issue 2):
//! - `run` with no case runs the embedded default case and writes results.h5, results.xdmf
//!   and summary.json (status "completed", energy error below 1 %), and the reduced-mode run
//!   for the same condition beside it (OUT/reduced/summary.json, its mean in summary.json);
//! - `--set` overrides reach the run (the resolved case in results.h5 carries them);
//! - bad input (unknown key, negative thickness, zero element size, a missing file) exits
//!   non-zero with a message naming the key and the file and line, and never panics;
//! - a run stopped by the watchdog (energy-error limit set absurdly low) exits with status 3,
//!   names the quantity, and keeps a complete summary.json and results.h5 on disk;
//! - `check` accepts a valid case; `bench fe --json` and `bench reduced --json` print the
//!   documented keys;
//! - SIGINT (Ctrl-C) stops a run at the end of a step with exit status 130, summary.json says
//!   "interrupted" and results.h5 is complete (read back with h5py unless SHIPICE_SKIP_H5PY=1).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn shipice(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_shipice")).args(args).output().expect("the shipice binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shipice-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write_case(dir: &Path, text: &str) -> PathBuf {
    let p = dir.join("case.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn default_case_runs_and_writes_results() {
    let out = scratch("default");
    let o = shipice(&["run", "--quiet", "--out", out.to_str().unwrap(), "--set", "run.end_time=0.1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["results.h5", "results.xdmf", "summary.json"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let s = summary(&out);
    assert_eq!(s["status"], "completed");
    assert!((s["simulated_time_s"].as_f64().unwrap() - 0.1).abs() < 1e-9);
    assert!(s["energy_error"].as_f64().unwrap() < 0.01);
    assert!(s["steps"].as_u64().unwrap() > 100);
    // The default case is the FE ship scenario with the reduced mode beside it (fe.compare_reduced).
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("beside it: reduced mode"), "{stdout}");
    let reduced = &s["reduced"];
    assert!(reduced["ice_resistance_mean_N"].as_f64().unwrap() > 0.0, "{reduced}");
    let r = summary(&out.join("reduced"));
    assert_eq!((r["mode"].as_str(), r["status"].as_str()), (Some("reduced"), Some("completed")));
    assert_eq!(r["ice_resistance_mean_N"], reduced["ice_resistance_mean_N"]);
}

#[test]
fn bad_input_names_key_file_and_line() {
    let dir = scratch("bad");
    let cases = [
        ("[ice]\nthicknes = 1.0\n", "ice.thicknes", ":2"),
        ("[ice]\nthickness = -1.0\n", "ice.thickness", ":2"),
        ("mode = \"fe\"\n[fe]\nelement_size = 0.0\n", "fe.element_size", ":3"),
    ];
    for (text, key, line) in cases {
        let p = write_case(&dir, text);
        for cmd in ["run", "check"] {
            let o = shipice(&[cmd, p.to_str().unwrap(), "--out", dir.join("o").to_str().unwrap()][..if cmd == "run" { 4 } else { 2 }]);
            let msg = stderr(&o);
            assert!(!o.status.success(), "{cmd} accepted {text:?}");
            assert!(msg.contains(key) && msg.contains(&format!("case.toml{line}")), "{cmd}: {msg}");
            assert!(!msg.contains("panicked"), "{msg}");
        }
    }
    let o = shipice(&["check", dir.join("missing.toml").to_str().unwrap()]);
    assert!(!o.status.success() && stderr(&o).contains("missing.toml"), "{}", stderr(&o));
    let o = shipice(&["run", "--set", "ice.thickness=abc"]);
    assert!(!o.status.success() && stderr(&o).contains("ice.thickness"), "{}", stderr(&o));
}

#[test]
fn watchdog_stop_keeps_results_and_exits_3() {
    let out = scratch("watchdog");
    let o = shipice(&["run", "--quiet", "--out", out.to_str().unwrap(), "--set", "fe.max_energy_error=1e-12"]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("energy error"), "{}", stderr(&o));
    let s = summary(&out);
    assert_eq!(s["status"], "failed");
    assert!(s["error"].as_str().unwrap().contains("fe.max_energy_error"));
    assert!(out.join("results.h5").is_file() && out.join("results.xdmf").is_file());
}

#[test]
fn check_accepts_a_valid_case_and_bench_prints_json() {
    let dir = scratch("check");
    let p = write_case(&dir, "mode = \"fe\"\n[ice]\nthickness = 0.77\n");
    let o = shipice(&["check", p.to_str().unwrap(), "--set", "fe.layers=3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = shipice(&["bench", "fe", "--elements", "512", "--steps", "5", "--threads", "1", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for k in ["element_cycles_per_s", "elements", "steps", "threads"] {
        assert!(j.get(k).is_some(), "missing {k} in {j}");
    }
    assert_eq!(j["elements"], 512);
    assert_eq!(j["threads"], 1);
    // The reduced-mode benchmark: it runs the ship into the ice and breaks some of it.
    let o = shipice(&["bench", "reduced", "--distance", "30", "--repeats", "1", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(j["real_time_factor"].as_f64().unwrap() > 0.0 && j["travel_in_ice_m"].as_f64().unwrap() >= 30.0, "{j}");
    assert!(j["broken_pieces"].as_u64().unwrap() > 0, "{j}");
}

#[test]
fn interrupted_run_keeps_readable_results() {
    let out = scratch("interrupt");
    let child = Command::new(env!("CARGO_BIN_EXE_shipice"))
        .args(["run", "--quiet", "--out", out.to_str().unwrap(), "--set", "run.end_time=100"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until the first frame has been written, then send SIGINT.
    let t0 = std::time::Instant::now();
    while !out.join("summary.json").exists() && !out.join("results.h5").exists() && t0.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    std::thread::sleep(std::time::Duration::from_millis(500));
    let killed = Command::new("kill").args(["-INT", &child.id().to_string()]).status().unwrap();
    assert!(killed.success());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    let s = summary(&out);
    assert_eq!(s["status"], "interrupted");
    assert!(s["simulated_time_s"].as_f64().unwrap() < 100.0);
    if std::env::var("SHIPICE_SKIP_H5PY").is_err() {
        let py = Command::new("python3")
            .args(["-c", "import sys, h5py; f = h5py.File(sys.argv[1], 'r'); print(f['time_history/data'].shape)", out.join("results.h5").to_str().unwrap()])
            .output()
            .expect("python3 runs");
        assert!(py.status.success(), "h5py could not read results.h5: {}", String::from_utf8_lossy(&py.stderr));
    }
}
