//! One brick (unit cube), every node on a prescribed velocity, driven along homogeneous
//! deformation paths through the LS-DYNA *MAT_013 (ISOTROPIC_ELASTIC_FAILURE) logic of
//! fe-algorithms.md section 1.2 (its test cases (a)-(c)) with the seed 002 ice of models.md
//! section 3 (rho 910, G 2.2 GPa, K 5.26 GPa, sigma_y 2.12 MPa, no hardening, EPF 0.35,
//! PRF -4 MPa). A linear velocity field is reproduced exactly by the uniform-gradient brick
//! (patch test), so the material point sees the prescribed rate of deformation exactly and
//! the checks are of the material update, the failure latch and the erosion bookkeeping.
//!
//! (a) Uniaxial strain compression to 2 % (1e-2 /s, 3e-6 strain per step): past yield the von
//!     Mises stress equals sigma_y within 1e-6 relative (radial return onto a flat yield
//!     surface is exact up to round-off; 1e-6 leaves room for the Jaumann rotation, which is
//!     zero here, and for round-off in sqrt(3/2 s:s)); the deviator is (1/3, 1/3, -2/3) sigma_y;
//!     the pressure equals -K ln(V/V0) of the current node positions within 1e-9 relative and
//!     grows monotonically. Before yield sigma_vm = 2G |ln(V/V0)| within 1e-4 (the deviator is
//!     integrated incrementally with the end-of-step gradient: first-order in the 3e-6 step).
//! (b) Hydrostatic tension (dilation at 1e-3 /s, 3e-7 volumetric strain per step): the element
//!     fails in the first step with p <= PRF, p there within 1 % of PRF (the step overshoots by
//!     at most K * 3 * 1e-3 * dt = 1.6 kPa, 0.04 %; 1 % is the bound); it is deleted
//!     (eroded_count 1, alive false; the solver then reports NoLiveElements, the only element
//!     being gone). With erode_failed = false it is kept, latched failed, and carries no tension
//!     afterwards: pressure and deviator exactly 0, nodal reactions below 1e-9 of the force at
//!     cut-off; compressed back below V0 it carries pressure -K ln(V/V0) again (fluid).
//! (c) Simple shear v_x = 1 /s * z: eps_p grows at about gamma/sqrt(3) and the element is eroded
//!     in the first step with eps_p >= 0.35; eps_p there within 1 % of 0.35 (per-step increment
//!     ~2e-4, 0.05 %; 1 % is the bound). The pressure stays 0 (isochoric) and
//!     sigma_vm = sigma_y while plastic.
//! (d) Elastic material, a general velocity gradient (stretch + shear + spin, up to 3 % strain)
//!     for 0.05 s and its reverse for 0.05 s, back to the start: kinetic + internal = initial
//!     kinetic + work of the supports. Asserted: sim.energy.error() < 1 % at every step while the
//!     internal energy is at least 10 % of its peak, and |imbalance| < 1 % of the peak internal
//!     energy at every step including the end (1 %: the bound; the residual is the
//!     trapezoid rules of the support work and of the stress power). error() itself cannot be
//!     held to 1 % to the end: it divides by the current energies, which return to ~0 (the
//!     hypoelastic cycle leaves 465 J of 4.7 MJ), so it reads 0.5 at the end and the default
//!     watchdog would stop the run at t = 0.098 s (switched off here; see the report).
//!     Measured: error() <= 9.7e-4 over the asserted range, |imbalance| <= 477 J = 1.0e-4 of the
//!     peak; nodes back at the start within 2e-15.
//!
//! Measured (a)-(c): (a) yield at volumetric strain 4.831e-4 (sigma_y/2G = 4.818e-4, one step
//! of 3e-6 late), |sigma_vm/sigma_y - 1| <= 2.2e-16 over 6946 plastic steps, elastic part within
//! 1.4e-6 of 2G eps, p = -K ln(V/V0) exactly, 106 MPa at 2 %; (b) failure at p = -4.0034 MPa
//! (+0.085 % of PRF; -3.9987 MPa the step before); kept: reactions <= 3.6e-14 N in tension,
//! 5.286 MPa = -K ln(V/V0) when squeezed to V/V0 = 0.999; (c) eroded at gamma = 0.6065 with
//! eps_p = 0.350006 (+0.002 %), sigma_vm = sigma_y to 4.4e-16, |p| <= 1.4e-5 Pa.

