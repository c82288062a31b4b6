//! The floating ice of the bending-fracture tests (`floating_strip_edge_breaking.rs`,
//! `floating_plate_point_load_crack.rs`): the plate of `hertz_floating_plate.rs` in SI units,
//! h = 1 m, rho_i 910, rho_w 1000, g 9.81, nu 0.3, and E chosen so that its characteristic
//! length l = (D / k)^(1/4) is 8 h (k = rho_w g, the buoyancy foundation); physical hourglass
//! form so that a brick samples its extreme fibres; elastic-plastic ice with the discrete crack.

use shipice::fe::element::{HourglassForm, KernelParams};
use shipice::fe::material::{ElasticPlasticFailure, TensileResponse};
use shipice::fe::mesh::Mesh;
use shipice::fe::model::{MaterialModel, Model, NodalLoad, VelocityBc};
use shipice::fe::water::Water;

pub const RHO_W: f64 = 1000.0;
pub const RHO_I: f64 = 910.0;
pub const GRAV: f64 = 9.81;
pub const NU: f64 = 0.3;
pub const H: f64 = 1.0;
pub const L_OVER_H: f64 = 8.0;

/// Characteristic length l (m).
pub fn l() -> f64 {
    L_OVER_H * H
}
/// Winkler modulus of the buoyancy foundation, k = rho_w g.
pub fn k() -> f64 {
    RHO_W * GRAV
}
/// Flexural rigidity D = k l^4.
pub fn d() -> f64 {
    k() * l().powi(4)
}
/// Young's modulus for that rigidity, E = 12 (1 - nu^2) D / h^3.
pub fn young() -> f64 {
    12.0 * (1.0 - NU * NU) * d() / H.powi(3)
}

/// Physical hourglass form (each brick's own bending, sampled at its corners), default bulk
/// viscosity.
pub const PHYSICAL_KERNEL: KernelParams = KernelParams { hourglass: HourglassForm::Physical, hourglass_coefficient: 0.1, q_quadratic: 1.5, q_linear: 0.06, erode_failed: true };

/// Elastic-plastic ice of Young's modulus `e` (nu = NU) with the discrete crack at
/// `tensile_strength`, yielding at `yield_stress`, no failure strain or cut-off in reach.
pub fn cracking_ice(e: f64, yield_stress: f64, tensile_strength: f64) -> ElasticPlasticFailure {
    ElasticPlasticFailure {
        bulk: e / (3.0 * (1.0 - 2.0 * NU)),
        shear: e / (2.0 * (1.0 + NU)),
        yield_stress,
        hardening: 0.0,
        failure_strain: 10.0,
        cutoff_pressure: -1e12,
        tensile_strength,
        tensile_response: TensileResponse::Separate,
    }
}

/// The ice on `mesh` floating on the buoyancy water under gravity, cracking at `sigma_f` and
/// yielding at 1e3 sigma_f, with the supports and loads given and mass damping 2 omega0,
/// omega0 = sqrt(k / (rho_i h)) the lowest mode of a plate on a Winkler base
/// (`hertz_floating_plate.rs`).
pub fn floating_model(mesh: Mesh, sigma_f: f64, velocity_bcs: Vec<VelocityBc>, loads: Vec<NodalLoad>) -> Model {
    Model {
        mesh,
        material: MaterialModel::ElasticPlasticFailure(cracking_ice(young(), 1e3 * sigma_f, sigma_f)),
        density: RHO_I,
        kernel: PHYSICAL_KERNEL,
        time_step_scale: 0.9,
        time_step_growth: shipice::fe::model::TIME_STEP_GROWTH,
        thickness_inertia: 1.0,
        gravity: [0.0, 0.0, -GRAV],
        water: Some(Water { density: RHO_W, level: 0.0, gravity: GRAV, drag_coefficient: 0.0 }),
        velocity_bcs,
        loads,
        mass_damping: 2.0 * (k() / (RHO_I * H)).sqrt(),
        initial_velocity: [0.0; 3],
    }
}
