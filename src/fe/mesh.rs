//! Hexahedral mesh: nodes, 8-node bricks (LS-DYNA node order), named node sets, the
//! node -> element incidence used for deterministic force assembly, and the face topology
//! (every face knows its one or two elements) on which exterior surfaces and eroding
//! contact are built.
//!
//! Node order of a brick (natural coordinates xi, eta, zeta):
//! 0 (-,-,-) 1 (+,-,-) 2 (+,+,-) 3 (-,+,-) 4 (-,-,+) 5 (+,-,+) 6 (+,+,+) 7 (-,+,+).

use std::collections::{BTreeMap, HashMap};

/// No element on this side of a face.
pub const NO_ELEMENT: u32 = u32::MAX;

/// Local node numbers of the six faces, ordered so that the normal points out of the brick.
pub const HEX_FACES: [[usize; 4]; 6] = [
    [0, 3, 2, 1], // zeta = -1
    [4, 5, 6, 7], // zeta = +1
    [0, 1, 5, 4], // eta = -1
    [2, 3, 7, 6], // eta = +1
    [0, 4, 7, 3], // xi = -1
    [1, 2, 6, 5], // xi = +1
];

#[derive(Debug, Clone, PartialEq)]
pub struct MeshError(pub String);

impl std::fmt::Display for MeshError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for MeshError {}

/// A quadrilateral face of the mesh with the elements on its two sides.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Face {
    /// Nodes, ordered outward for `elements[0]`.
    pub nodes: [u32; 4],
    /// `elements[1] == NO_ELEMENT` for a face on the outer boundary.
    pub elements: [u32; 2],
}

impl Face {
    /// Area vector of the (possibly warped) quadrilateral, half the cross product of its
    /// diagonals: outward for `elements[0]`, its length the projected area.
    pub fn area_vector(&self, x: &[crate::fe::hex8::Vec3]) -> crate::fe::hex8::Vec3 {
        use crate::fe::hex8::{cross, sub};
        let n = self.nodes.map(|i| x[i as usize]);
        cross(sub(n[2], n[0]), sub(n[3], n[1])).map(|a| 0.5 * a)
    }
}

#[derive(Debug, Clone, Default)]
pub struct Mesh {
    pub coords: Vec<[f64; 3]>,
    pub hexes: Vec<[u32; 8]>,
    pub node_sets: BTreeMap<String, Vec<u32>>,
    pub element_sets: BTreeMap<String, Vec<u32>>,
}

/// Compressed node -> slot incidence (CSR). `Mesh::incidence`: (element, local node) sorted by
/// element, the fixed order in which element forces are summed at a node, independent of the
/// thread count.
#[derive(Debug, Clone)]
pub struct Incidence {
    pub offsets: Vec<u32>,
    /// For `Mesh::incidence`, `8 * element + local_node`.
    pub slots: Vec<u32>,
}

impl Incidence {
    /// The CSR of (node, slot) pairs: each node's slots in the order the pairs come.
    pub fn from_pairs(n_nodes: usize, pairs: impl Iterator<Item = (u32, u32)> + Clone) -> Incidence {
        let mut offsets = vec![0u32; n_nodes + 1];
        for (n, _) in pairs.clone() {
            offsets[n as usize + 1] += 1;
        }
        for i in 0..n_nodes {
            offsets[i + 1] += offsets[i];
        }
        let mut fill = offsets.clone();
        let mut slots = vec![0u32; offsets[n_nodes] as usize];
        for (n, slot) in pairs {
            slots[fill[n as usize] as usize] = slot;
            fill[n as usize] += 1;
        }
        Incidence { offsets, slots }
    }

    /// The slots of node n.
    #[inline]
    pub fn of(&self, n: usize) -> &[u32] {
        &self.slots[self.offsets[n] as usize..self.offsets[n + 1] as usize]
    }
}

impl Mesh {
    pub fn n_nodes(&self) -> usize {
        self.coords.len()
    }
    pub fn n_elements(&self) -> usize {
        self.hexes.len()
    }

