//! Builds an FE model from a case file.
//!
//! `plate_bending` (the embedded default case): a floating ice plate `fe.plate.length` x
//! `fe.plate.width` x `ice.thickness`, at its floating draught rho_i h / rho_w, clamped at
//! x = 0 (`clamp_root`), and pushed down at `push_speed` over the last `push_length` of its
//! top surface: a bow pressing on a cantilevered ice edge. Gravity and the buoyancy foundation
//! act; the ice is the seed 002 Table 3 material unless the case says otherwise.
//! `block`: the same ice body without water, its bottom fixed and its whole top pressed down at
//! `push_speed` (uniaxial compression between rigid platens: yield, crushing and erosion).
//! `cone`: the cone-indentation check of seed 002 section 2: an ice cone (`fe.cone`, voxel
//! mesh of `fe.element_size` cubes with their diagonal on the cone axis, base nodes fixed) crushed by a rigid square plate that
//! starts `gap` above the tip and moves down the axis at `speed`, with eroding penalty contact
//! (`fe.contact`). No water.

use crate::case::{Case, Erosion, HourglassForm as CaseHourglass, MaterialModel as CaseMaterial, PenaltyForm, Scenario};
use crate::fe::contact::{Friction, PenaltyStiffness, RigidContact};
use crate::fe::element::{HourglassForm, KernelParams};
use crate::fe::material::{Elastic, ElasticPlasticFailure};
use crate::fe::mesh::{block, voxel_cone, Mesh, MeshError, VoxelGrid};
use crate::fe::rigid::RigidBody;
use crate::fe::self_contact::SelfContactParams;
use crate::fe::model::{MaterialModel, Model, VelocityBc};
use crate::fe::water::Water;

/// Time over which the prescribed push speed ramps up from rest, s.
pub const PUSH_RAMP_TIME: f64 = 0.02;

pub fn material(case: &Case) -> MaterialModel {
    let m = &case.fe.material;
    match m.model {
        CaseMaterial::Elastic => MaterialModel::Elastic(Elastic { bulk: m.bulk_modulus, shear: m.shear_modulus }),
        CaseMaterial::ElasticPlasticFailure => MaterialModel::ElasticPlasticFailure(ElasticPlasticFailure {
            bulk: m.bulk_modulus,
            shear: m.shear_modulus,
            yield_stress: m.yield_stress,
            hardening: m.hardening_modulus,
            failure_strain: m.failure_strain,
            cutoff_pressure: m.cutoff_pressure,
        }),
    }
}

pub fn kernel(case: &Case) -> KernelParams {
    let fe = &case.fe;
    KernelParams {
        hourglass: match fe.hourglass.form {
            CaseHourglass::Viscous => HourglassForm::Viscous,
            CaseHourglass::Stiffness => HourglassForm::Stiffness,
            CaseHourglass::Physical => HourglassForm::Physical,
        },
        hourglass_coefficient: fe.hourglass.coefficient,
        q_quadratic: fe.bulk_viscosity.quadratic,
        q_linear: fe.bulk_viscosity.linear,
        erode_failed: fe.erosion == Erosion::Erode,
    }
}

fn divisions(length: f64, element_size: f64) -> usize {
    ((length / element_size).round() as usize).max(1)
}

/// A model with the rigid bodies it is in contact with.
pub struct Setup {
    pub model: Model,
    pub bodies: Vec<(RigidBody, RigidContact)>,
}

pub fn build(case: &Case) -> Result<Setup, MeshError> {
    match case.fe.scenario {
        Scenario::PlateBending | Scenario::Block => Ok(Setup { model: plate_or_block(case)?, bodies: Vec::new() }),
        Scenario::Cone => cone(case),
    }
}

/// The contact interface of the case (`fe.contact`; friction defaults to `ice.friction`).
pub fn contact(case: &Case, search_depth: f64) -> RigidContact {
    let c = &case.fe.contact;
    let stat = c.static_friction.unwrap_or(case.ice.friction);
    RigidContact {
        body: 0,
        stiffness: match c.stiffness {
            PenaltyForm::Mass => PenaltyStiffness::Mass(c.penalty_factor),
            PenaltyForm::Geometric => PenaltyStiffness::Geometric(c.penalty_factor),
        },
        friction: Friction { static_coefficient: stat, dynamic_coefficient: c.dynamic_friction.unwrap_or(stat), decay: c.decay },
        search_depth,
    }
}

