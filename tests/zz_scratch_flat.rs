use shipice::fe::element::{HourglassForm, KernelParams};
use shipice::fe::material::Elastic;
use shipice::fe::mesh;
use shipice::fe::model::{MaterialModel, Model, VelocityBc};
use shipice::fe::solver::Simulation;
use shipice::fe::water::Water;

fn run(s: f64, t: f64, n: [usize;3], hg: HourglassForm, water: bool, grav: bool, steps: usize, q2: f64, q1: f64, tss: f64) {
    let m = mesh::block([0.0, 0.0, -0.91], [s * n[0] as f64, s * n[1] as f64, t * n[2] as f64], n).unwrap();
    let e = 1.071e9; let nu = 0.3;
    let model = Model {
        mesh: m,
        material: MaterialModel::Elastic(Elastic { bulk: e / (3.0 * (1.0 - 2.0 * nu)), shear: e / (2.0 * (1.0 + nu)) }),
        density: 910.0,
        kernel: KernelParams { hourglass: hg, hourglass_coefficient: 0.1, q_quadratic: q1, q_linear: q2, erode_failed: true },
        time_step_scale: tss,
        gravity: if grav {[0.0, 0.0, -9.81]} else {[0.0;3]},
        water: if water { Some(Water { density: 1000.0, level: 0.0, gravity: 9.81, drag_coefficient: 0.0 }) } else { None },
        velocity_bcs: vec![],
        loads: vec![],
        mass_damping: 6.6,
        initial_velocity: [0.0; 3],
    };
    let mut sim = Simulation::new(model, 1).unwrap();
    sim.watchdog.max_energy_error = f64::INFINITY;
    let mut seed = 12345u64;
    for v in sim.v.iter_mut() { for a in v.iter_mut() { seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407); *a = ((seed >> 11) as f64 / (1u64<<53) as f64 - 0.5) * 1e-3; } }
    let _ = VelocityBc::fixed("x", vec![]);
    let mut res = Ok(());
    for _ in 0..steps { res = sim.step(); if res.is_err() { break; } }
    let vmax = sim.v.iter().map(|v| v.iter().map(|a| a.abs()).fold(0.0, f64::max)).fold(0.0, f64::max);
    println!("q2 {q2} q1 {q1} tss {tss} s {s} t {t} n {n:?} {hg:?} water {water} grav {grav}: steps {} vmax {vmax:.3e} dt {:.3e} {:?}", sim.steps, sim.dt, res.err());
}

#[test]
fn flat() {
    for &(s, q2, q1, tss) in &[(4.8, 0.06, 1.5, 0.9), (4.8, 0.0, 0.0, 0.9), (4.8, 0.06, 0.0, 0.9), (4.8, 0.0, 1.5, 0.9), (4.8, 0.06, 1.5, 0.6), (2.0, 0.06, 1.5, 0.9), (1.0, 0.06, 1.5, 0.9), (2.0, 0.06, 0.0, 0.9), (3.0, 0.06, 0.0, 0.9), (1.4, 0.06, 0.0, 0.9)] {
        run(s, 0.25, [3,3,4], HourglassForm::Stiffness, false, false, 3000, q2, q1, tss);
    }
}
