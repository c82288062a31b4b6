//! 1-D strain (uniaxial strain) wave in a laterally constrained bar of bricks
//! (models.md section 3 "1-D strain wave"; fe-algorithms.md section 4.2).
//!
//! Set-up: 200 x 1 x 1 bricks of 1 m along x (length 200 m), y and z velocity held at zero on
//! every node (1-D strain), the x = 0 face driven at v0 from t = 0 (VelocityBc, no ramp), the
//! far end free. Seed 002 ice: rho 910, G 2.2e9, K 5.26e9 (nu = 0.3165), so
//! c = sqrt((K + 4G/3)/rho) = 3000.6 m/s. Bulk viscosity at the LS-DYNA defaults 1.5 / 0.06.
//!
//! References (exact for the continuum):
//! * elastic: a stress step sigma_xx = -rho c v0 runs at c. The front speed is measured from the
//!   arrival (velocity first reaching v0/2, linearly interpolated between steps) at x = 40 m and
//!   x = 140 m: within 1 %. A central-difference lumped-mass bar at Courant number 0.9 carries
//!   the mid-height of a step front at c up to a dispersive spread of a few elements that is the
//!   same at both stations, so 1 % (0.33 ms of the 33 ms transit, about one step) is a check of
//!   the wave speed, not of the smearing. The plateau behind the front (every element from
//!   x = 10 m to 30 m behind the front) is within 3 % of rho c v0: the 1-D lattice rings behind a
//!   step (Gibbs-like overshoot decaying slowly behind the front); the linear bulk viscosity
//!   0.06 damps it, and 3 % is the bound for the residual ringing, 2 % being the
//!   customary one quoted in fe-algorithms.md 4.2 for a smoothed plateau.
//! * energy balance (kinetic + internal + hourglass = external work of the driven face) within
//!   1 % at the end of the elastic run (the bulk viscosity work is counted in the internal
//!   energy, so the balance is exact up to time-integration error).
//! * elastic-plastic (MAT_013, sigma_y 2.12 MPa, no hardening, failure strain 10 so nothing
//!   fails, cut-off -1e12): at v0 = 10 m/s (rho c v0 = 27.3 MPa, far above the Hugoniot elastic
//!   limit) an elastic precursor of amplitude sigma_HEL = sigma_y (1 - nu)/(1 - 2 nu) = 3.948 MPa
//!   (exactly sigma_y (K + 4G/3)/(2G) for von Mises in uniaxial strain) runs at c ahead of the
//!   plastic front, which runs at the bulk speed sqrt(K/rho) = 2404 m/s (perfect plasticity: the
//!   deviator is frozen at -2/3 sigma_y in x, so the tangent modulus is K). Checked: precursor
//!   amplitude (mean of the elements on the precursor shelf, from 12 m ahead of cp t to 6 m
//!   behind c t, clear of the dispersive spread of both fronts; each element also within 3 %)
//!   within 3 % (same ringing argument as above), the shelf elastic (eps_p < 1 % of that behind
//!   the plastic front: it sits at the yield point, the front's overshoot may touch it), precursor speed within 1 % of c (same as elastic), the
//!   plastic front behind it. The plastic front speed is also checked against sqrt(K/rho) within
//!   3 %, and the plateau behind it against sigma_HEL + rho sqrt(K/rho) (v0 - v_HEL) = 22.66 MPa
//!   within 3 % (at 0.4 % strain the logarithmic pressure and the finite-strain terms are
//!   below 0.5 %).
//!
//! Measured (release build, 0.05 s for both): elastic front 3001.3 m/s (+0.02 %), plateau within
//! 0.08 % of rho c v0 over the 20 elements checked, energy error 5.9e-4; plastic: precursor shelf
//! mean 3.945 MPa (-0.07 % of the HEL; worst element 1.0 %), precursor speed 3002.6 m/s (+0.07 %),
//! plastic front 2406.1 m/s (+0.08 % of sqrt(K/rho)), plateau behind it within 0.09 % of
//! 22.66 MPa, eps_p on the shelf 1.2e-6 (against 2.4e-3 behind the plastic front).

use shipice::fe::element::KernelParams;
use shipice::fe::material::{Elastic, ElasticPlasticFailure, TensileResponse};
use shipice::fe::mesh;
use shipice::fe::model::{MaterialModel, Model, VelocityBc};
use shipice::fe::solver::Simulation;

const RHO: f64 = 910.0;
const G: f64 = 2.2e9;
const K: f64 = 5.26e9;
const SIGMA_Y: f64 = 2.12e6;
const N: usize = 200;

fn c_dil() -> f64 {
    ((K + 4.0 * G / 3.0) / RHO).sqrt()
}

