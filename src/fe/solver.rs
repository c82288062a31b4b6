//! Explicit central-difference time integration with lumped mass (seed 002 eq. 2-8;
//! Belytschko, Liu & Moran 2000, box 6.1), variable step dt = s * min_e dt_e recomputed every
//! step. One `step()` reads top to bottom:
//!   v(n+1/2) = v(n) + dt/2 a(n); supports; x(n+1) = x(n) + dt v(n+1/2);
//!   element forces and dt_e (parallel, per element); nodal sums in fixed order;
//!   external forces (gravity, water, loads); a(n+1); reactions; work; v(n+1).
//! Results are bit-identical for any thread count: every element writes its own force
//! buffer, nodes sum their elements in element order, and reductions are min/ordered.

use std::time::Instant;

use rayon::prelude::*;

use crate::fe::cohesive::CohesiveLaw;
use crate::fe::contact::{self, Clearance, ContactInput, Revealed, RigidContact};
use crate::fe::crack_release::CrackRelease;
use crate::fe::nonlocal::{BrickSample, NonlocalTrigger};
use crate::fe::element::{self, ElementState, HourglassForm};
use crate::fe::element_pass::{element_loop, PassSummary, EVENT_FAILED, EVENT_NONE, EVENT_TENSION};
use crate::fe::energy::Energies;
use crate::fe::hex8::{self, Vec3};
use crate::fe::mesh::{Face, Incidence, NO_ELEMENT};
use crate::fe::model::{MaterialModel, Model};
use crate::fe::rigid::RigidBody;
use crate::fe::self_contact::{SelfContact, SelfContactParams};
use crate::fe::separation::{self, Separation};
use crate::fe::thickness_inertia::ThicknessInertia;

/// Why a run stopped early.
#[derive(Debug, Clone, PartialEq)]
pub enum SolverError {
    InvertedElement { element: usize, nodes: [u32; 8], volume: f64, time: f64 },
    NotFinite { node: usize, time: f64 },
    EnergyError { error: f64, limit: f64, time: f64 },
    /// `element` controls the stable step; `fraction` is `fe.min_time_step_fraction`.
    TimeStepCollapse { dt: f64, dt0: f64, fraction: f64, element: usize, time: f64 },
    NoLiveElements { time: f64 },
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolverError::InvertedElement { element, nodes, volume, time } => write!(
                f,
                "element {element} (nodes {nodes:?}) inverted (volume {volume:.3e} m^3) at t = {time:.6e} s: the mesh has collapsed there"
            ),
            SolverError::NotFinite { node, time } => {
                write!(f, "non-finite position or velocity at node {node} at t = {time:.6e} s (numerical blow-up)")
            }
            SolverError::EnergyError { error, limit, time } => write!(
                f,
                "energy error {:.2} % exceeds the limit {:.2} % (fe.max_energy_error) at t = {time:.6e} s",
                100.0 * error,
                100.0 * limit
            ),
            SolverError::TimeStepCollapse { dt, dt0, fraction, element, time } => write!(
                f,
                "time step collapsed to {dt:.3e} s, below {fraction} (fe.min_time_step_fraction) of the initial {dt0:.3e} s, at t = {time:.6e} s; element {element} controls it (severely distorted or compressed)"
            ),
            SolverError::NoLiveElements { time } => write!(f, "all elements have eroded at t = {time:.6e} s"),
        }
    }
}
impl std::error::Error for SolverError {}

/// Where the step time goes (wall seconds, accumulated).
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Timing {
    pub steps_s: f64,
    pub elements_s: f64,
    pub contact_s: f64,
    /// The part of `contact_s` spent in the ice-ice self-contact.
    pub self_contact_s: f64,
    /// The solve of the sheet's thickness inertia (`fe::thickness_inertia`).
    pub thickness_inertia_s: f64,
    /// Steps of live bricks, and those of them the four-lane kernel gave (`fe::element_lanes`).
    pub brick_steps: u64,
    pub four_lane_steps: u64,
}

/// Limits of the numerical watchdog.
#[derive(Debug, Clone, Copy)]
pub struct Watchdog {
    pub max_energy_error: f64,
    /// Stop when dt < min_dt_fraction * dt(0).
    pub min_dt_fraction: f64,
}

impl Default for Watchdog {
    fn default() -> Self {
        Watchdog { max_energy_error: 0.05, min_dt_fraction: 1e-3 }
    }
}

