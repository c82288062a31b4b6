//! Bending fracture of floating ice at two brick sizes: a semi-infinite floating strip pushed
//! down at its edge breaks off along a line where the hogging moment peaks, at the load beam
//! theory gives, whatever the brick size (`fe.material.tensile_failure = "separate"`).
//!
//! Reference (Hetényi 1946, "Beams on Elastic Foundation", semi-infinite beam under an end
//! load; the edge of level ice in models.md section 2): a line load q per unit width on the edge
//! of a plate on the Winkler base k = rho_w g (the buoyancy foundation, `hertz_floating_plate.rs`)
//! in plane strain bends it as w = (2 q beta / k) e^(-beta x) cos(beta x), with
//! beta = (k / (4 D))^(1/4) = 1 / (sqrt(2) l), D = E h^3 / (12 (1 - nu^2)), l = (D / k)^(1/4).
//! The moment M = -(q / beta) e^(-beta x) sin(beta x) is hogging (tension on top) and peaks at
//! beta x = pi/4, x_m = 1.1107 l, at M_max = 0.3224 q / beta = 0.4559 q l; the top fibre reaches
//! sigma_f at q_f = sigma_f h^2 / (6 * 0.4559 l). This peak is smooth (M within 0.1 % of M_max
//! over +-0.05 l), so a criterion at the extreme fibres is resolved by any brick well below l.
//!
//! Set-up: h = 1 m, rho_i 910, rho_w 1000, g 9.81, nu 0.3, E 4.388e8 Pa so that l = 8 h (the
//! plate of `hertz_floating_plate.rs`), sigma_f = 50 kPa (q_f = 2285 N/m; the edge then sinks
//! 4 cm, inside the 9 cm freeboard, where the buoyancy is linear), a yield stress far above
//! it. The strip runs 6 l (e^(-beta x) = 0.014 at the far end, which is free), one brick wide
//! with zero y-velocity everywhere (plane strain). Two meshes of cubic bricks: a = h/2 (2
//! layers, the ship sheets' count; l/a = 16, between the Uikku sheets' 13.4 and 19.6) and
//! a = h/4 (4 layers). Physical hourglass form (the bricks' own bending, sampled at their
//! corners). The load is ramped over 5 s (2.6 periods of the slowest mode, omega0 =
//! sqrt(k/(rho_i h))) and held to 10 s, with mass damping 2 omega0 (`hertz_floating_plate.rs`).
//!
//! What is asserted, for both meshes:
//! - at 0.97 q_f no face opens (the deflection at the edge is within 3 % of 2 q beta / k: the
//!   plate is the beam of the reference);
//! - at 1.04 q_f the strip breaks through its thickness: the faces that open first are at the
//!   node line nearest x_m on the top layer (within one brick plus 0.05 l of x_m), and by the
//!   end of the run a line of faces normal to x has opened from top to bottom, which leaves
//!   the edge piece free (no node shared across it).
//!
//! The bracket +-3..4 % covers the thick-plate (shear) deflection, of order (h/l)^2 = 1.6 %, that
//! changes the moment little, and the corner sampling of a brick of one-point bending, exact
//! for a linear fibre stress across the brick.
//!
//! Two more tests push the strip with a rigid inclined plate, as a bow does, and crush a block
//! at its edge, for the rule that a brick pressed by a rigid body does not crack
//! (`fe.material.crack_in_rigid_contact`; their own headers below).
//!
//! Measured (printed): the first face opens at t = 4.9513 s with 2 layers and 4.9499 s with 4,
//! when the ramp stands at 1.030 q_f (the damped response lags the ramp); the edge deflection at
//! 0.97 q_f is 1.8 % and 0.8 % above the beam's. The initiation is the same on both meshes to
//! 0.03 %. What follows it is not: the release of the first crack sends bending waves along
//! the strip, which open further faces, 13 on 11 lines with 2 layers and 37 on 16 lines with 4
//! (some of them horizontal, between layers). Beam theory says why: a floating beam that
//! breaks at its moment peak and drops the moment at once reaches 1.53 M_f elsewhere
//! (validation/uikku_level_ice/beam_release.py). Released over the time a crack takes to cross
//! a face (`ice.crack_speed`, `fe::crack_release`) the same strips break once, through the
//! thickness at the peak, on both meshes: `check_release` below asserts that.

#[path = "common/floating_ice.rs"]
mod floating_ice;