use shipice::fe::element::{HourglassForm, KernelParams};
use shipice::fe::material::{von_mises, Elastic, ElasticPlasticFailure, TensileResponse};
use shipice::fe::mesh;
use shipice::fe::model::{MaterialModel, Model, VelocityBc};
use shipice::fe::solver::{Simulation, SolverError};

const RHO: f64 = 910.0;
const G: f64 = 2.2e9;
const K: f64 = 5.26e9;
const SIGMA_Y: f64 = 2.12e6;
const EPF: f64 = 0.35;
const PRF: f64 = -4.0e6;

fn ice() -> ElasticPlasticFailure {
    ElasticPlasticFailure { bulk: K, shear: G, yield_stress: SIGMA_Y, hardening: 0.0, failure_strain: EPF, cutoff_pressure: PRF, tensile_strength: f64::INFINITY, tensile_response: TensileResponse::Fail }
}

/// One unit cube; node i gets the velocity grad . (x_i - centre), one BC per node (so that
/// `sim.reactions[i]` is the force on node i).
fn model(material: MaterialModel, grad: [[f64; 3]; 3], erode: bool) -> Model {
    let mesh = mesh::block([0.0; 3], [1.0; 3], [1, 1, 1]).unwrap();
    let bcs = mesh
        .coords
        .iter()
        .enumerate()
        .map(|(i, x)| {
            let r = [x[0] - 0.5, x[1] - 0.5, x[2] - 0.5];
            VelocityBc {
                name: format!("n{i}"),
                nodes: vec![i as u32],
                components: [true; 3],
                velocity: std::array::from_fn(|a| (0..3).map(|b| grad[a][b] * r[b]).sum()),
                ramp_time: 0.0,
            }
        })
        .collect();
    Model { velocity_bcs: bcs, ..Model::new(mesh, material, RHO, KernelParams { hourglass: HourglassForm::Viscous, hourglass_coefficient: 0.1, q_quadratic: 1.5, q_linear: 0.06, erode_failed: erode }) }
}

/// Volume of the current brick from the node positions.
fn volume(sim: &Simulation) -> f64 {
    let x: [[f64; 3]; 8] = std::array::from_fn(|k| sim.x[sim.model.mesh.hexes[0][k] as usize]);
    shipice::fe::hex8::volume_gradient(&x).1
}

#[test]
fn uniaxial_strain_compression_saturates_deviator_and_grows_pressure() {
    let rate = 1e-2;
    let grad = [[0.0; 3], [0.0; 3], [0.0, 0.0, -rate]];
    let mut sim = Simulation::new(model(MaterialModel::ElasticPlasticFailure(ice()), grad, true), 1).unwrap();
    let (mut yielded_at, mut p_last, mut worst_vm, mut worst_p, mut worst_el, mut n_plastic) = (None, 0.0, 0.0f64, 0.0f64, 0.0f64, 0);
    while volume(&sim) > 0.98 {
        sim.step().unwrap();
        let mp = sim.elements[0].mp;
        let vol = volume(&sim);
        let p_ref = -K * vol.ln();
        worst_p = worst_p.max((mp.pressure / p_ref - 1.0).abs());
        assert!(mp.pressure > p_last, "pressure must grow: {} after {p_last}", mp.pressure);
        p_last = mp.pressure;
        let vm = von_mises(&mp.deviator);
        if mp.plastic_strain > 0.0 {
            yielded_at.get_or_insert(-vol.ln());
            worst_vm = worst_vm.max((vm / SIGMA_Y - 1.0).abs());
            n_plastic += 1;
            let s = mp.deviator;
            for (i, f) in [(0, 1.0 / 3.0), (1, 1.0 / 3.0), (2, -2.0 / 3.0)] {
                assert!((s[i] - f * SIGMA_Y).abs() < 1e-6 * SIGMA_Y, "deviator {s:?}");
            }
        } else {
            worst_el = worst_el.max((vm / (2.0 * G * vol.ln().abs()) - 1.0).abs());
        }
    }
    let mp = sim.elements[0].mp;
    println!(
        "(a) yield at volumetric strain {:.4e} (ideal sigma_y/2G = {:.4e}); {n_plastic} plastic steps; worst |vm/sigma_y - 1| {worst_vm:.2e}; \
         worst elastic |vm/2G eps - 1| {worst_el:.2e}; worst |p/(-K lnV) - 1| {worst_p:.2e}; final p {:.4e} Pa, eps_p {:.4e}, steps {}",
        yielded_at.unwrap(),
        SIGMA_Y / (2.0 * G),
        mp.pressure,
        mp.plastic_strain,
        sim.steps
    );
    assert!(n_plastic > 1000);
    assert!(worst_vm < 1e-6, "von Mises off the yield surface by {worst_vm}");
    assert!(worst_el < 1e-4, "elastic deviator off 2G eps by {worst_el}");
    assert!(worst_p < 1e-9, "pressure off -K ln(V/V0) by {worst_p}");
    assert!(!mp.failed && sim.elements[0].alive);
}

