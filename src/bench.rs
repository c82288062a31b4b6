//! Throughput harness for `shipice bench fe` and benches/fe_step.rs: an elastic-plastic ice
//! block (seed 002 Table 3 material, viscous FB hourglass 0.1, bulk viscosity 1.5/0.06) with
//! its bottom fixed and its top driven down at 10 m/s, so that elements yield during the
//! timed steps. The figure is element-cycles per second = elements * steps / wall time.

use std::time::Instant;

use crate::fe::element::KernelParams;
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
pub fn block_model(elements: usize) -> Result<Model, MeshError> {
    let n = ((elements as f64).cbrt().round() as usize).max(1);
    let h = 0.1;
    let side = h * n as f64;
    let mut mesh = block([0.0; 3], [side; 3], [n; 3])?;
    let bottom = mesh.nodes_where(|p| p[2] < 1e-9);
    let top = mesh.nodes_where(|p| p[2] > side - 1e-9);
    mesh.node_sets.insert("bottom".into(), bottom.clone());
    mesh.node_sets.insert("top".into(), top.clone());
    let kernel = KernelParams::default();
    let top_bc = VelocityBc { name: "top".into(), nodes: top, components: [false, false, true], velocity: [0.0, 0.0, -10.0], ramp_time: 0.0 };
    Ok(Model {
        gravity: [0.0, 0.0, -9.81],
        velocity_bcs: vec![VelocityBc::fixed("bottom", bottom), top_bc],
        ..Model::new(mesh, MaterialModel::ElasticPlasticFailure(ElasticPlasticFailure::seed_002_ice()), 910.0, kernel)
    })
}

/// Times `steps` steps (after 5 warm-up steps) on `threads` threads (0 = all cores).
pub fn run_fe(elements: usize, steps: u64, threads: usize) -> Result<FeBenchResult, String> {
    let model = block_model(elements).map_err(|e| e.to_string())?;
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
