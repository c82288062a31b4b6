//! Time histories and field frames of an FE run, kept in memory and written whole to
//! results.h5 (atomically, so the file on disk is always complete) with an XDMF index for
//! ParaView. Layout (docs/results-layout.md):
//!   /case                   attrs: toml (resolved case), version
//!   /time_history/columns   attr `names`: comma-separated; dataset `data` [rows, columns]
//!   /mesh/coordinates       [nodes, 3] initial; /mesh/hexahedra [elements, 8] i64, 0-based
//!   /frames/NNNN/           attr time; coordinates, displacement, velocity [nodes, 3]; alive (1/0),
//!                           plastic_strain, pressure, von_mises, cracked (1/0), crack_strain [elements]

use std::path::{Path, PathBuf};

use crate::fe::material::von_mises;
use crate::fe::solver::Simulation;
use crate::io::{self, Attr, Dataset, Group, IoError, XdmfFrame};

pub struct Recorder {
    pub columns: Vec<String>,
    rows: Vec<f64>,
    root: Group,
    frames: Vec<XdmfFrame>,
    /// Nodes of the initial mesh (/mesh): frames after a node split carry their own mesh.
    initial_nodes: usize,
    dir: PathBuf,
}

const NODE_FIELDS: [(&str, usize); 3] = [(io::FRAME_COORDINATES, 3), ("displacement", 3), ("velocity", 3)];
const CELL_FIELDS: [(&str, usize); 6] = [("alive", 1), ("plastic_strain", 1), ("pressure", 1), ("von_mises", 1), ("cracked", 1), ("crack_strain", 1)];

impl Recorder {
    pub fn new(sim: &Simulation, dir: &Path, case_toml: &str) -> Result<Recorder, IoError> {
        let mut columns: Vec<String> = [
            "time", "dt", "kinetic_energy", "internal_energy", "hourglass_energy", "eroded_energy",
            "contact_energy", "external_work", "energy_error", "eroded_elements", "cracked_elements",
            "cracked_hourglass_energy", "opened_faces", "split_nodes", "fracture_energy",
        ]
        .map(String::from)
        .to_vec();
        for bc in &sim.model.velocity_bcs {
            for c in ["x", "y", "z"] {
                columns.push(format!("reaction_{}_{c}", bc.name));
            }
        }
        for body in &sim.rigid_bodies {
            for quantity in ["force", "moment", "position"] {
                for c in ["x", "y", "z"] {
                    columns.push(format!("{}_{quantity}_{c}", body.name));
                }
            }
            columns.push(format!("{}_contact_area", body.name));
            columns.push(format!("{}_contact_nodes", body.name));
            if body.bow_from_x.is_some() {
                for c in ["x", "y", "z"] {
                    columns.push(format!("{}_bow_force_{c}", body.name));
                }
            }
        }
        let mut root = Group::default();
        let case = root.group_mut("case");
        case.set_attr("toml", Attr::Str(case_toml.to_string()));
        case.set_attr("version", Attr::Str(env!("CARGO_PKG_VERSION").to_string()));
        let mesh = &sim.model.mesh;
        let coords: Vec<f64> = mesh.coords.iter().flatten().copied().collect();
        let hexes: Vec<i64> = mesh.hexes.iter().flatten().map(|&n| n as i64).collect();
        let g = root.group_mut("mesh");
        g.put("coordinates", Dataset::f64(&[mesh.n_nodes(), 3], coords)?);
        g.put("hexahedra", Dataset::i64(&[mesh.n_elements(), 8], hexes)?);
        Ok(Recorder { columns, rows: Vec::new(), root, frames: Vec::new(), initial_nodes: mesh.n_nodes(), dir: dir.to_path_buf() })
    }

    pub fn record_history(&mut self, sim: &Simulation) {
        let e = &sim.energy;
        self.rows.extend_from_slice(&[
            sim.time,
            sim.dt,
            e.kinetic,
            e.internal,
            e.hourglass,
            e.eroded,
            e.contact,
            e.external_work,
            e.error(),
            sim.eroded_count as f64,
        ]);
        // Live cracked bricks and their hourglass energy: with the viscous damping of a cracked
        // brick (element.rs) part of the work done on the ice goes there.
        let cracked = sim.elements.iter().filter(|e| e.alive && e.mp.cracked());
        let (count, energy) = cracked.fold((0.0, 0.0), |(n, w), e| (n + 1.0, w + e.hourglass_energy));
        self.rows.extend_from_slice(&[count, energy]);
        let sep = &sim.separation;
        self.rows.extend_from_slice(&[sep.opened.len() as f64, sep.parents.len() as f64, sep.fracture_energy()]);
        for r in &sim.reactions {
            self.rows.extend_from_slice(r);
        }
        for (b, body) in sim.rigid_bodies.iter().enumerate() {
            self.rows.extend_from_slice(&body.force);
            self.rows.extend_from_slice(&body.moment);
            self.rows.extend_from_slice(&body.position);
            self.rows.push(sim.contact_area[b]);
            self.rows.push(sim.contact_nodes_in_contact[b] as f64);
            if body.bow_from_x.is_some() {
                self.rows.extend_from_slice(&body.bow_force);
            }
        }
    }

