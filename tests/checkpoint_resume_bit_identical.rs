//! Checkpoint / restart (issue 7, docs/checkpoint-restart.md):
//! - in-process: a simulation snapshotted after n steps, sent through postcard and restored
//!   into a fresh simulation of the same case, takes the next steps bit-identically to the
//!   uninterrupted one (the plate of sweeps/plate_bending.toml with water and supports; cone with rigid contact, friction,
//!   erosion and ice-ice self-contact, the snapshot taken after elements have eroded);
//! - CLI: `run --checkpoint-every` then `resume` rewrites results.h5 byte for byte, and its
//!   datasets equal those of a run without checkpoints bit for bit (h5py, unless
//!   SHIPICE_SKIP_H5PY=1); summary.json energies and step counts agree;
//! - SIGTERM: the run exits 130 with a readable results.h5 and a checkpoint, and `resume`
//!   completes it;
//! - a damaged checkpoint, or one whose case no longer fits, is refused with a message.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use shipice::case;
use shipice::fe::scenario;
use shipice::fe::solver::Simulation;

const CONE: &str = "validation/cone_indentation/cone.toml";
const PLATE: &str = "sweeps/plate_bending.toml";

fn cone_sets() -> Vec<String> {
    ["fe.element_size=0.4", "run.end_time=0.1", "fe.contact.self_contact=true"].map(String::from).to_vec()
}

fn simulation(loaded: &case::LoadedCase) -> Simulation {
    let c = &loaded.case;
    let setup = scenario::build(c, None).unwrap();
    let mut sim = Simulation::new(setup.model, 2).unwrap();
    for (body, contact) in setup.bodies {
        sim.add_rigid_body(body, contact);
    }
    if c.fe.contact.self_contact {
        sim.enable_self_contact(scenario::self_contact(c));
    }
    sim
}

fn bits(v: &[[f64; 3]]) -> Vec<u64> {
    v.iter().flatten().map(|a| a.to_bits()).collect()
}

/// Steps `before` steps, snapshots, steps `after` more; restores the snapshot into a fresh
/// simulation and checks that it reaches the same state. Returns the eroded count at the
/// snapshot.
fn snapshot_restore_matches(loaded: &case::LoadedCase, before: usize, after: usize) -> usize {
    let mut sim = simulation(loaded);
    for _ in 0..before {
        sim.step().unwrap();
    }
    let bytes = postcard::to_allocvec(&sim.snapshot()).unwrap();
    let eroded_at_snapshot = sim.eroded_count;
    for _ in 0..after {
        sim.step().unwrap();
    }
    let mut resumed = simulation(loaded);
    resumed.restore(postcard::from_bytes(&bytes).unwrap()).unwrap();
    for _ in 0..after {
        resumed.step().unwrap();
    }
    assert_eq!(bits(&resumed.x), bits(&sim.x), "positions");
    assert_eq!(bits(&resumed.v), bits(&sim.v), "velocities");
    assert_eq!(bits(&resumed.a), bits(&sim.a), "accelerations");
    assert_eq!(resumed.elements, sim.elements, "element states");
    assert_eq!(resumed.energy, sim.energy, "energies");
    assert_eq!((resumed.time.to_bits(), resumed.dt.to_bits(), resumed.steps), (sim.time.to_bits(), sim.dt.to_bits(), sim.steps));
    assert_eq!(resumed.eroded_count, sim.eroded_count);
    for (a, b) in resumed.rigid_bodies.iter().zip(&sim.rigid_bodies) {
        assert_eq!((a.position, a.force, a.moment), (b.position, b.force, b.moment));
    }
    eroded_at_snapshot
}

#[test]
fn restored_snapshot_steps_bit_identically_in_process() {
    let plate = case::load(Some(Path::new(PLATE)), &[]).unwrap();
    snapshot_restore_matches(&plate, 300, 300);
    let cone = case::load(Some(Path::new(CONE)), &cone_sets()).unwrap();
    let eroded = snapshot_restore_matches(&cone, 1100, 200);
    assert!(eroded > 0, "the cone snapshot should come after erosion began");
}