use floating_ice::{cracking_ice, floating_model, k, l, H, PHYSICAL_KERNEL, RHO_I, RHO_W};
use shipice::fe::crack_release::CrackRelease;
use shipice::fe::mesh;
use shipice::fe::model::{MaterialModel, Model, NodalLoad, VelocityBc};
use shipice::fe::nonlocal::NonlocalTrigger;
use shipice::fe::solver::Simulation;

const SIGMA_F: f64 = 5.0e4;
const RAMP: f64 = 5.0;
const END: f64 = 10.0;

fn beta() -> f64 {
    1.0 / (2f64.sqrt() * l())
}
/// Peak hogging moment per unit of line load, M_max / q = e^(-pi/4) sin(pi/4) / beta.
fn moment_per_load() -> f64 {
    (-std::f64::consts::FRAC_PI_4).exp() * std::f64::consts::FRAC_PI_4.sin() / beta()
}
fn breaking_load() -> f64 {
    SIGMA_F * H * H / (6.0 * moment_per_load())
}
fn peak_station() -> f64 {
    std::f64::consts::FRAC_PI_4 / beta()
}

fn model(layers: usize, q: f64) -> Model {
    let a = H / layers as f64;
    let n = (6.0 * l() / a).round() as usize;
    let draught = RHO_I / RHO_W * H;
    let mesh = mesh::block([0.0, 0.0, -draught], [n as f64 * a, a, H], [n, 1, layers]).unwrap();
    let top = H - draught;
    let edge = mesh.nodes_where(|p| p[0].abs() < 1e-9 && (p[2] - top).abs() < 1e-9);
    let all = mesh.nodes_where(|_| true);
    let per_node = q * a / edge.len() as f64;
    floating_model(
        mesh,
        SIGMA_F,
        vec![VelocityBc { name: "plane strain".into(), nodes: all, components: [false, true, false], velocity: [0.0; 3], ramp_time: 0.0 }],
        vec![NodalLoad { name: "edge".into(), nodes: edge, force_per_node: [0.0, 0.0, -per_node], ramp_time: RAMP }],
    )
}

struct Outcome {
    /// Downward deflection of the edge's bottom nodes at the end.
    edge_deflection: f64,
    /// Brick pairs in the order their faces opened, as (x of the face, z of the pair's centre).
    opened: Vec<(f64, f64)>,
    /// Is the edge piece (bricks ahead of the first opened face line) free of the strip?
    edge_piece_free: bool,
    /// Time of the first opening (s).
    first_opening: Option<f64>,
    energy_error: f64,
}

fn run(layers: usize, q: f64, crack_speed: Option<f64>, nonlocal_radius: Option<f64>) -> Outcome {
    let m = model(layers, q);
    let coords = m.mesh.coords.clone();
    let hexes0 = m.mesh.hexes.clone();
    let bottom_edge = m.mesh.nodes_where(|p| p[0].abs() < 1e-9 && (p[2] + RHO_I / RHO_W * H).abs() < 1e-9);
    let mut sim = Simulation::new(m, 1).unwrap();
    // The through-thickness settling of the first steps (hertz_floating_plate.rs) and a
    // release transient of a few % of this small plate's energy (cantilever_discrete_crack.rs).
    sim.watchdog.max_energy_error = 0.5;
    sim.crack_release = crack_speed.map(|crack_speed| CrackRelease { crack_speed });
    sim.crack_trigger = nonlocal_radius.map(NonlocalTrigger::new);
    let mut first_opening = None;
    while sim.time < END {
        sim.step().unwrap();
        if first_opening.is_none() && !sim.separation.faces.is_empty() {
            first_opening = Some(sim.time);
        }
    }
    let centre = |e: u32, axis: usize| hexes0[e as usize].iter().map(|&n| coords[n as usize][axis]).sum::<f64>() / 8.0;
    let opened: Vec<(f64, f64)> = sim.separation.faces.iter().map(|f| (0.5 * (centre(f.elements[0], 0) + centre(f.elements[1], 0)), centre(f.elements[0], 2))).collect();
    let edge_piece_free = match opened.first() {
        None => false,
        Some(&(x_cut, _)) => {
            let hexes = &sim.model.mesh.hexes;
            let (piece, rest): (Vec<usize>, Vec<usize>) = (0..hexes.len()).partition(|&e| centre(e as u32, 0) < x_cut);
            piece.iter().all(|&p| rest.iter().all(|&r| !hexes[p].iter().any(|n| hexes[r].contains(n))))
        }
    };
    let edge_deflection = -bottom_edge.iter().map(|&n| sim.x[n as usize][2] - coords[n as usize][2]).sum::<f64>() / bottom_edge.len() as f64;
    Outcome { edge_deflection, opened, edge_piece_free, first_opening, energy_error: sim.energy.error() }
}

