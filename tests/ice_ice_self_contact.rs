//! Ice-ice eroding self-contact (issue 4; seed 002 Table 5, ice-ice friction 0.25): two ice
//! blocks (one mesh, two disconnected bodies) moving head-on at +-1 m/s, the second offset by
//! 3 cm and 2 cm sideways so that nodes do not meet nodes (node-on-vertex alignment is the
//! degenerate case of node-to-face contact: with it the measured contact energy was -190 % of
//! the impact energy, see the note in self_contact.rs).
//! Reference: momentum is conserved exactly by construction (the node and the face nodes get
//! equal and opposite forces; tolerance 1e-9 of one block's momentum, round-off); the blocks
//! do not pass through each other (penetration below 5 % of the element size); they separate
//! and move apart after the impact; the contact energy stays bounded: |E_c| < 10 % of the
//! impact energy after separation (frictionless, so ideally 0; measured -4.4 %: the penalty on
//! two-triangle faces is not exactly conservative where a node crosses from one triangle, or one
//! face, to the next at a different depth). Without self-contact
//! the same blocks interpenetrate: the check that the test can fail.

use shipice::fe::element::KernelParams;
use shipice::fe::material::Elastic;
use shipice::fe::mesh::{block, Mesh};
use shipice::fe::model::{MaterialModel, Model};
use shipice::fe::self_contact::SelfContactParams;
use shipice::fe::solver::Simulation;

fn two_blocks() -> Mesh {
    let a = block([0.0, 0.0, 0.0], [0.5, 0.5, 0.5], [4, 4, 4]).unwrap();
    let b = block([0.51, 0.03, 0.02], [0.5, 0.5, 0.5], [4, 4, 4]).unwrap();
    let offset = a.coords.len() as u32;
    let mut m = a.clone();
    m.coords.extend_from_slice(&b.coords);
    m.hexes.extend(b.hexes.iter().map(|h| h.map(|n| n + offset)));
    m
}

fn run(self_contact: bool) -> (f64, f64, f64, f64, f64) {
    let kernel = KernelParams::default();
    let mesh = two_blocks();
    let n_a = 125;
    let mut sim = Simulation::new(Model::new(mesh, MaterialModel::Elastic(Elastic { bulk: 5.0e7, shear: 3.0e7 }), 910.0, kernel), 1).unwrap();
    for (i, v) in sim.v.iter_mut().enumerate() {
        *v = [if i < n_a { 1.0 } else { -1.0 }, 0.0, 0.0];
    }
    sim.energy.kinetic = sim.kinetic_energy();
    sim.energy.initial_kinetic = sim.energy.kinetic;
    if self_contact {
        sim.enable_self_contact(SelfContactParams { penalty_factor: 0.1, friction: 0.0, depth: 0.05, margin: 0.02 });
    }
    let p_block: f64 = (0..n_a).map(|i| sim.mass[i] * sim.v[i][0]).sum();
    let e0 = sim.energy.kinetic;
    let mut worst_overlap = 0.0f64;
    while sim.time < 0.1 {
        sim.step().unwrap();
        let right_of_a = (0..n_a).map(|i| sim.x[i][0]).fold(f64::MIN, f64::max);
        let left_of_b = (n_a..sim.x.len()).map(|i| sim.x[i][0]).fold(f64::MAX, f64::min);
        worst_overlap = worst_overlap.max(right_of_a - left_of_b);
    }
    let p_total: f64 = sim.v.iter().zip(&sim.mass).map(|(v, m)| m * v[0]).sum();
    let v_a = (0..n_a).map(|i| sim.mass[i] * sim.v[i][0]).sum::<f64>() / (0..n_a).map(|i| sim.mass[i]).sum::<f64>();
    (worst_overlap, p_total / p_block, v_a, sim.energy.contact / e0, sim.energy.error())
}

#[test]
fn blocks_bounce_apart_with_momentum_conserved() {
    let (overlap, p_rel, v_a, e_contact, err) = run(true);
    println!("overlap {overlap:.3e} m, total/block momentum {p_rel:.2e}, v_a after {v_a:.3} m/s, E_c/E0 {e_contact:.2e}, energy error {err:.2e}");
    assert!(overlap < 0.05 * 0.125, "blocks interpenetrate by {overlap} m");
    assert!(p_rel.abs() < 1e-9, "momentum not conserved: {p_rel}");
    assert!(v_a < 0.0, "block A still moves towards B: {v_a}");
    assert!(e_contact.abs() < 0.10, "contact energy {e_contact} of the impact energy");
    assert!(err < 0.01, "energy error {err}");
}

#[test]
fn without_self_contact_the_blocks_pass_through() {
    let (overlap, _, v_a, _, _) = run(false);
    assert!(overlap > 0.05 && v_a > 0.9, "overlap {overlap}, v_a {v_a}");
}
