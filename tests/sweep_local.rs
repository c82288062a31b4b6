//! `shipice sweep` run locally (docs/sweep.md), on 2 x 2 cases of the FE plate-bending case
//! (sweeps/plate_bending.toml, run.end_time = 0.02 s, a fraction of a second each):
//! - `--jobs 2` runs all four, each case directory holds a case.toml that `shipice run` loads,
//!   and sweep.csv / sweep.json list every case as completed with its varied keys and the
//!   summary scalars (nested ones flattened with dots);
//! - after deleting one case's summary.json a re-run runs only that case (3 skipped, the other
//!   summaries untouched);
//! - a case that fails (watchdog, exit 3) is reported, the others still run, the sweep exits
//!   non-zero and the table says "failed"; `--collect` on an empty OUT lists cases as "missing";
//! - bad sweep files (unknown sweep key, empty range, empty list, a key that is not a case key,
//!   a bad case value, zip lists of unequal length, a missing base) exit non-zero naming file,
//!   line and key, and write nothing;
//! - `--slurm` writes the job-array script (array, %jobs, resources, binary) and runs nothing;
//! - Ctrl-C to the sweep's process group stops it with exit 130 (running case "interrupted",
//!   later cases not started), and the same command then runs only the unfinished cases.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn shipice(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_shipice")).args(args).output().expect("the shipice binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("shipice-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn text(o: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

/// sweep.csv as a header and rows of cells (no quoted fields in these tables).
fn table(out: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let mut lines = csv.lines().map(|l| l.split(',').map(str::to_string).collect::<Vec<_>>());
    let header = lines.next().unwrap();
    (header, lines.collect())
}

fn column(header: &[String], name: &str) -> usize {
    header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}

/// The plate-bending base case, as the `base` line of a sweep file.
fn plate_base() -> String {
    format!("base = \"{}/sweeps/plate_bending.toml\"\n", env!("CARGO_MANIFEST_DIR"))
}

const SWEEP: &str = r#"# 2 x 2 FE plates
[set]
"run.end_time" = 0.02
[vary]
"ice.thickness" = [0.8, 1.0]
"fe.plate.push_speed" = { from = 1.0, to = 2.0, count = 2 }
"#;

#[test]
fn local_sweep_runs_resumes_and_collects() {
    let dir = scratch("local");
    let sweep = dir.join("plates.toml");
    std::fs::write(&sweep, plate_base() + SWEEP).unwrap();
    let out = dir.join("out");
    let args = ["sweep", sweep.to_str().unwrap(), "--jobs", "2", "--out", out.to_str().unwrap()];
    let o = shipice(&args);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("0 already completed (skipped), running 4 with 2 jobs"), "{}", text(&o));

    let (header, rows) = table(&out);
    assert_eq!(rows.len(), 4);
    let (status, h, v, steps) =
        (column(&header, "status"), column(&header, "ice.thickness"), column(&header, "fe.plate.push_speed"), column(&header, "steps"));
    column(&header, "energy.kinetic_J");
    let grid: Vec<(&str, &str)> = rows.iter().map(|r| (r[h].as_str(), r[v].as_str())).collect();
    assert_eq!(grid, [("0.8", "1.0"), ("0.8", "2.0"), ("1.0", "1.0"), ("1.0", "2.0")]);
    for r in &rows {
        assert_eq!(r[status], "completed", "{r:?}");
        assert!(r[steps].parse::<u64>().unwrap() > 10, "{r:?}");
        let case = out.join(&r[column(&header, "dir")]).join("case.toml");
        let o = shipice(&["check", case.to_str().unwrap()]);
        assert!(o.status.success(), "{}", text(&o));
    }
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(json["cases"][3]["ice.thickness"], 1.0);
    assert_eq!(json["cases"][3]["status"], "completed");

    // Resume: only the case without summary.json runs again.
    let dirs: Vec<PathBuf> = rows.iter().map(|r| out.join(&r[column(&header, "dir")])).collect();
    let mtime = |d: &Path| std::fs::metadata(d.join("summary.json")).unwrap().modified().unwrap();
    let before: Vec<_> = dirs.iter().map(|d| mtime(d)).collect();
    std::fs::remove_file(dirs[2].join("summary.json")).unwrap();
    let o = shipice(&args);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("3 already completed (skipped), running 1"), "{}", text(&o));
    assert!(text(&o).contains(&format!("{} completed", rows[2][column(&header, "dir")])), "{}", text(&o));
    for (i, d) in dirs.iter().enumerate() {
        assert_eq!(mtime(d) == before[i], i != 2, "case {i}");
    }
    assert!(table(&out).1.iter().all(|r| r[status] == "completed"));
}

