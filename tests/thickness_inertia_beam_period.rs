//! Selective mass scaling of the thickness stretch (`fe::thickness_inertia`,
//! `fe.sheet.thickness_inertia`) leaves the bending dynamics of a two-layer plate alone.
//!
//! Problem: a simply supported beam of the ship sheets' bricks, L = 16 m (20 bricks of 0.8 m),
//! 0.8 m wide (one brick), h = 1.04 m in two layers of 0.52 m; elastic seed 002 ice (K 5.26 GPa,
//! G 2.2 GPa: E 5.79 GPa), rho 910 kg/m^3, physical hourglass stabilisation (the ship scenario's),
//! no gravity. The bottom nodes at both ends are held in z (and at x = 0 in x); every node starts
//! with v_z = V0 sin(pi x / L), the first mode's shape. The period is read from the zero crossings
//! of the midspan deflection over two periods.
//!
//! Reference: Euler-Bernoulli, omega_1 = (pi / L)^2 sqrt(E I / (rho A)), I / A = h^2 / 12:
//! T_1 = 0.2152 s. Timoshenko's shear and rotary inertia lengthen it by about 0.7 % at h / L =
//! 0.065 (kappa = 5/6). Tolerances: the lumped-mass beam within 5 % of Euler-Bernoulli (one-point
//! bricks, two through the thickness; measured -0.96 %); with the thickness inertia raised 8
//! times the period within 0.2 % of the lumped-mass one (measured -0.009 %), while the step is
//! 1.435 times as long, and the energy balance within 1e-4 (measured 1.3e-5 lumped, 7.3e-5
//! scaled; the added kinetic energy
//! and its central-difference lag are in the balance). Bending stretches the bricks' zeta edges
//! only through the Poisson effect (edge strain ~ nu kappa h / 4 per layer), so the added
//! inertia is some 1e-7 of the bending mode's.

use shipice::fe::element::{HourglassForm, KernelParams};
use shipice::fe::material::Elastic;
use shipice::fe::mesh;
use shipice::fe::model::{MaterialModel, Model, VelocityBc};
use shipice::fe::solver::Simulation;

const L: f64 = 16.0;
const H: f64 = 1.04;
const K: f64 = 5.26e9;
const G: f64 = 2.2e9;
const RHO: f64 = 910.0;
const V0: f64 = 1e-3;

/// (period, step, worst energy error) of the beam with the factor `thickness_inertia`.
fn period(thickness_inertia: f64) -> (f64, f64, f64) {
    let mesh = mesh::block([0.0; 3], [L, 0.8, H], [20, 1, 2]).unwrap();
    let ends = mesh.nodes_where(|p| p[2] < 1e-9 && (p[0] < 1e-9 || p[0] > L - 1e-9));
    let left = mesh.nodes_where(|p| p[2] < 1e-9 && p[0] < 1e-9);
    let mid = mesh.nodes_where(|p| (p[0] - L / 2.0).abs() < 1e-9 && (p[2] - H).abs() < 1e-9)[0] as usize;
    let kernel = KernelParams { hourglass: HourglassForm::Physical, ..KernelParams::default() };
    let model = Model {
        thickness_inertia,
        velocity_bcs: vec![
            VelocityBc { name: "supports".into(), nodes: ends, components: [false, false, true], velocity: [0.0; 3], ramp_time: 0.0 },
            VelocityBc { name: "pin".into(), nodes: left, components: [true, false, false], velocity: [0.0; 3], ramp_time: 0.0 },
        ],
        ..Model::new(mesh, MaterialModel::Elastic(Elastic { bulk: K, shear: G }), RHO, kernel)
    };
    let mut sim = Simulation::new(model, 1).unwrap();
    let shape: Vec<f64> = sim.model.mesh.coords.iter().map(|p| (std::f64::consts::PI * p[0] / L).sin()).collect();
    for (v, s) in sim.v.iter_mut().zip(&shape) {
        v[2] = V0 * s;
    }
    sim.energy.kinetic = sim.kinetic_energy();
    sim.energy.initial_kinetic = sim.energy.kinetic;
    sim.energy.update_scale();
    let dt = sim.dt;
    // Zero crossings of the midspan deflection u = (V0 / omega) sin(omega t), with hysteresis:
    // a crossing counts once u has gone past a fifth of the amplitude on the other side, so
    // that the higher modes' ripple near zero does not add crossings.
    let amplitude = V0 / (2.0 * std::f64::consts::PI / 0.2);
    let (mut crossings, mut worst, mut side, mut last_zero) = (Vec::new(), 0.0f64, 1.0, 0.0);
    let mut last = (sim.time, 0.0);
    while crossings.len() < 4 && sim.time < 1.0 {
        sim.step().unwrap();
        worst = worst.max(sim.energy.error());
        let now = (sim.time, sim.x[mid][2] - H);
        if (last.1 > 0.0) != (now.1 > 0.0) {
            last_zero = last.0 + (now.0 - last.0) * last.1 / (last.1 - now.1);
        }
        if now.1 * side < -0.2 * amplitude {
            crossings.push(last_zero);
            side = -side;
        }
        last = now;
    }
    assert_eq!(crossings.len(), 4, "fewer than two periods in 1 s");
    // Zeros at T/2, T, 3T/2, 2T: crossings 0 and 2 are one period apart, as are 1 and 3.
    ((crossings[3] - crossings[1] + crossings[2] - crossings[0]) / 2.0, dt, worst)
}

#[test]
fn thickness_inertia_keeps_the_first_bending_period() {
    let e = 9.0 * K * G / (3.0 * K + G);
    let t_eb = 2.0 * std::f64::consts::PI / ((std::f64::consts::PI / L).powi(2) * (e * H * H / (12.0 * RHO)).sqrt());
    let (t_lumped, dt_lumped, err_lumped) = period(1.0);
    let (t_scaled, dt_scaled, err_scaled) = period(8.0);
    println!("Euler-Bernoulli T = {t_eb:.5} s; lumped T = {t_lumped:.5} s ({:+.2} %), dt {dt_lumped:.4e} s, energy error {err_lumped:.1e}", (t_lumped / t_eb - 1.0) * 100.0);
    println!("thickness inertia 8: T = {t_scaled:.5} s ({:+.3} % against lumped), dt {dt_scaled:.4e} s ({:.3}x), energy error {err_scaled:.1e}", (t_scaled / t_lumped - 1.0) * 100.0, dt_scaled / dt_lumped);
    assert!((t_lumped / t_eb - 1.0).abs() < 0.05, "lumped {t_lumped} vs Euler-Bernoulli {t_eb}");
    assert!((t_scaled / t_lumped - 1.0).abs() < 0.002, "scaled {t_scaled} vs lumped {t_lumped}");
    assert!(dt_scaled > 1.4 * dt_lumped, "step {dt_scaled} vs {dt_lumped}");
    assert!(err_scaled < 1e-4 && err_lumped < 1e-4, "energy errors {err_lumped}, {err_scaled}");
}
