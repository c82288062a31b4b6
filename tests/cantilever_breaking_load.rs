//! Breaking load of a cantilever with the smeared crack (`fe.material.tensile_failure =
//! "crack"`): an ice beam breaks at its root when the extreme fibre reaches the flexural strength.
//!
//! Set-up: the cantilever of `cantilever_tip_deflection.rs` (scaled units E = 1e4, nu = 0,
//! rho = 1, L = 10, b = h = 1, 2 cubic bricks of a = 0.5 through the depth, root face fixed,
//! physical hourglass form, mass damping at twice the first bending frequency), made of the
//! elastic-plastic ice with crack strength sigma_f (the physical form lets the brick sample its
//! extreme fibres, `element::corner_tension`, as `fe.scenario` sets it) and a yield stress far
//! above it. The tip load is ramped over 5 s and held.
//!
//! Reference: Euler-Bernoulli. The root brick's centre sits at x = a/2, where the moment is
//! P (L - a/2), so the first crack opens when sigma_f b h^2 / 6 = P (L - a/2):
//! P_c = sigma_f b h^2 / (6 (L - a/2)). Bracket: at 0.97 P_c nothing cracks and the beam stands
//! at its elastic deflection; at 1.03 P_c a root brick of the tension (top) layer cracks, the
//! lower layer then carries the moment alone with its own bending (the hourglass modes) and
//! cracks at its upper fibre, and with no tension across the cracks the root becomes a hinge:
//! the beam turns about it at the speed where the mass damping alpha balances the load, the tip
//! moving at v = P L / (alpha m L^2 / 3) L = 3 P / (alpha m) (m = rho b h L; within 15 %: the
//! hinge sits half a brick from the root, 5 % on the lever and the moment of inertia). Tolerance 3 %: the cantilever test measures this
//! mesh's bending stiffness within 0.2 % and the load is held quasi-statically; the root's
//! fixed face adds a local disturbance of order 1 % (nu = 0, so no lateral restraint).

#[path = "common/cantilever.rs"]
mod cantilever;

use cantilever::{critical_load, A, B, E, H, L, N_DEPTH};
use shipice::fe::material::TensileResponse;
use shipice::fe::model::Model;
use shipice::fe::solver::Simulation;

fn model(load: f64) -> Model {
    cantilever::model(load, TensileResponse::Crack { friction: 0.25 })
}

/// Runs to t = 25 s; returns the tip deflection, the tip's downward speed and the centres of
/// the cracked bricks.
fn run(load: f64) -> (f64, f64, Vec<[f64; 3]>) {
    let m = model(load);
    let tip = m.loads[0].nodes.clone();
    let mut sim = Simulation::new(m, 1).unwrap();
    while sim.time < 25.0 {
        sim.step().unwrap();
    }
    let w = -tip.iter().map(|&n| sim.x[n as usize][2] - sim.model.mesh.coords[n as usize][2]).sum::<f64>() / tip.len() as f64;
    let speed = -tip.iter().map(|&n| sim.v[n as usize][2]).sum::<f64>() / tip.len() as f64;
    let mesh = &sim.model.mesh;
    let cracked = sim
        .elements
        .iter()
        .zip(&mesh.hexes)
        .filter(|(st, _)| st.mp.cracked())
        .map(|(_, hex)| {
            let mut c = [0.0; 3];
            for &n in hex {
                for i in 0..3 {
                    c[i] += mesh.coords[n as usize][i] / 8.0;
                }
            }
            c
        })
        .collect();
    (w, speed, cracked)
}

#[test]
fn cantilever_breaks_at_the_root_at_its_bending_strength() {
    let p_c = critical_load();
    let elastic = p_c * L.powi(3) / (3.0 * E * B * H.powi(3) / 12.0);
    let (w_below, _, cracked_below) = run(0.97 * p_c);
    println!("0.97 P_c: tip {w_below:.4e} (elastic {:.4e}), cracked bricks {}", 0.97 * elastic, cracked_below.len());
    assert!(cracked_below.is_empty(), "cracked below the breaking load: {cracked_below:?}");
    assert!((w_below / (0.97 * elastic) - 1.0).abs() < 0.02, "not the elastic deflection: {w_below}");

    let load = 1.03 * p_c;
    let (w_above, speed, cracked_above) = run(load);
    let alpha = model(load).mass_damping;
    let hinge_speed = 3.0 * load / (alpha * B * H * L);
    println!("1.03 P_c: tip {w_above:.4e} moving at {speed:.4e} m/s (free hinge {hinge_speed:.4e}), cracked bricks at {cracked_above:?}");
    let a = A;
    for layer in 0..N_DEPTH {
        let z = (layer as f64 + 0.5) * a;
        assert!(cracked_above.iter().any(|c| c[0] < a && (c[2] - z).abs() < 1e-9), "no crack in the root brick of layer {layer}: {cracked_above:?}");
    }
    assert!(w_above > 3.0 * elastic, "the beam did not break: tip {w_above} vs elastic {elastic}");
    assert!((speed / hinge_speed - 1.0).abs() < 0.15, "tip speed {speed} vs free hinge {hinge_speed}");
}
