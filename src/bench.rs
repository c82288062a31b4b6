//! Throughput harnesses.
//!
//! `shipice bench fe` and benches/fe_step.rs: an elastic-plastic ice block (seed 002 Table 3
//! material, bulk viscosity 1.5/0.06, the physical hourglass form of the Uikku cases or the
//! viscous FB form at 0.1) with its bottom fixed and its top driven down at 10 m/s, so that
//! elements yield during the timed steps. The figure is element-cycles per second =
//! elements * steps / wall time.
//!
//! `shipice bench reduced` and benches/reduced_step.rs: Tor Viking II self-propelled through
//! level ice in the reduced mode with all six DOFs free (`REDUCED_CASE`). The figure is the
//! real-time factor = simulated time / wall time on one thread (the reduced mode is serial);
//! issue 3 asks for at least 1000.

use std::time::Instant;

use crate::fe::element::{HourglassForm, KernelParams};
use crate::fe::material::ElasticPlasticFailure;
use crate::fe::mesh::{block, MeshError};
use crate::fe::model::{MaterialModel, Model, VelocityBc};
use crate::fe::solver::Simulation;

#[derive(Debug, Clone, serde::Serialize)]
pub struct FeBenchResult {
    pub element_cycles_per_s: f64,
    pub elements: usize,
    pub nodes: usize,
    pub steps: u64,
    pub threads: usize,
    pub wall_time_s: f64,
    pub ns_per_element_cycle: f64,
    /// Share of the step time spent in the element pass (the rest: nodal passes, energies).
    pub element_share: f64,
}

/// The benchmark block with about `elements` bricks (a cube of n^3, n = round(cbrt)).
pub fn block_model(elements: usize, hourglass: HourglassForm) -> Result<Model, MeshError> {
    let n = ((elements as f64).cbrt().round() as usize).max(1);
    let h = 0.1;
    let side = h * n as f64;
    let mut mesh = block([0.0; 3], [side; 3], [n; 3])?;
    let bottom = mesh.nodes_where(|p| p[2] < 1e-9);
    let top = mesh.nodes_where(|p| p[2] > side - 1e-9);
    mesh.node_sets.insert("bottom".into(), bottom.clone());
    mesh.node_sets.insert("top".into(), top.clone());
    let kernel = KernelParams { hourglass, ..KernelParams::default() };
    let top_bc = VelocityBc { name: "top".into(), nodes: top, components: [false, false, true], velocity: [0.0, 0.0, -10.0], ramp_time: 0.0 };
    Ok(Model {
        gravity: [0.0, 0.0, -9.81],
        velocity_bcs: vec![VelocityBc::fixed("bottom", bottom), top_bc],
        ..Model::new(mesh, MaterialModel::ElasticPlasticFailure(ElasticPlasticFailure::seed_002_ice()), 910.0, kernel)
    })
}

/// Times `steps` steps (after 5 warm-up steps) on `threads` threads (0 = all cores), with the
/// hourglass form `physical` or `viscous`.
pub fn run_fe(elements: usize, steps: u64, threads: usize, hourglass: &str) -> Result<FeBenchResult, String> {
    let hourglass = match hourglass {
        "physical" => HourglassForm::Physical,
        "viscous" => HourglassForm::Viscous,
        other => return Err(format!("--hourglass {other}: expected physical or viscous")),
    };
    let model = block_model(elements, hourglass).map_err(|e| e.to_string())?;
    let mut sim = Simulation::new(model, threads).map_err(|e| e.to_string())?;
    for _ in 0..5 {
        sim.step().map_err(|e| e.to_string())?;
    }
    let start = Instant::now();
    let (steps0, elements0) = (sim.timing.steps_s, sim.timing.elements_s);
    for _ in 0..steps {
        sim.step().map_err(|e| e.to_string())?;
    }
    let wall = start.elapsed().as_secs_f64();
    let n_el = sim.elements.len();
    let cycles = n_el as f64 * steps as f64;
    Ok(FeBenchResult {
        element_cycles_per_s: cycles / wall,
        elements: n_el,
        nodes: sim.x.len(),
        steps,
        threads: if threads == 0 { rayon::current_num_threads() } else { threads },
        wall_time_s: wall,
        ns_per_element_cycle: 1e9 * wall / cycles,
        element_share: (sim.timing.elements_s - elements0) / (sim.timing.steps_s - steps0).max(1e-12),
    })
}

/// The reduced-mode benchmark case: validation/tor_viking/tor_viking.toml (0.6 m ice, net
/// thrust) with all six DOFs free and no output.
pub const REDUCED_CASE: &str = r#"
title = "bench: Tor Viking II, 0.6 m level ice, self-propelled, 6 DOF"
mode = "reduced"
[ice]
thickness = 0.6
flexural_strength = 500000.0
crushing_strength = 2300000.0
elastic_modulus = 5000000000.0
[ship]
hull = "tor_viking_ii"
propulsion = "net_thrust"
bollard_pull = 2.0e6
open_water_speed = 8.23
speed = 3.0
[reduced]
free_dofs = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
"#;

#[derive(Debug, Clone, serde::Serialize)]
pub struct ReducedBenchResult {
    /// Simulated time / median wall time of the stepping, -.
    pub real_time_factor: f64,
    pub simulated_time_s: f64,
    /// Median over the repeats, s.
    pub wall_time_s: f64,
    pub repeats: usize,
    pub steps: u64,
    pub time_step_s: f64,
    pub us_per_step: f64,
    /// Mean iterations per step of the per-step indentation-force iteration (seed 001).
    pub iterations_per_step: f64,
    pub travel_in_ice_m: f64,
    pub broken_pieces: usize,
    pub final_speed_m_s: f64,
}

/// Times the reduced mode on `REDUCED_CASE` until the stem is `distance` m into the ice,
/// `repeats` times (the runs are identical); the wall time reported is the median.
pub fn run_reduced(distance: f64, repeats: usize) -> Result<ReducedBenchResult, String> {
    let loaded = crate::case::load_str(REDUCED_CASE, "<bench reduced>", &[]).map_err(|e| e.to_string())?;
    let limit = 100.0 * distance / loaded.case.ship.speed;
    let mut walls = Vec::new();
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let mut sim = crate::reduced::setup::build(&loaded)?.sim;
        let (mut steps, mut iterations) = (0u64, 0usize);
        let start = Instant::now();
        while sim.travel_in_ice(&sim.state) < distance && sim.time < limit {
            sim.step().map_err(|e| e.to_string())?;
            steps += 1;
            iterations += sim.iterations;
        }
        walls.push(start.elapsed().as_secs_f64());
        last = Some((sim, steps, iterations));
    }
    walls.sort_by(f64::total_cmp);
    let wall = walls[walls.len() / 2];
    let Some((sim, steps, iterations)) = last else { return Err("no run".into()) };
    Ok(ReducedBenchResult {
        real_time_factor: sim.time / wall,
        simulated_time_s: sim.time,
        wall_time_s: wall,
        repeats: walls.len(),
        steps,
        time_step_s: sim.params.dt,
        us_per_step: 1e6 * wall / steps.max(1) as f64,
        iterations_per_step: iterations as f64 / steps.max(1) as f64,
        travel_in_ice_m: sim.travel_in_ice(&sim.state),
        broken_pieces: sim.breaks.len(),
        final_speed_m_s: sim.state.velocity[0],
    })
}