/// Ice-ice self-contact settings: search depth half an element (a node is never taken to
/// penetrate the far side of the ice it sits on), Verlet margin a quarter element.
pub fn self_contact(case: &Case) -> SelfContactParams {
    let h = case.fe.element_size.min(case.ice.thickness / case.fe.layers as f64);
    SelfContactParams {
        penalty_factor: case.fe.contact.penalty_factor,
        friction: case.fe.contact.self_friction,
        depth: 0.5 * h,
        margin: 0.25 * h,
    }
}

fn cone(case: &Case) -> Result<Setup, MeshError> {
    let (cone, h) = (&case.fe.cone, case.fe.element_size);
    let mesh = voxel_cone(cone.radius, cone.height, h, VoxelGrid::DiagonalUp)?;
    let tip = mesh.coords.iter().map(|p| p[2]).fold(f64::NEG_INFINITY, f64::max);
    let base = mesh.node_sets.get("base").cloned().unwrap_or_default();
    let mut model = ice_model(case, mesh);
    model.velocity_bcs.push(VelocityBc::fixed("base", base));
    // The plate is a box two elements thick: deeper than the contact search depth (one
    // element), so a node inside it is always found on the side it entered.
    let half_thickness = 2.0 * h;
    let half = 0.5 * cone.plate_size;
    let mut plate = RigidBody::cuboid("plate", [0.0, 0.0, tip + cone.gap + half_thickness], [half, half, half_thickness])
        .map_err(|e| MeshError(e.to_string()))?;
    plate.velocity = [0.0, 0.0, -cone.speed];
    Ok(Setup { model, bodies: vec![(plate, contact(case, h))] })
}
fn plate_or_block(case: &Case) -> Result<Model, MeshError> {
    let plate = &case.fe.plate;
    let h = case.ice.thickness;
    let rho_i = case.ice_density_fe();
    let floating = case.fe.scenario == Scenario::PlateBending;
    let z_bottom = if floating { case.water.level - rho_i / case.water.density * h } else { 0.0 };
    let n = [
        divisions(plate.length, case.fe.element_size),
        divisions(plate.width, case.fe.element_size),
        case.fe.layers,
    ];
    let mut mesh = block([0.0, -0.5 * plate.width, z_bottom], [plate.length, plate.width, h], n)?;
    let tol = 1e-6 * case.fe.element_size;
    let top = z_bottom + h;
    let mut velocity_bcs = Vec::new();
    let pushed = if floating {
        let start = plate.length - plate.push_length;
        mesh.nodes_where(|p| (p[2] - top).abs() < tol && p[0] >= start - tol)
    } else {
        mesh.nodes_where(|p| (p[2] - top).abs() < tol)
    };
    let supported = if floating {
        if plate.clamp_root { mesh.nodes_where(|p| p[0].abs() < tol) } else { Vec::new() }
    } else {
        mesh.nodes_where(|p| (p[2] - z_bottom).abs() < tol)
    };
    if !supported.is_empty() {
        mesh.node_sets.insert("support".into(), supported.clone());
        velocity_bcs.push(VelocityBc::fixed("support", supported));
    }
    mesh.node_sets.insert("pushed".into(), pushed.clone());
    velocity_bcs.push(VelocityBc {
        name: "pushed".into(),
        nodes: pushed,
        components: [false, false, true],
        velocity: [0.0, 0.0, -plate.push_speed],
        ramp_time: PUSH_RAMP_TIME,
    });
    Ok(Model {
        water: floating.then_some(Water {
            density: case.water.density,
            level: case.water.level,
            gravity: case.run.gravity,
            drag_coefficient: case.water.drag_coefficient,
        }),
        velocity_bcs,
        ..ice_model(case, mesh)
    })
}

/// An ice body of the case's material and kernel settings, with gravity and nothing else.
fn ice_model(case: &Case, mesh: Mesh) -> Model {
    Model {
        time_step_scale: case.fe.time_step_scale,
        gravity: [0.0, 0.0, -case.run.gravity],
        ..Model::new(mesh, material(case), case.ice_density_fe(), kernel(case))
    }
}
