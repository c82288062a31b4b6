//! The ice cantilever of the breaking-load tests (`cantilever_breaking_load.rs` with the smeared
//! crack, `cantilever_discrete_crack.rs` with the discrete one): the beam of
//! `cantilever_tip_deflection.rs` in scaled units (E = 1e4, nu = 0, rho = 1, L = 10, b = h = 1,
//! N_DEPTH x N_DEPTH cubic bricks over the section, root face fixed, physical hourglass form so
//! that a brick samples its extreme fibres, mass damping at twice the first bending frequency),
//! made of the elastic-plastic ice with tensile strength sigma_f and a yield stress far above it,
//! under a tip load ramped over 5 s and held.

use shipice::fe::element::{HourglassForm, KernelParams};
use shipice::fe::material::{ElasticPlasticFailure, TensileResponse};
use shipice::fe::mesh;
use shipice::fe::model::{MaterialModel, Model, NodalLoad, VelocityBc};

pub const E: f64 = 1.0e4;
pub const L: f64 = 10.0;
pub const H: f64 = 1.0;
pub const B: f64 = 1.0;
pub const N_DEPTH: usize = 2;
pub const SIGMA_F: f64 = 1.5;
/// Brick edge a.
pub const A: f64 = H / N_DEPTH as f64;

/// Euler-Bernoulli breaking load: the root brick's centre (x = a/2, moment P (L - a/2)) reaches
/// sigma_f b h^2 / 6.
pub fn critical_load() -> f64 {
    SIGMA_F * B * H * H / (6.0 * (L - 0.5 * A))
}

/// The ice: E = 1e4, nu = 0 (K = E/3, G = E/2), tensile strength sigma_f with `tensile_response`,
/// yield, failure strain and cut-off out of reach.
pub fn ice(tensile_response: TensileResponse) -> ElasticPlasticFailure {
    ElasticPlasticFailure {
        bulk: E / 3.0,
        shear: E / 2.0,
        yield_stress: 1e3 * SIGMA_F,
        hardening: 0.0,
        failure_strain: 10.0,
        cutoff_pressure: -1e12,
        tensile_strength: SIGMA_F,
        tensile_response,
    }
}

pub fn model(load: f64, tensile_response: TensileResponse) -> Model {
    let n = [10 * N_DEPTH, N_DEPTH, N_DEPTH];
    let mesh = mesh::block([0.0; 3], [L, B, H], n).unwrap();
    let root = mesh.nodes_where(|p| p[0] < 1e-9);
    let tip = mesh.nodes_where(|p| (p[0] - L).abs() < 1e-9);
    let per_node = load / tip.len() as f64;
    let omega1 = 1.875f64.powi(2) * (E * B * H.powi(3) / 12.0 / (B * H * L.powi(4))).sqrt();
    Model {
        mesh,
        material: MaterialModel::ElasticPlasticFailure(ice(tensile_response)),
        density: 1.0,
        kernel: KernelParams { hourglass: HourglassForm::Physical, hourglass_coefficient: 0.1, q_quadratic: 1.5, q_linear: 0.06, erode_failed: true },
        time_step_scale: 0.9,
        time_step_growth: shipice::fe::model::TIME_STEP_GROWTH,
        thickness_inertia: 1.0,
        gravity: [0.0; 3],
        water: None,
        velocity_bcs: vec![VelocityBc::fixed("root", root)],
        loads: vec![NodalLoad { name: "tip".into(), nodes: tip, force_per_node: [0.0, 0.0, -per_node], ramp_time: 5.0 }],
        mass_damping: 2.0 * omega1,
        initial_velocity: [0.0; 3],
    }
}
