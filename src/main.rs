//! The `shipice` command line: run a case, resume a run from its checkpoint, check a case,
//! sweep case keys, benchmark the FE step.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use shipice::case::{self, Mode};

#[derive(Parser)]
#[command(name = "shipice", version, about = "Ship-ice interaction: explicit FE and semi-empirical icebreaking models")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a case (without CASE: the embedded default case).
    Run {
        case: Option<PathBuf>,
        /// Output directory (default: out/<case name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Override a case key: --set ice.thickness=0.77 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        overrides: Vec<String>,
        /// No progress line.
        #[arg(long)]
        quiet: bool,
        /// Write a restart checkpoint every T s of simulated time (= --set run.checkpoint_interval=T).
        #[arg(long, value_name = "T")]
        checkpoint_every: Option<f64>,
    },
    /// Continue the run in DIR from its checkpoint (DIR/checkpoint.bin) to the case's end time.
    Resume {
        dir: PathBuf,
        #[arg(long)]
        quiet: bool,
    },
    /// Validate a case file (with overrides) without running it.
    Check {
        case: PathBuf,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        overrides: Vec<String>,
    },
    /// Run a parameter sweep over case keys, or write it as a Slurm job array (docs/sweep.md).
    Sweep(shipice::sweep::SweepArgs),
    /// Run the validation cases and write validation/REPORT.md.
    Validate {
        /// A case of validation/ (cone_indentation, uikku_level_ice, uikku_narrow_channel,
        /// tor_viking) or all.
        #[arg(default_value = "all")]
        name: String,
        #[arg(long, value_enum, default_value_t = shipice::validate::Modes::Both)]
        mode: shipice::validate::Modes,
        /// Coarse settings that finish in minutes (run in CI).
        #[arg(long)]
        quick: bool,
        /// Where the runs go.
        #[arg(long, default_value = "out/validate")]
        out: PathBuf,
        /// The report file.
        #[arg(long, default_value = "validation/REPORT.md")]
        report: PathBuf,
    },
    /// Time the solver.
    Bench {
        #[command(subcommand)]
        what: BenchWhat,
    },
}

#[derive(Subcommand)]
enum BenchWhat {
    /// FE step throughput on an elastic-plastic ice block.
    Fe {
        #[arg(long, default_value_t = 27_000)]
        elements: usize,
        #[arg(long, default_value_t = 200)]
        steps: u64,
        /// Threads (0 = all cores).
        #[arg(long, default_value_t = 0)]
        threads: usize,
        /// Hourglass form of the block: physical (the Uikku cases' form, the four-lane kernel)
        /// or viscous.
        #[arg(long, default_value = "physical")]
        hourglass: String,
        #[arg(long)]
        json: bool,
    },
    /// Reduced-mode real-time factor: Tor Viking II self-propelled in level ice, 6 DOF free.
    Reduced {
        /// Stem travel into the ice, m.
        #[arg(long, default_value_t = 300.0)]
        distance: f64,
        /// Identical runs timed; the median is reported.
        #[arg(long, default_value_t = 5)]
        repeats: usize,
        #[arg(long)]
        json: bool,
    },
}

/// Exit status of a run stopped by the numerical watchdog (partial results kept).
const EXIT_NUMERICAL: u8 = 3;
/// Exit status of a run stopped by Ctrl-C / SIGTERM (results so far kept): 128 + SIGINT.
const EXIT_INTERRUPTED: u8 = 130;

