//! Hull geometry shared by both simulation modes (issue 3): a closed triangle surface
//! (`TriSurface`), a parametric hull generator honouring the published particulars of the
//! model ships (`parametric`), STL/OBJ import and export, the waterline polygon with per-node
//! hull angles for the reduced mode (`waterline`), and hydrostatics with the 6x6 restoring
//! matrix (`hydrostatics`).
//!
//! # Axes and conventions (used by every function in this module)
//!
//! Ship axes, right-handed: **x forward** (bow at +x), **y to port**, **z up**. SI units (m).
//! Generated hulls put the **keel at z = 0**, the design waterline at **z = draught**, the
//! **origin at the aft perpendicular** (AP: the stern line at the waterline, x = 0) and the
//! forward perpendicular (the stem at the design waterline) at x = length, on the centreplane
//! y = 0. Imported meshes are used in the axes they come in; to match the conventions translate
//! them (`TriSurface::translated`). Angles in structs are radians unless the name ends in `_deg`.
//!
//! Rotations follow the right-hand rule about the axes: positive roll (about +x) lifts the port
//! side, positive pitch (about +y) puts the bow down, positive yaw (about +z) turns the bow to port.
//!
//! A surface is valid when it is closed (every edge shared by exactly two triangles that use it in
//! opposite directions), outward oriented (triangles counter-clockwise seen from outside, so that
//! the signed volume of every connected component is positive) and has no degenerate triangles.
//! `TriSurface::new` enforces this; every error names the triangle or edge at fault.
//!
//! # API
//! - `TriSurface::new(vertices, triangles)` (checked), `check_closed_surface`, accessors,
//!   `signed_volume`, `area`, `bounds`, `normal(t)`, `translated`, `scaled`.
//! - `generate(&HullParticulars, HullResolution) -> Result<TriSurface, HullError>`,
//!   `generate_with_report` (also the fitted shape exponent and achieved Cb);
//!   `HullParticulars::{new, uikku, tor_viking_ii, validate}`.
//! - `import(path)` by extension, `read_stl`, `read_obj`, `parse_stl(bytes, name)`,
//!   `parse_obj(bytes, name)`; `export(surface, path)`, `write_stl_binary`, `write_stl_ascii`,
//!   `write_obj`, and the in-memory `stl_binary_bytes`, `stl_ascii_string`, `obj_string`.
//! - `waterline(surface, z) -> Result<Waterline, HullError>` (one counter-clockwise loop with
//!   per-node position, normal, tangent, flare angle, waterline angle), `waterline_loops`,
//!   `Waterline::{resample, resample_with_corners, contains, area, perimeter, stem_index}`.
//! - `hydrostatics(surface, draught, rho, g) -> Hydrostatics` (V, mass, centre of buoyancy, KB,
//!   waterplane area, centre of flotation, I_T, I_L, BM, KM, wetted area), `gm_t(kg)`,
//!   `gm_l(kg)`, `restoring_matrix(kg, reference) -> [[f64; 6]; 6]`.

// Range checks are written `!(x > 0.0)` on purpose: they also reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod export;
pub mod hydrostatics;
pub mod import;
pub mod parametric;
pub mod surface;
pub mod waterline;

pub use export::{
    export, obj_string, stl_ascii_string, stl_binary_bytes, write_obj, write_stl_ascii, write_stl_binary,
};
pub use hydrostatics::{hydrostatics, Hydrostatics};
pub use import::{import, parse_obj, parse_stl, read_obj, read_stl};
pub use parametric::{generate, generate_with_report, HullParticulars, HullReport, HullResolution};
pub use surface::{check_closed_surface, TriSurface};
pub use waterline::{waterline, waterline_loops, Waterline, WaterlineNode};

use std::fmt;

