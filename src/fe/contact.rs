//! Penalty contact between the ice and rigid bodies (node-to-surface, eroding).
//!
//! Contact nodes are the nodes of the live exterior faces (faces with exactly one live
//! element; re-derived whenever elements erode, so newly exposed ice is contacted at once),
//! plus nodes whose elements have all eroded: their mass remains and keeps interacting
//! (LS-DYNA MAT_013 remark, fe-algorithms.md section 1.2). A node inside a rigid body's closed
//! surface is pushed out along the direction to its closest surface point with
//! f_n = k d (d = penetration depth); near a convex edge, along the blend of the faces'
//! normals there (`EDGE_BLEND`), so that a node on the edge's bisector is pushed along it.
//!
//! Penalty stiffness (fe-algorithms.md section 3):
//! - `Mass`: k = f m / dt0^2 (LS-DYNA SOFT=1-like with DTSTIF = 0, i.e. the initial time step
//!   dt0; OpenRadioss TYPE25 k = m*/dt^2 with STFAC_MDT 0.1): time-step compatible
//!   (omega dt = sqrt(f) < 2 keeps the node-spring stable while dt <= dt0), independent of the
//!   ice modulus, and constant in time so that the penalty spring is conservative; the default
//!   for ice, f = 0.1.
//! - `Geometric`: k = f K A^2 / V (LS-DYNA SOFT=0, f about 0.1) with A the node's share of the
//!   exterior face area and V its share of the element volume.
//! Friction: Coulomb with mu = mu_d + (mu_s - mu_d) exp(-c |v_t|) (LS-DYNA FS, FD, DC), by an
//! elastic predictor with the normal penalty stiffness and a return to mu |f_n|.
//!
//! Revealed penetrations: a node (or rigid vertex) that approaches a surface enters it by at
//! most its normal approach speed times dt in the step it is first found inside. Deeper first
//! penetrations are revealed, not made: erosion exposed a node, or a face, that the rigid body
//! had already passed (its edges between vertices cut through ice faces undetected). Pushing
//! that depth out at once with f = k d releases 1/2 k d^2 into one node (with k = f m/dt0^2, a
//! 1 cm revealed depth gives the node about 60 m/s), so the contact keeps the revealed part as
//! a reference depth d_ref = d_first - v_approach dt and pushes with k (d - d_ref)+; d_ref
//! follows the depth down when the node moves out, and is dropped when contact ends (the idea
//! of LS-DYNA's IGNORE = 1 for initial penetrations, applied to penetrations revealed later).
//! Once nodes have split (`fe::separation`) a point already in contact may find itself behind
//! another face, one a crack has just exposed or turned: then the depth's growth beyond the
//! approach (the depth the motion can have made) is revealed too and joins the reference.
//! Erosion does the same to the contacts whose target is an ice face (rigid vertices on ice
//! faces here, and the ice-ice contact): a vertex in contact with a brick that erodes can find
//! itself deep behind a face of the brick beyond, which the hull's edges had entered
//! undetected. So those contacts reveal jumps once any brick has eroded (the solver's
//! `surface_changed`); the nodes against the rigid surface reveal them only after splits
//! (erosion does not move the rigid surface).
//!
//! Clearance (a broad phase that changes no result): a node found outside a body at distance d,
//! or inside deeper than the search depth by d, cannot reach the contact band (inside, at most
//! the search depth deep) before it has moved d in the body's frame, where the surface stands
//! still and the distance to it is 1-Lipschitz in the position. The node pass keeps, per node,
//! that d and the body-frame position it was measured at, and projects the node again only once
//! it has moved that far: the ice beside and below the hull (within the hull's box, metres from
//! its surface) is then projected every few thousand steps instead of every step.

use parry3d_f64::math::Vector;
use parry3d_f64::query::PointQueryWithLocation;
use rayon::prelude::*;

use crate::fe::hex8::{add, dot, sub, Vec3};
use crate::fe::rigid::RigidBody;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PenaltyStiffness {
    Mass(f64),
    Geometric(f64),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    pub static_coefficient: f64,
    pub dynamic_coefficient: f64,
    /// Exponential decay coefficient c, s/m.
    pub decay: f64,
}

impl Friction {
    pub fn coulomb(mu: f64) -> Self {
        Friction { static_coefficient: mu, dynamic_coefficient: mu, decay: 0.0 }
    }
    pub fn coefficient(&self, slip_speed: f64) -> f64 {
        self.dynamic_coefficient + (self.static_coefficient - self.dynamic_coefficient) * (-self.decay * slip_speed).exp()
    }
}

/// A contact interface between the ice surface and one rigid body.
#[derive(Debug, Clone)]
pub struct RigidContact {
    pub body: usize,
    pub stiffness: PenaltyStiffness,
    pub friction: Friction,
    /// Deepest penetration searched for, m (also the broad-phase margin).
    pub search_depth: f64,
}

