//! Builds an FE model from a case file.
//!
//! `plate_bending` (the embedded default case): a floating ice plate `fe.plate.length` x
//! `fe.plate.width` x `ice.thickness`, at its floating draught rho_i h / rho_w, clamped at
//! x = 0 (`clamp_root`), and pushed down at `push_speed` over the last `push_length` of its
//! top surface: a bow pressing on a cantilevered ice edge. Gravity and the buoyancy foundation
//! act; the ice is the seed 002 Table 3 material unless the case says otherwise.
//! `block`: the same ice body without water, its bottom fixed and its whole top pressed down at
//! `push_speed` (uniaxial compression between rigid platens: yield, crushing and erosion).
//! `cone`: the cone-indentation check of seed 002 section 2: an ice cone (`fe.cone`, voxel
//! mesh of `fe.element_size` cubes with their diagonal on the cone axis, base nodes fixed) crushed by a rigid square plate that
//! starts `gap` above the tip and moves down the axis at `speed`, with eroding penalty contact
//! (`fe.contact`). No water.
//! `ship`: a rigid hull (`ship.hull_file`, else the parametric MT Uikku) towed at `ship.speed`
//! into a floating ice sheet (level ice, or an open channel of width gamma B), with eroding
//! hull-ice contact and ice-ice self-contact; see `ship` and docs/fe-model.md "Ship in ice".

use std::path::Path;

use crate::case::{Case, TensileFailure, Erosion, FarEdges, HourglassForm as CaseHourglass, MaterialModel as CaseMaterial, PenaltyForm, Scenario};
use crate::fe::contact::{Friction, PenaltyStiffness, RigidContact};
use crate::fe::element::{HourglassForm, KernelParams};
use crate::fe::material::{Elastic, ElasticPlasticFailure, TensileResponse};
use crate::fe::mesh::{block, block_on_lines, uniform_lines, voxel_cone, Mesh, MeshError, VoxelGrid};
use crate::fe::hex8::Vec3;
use crate::fe::rigid::RigidBody;
use crate::fe::cohesive::CohesiveLaw;
use crate::fe::crack_release::CrackRelease;
use crate::fe::self_contact::SelfContactParams;
use crate::fe::model::{MaterialModel, Model, VelocityBc};
use crate::fe::nonlocal::NonlocalTrigger;
use crate::fe::water::Water;

/// Time over which the prescribed push speed ramps up from rest, s.
pub const PUSH_RAMP_TIME: f64 = 0.02;

pub fn material(case: &Case) -> MaterialModel {
    let m = &case.fe.material;
    match m.model {
        CaseMaterial::Elastic => MaterialModel::Elastic(Elastic { bulk: m.bulk_modulus, shear: m.shear_modulus }),
        CaseMaterial::ElasticPlasticFailure => MaterialModel::ElasticPlasticFailure(ElasticPlasticFailure {
            bulk: m.bulk_modulus,
            shear: m.shear_modulus,
            yield_stress: m.yield_stress,
            hardening: m.hardening_modulus,
            failure_strain: m.failure_strain,
            cutoff_pressure: m.cutoff_pressure,
            tensile_strength: tensile_strength(case),
            tensile_response: match m.tensile_failure {
                TensileFailure::Crack => TensileResponse::Crack { friction: case.fe.contact.self_friction },
                TensileFailure::Separate => TensileResponse::Separate,
                TensileFailure::None | TensileFailure::FlexuralStrength => TensileResponse::Fail,
            },
        }),
    }
}

/// Principal-stress failure of the FE ice (`fe.material.tensile_failure`), sampled where the
/// element can see the extreme fibre: with the physical hourglass form at the brick's corners
/// (centre stress plus the bending of its hourglass modes, `element::corner_tension`), so at
/// sigma_f itself; with the viscous and stiffness forms at the centre only, where in linear
/// bending of n layers the outer layer's centre sits at (n-1)/n of the half-thickness, so at
/// sigma_f (n-1)/n.
pub fn tensile_strength(case: &Case) -> f64 {
    match case.fe.material.tensile_failure {
        TensileFailure::None => f64::INFINITY,
        TensileFailure::FlexuralStrength | TensileFailure::Crack | TensileFailure::Separate if case.fe.hourglass.form == CaseHourglass::Physical => case.ice.flexural_strength,
        TensileFailure::FlexuralStrength | TensileFailure::Crack | TensileFailure::Separate => {
            let n = case.fe.layers.max(2) as f64;
            case.ice.flexural_strength * (n - 1.0) / n
        }
    }
}

