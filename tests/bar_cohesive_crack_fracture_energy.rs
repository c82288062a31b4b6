//! A bar pulled apart through a discrete crack with a cohesive law (`fe::cohesive`,
//! `ice.fracture_energy`): breaking it costs the fracture energy of its section.
//!
//! Set-up: two cubic bricks in a row (scaled units a = 1, rho = 1, the cantilever tests' ice:
//! E = 1e4, nu = 0, tensile strength sigma_f = 1.5, yield far above), physical hourglass form, self-contact on (it runs
//! the crack faces' corner springs), the end faces x = 0 and x = 2 pulled apart at 2e-3 each,
//! ramped in over 0.2 s, for 8 s. The stress is uniform, so the only face with a brick across
//! along the tension, x = 1, opens when sigma_xx reaches sigma_f, and its four nodes split.
//!
//! References (fracture mechanics of the fictitious crack, Hillerborg et al. 1976):
//! - the energy dissipated in the crack once it has opened past its final opening is
//!   G_f A, A = 1 the section: the law's state sums to it to 1e-6 (each corner's law takes the
//!   face's current area, which the bar's vibration after the release moves by ~1e-7), and the
//!   work the corner forces did on the ice (the contact energy: nothing else touches) equals
//!   it to 1 % (central-difference work of forces that rise within a few steps; measured
//!   0.03 %);
//! - once broken the halves move with their ends: the reaction is zero at the end of the run
//!   (below 1e-3 sigma_f A, their rigid motion at constant speed);
//! - without fracture energy the same crack takes no work (contact energy below 1e-3 G_f A).

// The cantilever tests' ice (E = 1e4, nu = 0, sigma_f = 1.5, yield out of reach).
#[path = "common/cantilever.rs"]
#[allow(dead_code)]
mod cantilever;

use cantilever::SIGMA_F;
use shipice::fe::cohesive::CohesiveLaw;
use shipice::fe::element::{HourglassForm, KernelParams};
use shipice::fe::material::TensileResponse;
use shipice::fe::mesh;
use shipice::fe::model::{MaterialModel, Model, VelocityBc};
use shipice::fe::self_contact::SelfContactParams;
use shipice::fe::solver::Simulation;

const G_F: f64 = 0.01;
const SPEED: f64 = 2e-3;

struct Outcome {
    fracture_energy: f64,
    contact_energy: f64,
    final_reaction: f64,
    energy_error: f64,
    split_nodes: usize,
}

fn pull(fracture_energy: f64) -> Outcome {
    let mesh = mesh::block([0.0; 3], [2.0, 1.0, 1.0], [2, 1, 1]).unwrap();
    let left = mesh.nodes_where(|p| p[0] < 1e-9);
    let right = mesh.nodes_where(|p| p[0] > 2.0 - 1e-9);
    let ice = cantilever::ice(TensileResponse::Separate);
    let kernel = KernelParams { hourglass: HourglassForm::Physical, hourglass_coefficient: 0.1, q_quadratic: 1.5, q_linear: 0.06, erode_failed: true };
    let mut model = Model::new(mesh, MaterialModel::ElasticPlasticFailure(ice), 1.0, kernel);
    let end = |name: &str, nodes: Vec<u32>, v: f64| VelocityBc { name: name.into(), nodes, components: [true, false, false], velocity: [v, 0.0, 0.0], ramp_time: 0.2 };
    model.velocity_bcs = vec![end("left", left, -SPEED), end("right", right, SPEED)];
    let mut sim = Simulation::new(model, 1).unwrap();
    sim.enable_self_contact(SelfContactParams { penalty_factor: 0.1, friction: 0.25, depth: 0.5, margin: 0.25 });
    sim.crack_cohesion = (fracture_energy > 0.0).then_some(CohesiveLaw { strength: SIGMA_F, fracture_energy });
    while sim.time < 8.0 {
        sim.step().unwrap();
    }
    Outcome {
        fracture_energy: sim.separation.fracture_energy(),
        contact_energy: sim.energy.contact,
        final_reaction: sim.reactions[1][0],
        energy_error: sim.energy.error(),
        split_nodes: sim.separation.parents.len(),
    }
}

#[test]
fn breaking_a_bar_costs_the_fracture_energy_of_its_section() {
    let with = pull(G_F);
    let strength = SIGMA_F * 1.0;
    println!(
        "G_f A = {G_F}: dissipated {:.9e}, contact energy {:.6e}, final reaction {:.2e}, energy error {:.2e}",
        with.fracture_energy, with.contact_energy, with.final_reaction, with.energy_error
    );
    assert_eq!(with.split_nodes, 4);
    assert!((with.fracture_energy / G_F - 1.0).abs() < 1e-6, "dissipated {}", with.fracture_energy);
    assert!((with.contact_energy / G_F - 1.0).abs() < 0.01, "work of the crack forces {}", with.contact_energy);
    assert!(with.final_reaction.abs() < 1e-3 * strength, "final reaction {}", with.final_reaction);
    let without = pull(0.0);
    println!("no fracture energy: contact energy {:.3e}, split nodes {}", without.contact_energy, without.split_nodes);
    assert_eq!(without.split_nodes, 4);
    assert!(without.contact_energy.abs() < 1e-3 * G_F, "contact energy {}", without.contact_energy);
}