/// Per-node contact result of one step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct NodeContact {
    pub force: Vec3,
    pub normal_force: f64,
    pub depth: f64,
    /// Closest point of the body surface, in the body frame.
    pub surface_point: Vec3,
}

/// Everything a contact node needs, gathered by the solver.
pub struct ContactInput<'a> {
    pub nodes: &'a [u32],
    pub x: &'a [Vec3],
    pub v: &'a [Vec3],
    pub mass: &'a [f64],
    /// Node's share of the exterior face area and of the element volume (geometric stiffness).
    pub area: &'a [f64],
    pub volume: &'a [f64],
    pub bulk_modulus: f64,
    pub dt: f64,
    /// The initial time step, for the mass-based stiffness.
    pub dt_initial: f64,
    /// Nodes have split (discrete cracks): depth jumps are revealed (module header).
    pub revealing: bool,
}

/// Revealed-penetration state of one node or vertex in contact (module header).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Revealed {
    /// Reference depth d_ref that does not push, m.
    pub reference: f64,
    /// Depth in the last step, m.
    pub depth: f64,
}

/// The depth that pushes: `depth` less the revealed reference depth (module header). `state`
/// is that of one node or vertex (`None`: not in contact in the previous step); `approach`
/// the depth it can have made in this step (normal approach speed times dt); `first` whether a
/// first contact's excess depth is revealed; `jumps` (nodes have split) whether a jump of the
/// depth beyond `approach` is revealed as well.
pub(crate) fn pushing_depth(state: &mut Option<Revealed>, depth: f64, approach: f64, first: bool, jumps: bool) -> f64 {
    let d_ref = match *state {
        None if first => (depth - approach).max(0.0),
        None => 0.0,
        Some(s) if jumps => (s.reference + (depth - s.depth - approach).max(0.0)).min(depth),
        Some(s) => s.reference.min(depth),
    };
    *state = Some(Revealed { reference: d_ref, depth });
    depth - d_ref
}

/// Contact forces on the candidate nodes of one interface. `tangential` holds the friction
/// state (elastic tangential force) per node and `reference` the revealed depth (module header);
/// both are updated. Returns the nodes the body's surface holds within its search band, with
/// their contact (depth > 0 where they push), in input order.
pub fn rigid_contact(
    c: &RigidContact,
    body: &RigidBody,
    inp: &ContactInput,
    tangential: &mut [Vec3],
    reference: &mut [Option<Revealed>],
    clearance: &mut [Clearance],
) -> Vec<(u32, NodeContact)> {
    let (lo, hi) = body.world_aabb(c.search_depth);
    let inside_box = |p: &Vec3| (0..3).all(|d| p[d] >= lo[d] && p[d] <= hi[d]);
    let (known, friction_state, depth_state) = (&*clearance, &*tangential, &*reference);
    // In parallel; kept are only the nodes with something to do: those measured again (a new
    // clearance), those in the band (a hit), and those leaving it with a contact history to
    // clear. The serial part below then does not visit every surface node each step.
    let history = |n: usize| friction_state[n] != [0.0; 3] || depth_state[n].is_some();
    let probed: Vec<_> = inp
        .nodes
        .par_iter()
        .map(|&n| {
            let n = n as usize;
            let p = inp.x[n];
            if !inside_box(&p) {
                return (n, None, None);
            }
            let local = body.to_local(p);
            if known[n].holds(local) {
                return (n, None, None);
            }
            let (hit, measured) = project_node(body, c.search_depth, local);
            let hit = hit.map(|(depth, local_normal, surface_point)| (depth, body.to_world_vector(local_normal), surface_point));
            (n, hit, Some(measured))
        })
        .filter(|(n, hit, measured)| hit.is_some() || measured.is_some() || history(*n))
        .collect();
    let mut contacts = Vec::new();
    for (n, hit, measured) in probed {
        if let Some(m) = measured {
            clearance[n] = m;
        }
        match hit {
            None => {
                tangential[n] = [0.0; 3];
                reference[n] = None;
            }
            Some((depth, normal, surface_point)) => {
                // The node moves into the body at -(v_rel . n), n pointing out of the body.
                let approach = (-dot(sub(inp.v[n], body.velocity_at(inp.x[n])), normal)).max(0.0) * inp.dt;
                let pushing = pushing_depth(&mut reference[n], depth, approach, true, inp.revealing);
                let contact = NodeContact { depth, surface_point, ..node_force(c, body, inp, n, pushing, normal, &mut tangential[n]) };
                contacts.push((n as u32, contact));
            }
        }
    }
    contacts
}

/// Skin of the clearance measurement beyond the search depth, m: a node farther than this from
/// the contact band is projected again after it has moved this far relative to the body.
const CLEARANCE_SKIN: f64 = 1.0;