fn check_mesh(layers: usize, nonlocal_radius: Option<f64>) {
    let a = H / layers as f64;
    let q_f = breaking_load();
    let x_m = peak_station();
    let below = run(layers, 0.97 * q_f, None, nonlocal_radius);
    let w_beam = 2.0 * 0.97 * q_f * beta() / k();
    println!(
        "{layers} layers, nonlocal radius {nonlocal_radius:?}, 0.97 q_f = {:.1} N/m: edge deflection {:.4e} m (beam {w_beam:.4e}), opened {:?}",
        0.97 * q_f,
        below.edge_deflection,
        below.opened
    );
    assert!(below.opened.is_empty(), "{layers} layers: opened below the breaking load: {:?}", below.opened);
    assert!((below.edge_deflection / w_beam - 1.0).abs() < 0.03, "{layers} layers: edge deflection {} vs beam {w_beam}", below.edge_deflection);

    let above = run(layers, 1.04 * q_f, None, nonlocal_radius);
    let mut lines: Vec<f64> = above.opened.iter().map(|&(x, _)| x).collect();
    lines.sort_by(f64::total_cmp);
    lines.dedup();
    println!(
        "{layers} layers, nonlocal radius {nonlocal_radius:?}, 1.04 q_f: x_m = {x_m:.3} m, first opening at {:?} s (load reached q_f at {:.3} s), {} faces opened on the lines x = {lines:?}, first {:?}, edge piece free {}, energy error {:.2e}",
        above.first_opening,
        RAMP / 1.04,
        above.opened.len(),
        &above.opened[..above.opened.len().min(layers + 2)],
        above.edge_piece_free,
        above.energy_error
    );
    let &(x_first, z_first) = above.opened.first().expect("nothing opened above the breaking load");
    assert!((x_first - x_m).abs() <= a + 0.05 * l(), "{layers} layers: first face at x = {x_first}, the moment peaks at {x_m}");
    let top_centre = H - RHO_I / RHO_W * H - 0.5 * a;
    assert!((z_first - top_centre).abs() < 1e-9, "{layers} layers: the first face opened at z = {z_first}, not in the top layer");
    let through: usize = above.opened.iter().filter(|&&(x, _)| (x - x_first).abs() < 1e-9).count();
    assert_eq!(through, layers, "{layers} layers: the crack at x = {x_first} is not through the thickness: {:?}", above.opened);
    assert!(above.edge_piece_free, "{layers} layers: the edge piece still shares nodes with the strip");
}

/// The strip of `check_mesh` at 1.04 q_f, its opened faces releasing their load over the time
/// a crack of `crack_speed` takes to cross them (`fe::crack_release`): beam theory says a
/// release over some 50 ms overloads no other section (validation/uikku_level_ice/
/// beam_release.py: 1.00 M_f at most, against 1.53 M_f released at once), so the strip breaks
/// once. Asserted: every face that opens lies within one brick plus 0.05 l of x_m (the crack
/// band of the brick column at the peak: its two faces reach sigma_f one step apart on the
/// moment's plateau), a line of faces opens through the thickness, and the edge piece comes
/// free. Measured (session 24): with 20 m/s (Gagnon, Williams & Sinha 1999 measured 3.6-20.5
/// m/s on average in sea-ice beams, at most 30-62 m/s) 4 faces on the lines x = 8.5 and
/// 9.0 m with h/2 bricks, 8 on x = 8.5 and 8.75 m with h/4; the same two lines at 3.6, 10 and
/// 62 m/s. Released at once (`check_mesh`) the same strips open 14 faces on 11 lines and 28 on
/// 12, the farthest 6.6 and 6.4 m from x_m.
fn check_release(layers: usize, crack_speed: f64) {
    let a = H / layers as f64;
    let x_m = peak_station();
    let out = run(layers, 1.04 * breaking_load(), Some(crack_speed), None);
    let mut lines: Vec<f64> = out.opened.iter().map(|&(x, _)| x).collect();
    lines.sort_by(f64::total_cmp);
    lines.dedup();
    println!("{layers} layers, crack speed {crack_speed} m/s: {} faces opened on the lines x = {lines:?} (x_m = {x_m:.3} m), edge piece free {}, energy error {:.2e}", out.opened.len(), out.edge_piece_free, out.energy_error);
    for &(x, z) in &out.opened {
        assert!((x - x_m).abs() <= a + 0.05 * l(), "{layers} layers: a face opened at x = {x}, z = {z}, away from the peak at {x_m}: {:?}", out.opened);
    }
    let through = lines.iter().any(|&line| out.opened.iter().filter(|&&(x, _)| (x - line).abs() < 1e-9).count() == layers);
    assert!(through, "{layers} layers: no crack through the thickness: {:?}", out.opened);
    assert!(out.edge_piece_free, "{layers} layers: the edge piece still shares nodes with the strip");
}