/// Everything that can go wrong in the hull module. Messages name the file and line (text mesh
/// formats), the triangle, edge or vertex, or the parameter at fault.
#[derive(Debug, Clone, PartialEq)]
pub enum HullError {
    /// A file could not be read or written.
    Io { path: String, message: String },
    /// A mesh file could not be parsed. `line` is 1-based for text formats, `None` for binary.
    Parse { path: String, line: Option<usize>, message: String },
    /// A mesh file parsed but does not describe a valid closed surface. `line` is the line of the
    /// face (OBJ) or facet (ASCII STL) of the triangle at fault, where there is one.
    InFile { path: String, line: Option<usize>, source: Box<HullError> },
    /// No triangles.
    Empty,
    /// A vertex coordinate is NaN or infinite.
    NonFiniteVertex { vertex: usize, position: [f64; 3] },
    /// A triangle refers to a vertex that does not exist.
    IndexOutOfRange { triangle: usize, index: u32, vertex_count: usize },
    /// A triangle with (numerically) zero area: repeated or collinear vertices.
    DegenerateTriangle { triangle: usize, vertices: [u32; 3], twice_area: f64 },
    /// An edge used by only one triangle: the surface has a hole.
    OpenEdge { edge: [u32; 2], triangle: usize, from: [f64; 3], to: [f64; 3] },
    /// An edge shared by more than two triangles.
    NonManifoldEdge { edge: [u32; 2], triangles: Vec<usize> },
    /// Two triangles use their shared edge in the same direction: one of them is flipped.
    InconsistentOrientation { edge: [u32; 2], triangles: [usize; 2] },
    /// A closed component has negative signed volume: its normals point inward.
    InwardNormals { component: usize, first_triangle: usize, signed_volume: f64 },
    /// A closed component encloses no volume (e.g. a doubly covered flat patch).
    ZeroVolume { component: usize, first_triangle: usize },
    /// A generator or function argument out of its valid range.
    InvalidParameter { name: &'static str, value: f64, message: String },
    /// The waterline could not be formed at this height.
    Waterline { z: f64, message: String },
}

fn p3(p: &[f64; 3]) -> String {
    format!("({:.6}, {:.6}, {:.6})", p[0], p[1], p[2])
}

impl fmt::Display for HullError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HullError::Io { path, message } => write!(f, "{path}: {message}"),
            HullError::Parse { path, line: Some(line), message } => write!(f, "{path}:{line}: {message}"),
            HullError::Parse { path, line: None, message } => write!(f, "{path}: {message}"),
            HullError::InFile { path, line: Some(line), source } => write!(f, "{path}:{line}: {source}"),
            HullError::InFile { path, line: None, source } => write!(f, "{path}: {source}"),
            HullError::Empty => write!(f, "the surface has no triangles"),
            HullError::NonFiniteVertex { vertex, position } => {
                write!(f, "vertex {vertex} has a non-finite coordinate {position:?}")
            }
            HullError::IndexOutOfRange { triangle, index, vertex_count } => {
                write!(f, "triangle {triangle} refers to vertex {index}, but there are only {vertex_count} vertices")
            }
            HullError::DegenerateTriangle { triangle, vertices, twice_area } => write!(
                f,
                "triangle {triangle} (vertices {}, {}, {}) is degenerate: twice its area is {twice_area:.3e} \
                 (repeated or collinear vertices)",
                vertices[0], vertices[1], vertices[2]
            ),
            HullError::OpenEdge { edge, triangle, from, to } => write!(
                f,
                "open edge ({}, {}) from {} to {} of triangle {triangle}: no other triangle shares it, \
                 the surface has a hole there",
                edge[0],
                edge[1],
                p3(from),
                p3(to)
            ),
            HullError::NonManifoldEdge { edge, triangles } => write!(
                f,
                "non-manifold edge ({}, {}) is shared by {} triangles {:?} (a closed surface needs exactly two)",
                edge[0],
                edge[1],
                triangles.len(),
                triangles
            ),
            HullError::InconsistentOrientation { edge, triangles } => write!(
                f,
                "triangles {} and {} use their shared edge ({}, {}) in the same direction: \
                 one of them is flipped (inconsistent orientation)",
                triangles[0], triangles[1], edge[0], edge[1]
            ),
            HullError::InwardNormals { component, first_triangle, signed_volume } => write!(
                f,
                "the normals point inward: closed component {component} (from triangle {first_triangle}) has \
                 signed volume {signed_volume:.6e} m^3 < 0; reverse the vertex order of its triangles"
            ),
            HullError::ZeroVolume { component, first_triangle } => {
                write!(f, "closed component {component} (from triangle {first_triangle}) encloses no volume")
            }
            HullError::InvalidParameter { name, value, message } => {
                write!(f, "invalid {name} = {value}: {message}")
            }
            HullError::Waterline { z, message } => write!(f, "waterline at z = {z} m: {message}"),
        }
    }
}

impl std::error::Error for HullError {}

impl HullError {
    /// The error inside `InFile`, or `self`.
    pub fn root(&self) -> &HullError {
        match self {
            HullError::InFile { source, .. } => source.root(),
            e => e,
        }
    }

    /// The (first) triangle a surface error is about, if any.
    pub fn triangle(&self) -> Option<usize> {
        match self {
            HullError::IndexOutOfRange { triangle, .. }
            | HullError::DegenerateTriangle { triangle, .. }
            | HullError::OpenEdge { triangle, .. } => Some(*triangle),
            HullError::InconsistentOrientation { triangles, .. } => Some(triangles[0]),
            HullError::NonManifoldEdge { triangles, .. } => triangles.first().copied(),
            HullError::InwardNormals { first_triangle, .. } | HullError::ZeroVolume { first_triangle, .. } => {
                Some(*first_triangle)
            }
            HullError::InFile { source, .. } => source.triangle(),
            _ => None,
        }
    }
}