    /// Checks connectivity and orientation: every node index exists and every brick has a
    /// positive volume (an inverted or degenerate element is an error naming the element).
    pub fn check(&self) -> Result<(), MeshError> {
        let n = self.coords.len() as u32;
        for (e, hex) in self.hexes.iter().enumerate() {
            if let Some(bad) = hex.iter().find(|&&i| i >= n) {
                return Err(MeshError(format!("element {e}: node {bad} does not exist ({n} nodes)")));
            }
            let x = self.element_coords(e);
            let (_, vol) = crate::fe::hex8::volume_gradient(&x);
            if !(vol > 0.0) {
                return Err(MeshError(format!(
                    "element {e} is inverted or degenerate (volume {vol:.3e} m^3): check its node order {hex:?}"
                )));
            }
        }
        for (name, set) in &self.node_sets {
            if let Some(bad) = set.iter().find(|&&i| i >= n) {
                return Err(MeshError(format!("node set `{name}`: node {bad} does not exist")));
            }
        }
        let m = self.hexes.len() as u32;
        for (name, set) in &self.element_sets {
            if let Some(bad) = set.iter().find(|&&i| i >= m) {
                return Err(MeshError(format!("element set `{name}`: element {bad} does not exist")));
            }
        }
        Ok(())
    }

    pub fn element_coords(&self, e: usize) -> [[f64; 3]; 8] {
        let hex = &self.hexes[e];
        std::array::from_fn(|k| self.coords[hex[k] as usize])
    }

    pub fn incidence(&self) -> Incidence {
        let pairs = self.hexes.iter().enumerate().flat_map(|(e, hex)| hex.iter().enumerate().map(move |(k, &n)| (n, 8 * e as u32 + k as u32)));
        Incidence::from_pairs(self.n_nodes(), pairs)
    }

    /// All faces, each once, with the elements on both sides (in element order: deterministic).
    pub fn faces(&self) -> Vec<Face> {
        let mut index: HashMap<[u32; 4], usize> = HashMap::with_capacity(self.hexes.len() * 3);
        let mut faces: Vec<Face> = Vec::with_capacity(self.hexes.len() * 3);
        for (e, hex) in self.hexes.iter().enumerate() {
            for local in HEX_FACES {
                let nodes = local.map(|k| hex[k]);
                let mut key = nodes;
                key.sort_unstable();
                match index.get(&key) {
                    Some(&f) => faces[f].elements[1] = e as u32,
                    None => {
                        index.insert(key, faces.len());
                        faces.push(Face { nodes, elements: [e as u32, NO_ELEMENT] });
                    }
                }
            }
        }
        faces
    }

    /// Elements whose centroid satisfies `pred`.
    pub fn elements_where(&self, pred: impl Fn(&[f64; 3]) -> bool) -> Vec<u32> {
        (0..self.hexes.len())
            .filter(|&e| {
                let x = self.element_coords(e);
                let c = [0, 1, 2].map(|d| 0.125 * x.iter().map(|p| p[d]).sum::<f64>());
                pred(&c)
            })
            .map(|e| e as u32)
            .collect()
    }

    /// Appends the nodes and bricks of `other`, renumbered after this mesh's (no nodes are
    /// merged: the two bodies stay apart). Node and element sets of `other` are not carried.
    pub fn append(&mut self, other: &Mesh) {
        let offset = self.coords.len() as u32;
        self.coords.extend_from_slice(&other.coords);
        self.hexes.extend(other.hexes.iter().map(|h| h.map(|n| n + offset)));
    }

    /// Nodes whose coordinates satisfy `pred`.
    pub fn nodes_where(&self, pred: impl Fn(&[f64; 3]) -> bool) -> Vec<u32> {
        (0..self.coords.len() as u32).filter(|&i| pred(&self.coords[i as usize])).collect()
    }
}

/// Structured brick mesh of the box `origin + [0, size]` with `n = [nx, ny, nz]` elements.
pub fn block(origin: [f64; 3], size: [f64; 3], n: [usize; 3]) -> Result<Mesh, MeshError> {
    if n.iter().any(|&k| k == 0) || size.iter().any(|&s| !(s > 0.0)) {
        return Err(MeshError(format!("block mesh needs positive sizes and counts, got size {size:?}, n {n:?}")));
    }
    let lines: [Vec<f64>; 3] = std::array::from_fn(|a| uniform_lines(origin[a], size[a], n[a]));
    block_on_lines(&lines[0], &lines[1], &lines[2])
}