/// How far a contact node may move in a body's frame before it can reach the contact band
/// (module header, "Clearance").
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Clearance {
    /// Body-frame position at which `distance` was measured.
    local: Vec3,
    /// Distance to the contact band from there, m; 0: project the node every step.
    distance: f64,
}

impl Clearance {
    pub const NONE: Clearance = Clearance { local: [0.0; 3], distance: 0.0 };

    /// A node outside the body at `distance` from its surface, less 1 nm for the round-off of
    /// the projection.
    fn at(local: Vec3, distance: f64) -> Self {
        Clearance { local, distance: (distance - 1e-9).max(0.0) }
    }

    /// A node that the search-depth projection did not reach: farther than the search depth
    /// from the surface, outside, or inside (then too deep for contact). One projection to the
    /// skin beyond tells how far.
    fn measure(body: &RigidBody, search_depth: f64, local: Vec3) -> Self {
        let q = Vector::new(local[0], local[1], local[2]);
        match body.surface.project_local_point_and_get_location_with_max_dist(q, false, search_depth + CLEARANCE_SKIN) {
            Some((proj, _)) if proj.is_inside => Clearance::at(local, distance(proj.point, q) - search_depth),
            Some((proj, _)) => Clearance::at(local, distance(proj.point, q)),
            None => Clearance::at(local, CLEARANCE_SKIN),
        }
    }

    /// The node, now at `local`, is still clear of the contact band.
    fn holds(&self, local: Vec3) -> bool {
        let d = sub(local, self.local);
        self.distance > 0.0 && dot(d, d) < self.distance * self.distance
    }
}

/// A node at `local` (body frame) against the body's surface: its depth, the body-frame
/// normal out of the body and the closest surface point if it is in the contact band (inside,
/// at most `search_depth` deep), and its clearance.
fn project_node(body: &RigidBody, search_depth: f64, local: Vec3) -> (Option<(f64, Vec3, Vec3)>, Clearance) {
    let q = Vector::new(local[0], local[1], local[2]);
    match body.surface.project_local_point_and_get_location_with_max_dist(q, false, search_depth) {
        Some((proj, (tri, _))) if proj.is_inside => {
            let to_surface = [proj.point.x - q.x, proj.point.y - q.y, proj.point.z - q.z];
            let depth = dot(to_surface, to_surface).sqrt();
            let normal = match edge_blended_normal(body, local, depth, search_depth * EDGE_BLEND) {
                Some(n) => n,
                None if depth > 1e-12 => to_surface.map(|a| a / depth),
                None => {
                    let nrm = body.surface.triangle(tri).normal().unwrap_or(Vector::Z);
                    [nrm.x, nrm.y, nrm.z]
                }
            };
            (Some((depth, normal, [proj.point.x, proj.point.y, proj.point.z])), Clearance::NONE)
        }
        Some((proj, _)) => (None, Clearance::at(local, distance(proj.point, q))),
        None => (None, Clearance::measure(body, search_depth, local)),
    }
}

/// Width of the band, as a fraction of the search depth, in which a node inside a body near a
/// convex edge (the stem line of a hull, the tip of a cone) is pushed along the blend of the
/// faces around it rather than along the closest one alone.
///
/// Why: inside a convex wedge the closest face jumps from one flank to the other on the
/// bisector, so a node on it (an ice sheet's node line on y = 0 meeting the stem) is pushed
/// out through one flank, the side picked by round-off: a lateral force 1 / tan(alpha_e) times
/// the longitudinal one (2.6 for the Uikku's 21 deg), which a symmetric hull and sheet cannot
/// produce (validation/uikku_level_ice/README.md, session 29: Fy 679 kN at R 340 kN, one
/// node). Blending the flanks' normals by how near each is to the closest makes the push
/// continuous across the bisector; the lateral force then grows with the offset at a rate of
/// about F / (EDGE_BLEND search_depth), far below the ice's own lateral stiffness at a node
/// (E times an element length, GN/m), so the node on the bisector stays there and is pushed
/// straight out along it. A tenth of the search depth (5 cm for the Uikku
/// sheets) is a round-off-free width that no flat region notices (module tests).
const EDGE_BLEND: f64 = 0.1;