/// The cohesive law of discrete cracks (`fe::cohesive`): the flexural strength and
/// `ice.fracture_energy`; none without discrete cracks or at zero fracture energy.
pub fn crack_cohesion(case: &Case) -> Option<CohesiveLaw> {
    let g = case.ice.fracture_energy;
    (case.fe.material.tensile_failure == TensileFailure::Separate && g > 0.0).then_some(CohesiveLaw { strength: case.ice.flexural_strength, fracture_energy: g })
}

/// The release of an opened face at `ice.crack_speed` (`fe::crack_release`); none without
/// discrete cracks or at zero speed (the face drops its load at once).
pub fn crack_release(case: &Case) -> Option<CrackRelease> {
    let v = case.ice.crack_speed;
    (case.fe.material.tensile_failure == TensileFailure::Separate && v > 0.0).then_some(CrackRelease { crack_speed: v })
}

/// The nonlocal crack trigger of radius `fe.material.nonlocal_radius` (`fe::nonlocal`); none
/// without discrete cracks or at zero radius (each brick's own corner stress).
pub fn crack_trigger(case: &Case) -> Option<NonlocalTrigger> {
    let r = case.fe.material.nonlocal_radius;
    (case.fe.material.tensile_failure == TensileFailure::Separate && r > 0.0).then(|| NonlocalTrigger::new(r))
}

pub fn kernel(case: &Case) -> KernelParams {
    let fe = &case.fe;
    KernelParams {
        hourglass: match fe.hourglass.form {
            CaseHourglass::Viscous => HourglassForm::Viscous,
            CaseHourglass::Stiffness => HourglassForm::Stiffness,
            CaseHourglass::Physical => HourglassForm::Physical,
        },
        hourglass_coefficient: fe.hourglass.coefficient,
        q_quadratic: fe.bulk_viscosity.quadratic,
        q_linear: fe.bulk_viscosity.linear,
        erode_failed: fe.erosion == Erosion::Erode,
    }
}

fn divisions(length: f64, element_size: f64) -> usize {
    ((length / element_size).round() as usize).max(1)
}

/// In-plane sizes of the ship scenario's sheet: `fe.element_size` in a core, growing
/// geometrically by `fe.sheet.growth` (default 1.2) outside it up to `fe.sheet.max_element_size`
/// (default four times the ice thickness). The floating-plate point load of
/// tests/hertz_floating_plate.rs is within 1.3 % of Hertz's deflection on such a mesh with the
/// sheets' two layers (0.77 h at the load, growth 1.2, cap 4 h; 1.8 % with growth 1.1, cap 2 h,
/// the defaults until session 11).
struct Grading {
    size: f64,
    growth: f64,
    max: f64,
}

impl Grading {
    fn of(case: &Case) -> Grading {
        let sheet = &case.fe.sheet;
        let max = sheet.max_element_size.unwrap_or(4.0 * case.ice.thickness);
        Grading { size: case.fe.element_size, growth: sheet.growth, max }
    }

    /// Elements of the core over a span whose core reaches `core` from its start.
    fn core_elements(&self, core: f64) -> usize {
        (core.max(0.0) / self.size).ceil() as usize
    }

    /// No element grows over a span whose core reaches `core` from its start: growth 1, a cap
    /// below one step of growth, or a core that leaves less than one grown element.
    fn is_uniform_over(&self, span: f64, core: f64) -> bool {
        let rest = span - self.core_elements(core) as f64 * self.size;
        self.growth <= 1.0 || self.max < self.growth * self.size || rest < self.growth * self.size
    }

    /// Node lines from `start` to `end`: elements of `fe.element_size` up to the first line at
    /// or beyond `core` (a coordinate), then sizes size g, size g^2, ... capped at the maximum,
    /// the graded part stretched (by less than one element) to end at `end`, as the plate of
    /// tests/hertz_floating_plate.rs. Uniform (`divisions`) where no element grows.
    fn lines(&self, start: f64, end: f64, core: f64) -> Vec<f64> {
        let span = end - start;
        if self.is_uniform_over(span, core - start) {
            return uniform_lines(start, span, divisions(span, self.size));
        }
        let n_core = self.core_elements(core - start);
        let mut at: Vec<f64> = (0..=n_core).map(|i| i as f64 * self.size).collect();
        let graded_from = n_core as f64 * self.size;
        let mut a = (self.size * self.growth).min(self.max);
        while *at.last().unwrap_or(&0.0) < span - 0.5 * a {
            at.push(at.last().unwrap_or(&0.0) + a);
            a = (a * self.growth).min(self.max);
        }
        let last = *at.last().unwrap_or(&span);
        let stretch = (span - graded_from) / (last - graded_from);
        at.iter().map(|&p| start + if p > graded_from { graded_from + (p - graded_from) * stretch } else { p }).collect()
    }
}