fn shipice(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_shipice")).args(args).output().expect("the shipice binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shipice-ckpt-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn ok(o: &Output) {
    assert!(o.status.success(), "exit {:?}: {}", o.status.code(), String::from_utf8_lossy(&o.stderr));
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// Every dataset of results.h5 in `a` and `b` has the same shape and bytes (h5py).
fn same_datasets(a: &Path, b: &Path) {
    if std::env::var("SHIPICE_SKIP_H5PY").is_ok() {
        return;
    }
    let script = "import sys, h5py\n\
        a, b = (h5py.File(p, 'r') for p in sys.argv[1:3])\n\
        names = []\n\
        a.visit(names.append)\n\
        other = []\n\
        b.visit(other.append)\n\
        assert names == other, 'members differ'\n\
        data = [n for n in names if isinstance(a[n], h5py.Dataset)]\n\
        bad = [n for n in data if a[n].shape != b[n].shape or a[n][()].tobytes() != b[n][()].tobytes()]\n\
        assert not bad, bad\n\
        assert 'time_history/data' in data and a['time_history/data'].shape[0] > 10\n\
        print(len(data))";
    let o = Command::new("python3").args(["-c", script, a.join("results.h5").to_str().unwrap(), b.join("results.h5").to_str().unwrap()]).output().unwrap();
    assert!(o.status.success(), "results differ: {}", String::from_utf8_lossy(&o.stderr));
}

/// Runs without and with checkpoints, resumes the second from its last checkpoint (results
/// deleted first) and compares; returns the resumed run's summary.
fn resume_reproduces_the_run(name: &str, case_args: &[&str], every: &str) -> serde_json::Value {
    let dir = scratch(name);
    let (plain, ckpt) = (dir.join("plain"), dir.join("ckpt"));
    let run = |out: &Path, extra: &[&str]| {
        let mut args = vec!["run", "--quiet", "--out", out.to_str().unwrap()];
        args.extend_from_slice(case_args);
        args.extend_from_slice(extra);
        ok(&shipice(&args));
    };
    run(&plain, &[]);
    run(&ckpt, &["--checkpoint-every", every]);
    let full = std::fs::read(ckpt.join("results.h5")).unwrap();
    let written = summary(&ckpt)["checkpoint"].clone();
    assert_eq!(written["written"], 1, "{written}");
    for f in ["results.h5", "results.xdmf", "summary.json"] {
        std::fs::remove_file(ckpt.join(f)).unwrap();
    }
    ok(&shipice(&["resume", "--quiet", ckpt.to_str().unwrap()]));
    assert!(std::fs::read(ckpt.join("results.h5")).unwrap() == full, "{name}: resumed results.h5 is not byte-identical");
    let (a, b) = (summary(&plain), summary(&ckpt));
    assert_eq!(b["status"], "completed");
    assert_eq!(b["resumed_from_time_s"], written["time_s"]);
    // The wall time and its shares count the resumed part only (docs/checkpoint-restart.md):
    // its stepping time is within its wall time.
    let (wall, steps_s) = (b["wall_time_s"].as_f64().unwrap(), b["time_share"]["steps_s"].as_f64().unwrap());
    assert!(steps_s > 0.0 && steps_s <= wall && b["time_share"]["output_and_setup_s"].as_f64().unwrap() >= 0.0, "{name}: {}", b["time_share"]);
    for k in ["steps", "energy", "eroded_elements", "simulated_time_s", "dt_final_s", "push_force_max_N", "pressure_area"] {
        assert_eq!(a[k], b[k], "{name}: summary {k}");
    }
    same_datasets(&plain, &ckpt);
    b
}

#[test]
fn resume_of_the_plate_case_reproduces_results_h5() {
    resume_reproduces_the_run("plate", &[PLATE, "--set", "run.end_time=0.1"], "0.06");
}

/// With discrete cracks the mesh changes as it runs (faces open, nodes split: 246 faces and 495
/// split nodes by the checkpoint at 0.06 s, 253 and 517 at 0.1 s): the checkpoint carries the
/// connectivity and the split history, and the frames their own meshes.
#[test]
fn resume_of_the_plate_case_with_discrete_cracks_reproduces_results_h5() {
    let args = [PLATE, "--set", "run.end_time=0.1", "--set", "fe.material.tensile_failure=separate"];
    resume_reproduces_the_run("plate_separate", &args, "0.06");
}

/// The same with a fracture energy (`fe::cohesive`): the opened faces' cohesive states (largest
/// opening, dissipated energy) go through the checkpoint too (343 faces, 128 J dissipated by
/// 0.1 s).
#[test]
fn resume_of_the_plate_case_with_cohesive_cracks_reproduces_results_h5() {
    let args = [PLATE, "--set", "run.end_time=0.1", "--set", "fe.material.tensile_failure=separate", "--set", "ice.fracture_energy=10"];
    let resumed = resume_reproduces_the_run("plate_cohesive", &args, "0.06");
    let dissipated = resumed["fracture_energy_J"].as_f64().unwrap();
    assert!(dissipated > 0.0, "no fracture energy dissipated: {dissipated}");
}

/// The same with the release at the crack speed (`fe::crack_release`): the holds of the faces
/// still releasing go through the checkpoint with the opened faces' opening times.
#[test]
fn resume_of_the_plate_case_with_cracks_released_at_the_crack_speed_reproduces_results_h5() {
    let args = [PLATE, "--set", "run.end_time=0.1", "--set", "fe.material.tensile_failure=separate", "--set", "ice.crack_speed=20"];
    resume_reproduces_the_run("plate_release", &args, "0.06");
}

/// The same with the nonlocal crack trigger (`fe::nonlocal`, r = 1 m over 0.5 m bricks): its
/// neighbourhoods are not checkpointed but built again from the reference mesh, which the
/// split copies keep.
#[test]
fn resume_of_the_plate_case_with_the_nonlocal_crack_trigger_reproduces_results_h5() {
    let args = [PLATE, "--set", "run.end_time=0.1", "--set", "fe.material.tensile_failure=separate", "--set", "fe.material.nonlocal_radius=1.0"];
    let resumed = resume_reproduces_the_run("plate_nonlocal", &args, "0.06");
    let opened = resumed["opened_faces"].as_u64().unwrap_or(0);
    assert!(opened > 0, "no face opened: {resumed}");
}

#[test]
fn resume_of_the_cone_case_with_contact_and_erosion_reproduces_results_h5() {
    let sets: Vec<String> = cone_sets().into_iter().flat_map(|s| ["--set".to_string(), s]).collect();
    let mut args = vec![CONE];
    args.extend(sets.iter().map(String::as_str));
    resume_reproduces_the_run("cone", &args, "0.08");
}

#[test]
fn sigterm_writes_a_checkpoint_that_resume_completes() {
    let out = scratch("sigterm");
    let child = Command::new(env!("CARGO_BIN_EXE_shipice"))
        .args(["run", PLATE, "--quiet", "--out", out.to_str().unwrap(), "--set", "run.end_time=0.6"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    while !out.join("results.h5").exists() && t0.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(700));
    assert!(Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap().success());
    let o = child.wait_with_output().unwrap();
    let msg = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{msg}");
    assert!(msg.contains("checkpoint") && !msg.contains("panicked"), "{msg}");
    let s = summary(&out);
    assert_eq!(s["status"], "interrupted");
    let stopped = s["simulated_time_s"].as_f64().unwrap();
    assert!(stopped < 0.6 && s["checkpoint"]["time_s"].as_f64() == Some(stopped), "{s}");
    if std::env::var("SHIPICE_SKIP_H5PY").is_err() {
        let py = Command::new("python3")
            .args(["-c", "import sys, h5py; print(h5py.File(sys.argv[1], 'r')['time_history/data'].shape)", out.join("results.h5").to_str().unwrap()])
            .output()
            .unwrap();
        assert!(py.status.success(), "h5py: {}", String::from_utf8_lossy(&py.stderr));
    }
    ok(&shipice(&["resume", "--quiet", out.to_str().unwrap()]));
    let s = summary(&out);
    assert_eq!(s["status"], "completed");
    assert!((s["simulated_time_s"].as_f64().unwrap() - 0.6).abs() < 1e-12);
    assert_eq!(s["resumed_from_time_s"].as_f64(), Some(stopped));
}

#[test]
fn damaged_or_misfitting_checkpoints_are_refused() {
    let dir = scratch("refuse");
    let o = shipice(&["resume", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("checkpoint.bin: cannot read the checkpoint"), "{}", String::from_utf8_lossy(&o.stderr));
    ok(&shipice(&["run", PLATE, "--quiet", "--out", dir.to_str().unwrap(), "--set", "run.end_time=0.01", "--checkpoint-every", "0.005"]));
    let path = dir.join("checkpoint.bin");
    let good = std::fs::read(&path).unwrap();
    let mut bad = good.clone();
    let middle = bad.len() / 2;
    bad[middle] ^= 0x40;
    std::fs::write(&path, &bad).unwrap();
    let o = shipice(&["resume", dir.to_str().unwrap()]);
    let msg = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(!o.status.success() && msg.contains("damaged") && !msg.contains("panicked"), "{msg}");
    std::fs::write(&path, &good[..good.len() - 100]).unwrap();
    let o = shipice(&["resume", dir.to_str().unwrap()]);
    assert!(!o.status.success() && !String::from_utf8_lossy(&o.stderr).contains("panicked"));
    // A state of another case (more elements) does not fit.
    let plate = case::load(Some(Path::new(PLATE)), &[]).unwrap();
    let finer = case::load(Some(Path::new(PLATE)), &["fe.layers=3".to_string()]).unwrap();
    let state = simulation(&plate).snapshot();
    let err = simulation(&finer).restore(state).unwrap_err().to_string();
    assert!(err.starts_with("the checkpoint does not fit its case:") && err.contains("node positions"), "{err}");
}
