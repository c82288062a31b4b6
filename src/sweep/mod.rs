//! `shipice sweep`: parameter studies over case keys (docs/sweep.md).
//!
//! A sweep file names a base case, fixed overrides (`[set]`) and varied keys (`[vary]`,
//! combined as a grid or zipped). `spec` parses it, `expand` turns it into cases (each checked
//! through the same path as `--set`) and writes one directory per case, `local` runs them as
//! child processes of this binary, `slurm` writes a job-array script instead, and `collect`
//! gathers every case's summary.json into OUT/sweep.csv and OUT/sweep.json. The sweep does not
//! care which mode a case runs in: every case is `shipice run case.toml`.

pub mod collect;
pub mod expand;
pub mod local;
pub mod slurm;
pub mod spec;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// A sweep error, already formatted as `file:line: message` where there is a line.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepError(pub String);

impl std::fmt::Display for SweepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for SweepError {}

/// Written by `shipice run` at the end of a run; `"status": "completed"` marks a finished case.
pub const SUMMARY: &str = "summary.json";
/// Written by the runner (local or Slurm) when a case's process exits non-zero.
pub const FAILED: &str = "failed.txt";
/// The case process's stdout and stderr.
pub const LOG: &str = "run.log";

/// The `shipice sweep` command line.
#[derive(Debug, clap::Args)]
pub struct SweepArgs {
    /// The sweep file (TOML, docs/sweep.md).
    pub sweep: PathBuf,
    /// Cases run at once (default: cores / run.threads of the cases); with --slurm, the
    /// array's limit of running tasks (%N).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Output directory (default: out/<sweep file name>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write OUT/sweep.sbatch (a Slurm job array over the unfinished cases) instead of running.
    #[arg(long, conflicts_with = "collect")]
    pub slurm: bool,
    /// Only gather the cases' summaries into OUT/sweep.csv and OUT/sweep.json.
    #[arg(long)]
    pub collect: bool,
    /// Slurm partition (overrides [slurm] partition).
    #[arg(long, requires = "slurm")]
    pub partition: Option<String>,
    /// Slurm time limit per case, e.g. 00:10:00 (overrides [slurm] time).
    #[arg(long, requires = "slurm")]
    pub time: Option<String>,
    /// Slurm memory per case, e.g. 1G (overrides [slurm] mem).
    #[arg(long, requires = "slurm")]
    pub mem: Option<String>,
}

/// Runs `shipice sweep`: exit 0 when every case completed (or the script / table was written),
/// 1 on an error or a failed case, 130 when interrupted.
pub fn main(args: &SweepArgs) -> ExitCode {
    match dispatch(args) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn dispatch(args: &SweepArgs) -> Result<ExitCode, SweepError> {
    let mut spec = spec::load(&args.sweep)?;
    let cases = expand::cases(&spec)?;
    let out = args.out.clone().unwrap_or_else(|| {
        let stem = args.sweep.file_stem().map_or("sweep".into(), |s| s.to_string_lossy().into_owned());
        PathBuf::from("out").join(stem)
    });
    if args.collect {
        let table = collect::collect(&out, &spec, &cases)?;
        println!("{}", table.report(&out));
        return Ok(ExitCode::SUCCESS);
    }
    expand::write(&out, &spec, &cases)?;
    if args.slurm {
        let o = &mut spec.slurm;
        o.partition = args.partition.clone().or(o.partition.take());
        o.time = args.time.clone().or(o.time.take());
        o.mem = args.mem.clone().or(o.mem.take());
        slurm::write(&out, &args.sweep, &spec, &cases, args.jobs)?;
        return Ok(ExitCode::SUCCESS);
    }
    let jobs = args.jobs.unwrap_or_else(|| default_jobs(&cases)).max(1);
    let outcome = local::run(&out, &cases, jobs)?;
    let table = collect::collect(&out, &spec, &cases)?;
    println!("{}", table.report(&out));
    Ok(if outcome.interrupted {
        ExitCode::from(130)
    } else if outcome.failed > 0 {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

/// Cores divided by the threads one case uses (a case with run.threads = 0 takes all cores).
fn default_jobs(cases: &[expand::Case]) -> usize {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads = cases.iter().map(|c| if c.threads == 0 { cores } else { c.threads }).max().unwrap_or(1);
    (cores / threads.max(1)).max(1)
}

/// A case is complete when its summary.json exists and says `"status": "completed"`.
pub fn is_complete(dir: &Path) -> bool {
    read_summary(dir).is_some_and(|s| s["status"] == "completed")
}

/// The case's summary.json, when it exists and is JSON.
pub fn read_summary(dir: &Path) -> Option<serde_json::Value> {
    let text = std::fs::read_to_string(dir.join(SUMMARY)).ok()?;
    serde_json::from_str(&text).ok()
}