    /// Column `name` of the time history.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let c = self.columns.iter().position(|n| n == name)?;
        Some(self.rows.chunks(self.columns.len()).map(|r| r[c]).collect())
    }

    pub fn record_frame(&mut self, sim: &Simulation) -> Result<(), IoError> {
        let name = format!("frames/{:04}", self.frames.len());
        let n_nodes = sim.x.len();
        let n_el = sim.elements.len();
        let g = self.root.group_mut(&name);
        g.set_attr("time", Attr::F64(sim.time));
        g.put(io::FRAME_COORDINATES, Dataset::f64(&[n_nodes, 3], sim.x.iter().flatten().copied().collect())?);
        g.put("displacement", Dataset::f64(&[n_nodes, 3], sim.displacement().into_iter().flatten().collect())?);
        g.put("velocity", Dataset::f64(&[n_nodes, 3], sim.v.iter().flatten().copied().collect())?);
        let els = &sim.elements;
        g.put("alive", Dataset::f64(&[n_el], els.iter().map(|e| if e.alive { 1.0 } else { 0.0 }).collect())?);
        g.put("plastic_strain", Dataset::f64(&[n_el], els.iter().map(|e| e.mp.plastic_strain).collect())?);
        g.put("pressure", Dataset::f64(&[n_el], els.iter().map(|e| e.mp.pressure).collect())?);
        g.put("von_mises", Dataset::f64(&[n_el], els.iter().map(|e| von_mises(&e.mp.deviator)).collect())?);
        g.put("cracked", Dataset::f64(&[n_el], els.iter().map(|e| if e.mp.cracked() { 1.0 } else { 0.0 }).collect())?);
        g.put("crack_strain", Dataset::f64(&[n_el], els.iter().map(|e| e.mp.crack_strain).collect())?);
        let split = n_nodes != self.initial_nodes;
        if split {
            let hexes = sim.model.mesh.hexes.iter().flatten().map(|&n| n as i64).collect();
            g.put("hexahedra", Dataset::i64(&[n_el, 8], hexes)?);
        }
        self.frames.push(XdmfFrame {
            time: sim.time,
            h5_group: name,
            node_fields: NODE_FIELDS.iter().map(|(n, c)| (n.to_string(), *c)).collect(),
            cell_fields: CELL_FIELDS.iter().map(|(n, c)| (n.to_string(), *c)).collect(),
            nodes: split.then_some(n_nodes),
        });
        Ok(())
    }

    /// Writes results.h5 and results.xdmf as they stand.
    pub fn write(&mut self, sim: &Simulation) -> Result<(), IoError> {
        let n_rows = self.rows.len() / self.columns.len();
        let th = self.root.group_mut("time_history");
        th.set_attr("columns", Attr::Str(self.columns.join(",")));
        th.put("data", Dataset::f64(&[n_rows, self.columns.len()], self.rows.clone())?);
        let writer = io::default_writer();
        io::write_atomic(writer.as_ref(), &self.dir.join("results.h5"), &self.root)?;
        let mesh = &sim.model.mesh;
        io::write_xdmf(
            &self.dir.join("results.xdmf"),
            "results.h5",
            self.initial_nodes,
            mesh.n_elements(),
            "mesh/coordinates",
            "mesh/hexahedra",
            &self.frames,
        )
    }

    pub fn n_frames(&self) -> usize {
        self.frames.len()
    }

    /// The buffers a checkpoint saves, so that a resumed run writes the same results.h5.
    pub fn snapshot(&self) -> RecorderState {
        RecorderState {
            columns: self.columns.clone(),
            rows: self.rows.clone(),
            root: self.root.clone(),
            frames: self.frames.clone(),
            initial_nodes: self.initial_nodes,
        }
    }

    /// A recorder holding a saved state, writing into `dir`.
    pub fn restore(state: RecorderState, dir: &Path) -> Recorder {
        let RecorderState { columns, rows, root, frames, initial_nodes } = state;
        Recorder { columns, rows, root, frames, initial_nodes, dir: dir.to_path_buf() }
    }
}

/// Time-history rows, the HDF5 tree (case, mesh, frames) and the XDMF frame list so far.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct RecorderState {
    columns: Vec<String>,
    rows: Vec<f64>,
    root: Group,
    frames: Vec<XdmfFrame>,
    initial_nodes: usize,
}
