//! Runs an FE case: build the model, step to `run.end_time`, record histories and frames,
//! and write results.h5, results.xdmf and summary.json into the output directory; writes
//! restart checkpoints every `run.checkpoint_interval` and on Ctrl-C / SIGTERM, and resumes
//! from one (`resume`). A numerical failure stops the run with a diagnosis; everything
//! recorded up to the last good step stays on disk and summary.json says why it stopped.

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use serde_json::json;

use crate::case::LoadedCase;
use crate::fe::checkpoint::{self, Checkpoint, CheckpointError, SavedCase, CHECKPOINT_FILE};
use crate::fe::recorder::Recorder;
use crate::fe::scenario;
use crate::fe::solver::{Simulation, Watchdog};

/// Set by Ctrl-C / SIGTERM (`install_interrupt_handler`): the run stops at the end of the
/// current step, writes a checkpoint and everything recorded, and reports
/// `RunError::Interrupted`.
static STOP_REQUESTED: AtomicBool = AtomicBool::new(false);

/// Installs the Ctrl-C / SIGTERM handler (once per process; later calls are ignored).
pub fn install_interrupt_handler() {
    let _ = ctrlc::set_handler(|| STOP_REQUESTED.store(true, Ordering::SeqCst));
}

/// True once Ctrl-C / SIGTERM has been received (the reduced mode's driver polls it too).
pub fn stop_requested() -> bool {
    STOP_REQUESTED.load(Ordering::SeqCst)
}

#[derive(Debug)]
pub enum RunError {
    Setup(String),
    Output(crate::io::IoError),
    /// The solver stopped; the partial results are on disk.
    Numerical(crate::fe::solver::SolverError),
    /// Stopped by Ctrl-C / SIGTERM at simulated time t; the results so far and a checkpoint
    /// are on disk.
    Interrupted(f64),
    /// The checkpoint cannot be read or does not fit its case.
    Checkpoint(CheckpointError),
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Setup(m) => write!(f, "model setup failed: {m}"),
            RunError::Output(e) => write!(f, "writing results failed: {e}"),
            RunError::Numerical(e) => write!(f, "run stopped: {e} (results up to the last good step are kept)"),
            RunError::Interrupted(t) => write!(
                f,
                "run interrupted at t = {t:.6e} s; the results so far and a checkpoint are written (`shipice resume OUT` continues)"
            ),
            RunError::Checkpoint(e) => write!(f, "cannot resume: {e}"),
        }
    }
}
impl std::error::Error for RunError {}

impl From<CheckpointError> for RunError {
    fn from(e: CheckpointError) -> Self {
        RunError::Checkpoint(e)
    }
}

impl From<crate::io::IoError> for RunError {
    fn from(e: crate::io::IoError) -> Self {
        RunError::Output(e)
    }
}

/// Next output times of the driver loop; saved in checkpoints.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Schedule {
    /// Number of the next frame (frames fall on multiples of `run.output_interval`).
    pub frame: u64,
    pub next_frame: f64,
    pub next_history: f64,
    /// Infinite without `run.checkpoint_interval`.
    pub next_checkpoint: f64,
}

/// The last checkpoint written by this process (for summary.json).
#[derive(Debug, Clone, Copy, Default)]
struct CheckpointLog {
    written: u64,
    time: f64,
    bytes: usize,
    write_s: f64,
}

/// Runs the case into `out_dir`; returns the summary that was written to summary.json.
pub fn run(loaded: &LoadedCase, out_dir: &Path, progress: bool) -> Result<serde_json::Value, RunError> {
    let wall = Instant::now();
    let sim = build(loaded)?;
    std::fs::create_dir_all(out_dir)
        .map_err(|e| RunError::Setup(format!("cannot create output directory {}: {e}", out_dir.display())))?;
    let mut rec = Recorder::new(&sim, out_dir, &loaded.resolved_toml)?;
    rec.record_history(&sim);
    rec.record_frame(&sim)?;
    rec.write(&sim)?;
    let run = &loaded.case.run;
    let every = run.checkpoint_interval;
    let schedule = Schedule {
        frame: 1,
        next_frame: run.output_interval,
        next_history: run.history_interval,
        next_checkpoint: if every > 0.0 { every } else { f64::INFINITY },
    };
    drive(loaded, out_dir, sim, rec, schedule, wall, progress)
}

