//! Restart checkpoints of an FE run (docs/checkpoint-restart.md). A checkpoint holds the
//! resolved case, the output schedule, the recorder's buffers and every part of the solver
//! state that a step reads and the case does not rebuild; `shipice resume DIR` rebuilds the
//! model from the case, overwrites that state and carries on bit-identically.
//!
//! File layout (little-endian):
//!   b"SHPCKPT\0" | format version u32 | shipice version: length u8 + UTF-8 |
//!   FNV-1a 64 checksum of the payload u64 | payload (postcard-encoded `Checkpoint`)
//! The header is read before the payload is decoded, so a file of another format or shipice
//! version is refused with a message rather than a decoding error. Files are written to
//! `<path>.tmp` and renamed over `<path>`: a crash mid-write keeps the last good checkpoint.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::fe::contact::{Clearance, Revealed};
use crate::fe::element::ElementState;
use crate::fe::energy::Energies;
use crate::fe::hex8::Vec3;
use crate::fe::mesh::Face;
use crate::fe::recorder::RecorderState;
use crate::fe::rigid::Mat3;
use crate::fe::run::Schedule;
use crate::fe::self_contact::SelfContact;
use crate::fe::separation::Separation;
use crate::fe::solver::Simulation;
use crate::io::IoError;

/// File name of the checkpoint in the output directory.
pub const CHECKPOINT_FILE: &str = "checkpoint.bin";
/// Layout of the payload; raise it whenever a saved struct changes.
pub const FORMAT_VERSION: u32 = 6;
const MAGIC: &[u8; 8] = b"SHPCKPT\0";
const SHIPICE_VERSION: &str = env!("CARGO_PKG_VERSION");

/// Why a checkpoint cannot be read or does not fit the case it names.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckpointError(pub String);

impl std::fmt::Display for CheckpointError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for CheckpointError {}

/// Everything a resumed run needs besides the model that the case rebuilds.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Checkpoint {
    pub case: SavedCase,
    pub schedule: Schedule,
    pub sim: SimState,
    pub recorder: RecorderState,
}

/// The case as the run resolved it (defaults filled, overrides applied).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SavedCase {
    pub resolved_toml: String,
    pub source_name: String,
    /// Absolute where possible, so that `ship.hull_file` resolves from any directory.
    pub base_dir: PathBuf,
}

/// Pose, prescribed velocity and last contact force of a rigid body (its surface comes
/// from the case).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct BodyState {
    pub name: String,
    pub position: Vec3,
    pub rotation: Mat3,
    pub velocity: Vec3,
    pub angular_velocity: Vec3,
    pub force: Vec3,
    pub moment: Vec3,
}

/// The evolving solver state. Left out because `Simulation::new` rebuilds them identically
/// from the case: mass, node volumes, faces, incidence, prescribed components, thread pool;
/// and the buffers every step overwrites before reading (f_int, reactions per node, element
/// forces and buoyancy).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SimState {
    pub x: Vec<Vec3>,
    pub v: Vec<Vec3>,
    pub a: Vec<Vec3>,
    pub elements: Vec<ElementState>,
    pub time: f64,
    pub dt: f64,
    pub dt_initial: f64,
    pub steps: u64,
    pub energy: Energies,
    pub reactions: Vec<Vec3>,
    pub eroded_count: usize,
    pub bodies: Vec<BodyState>,
    pub contact_area: Vec<f64>,
    pub contact_nodes_in_contact: Vec<usize>,
    /// The self-contact Verlet list (candidate pairs and the positions they were built at).
    pub self_contact: Option<SelfContact>,
    pub self_contact_nodes: usize,
    /// Surface after erosion: exterior faces, contact and surface nodes, node areas (taken
    /// at the positions of the last erosion, hence saved rather than recomputed).
    pub exterior: Vec<Face>,
    pub contact_nodes: Vec<u32>,
    pub surface_nodes: Vec<u32>,
    pub node_area: Vec<f64>,
    /// Friction history per body and node, and the forces of the last step that the
    /// trapezoidal work sums read.
    pub tangential: Vec<Vec<Vec3>>,
    /// Per body: the revealed penetration depth of each ice node and body vertex.
    pub node_reference: Vec<Vec<Option<Revealed>>>,
    pub vertex_reference: Vec<Vec<Option<Revealed>>>,
    pub f_contact: Vec<Vec3>,
    pub f_contact_old: Vec<Vec3>,
    pub in_contact: Vec<bool>,
    /// Nodes pressed by a rigid body in the last contact pass (`Simulation::rigid_touched`).
    pub rigid_touched: Vec<bool>,
    pub f_ext: Vec<Vec3>,
    pub f_ext_old: Vec<Vec3>,
    pub element_event: Vec<u8>,
    pub work_on_ice: f64,
    pub work_contact_on_ice: f64,
    pub work_drivers: f64,
    /// Opened faces and split nodes, and the connectivity once nodes have split.
    pub separation: Separation,
    pub hexes: Option<Vec<[u32; 8]>>,
}