fn model(material: MaterialModel, v0: f64) -> Model {
    let mesh = mesh::block([0.0; 3], [N as f64, 1.0, 1.0], [N, 1, 1]).unwrap();
    let all: Vec<u32> = (0..mesh.n_nodes() as u32).collect();
    let driven = mesh.nodes_where(|p| p[0] < 1e-9);
    let bcs = vec![
        VelocityBc { name: "lateral".into(), nodes: all, components: [false, true, true], velocity: [0.0; 3], ramp_time: 0.0 },
        VelocityBc { name: "piston".into(), nodes: driven, components: [true, true, true], velocity: [v0, 0.0, 0.0], ramp_time: 0.0 },
    ];
    Model { velocity_bcs: bcs, ..Model::new(mesh, material, RHO, KernelParams::default()) }
}

/// Records, for each station x_s, the (interpolated) time at which the x-velocity of the nodes
/// at x_s first reaches `level`.
struct Arrival {
    nodes: Vec<Vec<usize>>,
    level: f64,
    time: Vec<Option<f64>>,
    last: Vec<f64>,
}

impl Arrival {
    fn new(sim: &Simulation, stations: &[f64], level: f64) -> Self {
        let nodes: Vec<Vec<usize>> = stations
            .iter()
            .map(|&s| sim.model.mesh.nodes_where(|p| (p[0] - s).abs() < 1e-9).into_iter().map(|n| n as usize).collect())
            .collect();
        let k = nodes.len();
        Arrival { nodes, level, time: vec![None; k], last: vec![0.0; k] }
    }
    fn velocity(&self, sim: &Simulation, s: usize) -> f64 {
        self.nodes[s].iter().map(|&n| sim.v[n][0]).sum::<f64>() / self.nodes[s].len() as f64
    }
    /// Call after every step, with the time before the step.
    fn update(&mut self, sim: &Simulation, t_old: f64) {
        for s in 0..self.nodes.len() {
            let v = self.velocity(sim, s);
            if self.time[s].is_none() && v >= self.level {
                let f = (self.level - self.last[s]) / (v - self.last[s]);
                self.time[s] = Some(t_old + f * (sim.time - t_old));
            }
            self.last[s] = v;
        }
    }
}

fn sigma_xx(sim: &Simulation, e: usize) -> f64 {
    sim.elements[e].mp.deviator[0] - sim.elements[e].mp.pressure
}

const STATIONS: [f64; 2] = [40.0, 140.0];

#[test]
fn elastic_front_speed_plateau_and_energy() {
    let v0 = 0.01;
    let c = c_dil();
    let mut sim = Simulation::new(model(MaterialModel::Elastic(Elastic { bulk: K, shear: G }), v0), 1).unwrap();
    let mut arrival = Arrival::new(&sim, &STATIONS, 0.5 * v0);
    let t_end = 170.0 / c;
    while sim.time < t_end {
        let t_old = sim.time;
        sim.step().unwrap();
        arrival.update(&sim, t_old);
    }
    let (t1, t2) = (arrival.time[0].unwrap(), arrival.time[1].unwrap());
    let speed = (STATIONS[1] - STATIONS[0]) / (t2 - t1);
    let front = c * sim.time;
    let sigma_ref = -RHO * c * v0;
    let behind: Vec<usize> = (0..N).filter(|&e| (e as f64 + 0.5) > front - 30.0 && (e as f64 + 0.5) < front - 10.0).collect();
    let worst = behind.iter().map(|&e| (sigma_xx(&sim, e) / sigma_ref - 1.0).abs()).fold(0.0, f64::max);
    let profile: Vec<String> = (0..N).step_by(10).map(|e| format!("{:.4}", sigma_xx(&sim, e) / sigma_ref)).collect();
    println!(
        "elastic: c = {c:.2} m/s, measured {speed:.2} m/s ({:+.3} %); arrivals {t1:.6e} {t2:.6e} (ideal {:.6e} {:.6e}); \
         plateau worst deviation {:.3} % over {} elements; energy error {:.3e} ({:?}); steps {}",
        100.0 * (speed / c - 1.0),
        STATIONS[0] / c,
        STATIONS[1] / c,
        100.0 * worst,
        behind.len(),
        sim.energy.error(),
        sim.energy,
        sim.steps
    );
    println!("sigma/sigma_ref every 10 elements: {}", profile.join(" "));
    assert!((speed / c - 1.0).abs() < 0.01, "front speed {speed} vs c = {c}");
    assert!(behind.len() >= 19);
    assert!(worst < 0.03, "plateau deviates by {} % from rho c v0", 100.0 * worst);
    assert!(sim.energy.error() < 0.01, "energy error {} ({:?})", sim.energy.error(), sim.energy);
}

