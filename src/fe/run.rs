//! Runs an FE case: build the model, step to `run.end_time`, record histories and frames,
//! and write results.h5, results.xdmf and summary.json into the output directory. A
//! numerical failure stops the run with a diagnosis; everything recorded up to the last good
//! step stays on disk and summary.json says why it stopped.

use std::path::Path;
use std::time::Instant;

use serde_json::json;

use crate::case::LoadedCase;
use crate::fe::recorder::Recorder;
use crate::fe::scenario;
use crate::fe::solver::{Simulation, Watchdog};

#[derive(Debug)]
pub enum RunError {
    Setup(String),
    Output(crate::io::IoError),
    /// The solver stopped; the partial results are on disk.
    Numerical(crate::fe::solver::SolverError),
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Setup(m) => write!(f, "model setup failed: {m}"),
            RunError::Output(e) => write!(f, "writing results failed: {e}"),
            RunError::Numerical(e) => write!(f, "run stopped: {e} (results up to the last good step are kept)"),
        }
    }
}
impl std::error::Error for RunError {}

impl From<crate::io::IoError> for RunError {
    fn from(e: crate::io::IoError) -> Self {
        RunError::Output(e)
    }
}

/// Runs the case into `out_dir`; returns the summary that was written to summary.json.
pub fn run(loaded: &LoadedCase, out_dir: &Path, progress: bool) -> Result<serde_json::Value, RunError> {
    let case = &loaded.case;
    let wall = Instant::now();
    let model = scenario::build(case).map_err(|e| RunError::Setup(e.to_string()))?;
    let threads = case.run.threads;
    let mut sim = Simulation::new(model, threads).map_err(|e| RunError::Setup(e.to_string()))?;
    sim.watchdog = Watchdog { max_energy_error: case.fe.max_energy_error, ..Watchdog::default() };
    std::fs::create_dir_all(out_dir)
        .map_err(|e| RunError::Setup(format!("cannot create output directory {}: {e}", out_dir.display())))?;
    let mut rec = Recorder::new(&sim, out_dir, &loaded.resolved_toml)?;
    rec.record_history(&sim);
    rec.record_frame(&sim)?;
    rec.write(&sim)?;

    let end = case.run.end_time;
    let (frame_dt, history_dt) = (case.run.output_interval, case.run.history_interval);
    let (mut frame, mut next_history) = (1u64, history_dt);
    let mut next_frame = frame_dt;
    let mut last_report = Instant::now();
    let mut failure = None;
    while sim.time < end * (1.0 - 1e-12) {
        // Land exactly on frame times and on the end time.
        sim.dt = sim.dt.min(next_frame.min(end) - sim.time).max(1e-3 * sim.dt_initial);
        if let Err(e) = sim.step() {
            failure = Some(e);
            break;
        }
        if sim.time >= next_history * (1.0 - 1e-12) {
            rec.record_history(&sim);
            next_history = sim.time + history_dt;
        }
        if sim.time >= next_frame * (1.0 - 1e-12) {
            rec.record_frame(&sim)?;
            rec.write(&sim)?;
            frame += 1;
            next_frame = frame as f64 * frame_dt;
        }
        if progress && last_report.elapsed().as_secs_f64() > 1.0 {
            report_progress(sim.time, end, wall.elapsed().as_secs_f64());
            last_report = Instant::now();
        }
    }
    if progress {
        report_progress(sim.time, end, wall.elapsed().as_secs_f64());
        eprintln!();
    }
    if failure.is_none() {
        rec.record_history(&sim);
    }
    rec.write(&sim)?;
    let summary = summary(loaded, &sim, &rec, wall.elapsed().as_secs_f64(), threads, failure.as_ref());
    crate::io::write_summary(&out_dir.join("summary.json"), &summary)?;
    match failure {
        Some(e) => Err(RunError::Numerical(e)),
        None => Ok(summary),
    }
}

fn report_progress(t: f64, end: f64, elapsed: f64) {
    let frac = (t / end).clamp(0.0, 1.0);
    let eta = if frac > 0.0 { elapsed * (1.0 - frac) / frac } else { f64::NAN };
    eprint!("\r  t = {t:.4} s of {end:.4} s ({:5.1} %), elapsed {elapsed:.1} s, ETA {eta:.1} s   ", 100.0 * frac);
}

fn summary(
    loaded: &LoadedCase,
    sim: &Simulation,
    rec: &Recorder,
    wall: f64,
    threads: usize,
    failure: Option<&crate::fe::solver::SolverError>,
) -> serde_json::Value {
    let e = &sim.energy;
    let threads = if threads == 0 { rayon::current_num_threads() } else { threads };
    let push = rec.column("reaction_pushed_z").unwrap_or_default();
    let push_max = push.iter().map(|f| -f).fold(0.0f64, f64::max);
    json!({
        "mode": "fe",
        "title": loaded.case.title,
        "case_file": loaded.source_name,
        "status": if failure.is_some() { "failed" } else { "completed" },
        "error": failure.map(|f| f.to_string()),
        "simulated_time_s": sim.time,
        "steps": sim.steps,
        "wall_time_s": wall,
        "threads": threads,
        "nodes": sim.x.len(),
        "elements": sim.elements.len(),
        "eroded_elements": sim.eroded_count,
        "dt_initial_s": sim.dt_initial,
        "dt_final_s": sim.dt,
        "element_cycles_per_s": sim.steps as f64 * sim.elements.len() as f64 / wall.max(1e-9),
        "frames": rec.n_frames(),
        "energy": {
            "kinetic_J": e.kinetic,
            "internal_J": e.internal,
            "hourglass_J": e.hourglass,
            "eroded_J": e.eroded,
            "external_work_J": e.external_work,
            "initial_kinetic_J": e.initial_kinetic,
        },
        "energy_error": e.error(),
        "hourglass_to_internal": if e.internal > 0.0 { e.hourglass / e.internal } else { 0.0 },
        "push_force_max_N": push_max,
    })
}