/// Continues the run in `dir` from its checkpoint to the case's end time, rewriting
/// results.h5, results.xdmf and summary.json as the uninterrupted run would have.
pub fn resume(dir: &Path, progress: bool) -> Result<serde_json::Value, RunError> {
    let wall = Instant::now();
    let ck = checkpoint::read(&dir.join(CHECKPOINT_FILE))?;
    let saved = &ck.case;
    let mut loaded = crate::case::load_str_in(&saved.resolved_toml, &saved.source_name, &saved.base_dir)
        .map_err(|e| CheckpointError(format!("the case saved in {} no longer loads: {e}", dir.join(CHECKPOINT_FILE).display())))?;
    loaded.resolved_toml.clone_from(&saved.resolved_toml);
    let mut sim = build(&loaded)?;
    sim.restore(ck.sim)?;
    let rec = Recorder::restore(ck.recorder, dir);
    drive(&loaded, dir, sim, rec, ck.schedule, wall, progress)
}

/// The simulation of the case at t = 0: model, rigid bodies, self-contact, watchdog.
fn build(loaded: &LoadedCase) -> Result<Simulation, RunError> {
    let case = &loaded.case;
    let setup = scenario::build(case, loaded.hull_path().as_deref()).map_err(|e| RunError::Setup(e.to_string()))?;
    let mut sim = Simulation::new(setup.model, case.run.threads).map_err(|e| RunError::Setup(e.to_string()))?;
    for (body, contact) in setup.bodies {
        sim.add_rigid_body(body, contact);
    }
    if case.fe.contact.self_contact {
        sim.enable_self_contact(scenario::self_contact(case));
    }
    sim.watchdog = Watchdog { max_energy_error: case.fe.max_energy_error, min_dt_fraction: case.fe.min_time_step_fraction };
    sim.crack_in_rigid_contact = case.fe.material.crack_in_rigid_contact;
    sim.crack_between_layers = case.fe.material.crack_between_layers;
    sim.crack_cohesion = scenario::crack_cohesion(case);
    sim.crack_release = scenario::crack_release(case);
    sim.crack_trigger = scenario::crack_trigger(case);
    Ok(sim)
}

