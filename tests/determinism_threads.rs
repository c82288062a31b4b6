//! Bit-identical results for any thread count (solver.rs design: every element writes its own
//! force buffer, nodes sum their elements in element order, reductions are min / ordered; the
//! same rule as OpenRadioss's "Parith/ON", fe-algorithms.md section 2.6).
//!
//! Set-up: a 10 x 10 x 4 block of 0.1 m bricks of the seed 002 ice (MAT_013: rho 910,
//! G 2.2 GPa, K 5.26 GPa, sigma_y 2.12 MPa, EPF 0.35, PRF -4 MPa, erosion on), bottom fixed,
//! the top nodes over the central 0.4 m x 0.4 m driven down at 10 m/s (ramped over 0.1 ms),
//! gravity on, stiffness hourglass (its stored resultants are state too). 400 elements are two
//! chunks of the element loop, so 2 and 3 threads really split the work; the same on a
//! 32 x 32 x 4 block (4096 elements, 5445 nodes: the node passes, in chunks of 4096 nodes, are
//! split too). 300 steps (7.2 ms): every element of the small block has yielded and 56 have
//! eroded (1192 of 4096 in the large one; yielding in > 10 and erosion in > 0 elements are
//! asserted), with 1, 2 and 3 threads (3 on a 2-core machine also tests over-subscription).
//! Run time 1.5 s for the six runs. The small block again with the thickness stretch's inertia
//! raised 8 times (`fe::thickness_inertia`, whose edge groups are solved in chunks of groups and
//! whose kinetic energy is summed in fixed chunks): here the groups are the block's columns.
//! The large block with that inertia under the physical hourglass form, whose intact bricks go
//! four at a time through `fe::element_lanes` and the yielded or failed ones one by one.
//!
//! Reference: the 1-thread run. Tolerance: none. Positions, velocities, accelerations, time,
//! dt, energies, reactions and every field of every element state are compared with
//! f64::to_bits (so -0.0 vs 0.0 or a different NaN would also fail).

use shipice::fe::element::{ElementState, HourglassForm, KernelParams};
use shipice::fe::material::ElasticPlasticFailure;
use shipice::fe::mesh;
use shipice::fe::model::{MaterialModel, Model, VelocityBc};
use shipice::fe::solver::Simulation;

const STEPS: usize = 300;

/// An n x n x 4 block of 0.1 m bricks, punched over its central 40 % x 40 %, with the factor
/// `thickness_inertia` on the bricks' zeta stretch and the hourglass form `hourglass`.
fn model(n: usize, thickness_inertia: f64, hourglass: HourglassForm) -> Model {
    let w = 0.1 * n as f64;
    let mesh = mesh::block([0.0; 3], [w, w, 0.4], [n, n, 4]).unwrap();
    let bottom = mesh.nodes_where(|p| p[2] < 1e-9);
    let inside = |a: f64| (0.3 * w - 1e-9..=0.7 * w + 1e-9).contains(&a);
    let punch = mesh.nodes_where(|p| (p[2] - 0.4).abs() < 1e-9 && inside(p[0]) && inside(p[1]));
    Model {
        mesh,
        material: MaterialModel::ElasticPlasticFailure(ElasticPlasticFailure::seed_002_ice()),
        density: 910.0,
        kernel: KernelParams { hourglass, hourglass_coefficient: 0.1, q_quadratic: 1.5, q_linear: 0.06, erode_failed: true },
        time_step_scale: 0.9,
        time_step_growth: shipice::fe::model::TIME_STEP_GROWTH,
        thickness_inertia,
        gravity: [0.0, 0.0, -9.81],
        water: None,
        velocity_bcs: vec![
            VelocityBc::fixed("bottom", bottom),
            VelocityBc { name: "punch".into(), nodes: punch, components: [true; 3], velocity: [0.0, 0.0, -10.0], ramp_time: 1e-4 },
        ],
        loads: vec![],
        mass_damping: 0.0,
        initial_velocity: [0.0; 3],
    }
}