/// A model with the rigid bodies it is in contact with.
pub struct Setup {
    pub model: Model,
    pub bodies: Vec<(RigidBody, RigidContact)>,
}

/// Builds the case's scenario; `hull_path` is `ship.hull_file` resolved against the case
/// file's directory (`LoadedCase::hull_path`), used by the `ship` scenario.
pub fn build(case: &Case, hull_path: Option<&Path>) -> Result<Setup, MeshError> {
    match case.fe.scenario {
        Scenario::PlateBending | Scenario::Block => Ok(Setup { model: plate_or_block(case)?, bodies: Vec::new() }),
        Scenario::Cone => cone(case),
        Scenario::Ship => ship(case, hull_path),
    }
}

/// The contact interface of the case (`fe.contact`; friction defaults to `ice.friction`).
pub fn contact(case: &Case, search_depth: f64) -> RigidContact {
    let c = &case.fe.contact;
    let stat = c.static_friction.unwrap_or(case.ice.friction);
    RigidContact {
        body: 0,
        stiffness: match c.stiffness {
            PenaltyForm::Mass => PenaltyStiffness::Mass(c.penalty_factor),
            PenaltyForm::Geometric => PenaltyStiffness::Geometric(c.penalty_factor),
        },
        friction: Friction { static_coefficient: stat, dynamic_coefficient: c.dynamic_friction.unwrap_or(stat), decay: c.decay },
        search_depth,
    }
}

/// Ice-ice self-contact settings: search depth half an element (a node is never taken to
/// penetrate the far side of the ice it sits on), Verlet margin a quarter element.
pub fn self_contact(case: &Case) -> SelfContactParams {
    let h = case.fe.element_size.min(case.ice.thickness / case.fe.layers as f64);
    SelfContactParams {
        penalty_factor: case.fe.contact.penalty_factor,
        friction: case.fe.contact.self_friction,
        depth: 0.5 * h,
        margin: 0.25 * h,
    }
}

fn cone(case: &Case) -> Result<Setup, MeshError> {
    let (cone, h) = (&case.fe.cone, case.fe.element_size);
    let mesh = voxel_cone(cone.radius, cone.height, h, VoxelGrid::DiagonalUp)?;
    let tip = mesh.coords.iter().map(|p| p[2]).fold(f64::NEG_INFINITY, f64::max);
    let base = mesh.node_sets.get("base").cloned().unwrap_or_default();
    let mut model = ice_model(case, mesh);
    model.velocity_bcs.push(VelocityBc::fixed("base", base));
    // The plate is a box two elements thick: deeper than the contact search depth (one
    // element), so a node inside it is always found on the side it entered.
    let half_thickness = 2.0 * h;
    let half = 0.5 * cone.plate_size;
    let mut plate = RigidBody::cuboid("plate", [0.0, 0.0, tip + cone.gap + half_thickness], [half, half, half_thickness])
        .map_err(|e| MeshError(e.to_string()))?;
    plate.velocity = [0.0, 0.0, -cone.speed];
    Ok(Setup { model, bodies: vec![(plate, contact(case, h))] })
}
fn plate_or_block(case: &Case) -> Result<Model, MeshError> {
    let plate = &case.fe.plate;
    let h = case.ice.thickness;
    let rho_i = case.ice_density_fe();
    let floating = case.fe.scenario == Scenario::PlateBending;
    let z_bottom = if floating { case.water.level - rho_i / case.water.density * h } else { 0.0 };
    let n = [
        divisions(plate.length, case.fe.element_size),
        divisions(plate.width, case.fe.element_size),
        case.fe.layers,
    ];
    let mut mesh = block([0.0, -0.5 * plate.width, z_bottom], [plate.length, plate.width, h], n)?;
    let tol = 1e-6 * case.fe.element_size;
    let top = z_bottom + h;
    let mut velocity_bcs = Vec::new();
    let pushed = if floating {
        let start = plate.length - plate.push_length;
        mesh.nodes_where(|p| (p[2] - top).abs() < tol && p[0] >= start - tol)
    } else {
        mesh.nodes_where(|p| (p[2] - top).abs() < tol)
    };
    let supported = if floating {
        if plate.clamp_root { mesh.nodes_where(|p| p[0].abs() < tol) } else { Vec::new() }
    } else {
        mesh.nodes_where(|p| (p[2] - z_bottom).abs() < tol)
    };
    if !supported.is_empty() {
        mesh.node_sets.insert("support".into(), supported.clone());
        velocity_bcs.push(VelocityBc::fixed("support", supported));
    }
    mesh.node_sets.insert("pushed".into(), pushed.clone());
    velocity_bcs.push(VelocityBc {
        name: "pushed".into(),
        nodes: pushed,
        components: [false, false, true],
        velocity: [0.0, 0.0, -plate.push_speed],
        ramp_time: PUSH_RAMP_TIME,
    });
    Ok(Model {
        water: floating.then_some(Water {
            density: case.water.density,
            level: case.water.level,
            gravity: case.run.gravity,
            drag_coefficient: case.water.drag_coefficient,
        }),
        velocity_bcs,
        ..ice_model(case, mesh)
    })
}