fn main() -> ExitCode {
    match Cli::parse().command {
        Command::Run { case, out, mut overrides, quiet, checkpoint_every } => {
            overrides.extend(checkpoint_every.map(|t| format!("run.checkpoint_interval={t}")));
            run(case, out, overrides, quiet)
        }
        Command::Resume { dir, quiet } => {
            shipice::fe::run::install_interrupt_handler();
            println!("shipice {}: resuming {}", env!("CARGO_PKG_VERSION"), dir.display());
            finish(shipice::fe::run::resume(&dir, !quiet), &dir)
        }
        Command::Check { case, overrides } => match case::load(Some(&case), &overrides) {
            Ok(loaded) => {
                println!("{}: ok ({} mode)", loaded.source_name, mode_name(loaded.case.mode));
                ExitCode::SUCCESS
            }
            Err(e) => fail(&e),
        },
        Command::Sweep(args) => shipice::sweep::main(&args),
        Command::Validate { name, mode, quick, out, report } => {
            let settings = shipice::validate::Settings::new(quick, out);
            match shipice::validate::validate(std::path::Path::new("validation"), &name, mode, &settings, &report) {
                Ok(_) => {
                    println!("report: {}", report.display());
                    ExitCode::SUCCESS
                }
                Err(e) => fail(&e),
            }
        }
        Command::Bench { what: BenchWhat::Fe { elements, steps, threads, hourglass, json } } => {
            match shipice::bench::run_fe(elements, steps, threads, &hourglass) {
                Ok(r) if json => {
                    println!("{}", serde_json::to_string(&r).unwrap_or_default());
                    ExitCode::SUCCESS
                }
                Ok(r) => {
                    println!(
                        "fe step: {} elements, {} steps, {} threads: {:.3e} element-cycles/s ({:.0} ns per element-cycle, {:.2} s; element pass {:.0} % of the step)",
                        r.elements, r.steps, r.threads, r.element_cycles_per_s, r.ns_per_element_cycle, r.wall_time_s, 100.0 * r.element_share
                    );
                    ExitCode::SUCCESS
                }
                Err(e) => fail(&e),
            }
        }
        Command::Bench { what: BenchWhat::Reduced { distance, repeats, json } } => match shipice::bench::run_reduced(distance, repeats) {
            Ok(r) if json => {
                println!("{}", serde_json::to_string(&r).unwrap_or_default());
                ExitCode::SUCCESS
            }
            Ok(r) => {
                println!(
                    "reduced mode, Tor Viking II in 0.6 m level ice, 6 DOF, net thrust: {:.1} s simulated ({:.0} m into the ice, {} pieces, {:.2} m/s at the end) in {:.3} s wall on one thread (median of {}): {:.0} x real time ({} steps of {:.3} s, {:.1} us per step, {:.2} iterations per step)",
                    r.simulated_time_s, r.travel_in_ice_m, r.broken_pieces, r.final_speed_m_s, r.wall_time_s, r.repeats, r.real_time_factor, r.steps, r.time_step_s, r.us_per_step, r.iterations_per_step
                );
                ExitCode::SUCCESS
            }
            Err(e) => fail(&e),
        },
    }
}

fn mode_name(m: Mode) -> &'static str {
    match m {
        Mode::Fe => "fe",
        Mode::Reduced => "reduced",
    }
}

fn fail(e: &dyn std::fmt::Display) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::FAILURE
}

fn run(case_path: Option<PathBuf>, out: Option<PathBuf>, overrides: Vec<String>, quiet: bool) -> ExitCode {
    let loaded = match case::load(case_path.as_deref(), &overrides) {
        Ok(l) => l,
        Err(e) => return fail(&e),
    };
    let out = out.unwrap_or_else(|| {
        let stem = case_path
            .as_ref()
            .and_then(|p| p.file_stem())
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "default".into());
        PathBuf::from("out").join(stem)
    });
    shipice::fe::run::install_interrupt_handler();
    println!("shipice {}: {} -> {}", env!("CARGO_PKG_VERSION"), loaded.source_name, out.display());
    println!("  {}", loaded.case.title);
    let result = match loaded.case.mode {
        Mode::Fe => shipice::fe::run::run(&loaded, &out, !quiet),
        Mode::Reduced => shipice::reduced::run::run(&loaded, &out, !quiet),
    };
    finish(result, &out)
}