#[test]
fn floating_strip_released_at_the_crack_speed_breaks_once_with_half_thickness_bricks() {
    check_release(2, 20.0);
}

#[test]
fn floating_strip_released_at_the_crack_speed_breaks_once_with_quarter_thickness_bricks() {
    check_release(4, 20.0);
}

#[test]
fn floating_strip_breaks_at_the_beam_load_with_half_thickness_bricks() {
    check_mesh(2, None);
}

#[test]
fn floating_strip_breaks_at_the_beam_load_with_quarter_thickness_bricks() {
    check_mesh(4, None);
}

/// The nonlocal trigger (`fe::nonlocal`) at r = h, 2 and 4 bricks: the moment peak is smooth
/// over r (within 0.1 % of M_max over +-0.05 l, and r = l / 8), so its mean is the local
/// stress and the strip breaks at the beam load, at the peak, as with the local trigger
/// (the same assertions).
#[test]
fn floating_strip_with_the_nonlocal_trigger_breaks_at_the_beam_load_with_half_thickness_bricks() {
    check_mesh(2, Some(H));
}

#[test]
fn floating_strip_with_the_nonlocal_trigger_breaks_at_the_beam_load_with_quarter_thickness_bricks() {
    check_mesh(4, Some(H));
}

/// Adds the inclined rigid plate of the bow tests: its outward normal (sin phi, 0, -cos phi)
/// points forward and down (phi = 30 deg from the vertical, the stem's 30 deg from the
/// horizontal), its face passes through `on_face`, it is `half` (half extents; the face is the
/// local -z side) and moves forward at `speed`. Penalty 0.1 (mass-based), Coulomb friction 0.1.
fn add_inclined_plate(sim: &mut Simulation, on_face: [f64; 3], half: [f64; 3], speed: f64) {
    use shipice::fe::contact::{Friction, PenaltyStiffness, RigidContact};
    use shipice::fe::rigid::RigidBody;
    let phi = 30f64.to_radians();
    let n = [phi.sin(), 0.0, -phi.cos()];
    let centre = [0, 1, 2].map(|d| on_face[d] - half[2] * n[d]);
    let mut plate = RigidBody::cuboid("bow", centre, half).unwrap();
    let (c, s) = (phi.cos(), phi.sin());
    // R_y(-phi): local -z goes to n.
    plate.rotation = [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]];
    plate.velocity = [speed, 0.0, 0.0];
    sim.add_rigid_body(plate, RigidContact { body: 0, stiffness: PenaltyStiffness::Mass(0.1), friction: Friction::coulomb(0.1), search_depth: 0.05 });
}

/// Steps to `end`; returns the number of opened faces with a brick among them that the plate
/// pressed in the contact pass before the step (the pass the crack rule reads), and the
/// plate's force (on the plate) when the first face opened.
fn step_counting_pressed(sim: &mut Simulation, end: f64) -> (usize, Option<[f64; 3]>) {
    let (mut pressed, mut seen, mut first) = (0, 0, None);
    while sim.time < end {
        let touched = sim.rigid_touched.clone();
        let hexes = sim.model.mesh.hexes.clone();
        sim.step().unwrap();
        let new = &sim.separation.faces[seen..];
        pressed += new.iter().filter(|f| f.elements.iter().any(|&e| hexes[e as usize].iter().any(|&n| touched[n as usize]))).count();
        if seen == 0 && !new.is_empty() {
            first = Some(sim.rigid_bodies[0].force);
            println!("first opening at {:.4} s, plate force {:?}", sim.time, sim.rigid_bodies[0].force);
        }
        seen = sim.separation.faces.len();
    }
    (pressed, first)
}