/// An ice body of the case's material and kernel settings, with gravity and nothing else.
fn ice_model(case: &Case, mesh: Mesh) -> Model {
    Model {
        time_step_scale: case.fe.time_step_scale,
        time_step_growth: case.fe.time_step_growth,
        gravity: [0.0, 0.0, -case.run.gravity],
        ..Model::new(mesh, material(case), case.ice_density_fe(), kernel(case))
    }
}

/// Name of the hull body in the `ship` scenario (its time-history columns are `hull_*`).
pub const HULL: &str = "hull";

/// Characteristic length of the floating sheet, l_c = (E h^3 / (12 (1 - nu^2) rho_w g))^(1/4)
/// (D = E h^3 / (12 (1 - nu^2)) and k = rho_w g of models.md 3; l_c = (D/k)^(1/4), Hetenyi 1946), m, with the FE ice's own E and nu (`FeMaterial`): the length
/// over which an edge load bends the sheet (its deflection decays as exp(-x / (sqrt 2 l_c))).
pub fn characteristic_length(case: &Case) -> f64 {
    let m = &case.fe.material;
    let (e, nu, h) = (m.youngs_modulus(), m.poisson_ratio(), case.ice.thickness);
    (e * h.powi(3) / (12.0 * (1.0 - nu * nu) * case.water.density * case.run.gravity)).powf(0.25)
}

/// Length (along x, from the ice edge) and width of the ice sheet, m. Defaults (docs/fe-model.md
/// "Ship in ice"): the stem's path bow_gap + v T plus 2 l_c of intact ice ahead of the final stem
/// position, and the ship breadth plus 2 l_c on each side, so that the fixed far edges are at
/// least 2 l_c from every load (there the bending field is below exp(-sqrt 2) = 24 % of its
/// peak and falling). Seed 002 modelled 4 L x 2 B of water for 80 s at up to 1 m/s: the ice
/// only needs to cover the hull's path in the simulated time.
pub fn sheet_extent(case: &Case, breadth: f64) -> (f64, f64) {
    let sheet = &case.fe.sheet;
    let lc = characteristic_length(case);
    let path = sheet.bow_in_ice + sheet.bow_gap + case.ship.speed * case.run.end_time;
    (sheet.length.unwrap_or(path + 2.0 * lc), sheet.width.unwrap_or(breadth + 4.0 * lc))
}

/// The rigid hull of the `ship` scenario in its own frame: `ship.hull_file`, else the parametric
/// hull `ship.hull` (default resolution, about 30,000 triangles).
pub fn hull_surface(ship: &crate::case::Ship, hull_path: Option<&Path>) -> Result<crate::hull::TriSurface, MeshError> {
    let surface = match hull_path {
        Some(path) => crate::hull::import(path),
        None => crate::hull::generate(&ship.particulars(), crate::hull::HullResolution::default()),
    };
    surface.map_err(|e| MeshError(format!("hull: {e}")))
}

/// The part of the convex polygon `poly` where sign * p[axis] >= sign * bound
/// (Sutherland-Hodgman, one half-space).
fn clip(poly: Vec<Vec3>, axis: usize, sign: f64, bound: f64) -> Vec<Vec3> {
    let inside = |p: &Vec3| sign * p[axis] >= sign * bound;
    let mut out = Vec::with_capacity(poly.len() + 2);
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        if inside(&a) {
            out.push(a);
        }
        if inside(&a) != inside(&b) {
            let s = (bound - a[axis]) / (b[axis] - a[axis]);
            out.push(std::array::from_fn(|d| a[d] + s * (b[d] - a[d])));
        }
    }
    out
}

/// The corners of every triangle of `surface` clipped to the half-spaces (axis, sign, bound):
/// a convex function's maximum over the clipped surface is at one of them.
fn clipped_corners(surface: &crate::hull::TriSurface, half_spaces: &[(usize, f64, f64)]) -> Vec<Vec3> {
    let v = surface.vertices();
    let mut corners = Vec::new();
    for t in surface.triangles() {
        let mut poly: Vec<Vec3> = t.iter().map(|&i| v[i as usize]).collect();
        for &(axis, sign, bound) in half_spaces {
            poly = clip(poly, axis, sign, bound);
        }
        corners.extend(poly);
    }
    corners
}