/// Pulls the cube out equally on all faces until it fails; returns (sim, p at the failing step,
/// p one step before, the step's result).
fn pull_to_cutoff(erode: bool) -> (Simulation, f64, f64, Result<(), SolverError>) {
    let rate = 1e-3;
    let grad = [[rate, 0.0, 0.0], [0.0, rate, 0.0], [0.0, 0.0, rate]];
    let mut sim = Simulation::new(model(MaterialModel::ElasticPlasticFailure(ice()), grad, erode), 1).unwrap();
    let mut p_before = 0.0;
    loop {
        let result = sim.step();
        let st = &sim.elements[0];
        // The failed element reports p = max(p, 0); the pressure the step reached is that of its
        // volume, which the kernel stores before the failure check.
        let p = -K * (st.volume / st.volume0).ln();
        if st.mp.failed {
            return (sim, p, p_before, result);
        }
        result.unwrap();
        assert!((st.mp.pressure / p - 1.0).abs() < 1e-9);
        p_before = p;
        assert!(sim.steps < 100_000, "no failure");
    }
}

#[test]
fn hydrostatic_tension_fails_at_the_cutoff_pressure_and_erodes() {
    let (sim, p, p_before, result) = pull_to_cutoff(true);
    println!(
        "(b) failed at step {} with p = {p:.6e} Pa ({:+.4} % of PRF), p the step before {p_before:.6e}; eroded {} alive {}; result {result:?}",
        sim.steps,
        100.0 * (p / PRF - 1.0),
        sim.eroded_count,
        sim.elements[0].alive
    );
    assert!(p_before > PRF && p <= PRF, "failure not in the step the cut-off was reached: {p_before} -> {p}");
    assert!((p / PRF - 1.0).abs() < 0.01, "pressure at failure {p} vs {PRF}");
    assert_eq!(sim.eroded_count, 1);
    assert!(!sim.elements[0].alive);
    assert!(matches!(result, Err(SolverError::NoLiveElements { .. })), "{result:?}");
}

#[test]
fn hydrostatic_tension_without_erosion_keeps_a_fluid_that_carries_no_tension() {
    let (mut sim, p, p_before, result) = pull_to_cutoff(false);
    result.unwrap();
    assert!(p_before > PRF && p <= PRF && (p / PRF - 1.0).abs() < 0.01, "{p_before} -> {p}");
    assert_eq!(sim.eroded_count, 0);
    assert!(sim.elements[0].alive && sim.elements[0].mp.failed);
    // Force on a node at the cut-off: PRF times a quarter of a face (dV/dx of a cube corner).
    let f_scale = PRF.abs() * 0.25;
    let mut worst_reaction = 0.0f64;
    for _ in 0..500 {
        sim.step().unwrap();
        let mp = sim.elements[0].mp;
        assert_eq!(mp.pressure, 0.0);
        assert_eq!(mp.deviator, [0.0; 6]);
        for r in &sim.reactions {
            worst_reaction = worst_reaction.max(r.iter().map(|a| a.abs()).fold(0.0, f64::max));
        }
    }
    let v_tension = volume(&sim);
    // Squeeze back at 10x the rate until 0.1 % below V0: compression is carried again.
    for bc in sim.model.velocity_bcs.iter_mut() {
        bc.velocity = bc.velocity.map(|a| -10.0 * a);
    }
    while volume(&sim) > 0.999 {
        sim.step().unwrap();
    }
    let vol = volume(&sim);
    let mp = sim.elements[0].mp;
    println!(
        "(b') kept: failed {} alive {} at p = {p:.6e}; 500 more tension steps to V/V0 = {v_tension:.6}: p 0, worst nodal reaction {worst_reaction:.2e} N \
         (scale {f_scale:.1e}); squeezed to V/V0 = {vol:.6}: p = {:.4e} (-K lnV = {:.4e})",
        mp.failed,
        sim.elements[0].alive,
        mp.pressure,
        -K * vol.ln()
    );
    assert!(worst_reaction < 1e-9 * f_scale, "a failed element carried tension: reaction {worst_reaction}");
    assert!(mp.pressure > 0.0 && (mp.pressure / (-K * vol.ln()) - 1.0).abs() < 1e-9);
    assert_eq!(mp.deviator, [0.0; 6]);
}