/// Node lines of `n` equal elements over [start, start + size].
pub fn uniform_lines(start: f64, size: f64, n: usize) -> Vec<f64> {
    (0..=n).map(|i| start + size * i as f64 / n as f64).collect()
}

/// A structured brick mesh on the node lines `xs`, `ys`, `zs` (each increasing, at least two),
/// numbered as `block`.
pub fn block_on_lines(xs: &[f64], ys: &[f64], zs: &[f64]) -> Result<Mesh, MeshError> {
    for (axis, lines) in [("x", xs), ("y", ys), ("z", zs)] {
        if lines.len() < 2 || lines.windows(2).any(|w| !(w[1] > w[0])) {
            return Err(MeshError(format!("block mesh needs at least two increasing node lines along {axis}, got {lines:?}")));
        }
    }
    let [nx, ny, nz] = [xs.len() - 1, ys.len() - 1, zs.len() - 1];
    let node = |i: usize, j: usize, k: usize| (i + (nx + 1) * (j + (ny + 1) * k)) as u32;
    let mut coords = Vec::with_capacity((nx + 1) * (ny + 1) * (nz + 1));
    for &z in zs {
        for &y in ys {
            for &x in xs {
                coords.push([x, y, z]);
            }
        }
    }
    let mut hexes = Vec::with_capacity(nx * ny * nz);
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                hexes.push([
                    node(i, j, k),
                    node(i + 1, j, k),
                    node(i + 1, j + 1, k),
                    node(i, j + 1, k),
                    node(i, j, k + 1),
                    node(i + 1, j, k + 1),
                    node(i + 1, j + 1, k + 1),
                    node(i, j + 1, k + 1),
                ]);
            }
        }
    }
    Ok(Mesh { coords, hexes, ..Default::default() })
}

/// Orientation of the cubes of a voxel cone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum VoxelGrid {
    /// Cube faces normal to x, y, z: the cone surface is a stair of flat terraces.
    AxisAligned,
    /// The cube diagonal [1, 1, 1] along the cone axis: a plate normal to the axis meets the
    /// ice at cube corners and crushes it progressively instead of a terrace at a time.
    DiagonalUp,
}

/// Ice cone of base radius `radius` and height `height` on z = 0 with its axis on z, meshed
/// with cubes of edge `h`: the bricks of a regular grid whose centre lies inside the cone
/// (a voxel mesh). Uniform elements keep the time step at h/c everywhere; the surface is
/// stepped at the element scale, and the cross-section at depth d below the tip is pi d^2 to
/// within that scale. Nodes within `h` of the lowest node form the node set `base`.
pub fn voxel_cone(radius: f64, height: f64, h: f64, grid: VoxelGrid) -> Result<Mesh, MeshError> {
    if !(radius > 0.0 && height > 0.0 && h > 0.0 && h < radius.min(height)) {
        return Err(MeshError(format!("cone mesh needs 0 < h < min(radius, height); got r {radius}, height {height}, h {h}")));
    }
    let rotation = match grid {
        VoxelGrid::AxisAligned => [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        VoxelGrid::DiagonalUp => diagonal_to_z(),
    };
    // A grid-frame cube around the cone's bounding sphere, centred at mid-height.
    let half = (radius * radius + 0.25 * height * height).sqrt();
    let n = (2.0 * half / h).ceil() as usize;
    let side = n as f64 * h;
    // Axis-aligned: the lowest grid plane is the base z = 0; rotated: centred at mid-height.
    let centre = match grid {
        VoxelGrid::AxisAligned => [0.0, 0.0, 0.5 * side],
        VoxelGrid::DiagonalUp => [0.0, 0.0, 0.5 * height],
    };
    let mut grid_mesh = block([-0.5 * side; 3], [side; 3], [n; 3])?;
    for p in grid_mesh.coords.iter_mut() {
        let r = rotation.map(|row| row[0] * p[0] + row[1] * p[1] + row[2] * p[2]);
        *p = [r[0] + centre[0], r[1] + centre[1], r[2] + centre[2]];
    }
    let inside = |c: [f64; 3]| c[2] >= 0.0 && (c[0] * c[0] + c[1] * c[1]).sqrt() <= radius * (1.0 - c[2] / height);
    let keep: Vec<usize> = (0..grid_mesh.n_elements())
        .filter(|&e| {
            let x = grid_mesh.element_coords(e);
            inside([0, 1, 2].map(|d| 0.125 * x.iter().map(|p| p[d]).sum::<f64>()))
        })
        .collect();
    let mut mesh = compact(&grid_mesh, &keep);
    let z_min = mesh.coords.iter().map(|p| p[2]).fold(f64::INFINITY, f64::min);
    let base = mesh.nodes_where(|p| p[2] <= z_min + h * (1.0 + 1e-9));
    mesh.node_sets.insert("base".into(), base);
    Ok(mesh)
}

/// Rotation that carries the unit diagonal (1, 1, 1)/sqrt(3) onto the z axis (Rodrigues).
fn diagonal_to_z() -> [[f64; 3]; 3] {
    let s3 = 3f64.sqrt();
    // axis k = a x z / |a x z| = (1, -1, 0)/sqrt(2), cos = 1/sqrt(3), sin = sqrt(2/3)
    let k = [1.0 / 2f64.sqrt(), -1.0 / 2f64.sqrt(), 0.0];
    let (c, s) = (1.0 / s3, (2.0f64 / 3.0).sqrt());
    let kx = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let kk: f64 = (0..3).map(|m| kx[i][m] * kx[m][j]).sum();
            (if i == j { 1.0 } else { 0.0 }) + s * kx[i][j] + (1.0 - c) * kk
        })
    })
}

