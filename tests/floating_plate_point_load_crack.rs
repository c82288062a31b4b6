//! The first crack of a floating plate under a point load, on two meshes: what the nonlocal
//! crack trigger (`fe.material.nonlocal_radius`, `fe::nonlocal`) is for.
//!
//! Under a point load the thin-plate moment sum grows without bound towards the load:
//! M_r + M_theta = (1 + nu) P ker(rho / l) / (2 pi), ker(x) ~ -ln(x / 2) - gamma_E for small x
//! (Hertz 1884 floating plate, w = -(P l^2 / (2 pi D)) kei(rho / l); Wyman 1950, "Deflections of
//! an infinite plate", Can. J. Res. A28; nabla^2 kei = ker). A trigger that compares one brick's
//! stress with the strength therefore cracks a finer mesh at a lower load. The nonlocal trigger
//! compares the mean over radius r instead, whose value at the load is finite:
//!
//!   sigma_bar = 3 (1 + nu) P / (2 pi h^2) <ker>,  <ker> = int_0^r ker(rho/l) w(rho) rho drho
//!                                                          / int_0^r w(rho) rho drho,
//!   w = (1 - (rho/r)^2)^2 (the bell weight of `fe::nonlocal`),
//!
//! (the bottom fibre, sigma_r + sigma_theta = 6 (M_r + M_theta) / h^2, averaged over angle: the
//! mean tensor at the load is isotropic), so the first crack comes at P_c = sigma_f / that
//! factor, the same on any mesh that resolves r.
//!
//! Set-up: the plate of `hertz_floating_plate.rs` (h = 1 m, l = 8 h, rho_i 910, rho_w 1000,
//! nu 0.3, E = 4.388e8 Pa, buoyancy water), whole (the mean at the load would see one
//! quadrant's shear stress in a quarter model), 2 l in half-width, free edges; two layers of
//! bricks, in plan a0 = h/2 or h/4 out to 4 m from the load (r + 1 m), then growing by 1.2 to
//! at most 2 h; sigma_f = 150 kPa, a yield stress far above it; the load on the top centre node
//! ramped at 75 kN/s (to 3e5 N over 4 s) with mass damping 2 omega0. r = 3 h (the ship runs'
//! r = 2 m is 1.9-3.2 h). The load at the first opened face is P_c.
//!
//! Reference, r = 3 h: <ker> = 2.0202 (midpoint rule, 2e5 intervals, series for ker), thin-plate
//! P_c = 1.1962e5 N.
//!
//! What is asserted:
//! - the nonlocal trigger cracks both meshes at the same load within 4 %: the trigger's claim;
//!   the 4 % allow for the meshes' different corner sampling of the stress within a brick or
//!   two of the load, where a one-point brick is linear and the field logarithmic;
//! - the local trigger cracks the finer mesh at less than 0.8 of the coarser one's load (so the
//!   first assertion is not met trivially by this set-up): the mesh dependence it removes;
//! - the nonlocal P_c lies within [1.0, 1.2] of the thin-plate reference: above it, because
//!   within about h of a point load a plate of finite thickness carries less bending stress
//!   than Kirchhoff's logarithm (Westergaard 1926's equivalent load radius), and about 30 % of
//!   the bell weight at r = 3 h lies within h of the load.
//!
//! Measured (1 thread each): the first face opens at P = 1.3502e5 N (a0 = h/2, 2,312 bricks)
//! and 1.3206e5 N (h/4, 6,272 bricks), 2.2 % apart, 1.129 and 1.104 of the thin-plate value;
//! with r = 4 h on the h/2 mesh 1.5552e5 N, 1.118 of its reference 1.3907e5 N. The local
//! trigger: 9.136e4 and 6.039e4 N (0.661). At a ramp twice as slow (3e5 N over 8 s) the
//! nonlocal loads were 1.3527e5 and 1.3193e5 N: the response at the load is quasi-static.

#[path = "common/floating_ice.rs"]
mod floating_ice;

use floating_ice::{floating_model, l, H, NU, RHO_I, RHO_W};
use shipice::fe::mesh::{self, Mesh};
use shipice::fe::model::{Model, NodalLoad};
use shipice::fe::nonlocal::NonlocalTrigger;
use shipice::fe::solver::Simulation;

const SIGMA_F: f64 = 1.5e5;
const RADIUS: f64 = 3.0 * H;
const P_MAX: f64 = 3.0e5;
const RAMP: f64 = 4.0;

/// ker(x) by its ascending series (Abramowitz & Stegun 9.9.12 with 9.9.10-11), for x <= 1.
fn ker(x: f64) -> f64 {
    let q = (x / 2.0).powi(4);
    let (mut ber, mut bei, mut rest) = (0.0, 0.0, 0.0);
    let (mut term, mut harmonic) = (1.0, 0.0);
    for j in 0..20 {
        // term = (-1)^j (x/2)^(4j) / ((2j)!)^2
        if j > 0 {
            let (a, b) = ((2 * j - 1) as f64, (2 * j) as f64);
            term *= -q / (a * a * b * b);
            harmonic += 1.0 / a + 1.0 / b;
        }
        ber += term;
        bei += term * (x / 2.0).powi(2) / ((2 * j + 1) as f64).powi(2);
        rest += term * harmonic;
    }
    -((x / 2.0).ln() + 0.577_215_664_901_532_9) * ber + std::f64::consts::FRAC_PI_4 * bei + rest
}