impl Simulation {
    /// The state a checkpoint saves.
    pub fn snapshot(&self) -> SimState {
        SimState {
            x: self.x.clone(),
            v: self.v.clone(),
            a: self.a.clone(),
            elements: self.elements.clone(),
            time: self.time,
            dt: self.dt,
            dt_initial: self.dt_initial,
            steps: self.steps,
            energy: self.energy,
            reactions: self.reactions.clone(),
            eroded_count: self.eroded_count,
            bodies: self
                .rigid_bodies
                .iter()
                .map(|b| BodyState {
                    name: b.name.clone(),
                    position: b.position,
                    rotation: b.rotation,
                    velocity: b.velocity,
                    angular_velocity: b.angular_velocity,
                    force: b.force,
                    moment: b.moment,
                })
                .collect(),
            contact_area: self.contact_area.clone(),
            contact_nodes_in_contact: self.contact_nodes_in_contact.clone(),
            self_contact: self.self_contact.as_ref().map(|(_, sc)| sc.clone()),
            self_contact_nodes: self.self_contact_nodes,
            exterior: self.exterior.clone(),
            contact_nodes: self.contact_nodes.clone(),
            surface_nodes: self.surface_nodes.clone(),
            node_area: self.node_area.clone(),
            tangential: self.tangential.clone(),
            node_reference: self.node_reference.clone(),
            vertex_reference: self.vertex_reference.clone(),
            f_contact: self.f_contact.clone(),
            f_contact_old: self.f_contact_old.clone(),
            in_contact: self.in_contact.clone(),
            rigid_touched: self.rigid_touched.clone(),
            f_ext: self.f_ext.clone(),
            f_ext_old: self.f_ext_old.clone(),
            element_event: self.element_event.clone(),
            work_on_ice: self.work_on_ice,
            work_contact_on_ice: self.work_contact_on_ice,
            work_drivers: self.work_drivers,
            separation: self.separation.clone(),
            hexes: (!self.separation.parents.is_empty()).then(|| self.model.mesh.hexes.clone()),
        }
    }

