//! A rigid hull imported from STL (meshes/uikku.stl, the parametric MT Uikku of
//! meshes/uikku.toml) as a contact body: towed at 1 m/s into an ice block floating just ahead of
//! the stem at the waterline, the bow meets the ice when the gap closes (0.05 s, within one hundredth of a second), the ice
//! resists (the longitudinal force on the hull points aft) and pushes the block ahead
//! (momentum conservation: the block's forward momentum equals the impulse the hull delivered,
//! within 2 %, the trapezoid-vs-central-difference timing of the impulse sum).

use shipice::fe::contact::{Friction, PenaltyStiffness, RigidContact};
use shipice::fe::element::KernelParams;
use shipice::fe::material::Elastic;
use shipice::fe::mesh::block;
use shipice::fe::model::{MaterialModel, Model};
use shipice::fe::rigid::RigidBody;
use shipice::fe::solver::Simulation;

#[test]
fn towed_hull_meets_and_pushes_an_ice_block() {
    let hull = shipice::hull::import(std::path::Path::new("meshes/uikku.stl")).expect("the committed Uikku mesh loads");
    let (draught, stem_x) = (9.5, 150.0);
    // Ice block 2 x 2 x 1 m with its top at the waterline, 0.05 m ahead of the stem there (the
    // raked stem lies further aft below the waterline and further forward above it).
    let mesh = block([stem_x + 0.05, -1.0, draught - 1.0], [2.0, 2.0, 1.0], [4, 4, 2]).unwrap();
    let kernel = KernelParams::default();
    let model = Model::new(mesh, MaterialModel::Elastic(Elastic { bulk: 5.26e7, shear: 2.2e7 }), 910.0, kernel);
    let mut sim = Simulation::new(model, 1).unwrap();
    let mut body = RigidBody::from_surface("hull", &hull, [0.0; 3]).unwrap();
    body.velocity = [1.0, 0.0, 0.0];
    let contact = RigidContact { body: 0, stiffness: PenaltyStiffness::Mass(0.1), friction: Friction::coulomb(0.1), search_depth: 0.25 };
    sim.add_rigid_body(body, contact);
    let (mut impulse, mut f_prev, mut first_contact) = (0.0, 0.0, None);
    while sim.time < 0.3 {
        let dt = sim.dt;
        sim.step().unwrap();
        let fx = sim.rigid_bodies[0].force[0];
        impulse -= 0.5 * dt * (fx + f_prev);
        f_prev = fx;
        if first_contact.is_none() && sim.contact_nodes_in_contact[0] > 0 {
            first_contact = Some(sim.time);
        }
        assert!(fx <= 1e-6, "the ice pulled the hull forward: {fx}");
    }
    let t_contact = first_contact.expect("the bow never met the ice");
    assert!(t_contact <= 0.05 + 0.01, "first contact at {t_contact} s for a 0.05 m gap at 1 m/s");
    assert!(t_contact >= 0.05 - 0.01, "contact at {t_contact} s before the gap was closed");
    let momentum: f64 = sim.v.iter().zip(&sim.mass).map(|(v, m)| m * v[0]).sum();
    assert!(momentum > 0.0, "the block was not pushed");
    assert!((momentum - impulse).abs() < 0.02 * impulse, "block momentum {momentum} vs hull impulse {impulse}");
}