/// Thin-plate load at which the bell-weighted mean of the bottom fibre's stress at the load
/// reaches sigma_f.
fn thin_plate_crack_load(r: f64) -> f64 {
    let n = 200_000;
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..n {
        let rho = (i as f64 + 0.5) * r / n as f64;
        let w = (1.0 - (rho / r).powi(2)).powi(2) * rho;
        num += w * ker(rho / l());
        den += w;
    }
    SIGMA_F / (3.0 * (1.0 + NU) / (2.0 * std::f64::consts::PI * H * H) * num / den)
}

/// Node lines over [-half, half], symmetric about 0: size a0 out to `uniform`, then growing by
/// `growth` up to `a_max`.
fn lines(a0: f64, uniform: f64, growth: f64, a_max: f64, half: f64) -> Vec<f64> {
    let mut x = vec![0.0];
    let mut a = a0;
    while *x.last().unwrap() < half - 0.5 * a {
        x.push(x.last().unwrap() + a);
        if *x.last().unwrap() >= uniform - 1e-9 {
            a = (a * growth).min(a_max);
        }
    }
    let mut all: Vec<f64> = x.iter().rev().map(|v| -v).collect();
    all.extend_from_slice(&x[1..]);
    all
}

fn plate(a0: f64) -> Mesh {
    let xs = lines(a0, RADIUS + 1.0, 1.2, 2.0 * H, 2.0 * l());
    let draught = RHO_I / RHO_W * H;
    mesh::block_on_lines(&xs, &xs, &[-draught, 0.5 * H - draught, H - draught]).unwrap()
}

fn model(a0: f64) -> Model {
    let mesh = plate(a0);
    let top = H - RHO_I / RHO_W * H;
    let centre = mesh.nodes_where(|p| p[0].abs() < 1e-9 && p[1].abs() < 1e-9 && (p[2] - top).abs() < 1e-9);
    assert_eq!(centre.len(), 1);
    floating_model(mesh, SIGMA_F, Vec::new(), vec![NodalLoad { name: "P".into(), nodes: centre, force_per_node: [0.0, 0.0, -P_MAX], ramp_time: RAMP }])
}

/// The load when the first face opens, with the local trigger (`radius` None) or the nonlocal.
fn crack_load(a0: f64, radius: Option<f64>) -> f64 {
    let mut sim = Simulation::new(model(a0), 1).unwrap();
    // The through-thickness settling of the first steps (hertz_floating_plate.rs).
    sim.watchdog.max_energy_error = 0.5;
    sim.crack_trigger = radius.map(NonlocalTrigger::new);
    while sim.time < RAMP {
        sim.step().unwrap();
        if !sim.separation.faces.is_empty() {
            return P_MAX * sim.time / RAMP;
        }
    }
    panic!("a0 = {a0}, radius {radius:?}: no face opened up to {P_MAX} N");
}

/// The crack loads on the h/2 and h/4 meshes, run side by side.
fn both_meshes(radius: Option<f64>) -> (f64, f64) {
    std::thread::scope(|s| {
        let coarse = s.spawn(|| crack_load(0.5 * H, radius));
        let fine = crack_load(0.25 * H, radius);
        (coarse.join().unwrap(), fine)
    })
}

#[test]
fn ker_series_matches_tabulated_values() {
    // Abramowitz & Stegun Table 9.12: ker(0.5) = 0.855906, ker(1) = 0.286706.
    assert!((ker(0.5) - 0.855906).abs() < 1e-6, "{}", ker(0.5));
    assert!((ker(1.0) - 0.286706).abs() < 1e-6, "{}", ker(1.0));
}

#[test]
fn nonlocal_trigger_cracks_two_meshes_at_the_same_point_load() {
    let reference = thin_plate_crack_load(RADIUS);
    let (coarse, fine) = both_meshes(Some(RADIUS));
    println!("nonlocal r = {RADIUS} m: first crack at {coarse:.4e} N (a0 = h/2) and {fine:.4e} N (h/4); thin plate {reference:.4e} N; ratios {:.3}, {:.3}", coarse / reference, fine / reference);
    assert!((fine / coarse - 1.0).abs() < 0.04, "the meshes crack at {coarse} and {fine} N");
    for p in [coarse, fine] {
        assert!(p / reference > 1.0 && p / reference < 1.2, "crack load {p} N against the thin-plate {reference} N");
    }
}

#[test]
fn local_trigger_cracks_a_finer_mesh_at_a_lower_point_load() {
    let (coarse, fine) = both_meshes(None);
    println!("local: first crack at {coarse:.4e} N (a0 = h/2) and {fine:.4e} N (h/4), ratio {:.3}", fine / coarse);
    assert!(fine / coarse < 0.8, "the local trigger cracked the meshes at {coarse} and {fine} N");
}
