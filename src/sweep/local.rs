//! The local runner: at most `jobs` cases at once, each a child process
//! `shipice run OUT/<case>/case.toml --out OUT/<case> --quiet` of this same binary, its output
//! in OUT/<case>/run.log. Completed cases are skipped, so a sweep resumes after an interruption;
//! a failed case is recorded in failed.txt and the others still run. Ctrl-C reaches the
//! children (same process group), which stop and write "interrupted"; no new case starts.

use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use super::expand::{self, Case};
use super::{SweepError, FAILED, LOG};

/// What a local sweep did.
#[derive(Debug, Default)]
pub struct Outcome {
    pub ran: usize,
    pub skipped: usize,
    pub failed: usize,
    pub interrupted: bool,
}

/// Runs the unfinished cases of `cases` (already written under `out`) with `jobs` workers.
pub fn run(out: &Path, cases: &[Case], jobs: usize) -> Result<Outcome, SweepError> {
    let exe = std::env::current_exe().map_err(|e| SweepError(format!("cannot find the shipice binary: {e}")))?;
    let todo: Vec<&Case> = cases.iter().filter(|c| !super::is_complete(&expand::dir(out, c))).collect();
    let skipped = cases.len() - todo.len();
    let jobs = jobs.min(todo.len()).max(1);
    println!(
        "sweep: {} cases in {}, {skipped} already completed (skipped), running {} with {jobs} jobs",
        cases.len(),
        out.display(),
        todo.len()
    );
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst)); // an error: handler already set
    let next = AtomicUsize::new(0);
    let done = Mutex::new(Outcome { skipped, ..Outcome::default() });
    std::thread::scope(|s| {
        for _ in 0..jobs {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                if i >= todo.len() || stop.load(Ordering::SeqCst) {
                    break;
                }
                let c = todo[i];
                let t0 = Instant::now();
                let result = run_case(&exe, &expand::dir(out, c));
                let mut d = done.lock().unwrap_or_else(|p| p.into_inner());
                match &result {
                    Ok(()) => d.ran += 1,
                    Err(_) => d.failed += 1,
                }
                let status = match result {
                    Ok(()) => "completed".to_string(),
                    Err(why) if why == "interrupted" => why,
                    Err(why) => format!("FAILED ({why}; see {})", expand::dir(out, c).join(LOG).display()),
                };
                println!("[{}/{}] {} {status} in {:.1} s", d.ran + d.failed, todo.len(), c.name, t0.elapsed().as_secs_f64());
            });
        }
    });
    let mut outcome = done.into_inner().unwrap_or_else(|p| p.into_inner());
    outcome.interrupted = stop.load(Ordering::SeqCst);
    println!(
        "sweep: {} ran, {} skipped, {} failed or interrupted{}",
        outcome.ran,
        outcome.skipped,
        outcome.failed,
        if outcome.interrupted { ", interrupted (run the same command again to resume)" } else { "" }
    );
    Ok(outcome)
}

/// Runs one case; `Err` says why it did not complete (also written to failed.txt).
fn run_case(exe: &Path, dir: &Path) -> Result<(), String> {
    let _ = std::fs::remove_file(dir.join(FAILED)); // absent is fine
    let result = (|| {
        let log = std::fs::File::create(dir.join(LOG)).map_err(|e| format!("cannot write {LOG}: {e}"))?;
        let err = log.try_clone().map_err(|e| format!("cannot write {LOG}: {e}"))?;
        let status = Command::new(exe)
            .arg("run")
            .arg(dir.join("case.toml"))
            .arg("--out")
            .arg(dir)
            .arg("--quiet")
            .stdin(Stdio::null())
            .stdout(log)
            .stderr(err)
            .status()
            .map_err(|e| format!("cannot start {}: {e}", exe.display()))?;
        // The run's last line says why it stopped ("error: ...").
        let last = std::fs::read_to_string(dir.join(LOG)).ok().and_then(|t| t.lines().rev().find(|l| !l.trim().is_empty()).map(str::to_string));
        let why = |what: String| last.as_ref().map_or(what.clone(), |l| format!("{what}: {}", l.trim()));
        match status.code() {
            Some(0) if super::is_complete(dir) => Ok(()),
            Some(0) => Err("exit status 0 but summary.json does not say completed".to_string()),
            Some(130) => Err("interrupted".to_string()),
            Some(code) => Err(why(format!("exit status {code}"))),
            None => Err(why("killed by a signal".to_string())),
        }
    })();
    if let Err(why) = &result {
        let _ = std::fs::write(dir.join(FAILED), format!("{why}\n")); // best effort: the message is printed too
    }
    result
}