pub struct Simulation {
    pub model: Model,
    pub x: Vec<Vec3>,
    pub v: Vec<Vec3>,
    pub a: Vec<Vec3>,
    pub mass: Vec<f64>,
    pub elements: Vec<ElementState>,
    pub time: f64,
    /// The step about to be taken, dt(n+1/2).
    pub dt: f64,
    pub dt_initial: f64,
    /// The step of the penalty stiffnesses k = f m / dt^2 (rigid, ice-ice and crack-closure
    /// contact): the initial step of the lumped mass alone, so that the contact stiffness does
    /// not follow the added thickness inertia (`fe::thickness_inertia`). Rebuilt from the case.
    pub penalty_dt: f64,
    pub steps: u64,
    pub energy: Energies,
    pub watchdog: Watchdog,
    /// Total reaction force of each velocity BC (force the support exerts on the ice), N.
    pub reactions: Vec<Vec3>,
    /// Elements deleted so far.
    pub eroded_count: usize,
    /// Wall time spent in the element pass, the contact pass and the whole steps, s.
    pub timing: Timing,
    /// Rigid bodies and the ice's contact interfaces with them (`add_rigid_body`).
    pub rigid_bodies: Vec<RigidBody>,
    pub contacts: Vec<RigidContact>,
    /// Per body: contact area of the ice surface in the last step, m^2 (exterior face area
    /// weighted by the fraction of its nodes in contact), and the number of nodes in contact.
    pub contact_area: Vec<f64>,
    pub contact_nodes_in_contact: Vec<usize>,
    /// Ice-ice self-contact (`enable_self_contact`) and the number of penetrating nodes in the
    /// last step.
    pub(crate) self_contact: Option<(SelfContactParams, SelfContact)>,
    pub self_contact_nodes: usize,
    pub(crate) contact_nodes: Vec<u32>,
    /// Nodes of the live exterior faces (the self-contact nodes).
    pub(crate) surface_nodes: Vec<u32>,
    pub(crate) node_area: Vec<f64>,
    node_volume: Vec<f64>,
    /// Nodes left with mass but without a live brick (the debris of eroded bricks): having no
    /// faces, the water drags each as a sphere of its volume (`Water::node_drag`).
    pub(crate) orphans: Vec<u32>,
    pub(crate) tangential: Vec<Vec<Vec3>>,
    /// Per body: revealed penetration depth of each ice node and of each body vertex
    /// (`contact` module header; `None` = not in contact in the previous step).
    pub(crate) node_reference: Vec<Vec<Option<Revealed>>>,
    pub(crate) vertex_reference: Vec<Vec<Option<Revealed>>>,
    /// Per rigid body, the Verlet list of its vertices against the ice faces (rebuilt, not
    /// checkpointed).
    vertex_candidates: Vec<contact::VertexCandidates>,
    /// Per body and node: how far the node may move before it is projected on the body again
    /// (`contact` module header, "Clearance"; changes no result, so not checkpointed).
    pub(crate) clearance: Vec<Vec<Clearance>>,
    /// Per node, the node it was split from at first (itself if it never split): copies of one
    /// node are one family.
    pub(crate) family: Vec<u32>,
    pub(crate) f_contact: Vec<Vec3>,
    pub(crate) f_contact_old: Vec<Vec3>,
    pub(crate) in_contact: Vec<bool>,
    /// Per node: pressed by a rigid body in the last contact pass (as a contact node, or as
    /// a corner of a face a rigid vertex entered).
    pub rigid_touched: Vec<bool>,
    /// May a brick with a node pressed by a rigid body open a discrete crack
    /// (`fe.material.crack_in_rigid_contact`)? If not, it crushes as the material's plasticity
    /// and erosion have it (`separate`).
    pub crack_in_rigid_contact: bool,
    /// With discrete cracks: may the faces between a brick's layers (across zeta) open
    /// (`fe.material.crack_between_layers`)? If not, cracks run through the thickness only.
    pub crack_between_layers: bool,
    /// With discrete cracks: the cohesive law of the opened faces' split corners
    /// (`ice.fracture_energy`; None: an opened face carries no tension).
    pub crack_cohesion: Option<CohesiveLaw>,
    /// With discrete cracks: the release of an opened face over the time a crack crosses it
    /// (`ice.crack_speed`; None: at once).
    pub crack_release: Option<CrackRelease>,
    /// With discrete cracks: the mean over a radius that the trigger compares with the strength
    /// (`fe.material.nonlocal_radius`; None: each brick's own corner stress).
    pub crack_trigger: Option<NonlocalTrigger>,
    /// Raw work accumulators: all external forces on the ice (contact included), contact
    /// forces on the ice, and the drivers of the rigid bodies.
    pub(crate) work_on_ice: f64,
    pub(crate) work_contact_on_ice: f64,
    pub(crate) work_drivers: f64,
    incidence: Incidence,
    faces: Vec<Face>,
    /// Faces with exactly one live element, oriented outward of it.
    pub(crate) exterior: Vec<Face>,
    /// Per node, its exterior faces in face order (CSR): the water drag is gathered at the
    /// nodes in the order a serial scatter over the faces would add it.
    pub(crate) exterior_of_node: Incidence,
    /// Water drag of each exterior face in the step (scratch, kept to spare the allocation).
    face_drag: Vec<Option<Vec3>>,
    element_faces: Vec<[u32; 6]>,
    element_force: Vec<[Vec3; 8]>,
    element_buoyancy: Vec<f64>,
    pub(crate) element_event: Vec<u8>,
    /// Principal direction of the elements whose tension asks for a discrete crack this step.
    tension_normal: Vec<Vec3>,
    /// Opened faces and split nodes (`fe.material.tensile_failure = "separate"`).
    pub separation: Separation,
    pub(crate) f_ext: Vec<Vec3>,
    pub(crate) f_ext_old: Vec<Vec3>,
    f_int: Vec<Vec3>,
    reaction: Vec<Vec3>,
    /// Per node and component: index of the prescribing BC, or u32::MAX.
    prescribed: Vec<[u32; 3]>,
    /// The added inertia of the bricks' thickness stretch (`model.thickness_inertia` > 1).
    thickness_inertia: Option<ThicknessInertia>,
    /// Shared so that `step` can run the whole step on a worker of the pool: the parallel
    /// loops inside it then start there, without handing each one over from this thread.
    pool: std::sync::Arc<rayon::ThreadPool>,
}

const FREE: u32 = u32::MAX;
/// Fixed chunk of the ordered parallel sums (independent of the thread count).
const NODE_CHUNK: usize = 4096;