/// The strip pushed by a rigid inclined plate, like a bow: its outward normal
/// (sin phi, 0, -cos phi) points forward and down (phi = 30 deg from the vertical, the stem's
/// 30 deg from the horizontal), and it moves forward at `speed`, starting 2 cm before the top
/// corner of the edge. The far end is held in x. Returns the opened faces (as `run`) and
/// whether any brick with a node pressed by the plate opened a face.
fn bow_push(layers: usize, speed: f64, crack_in_rigid_contact: bool, end: f64) -> (Vec<(f64, f64)>, usize, f64) {
    let mut m = model(layers, 0.0);
    m.loads.clear();
    let x_far = m.mesh.coords.iter().map(|p| p[0]).fold(f64::MIN, f64::max);
    let far = m.mesh.nodes_where(|p| (p[0] - x_far).abs() < 1e-9);
    m.velocity_bcs.push(VelocityBc { name: "far end".into(), nodes: far, components: [true, false, false], velocity: [0.0; 3], ramp_time: 0.0 });
    let coords = m.mesh.coords.clone();
    let hexes0 = m.mesh.hexes.clone();
    let a = H / layers as f64;
    let mut sim = Simulation::new(m, 1).unwrap();
    sim.watchdog.max_energy_error = 0.5;
    sim.crack_in_rigid_contact = crack_in_rigid_contact;
    let top = H - RHO_I / RHO_W * H;
    add_inclined_plate(&mut sim, [-0.02, 0.5 * a, top], [4.0, 0.5 * a + 1.0, 1.0], speed);
    let (pressed, first) = step_counting_pressed(&mut sim, end);
    let centre = |e: u32, axis: usize| hexes0[e as usize].iter().map(|&n| coords[n as usize][axis]).sum::<f64>() / 8.0;
    let opened = sim.separation.faces.iter().map(|f| (0.5 * (centre(f.elements[0], 0) + centre(f.elements[1], 0)), centre(f.elements[0], 2))).collect();
    (opened, pressed, first.map_or(0.0, |f| f[2]) / a)
}

/// A block of ice on a fixed base, crushed at a top edge by the inclined plate of `bow_push`
/// (no water, no gravity), its tensile strength a tenth of its yield stress. Returns the
/// number of faces opened by bricks pressed by the plate (`bow_push`), all opened faces, and
/// the plate's force.
fn edge_crush(crack_in_rigid_contact: bool, end: f64) -> (usize, usize, f64) {
    let a = 0.5;
    let mesh = mesh::block([0.0, 0.0, 0.0], [4.0 * a, 2.0 * a, 2.0 * a], [4, 2, 2]).unwrap();
    let base = mesh.nodes_where(|p| p[2].abs() < 1e-9);
    let ice = cracking_ice(5.0e9, 2.0e6, 2.0e5);
    let m = Model {
        mesh,
        material: MaterialModel::ElasticPlasticFailure(ice),
        density: RHO_I,
        kernel: PHYSICAL_KERNEL,
        time_step_scale: 0.9,
        time_step_growth: shipice::fe::model::TIME_STEP_GROWTH,
        thickness_inertia: 1.0,
        gravity: [0.0; 3],
        water: None,
        velocity_bcs: vec![VelocityBc::fixed("base", base)],
        loads: vec![],
        mass_damping: 0.0,
        initial_velocity: [0.0; 3],
    };
    let mut sim = Simulation::new(m, 1).unwrap();
    sim.watchdog.max_energy_error = 0.5;
    sim.crack_in_rigid_contact = crack_in_rigid_contact;
    // The chips at the contact come off between the block's layers (its faces across zeta).
    sim.crack_between_layers = true;
    add_inclined_plate(&mut sim, [-0.002, a, 2.0 * a], [2.0, 2.0, 1.0], 0.5);
    let (pressed, _) = step_counting_pressed(&mut sim, end);
    (pressed, sim.separation.faces.len(), sim.rigid_bodies[0].force.iter().map(|f| f * f).sum::<f64>().sqrt())
}

