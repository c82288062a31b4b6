//! A symmetric bow on a symmetric block: the MT Uikku hull (meshes/uikku.stl) towed at 1 m/s
//! into an ice block centred on its path, with a line of nodes on the centreline y = 0 that
//! the stem line meets first. Inside the stem's wedge the closest hull face jumps from one
//! flank to the other on the bisector; pushing a node out through one of them gives a lateral
//! force of 1 / tan(entrance angle) times the longitudinal one, the side picked by
//! round-off (validation/uikku_level_ice/README.md, session 29). The contact blends the
//! flanks' normals near a convex edge (`fe::contact`, EDGE_BLEND), so the lateral force on
//! the hull must stay a small fraction of the longitudinal force.
//! Reference: the mirror symmetry of hull and block, Fy = 0. Tolerance: 2 % of the largest
//! resistance over the run (measured: 1.4e-8 N against 10.3 kN; without the blending 10.0 kN
//! against 3.8 kN, 2.6 = 1 / tan(21 deg) times the resistance, and the test fails).

use shipice::fe::contact::{Friction, PenaltyStiffness, RigidContact};
use shipice::fe::element::KernelParams;
use shipice::fe::material::Elastic;
use shipice::fe::mesh::block;
use shipice::fe::model::{MaterialModel, Model};
use shipice::fe::rigid::RigidBody;
use shipice::fe::solver::Simulation;

#[test]
fn stem_on_a_node_line_pushes_the_hull_straight_back() {
    let hull = shipice::hull::import(std::path::Path::new("meshes/uikku.stl")).expect("the committed Uikku mesh loads");
    let (draught, stem_x) = (9.5, 150.0);
    // 2 x 2 x 1 m, top at the waterline, 0.05 m ahead of the stem there; 4 divisions across
    // put a node line on y = 0.
    let mesh = block([stem_x + 0.05, -1.0, draught - 1.0], [2.0, 2.0, 1.0], [4, 4, 2]).unwrap();
    assert!(mesh.coords.iter().any(|p| p[1] == 0.0));
    let model = Model::new(mesh, MaterialModel::Elastic(Elastic { bulk: 5.26e7, shear: 2.2e7 }), 910.0, KernelParams::default());
    let mut sim = Simulation::new(model, 1).unwrap();
    let mut body = RigidBody::from_surface("hull", &hull, [0.0; 3]).unwrap();
    body.velocity = [1.0, 0.0, 0.0];
    sim.add_rigid_body(body, RigidContact { body: 0, stiffness: PenaltyStiffness::Mass(0.1), friction: Friction::coulomb(0.0), search_depth: 0.25 });
    let (mut fx_max, mut fy_max) = (0.0f64, 0.0f64);
    while sim.time < 0.3 {
        sim.step().unwrap();
        let f = sim.rigid_bodies[0].force;
        fx_max = fx_max.max(-f[0]);
        fy_max = fy_max.max(f[1].abs());
    }
    eprintln!("max resistance {fx_max:.1} N, max |Fy| {fy_max:.3e} N");
    assert!(fx_max > 0.0, "the bow never met the block");
    assert!(fy_max < 0.02 * fx_max, "lateral force {fy_max} N against {fx_max} N of resistance");
}
