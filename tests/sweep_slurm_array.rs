//! `shipice sweep --slurm` against a real Slurm (docs/sweep.md; .ci/setup-slurm.sh starts a
//! single-node cluster): the script is a job array over 3 reduced-mode cases (channel width
//! ratio 0.25, 0.5, 0.75) with `%2`, `sbatch --wait`
//! runs it, and `--collect` then lists every case as completed. Without `sbatch` on PATH the
//! test prints why and passes, except in CI (CI=true), where a missing Slurm is a failure.

use std::process::{Command, Output};
use std::time::Instant;

fn text(o: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|path| std::env::split_paths(&path).any(|d| d.join(program).is_file()))
}

#[test]
fn slurm_job_array_runs_every_case() {
    if !on_path("sbatch") {
        let ci = std::env::var("CI").is_ok_and(|v| v == "true" || v == "1");
        assert!(!ci, "CI=true but sbatch is not on PATH: run .ci/setup-slurm.sh first");
        println!("skipped: sbatch is not on PATH (run .ci/setup-slurm.sh for a local single-node Slurm)");
        return;
    }
    let dir = std::env::temp_dir().join(format!("shipice-sweep-slurm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let sweep = dir.join("slurm.toml");
    // A reduced-mode array over the channel width (issue 6): 40 m of travel each, about 0.2 s.
    let body = "[set]\nmode = \"reduced\"\n\"reduced.distance\" = 40.0\n\"reduced.steady_after\" = 20.0\n[vary]\n\"channel.width_ratio\" = [0.25, 0.5, 0.75]\n[slurm]\ntime = \"00:05:00\"\nmem = \"200M\"\ncpus_per_task = 1\n";
    std::fs::write(&sweep, body).unwrap();
    let out = dir.join("out");
    let shipice = |extra: &[&str]| {
        let mut args = vec!["sweep", sweep.to_str().unwrap(), "--out", out.to_str().unwrap()];
        args.extend(extra);
        Command::new(env!("CARGO_BIN_EXE_shipice")).args(&args).output().expect("the shipice binary runs")
    };
    let o = shipice(&["--slurm", "--jobs", "2"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("sbatch ") && text(&o).contains("--collect"), "{}", text(&o));
    let script = std::fs::read_to_string(out.join("sweep.sbatch")).unwrap();
    for line in ["#SBATCH --array=0-2%2", "#SBATCH --time=00:05:00", "#SBATCH --mem=200M", "#SBATCH --cpus-per-task=1", env!("CARGO_BIN_EXE_shipice")] {
        assert!(script.contains(line), "no {line:?} in\n{script}");
    }

    let t0 = Instant::now();
    let o = Command::new("sbatch").arg("--wait").arg(out.join("sweep.sbatch")).current_dir(&out).output().unwrap();
    assert!(o.status.success(), "sbatch --wait failed: {}", text(&o));
    println!("slurm array of 3 cases: {:.1} s ({})", t0.elapsed().as_secs_f64(), text(&o).trim());

    let o = shipice(&["--collect"]);
    assert!(o.status.success(), "{}", text(&o));
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let status = header.iter().position(|h| *h == "status").unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 3, "{csv}");
    assert!(rows.iter().all(|r| r[status] == "completed"), "{csv}");
    let resistance = header.iter().position(|h| *h == "ice_resistance_mean_N").expect("the reduced summary's resistance column");
    assert!(rows.iter().all(|r| r[resistance].parse::<f64>().is_ok_and(|v| v > 0.0)), "{csv}");
    // Everything is complete now: a second --slurm has nothing to submit.
    let o = shipice(&["--slurm"]);
    assert!(o.status.success() && text(&o).contains("nothing to submit"), "{}", text(&o));
}