/// Static reference for the bow push: the plate's force on the ice is F_n (n + mu t), t =
/// (cos phi, 0, sin phi) the plate's slope the ice slides down, so F_h / F_v =
/// (sin phi + mu cos phi) / (cos phi - mu sin phi) = 0.719 (measured on the plate: 998.6 /
/// 1389.1 = 0.719). F_h acts at the top corner, h/2 above the mid-plane: an end moment
/// M0 = F_h h/2 of the other sign, whose moment e^(-beta x) (cos beta x + sin beta x) M0 is
/// 0.6448 M0 at x_m (Hetényi). The top fibre at x_m reaches sigma_f at
/// q_v = sigma_f h^2 / 6 / (M_max/q - 0.6448 (F_h/F_v) h/2) = 1.068 q_f. The axial force is
/// 1e-3 of the strip's buckling load 2 sqrt(k D) and changes nothing.
fn bow_reference() -> f64 {
    let (phi, mu) = (30f64.to_radians(), 0.1);
    let ratio = (phi.sin() + mu * phi.cos()) / (phi.cos() - mu * phi.sin());
    let x = peak_station() * beta();
    let end_moment = (-x).exp() * (x.cos() + x.sin());
    SIGMA_F * H * H / 6.0 / (moment_per_load() - end_moment * ratio * 0.5 * H)
}

/// The strip pushed down and forward by an inclined plate at 0.02 m/s, with the default rule
/// (`fe.material.crack_in_rigid_contact = false`): it breaks by bending where the hogging
/// moment peaks, not at the plate. Tolerance: the vertical line load at the first opening is
/// within -3 / +15 % of `bow_reference`; measured +7.4 % (1.1467 q_f against 1.0678 q_f) at
/// 0.02 m/s and +13.9 % at 0.05 m/s, so the excess is the loading rate's (the damped strip lags
/// the load, as the ramp's 1.030 q_f above). The first face opens on the top layer at the node
/// line next to x_m (9.0 m here, x_m = 8.886 m), and no brick pressed by the plate opens a face.
#[test]
fn floating_strip_pushed_by_an_inclined_plate_breaks_by_bending() {
    let a = 0.5;
    let (opened, pressed, q) = bow_push(2, 0.02, false, 6.0);
    let reference = bow_reference();
    println!(
        "bow push: q_v at the first opening {q:.1} N/m, static reference {reference:.1} N/m ({:.4} q_f), ratio {:.4}; {} faces, {pressed} by pressed bricks, first {:?}",
        reference / breaking_load(),
        q / reference,
        opened.len(),
        &opened[..opened.len().min(4)]
    );
    assert!(q / reference > 0.97 && q / reference < 1.15, "line load at the first opening {q} N/m against {reference} N/m");
    let &(x_first, z_first) = opened.first().expect("the strip did not break");
    assert!((x_first - peak_station()).abs() <= a + 0.05 * l(), "first face at x = {x_first}");
    assert!((z_first - (H - RHO_I / RHO_W * H - 0.5 * a)).abs() < 1e-9, "first face at z = {z_first}, not in the top layer");
    assert_eq!(pressed, 0, "a brick pressed by the plate opened a face");
}

/// The rule of `fe.material.crack_in_rigid_contact` (docs/fe-model.md, "separate"): an ice
/// block (4 x 2 x 2 bricks of 0.5 m on a fixed base) crushed at a top edge by the inclined
/// plate at 0.5 m/s, tensile strength a tenth of the yield stress. With cracks allowed at the
/// contact, the pressed bricks chip off within 0.01 s and the plate loses contact (measured:
/// 4 faces of pressed bricks, plate force 0); with the default, no face of a pressed brick
/// opens over 0.04 s, the contact holds (plate force 0.98 MN at 0.04 s, the crushing of
/// the edge), and the block still cracks away from it (21 faces).
#[test]
fn bricks_pressed_by_a_rigid_body_crush_instead_of_chipping() {
    let (pressed, all, force) = edge_crush(true, 0.01);
    println!("cracks at the contact: {all} faces, {pressed} of pressed bricks, plate force {force:.0} N");
    assert!(pressed > 0, "the pressed bricks did not chip with cracks allowed at the contact");
    let (pressed, all, force) = edge_crush(false, 0.04);
    println!("default: {all} faces, {pressed} of pressed bricks, plate force {force:.0} N");
    assert_eq!(pressed, 0, "a pressed brick opened a face");
    assert!(all > 0, "the block did not crack away from the contact either");
    assert!(force > 5e5, "the contact did not hold: plate force {force} N");
}