/// The push direction of a node at `q` (body frame) inside the body: the faces whose plane it
/// is behind with its foot inside them, within `band` of the shallowest of them, weighted by
/// 1 - (s - s_min) / band (s: the node's distance behind the face's plane), summed and
/// normalised. None when no face has the node's foot inside it (the closest point is on an
/// edge or vertex of a concave region: the caller keeps the direction to it).
fn edge_blended_normal(body: &RigidBody, q: Vec3, depth: f64, band: f64) -> Option<Vec3> {
    let mesh = &body.surface;
    // A face with the foot inside it is as far from q as q is behind its plane, so the faces
    // within the depth and the band lie in this box.
    let reach = depth + band;
    let aabb = parry3d_f64::bounding_volume::Aabb::from_half_extents(Vector::new(q[0], q[1], q[2]), Vector::splat(reach));
    let mut behind: Vec<(f64, Vec3)> = Vec::new();
    for t in mesh.bvh().intersect_aabb(&aabb) {
        let tri = mesh.triangle(t);
        let corners = [tri.a, tri.b, tri.c].map(|p| [p.x, p.y, p.z]);
        if let Some((s, _, n)) = crate::fe::self_contact::behind_triangle(q, corners, reach, FOOT_TOLERANCE) {
            behind.push((s, n));
        }
    }
    let s_min = behind.iter().map(|f| f.0).fold(f64::INFINITY, f64::min);
    if !s_min.is_finite() {
        return None;
    }
    let sum = behind.iter().fold([0.0; 3], |acc, &(s, n)| {
        let w = (1.0 - (s - s_min) / band).clamp(0.0, 1.0);
        add(acc, n.map(|k| k * w))
    });
    let len = dot(sum, sum).sqrt();
    (len > 0.0).then(|| sum.map(|k| k / len))
}

/// Barycentric tolerance of the foot-inside test of `edge_blended_normal`: round-off only (a
/// node whose foot is on an edge shared by two faces of one plane counts for both, with the
/// same normal).
const FOOT_TOLERANCE: f64 = 1e-9;

fn distance(a: Vector, b: Vector) -> f64 {
    (a - b).length()
}

fn node_force(c: &RigidContact, body: &RigidBody, inp: &ContactInput, n: usize, depth: f64, normal: Vec3, ft: &mut Vec3) -> NodeContact {
    let k = match c.stiffness {
        PenaltyStiffness::Mass(f) => f * inp.mass[n] / (inp.dt_initial * inp.dt_initial),
        PenaltyStiffness::Geometric(f) => f * inp.bulk_modulus * inp.area[n] * inp.area[n] / inp.volume[n].max(1e-30),
    };
    let fn_mag = k * depth;
    // Tangential slip velocity of the node relative to the body surface.
    let v_rel = sub(inp.v[n], body.velocity_at(inp.x[n]));
    let v_t = sub(v_rel, normal.map(|a| a * dot(v_rel, normal)));
    // Elastic predictor: old tangential force rotated into the current tangent plane, minus
    // k * slip increment; return onto the Coulomb cone.
    let old_t = sub(*ft, normal.map(|a| a * dot(*ft, normal)));
    let mut trial = sub(old_t, v_t.map(|a| a * k * inp.dt));
    let limit = c.friction.coefficient(dot(v_t, v_t).sqrt()) * fn_mag;
    let mag = dot(trial, trial).sqrt();
    if mag > limit && mag > 0.0 {
        trial = trial.map(|a| a * limit / mag);
    }
    *ft = trial;
    NodeContact { force: add(normal.map(|a| a * fn_mag), trial), normal_force: fn_mag, depth, surface_point: [0.0; 3] }
}

/// Barycentric band of the rigid-vertex test: 1e-3 of the triangle, so that a vertex on the
/// diagonal of a warped quad (just outside both of its triangles once they tilt apart) is kept.
const VERTEX_EDGE_TOLERANCE: f64 = 1e-3;

/// A body vertex found behind an ice face: (vertex index, world position, depth, the face
/// triangle's nodes, barycentric weights of the projection, the face's outward normal).
type VertexHit = (usize, Vec3, f64, [u32; 3], [f64; 3], Vec3);

/// A rigid-body vertex inside the ice: `force` acts on the body at `vertex` (world), and
/// its negative on the ice face nodes with `weights`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VertexContact {
    pub vertex: Vec3,
    pub face_nodes: [u32; 3],
    pub weights: [f64; 3],
    pub force: Vec3,
}

/// Verlet list of a rigid body's vertices against the ice faces (`rigid_vertices_on_faces`):
/// for each vertex, the exterior faces it can come through (`self_contact::can_come_through`
/// with the search depth and a margin of half of it) while no ice surface node and no vertex
/// has moved half the margin since the list was built and the surface is unchanged
/// (`invalidate`). A vertex's motion is bounded by |dX| + |R - R0|_F |p| (body-frame distance
/// |p| of the farthest vertex), so a turning hull rebuilds sooner. The per-step search it
/// replaces (the faces within reach of the vertices in the ice's box, hashed every step) took
/// 17 % of a step of test 303 with cracks (876 vertices, 9.8k faces in reach, 16.5k pairs).
/// Not checkpointed: a resumed run builds it afresh and finds the same contacts.
#[derive(Debug, Clone, Default)]
pub struct VertexCandidates {
    /// (vertex, exterior faces in ascending order), vertices ascending.
    pairs: Vec<(usize, Vec<u32>)>,
    built_at: Vec<Vec3>,
    position: Vec3,
    rotation: crate::fe::rigid::Mat3,
    margin: f64,
    /// Largest body-frame distance |p| of a vertex.
    vertex_radius: f64,
    valid: bool,
    rebuilds: u64,
}