#[test]
fn simple_shear_erodes_at_the_failure_strain() {
    let rate = 1.0;
    let grad = [[0.0, 0.0, rate], [0.0; 3], [0.0; 3]];
    let mut sim = Simulation::new(model(MaterialModel::ElasticPlasticFailure(ice()), grad, true), 1).unwrap();
    let (mut eps_before, mut worst_vm, mut worst_p) = (0.0, 0.0f64, 0.0f64);
    let result = loop {
        let result = sim.step();
        let mp = sim.elements[0].mp;
        if mp.failed {
            break result;
        }
        result.unwrap();
        if mp.plastic_strain > 0.0 {
            worst_vm = worst_vm.max((von_mises(&mp.deviator) / SIGMA_Y - 1.0).abs());
        }
        worst_p = worst_p.max(mp.pressure.abs());
        eps_before = mp.plastic_strain;
        assert!(sim.steps < 100_000, "no failure");
    };
    let eps = sim.elements[0].mp.plastic_strain;
    let gamma = sim.time * rate;
    println!(
        "(c) eroded at step {} (gamma = {gamma:.4}, gamma/sqrt3 = {:.4}) with eps_p = {eps:.6} ({:+.4} % of EPF), before {eps_before:.6}; \
         worst |vm/sigma_y - 1| {worst_vm:.1e}, max |p| {worst_p:.2e} Pa; eroded {} alive {}; {result:?}",
        sim.steps,
        gamma / 3f64.sqrt(),
        100.0 * (eps / EPF - 1.0),
        sim.eroded_count,
        sim.elements[0].alive
    );
    assert!(eps_before < EPF && eps >= EPF, "failure not in the step eps_p reached EPF: {eps_before} -> {eps}");
    assert!((eps / EPF - 1.0).abs() < 0.01, "eps_p at failure {eps}");
    assert_eq!(sim.eroded_count, 1);
    assert!(!sim.elements[0].alive);
    assert!(matches!(result, Err(SolverError::NoLiveElements { .. })), "{result:?}");
    assert!(worst_vm < 1e-6, "{worst_vm}");
    // Simple shear keeps the volume: p stays at round-off (K * 1e-15).
    assert!(worst_p < 1e-4, "{worst_p}");
}

#[test]
fn elastic_general_motion_and_back_conserves_energy() {
    let t_leg = 0.05;
    // Stretch, shear and spin: up to 3 % strain over one leg.
    let grad = [[0.4, 0.6, -0.2], [0.2, -0.3, 0.4], [0.5, 0.1, 0.2]];
    let mut sim = Simulation::new(model(MaterialModel::Elastic(Elastic { bulk: K, shear: G }), grad, true), 1).unwrap();
    // energy.error() divides by the current energies, which go back to ~0 at the end of the
    // cycle: the watchdog would stop the run there (see the report), so it is off here and
    // the balance is asserted below.
    sim.watchdog.max_energy_error = f64::INFINITY;
    let imbalance = |sim: &Simulation| {
        let e = sim.energy;
        e.kinetic + e.internal + e.hourglass + e.eroded - e.initial_kinetic - e.external_work
    };
    let (mut worst, mut worst_abs, mut peak_internal, mut last_meaningful) = (0.0f64, 0.0f64, 0.0f64, 0.0);
    for leg in 0..2 {
        let t_end = (leg + 1) as f64 * t_leg;
        while sim.time < t_end - 1e-15 {
            sim.dt = sim.dt.min(t_end - sim.time);
            sim.step().unwrap();
            peak_internal = peak_internal.max(sim.energy.internal);
            worst_abs = worst_abs.max(imbalance(&sim).abs());
            if sim.energy.internal >= 0.1 * peak_internal {
                worst = worst.max(sim.energy.error());
                last_meaningful = sim.time;
            }
        }
        if leg == 0 {
            println!("(d) at the turn: {:?}, error {:.2e}", sim.energy, sim.energy.error());
            for bc in sim.model.velocity_bcs.iter_mut() {
                bc.velocity = bc.velocity.map(|a| -a);
            }
        }
    }
    let back = sim.displacement().iter().flatten().map(|a| a.abs()).fold(0.0, f64::max);
    println!(
        "(d) back at t = {}: {:?}; error() at the end {:.2e}; worst error() while E_int >= 10 % of its peak (to t = {last_meaningful:.4}) {worst:.2e}; \
         worst |imbalance| {worst_abs:.3e} J = {:.2e} of the peak internal {peak_internal:.4e} J; max displacement {back:.1e}; steps {}",
        sim.time,
        sim.energy,
        sim.energy.error(),
        worst_abs / peak_internal,
        sim.steps
    );
    assert!(worst < 0.01, "energy error {worst}");
    assert!(worst_abs < 0.01 * peak_internal, "energy imbalance {worst_abs} J");
    assert!(back < 1e-12, "not back at the start: {back}");
}