#[test]
fn plastic_wave_has_elastic_precursor_at_the_hel() {
    let v0 = 10.0;
    let c = c_dil();
    let cp = (K / RHO).sqrt();
    let nu = (3.0 * K - 2.0 * G) / (6.0 * K + 2.0 * G);
    let hel = SIGMA_Y * (1.0 - nu) / (1.0 - 2.0 * nu);
    let v_hel = hel / (RHO * c);
    let sigma_plastic = hel + RHO * cp * (v0 - v_hel);
    let mat = ElasticPlasticFailure {
        bulk: K,
        shear: G,
        yield_stress: SIGMA_Y,
        hardening: 0.0,
        failure_strain: 10.0,
        cutoff_pressure: -1e12,
        tensile_strength: f64::INFINITY,
        tensile_response: TensileResponse::Fail,
    };
    let mut sim = Simulation::new(model(MaterialModel::ElasticPlasticFailure(mat), v0), 1).unwrap();
    let mut precursor = Arrival::new(&sim, &STATIONS, 0.5 * v_hel);
    let mut plastic = Arrival::new(&sim, &STATIONS, 0.5 * (v0 + v_hel));
    let t_end = 190.0 / c;
    while sim.time < t_end {
        let t_old = sim.time;
        sim.step().unwrap();
        precursor.update(&sim, t_old);
        plastic.update(&sim, t_old);
    }
    let speed = |a: &Arrival| (STATIONS[1] - STATIONS[0]) / (a.time[1].unwrap() - a.time[0].unwrap());
    let (c_pre, c_pl) = (speed(&precursor), speed(&plastic));
    // The shelf between the plastic front (cp t) and the elastic front (c t), clear of the
    // dispersive spread of each (about 10 elements behind the plastic front, 5 at the elastic).
    let (x_pl, x_el) = (cp * sim.time, c * sim.time);
    let shelf: Vec<usize> = (0..N).filter(|&e| (e as f64 + 0.5) > x_pl + 12.0 && (e as f64 + 0.5) < x_el - 6.0).collect();
    let shelf_sigma: Vec<f64> = shelf.iter().map(|&e| -sigma_xx(&sim, e)).collect();
    let shelf_mean = shelf_sigma.iter().sum::<f64>() / shelf_sigma.len() as f64;
    let shelf_worst = shelf_sigma.iter().map(|s| (s / hel - 1.0).abs()).fold(0.0, f64::max);
    let shelf_eps_p = shelf.iter().map(|&e| sim.elements[e].mp.plastic_strain).fold(0.0, f64::max);
    let behind: Vec<usize> = (0..N).filter(|&e| (e as f64 + 0.5) > x_pl - 30.0 && (e as f64 + 0.5) < x_pl - 10.0).collect();
    let behind_worst = behind.iter().map(|&e| (-sigma_xx(&sim, e) / sigma_plastic - 1.0).abs()).fold(0.0, f64::max);
    println!("eps_p behind the plastic front: {:.3e}", behind.iter().map(|&e| sim.elements[e].mp.plastic_strain).fold(f64::INFINITY, f64::min));
    let profile: Vec<String> = (140..N).map(|e| format!("{:.3}", -sigma_xx(&sim, e) / 1e6)).collect();
    println!(
        "plastic: HEL {:.4} MPa, shelf mean {:.4} MPa ({:+.3} %), worst {:.3} % over {} elements (max eps_p there {shelf_eps_p:.2e}); \
         precursor speed {c_pre:.1} (c {c:.1}, {:+.3} %), plastic front {c_pl:.1} (sqrt(K/rho) {cp:.1}, {:+.3} %); \
         plastic plateau ref {:.3} MPa, worst {:.3} % over {} elements; energy error {:.2e}; steps {}",
        hel / 1e6,
        shelf_mean / 1e6,
        100.0 * (shelf_mean / hel - 1.0),
        100.0 * shelf_worst,
        shelf.len(),
        100.0 * (c_pre / c - 1.0),
        100.0 * (c_pl / cp - 1.0),
        sigma_plastic / 1e6,
        100.0 * behind_worst,
        behind.len(),
        sim.energy.error(),
        sim.steps
    );
    println!("-sigma_xx (MPa) elements 140..200: {}", profile.join(" "));
    assert!(shelf.len() >= 10, "precursor shelf too short: {} elements", shelf.len());
    assert!((shelf_mean / hel - 1.0).abs() < 0.03, "precursor {shelf_mean} vs HEL {hel}");
    assert!(shelf_worst < 0.03, "precursor shelf deviates by {} %", 100.0 * shelf_worst);
    // The shelf sits at the yield point; the overshoot at the elastic front may push it over by
    // a hair (1e-6 measured), against about 3e-3 plastic strain behind the plastic front.
    let eps_p_behind = behind.iter().map(|&e| sim.elements[e].mp.plastic_strain).fold(f64::INFINITY, f64::min);
    assert!(shelf_eps_p < 1e-2 * eps_p_behind, "the precursor must be (almost) elastic: eps_p {shelf_eps_p} vs {eps_p_behind} behind");
    assert!((c_pre / c - 1.0).abs() < 0.01, "precursor speed {c_pre} vs c = {c}");
    assert!(c_pl < 0.9 * c_pre, "plastic front {c_pl} not behind the precursor {c_pre}");
    assert!((c_pl / cp - 1.0).abs() < 0.03, "plastic front speed {c_pl} vs sqrt(K/rho) = {cp}");
    assert!(behind_worst < 0.03, "plastic plateau deviates by {} %", 100.0 * behind_worst);
}