impl VertexCandidates {
    /// The ice surface changed (erosion, splits): rebuild at the next call.
    pub fn invalidate(&mut self) {
        self.valid = false;
    }

    /// Rebuilds so far in this process.
    pub fn rebuilds(&self) -> u64 {
        self.rebuilds
    }

    fn stale(&self, body: &RigidBody, surface_nodes: &[u32], x: &[Vec3]) -> bool {
        if !self.valid || self.built_at.len() != x.len() {
            return true;
        }
        let half = 0.5 * self.margin;
        let shift = sub(body.position, self.position);
        let turn: f64 = (0..3).flat_map(|i| (0..3).map(move |j| (i, j))).map(|(i, j)| (body.rotation[i][j] - self.rotation[i][j]).powi(2)).sum::<f64>().sqrt();
        if dot(shift, shift).sqrt() + turn * self.vertex_radius > half {
            return true;
        }
        surface_nodes.par_iter().any(|&n| {
            let d = sub(x[n as usize], self.built_at[n as usize]);
            dot(d, d) > half * half
        })
    }

    fn rebuild(&mut self, body: &RigidBody, faces: &[crate::fe::mesh::Face], surface_nodes: &[u32], x: &[Vec3], depth: f64) {
        let margin = 0.5 * depth;
        let reach = depth + margin;
        // The vertices inside the ice surface's bounding box, widened by the reach.
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for &n in surface_nodes {
            for d in 0..3 {
                lo[d] = lo[d].min(x[n as usize][d] - reach);
                hi[d] = hi[d].max(x[n as usize][d] + reach);
            }
        }
        let vertices: Vec<(usize, Vec3)> = body
            .surface
            .vertices()
            .iter()
            .enumerate()
            .map(|(i, p)| (i, add(body.position, body.to_world_vector([p.x, p.y, p.z]))))
            .filter(|(_, w)| (0..3).all(|d| w[d] >= lo[d] && w[d] <= hi[d]))
            .collect();
        self.pairs = if vertices.is_empty() {
            Vec::new()
        } else {
            // Only the faces within reach of those vertices enter the grid (a ship's bow
            // touches a small part of a large sheet), in ascending order.
            let (mut vlo, mut vhi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
            for (_, w) in &vertices {
                for d in 0..3 {
                    vlo[d] = vlo[d].min(w[d] - reach);
                    vhi[d] = vhi[d].max(w[d] + reach);
                }
            }
            let in_reach = |f: &crate::fe::mesh::Face| {
                let (a, b) = crate::fe::self_contact::face_box(f, x, 0.0);
                (0..3).all(|d| b[d] >= vlo[d] && a[d] <= vhi[d])
            };
            let index: Vec<u32> = (0..faces.len() as u32).filter(|&f| in_reach(&faces[f as usize])).collect();
            let near: Vec<crate::fe::mesh::Face> = index.iter().map(|&f| faces[f as usize]).collect();
            let grid = crate::fe::self_contact::FaceGrid::new(&near, x, reach);
            vertices
                .par_iter()
                .filter_map(|&(i, w)| {
                    let list: Vec<u32> = grid.near(w).filter(|&f| crate::fe::self_contact::can_come_through(w, &near[f as usize], x, depth, margin)).map(|f| index[f as usize]).collect();
                    (!list.is_empty()).then_some((i, list))
                })
                .collect()
        };
        self.built_at = x.to_vec();
        (self.position, self.rotation, self.margin) = (body.position, body.rotation, margin);
        self.vertex_radius = body.surface.vertices().iter().map(|p| (p.x * p.x + p.y * p.y + p.z * p.z).sqrt()).fold(0.0, f64::max);
        self.valid = true;
        self.rebuilds += 1;
    }
}

/// Rigid vertices against the ice faces: sharp features of a body (a stem, a wedge tip) whose
/// vertices enter the ice between ice nodes are pushed back out of the face they crossed, so
/// they cannot cut through. Same penalty and depth as the node-to-surface pass, k = f m / dt0^2
/// with m the face's mass at the projection; frictionless (the node pass carries friction). A
/// vertex is behind a face only inside the face's brick (`self_contact::inside_brick`).
/// Candidate faces come from a Verlet list (`VertexCandidates`).
#[allow(clippy::too_many_arguments)]
pub fn rigid_vertices_on_faces(
    c: &RigidContact,
    body: &RigidBody,
    faces: &[crate::fe::mesh::Face],
    surface_nodes: &[u32],
    hexes: &[[u32; 8]],
    x: &[Vec3],
    v: &[Vec3],
    mass: &[f64],
    dt: f64,
    dt_initial: f64,
    revealing: bool,
    reference: &mut [Option<Revealed>],
    candidates: &mut VertexCandidates,
) -> Vec<VertexContact> {
    let depth = c.search_depth;
    if candidates.stale(body, surface_nodes, x) {
        candidates.rebuild(body, faces, surface_nodes, x, depth);
    }
    let mut hit = vec![false; reference.len()];
    let found: Vec<VertexHit> = candidates
        .pairs
        .par_iter()
        .filter_map(|(i, list)| {
            let p = body.surface.vertices()[*i];
            let w = add(body.position, body.to_world_vector([p.x, p.y, p.z]));
            let mut best: Option<(f64, [u32; 3], [f64; 3], Vec3)> = None;
            for &f in list {
                let face = &faces[f as usize];
                let q = face.nodes;
                for tri in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
                    let hit = crate::fe::self_contact::behind_triangle(w, tri.map(|i| x[i as usize]), depth, VERTEX_EDGE_TOLERANCE)
                        .filter(|_| crate::fe::self_contact::inside_brick(w, &hexes[face.elements[0] as usize], x));
                    if let Some((d, wts, normal)) = hit {
                        if best.is_none_or(|b| d < b.0) {
                            best = Some((d, tri, wts, normal));
                        }
                    }
                }
            }
            best.map(|(d, tri, wts, normal)| (*i, w, d, tri, wts, normal))
        })
        .collect();
    // In vertex order (the parallel collect keeps it): deterministic for any thread count.
    let contacts = found
        .into_iter()
        .map(|(i, w, d, tri, wts, normal)| {
            hit[i] = true;
            let m_face: f64 = (0..3).map(|k| wts[k] * mass[tri[k] as usize]).sum();
            let v_face = (0..3).fold([0.0; 3], |acc, k| add(acc, v[tri[k] as usize].map(|a| a * wts[k])));
            // The vertex moves into the ice at -(v_vertex - v_face) . n, n the face's outward normal.
            let approach = (-dot(sub(body.velocity_at(w), v_face), normal)).max(0.0) * dt;
            let pushing = pushing_depth(&mut reference[i], d, approach, true, revealing);
            let k = match c.stiffness {
                PenaltyStiffness::Mass(f) | PenaltyStiffness::Geometric(f) => f * m_face / (dt_initial * dt_initial),
            };
            VertexContact { vertex: w, face_nodes: tri, weights: wts, force: normal.map(|a| a * k * pushing) }
        })
        .collect();
    for (r, h) in reference.iter_mut().zip(&hit) {
        if !h {
            *r = None;
        }
    }
    contacts
}