/// (e) The optional principal-stress trigger (`tensile_strength`, LS-DYNA *MAT_ADD_EROSION
/// SIGP1; a deviation from seed 002, docs/fe-model.md): uniaxial stress in tension along a
/// direction rotated off the axes (stretch e along n = (1, 1, 1)/sqrt 3, lateral contraction
/// -nu e, so sigma = E e n n), below yield since sigma_t = 0.54 MPa < sigma_y. The element must
/// erode in the step its largest principal stress reaches sigma_t, at sigma_t within 1 % (the
/// stress grows by E * 1e-3 /s * dt, about 1 kPa = 0.2 %, per step), and not before; the same
/// path without the trigger stays elastic (the seed 002 card has no tension limit below
/// 12 MPa uniaxial, -3 PRF).
#[test]
fn uniaxial_tension_erodes_at_the_principal_stress_limit() {
    let sigma_t = 0.54e6;
    let nu = (3.0 * K - 2.0 * G) / (6.0 * K + 2.0 * G);
    let e_mod = 9.0 * K * G / (3.0 * K + G);
    let rate = 1e-3;
    let n = [1.0 / 3f64.sqrt(); 3];
    // D = rate ((1 + nu) n n - nu I): stretch along n, contraction -nu rate across it.
    let grad: [[f64; 3]; 3] = std::array::from_fn(|a| std::array::from_fn(|b| rate * ((1.0 + nu) * n[a] * n[b] - if a == b { nu } else { 0.0 })));
    for limit in [sigma_t, f64::INFINITY] {
        let mat = ElasticPlasticFailure { tensile_strength: limit, ..ice() };
        let mut sim = Simulation::new(model(MaterialModel::ElasticPlasticFailure(mat), grad, true), 1).unwrap();
        let mut sigma_before = 0.0;
        let mut at_failure = None;
        while sim.time < 1.2 * sigma_t / (e_mod * rate) {
            let result = sim.step();
            let st = &sim.elements[0];
            // sigma along n from the strain: the uniaxial stress of the path.
            let sigma = e_mod * rate * sim.time;
            if !st.alive {
                // The step in which the last element erodes ends with NoLiveElements and does
                // not advance the clock: its end is one step of dt further.
                at_failure = Some((e_mod * rate * (sim.time + sim.dt), sigma_before, result));
                break;
            }
            result.unwrap();
            let s = st.mp.deviator;
            let s1 = shipice::fe::material::largest_eigenvalue(&s) - st.mp.pressure;
            assert!((s1 / sigma - 1.0).abs() < 0.01 || sigma < 1e3, "principal stress {s1} vs uniaxial {sigma}");
            sigma_before = sigma;
        }
        match (limit.is_finite(), at_failure) {
            (true, Some((sigma, before, result))) => {
                println!("(e) eroded at sigma = {sigma:.5e} Pa ({:+.3} % of sigma_t), {before:.5e} the step before; {result:?}", 100.0 * (sigma / sigma_t - 1.0));
                assert!(before < sigma_t && (sigma / sigma_t - 1.0).abs() < 0.01, "failure at {sigma} (before {before}) vs {sigma_t}");
            }
            (false, None) => println!("(e) without the trigger: intact at sigma = {sigma_before:.4e} Pa"),
            (finite, failed) => panic!("limit finite {finite}: failure {failed:?}"),
        }
    }
}