/// The foremost x of a closed surface within the band z_lo <= z <= z_hi and outside the open
/// channel, |y| >= y_min (each side of the channel clipped in turn).
pub fn foremost_x_in_band(surface: &crate::hull::TriSurface, z_lo: f64, z_hi: f64, y_min: f64) -> Option<f64> {
    [1.0, -1.0]
        .iter()
        .flat_map(|&side| clipped_corners(surface, &[(2, 1.0, z_lo), (2, -1.0, z_hi), (1, side, side * y_min)]))
        .map(|p| p[0])
        .reduce(f64::max)
}

/// The largest half-breadth |y| of the hull over the part the ice can reach in a run: forward
/// of `x_from` (the foremost point less the stem's travel into the ice) and below `z_top` (the
/// ice's top surface), in the hull's frame. A bow that enters the ice by less than its length
/// meets only this much of the breadth.
pub fn swept_half_breadth(surface: &crate::hull::TriSurface, x_from: f64, z_top: f64) -> f64 {
    clipped_corners(surface, &[(0, 1.0, x_from), (2, -1.0, z_top)]).iter().map(|p| p[1].abs()).fold(0.0, f64::max)
}

/// x of the fore shoulder: the foremost vertex at the full half-breadth (|y| within 1e-3 of its
/// maximum). For the parametric hulls it is the forward end of the parallel midbody; forward of
/// it lies the bow, which breaks the ice; aft of it the ice is only pushed aside and under.
pub fn fore_shoulder_x(surface: &crate::hull::TriSurface) -> f64 {
    let b = surface.vertices().iter().map(|p| p[1].abs()).fold(0.0, f64::max);
    surface.vertices().iter().filter(|p| p[1].abs() >= (1.0 - 1e-3) * b).map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max)
}

