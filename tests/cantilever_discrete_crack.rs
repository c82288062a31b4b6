//! Breaking load of a cantilever with the discrete crack (`fe.material.tensile_failure =
//! "separate"`, `fe::separation`): the beam breaks off at its root when the extreme fibre
//! reaches the flexural strength, and the broken part then moves as a free body.
//!
//! Set-up: the cantilever of `cantilever_breaking_load.rs` (scaled units E = 1e4, nu = 0,
//! rho = 1, L = 10, b = h = 1, 2 x 2 cubic bricks of a = 0.5 over the section, root face fixed,
//! physical hourglass form so that a brick samples its extreme fibres, mass damping alpha at
//! twice the first bending frequency), with the separation response. Tip load ramped over 5 s
//! and held.
//!
//! References:
//! - Breaking load (Euler-Bernoulli): the root brick's centre sits at x = a/2, moment
//!   P (L - a/2), so it reaches sigma_f b h^2 / 6 at P_c = sigma_f b h^2 / (6 (L - a/2)). At
//!   0.97 P_c nothing opens and the tip stands at its elastic deflection (2 %, as the
//!   cantilever test); at 1.03 P_c the root bricks of the top layer open their face towards
//!   the beam (x = a, the only face along the stress with a brick across), the bottom layer then
//!   carries the moment alone and opens too: the 4 faces at x = a open and the 9 nodes of that
//!   section split in two.
//! - The broken beam (x from a to L, mass m' = rho b h (L - a)) under the tip load P and the
//!   mass damping -alpha m v moves, once the transient has died out (1/alpha = 0.5 s, run to
//!   25 s), at the velocity where the two balance: its centre at P / (alpha m') and its rotation
//!   at P (L - a)/2 / (alpha m' (L - a)^2 / 12), so the tip at 4 P / (alpha m') (its near end
//!   rises at 2 P / (alpha m')); the hinge of the smeared crack gives 3 P / (alpha m) instead.
//!   Tolerance 3 %: the rotation over the run is 0.02 rad and the beam's own bending under
//!   its inertia load is of order 1 % of the rigid motion.
//! - Lumped mass is conserved exactly by the split (sums of 1/8 of the bricks), and so is
//!   energy once the release has passed (1e-3; measured 4e-6 at t = 25 s): in the steps of a
//!   release the full-step kinetic energy is off by about (F dt)^2 / (8 m) per split node (the
//!   force across the face vanishes within one step), a few % of this small beam's energy, so
//!   the run's watchdog limit is raised.

#[path = "common/cantilever.rs"]
mod cantilever;

use cantilever::{critical_load, A, B, E, H, L, N_DEPTH};
use shipice::fe::material::TensileResponse;
use shipice::fe::model::Model;
use shipice::fe::solver::Simulation;

fn model(load: f64) -> Model {
    cantilever::model(load, TensileResponse::Separate)
}

struct Outcome {
    deflection: f64,
    tip_speed: f64,
    opened: Vec<(u32, u32)>,
    split_nodes: usize,
    total_mass: f64,
    energy_error: f64,
    hexes: Vec<[u32; 8]>,
}

fn run(load: f64) -> Outcome {
    let m = model(load);
    let tip = m.loads[0].nodes.clone();
    let mut sim = Simulation::new(m, 1).unwrap();
    // The release transient (header) exceeds the default 5 % for a few steps.
    sim.watchdog.max_energy_error = 0.5;
    while sim.time < 25.0 {
        sim.step().unwrap();
    }
    let mean = |f: &dyn Fn(usize) -> f64| {
        tip.iter().map(|&n| f(n as usize)).sum::<f64>() / tip.len() as f64
    };
    Outcome {
        deflection: -mean(&|n| sim.x[n][2] - sim.model.mesh.coords[n][2]),
        tip_speed: -mean(&|n| sim.v[n][2]),
        opened: sim.separation.opened.iter().copied().collect(),
        split_nodes: sim.separation.parents.len(),
        total_mass: sim.mass.iter().sum(),
        energy_error: sim.energy.error(),
        hexes: sim.model.mesh.hexes.clone(),
    }
}

#[test]
fn cantilever_breaks_off_at_its_bending_strength() {
    let p_c = critical_load();
    let elastic = p_c * L.powi(3) / (3.0 * E * B * H.powi(3) / 12.0);
    let below = run(0.97 * p_c);
    println!(
        "0.97 P_c: tip {:.4e} (elastic {:.4e}), opened faces {:?}",
        below.deflection,
        0.97 * elastic,
        below.opened
    );
    assert!(
        below.opened.is_empty() && below.split_nodes == 0,
        "opened below the breaking load: {:?}",
        below.opened
    );
    assert!(
        (below.deflection / (0.97 * elastic) - 1.0).abs() < 0.02,
        "not the elastic deflection: {}",
        below.deflection
    );

    let load = 1.03 * p_c;
    let above = run(load);
    let m = model(load);
    let bricks = m.mesh.hexes.clone();
    let centre_x = |e: u32| {
        bricks[e as usize]
            .iter()
            .map(|&n| m.mesh.coords[n as usize][0])
            .sum::<f64>()
            / 8.0
    };
    println!(
        "1.03 P_c: opened {:?}, split nodes {}, energy error {:.2e}",
        above.opened, above.split_nodes, above.energy_error
    );
    // The four faces of the root section x = a have opened and no node joins the root bricks
    // to the beam any more (the top layer may also break off at x = 2a, as it did here: the
    // release of the first crack sends a bending wave along the beam).
    let at_root: Vec<(u32, u32)> = above
        .opened
        .iter()
        .copied()
        .filter(|&(a, b)| {
            (centre_x(a) - 0.5 * A).abs() < 1e-9 && (centre_x(b) - 1.5 * A).abs() < 1e-9
        })
        .collect();
    assert_eq!(at_root.len(), 4, "{:?}", above.opened);
    let (root, beam): (Vec<usize>, Vec<usize>) =
        (0..bricks.len()).partition(|&e| centre_x(e as u32) < A);
    for &r in &root {
        for &b in &beam {
            assert!(
                !above.hexes[r].iter().any(|n| above.hexes[b].contains(n)),
                "bricks {r} and {b} still share a node"
            );
        }
    }
    assert!(above.split_nodes >= (N_DEPTH + 1) * (N_DEPTH + 1));
    assert!(
        above.energy_error < 1e-3,
        "energy error {} after the break",
        above.energy_error
    );
    let mass = B * H * L;
    assert!(
        (above.total_mass / mass - 1.0).abs() < 1e-12,
        "mass {} vs {mass}",
        above.total_mass
    );
    let alpha = m.mass_damping;
    let free = 4.0 * load / (alpha * B * H * (L - A));
    println!(
        "tip speed {:.4e} (free body {free:.4e}, hinge {:.4e})",
        above.tip_speed,
        3.0 * load / (alpha * mass)
    );
    assert!(
        (above.tip_speed / free - 1.0).abs() < 0.03,
        "tip speed {} vs free body {free}",
        above.tip_speed
    );
}