#[cfg(test)]
mod tests {
    use super::{project_node, pushing_depth, Clearance, Revealed, CLEARANCE_SKIN, EDGE_BLEND};
    use crate::fe::rigid::RigidBody;

    /// A prism whose cross-section is a wedge of half-angle `alpha` with its edge on the z
    /// axis, pointing along +x, 2 m long and 2 m high.
    fn wedge(alpha: f64) -> RigidBody {
        let (l, w) = (2.0, 2.0 * alpha.tan());
        let v = vec![[0.0, 0.0, -1.0], [-l, w, -1.0], [-l, -w, -1.0], [0.0, 0.0, 1.0], [-l, w, 1.0], [-l, -w, 1.0]];
        let t = vec![[0, 2, 1], [3, 4, 5], [0, 1, 4], [0, 4, 3], [0, 3, 5], [0, 5, 2], [1, 2, 5], [1, 5, 4]];
        RigidBody::from_triangles("wedge", &v, t, [0.0; 3]).unwrap()
    }

    /// Inside a convex wedge the push is the bisector's on the bisector, odd in the offset
    /// from it and continuous across it, and the closer flank's own normal once the node is
    /// farther from the bisector than the band (hand geometry: a point at distance r from the
    /// edge and offset y from the bisector is behind the flanks' planes by
    /// s = r sin(alpha) -+ y cos(alpha)). Without the blend the bisector gives a flank's normal,
    /// (sin(alpha), +-cos(alpha), 0).
    #[test]
    fn wedge_pushes_along_its_bisector_and_blends_continuously() {
        let alpha = 21f64.to_radians();
        let body = wedge(alpha);
        let depth = 0.5;
        let band = EDGE_BLEND * depth;
        let normal = |y: f64| project_node(&body, depth, [-0.3, y, 0.0]).0.expect("inside, within the depth").1;
        let on = normal(0.0);
        assert!((on[0] - 1.0).abs() < 1e-12 && on[1].abs() < 1e-12 && on[2].abs() < 1e-12, "{on:?}");
        let mut last = -1.0;
        for k in -20..=20 {
            let y = k as f64 * 0.004;
            let (a, b) = (normal(y), normal(-y));
            assert!((a[1] + b[1]).abs() < 1e-12 && (a[0] - b[0]).abs() < 1e-12, "not odd at {y}: {a:?} {b:?}");
            assert!(a[1] >= last - 1e-12, "not monotone at {y}");
            last = a[1];
        }
        // The blend ends where the flanks' depths differ by the band: 2 y cos(alpha) = band.
        let y_out = 0.51 * band / alpha.cos();
        let flank = normal(y_out);
        assert!((flank[0] - alpha.sin()).abs() < 1e-12 && (flank[1] - alpha.cos()).abs() < 1e-12, "{flank:?}");
        let y_in = 0.4 * band / alpha.cos();
        let blended = normal(y_in);
        assert!(blended[1] > 0.0 && blended[1] < alpha.cos() - 0.01, "{blended:?}");
    }