/// Steps to `run.end_time`, recording and checkpointing on the schedule, then writes the
/// results and the summary.
fn drive(
    loaded: &LoadedCase,
    out_dir: &Path,
    mut sim: Simulation,
    mut rec: Recorder,
    mut schedule: Schedule,
    wall: Instant,
    progress: bool,
) -> Result<serde_json::Value, RunError> {
    let run = &loaded.case.run;
    let (end, frame_dt, history_dt) = (run.end_time, run.output_interval, run.history_interval);
    let resumed_from = (sim.steps > 0).then_some(sim.time);
    let mut log = CheckpointLog::default();
    let mut last_report = Instant::now();
    let mut failure = None;
    while sim.time < end * (1.0 - 1e-12) {
        if STOP_REQUESTED.load(Ordering::SeqCst) {
            break;
        }
        // Land exactly on the end time. Frames, like history rows, are written at the first
        // step at or after their time: a step cut short for them would change the step
        // (`model::TIME_STEP_GROWTH`).
        sim.dt = sim.dt.min(end - sim.time).max(1e-3 * sim.dt_initial);
        if let Err(e) = sim.step() {
            // The state the watchdog stopped at, as the last frame: where it went wrong.
            rec.record_frame(&sim)?;
            failure = Some(e);
            break;
        }
        if sim.time >= schedule.next_history * (1.0 - 1e-12) {
            rec.record_history(&sim);
            schedule.next_history = sim.time + history_dt;
        }
        if sim.time >= schedule.next_frame * (1.0 - 1e-12) {
            rec.record_frame(&sim)?;
            rec.write(&sim)?;
            schedule.frame += 1;
            schedule.next_frame = schedule.frame as f64 * frame_dt;
        }
        if sim.time >= schedule.next_checkpoint * (1.0 - 1e-12) {
            let every = run.checkpoint_interval;
            schedule.next_checkpoint = ((sim.time / every).floor() + 1.0) * every;
            save_checkpoint(loaded, out_dir, &sim, &rec, &schedule, &mut log)?;
        }
        if progress && last_report.elapsed().as_secs_f64() > 1.0 {
            report_progress(sim.time, resumed_from.unwrap_or(0.0), end, wall.elapsed().as_secs_f64());
            last_report = Instant::now();
        }
    }
    if progress {
        report_progress(sim.time, resumed_from.unwrap_or(0.0), end, wall.elapsed().as_secs_f64());
        eprintln!();
    }
    let interrupted = failure.is_none() && STOP_REQUESTED.load(Ordering::SeqCst);
    // Before the closing history row, which the run would not have recorded here.
    let saved = if interrupted { save_checkpoint(loaded, out_dir, &sim, &rec, &schedule, &mut log) } else { Ok(()) };
    if failure.is_none() {
        rec.record_history(&sim);
    }
    rec.write(&sim)?;
    let mut summary = summary(loaded, &sim, &rec, wall.elapsed().as_secs_f64(), run.threads, failure.as_ref());
    if interrupted {
        summary["status"] = "interrupted".into();
    }
    summary["resumed_from_time_s"] = resumed_from.into();
    if log.written > 0 {
        summary["checkpoint"] = json!({
            "file": CHECKPOINT_FILE, "written": log.written, "time_s": log.time, "bytes": log.bytes, "write_s": log.write_s,
        });
    }
    if failure.is_none() && !interrupted && loaded.case.fe.scenario == crate::case::Scenario::Ship && loaded.case.fe.compare_reduced {
        summary["reduced"] = reduced_beside(loaded, out_dir);
    }
    crate::io::write_summary(&out_dir.join("summary.json"), &summary)?;
    saved?;
    match failure {
        Some(e) => Err(RunError::Numerical(e)),
        None if interrupted => Err(RunError::Interrupted(sim.time)),
        None => Ok(summary),
    }
}

fn save_checkpoint(
    loaded: &LoadedCase,
    out_dir: &Path,
    sim: &Simulation,
    rec: &Recorder,
    schedule: &Schedule,
    log: &mut CheckpointLog,
) -> Result<(), RunError> {
    let started = Instant::now();
    let base_dir = std::fs::canonicalize(&loaded.base_dir).unwrap_or_else(|_| loaded.base_dir.clone());
    let ck = Checkpoint {
        case: SavedCase { resolved_toml: loaded.resolved_toml.clone(), source_name: loaded.source_name.clone(), base_dir },
        schedule: *schedule,
        sim: sim.snapshot(),
        recorder: rec.snapshot(),
    };
    let bytes = checkpoint::write(&out_dir.join(CHECKPOINT_FILE), &ck)?;
    *log = CheckpointLog { written: log.written + 1, time: sim.time, bytes, write_s: started.elapsed().as_secs_f64() };
    Ok(())
}

/// The reduced-mode result for the same condition (`fe.compare_reduced`), run into
/// OUT/reduced/: its resistance keys, or the reason it could not run (the FE result stands).
fn reduced_beside(loaded: &LoadedCase, out_dir: &Path) -> serde_json::Value {
    let dir = out_dir.join("reduced");
    match crate::reduced::run::beside_fe(loaded, &dir) {
        Ok(r) => {
            let keys = ["ice_resistance_mean_N", "ice_resistance_std_N", "ice_resistance_max_N", "breaking_resistance_mean_N", "submersion_resistance_mean_N", "steady_window", "empirical", "wall_time_s"];
            let mut out = json!({ "results": "reduced/summary.json" });
            for k in keys {
                out[k] = r[k].clone();
            }
            out
        }
        Err(e) => json!({ "error": e.to_string() }),
    }
}