    /// Puts a saved state into a simulation freshly built from the same case (rigid bodies
    /// added, self-contact enabled as the case says). Refuses a state of another shape.
    pub fn restore(&mut self, s: SimState) -> Result<(), CheckpointError> {
        // Split nodes first: the case builds the unsplit mesh.
        if let Some(hexes) = &s.hexes {
            let nodes = self.x.len() + s.separation.parents.len();
            if hexes.len() != self.elements.len() || hexes.iter().flatten().any(|&n| n as usize >= nodes) {
                return Err(misfit(format!("the saved connectivity does not fit {} elements and {nodes} nodes", self.elements.len())));
            }
            if s.separation.parents.iter().enumerate().any(|(k, &p)| p as usize >= self.x.len() + k) {
                return Err(misfit("a split node's parent comes after it".into()));
            }
            self.model.mesh.hexes = hexes.clone();
            self.separation = Separation { parents: Vec::new(), ..s.separation.clone() };
            self.add_split_nodes(&s.separation.parents);
        }
        self.separation = s.separation.clone();
        let (nodes, elements) = (self.x.len(), self.elements.len());
        let bodies = self.rigid_bodies.len();
        let sizes = [
            ("node positions", s.x.len(), nodes),
            ("node velocities", s.v.len(), nodes),
            ("node accelerations", s.a.len(), nodes),
            ("elements", s.elements.len(), elements),
            ("element events", s.element_event.len(), elements),
            ("velocity supports", s.reactions.len(), self.reactions.len()),
            ("rigid bodies", s.bodies.len(), bodies),
            ("contact areas", s.contact_area.len(), bodies),
            ("contact node counts", s.contact_nodes_in_contact.len(), bodies),
            ("friction histories", s.tangential.len(), bodies),
            ("node reference depths", s.node_reference.len(), bodies),
            ("vertex reference depths", s.vertex_reference.len(), bodies),
            ("node areas", s.node_area.len(), nodes),
            ("contact forces", s.f_contact.len(), nodes),
            ("previous contact forces", s.f_contact_old.len(), nodes),
            ("contact flags", s.in_contact.len(), nodes),
            ("rigid contact flags", s.rigid_touched.len(), nodes),
            ("external forces", s.f_ext.len(), nodes),
            ("previous external forces", s.f_ext_old.len(), nodes),
        ];
        for (what, saved, built) in sizes {
            if saved != built {
                return Err(misfit(format!("{saved} {what} saved, the case builds {built}")));
            }
        }
        if s.node_reference.iter().any(|t| t.len() != nodes) {
            return Err(misfit(format!("a node reference-depth list is not of {nodes} nodes")));
        }
        for (b, refs) in s.vertex_reference.iter().enumerate() {
            if refs.len() != self.vertex_reference[b].len() {
                return Err(misfit(format!("body {b}: {} vertex reference depths saved, the case builds {}", refs.len(), self.vertex_reference[b].len())));
            }
        }
        if s.tangential.iter().any(|t| t.len() != nodes) {
            return Err(misfit(format!("a friction history is not of {nodes} nodes")));
        }
        let in_range = |list: &[u32]| list.iter().all(|&n| (n as usize) < nodes);
        let faces_in_range = s.exterior.iter().all(|f| in_range(&f.nodes));
        if !(in_range(&s.contact_nodes) && in_range(&s.surface_nodes) && faces_in_range) {
            return Err(misfit(format!("surface node ids beyond the {nodes} nodes")));
        }
        for (body, saved) in self.rigid_bodies.iter().zip(&s.bodies) {
            if body.name != saved.name {
                return Err(misfit(format!("rigid body `{}` saved, the case builds `{}`", saved.name, body.name)));
            }
        }
        match (&mut self.self_contact, s.self_contact) {
            (Some((_, sc)), Some(saved)) => *sc = saved,
            (None, None) => {}
            (built, _) => {
                let on = if built.is_some() { "on" } else { "off" };
                return Err(misfit(format!("self-contact is {on} in the case but not in the checkpoint")));
            }
        }
        for (body, b) in self.rigid_bodies.iter_mut().zip(s.bodies) {
            body.position = b.position;
            body.rotation = b.rotation;
            body.velocity = b.velocity;
            body.angular_velocity = b.angular_velocity;
            body.force = b.force;
            body.moment = b.moment;
        }
        self.x = s.x;
        self.v = s.v;
        self.a = s.a;
        self.elements = s.elements;
        self.time = s.time;
        self.dt = s.dt;
        self.dt_initial = s.dt_initial;
        self.steps = s.steps;
        self.energy = s.energy;
        self.reactions = s.reactions;
        self.eroded_count = s.eroded_count;
        self.contact_area = s.contact_area;
        self.contact_nodes_in_contact = s.contact_nodes_in_contact;
        self.self_contact_nodes = s.self_contact_nodes;
        self.exterior = s.exterior;
        self.exterior_of_node = crate::fe::solver::node_faces(&self.exterior, self.x.len());
        self.contact_nodes = s.contact_nodes;
        self.orphans = self.find_orphans();
        self.surface_nodes = s.surface_nodes;
        self.node_area = s.node_area;
        self.tangential = s.tangential;
        self.node_reference = s.node_reference;
        self.vertex_reference = s.vertex_reference;
        self.clearance = self.tangential.iter().map(|t| vec![Clearance::NONE; t.len()]).collect();
        self.f_contact = s.f_contact;
        self.f_contact_old = s.f_contact_old;
        self.in_contact = s.in_contact;
        self.rigid_touched = s.rigid_touched;
        self.f_ext = s.f_ext;
        self.f_ext_old = s.f_ext_old;
        self.element_event = s.element_event;
        self.work_on_ice = s.work_on_ice;
        self.work_contact_on_ice = s.work_contact_on_ice;
        self.work_drivers = s.work_drivers;
        self.rebuild_thickness_inertia();
        Ok(())
    }
}

fn misfit(what: String) -> CheckpointError {
    CheckpointError(format!("the checkpoint does not fit its case: {what}"))
}