    /// Behind one face away from its edges, and behind the flat top: the face's own normal.
    #[test]
    fn flat_face_push_is_its_normal() {
        let alpha = 21f64.to_radians();
        let body = wedge(alpha);
        let top = project_node(&body, 0.5, [-1.5, 0.1, 0.9]).0.unwrap().1;
        assert!(top[0].abs() < 1e-12 && top[1].abs() < 1e-12 && (top[2] - 1.0).abs() < 1e-12, "{top:?}");
        // On the +y flank near its middle, 0.05 m in: the foot of the point is (-1, tan(a), 0).
        let foot = [-1.0, alpha.tan(), 0.0];
        let q = [foot[0] - 0.05 * alpha.sin(), foot[1] - 0.05 * alpha.cos(), 0.0];
        let (d, n, _) = project_node(&body, 0.5, q).0.unwrap();
        assert!((d - 0.05).abs() < 1e-12 && (n[0] - alpha.sin()).abs() < 1e-12 && (n[1] - alpha.cos()).abs() < 1e-12, "{d} {n:?}");
    }

    /// The clearance hides no contact: a node that has moved less than its clearance since it
    /// was measured is not in the contact band, for points all around a box (outside,
    /// inside in the band and deeper). Against the box's exact distance, the clearance of a
    /// point outside within the skin is that distance less 1 nm, so the test cannot pass with
    /// clearances that are all zero.
    #[test]
    fn clearance_never_hides_a_contact() {
        let half = [2.0, 1.0, 0.5];
        // Positions are in the body frame, where the surface stands still.
        let body = RigidBody::cuboid("box", [0.0; 3], half).unwrap();
        let depth = 0.2;
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut uniform = move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut clear, mut exact, mut moves) = (0, 0, 0);
        for _ in 0..3000 {
            let local: [f64; 3] = std::array::from_fn(|d| (2.0 * uniform() - 1.0) * (half[d] + 1.5));
            let (hit, cl) = project_node(&body, depth, local);
            if hit.is_some() {
                assert_eq!(cl, Clearance::NONE);
                continue;
            }
            assert!(cl.distance > 0.0, "{local:?}");
            clear += 1;
            // The box's distance outside: the length of the excess over the half extents.
            let excess: Vec<f64> = (0..3).map(|d| (local[d].abs() - half[d]).max(0.0)).collect();
            let outside = excess.iter().map(|e| e * e).sum::<f64>().sqrt();
            if outside > 0.0 && outside < depth + CLEARANCE_SKIN {
                assert!((cl.distance - (outside - 1e-9)).abs() < 1e-12, "{local:?}: {} vs {outside}", cl.distance);
                exact += 1;
            }
            for _ in 0..5 {
                let dir: [f64; 3] = std::array::from_fn(|_| 2.0 * uniform() - 1.0);
                let len = dir.iter().map(|a| a * a).sum::<f64>().sqrt();
                let r = cl.distance * uniform().sqrt() / len;
                let moved = [0, 1, 2].map(|d| local[d] + r * dir[d]);
                assert!(cl.holds(moved));
                assert!(project_node(&body, depth, moved).0.is_none(), "{local:?} -> {moved:?} within clearance {}", cl.distance);
                moves += 1;
            }
            let beyond = [local[0] + cl.distance * 1.01 + 1e-6, local[1], local[2]];
            assert!(!cl.holds(beyond));
        }
        assert!(clear > 2000 && exact > 300 && moves > 10_000, "{clear} {exact} {moves}");
    }

    fn reference(r: Option<Revealed>) -> f64 {
        r.unwrap().reference
    }

    /// A penetration made in the step is pushed back whole; a deeper first penetration keeps
    /// its revealed part as the reference, which follows the depth down and is dropped with
    /// the contact.
    #[test]
    fn revealed_penetration_is_not_pushed_back() {
        let mut r = None;
        assert_eq!(pushing_depth(&mut r, 1e-4, 2e-4, true, false), 1e-4);
        assert_eq!(reference(r), 0.0);
        let mut r = None;
        assert!((pushing_depth(&mut r, 0.05, 1e-4, true, false) - 1e-4).abs() < 1e-15);
        assert!((pushing_depth(&mut r, 0.0502, 1e-4, true, false) - 3e-4).abs() < 1e-12);
        assert_eq!(pushing_depth(&mut r, 0.03, 0.0, true, false), 0.0);
        assert_eq!(reference(r), 0.03);
        assert!((pushing_depth(&mut r, 0.031, 0.0, true, false) - 1e-3).abs() < 1e-12);
        // Without the first-contact rule (the self-contact away from splits) all of it pushes.
        let mut r = None;
        assert_eq!(pushing_depth(&mut r, 0.05, 1e-4, false, false), 0.05);
    }

    /// In a step in which nodes split, a point in contact that finds itself behind a freshly
    /// exposed face, deeper than its motion allows, has the jump revealed; outside such steps
    /// the whole jump pushes.
    #[test]
    fn depth_jump_at_a_split_is_revealed() {
        let mut r = None;
        assert!((pushing_depth(&mut r, 2e-3, 1e-3, true, false) - 1e-3).abs() < 1e-15);
        let mut jumped = r;
        // Motion made 1e-4 of the jump to 0.12 m; the rest was revealed by the split.
        assert!((pushing_depth(&mut jumped, 0.12, 1e-4, true, true) - 1.1e-3).abs() < 1e-12);
        assert!((pushing_depth(&mut r, 0.12, 1e-4, true, false) - 0.119).abs() < 1e-12);
        // Moving out, the depth shrinks without a jump: nothing is revealed.
        let mut out = Some(Revealed { reference: 0.0, depth: 5e-3 });
        assert!((pushing_depth(&mut out, 4e-3, 0.0, true, true) - 4e-3).abs() < 1e-15);
    }

    /// The Verlet list finds what a fresh search finds: a box turning about z in a 4 x 4 x 1 m
    /// block, then also bobbing in and out and sliding 0.8 m across it, while every ice node
    /// random-walks up to 0.2 mm per step in each direction; at each of 800 steps the contacts from the kept list
    /// equal, to the bit, those from a list built afresh. The list must be rebuilt on the way
    /// (more than once, far fewer times than steps), and the box's corners must be found behind
    /// the faces on many steps, so a list never rebuilt, or one blind to the turn, fails.
    #[test]
    fn the_vertex_list_finds_what_a_fresh_search_finds() {
        use super::{rigid_vertices_on_faces, Friction, PenaltyStiffness, RigidContact, VertexCandidates};
        use crate::fe::mesh::{block, NO_ELEMENT};
        let mesh = block([0.0; 3], [4.0, 4.0, 1.0], [4, 4, 2]).unwrap();
        let faces: Vec<_> = mesh.faces().into_iter().filter(|f| f.elements[1] == NO_ELEMENT).collect();
        let mut surface: Vec<u32> = faces.iter().flat_map(|f| f.nodes).collect();
        surface.sort_unstable();
        surface.dedup();
        let mut x = mesh.coords.clone();
        let (v, mass) = (vec![[0.0; 3]; x.len()], vec![100.0; x.len()]);
        let c = RigidContact { body: 0, stiffness: PenaltyStiffness::Mass(0.1), friction: Friction::coulomb(0.1), search_depth: 0.2 };
        let mut body = RigidBody::cuboid("box", [0.0; 3], [0.9, 0.6, 0.5]).unwrap();
        body.angular_velocity = [0.0, 0.0, 0.4];
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut kept, mut kept_reference) = (VertexCandidates::default(), vec![None; body.surface.vertices().len()]);
        let mut fresh_reference = kept_reference.clone();
        let (dt, mut hit_steps) = (5e-3, 0);
        for step in 0..800 {
            let t = step as f64 * dt;
            // Turning in place with the bottom corners 0.1 m deep for 2 s, then also sliding
            // and bobbing: from 0.05 m above the top face to 0.25 m deep.
            let s = (t - 2.0).max(0.0);
            body.position = [2.0 + 0.4 * s, 2.0, 1.4 - 0.15 * (s * 6.0).sin()];
            body.advance(dt);
            for p in x.iter_mut() {
                p.iter_mut().for_each(|a| *a += 4e-4 * (uniform() - 0.5));
            }
            let mut fresh = VertexCandidates::default();
            let a = rigid_vertices_on_faces(&c, &body, &faces, &surface, &mesh.hexes, &x, &v, &mass, dt, dt, false, &mut kept_reference, &mut kept);
            let b = rigid_vertices_on_faces(&c, &body, &faces, &surface, &mesh.hexes, &x, &v, &mass, dt, dt, false, &mut fresh_reference, &mut fresh);
            assert_eq!(a, b, "step {step}");
            hit_steps += usize::from(!a.is_empty());
        }
        assert!(kept.rebuilds() > 1 && kept.rebuilds() < 200, "{} rebuilds", kept.rebuilds());
        assert!(hit_steps > 300, "contacts on {hit_steps} of 800 steps");
    }
}