/// Reports a finished, stopped or failed run and gives its exit status.
fn finish(result: Result<serde_json::Value, shipice::fe::run::RunError>, out: &std::path::Path) -> ExitCode {
    match result {
        Ok(s) if s["mode"] == "reduced" => {
            let kn = |k: &str| s[k].as_f64().map(|v| format!("{:.0} kN", v / 1e3)).unwrap_or_else(|| "n/a (no steady window)".into());
            println!(
                "  completed: {} steps, {:.1} s simulated in {:.2} s wall, {} pieces broken",
                s["steps"], s["simulated_time_s"].as_f64().unwrap_or(0.0), s["wall_time_s"].as_f64().unwrap_or(0.0), s["broken_pieces"]
            );
            println!(
                "  ice resistance mean {} (breaking {}, submersion {}), std {}, max {}",
                kn("ice_resistance_mean_N"), kn("breaking_resistance_mean_N"), kn("submersion_resistance_mean_N"), kn("ice_resistance_std_N"), kn("ice_resistance_max_N")
            );
            if let Some(v) = s["attained_speed_m_s"].as_f64() {
                println!("  attained speed {v:.3} m/s");
            }
            let e = &s["empirical"];
            println!(
                "  beside it: Lindqvist (1989) {:.0} kN, Riska et al. (1997) {:.0} kN at the same particulars",
                e["lindqvist_total_N"].as_f64().unwrap_or(f64::NAN) / 1e3, e["riska_N"].as_f64().unwrap_or(f64::NAN) / 1e3
            );
            println!("  results: {0}/results.h5, {0}/summary.json", out.display());
            ExitCode::SUCCESS
        }
        Ok(s) => {
            println!(
                "  completed: {} steps, {:.4} s simulated in {:.2} s wall, {} of {} elements eroded, energy error {:.3} %",
                s["steps"], s["simulated_time_s"].as_f64().unwrap_or(0.0), s["wall_time_s"].as_f64().unwrap_or(0.0),
                s["eroded_elements"], s["elements"], 100.0 * s["energy_error"].as_f64().unwrap_or(0.0)
            );
            print_fe_resistance(&s);
            println!("  results: {0}/results.h5, {0}/results.xdmf, {0}/summary.json", out.display());
            ExitCode::SUCCESS
        }
        Err(e @ shipice::fe::run::RunError::Numerical(_)) => {
            eprintln!("error: {e}");
            ExitCode::from(EXIT_NUMERICAL)
        }
        Err(e @ shipice::fe::run::RunError::Interrupted(_)) => {
            eprintln!("{e}");
            ExitCode::from(EXIT_INTERRUPTED)
        }
        Err(e) => fail(&e),
    }
}

/// An FE ship run's ice resistance, with the reduced mode and the closed forms beside it.
fn print_fe_resistance(s: &serde_json::Value) {
    let kn = |v: &serde_json::Value| v.as_f64().map(|v| format!("{:.0} kN", v / 1e3)).unwrap_or_else(|| "n/a".into());
    if s["ice_resistance_mean_N"].is_null() {
        return;
    }
    let w = &s["ice_resistance_window_s"];
    println!(
        "  ice resistance mean {} (bow {}, rest of hull {}), std {}, max {} over {:.1}-{:.1} s",
        kn(&s["ice_resistance_mean_N"]), kn(&s["ice_resistance_bow_mean_N"]), kn(&s["ice_resistance_rest_mean_N"]),
        kn(&s["ice_resistance_std_N"]), kn(&s["ice_resistance_max_N"]), w[0].as_f64().unwrap_or(f64::NAN), w[1].as_f64().unwrap_or(f64::NAN)
    );
    let r = &s["reduced"];
    if let Some(e) = r["error"].as_str() {
        println!("  beside it: the reduced mode did not run: {e}");
    } else if !r.is_null() {
        println!(
            "  beside it: reduced mode {} (breaking {}, submersion {}; results in reduced/), Lindqvist (1989) {}, Riska et al. (1997) {}",
            kn(&r["ice_resistance_mean_N"]), kn(&r["breaking_resistance_mean_N"]), kn(&r["submersion_resistance_mean_N"]),
            kn(&r["empirical"]["lindqvist_total_N"]), kn(&r["empirical"]["riska_N"])
        );
    }
}