impl Simulation {
    /// Sets up the state at t = 0; `threads = 0` uses all cores.
    pub fn new(model: Model, threads: usize) -> Result<Simulation, crate::fe::mesh::MeshError> {
        model.mesh.check()?;
        let mesh = &model.mesh;
        let n_nodes = mesh.n_nodes();
        let x = mesh.coords.clone();
        let elements: Vec<ElementState> = (0..mesh.n_elements())
            .map(|e| {
                let (_, vol) = hex8::volume_gradient(&mesh.element_coords(e));
                ElementState::new(vol, model.density)
            })
            .collect();
        let (mass, node_volume) = lumped_mass_and_volume(&mesh.hexes, &elements, n_nodes);
        let mut prescribed = vec![[FREE; 3]; n_nodes];
        for (b, bc) in model.velocity_bcs.iter().enumerate() {
            for &n in &bc.nodes {
                for d in 0..3 {
                    if bc.components[d] {
                        prescribed[n as usize][d] = b as u32;
                    }
                }
            }
        }
        let faces = mesh.faces();
        let element_faces = faces_of_elements(&faces, mesh.n_elements());
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| crate::fe::mesh::MeshError(format!("cannot start the thread pool: {e}")))?;
        let pool = std::sync::Arc::new(pool);
        let v = vec![model.initial_velocity; n_nodes];
        let n_elements = mesh.n_elements();
        let mut sim = Simulation {
            incidence: mesh.incidence(),
            x,
            v,
            a: vec![[0.0; 3]; n_nodes],
            mass,
            elements,
            time: 0.0,
            dt: 0.0,
            dt_initial: 0.0,
            penalty_dt: 0.0,
            steps: 0,
            energy: Energies::default(),
            watchdog: Watchdog::default(),
            reactions: vec![[0.0; 3]; model.velocity_bcs.len()],
            eroded_count: 0,
            timing: Timing::default(),
            rigid_bodies: Vec::new(),
            contacts: Vec::new(),
            contact_area: Vec::new(),
            contact_nodes_in_contact: Vec::new(),
            self_contact: None,
            self_contact_nodes: 0,
            contact_nodes: Vec::new(),
            surface_nodes: Vec::new(),
            node_area: vec![0.0; n_nodes],
            node_volume,
            orphans: Vec::new(),
            tangential: Vec::new(),
            node_reference: Vec::new(),
            vertex_reference: Vec::new(),
            vertex_candidates: Vec::new(),
            clearance: Vec::new(),
            family: (0..n_nodes as u32).collect(),
            f_contact: vec![[0.0; 3]; n_nodes],
            f_contact_old: vec![[0.0; 3]; n_nodes],
            in_contact: vec![false; n_nodes],
            rigid_touched: vec![false; n_nodes],
            crack_in_rigid_contact: false,
            crack_between_layers: false,
            crack_cohesion: None,
            crack_release: None,
            crack_trigger: None,
            work_on_ice: 0.0,
            work_contact_on_ice: 0.0,
            work_drivers: 0.0,
            faces,
            exterior: Vec::new(),
            exterior_of_node: Incidence { offsets: Vec::new(), slots: Vec::new() },
            face_drag: Vec::new(),
            element_faces,
            element_force: vec![[[0.0; 3]; 8]; n_elements],
            element_buoyancy: vec![0.0; n_elements],
            element_event: vec![EVENT_NONE; n_elements],
            tension_normal: vec![[0.0; 3]; n_elements],
            separation: Separation::default(),
            f_ext: vec![[0.0; 3]; n_nodes],
            f_ext_old: vec![[0.0; 3]; n_nodes],
            f_int: vec![[0.0; 3]; n_nodes],
            reaction: vec![[0.0; 3]; n_nodes],
            prescribed,
            thickness_inertia: None,
            pool,
            model,
        };
        sim.apply_velocity_bcs(0.0);
        sim.rebuild_exterior();
        sim.rebuild_thickness_inertia();
        // Forces at t = 0 (zero increments), the first acceleration and the first step; with
        // added thickness inertia, first the step of the lumped mass (`penalty_dt`).
        let at_rest = |sim: &mut Simulation| sim.forces(0.0).map(|(dt, _)| sim.model.time_step_scale * dt).map_err(|e| crate::fe::mesh::MeshError(e.to_string()));
        let s = sim.model.thickness_inertia;
        sim.model.thickness_inertia = 1.0;
        sim.penalty_dt = at_rest(&mut sim)?;
        sim.model.thickness_inertia = s;
        sim.dt = if s > 1.0 { at_rest(&mut sim)? } else { sim.penalty_dt };
        sim.dt_initial = sim.dt;
        sim.energy.kinetic = sim.kinetic_energy();
        sim.energy.initial_kinetic = sim.energy.kinetic;
        sim.energy.kinetic_lag = sim.kinetic_lag(sim.dt);
        sim.energy.initial_kinetic_lag = sim.energy.kinetic_lag;
        sim.energy.update_scale();
        Ok(sim)
    }

    /// Adds a rigid body and the ice's penalty contact with it (`contact.body` is set here).
    pub fn add_rigid_body(&mut self, body: RigidBody, mut contact: RigidContact) {
        contact.body = self.rigid_bodies.len();
        let body_vertices = body.surface.vertices().len();
        self.rigid_bodies.push(body);
        self.contacts.push(contact);
        self.contact_area.push(0.0);
        self.contact_nodes_in_contact.push(0);
        self.tangential.push(vec![[0.0; 3]; self.x.len()]);
        self.node_reference.push(vec![None; self.x.len()]);
        self.vertex_reference.push(vec![None; body_vertices]);
        self.vertex_candidates.push(contact::VertexCandidates::default());
        self.clearance.push(vec![Clearance::NONE; self.x.len()]);
    }

    /// Whether nodes have split (discrete cracks): the contacts then reveal depth jumps
    /// (`contact` module header).
    fn split_any(&self) -> bool {
        !self.separation.parents.is_empty()
    }

    /// Whether the ice surface has changed (bricks eroded or nodes split). The contacts whose
    /// target is an ice face (rigid vertices on ice faces, ice-ice) then reveal penetrations:
    /// erosion exposes faces behind which a hull vertex or an ice node already sits, deeper
    /// than its motion allows (the hull's edges and crushed bricks pass between nodes
    /// undetected). Pushing such a depth at once put 0.1-0.2 GN on one node of Aalto test 403
    /// at 0.8 m and sent it off at 200-300 m/s (validation/uikku_level_ice/README.md, session
    /// 16). The nodes against the rigid surface need no such rule: erosion does not move it.
    fn surface_changed(&self) -> bool {
        self.split_any() || self.eroded_count > 0
    }

    /// Whether any contact (rigid bodies or ice-ice) is active.
    fn has_contact(&self) -> bool {
        !self.contacts.is_empty() || self.self_contact.is_some()
    }

    /// Rebuilds of the ice-ice contact's candidate lists so far (0 without self-contact).
    pub fn self_contact_rebuilds(&self) -> u64 {
        self.self_contact.as_ref().map_or(0, |(_, sc)| sc.rebuilds())
    }

    /// Rebuilds of the rigid vertices' candidate lists so far, all bodies together.
    pub fn vertex_list_rebuilds(&self) -> u64 {
        self.vertex_candidates.iter().map(contact::VertexCandidates::rebuilds).sum()
    }

    /// Turns on ice-ice eroding self-contact.
    pub fn enable_self_contact(&mut self, params: SelfContactParams) {
        self.self_contact = Some((params, SelfContact::default()));
    }

    /// One explicit step of size `self.dt`.
    pub fn step(&mut self) -> Result<(), SolverError> {
        let started = Instant::now();
        let pool = self.pool.clone();
        let result = pool.install(|| self.advance());
        self.timing.steps_s += started.elapsed().as_secs_f64();
        result
    }

    fn advance(&mut self) -> Result<(), SolverError> {
        let dt = self.dt;
        let t_half = self.time + 0.5 * dt;
        let t_new = self.time + dt;
        // 1. Half-step velocity (supports prescribe theirs) and new positions.
        let (bcs, prescribed) = (&self.model.velocity_bcs, &self.prescribed);
        let (x, v, a) = (&mut self.x, &mut self.v, &self.a);
        self.pool.install(|| {
            x.par_iter_mut().zip(v.par_iter_mut()).zip(a.par_iter()).zip(prescribed.par_iter()).for_each(
                |(((x, v), a), pr)| {
                    for d in 0..3 {
                        v[d] = match pr[d] {
                            FREE => v[d] + 0.5 * dt * a[d],
                            b => bcs[b as usize].velocity[d] * bcs[b as usize].factor(t_half),
                        };
                        x[d] += dt * v[d];
                    }
                },
            )
        });
        let forces_old: Vec<(Vec3, Vec3)> = self.rigid_bodies.iter().map(|b| (b.force, b.moment)).collect();
        for body in &mut self.rigid_bodies {
            body.advance(dt);
        }
        // 2. Forces and accelerations at t(n+1).
        std::mem::swap(&mut self.f_ext, &mut self.f_ext_old);
        std::mem::swap(&mut self.f_contact, &mut self.f_contact_old);
        let (dt_min, dt_element) = self.forces(dt)?;
        self.time = t_new;
        // 3. External work over the step (trapezoidal, dx = dt v(n+1/2)), full-step velocity,
        //    kinetic energy; chunked so the sums do not depend on the thread count.
        let (bcs, prescribed) = (&self.model.velocity_bcs, &self.prescribed);
        let (v, a, m) = (&mut self.v, &self.a, &self.mass);
        let (f_old, f_new) = (&self.f_ext_old, &self.f_ext);
        let (fc_old, fc_new) = (&self.f_contact_old, &self.f_contact);
        let with_contact = !self.contacts.is_empty() || self.self_contact.is_some();
        let partial: Vec<(f64, f64, f64, f64)> = self.pool.install(|| {
            v.par_chunks_mut(NODE_CHUNK)
                .enumerate()
                .map(|(c, vs)| {
                    let (mut work, mut contact_work, mut kinetic, mut lag) = (0.0, 0.0, 0.0, 0.0);
                    for (i, v) in vs.iter_mut().enumerate() {
                        let n = c * NODE_CHUNK + i;
                        for d in 0..3 {
                            work += dt * v[d] * 0.5 * (f_old[n][d] + f_new[n][d]);
                            if with_contact {
                                contact_work += dt * v[d] * 0.5 * (fc_old[n][d] + fc_new[n][d]);
                            }
                            v[d] = match prescribed[n][d] {
                                FREE => {
                                    lag += 0.125 * m[n] * (dt * a[n][d]).powi(2);
                                    v[d] + 0.5 * dt * a[n][d]
                                }
                                b => bcs[b as usize].velocity[d] * bcs[b as usize].factor(t_new),
                            };
                        }
                        kinetic += 0.5 * m[n] * hex8::dot(*v, *v);
                    }
                    (work, contact_work, kinetic, lag)
                })
                .collect()
        });
        for (work, contact_work, _, _) in &partial {
            self.work_on_ice += work;
            self.work_contact_on_ice += contact_work;
        }
        // Work of the drivers of the rigid bodies: they balance the ice's contact force.
        for (body, (f_old, m_old)) in self.rigid_bodies.iter().zip(&forces_old) {
            let f = hex8::add(body.force, *f_old).map(|a| 0.5 * a);
            let m = hex8::add(body.moment, *m_old).map(|a| 0.5 * a);
            self.work_drivers -= dt * (hex8::dot(f, body.velocity) + hex8::dot(m, body.angular_velocity));
        }
        self.energy.contact = self.work_drivers - self.work_contact_on_ice;
        self.energy.external_work = self.work_on_ice - self.work_contact_on_ice + self.work_drivers;
        self.energy.kinetic = partial.iter().map(|p| p.2).sum();
        self.energy.kinetic_lag = partial.iter().map(|p| p.3).sum();
        if let Some(ti) = &self.thickness_inertia {
            self.energy.kinetic += self.pool.install(|| ti.kinetic_energy_at_solve(&self.v));
            self.energy.kinetic_lag += ti.kinetic_lag(dt);
        }
        self.steps += 1;
        self.energy.update_scale();
        // The step falls at once and grows slowly (`model::TIME_STEP_GROWTH`).
        self.dt = (self.model.time_step_scale * dt_min).min(dt * (1.0 + self.model.time_step_growth));
        self.check(dt_element)?;
        Ok(())
    }

    /// Element forces, external forces (support reactions included, in `f_ext`) and
    /// accelerations at the current x and half-step v. Returns min dt_e and its element.
    fn forces(&mut self, dt: f64) -> Result<(f64, usize), SolverError> {
        let started = Instant::now();
        let pass = self.element_pass(dt);
        self.timing.elements_s += started.elapsed().as_secs_f64();
        self.timing.brick_steps += pass.live as u64;
        self.timing.four_lane_steps += pass.four_lane as u64;
        let (dt_min, dt_element, inverted, failed) = (pass.dt_min, pass.dt_element, pass.inverted, pass.failed);
        self.energy.internal = pass.internal;
        self.energy.hourglass = pass.hourglass;
        self.energy.eroded += pass.eroded_now;
        if let Some((element, volume)) = inverted {
            let time = self.time + dt;
            if volume.is_nan() {
                return Err(SolverError::NotFinite { node: self.first_non_finite_node(), time });
            }
            let nodes = self.model.mesh.hexes[element];
            return Err(SolverError::InvertedElement { element, nodes, volume, time });
        }
        if failed > 0 {
            self.erode_failed();
        }
        if pass.tension > 0 {
            self.separate();
        }
        if pass.live == 0 {
            return Err(SolverError::NoLiveElements { time: self.time + dt });
        }
        let t = self.time + dt;
        // Water drag of the exterior faces in parallel (`None` without water).
        let (x, v, exterior, drag) = (&self.x, &self.v, &self.exterior, &mut self.face_drag);
        drag.clear();
        if let Some(water) = &self.model.water {
            self.pool.install(|| drag.par_extend(exterior.par_iter().map(|face| water.face_drag(face, x, v))));
        }
        // Nodal sums of element forces (in element order), buoyancy and gravity, and the
        // drag of the node's exterior faces (in face order).
        let (inc, ef, eb) = (&self.incidence, &self.element_force, &self.element_buoyancy);
        let (mass, g, drag, node_faces) = (&self.mass, self.model.gravity, &self.face_drag, &self.exterior_of_node);
        let (f_int, f_ext) = (&mut self.f_int, &mut self.f_ext);
        self.pool.install(|| {
            f_int.par_iter_mut().zip(f_ext.par_iter_mut()).enumerate().for_each(|(n, (fi, fe))| {
                let (mut sum, mut up) = ([0.0; 3], 0.0);
                for &slot in inc.of(n) {
                    let (e, k) = ((slot / 8) as usize, (slot % 8) as usize);
                    sum = hex8::add(sum, ef[e][k]);
                    up += eb[e];
                }
                *fi = sum;
                *fe = [mass[n] * g[0], mass[n] * g[1], mass[n] * g[2] + up];
                if !drag.is_empty() {
                    for &k in node_faces.of(n) {
                        if let Some(f) = drag[k as usize] {
                            *fe = hex8::add(*fe, f);
                        }
                    }
                }
            })
        });
        if let Some(water) = &self.model.water {
            for &n in &self.orphans {
                let n = n as usize;
                if let Some(f) = water.node_drag(self.x[n], self.v[n], self.node_volume[n]) {
                    self.f_ext[n] = hex8::add(self.f_ext[n], f);
                }
            }
        }
        for load in &self.model.loads {
            let s = load.factor(t);
            for &n in &load.nodes {
                for d in 0..3 {
                    self.f_ext[n as usize][d] += s * load.force_per_node[d];
                }
            }
        }
        let started = Instant::now();
        self.contact_forces(dt);
        self.release_holds(t);
        self.timing.contact_s += started.elapsed().as_secs_f64();
        // Accelerations; on prescribed components the support supplies the reaction, which
        // counts as an external force.
        let (bcs, prescribed, alpha) = (&self.model.velocity_bcs, &self.prescribed, self.model.mass_damping);
        let (v, a, reaction, mass) = (&self.v, &mut self.a, &mut self.reaction, &self.mass);
        let (f_int, f_ext) = (&self.f_int, &mut self.f_ext);
        self.pool.install(|| {
            a.par_iter_mut().zip(f_ext.par_iter_mut()).zip(reaction.par_iter_mut()).enumerate().for_each(
                |(n, ((a, fe), r))| {
                    for d in 0..3 {
                        fe[d] -= alpha * mass[n] * v[n][d];
                        let f = fe[d] + f_int[n][d];
                        match prescribed[n][d] {
                            FREE => {
                                a[d] = f / mass[n];
                                r[d] = 0.0;
                            }
                            b => {
                                let bc = &bcs[b as usize];
                                a[d] = bc.velocity[d] * bc.factor_rate(t);
                                r[d] = mass[n] * a[d] - f;
                                fe[d] += r[d];
                            }
                        }
                    }
                },
            )
        });
        if let Some(ti) = &mut self.thickness_inertia {
            let started = Instant::now();
            let prescribed = &self.prescribed;
            let free = |n: usize, d: usize| prescribed[n][d] == FREE;
            self.pool.install(|| ti.solve(&self.x, &self.v, dt, &self.mass, free, &mut self.a, &mut self.reaction, &mut self.f_ext));
            self.timing.thickness_inertia_s += started.elapsed().as_secs_f64();
        }
        for (b, bc) in self.model.velocity_bcs.iter().enumerate() {
            let mut total = [0.0; 3];
            for &n in &bc.nodes {
                total = hex8::add(total, self.reaction[n as usize]);
            }
            self.reactions[b] = total;
        }
        Ok((dt_min, dt_element))
    }

    /// Penalty contact of the ice surface with every rigid body: forces into `f_contact` and
    /// `f_ext`, reactions, contact area and node count per body. No contact at t = 0 (the
    /// mass-based stiffness needs a step).
    fn contact_forces(&mut self, dt: f64) {
        if !self.has_contact() {
            return;
        }
        self.f_contact.iter_mut().for_each(|f| *f = [0.0; 3]);
        self.rigid_touched.iter_mut().for_each(|t| *t = false);
        if dt <= 0.0 {
            return;
        }
        let (revealing, surface_changed) = (self.split_any(), self.surface_changed());
        for (c, contact) in self.contacts.iter().enumerate() {
            let body = &self.rigid_bodies[c];
            let inp = ContactInput {
                nodes: &self.contact_nodes,
                x: &self.x,
                v: &self.v,
                mass: &self.mass,
                area: &self.node_area,
                volume: &self.node_volume,
                bulk_modulus: self.model.material.as_dyn().bulk_modulus(),
                dt,
                dt_initial: self.penalty_dt,
                revealing,
            };
            let result = self.pool.install(|| contact::rigid_contact(contact, body, &inp, &mut self.tangential[c], &mut self.node_reference[c], &mut self.clearance[c]));
            let (mut force, mut moment, mut bow, mut count) = ([0.0; 3], [0.0; 3], [0.0; 3], 0);
            for (n, nc) in &result {
                let n = *n as usize;
                if nc.depth > 0.0 {
                    self.in_contact[n] = true;
                    self.rigid_touched[n] = true;
                    count += 1;
                    self.f_contact[n] = hex8::add(self.f_contact[n], nc.force);
                    self.f_ext[n] = hex8::add(self.f_ext[n], nc.force);
                    force = hex8::sub(force, nc.force);
                    moment = hex8::sub(moment, hex8::cross(hex8::sub(self.x[n], body.position), nc.force));
                    if body.on_bow(nc.surface_point) {
                        bow = hex8::sub(bow, nc.force);
                    }
                }
            }
            // Rigid vertices that entered the ice between its nodes.
            let vertex_hits = self.pool.install(|| {
                contact::rigid_vertices_on_faces(contact, body, &self.exterior, &self.surface_nodes, &self.model.mesh.hexes, &self.x, &self.v, &self.mass, dt, self.penalty_dt, surface_changed, &mut self.vertex_reference[c], &mut self.vertex_candidates[c])
            });
            for vc in &vertex_hits {
                force = hex8::add(force, vc.force);
                if body.on_bow(body.to_local(vc.vertex)) {
                    bow = hex8::add(bow, vc.force);
                }
                moment = hex8::add(moment, hex8::cross(hex8::sub(vc.vertex, body.position), vc.force));
                for (k, &m) in vc.face_nodes.iter().enumerate() {
                    let share = vc.force.map(|a| -a * vc.weights[k]);
                    let m = m as usize;
                    self.rigid_touched[m] = true;
                    self.f_contact[m] = hex8::add(self.f_contact[m], share);
                    self.f_ext[m] = hex8::add(self.f_ext[m], share);
                }
            }
            // Summed in fixed chunks, in order: the same for any thread count.
            let (in_contact, x) = (&self.in_contact, &self.x);
            let partial: Vec<f64> = self.pool.install(|| {
                self.exterior
                    .par_chunks(NODE_CHUNK)
                    .map(|faces| {
                        faces
                            .iter()
                            .map(|f| {
                                let k = f.nodes.iter().filter(|&&n| in_contact[n as usize]).count();
                                if k == 0 { 0.0 } else { face_area(f, x) * k as f64 / 4.0 }
                            })
                            .sum::<f64>()
                    })
                    .collect()
            });
            let area: f64 = partial.iter().sum();
            for (n, _) in &result {
                self.in_contact[*n as usize] = false;
            }
            let body = &mut self.rigid_bodies[c];
            body.force = force;
            body.moment = moment;
            body.bow_force = bow;
            self.contact_area[c] = area;
            self.contact_nodes_in_contact[c] = count;
        }
        let started = Instant::now();
        self.ice_ice_contact(dt);
        self.timing.self_contact_s += started.elapsed().as_secs_f64();
    }

    /// The holds of the faces still releasing (`crack_release`), from the total force so far;
    /// they count as contact forces, as the closure springs do.
    fn release_holds(&mut self, time: f64) {
        let Some(release) = self.crack_release else { return };
        if self.separation.faces.is_empty() {
            return;
        }
        let elements = &self.elements;
        let alive = |e: u32| elements[e as usize].alive;
        let (f_int, f_ext) = (&self.f_int, &self.f_ext);
        let total = |n: usize| hex8::add(f_int[n], f_ext[n]);
        let sep = &mut self.separation;
        let holds = release.holds(&sep.faces, &mut sep.holds, &self.model.mesh.hexes, alive, &self.x, &self.mass, total, time);
        for (n, f) in holds {
            let n = n as usize;
            self.f_contact[n] = hex8::add(self.f_contact[n], f);
            self.f_ext[n] = hex8::add(self.f_ext[n], f);
        }
    }

    /// Self-contact forces: node and face nodes get equal and opposite forces; they count as
    /// contact forces on the ice (the contact energy is their negative work).
    fn ice_ice_contact(&mut self, dt: f64) {
        let revealing = self.surface_changed();
        let Some((params, sc)) = self.self_contact.as_mut() else { return };
        let (nodes, faces, hexes) = (&self.surface_nodes, &self.exterior, &self.model.mesh.hexes);
        let family = &self.family;
        let pens = self.pool.install(|| sc.penetrations(params, nodes, faces, hexes, family, &self.x, &self.v, &self.mass, dt, self.penalty_dt, revealing));
        self.self_contact_nodes = pens.len();
        for p in pens {
            let n = p.node as usize;
            self.f_contact[n] = hex8::add(self.f_contact[n], p.force);
            self.f_ext[n] = hex8::add(self.f_ext[n], p.force);
            for (k, &m) in p.face_nodes.iter().enumerate() {
                let share = p.force.map(|a| -a * p.weights[k]);
                self.f_contact[m as usize] = hex8::add(self.f_contact[m as usize], share);
                self.f_ext[m as usize] = hex8::add(self.f_ext[m as usize], share);
            }
        }
        let elements = &self.elements;
        let alive = |e: u32| elements[e as usize].alive;
        let closures = separation::closure_forces(&mut self.separation, hexes, alive, &self.x, &self.v, &self.mass, params, self.crack_cohesion.as_ref(), dt, self.penalty_dt);
        for c in closures {
            for (n, f) in [(c.b as usize, c.force), (c.a as usize, c.force.map(|q| -q))] {
                self.f_contact[n] = hex8::add(self.f_contact[n], f);
                self.f_ext[n] = hex8::add(self.f_ext[n], f);
            }
        }
    }

    /// The parallel element loop.
    fn element_pass(&mut self, dt: f64) -> PassSummary {
        let (x, v, mesh) = (&self.x, &self.v, &self.model.mesh);
        let kernel = self.model.kernel;
        let water = self.model.water;
        let elements = &mut self.elements;
        let forces = &mut self.element_force;
        let buoyancy = &mut self.element_buoyancy;
        let events = (&mut self.element_event[..], &mut self.tension_normal[..]);
        let material = self.model.material;
        let kernel = (kernel, self.model.thickness_inertia);
        self.pool.install(|| match material {
            MaterialModel::Elastic(m) => element_loop(&m, kernel, water.as_ref(), mesh, x, v, dt, elements, forces, buoyancy, events),
            MaterialModel::ElasticPlasticFailure(m) => {
                element_loop(&m, kernel, water.as_ref(), mesh, x, v, dt, elements, forces, buoyancy, events)
            }
        })
    }

    /// Removes failed elements: their energy moves to `eroded`, their mass stays on the nodes,
    /// and faces they shared with a live neighbour become exterior.
    fn erode_failed(&mut self) {
        let mut any = false;
        for e in 0..self.elements.len() {
            if self.element_event[e] == EVENT_FAILED {
                self.element_event[e] = EVENT_NONE;
                if !self.elements[e].alive {
                    self.eroded_count += 1;
                    any = true;
                }
            }
        }
        if any {
            self.rebuild_exterior();
            // The deleted bricks' added thickness inertia goes with them: its kinetic energy
            // (at the half-step velocities) counts as eroded.
            let before = self.thickness_inertia.as_ref().map_or(0.0, |ti| ti.kinetic_energy(&self.x, &self.v));
            self.rebuild_thickness_inertia();
            let after = self.thickness_inertia.as_ref().map_or(0.0, |ti| ti.kinetic_energy(&self.x, &self.v));
            self.energy.eroded += before - after;
        }
    }

    /// Opens the faces that this step's tensions ask for and splits the nodes the opened
    /// faces separate (`separation` module header). Runs after the element pass and before
    /// the nodal sums, so this step's element forces already go to the split nodes.
    fn separate(&mut self) {
        let mut opened_now = Vec::new();
        for (e, normal) in self.tensions() {
            let e = e as usize;
            let elements = &self.elements;
            let alive = |b: u32| elements[b as usize].alive;
            let stress_across = |b: u32, n: Vec3| normal_stress(&elements[b as usize].mp, n);
            let hex = &self.model.mesh.hexes[e];
            let between_layers = self.crack_between_layers;
            let may_open = |f: &Face| between_layers || !separation::between_layers(f, hex);
            let pair = separation::face_to_open(e as u32, normal, &self.element_faces[e], &self.faces, &self.x, alive, may_open, stress_across, &self.separation);
            // A brick pressed by a rigid body crushes rather than cracks, and no crack of a
            // neighbour cuts it off (the field `crack_in_rigid_contact`; docs/fe-model.md,
            // "separate").
            let hexes = &self.model.mesh.hexes;
            let pressed = |b: u32| hexes[b as usize].iter().any(|&n| self.rigid_touched[n as usize]);
            let allowed = |(a, b): (u32, u32)| self.crack_in_rigid_contact || !(pressed(a) || pressed(b));
            let pair = pair.filter(|&p| allowed(p));
            let Some(pair) = pair else { continue };
            // The nonlocal trigger is a plate's: its crack runs through the thickness.
            let column = match self.crack_trigger {
                Some(_) => separation::column_of(pair, normal, &self.element_faces, &self.faces, hexes, &self.x),
                None => Vec::new(),
            };
            for pair in std::iter::once(pair).chain(column) {
                let may = alive(pair.0) && alive(pair.1) && !self.separation.is_open(pair.0, pair.1);
                if !may || !allowed(pair) {
                    continue;
                }
                self.separation.opened.insert(pair);
                let opened_at = self.time;
                self.separation.faces.extend(separation::OpenedFace::between(pair.0, pair.1, hexes).map(|face| separation::OpenedFace { opened_at, ..face }));
                opened_now.push(pair);
            }
        }
        if opened_now.is_empty() {
            return;
        }
        let hexes = &self.model.mesh.hexes;
        let mut candidates: Vec<u32> = opened_now
            .iter()
            .flat_map(|&(a, b)| hexes[a as usize].into_iter().filter(move |n| hexes[b as usize].contains(n)))
            .collect();
        candidates.sort_unstable();
        candidates.dedup();
        let inc = &self.incidence;
        let incident = |n: u32| {
            let slots = &inc.slots[inc.offsets[n as usize] as usize..inc.offsets[n as usize + 1] as usize];
            let mut bricks: Vec<u32> = slots.iter().map(|s| s / 8).collect();
            bricks.dedup();
            bricks
        };
        let elements = &self.elements;
        let alive = |b: u32| elements[b as usize].alive;
        let n_nodes = self.x.len();
        let parents = separation::split_nodes(&candidates, incident, &mut self.model.mesh.hexes, alive, &self.separation, n_nodes);
        if !parents.is_empty() {
            self.add_split_nodes(&parents);
        }
    }

    /// The live bricks whose tension asks for a crack this step and its principal direction,
    /// in brick order: those the element pass flagged, or with `crack_trigger` those whose
    /// mean stress reaches the strength (`nonlocal`). Clears the flags.
    fn tensions(&mut self) -> Vec<(u32, Vec3)> {
        let mut flagged = Vec::new();
        for (e, event) in self.element_event.iter_mut().enumerate() {
            if *event == EVENT_TENSION {
                *event = EVENT_NONE;
                if self.elements[e].alive {
                    flagged.push(e as u32);
                }
            }
        }
        let Some(trigger) = self.crack_trigger.as_mut() else {
            return flagged.into_iter().map(|e| (e, self.tension_normal[e as usize])).collect();
        };
        if flagged.is_empty() {
            return Vec::new();
        }
        let hexes = &self.model.mesh.hexes;
        let elements = &self.elements;
        if !trigger.is_built() {
            trigger.build(hexes, &self.model.mesh.coords, |e| elements[e].volume0);
        }
        let material = self.model.material.as_dyn();
        let e_plate = element::plate_modulus(material.bulk_modulus(), material.shear_modulus());
        let physical = self.model.kernel.hourglass == HourglassForm::Physical;
        let x = &self.x;
        let eligible = |e: u32| {
            let st = &elements[e as usize];
            st.alive && !st.mp.failed && !st.mp.cracked()
        };
        let sample = |e: u32| {
            let st = &elements[e as usize];
            BrickSample {
                alive: st.alive,
                mp: &st.mp,
                hourglass: &st.hourglass_force,
                x: hexes[e as usize].map(|n| x[n as usize]),
                bending: physical && !st.mp.failed && !st.mp.cracked(),
            }
        };
        let strength = material.tensile_strength();
        self.pool.install(|| trigger.tensions(&flagged, eligible, sample, e_plate, strength))
    }

    /// Appends the nodes split from `parents` (the bricks already point at them): each copy
    /// starts with its parent's position, velocity, acceleration, supports and contact
    /// history; the lumped masses and volumes are summed again from the bricks, and the
    /// forces of the last step (read by the trapezoidal work sums) are shared in proportion
    /// to the new masses. Then the topology (incidence, faces, surface) is rebuilt.
    pub(crate) fn add_split_nodes(&mut self, parents: &[u32]) {
        let old_mass = self.mass.clone();
        for &p in parents {
            let p = p as usize;
            self.model.mesh.coords.push(self.model.mesh.coords[p]);
            for list in [&mut self.x, &mut self.v, &mut self.a, &mut self.f_ext_old, &mut self.f_contact_old] {
                list.push(list[p]);
            }
            for list in [&mut self.f_ext, &mut self.f_contact, &mut self.f_int, &mut self.reaction] {
                list.push([0.0; 3]);
            }
            for list in &mut self.tangential {
                list.push(list[p]);
            }
            for list in &mut self.node_reference {
                list.push(list[p]);
            }
            for list in &mut self.clearance {
                list.push(list[p]);
            }
            let new = self.prescribed.len() as u32;
            let root = self.family[p];
            self.family.push(root);
            let prescribed = self.prescribed[p];
            self.prescribed.push(prescribed);
            for (b, bc) in self.model.velocity_bcs.iter_mut().enumerate() {
                if prescribed.contains(&(b as u32)) {
                    bc.nodes.push(new);
                }
            }
            self.in_contact.push(false);
            self.rigid_touched.push(self.rigid_touched[p]);
            self.node_area.push(0.0);
        }
        let n_nodes = self.x.len();
        (self.mass, self.node_volume) = lumped_mass_and_volume(&self.model.mesh.hexes, &self.elements, n_nodes);
        // The split nodes and their copies share the last forces of the node they were before
        // this call (`before`: itself for an old node, its parent's for a copy) by mass.
        let mut sharing: Vec<usize> = parents.iter().map(|&p| p as usize).collect();
        sharing.extend(old_mass.len()..n_nodes);
        sharing.sort_unstable();
        sharing.dedup();
        let mut before: Vec<usize> = (0..n_nodes).collect();
        for (k, &p) in parents.iter().enumerate() {
            before[old_mass.len() + k] = before[p as usize];
        }
        for n in sharing {
            let share = self.mass[n] / old_mass[before[n]];
            self.f_ext_old[n] = self.f_ext_old[n].map(|f| f * share);
            self.f_contact_old[n] = self.f_contact_old[n].map(|f| f * share);
        }
        self.incidence = self.model.mesh.incidence();
        self.faces = self.model.mesh.faces();
        self.element_faces = faces_of_elements(&self.faces, self.elements.len());
        self.separation.parents.extend_from_slice(parents);
        self.rebuild_exterior();
        self.rebuild_thickness_inertia();
    }

    /// The added thickness inertia of the live bricks on the current connectivity
    /// (`fe::thickness_inertia`); none at factor 1.
    pub(crate) fn rebuild_thickness_inertia(&mut self) {
        let s = self.model.thickness_inertia;
        self.thickness_inertia = (s > 1.0).then(|| {
            let element_mass: Vec<f64> = self.elements.iter().map(|e| e.mass).collect();
            let alive: Vec<bool> = self.elements.iter().map(|e| e.alive).collect();
            let prescribed = &self.prescribed;
            ThicknessInertia::new(s, &self.model.mesh.hexes, &element_mass, &alive, &self.mass, |n, d| prescribed[n][d] == FREE)
        });
    }

    fn rebuild_exterior(&mut self) {
        self.vertex_candidates.iter_mut().for_each(contact::VertexCandidates::invalidate);
        let alive = |e: u32| e != NO_ELEMENT && self.elements[e as usize].alive;
        self.exterior = self
            .faces
            .iter()
            .filter_map(|f| match (alive(f.elements[0]), alive(f.elements[1])) {
                (true, false) => Some(*f),
                (false, true) => {
                    let n = f.nodes;
                    Some(Face { nodes: [n[0], n[3], n[2], n[1]], elements: [f.elements[1], f.elements[0]] })
                }
                _ => None,
            })
            .collect();
        // Contact nodes: nodes of the live surface, and the orphans (nodes left without any
        // live element: their mass remains and keeps interacting).
        self.orphans = self.find_orphans();
        self.exterior_of_node = node_faces(&self.exterior, self.x.len());
        self.node_area.iter_mut().for_each(|a| *a = 0.0);
        let mut on_surface = vec![false; self.x.len()];
        for f in &self.exterior {
            let a = face_area(f, &self.x);
            for &n in &f.nodes {
                on_surface[n as usize] = true;
                self.node_area[n as usize] += 0.25 * a;
            }
        }
        if let Some((_, sc)) = self.self_contact.as_mut() {
            sc.invalidate();
        }
        self.surface_nodes = (0..self.x.len() as u32).filter(|&n| on_surface[n as usize]).collect();
        let mut contact = on_surface;
        for &n in &self.orphans {
            contact[n as usize] = true;
        }
        self.contact_nodes = (0..self.x.len() as u32).filter(|&n| contact[n as usize]).collect();
    }

    /// Nodes with mass and no live element, in ascending order.
    pub(crate) fn find_orphans(&self) -> Vec<u32> {
        let mut live_elements = vec![0u32; self.x.len()];
        for (e, st) in self.elements.iter().enumerate() {
            if st.alive {
                for &n in &self.model.mesh.hexes[e] {
                    live_elements[n as usize] += 1;
                }
            }
        }
        (0..self.x.len() as u32).filter(|&n| live_elements[n as usize] == 0 && self.mass[n as usize] > 0.0).collect()
    }

    /// Faces of the live surface (outward for their live element).
    pub fn exterior_faces(&self) -> &[Face] {
        &self.exterior
    }
    /// Face ids of an element.
    pub fn faces_of(&self, element: usize) -> [u32; 6] {
        self.element_faces[element]
    }

    fn apply_velocity_bcs(&mut self, t: f64) {
        for bc in &self.model.velocity_bcs {
            let s = bc.factor(t);
            for &n in &bc.nodes {
                for d in 0..3 {
                    if bc.components[d] {
                        self.v[n as usize][d] = s * bc.velocity[d];
                    }
                }
            }
        }
    }

    pub fn kinetic_energy(&self) -> f64 {
        let added = self.thickness_inertia.as_ref().map_or(0.0, |ti| ti.kinetic_energy(&self.x, &self.v));
        self.v.iter().zip(&self.mass).map(|(v, m)| 0.5 * m * hex8::dot(*v, *v)).sum::<f64>() + added
    }

    /// (1/8) dt^2 a^T M a over the free degrees of freedom (`fe::energy` header).
    fn kinetic_lag(&self, dt: f64) -> f64 {
        let free = |n: usize| (0..3).filter(move |&d| self.prescribed[n][d] == FREE);
        let added = self.thickness_inertia.as_ref().map_or(0.0, |ti| ti.kinetic_lag(dt));
        (0..self.x.len()).map(|n| free(n).map(|d| 0.125 * self.mass[n] * (dt * self.a[n][d]).powi(2)).sum::<f64>()).sum::<f64>() + added
    }

    fn first_non_finite_node(&self) -> usize {
        (0..self.x.len()).find(|&n| !(self.x[n].iter().chain(&self.v[n]).all(|a| a.is_finite()))).unwrap_or(0)
    }

    /// The numerical watchdog; `dt_element` controls the stable step.
    fn check(&self, dt_element: usize) -> Result<(), SolverError> {
        if !self.energy.kinetic.is_finite() || !self.dt.is_finite() {
            return Err(SolverError::NotFinite { node: self.first_non_finite_node(), time: self.time });
        }
        if self.dt < self.watchdog.min_dt_fraction * self.dt_initial {
            let (dt, dt0, fraction, time) = (self.dt, self.dt_initial, self.watchdog.min_dt_fraction, self.time);
            return Err(SolverError::TimeStepCollapse { dt, dt0, fraction, element: dt_element, time });
        }
        let error = self.energy.error();
        if self.steps > 100 && error > self.watchdog.max_energy_error {
            return Err(SolverError::EnergyError { error, limit: self.watchdog.max_energy_error, time: self.time });
        }
        Ok(())
    }

    /// Displacement of every node from the initial mesh.
    pub fn displacement(&self) -> Vec<Vec3> {
        self.x.iter().zip(&self.model.mesh.coords).map(|(x, x0)| hex8::sub(*x, *x0)).collect()
    }
}