#[test]
fn failed_case_is_reported_and_others_run() {
    let dir = scratch("failed");
    let sweep = dir.join("s.toml");
    std::fs::write(&sweep, plate_base() + "[set]\n\"run.end_time\" = 0.02\n[vary]\n\"fe.max_energy_error\" = [1e-12, 0.05]\n").unwrap();
    let out = dir.join("out");
    let o = shipice(&["sweep", sweep.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(!o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("FAILED (exit status 3") && text(&o).contains("1 ran, 0 skipped, 1 failed or interrupted"), "{}", text(&o));
    let (header, rows) = table(&out);
    let status = column(&header, "status");
    assert_eq!((rows[0][status].as_str(), rows[1][status].as_str()), ("failed", "completed"));

    let empty = dir.join("empty");
    let o = shipice(&["sweep", sweep.to_str().unwrap(), "--out", empty.to_str().unwrap(), "--collect"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(table(&empty).1.iter().all(|r| r[status] == "missing"));
}

#[test]
fn bad_sweep_files_name_file_line_and_key() {
    let dir = scratch("bad");
    let cases = [
        ("[vary]\n\"ice.thickness\" = [1.0]\nrepeat = 2\n", "s.toml:3:", "repeat"),
        ("jobs = 2\n", "s.toml:1:", "unknown sweep key `jobs`"),
        ("[vary]\n\"ship.speed\" = { from = 1.0, to = 0.0, step = 0.5 }\n", "s.toml:2:", "ship.speed"),
        ("[vary]\n\"ship.speed\" = { from = 0.0, to = 1.0, count = 0 }\n", "s.toml:2:", "ship.speed"),
        ("[vary]\n\"ship.speed\" = []\n", "s.toml:2:", "ship.speed"),
        ("[set]\n\"run.end_time\" = 0.01\n[vary]\n\"ship.sped\" = [1.0]\n", "s.toml:4:", "ship.sped"),
        ("[vary]\n\"ice.thickness\" = [1.0, -1.0]\n", "s.toml:2:", "ice.thickness"),
        ("combine = \"zip\"\n[vary]\n\"ice.thickness\" = [1.0, 2.0]\n\"ship.speed\" = [1.0]\n", "s.toml:4:", "ship.speed"),
        ("base = \"nowhere.toml\"\n", "s.toml:1:", "nowhere.toml"),
    ];
    for (body, at, key) in cases {
        let sweep = dir.join("s.toml");
        std::fs::write(&sweep, body).unwrap();
        let o = shipice(&["sweep", sweep.to_str().unwrap(), "--out", dir.join("out").to_str().unwrap()]);
        let msg = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(!o.status.success(), "accepted {body:?}");
        assert!(msg.contains(at) && msg.contains(key), "{body:?}: {msg}");
        assert!(!msg.contains("panicked"), "{msg}");
    }
    assert!(!dir.join("out").exists(), "a bad sweep file must not create OUT");
}

#[test]
fn slurm_script_without_running() {
    let dir = scratch("script");
    let sweep = dir.join("plates.toml");
    std::fs::write(&sweep, format!("{}{SWEEP}[slurm]\npartition = \"long\"\nmem = \"1G\"\n", plate_base())).unwrap();
    let out = dir.join("out");
    let o = shipice(&["sweep", sweep.to_str().unwrap(), "--out", out.to_str().unwrap(), "--slurm", "--jobs", "3", "--partition", "debug"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("submit:  sbatch ") && text(&o).contains("--collect"), "{}", text(&o));
    let script = std::fs::read_to_string(out.join("sweep.sbatch")).unwrap();
    for line in ["#SBATCH --array=0-3%3", "#SBATCH --partition=debug", "#SBATCH --mem=1G", "SLURM_ARRAY_TASK_ID", env!("CARGO_BIN_EXE_shipice")] {
        assert!(script.contains(line), "no {line:?} in\n{script}");
    }
    let listed = std::fs::read_to_string(out.join("cases.txt")).unwrap();
    assert_eq!(listed.lines().count(), 4);
    assert!(listed.lines().all(|d| out.join(d).join("case.toml").is_file() && !out.join(d).join("summary.json").exists()));
}

#[test]
fn interrupted_sweep_resumes() {
    use std::os::unix::process::CommandExt;
    let dir = scratch("interrupt");
    let sweep = dir.join("s.toml");
    std::fs::write(&sweep, plate_base() + "[vary]\n\"run.end_time\" = [0.02, 0.3, 0.02]\n").unwrap();
    let out = dir.join("out");
    let args = ["sweep", sweep.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", "1"];
    // Case 1 is long enough to be interrupted. Its own process group, so that Ctrl-C (SIGINT to
    // the group) reaches the sweep and its case.
    let child = Command::new(env!("CARGO_BIN_EXE_shipice")).args(args).process_group(0).stdout(std::process::Stdio::piped()).spawn().unwrap();
    let t0 = std::time::Instant::now();
    let done = |i: usize| {
        std::fs::read_dir(&out).ok().into_iter().flatten().flatten().any(|e| {
            e.file_name().to_string_lossy().starts_with(&format!("case_00{i}")) && e.path().join("summary.json").is_file()
        })
    };
    let running = |i: usize| {
        std::fs::read_dir(&out).ok().into_iter().flatten().flatten().any(|e| {
            e.file_name().to_string_lossy().starts_with(&format!("case_00{i}")) && e.path().join("results.h5").is_file()
        })
    };
    while !(done(0) && running(1)) && t0.elapsed().as_secs() < 30 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let kill = Command::new("kill").args(["-INT", "--", &format!("-{}", child.id())]).status().unwrap();
    assert!(kill.success());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", text(&o));
    assert!(text(&o).contains("interrupted"), "{}", text(&o));
    let (header, rows) = table(&out);
    let status = column(&header, "status");
    let states: Vec<&str> = rows.iter().map(|r| r[status].as_str()).collect();
    assert_eq!(states, ["completed", "interrupted", "missing"], "{}", text(&o));

    let o = shipice(&args);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("1 already completed (skipped), running 2"), "{}", text(&o));
    assert!(table(&out).1.iter().all(|r| r[status] == "completed"));
}