/// Ship in ice (seed 002 sections 3-4): a floating ice sheet of 8-node bricks, `fe.element_size`
/// in plane and `fe.layers` through `ice.thickness`, at its equilibrium draught rho_i h / rho_w on
/// the buoyancy foundation with gravity; its near edge at x = 0, its far end at x = length, y
/// centred on the ship's path. Level ice (`channel.width_ratio` = 0) or two intact halves beside
/// an open channel of width gamma B (seed 002 eq. 1; no broken ice in the channel, as in the
/// seed). The far end and the outer sides are fixed in x and y (`fe.sheet.far_edges`); the ice
/// edge and the channel edges are free. The hull, keel `ship.draught` below the water level,
/// centred on y = 0, starts with its foremost point in the ice's depth band and outside the
/// channel (the first point to meet the ice, seed 002: contact within 1 s) `fe.sheet.bow_gap`
/// before the ice edge and is towed at `ship.speed` along +x (prescribed motion, seed 002
/// *BOUNDARY_PRESET_MOTION_RIGID). The whole closed hull is the contact surface (its inside test
/// needs a closed surface; the contact search only visits ice nodes inside the hull's bounding
/// box and hull vertices inside the ice's, so the parts away from the ice cost little).
fn ship(case: &Case, hull_path: Option<&Path>) -> Result<Setup, MeshError> {
    let surface = hull_surface(&case.ship, hull_path)?;
    let (lo, hi) = surface.bounds();
    let breadth = hi[1] - lo[1];
    let (h, es) = (case.ice.thickness, case.fe.element_size);
    let z_bottom = case.water.level - case.ice_density_fe() / case.water.density * h;
    let (length, width) = sheet_extent(case, breadth);
    if !(length.is_finite() && width.is_finite()) {
        return Err(MeshError("ice sheet: no characteristic length without gravity; give fe.sheet.length and fe.sheet.width".into()));
    }
    let channel = case.channel.width_ratio * breadth;
    let side = 0.5 * (width - channel);
    if side < es {
        return Err(MeshError(format!(
            "ice sheet: width {width:.2} m leaves {side:.2} m of ice beside the {channel:.2} m channel, less than one element ({es} m)"
        )));
    }
    // World z -> hull frame: the keel (lowest point) sits ship.draught below the water level.
    let draught = case.ship.draught_or_design();
    let to_hull = draught + lo[2] - case.water.level;
    let fore = foremost_x_in_band(&surface, z_bottom + to_hull, z_bottom + h + to_hull, 0.5 * channel)
        .ok_or_else(|| MeshError(format!("hull: no part of the hull meets the ice (ship.draught = {draught}, channel {channel:.2} m wide)")))?;
    let grading = Grading::of(case);
    let lc = characteristic_length(case);
    // The stem's path in the sheet: its start `bow_in_ice` in and its travel.
    let bow_in_ice = case.fe.sheet.bow_in_ice;
    let travel = case.ship.speed * case.run.end_time;
    let xs = grading.lines(0.0, length, case.fe.sheet.bow_gap + bow_in_ice + travel + lc);
    let zs = uniform_lines(z_bottom, h, case.fe.layers);
    // The refined core across the track: the breadth of the hull that enters the ice (with one
    // element of margin) and l_c / 2 beyond each side, where the breaking arcs (radius about
    // l_c / 2, models.md section 2) reach.
    let y_core = swept_half_breadth(&surface, fore - bow_in_ice - travel - es, z_bottom + h + to_hull) + 0.5 * lc;
    let mut mesh = if channel == 0.0 {
        // An even count puts a node line on y = 0, the stem's plane, where the bow meets the ice
        // first: with an odd one (105 across at 0.8 m) the stem met the ice face between two
        // node lines 0.4 m off it, and test 301 at 0.2 m/s had its first force at 1.26 s, not
        // at bow_gap / v = 0.25 s.
        let ys = if grading.is_uniform_over(0.5 * width, y_core) {
            uniform_lines(-0.5 * width, width, 2 * divisions(0.5 * width, es))
        } else {
            let half = grading.lines(0.0, 0.5 * width, y_core);
            half.iter().rev().map(|y| -y).chain(half[1..].iter().copied()).collect()
        };
        block_on_lines(&xs, &ys, &zs)?
    } else {
        let outer = grading.lines(0.5 * channel, 0.5 * width, y_core);
        let left: Vec<f64> = outer.iter().rev().map(|y| -y).collect();
        let mut m = block_on_lines(&xs, &left, &zs)?;
        m.append(&block_on_lines(&xs, &outer, &zs)?);
        m
    };
    let position = [bow_in_ice - case.fe.sheet.bow_gap - fore, 0.0, -to_hull];
    let mut hull = RigidBody::from_surface(HULL, &surface, position).map_err(|e| MeshError(e.to_string()))?;
    if bow_in_ice > 0.0 {
        mesh = notch(&mesh, &hull, case.fe.sheet.bow_gap);
    }
    let tol = 1e-6 * es;
    let mut velocity_bcs = Vec::new();
    if case.fe.sheet.far_edges == FarEdges::Fixed {
        let edges = mesh.nodes_where(|p| (p[0] - length).abs() < tol || (p[1].abs() - 0.5 * width).abs() < tol);
        mesh.node_sets.insert("far_edges".into(), edges.clone());
        velocity_bcs.push(VelocityBc { name: "far_edges".into(), nodes: edges, components: [true, true, false], velocity: [0.0; 3], ramp_time: 0.0 });
    }
    hull.velocity = [case.ship.speed, 0.0, 0.0];
    hull.bow_from_x = Some(fore_shoulder_x(&surface));
    let model = Model {
        water: Some(Water {
            density: case.water.density,
            level: case.water.level,
            gravity: case.run.gravity,
            drag_coefficient: case.water.drag_coefficient,
        }),
        velocity_bcs,
        thickness_inertia: case.fe.sheet.thickness_inertia,
        ..ice_model(case, mesh)
    };
    // Penetration searched to one layer: a hull point under the sheet is never taken to be
    // behind its top face.
    let depth = es.min(h / case.fe.layers as f64);
    Ok(Setup { model, bodies: vec![(hull, contact(case, depth))] })
}