/// Node -> exterior face incidence, face indices ascending.
pub(crate) fn node_faces(faces: &[Face], n_nodes: usize) -> Incidence {
    Incidence::from_pairs(n_nodes, faces.iter().enumerate().flat_map(|(k, f)| f.nodes.iter().map(move |&n| (n, k as u32))))
}

/// Lumped nodal mass and volume: 1/8 of each brick's (eroded ones included), summed in
/// element order.
fn lumped_mass_and_volume(hexes: &[[u32; 8]], elements: &[ElementState], n_nodes: usize) -> (Vec<f64>, Vec<f64>) {
    let (mut mass, mut volume) = (vec![0.0; n_nodes], vec![0.0; n_nodes]);
    for (hex, st) in hexes.iter().zip(elements) {
        for &n in hex {
            mass[n as usize] += 0.125 * st.mass;
            volume[n as usize] += 0.125 * st.volume0;
        }
    }
    (mass, volume)
}

/// The six face ids of every element.
fn faces_of_elements(faces: &[Face], n_elements: usize) -> Vec<[u32; 6]> {
    let mut element_faces = vec![[u32::MAX; 6]; n_elements];
    let mut filled = vec![0usize; n_elements];
    for (f, face) in faces.iter().enumerate() {
        for &e in face.elements.iter().filter(|&&e| e != NO_ELEMENT) {
            element_faces[e as usize][filled[e as usize]] = f as u32;
            filled[e as usize] += 1;
        }
    }
    element_faces
}