/// The percentage is of the whole run; the ETA extrapolates this process's rate, from the time
/// it started at (`start`, the checkpoint's time after a resume), to `end`.
fn report_progress(t: f64, start: f64, end: f64, elapsed: f64) {
    let frac = (t / end).clamp(0.0, 1.0);
    let eta = eta_s(t, start, end, elapsed);
    eprint!("\r  t = {t:.4} s of {end:.4} s ({:5.1} %), elapsed {elapsed:.1} s, ETA {eta:.1} s   ", 100.0 * frac);
}

/// Seconds of wall left at the rate of this process so far (NaN before it has advanced).
fn eta_s(t: f64, start: f64, end: f64, elapsed: f64) -> f64 {
    if t > start { elapsed * (end - t).max(0.0) / (t - start) } else { f64::NAN }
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
    let pressure_area = sim.rigid_bodies.first().and_then(|b| body_pressure_area(rec, &b.name, b.velocity)).map(|p| p.to_json());
    let mut summary = json!({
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
        "cracked_elements": sim.elements.iter().filter(|e| e.alive && e.mp.cracked()).count(),
        "opened_faces": sim.separation.opened.len(),
        "split_nodes": sim.separation.parents.len(),
        "fracture_energy_J": sim.separation.fracture_energy(),
        "self_contact_nodes_final": sim.self_contact_nodes,
        "self_contact_rebuilds": sim.self_contact_rebuilds(),
        "vertex_list_rebuilds": sim.vertex_list_rebuilds(),
        "dt_initial_s": sim.dt_initial,
        "dt_final_s": sim.dt,
        "element_cycles_per_s": sim.steps as f64 * sim.elements.len() as f64 / wall.max(1e-9),
        "four_lane_share": sim.timing.four_lane_steps as f64 / sim.timing.brick_steps.max(1) as f64,
        "frames": rec.n_frames(),
        "time_share": {
            "steps_s": sim.timing.steps_s,
            "elements": sim.timing.elements_s / sim.timing.steps_s.max(1e-12),
            "contact": sim.timing.contact_s / sim.timing.steps_s.max(1e-12),
            "self_contact": sim.timing.self_contact_s / sim.timing.steps_s.max(1e-12),
            "thickness_inertia": sim.timing.thickness_inertia_s / sim.timing.steps_s.max(1e-12),
            "nodes_and_rest": 1.0 - (sim.timing.elements_s + sim.timing.contact_s + sim.timing.thickness_inertia_s) / sim.timing.steps_s.max(1e-12),
            "output_and_setup_s": wall - sim.timing.steps_s,
        },
        "energy": {
            "kinetic_J": e.kinetic,
            "internal_J": e.internal,
            "hourglass_J": e.hourglass,
            "eroded_J": e.eroded,
            "contact_J": e.contact,
            "external_work_J": e.external_work,
            "initial_kinetic_J": e.initial_kinetic,
        },
        "energy_error": e.error(),
        "hourglass_to_internal": if e.internal > 0.0 { e.hourglass / e.internal } else { 0.0 },
        "push_force_max_N": push_max,
        "pressure_area": pressure_area,
    });
    if loaded.case.fe.scenario == crate::case::Scenario::Ship {
        if let Some(r) = ice_resistance(rec, crate::fe::scenario::HULL) {
            for (k, v) in r {
                summary[k] = v;
            }
        }
    }
    summary
}