fn run(n: usize, threads: usize, thickness_inertia: f64, hourglass: HourglassForm) -> Simulation {
    let mut sim = Simulation::new(model(n, thickness_inertia, hourglass), threads).unwrap();
    // Erosion removes energy from the balance by design; the watchdog is not under test.
    sim.watchdog.max_energy_error = f64::INFINITY;
    for _ in 0..STEPS {
        sim.step().unwrap();
    }
    sim
}

fn bits3(v: &[[f64; 3]]) -> Vec<[u64; 3]> {
    v.iter().map(|a| a.map(f64::to_bits)).collect()
}

fn state_bits(e: &ElementState) -> Vec<u64> {
    let mut b: Vec<u64> = e.mp.deviator.iter().map(|a| a.to_bits()).collect();
    b.extend([e.mp.pressure, e.mp.plastic_strain, e.volume, e.volume0, e.mass, e.viscous_pressure, e.internal_energy, e.hourglass_energy].map(f64::to_bits));
    b.extend(e.hourglass_force.iter().flatten().map(|a| a.to_bits()));
    b.extend([e.mp.failed as u64, e.alive as u64]);
    b
}

#[test]
fn one_two_and_three_threads_give_bit_identical_states() {
    // 10 x 10 x 4: 400 elements, two element chunks. 32 x 32 x 4: 4096 elements and 5445 nodes,
    // so the node passes (chunks of 4096 nodes) are split as well.
    for n in [10, 32] {
        compare(n, 1.0, HourglassForm::Stiffness);
    }
    compare(10, 8.0, HourglassForm::Stiffness);
    // The physical form: intact bricks four at a time (`fe::element_lanes`), the rest one by one.
    compare(32, 8.0, HourglassForm::Physical);
}

fn compare(n: usize, thickness_inertia: f64, hourglass: HourglassForm) {
    let t0 = std::time::Instant::now();
    let reference = run(n, 1, thickness_inertia, hourglass);
    let yielded = reference.elements.iter().filter(|e| e.mp.plastic_strain > 0.0).count();
    println!(
        "{n} x {n} x 4, thickness inertia {thickness_inertia}, {hourglass:?}, 1 thread: t = {:.4e} s, {} steps, {yielded} elements yielded, {} eroded, energy {:?} ({:.2} s)",
        reference.time,
        reference.steps,
        reference.eroded_count,
        reference.energy,
        t0.elapsed().as_secs_f64()
    );
    assert!(yielded > 10, "the block must yield: {yielded}");
    assert!(reference.eroded_count > 0, "the block must erode");
    for threads in [2, 3] {
        let sim = run(n, threads, thickness_inertia, hourglass);
        assert_eq!(sim.steps, reference.steps);
        assert_eq!(sim.time.to_bits(), reference.time.to_bits(), "{threads} threads: time");
        assert_eq!(sim.dt.to_bits(), reference.dt.to_bits(), "{threads} threads: dt");
        assert_eq!(sim.eroded_count, reference.eroded_count, "{threads} threads: eroded");
        assert!(bits3(&sim.x) == bits3(&reference.x), "{threads} threads: positions differ");
        assert!(bits3(&sim.v) == bits3(&reference.v), "{threads} threads: velocities differ");
        assert!(bits3(&sim.a) == bits3(&reference.a), "{threads} threads: accelerations differ");
        assert!(bits3(&sim.reactions) == bits3(&reference.reactions), "{threads} threads: reactions differ");
        for (e, (a, b)) in sim.elements.iter().zip(&reference.elements).enumerate() {
            assert!(state_bits(a) == state_bits(b), "{threads} threads: element {e} state differs: {a:?} vs {b:?}");
        }
        let (ea, eb) = (sim.energy, reference.energy);
        for (a, b) in [
            (ea.kinetic, eb.kinetic),
            (ea.internal, eb.internal),
            (ea.hourglass, eb.hourglass),
            (ea.eroded, eb.eroded),
            (ea.contact, eb.contact),
            (ea.external_work, eb.external_work),
        ] {
            assert_eq!(a.to_bits(), b.to_bits(), "{threads} threads: energies {ea:?} vs {eb:?}");
        }
        println!("{n} x {n} x 4, {threads} threads: bit-identical");
    }
    println!("total {:.2} s", t0.elapsed().as_secs_f64());
}