/// Writes `ck` to `path` atomically; returns the file size in bytes.
pub fn write(path: &Path, ck: &Checkpoint) -> Result<usize, IoError> {
    let payload = postcard::to_allocvec(ck).map_err(|e| IoError::invalid(format!("cannot encode the checkpoint: {e}")).in_file(path))?;
    let mut bytes = Vec::with_capacity(payload.len() + 64);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.push(SHIPICE_VERSION.len() as u8);
    bytes.extend_from_slice(SHIPICE_VERSION.as_bytes());
    bytes.extend_from_slice(&fnv1a(&payload).to_le_bytes());
    bytes.extend_from_slice(&payload);
    crate::io::writer::write_bytes_atomic(path, &bytes)?;
    Ok(bytes.len())
}

/// Reads a checkpoint, refusing files of another format or shipice version and damaged ones.
pub fn read(path: &Path) -> Result<Checkpoint, CheckpointError> {
    let shown = path.display();
    let bytes = std::fs::read(path).map_err(|e| CheckpointError(format!("{shown}: cannot read the checkpoint: {e}")))?;
    decode(&bytes).map_err(|what| CheckpointError(format!("{shown}: {what}")))
}

fn decode(bytes: &[u8]) -> Result<Checkpoint, String> {
    let mut r = Reader(bytes);
    if r.take(MAGIC.len()) != Some(MAGIC.as_slice()) {
        return Err("not a shipice checkpoint".into());
    }
    let truncated = || "truncated checkpoint header".to_string();
    let format = u32::from_le_bytes(r.take(4).ok_or_else(truncated)?.try_into().map_err(|_| truncated())?);
    if format != FORMAT_VERSION {
        return Err(format!("checkpoint format {format}; this shipice {SHIPICE_VERSION} reads format {FORMAT_VERSION} only"));
    }
    let len = *r.take(1).ok_or_else(truncated)?.first().ok_or_else(truncated)? as usize;
    let version = String::from_utf8_lossy(r.take(len).ok_or_else(truncated)?).into_owned();
    if version != SHIPICE_VERSION {
        return Err(format!("written by shipice {version}; this is shipice {SHIPICE_VERSION}: resume it with shipice {version}"));
    }
    let checksum = u64::from_le_bytes(r.take(8).ok_or_else(truncated)?.try_into().map_err(|_| truncated())?);
    if fnv1a(r.0) != checksum {
        return Err("the checkpoint is damaged (checksum mismatch)".into());
    }
    postcard::from_bytes(r.0).map_err(|e| format!("cannot decode the checkpoint: {e}"))
}

/// A cursor over the header bytes.
struct Reader<'a>(&'a [u8]);

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        if self.0.len() < n {
            return None;
        }
        let (head, rest) = self.0.split_at(n);
        self.0 = rest;
        Some(head)
    }
}

/// FNV-1a, 64 bit: detects a damaged payload (not an adversary).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header(format: u32, version: &str, payload: &[u8]) -> Vec<u8> {
        let mut b = MAGIC.to_vec();
        b.extend_from_slice(&format.to_le_bytes());
        b.push(version.len() as u8);
        b.extend_from_slice(version.as_bytes());
        b.extend_from_slice(&fnv1a(payload).to_le_bytes());
        b.extend_from_slice(payload);
        b
    }

    #[test]
    fn foreign_damaged_and_truncated_files_are_refused() {
        assert_eq!(decode(b"PK\x03\x04 a zip file").unwrap_err(), "not a shipice checkpoint");
        assert!(decode(&header(FORMAT_VERSION + 1, SHIPICE_VERSION, b"")).unwrap_err().contains(&format!("checkpoint format {}", FORMAT_VERSION + 1)));
        let other = decode(&header(FORMAT_VERSION, "0.0.1-old", b"")).unwrap_err();
        assert!(other.contains("written by shipice 0.0.1-old"), "{other}");
        let mut damaged = header(FORMAT_VERSION, SHIPICE_VERSION, b"payload");
        *damaged.last_mut().unwrap() ^= 1;
        assert!(decode(&damaged).unwrap_err().contains("checksum"));
        assert!(decode(&header(FORMAT_VERSION, SHIPICE_VERSION, b"\xff\xff")).unwrap_err().contains("cannot decode"));
        let full = header(FORMAT_VERSION, SHIPICE_VERSION, b"");
        for cut in 0..full.len() {
            assert!(decode(&full[..cut]).is_err(), "cut at {cut}");
        }
    }
}