/// The sheet less the bricks that the hull at its start overlaps (`fe.sheet.bow_in_ice`): every
/// brick with a node inside the hull or within `gap` of its surface. The notch follows the hull
/// to the brick size (a stair of bricks along the flanks, the gap at the closest node); the
/// ice around it is intact, as after a bow that has cut its way in, without the broken pieces.
fn notch(mesh: &Mesh, hull: &RigidBody, gap: f64) -> Mesh {
    let overlapped: Vec<bool> = mesh.coords.iter().map(|&p| hull.overlaps(p, gap)).collect();
    let keep: Vec<usize> = (0..mesh.n_elements()).filter(|&e| !mesh.hexes[e].iter().any(|&n| overlapped[n as usize])).collect();
    crate::fe::mesh::compact(mesh, &keep)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A wedge bow: the foremost point of the band is where its raked stem crosses the top of
    /// the band, and outside a channel where the flared side reaches the channel edge.
    #[test]
    fn foremost_point_of_a_raked_wedge() {
        // Stem line from (10, 0, 0) to (12, 0, 2); sides to (0, +-2, z); closed by the stern
        // face x = 0 and the bottom and top faces.
        let v = vec![[10.0, 0.0, 0.0], [12.0, 0.0, 2.0], [0.0, 2.0, 0.0], [0.0, 2.0, 2.0], [0.0, -2.0, 0.0], [0.0, -2.0, 2.0]];
        let t = vec![[0, 2, 3], [0, 3, 1], [0, 1, 5], [0, 5, 4], [2, 4, 5], [2, 5, 3], [0, 4, 2], [1, 3, 5]];
        let s = crate::hull::TriSurface::new(v, t).unwrap();
        let x = foremost_x_in_band(&s, 0.5, 1.0, 0.0).unwrap();
        assert!((x - 11.0).abs() < 1e-12, "{x}");
        // Outside y = 1 in 0.5 <= z <= 0.8 only the side triangle (stem foot, (0, 2, 0),
        // (0, 2, 2)), the plane x = 10 - 5y, has points: foremost at y = 1, x = 5, inside the
        // triangle (no edge of it enters that region).
        let x = foremost_x_in_band(&s, 0.5, 0.8, 1.0).unwrap();
        assert!((x - 5.0).abs() < 1e-12, "{x}");
        assert!(foremost_x_in_band(&s, 3.0, 4.0, 0.0).is_none());
        assert_eq!(fore_shoulder_x(&s), 0.0);
    }

    /// A level sheet whose width is an odd number of elements (13 m at 1 m) still has a node
    /// line on y = 0, the stem's plane, where the bow meets the ice first.
    #[test]
    fn level_sheet_has_a_node_line_on_the_stem_plane() {
        let text = "mode = \"fe\"\n[fe]\nscenario = \"ship\"\nelement_size = 1.0\n[fe.sheet]\nlength = 6.0\nwidth = 13.0\n";
        let loaded = crate::case::load_str(text, "sheet.toml", &[]).unwrap();
        let setup = build(&loaded.case, None).unwrap();
        let coords = &setup.model.mesh.coords;
        assert!(coords.iter().any(|p| p[1].abs() < 1e-9), "no node on y = 0");
        let across = coords.iter().map(|p| (p[1] * 1e6).round() as i64).collect::<std::collections::BTreeSet<_>>().len() - 1;
        assert_eq!(across % 2, 0, "{across} divisions across");
    }

    /// `fe.sheet.bow_in_ice`: the hull starts in a notch of its own shape. No node of the sheet
    /// lies inside the hull or within `bow_gap` of it, and along node lines across the bow the
    /// innermost node is outside the hull's half-breadth at the ice's top by at most one and a
    /// half elements (the stair of bricks: one element across, and the flank's tan(21 deg) of
    /// an element along x), the same on both sides. Without it nothing is cut.
    #[test]
    fn bow_in_ice_starts_the_hull_in_a_notch_of_its_shape() {
        let text = |d: f64| format!("mode = \"fe\"\n[fe]\nscenario = \"ship\"\nelement_size = 1.0\n[fe.sheet]\nlength = 40.0\nwidth = 40.0\nbow_in_ice = {d}\n");
        let (d, es) = (30.0, 1.0);
        let loaded = crate::case::load_str(&text(d), "notch.toml", &[]).unwrap();
        let setup = build(&loaded.case, None).unwrap();
        let (mesh, hull) = (&setup.model.mesh, &setup.bodies[0].0);
        let gap = loaded.case.fe.sheet.bow_gap;
        assert!(mesh.coords.iter().all(|&p| !hull.overlaps(p, gap * (1.0 - 1e-9))), "a node overlaps the hull at t = 0");
        let surface = hull_surface(&loaded.case.ship, None).unwrap();
        let z_top = mesh.coords.iter().map(|p| p[2]).fold(f64::NEG_INFINITY, f64::max);
        let stem = d - gap;
        let xs = lines_along(&mesh.coords, 0);
        for behind in [3.0, 8.0, 15.0, 25.0] {
            let x = *xs.iter().min_by(|a, b| (*a - (stem - behind)).abs().total_cmp(&(*b - (stem - behind)).abs())).unwrap();
            let local = hull.to_local([x, 0.0, z_top]);
            let half_breadth = swept_half_breadth(&surface, local[0], local[2]);
            let innermost = |sign: f64| {
                let on_line = mesh.coords.iter().filter(|p| (p[0] - x).abs() < 1e-9 && (p[2] - z_top).abs() < 1e-9 && sign * p[1] >= 0.0);
                on_line.map(|p| p[1].abs()).fold(f64::INFINITY, f64::min)
            };
            let (port, starboard) = (innermost(1.0), innermost(-1.0));
            assert!((port - starboard).abs() < 1e-9, "x = {x}: notch edges at {port} and -{starboard}");
            let clearance = port - half_breadth;
            assert!(clearance > 0.0 && clearance <= 1.5 * es, "x = {x} ({behind} m behind the stem): edge {port:.3} m, hull {half_breadth:.3} m");
        }
        let cells = |m: &Mesh| (0..3).map(|axis| lines_along(&m.coords, axis).len() - 1).product::<usize>();
        assert!(mesh.n_elements() < cells(mesh), "nothing cut");
        let whole = build(&crate::case::load_str(&text(0.0), "whole.toml", &[]).unwrap().case, None).unwrap();
        assert_eq!(whole.model.mesh.n_elements(), cells(&whole.model.mesh), "bow_in_ice = 0 cut the sheet");
    }

    /// Distinct node coordinates along one axis.
    fn lines_along(coords: &[Vec3], axis: usize) -> Vec<f64> {
        let set: std::collections::BTreeSet<i64> = coords.iter().map(|p| (p[axis] * 1e9).round() as i64).collect();
        set.into_iter().map(|v| v as f64 * 1e-9).collect()
    }

    /// The graded sheet of test 301 (1.04 m ice, 0.8 m elements, 80 s at 0.2 m/s; l_c = 15.65 m
    /// with the FE ice): 0.8 m over the core (to 0.05 + 16 + l_c ahead; across, to l_c/2 beyond
    /// the 5.3 m half-breadth of the bow's first 16.8 m, the vertices of meshes/uikku.stl forward
    /// of x = 150 - 16.8 m and below the ice's top giving 5.29 m),
    /// then each element at most `growth` times its neighbour (1.2 x the stretch of the graded
    /// part, under 1.06), none above the cap 4 h = 4.16 m, and the sheet ends at its extent.
    /// With growth 1 the mesh is the uniform one.
    #[test]
    fn sheet_is_uniform_in_its_core_and_graded_outside() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("validation/uikku_level_ice/301.toml");
        let graded = crate::case::load(Some(&path), &[]).unwrap().case;
        let lc = characteristic_length(&graded);
        let breadth = 21.0;
        let (length, width) = sheet_extent(&graded, breadth);
        let setup = build(&graded, None).unwrap();
        let coords = &setup.model.mesh.coords;
        let (xs, ys) = (lines_along(coords, 0), lines_along(coords, 1));
        assert!((xs[xs.len() - 1] - length).abs() < 1e-6 && (ys[ys.len() - 1] - 0.5 * width).abs() < 1e-6 && (ys[0] + 0.5 * width).abs() < 1e-6);
        let surface = hull_surface(&graded.ship, None).unwrap();
        let (lo, _) = surface.bounds();
        let z_top = lo[2] + 9.5 + 1.04 * (1.0 - graded.ice_density_fe() / graded.water.density);
        let swept = swept_half_breadth(&surface, 150.0 + lo[0] - 16.8, z_top);
        assert!((5.2..5.6).contains(&swept), "swept half-breadth {swept} m");
        for (lines, core) in [(&xs, 0.05 + 0.2 * 80.0 + lc), (&ys, swept + 0.5 * lc)] {
            let sizes: Vec<(f64, f64)> = lines.windows(2).map(|w| (w[0], w[1] - w[0])).collect();
            for &(at, a) in &sizes {
                if at.abs() < core - 0.8 {
                    assert!((a - 0.8).abs() < 1e-6, "element of {a} m at {at} m inside the core");
                }
                assert!(a < 4.16 * 1.06, "element of {a} m at {at} m above the cap");
            }
            for w in sizes.windows(2) {
                let ratio = (w[1].1 / w[0].1).max(w[0].1 / w[1].1);
                assert!(ratio < 1.2 * 1.06, "sizes {} and {} m at {} m", w[0].1, w[1].1, w[1].0);
            }
            // Along x the graded 15.8 m reach 3.4 m (8 elements), across the cap 4.16 m.
            assert!(sizes.iter().any(|&(_, a)| a > 3.0), "no graded part");
        }
        let uniform = crate::case::load(Some(&path), &["fe.sheet.growth=1".to_string()]).unwrap().case;
        let n_uniform = build(&uniform, None).unwrap().model.mesh.hexes.len();
        // 59 x 104 x 2 uniform; the graded sheet has 48 x 56 x 2 (2.28 times fewer; 51 x 68 x 2
        // with growth 1.1 and the cap 2 h until session 11).
        assert_eq!(n_uniform, 59 * 104 * 2);
        assert_eq!(setup.model.mesh.hexes.len(), 48 * 56 * 2);
    }
}