/// Normal stress n . sigma . n of a material point (tension positive), sigma = s - p I.
fn normal_stress(mp: &crate::fe::material::MaterialPoint, n: Vec3) -> f64 {
    let s = mp.deviator;
    let sn = [s[0] * n[0] + s[3] * n[1] + s[5] * n[2], s[3] * n[0] + s[1] * n[1] + s[4] * n[2], s[5] * n[0] + s[4] * n[1] + s[2] * n[2]];
    hex8::dot(sn, n) - mp.pressure
}

fn face_area(f: &Face, x: &[Vec3]) -> f64 {
    let a = f.area_vector(x);
    hex8::dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fe::element::KernelParams;
    use crate::fe::material::Elastic;
    use crate::fe::mesh::block;

    fn cube_model() -> Model {
        let kernel = KernelParams::default();
        let mesh = block([0.0; 3], [1.0; 3], [2, 2, 2]).unwrap();
        Model::new(mesh, MaterialModel::Elastic(Elastic { bulk: 1e6, shear: 5e5 }), 1.0, kernel)
    }

    #[test]
    fn watchdog_names_the_non_finite_node() {
        let mut sim = Simulation::new(cube_model(), 1).unwrap();
        sim.v[5][1] = f64::NAN;
        match sim.step() {
            Err(SolverError::NotFinite { node, .. }) => assert_eq!(node, 5),
            other => panic!("expected NotFinite, got {other:?}"),
        }
    }

    #[test]
    fn watchdog_detects_time_step_collapse() {
        let mut sim = Simulation::new(cube_model(), 1).unwrap();
        sim.watchdog.min_dt_fraction = 2.0;
        let err = sim.step().unwrap_err();
        assert!(matches!(err, SolverError::TimeStepCollapse { element, .. } if element < 8), "{err:?}");
        let text = err.to_string();
        assert!(text.contains("below 2 (fe.min_time_step_fraction)") && text.contains("element "), "{text}");
    }

    #[test]
    fn inverted_element_is_reported() {
        let mut sim = Simulation::new(cube_model(), 1).unwrap();
        // Drive the top centre node through the bottom of the cube in one step.
        let top_centre = sim.model.mesh.nodes_where(|p| (p[0] - 0.5).abs() < 1e-9 && (p[1] - 0.5).abs() < 1e-9 && p[2] > 0.99)[0];
        sim.v[top_centre as usize] = [0.0, 0.0, -4.0 / sim.dt];
        let err = sim.step().unwrap_err();
        match &err {
            SolverError::InvertedElement { element, nodes, .. } => {
                assert!(nodes.contains(&top_centre) && *nodes == sim.model.mesh.hexes[*element]);
            }
            other => panic!("expected InvertedElement, got {other:?}"),
        }
        assert!(err.to_string().contains(&format!("{top_centre}")), "{err}");
    }

    #[test]
    fn rigid_translation_is_force_free_and_conserves_energy() {
        let mut model = cube_model();
        model.initial_velocity = [1.0, -2.0, 0.5];
        let mut sim = Simulation::new(model, 1).unwrap();
        for _ in 0..50 {
            sim.step().unwrap();
        }
        // Round-off forces only: K * 1e-16 on unit faces over nodal masses of 1/8 kg.
        assert!(sim.a.iter().flatten().all(|a| a.abs() < 1e-6));
        assert!(sim.energy.error() < 1e-12);
    }
}