/// The sub-mesh of the listed elements with its used nodes renumbered in order (node and
/// element sets are not carried).
pub(crate) fn compact(mesh: &Mesh, keep: &[usize]) -> Mesh {
    let mut new_id = vec![u32::MAX; mesh.n_nodes()];
    for &e in keep {
        for &n in &mesh.hexes[e] {
            new_id[n as usize] = 0;
        }
    }
    let mut coords = Vec::new();
    for (old, id) in new_id.iter_mut().enumerate() {
        if *id == 0 {
            *id = coords.len() as u32;
            coords.push(mesh.coords[old]);
        }
    }
    let hexes = keep.iter().map(|&e| mesh.hexes[e].map(|n| new_id[n as usize])).collect();
    Mesh { coords, hexes, ..Default::default() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn block_faces_and_incidence() {
        let m = block([0.0; 3], [2.0, 1.0, 1.0], [2, 1, 1]).unwrap();
        assert_eq!(m.n_nodes(), 12);
        let faces = m.faces();
        // 2 bricks: 12 faces counted per brick, one shared.
        assert_eq!(faces.len(), 11);
        assert_eq!(faces.iter().filter(|f| f.elements[1] != NO_ELEMENT).count(), 1);
        let inc = m.incidence();
        assert_eq!(inc.slots.len(), 16);
        m.check().unwrap();
    }

    /// The voxel cone's volume approaches pi r^2 H / 3 as h -> 0 (within 5 % at r/h = 20).
    #[test]
    fn voxel_cone_volume() {
        for grid in [VoxelGrid::AxisAligned, VoxelGrid::DiagonalUp] {
            let m = voxel_cone(1.0, 1.0, 0.05, grid).unwrap();
            let v = m.n_elements() as f64 * 0.05f64.powi(3);
            let exact = std::f64::consts::PI / 3.0;
            assert!((v - exact).abs() < 0.05 * exact, "{grid:?}: {v} vs {exact}");
            m.check().unwrap();
            assert!(!m.node_sets["base"].is_empty());
        }
        let r = diagonal_to_z();
        let z = r.map(|row| row.iter().sum::<f64>() / 3f64.sqrt());
        assert!(z[0].abs() < 1e-15 && z[1].abs() < 1e-15 && (z[2] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn inverted_element_is_named() {
        let mut m = block([0.0; 3], [1.0; 3], [1, 1, 2]).unwrap();
        m.hexes[1].swap(0, 4);
        m.hexes[1].swap(1, 5);
        m.hexes[1].swap(2, 6);
        m.hexes[1].swap(3, 7);
        let err = m.check().unwrap_err().to_string();
        assert!(err.contains("element 1"), "{err}");
    }
}