/// Ice resistance of the towed hull from the time history: R = -F_x, the longitudinal ice force
/// on the hull that the tow must supply (positive opposing the motion along +x), split into the
/// bow (contact points forward of the fore shoulder: breaking) and the rest of the hull (the
/// parallel midbody and aft body: clearing and submersion). Statistics are time-weighted (each
/// history row stands for the time since the previous one) over the steady window: the second
/// half of the time after the first contact, [t_c + (t_end - t_c)/2, t_end]. Seed 002 and the
/// Aalto tests average over many icebreaking cycles; a short run's window holds few of them.
fn ice_resistance(rec: &Recorder, name: &str) -> Option<Vec<(&'static str, serde_json::Value)>> {
    let col = |q: &str| rec.column(&format!("{name}_{q}"));
    let (t, fx, bow_x, area) = (rec.column("time")?, col("force_x")?, col("bow_force_x")?, col("contact_area")?);
    // First contact: the first row with a hull force (the hull-vertex pass pushes without
    // contributing node contact area) or contact area.
    let first = (0..t.len()).find(|&k| area[k] > 0.0 || fx[k] != 0.0)?;
    let (t_c, t_end) = (t[first], *t.last()?);
    let t0 = t_c + 0.5 * (t_end - t_c);
    let rows: Vec<(f64, f64, f64)> = (1..t.len()).filter(|&k| t[k] > t0).map(|k| (t[k] - t[k - 1].max(t0), -fx[k], -bow_x[k])).collect();
    let span: f64 = rows.iter().map(|r| r.0).sum();
    if span <= 0.0 {
        return None;
    }
    let mean = |f: &dyn Fn(&(f64, f64, f64)) -> f64| rows.iter().map(|r| r.0 * f(r)).sum::<f64>() / span;
    let r_mean = mean(&|r| r.1);
    let r_std = mean(&|r| (r.1 - r_mean).powi(2)).sqrt();
    let bow_mean = mean(&|r| r.2);
    Some(vec![
        ("first_contact_s", t_c.into()),
        ("ice_resistance_window_s", json!([t0, t_end])),
        ("ice_resistance_mean_N", r_mean.into()),
        ("ice_resistance_std_N", r_std.into()),
        ("ice_resistance_max_N", rows.iter().map(|r| r.1).fold(f64::NEG_INFINITY, f64::max).into()),
        ("ice_resistance_bow_mean_N", bow_mean.into()),
        ("ice_resistance_rest_mean_N", (r_mean - bow_mean).into()),
    ])
}

/// Pressure-area samples of a body from the time history: penetration counted from the first
/// contact along the body's velocity, force along the velocity, contact area; binned by 0.05 m.
fn body_pressure_area(rec: &Recorder, name: &str, velocity: [f64; 3]) -> Option<crate::fe::pressure_area::PressureArea> {
    let speed = crate::fe::hex8::dot(velocity, velocity).sqrt();
    if speed == 0.0 {
        return None;
    }
    let dir = velocity.map(|v| v / speed);
    let col = |q: &str| rec.column(&format!("{name}_{q}"));
    let (fx, fy, fz) = (col("force_x")?, col("force_y")?, col("force_z")?);
    let (px, py, pz) = (col("position_x")?, col("position_y")?, col("position_z")?);
    let area = col("contact_area")?;
    let travel: Vec<f64> = (0..px.len()).map(|k| (px[k] - px[0]) * dir[0] + (py[k] - py[0]) * dir[1] + (pz[k] - pz[0]) * dir[2]).collect();
    let first = (0..area.len()).find(|&k| area[k] > 0.0)?;
    let samples: Vec<(f64, f64, f64)> = (first..travel.len())
        .map(|k| (travel[k] - travel[first], -(fx[k] * dir[0] + fy[k] * dir[1] + fz[k] * dir[2]), area[k]))
        .collect();
    Some(crate::fe::pressure_area::binned(&samples, 0.05))
}

#[cfg(test)]
mod tests {
    use super::eta_s;

    /// A resumed run's ETA is its own rate times what is left: resumed at 60 s, at 70 s after
    /// 100 s of wall, 10 s to go take 100 s more (dividing by the whole run's fraction, 70/80,
    /// gave 14 s, the bug this replaces).
    #[test]
    fn eta_of_a_resumed_run_uses_its_own_rate() {
        assert!((eta_s(70.0, 60.0, 80.0, 100.0) - 100.0).abs() < 1e-12);
        assert!((eta_s(40.0, 0.0, 80.0, 100.0) - 100.0).abs() < 1e-12);
        assert!(eta_s(60.0, 60.0, 80.0, 0.0).is_nan());
    }
}
