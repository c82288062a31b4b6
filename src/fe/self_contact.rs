//! Ice-ice eroding self-contact: nodes of the live ice surface (not the free nodes of fully
//! eroded elements, which would be found deep behind the faces erosion exposes) against
//! exterior faces of other, non-adjacent elements (LS-DYNA *CONTACT_ERODING_SINGLE_SURFACE; seed 002 Table 5, friction
//! 0.25). Broken pieces pressed together are kept from passing through each other.
//!
//! Search: (node, face) candidate pairs within `depth + margin` are listed from a uniform
//! grid of the faces (`FaceGrid`) and kept until some node has moved more than `margin / 2` since
//! the list was built (or the surface changed by erosion): a Verlet list. Of the faces whose
//! box holds a node, the list keeps only those the node can come through before the next
//! rebuild (`can_come_through`: within depth + margin of a triangle and at most the margin in
//! front of it).
//! Narrow phase: each quad face is split into two triangles; a node penetrates a face when its
//! projection falls inside a triangle and it lies behind it by less than `depth` (a fraction of
//! the smallest element length, so that a node is never taken to penetrate the far side of the
//! ice it sits on). Faces of elements that contain the node are excluded. Faces that hold a
//! copy of the node split off by a discrete crack (`separation`) push nothing (the crack's own
//! closure springs hold its two sides) but still count when the face the node came through is
//! chosen, so that a node beside its crack is not taken to have come through a face behind it.
//! A node counts as behind a face only if it is also inside the face's brick (a node beside a
//! brick, past one of its other faces, can lie behind a face's plane within the depth).
//! Among the penetrated
//! faces the shallowest is the one the node came through.
//! Force: penalty f_n = k d along the face normal on the node, k = f m*/dt0^2 with
//! m* = m_node m_face/(m_node + m_face) (mass-based, as for the rigid contact), and the reaction
//! on the face nodes by the barycentric weights of the projection; Coulomb friction regularised
//! by the slip in one step, |f_t| = min(mu f_n, k |v_t| dt), opposing the relative tangential
//! velocity (no stored tangential state).
//! Limitation: node-to-face penalty on two-triangle faces is not exactly conservative: a node
//! that crosses to the next triangle or face at another depth, or sits exactly on a vertex of
//! the other body (node-on-node alignment), gains or loses penalty energy
//! (tests/ice_ice_self_contact.rs measures -4.4 % of the impact energy for offset blocks).

use rayon::prelude::*;

use crate::fe::contact::{pushing_depth, Revealed};
use crate::fe::hex8::{add, cross, dot, sub, Vec3};
use crate::fe::mesh::Face;

/// Barycentric tolerance of the node-to-face test: round-off only. A node exactly on an edge or
/// vertex stays in contact with one of the faces sharing it; a wider band would catch nodes
/// beside a face's edge and feed penalty energy in (measured: 1e-3 turns the -4.4 % contact
/// energy of tests/ice_ice_self_contact.rs into -37 %).
const NODE_EDGE_TOLERANCE: f64 = 1e-9;

/// Flag on a candidate face that holds a copy of the node (module header).
const SIBLING: u32 = 1 << 31;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelfContactParams {
    pub penalty_factor: f64,
    pub friction: f64,
    /// Deepest penetration recognised, m.
    pub depth: f64,
    /// Extra distance of the candidate list, m.
    pub margin: f64,
}

/// One penetration: node pushed by `force`, the face's nodes take -force with `weights`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Penetration {
    pub node: u32,
    pub face_nodes: [u32; 3],
    pub weights: [f64; 3],
    pub force: Vec3,
}

#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct SelfContact {
    /// Candidate faces (indices into the exterior list) of each contact node.
    candidates: Vec<(u32, Vec<u32>)>,
    built_at: Vec<Vec3>,
    valid: bool,
    /// Per node: the call at which it was last in contact and its revealed-penetration state
    /// then (`contact` module header; grows with the node count).
    revealed: Vec<(u64, Option<Revealed>)>,
    calls: u64,
    /// Candidate-list rebuilds by this process (a diagnostic of the Verlet margin; summary.json
    /// `self_contact_rebuilds`).
    #[serde(skip)]
    rebuilds: u64,
    /// Derived from `candidates` (rebuilt after a resume): the faces in some candidate list,
    /// ascending, the slot of each face in that list, and their two triangles at this step.
    #[serde(skip)]
    tested: Vec<u32>,
    #[serde(skip)]
    slot: Vec<u32>,
    #[serde(skip)]
    triangles: Vec<[Option<Triangle>; 2]>,
}

impl SelfContact {
    /// Forces the next call to rebuild the candidate list (the surface changed).
    pub fn invalidate(&mut self) {
        self.valid = false;
    }

    /// Candidate-list rebuilds so far in this process.
    pub fn rebuilds(&self) -> u64 {
        self.rebuilds
    }

    #[allow(clippy::too_many_arguments)]
    pub fn penetrations(
        &mut self,
        p: &SelfContactParams,
        nodes: &[u32],
        faces: &[Face],
        hexes: &[[u32; 8]],
        family: &[u32],
        x: &[Vec3],
        v: &[Vec3],
        mass: &[f64],
        dt: f64,
        dt_initial: f64,
        revealing: bool,
    ) -> Vec<Penetration> {
        if !self.valid || self.moved_too_far(nodes, x, p.margin) {
            self.rebuild(p, nodes, faces, hexes, family, x);
        }
        if self.slot.len() != faces.len() {
            self.index_tested_faces(faces.len());
        }
        self.tested
            .par_iter()
            .map(|&f| {
                let q = faces[f as usize].nodes.map(|i| x[i as usize]);
                [Triangle::new([q[0], q[1], q[2]]), Triangle::new([q[0], q[2], q[3]])]
            })
            .collect_into_vec(&mut self.triangles);
        let (candidates, slot, triangles) = (&self.candidates, &self.slot, &self.triangles);
        let found: Vec<Option<(usize, f64, [u32; 3], [f64; 3], Vec3)>> = candidates
            .par_iter()
            .map(|(n, list)| {
                let n = *n as usize;
                let mut best: Option<(f64, [u32; 3], [f64; 3], Vec3, bool)> = None;
                for &entry in list {
                    let sibling = entry & SIBLING != 0;
                    let f = (entry & !SIBLING) as usize;
                    let (face, prepared) = (&faces[f], &triangles[slot[f] as usize]);
                    let q = face.nodes;
                    for (tri, prepared) in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]].into_iter().zip(prepared) {
                        // The brick test last: only a hit shallower than the best so far
                        // can change the answer.
                        let hit = prepared.and_then(|t| t.behind(x[n], p.depth, NODE_EDGE_TOLERANCE));
                        if let Some((depth, w, normal)) = hit {
                            if best.is_none_or(|b| depth < b.0) && inside_brick(x[n], &hexes[face.elements[0] as usize], x) {
                                best = Some((depth, tri, w, normal, sibling));
                            }
                        }
                    }
                }
                best.filter(|b| !b.4).map(|(depth, tri, w, normal, _)| (n, depth, tri, w, normal))
            })
            .collect();
        // Revealed penetrations (`contact` module header) once the surface has changed
        // (`revealing`: bricks eroded or nodes split): a node found deep behind a face, one
        // that erosion or a crack has exposed or turned, pushes with what its motion makes.
        // Before any change every reference stays 0 and the whole depth pushes.
        self.calls += 1;
        if self.revealed.len() < x.len() {
            self.revealed.resize(x.len(), (0, None));
        }
        let calls = self.calls;
        found
            .into_iter()
            .flatten()
            .map(|(n, depth, tri, w, normal)| {
                let m_face: f64 = (0..3).map(|k| w[k] * mass[tri[k] as usize]).sum();
                let m_star = mass[n] * m_face / (mass[n] + m_face);
                let k = p.penalty_factor * m_star / (dt_initial * dt_initial);
                let v_face = (0..3).fold([0.0; 3], |acc, i| add(acc, v[tri[i] as usize].map(|a| a * w[i])));
                let v_rel = sub(v[n], v_face);
                let (last, state) = self.revealed[n];
                let mut state = if last + 1 == calls { state } else { None };
                let approach = (-dot(v_rel, normal)).max(0.0) * dt;
                let fn_mag = k * pushing_depth(&mut state, depth, approach, revealing, revealing);
                self.revealed[n] = (calls, state);
                let v_t = sub(v_rel, normal.map(|a| a * dot(v_rel, normal)));
                let slip = dot(v_t, v_t).sqrt();
                let ft = if slip > 0.0 { (p.friction * fn_mag).min(k * slip * dt) / slip } else { 0.0 };
                let force = add(normal.map(|a| a * fn_mag), v_t.map(|a| -a * ft));
                Penetration { node: n as u32, face_nodes: tri, weights: w, force }
            })
            .collect()
    }

    /// Whether a contact node has moved half the margin since the candidates were built. Only
    /// the contact nodes count: the faces' nodes are among them, and the free nodes of fully
    /// eroded elements, which take part in no pair, may drift fast (one such node used to
    /// trigger a rebuild every few dozen steps of test 301).
    fn moved_too_far(&self, nodes: &[u32], x: &[Vec3], margin: f64) -> bool {
        let limit = 0.25 * margin * margin;
        self.built_at.len() != x.len()
            || nodes.par_iter().any(|&n| {
                let d = sub(x[n as usize], self.built_at[n as usize]);
                dot(d, d) > limit
            })
    }

    fn rebuild(&mut self, p: &SelfContactParams, nodes: &[u32], faces: &[Face], hexes: &[[u32; 8]], family: &[u32], x: &[Vec3]) {
        let grid = FaceGrid::new(faces, x, p.depth + p.margin);
        self.candidates = nodes
            .par_iter()
            .filter_map(|&n| {
                let own = family[n as usize];
                let list: Vec<u32> = grid
                    .near(x[n as usize])
                    .filter(|&f| !hexes[faces[f as usize].elements[0] as usize].contains(&n))
                    .filter(|&f| can_come_through(x[n as usize], &faces[f as usize], x, p.depth, p.margin))
                    .map(|f| if faces[f as usize].nodes.iter().any(|&m| family[m as usize] == own) { f | SIBLING } else { f })
                    .collect();
                // A node whose every candidate holds a copy of it pushes nothing before the
                // next rebuild (the shallowest face it is behind is always such a face).
                list.iter().any(|&e| e & SIBLING == 0).then_some((n, list))
            })
            .collect();
        self.built_at = x.to_vec();
        self.valid = true;
        self.rebuilds += 1;
        self.index_tested_faces(faces.len());
    }

    /// `tested` and `slot` from the candidate lists.
    fn index_tested_faces(&mut self, n_faces: usize) {
        let mut tested: Vec<u32> = self.candidates.iter().flat_map(|(_, list)| list.iter().map(|&e| e & !SIBLING)).collect();
        tested.sort_unstable();
        tested.dedup();
        self.slot = vec![u32::MAX; n_faces];
        for (i, &f) in tested.iter().enumerate() {
            self.slot[f as usize] = i as u32;
        }
        self.tested = tested;
    }
}

/// Uniform grid of faces over the box of their padded boxes, each face entered in every cell
/// its box (padded by `reach`) touches, the cells stored flat (CSR, faces ascending in each);
/// `near(q)` gives the faces whose padded box contains q, in face order. The cell is at least
/// the largest face span and `reach`, and grows when the box would need more than
/// `CELLS_PER_FACE` cells per face (a few faces spread far apart).
pub(crate) struct FaceGrid {
    cell: f64,
    origin: Vec3,
    dims: [usize; 3],
    offsets: Vec<u32>,
    slots: Vec<u32>,
    boxes: Vec<(Vec3, Vec3)>,
}

const CELLS_PER_FACE: f64 = 8.0;

impl FaceGrid {
    pub(crate) fn new(faces: &[Face], x: &[Vec3], reach: f64) -> FaceGrid {
        let mut cell = faces.iter().map(|f| face_span(f, x)).fold(0.0, f64::max).max(reach).max(1e-9);
        let boxes: Vec<(Vec3, Vec3)> = faces.iter().map(|f| face_box(f, x, reach)).collect();
        let (mut origin, mut top) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for (lo, hi) in &boxes {
            for d in 0..3 {
                origin[d] = origin[d].min(lo[d]);
                top[d] = top[d].max(hi[d]);
            }
        }
        if boxes.is_empty() {
            origin = [0.0; 3];
            top = [0.0; 3];
        }
        let extent: Vec3 = std::array::from_fn(|d| top[d] - origin[d]);
        let budget = CELLS_PER_FACE * faces.len().max(1) as f64;
        let cells_at = |c: f64| extent.iter().map(|e| (e / c).floor() + 1.0).product::<f64>();
        while cells_at(cell) > budget {
            cell *= 1.5;
        }
        let dims = extent.map(|e| (e / cell).floor() as usize + 1);
        let mut grid = FaceGrid { cell, origin, dims, offsets: vec![0; dims[0] * dims[1] * dims[2] + 1], slots: Vec::new(), boxes: Vec::new() };
        let mut count = vec![0u32; grid.offsets.len()];
        for b in &boxes {
            grid.cells_of(b).for_each(|c| count[c + 1] += 1);
        }
        for c in 1..count.len() {
            count[c] += count[c - 1];
        }
        let mut fill = count.clone();
        let mut slots = vec![0u32; count[count.len() - 1] as usize];
        for (i, b) in boxes.iter().enumerate() {
            for c in grid.cells_of(b) {
                slots[fill[c] as usize] = i as u32;
                fill[c] += 1;
            }
        }
        grid.offsets = count;
        grid.slots = slots;
        grid.boxes = boxes;
        grid
    }

    /// The flat indices of the cells a box touches.
    fn cells_of(&self, (lo, hi): &(Vec3, Vec3)) -> impl Iterator<Item = usize> + '_ {
        let (a, z) = (self.key(*lo), self.key(*hi));
        let dims = self.dims;
        (a[0]..=z[0]).flat_map(move |cx| (a[1]..=z[1]).flat_map(move |cy| (a[2]..=z[2]).map(move |cz| (cx * dims[1] + cy) * dims[2] + cz)))
    }

    /// The cell indices of q along the three axes, clamped into the grid (exact for the
    /// corners of the boxes, from which the grid's extent is taken).
    fn key(&self, q: Vec3) -> [usize; 3] {
        std::array::from_fn(|d| (((q[d] - self.origin[d]) / self.cell).floor().max(0.0) as usize).min(self.dims[d] - 1))
    }

    pub(crate) fn near(&self, q: Vec3) -> impl Iterator<Item = u32> + '_ {
        let inside = move |f: &u32| {
            let (lo, hi) = self.boxes[*f as usize];
            (0..3).all(|d| q[d] >= lo[d] && q[d] <= hi[d])
        };
        let k = self.key(q);
        let c = (k[0] * self.dims[1] + k[1]) * self.dims[2] + k[2];
        self.slots[self.offsets[c] as usize..self.offsets[c + 1] as usize].iter().copied().filter(inside)
    }
}

/// Box of a face's nodes widened by `pad` on every side.
pub(crate) fn face_box(f: &Face, x: &[Vec3], pad: f64) -> (Vec3, Vec3) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &n in &f.nodes {
        for d in 0..3 {
            lo[d] = lo[d].min(x[n as usize][d] - pad);
            hi[d] = hi[d].max(x[n as usize][d] + pad);
        }
    }
    (lo, hi)
}

fn face_span(f: &Face, x: &[Vec3]) -> f64 {
    let (lo, hi) = face_box(f, x, 0.0);
    (0..3).map(|d| hi[d] - lo[d]).fold(0.0, f64::max)
}

/// Whether the node at `q` can be found behind one of the face's two triangles before the next
/// rebuild, when every contact node (the face's among them) moves at most half the margin:
/// then the node and any point of the face move apart by at most the margin, so a node that
/// will be behind a triangle by at most the search depth, with its projection inside it, is now
/// within `depth + margin` of that triangle and at most `margin` in front of its plane (the
/// triangle cannot turn over within such a motion: its heights are far above the margin). The
/// padded boxes of the grid hold these pairs and more. Measured on test 303 with cracks at
/// 31.8 s: 359k pairs in the boxes (14.3k nodes), 126k kept (9.6k nodes), 1.29 times the
/// simulated time in the same wall time, and the history the same to the bit.
/// The rigid vertices' list uses the same test (`contact::VertexCandidates`).
pub(crate) fn can_come_through(q: Vec3, face: &Face, x: &[Vec3], depth: f64, margin: f64) -> bool {
    // A hair of slack for the barycentric edge tolerance and round-off.
    let reach = (depth + margin) * (1.0 + 1e-9);
    let n = face.nodes.map(|k| x[k as usize]);
    [[n[0], n[1], n[2]], [n[0], n[2], n[3]]].into_iter().any(|t| {
        let normal = cross(sub(t[1], t[0]), sub(t[2], t[0]));
        let len = dot(normal, normal).sqrt();
        // A degenerate triangle now may open up: kept (rare).
        len == 0.0 || (dot(sub(q, t[0]), normal) <= margin * (1.0 + 1e-9) * len && distance_sq_to_triangle(q, t) <= reach * reach)
    })
}

/// Squared distance from `q` to the triangle `t` (closest point by the triangle's Voronoi
/// regions: vertices, edges, interior; Ericson, Real-Time Collision Detection, 2005, 5.1.5).
pub(crate) fn distance_sq_to_triangle(q: Vec3, t: [Vec3; 3]) -> f64 {
    let [a, b, c] = t;
    let (ab, ac) = (sub(b, a), sub(c, a));
    let closest = |u: Vec3| {
        let d = sub(q, u);
        dot(d, d)
    };
    let along = |o: Vec3, e: Vec3, s: f64| add(o, e.map(|k| k * s));
    let ap = sub(q, a);
    let (d1, d2) = (dot(ab, ap), dot(ac, ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return closest(a);
    }
    let bp = sub(q, b);
    let (d3, d4) = (dot(ab, bp), dot(ac, bp));
    if d3 >= 0.0 && d4 <= d3 {
        return closest(b);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return closest(along(a, ab, d1 / (d1 - d3)));
    }
    let cp = sub(q, c);
    let (d5, d6) = (dot(ab, cp), dot(ac, cp));
    if d6 >= 0.0 && d5 <= d6 {
        return closest(c);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return closest(along(a, ac, d2 / (d2 - d6)));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        return closest(along(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6))));
    }
    let denom = va + vb + vc;
    closest(add(a, add(ab.map(|k| k * vb / denom), ac.map(|k| k * vc / denom))))
}

/// Whether `q` lies inside the brick `hex` (behind the planes of its six faces, each through its
/// centre with the normal of its diagonals): a node behind a face's plane within the search
/// depth but beside the brick (past one of its other faces) has not come through that face.
pub(crate) fn inside_brick(q: Vec3, hex: &[u32; 8], x: &[Vec3]) -> bool {
    crate::fe::mesh::HEX_FACES.iter().all(|f| {
        let p = f.map(|k| x[hex[k] as usize]);
        let n = cross(sub(p[2], p[0]), sub(p[3], p[1]));
        let centre = [0, 1, 2].map(|d| 0.25 * (p[0][d] + p[1][d] + p[2][d] + p[3][d]));
        dot(sub(q, centre), n) <= 0.0
    })
}

/// `Triangle::behind` for the triangle t (None if t is degenerate).
pub(crate) fn behind_triangle(q: Vec3, t: [Vec3; 3], depth: f64, edge_tolerance: f64) -> Option<(f64, [f64; 3], Vec3)> {
    Triangle::new(t)?.behind(q, depth, edge_tolerance)
}

/// A triangle with what the point test needs of it, computed once per step for all the nodes
/// that test it (a face of the self-contact has about five candidate nodes).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Triangle {
    origin: Vec3,
    e1: Vec3,
    e2: Vec3,
    normal: Vec3,
    d11: f64,
    d12: f64,
    d22: f64,
    det: f64,
}

impl Triangle {
    /// None for a degenerate triangle (zero area).
    #[inline]
    pub(crate) fn new(t: [Vec3; 3]) -> Option<Triangle> {
        let (e1, e2) = (sub(t[1], t[0]), sub(t[2], t[0]));
        let n = cross(e1, e2);
        let area2 = dot(n, n).sqrt();
        if area2 == 0.0 {
            return None;
        }
        let (d11, d12, d22) = (dot(e1, e1), dot(e1, e2), dot(e2, e2));
        Some(Triangle { origin: t[0], e1, e2, normal: n.map(|a| a / area2), d11, d12, d22, det: d11 * d22 - d12 * d12 })
    }

    /// If q lies behind the triangle (outward normal by the node order) by less than `depth`
    /// with its projection inside it, up to `edge_tolerance` in barycentric coordinates:
    /// (penetration depth, barycentric weights, unit outward normal).
    #[inline]
    pub(crate) fn behind(&self, q: Vec3, depth: f64, edge_tolerance: f64) -> Option<(f64, [f64; 3], Vec3)> {
        let r = sub(q, self.origin);
        let signed = dot(r, self.normal);
        if signed >= 0.0 || -signed > depth {
            return None;
        }
        // Barycentric coordinates of the projection.
        let (r1, r2) = (dot(r, self.e1), dot(r, self.e2));
        let b1 = (self.d22 * r1 - self.d12 * r2) / self.det;
        let b2 = (self.d11 * r2 - self.d12 * r1) / self.det;
        let b0 = 1.0 - b1 - b2;
        if b0 < -edge_tolerance || b1 < -edge_tolerance || b2 < -edge_tolerance {
            return None;
        }
        Some((-signed, [b0, b1, b2], self.normal))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The face grid gives exactly the faces whose padded box holds the query point, in face
    /// order, as a scan of every box does: faces of very different sizes (up to 20 times the
    /// smallest, so that cells hold many small faces), some far apart (the cell grows to keep
    /// the grid small), and points inside, on the edges of and outside the boxes.
    #[test]
    fn face_grid_finds_the_faces_a_scan_finds() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut x: Vec<Vec3> = Vec::new();
        let mut faces = Vec::new();
        for k in 0..300 {
            let size = if k % 10 == 0 { 4.0 } else { 0.2 + 0.6 * uniform() };
            let far = if k % 50 == 0 { 500.0 } else { 0.0 };
            let c = [40.0 * uniform() + far, 20.0 * uniform(), 2.0 * uniform()];
            let tilt = uniform() - 0.5;
            let base = x.len() as u32;
            for (a, b) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                x.push([c[0] + size * a, c[1] + size * b, c[2] + tilt * size * a]);
            }
            faces.push(Face { nodes: [base, base + 1, base + 2, base + 3], elements: [0, crate::fe::mesh::NO_ELEMENT] });
        }
        let reach = 0.15;
        let grid = FaceGrid::new(&faces, &x, reach);
        let (mut found, mut queries) = (0, 0);
        for q in 0..4000 {
            let p = if q % 4 == 0 {
                // A corner of a padded box: on its edge.
                face_box(&faces[q % faces.len()], &x, reach).1
            } else {
                [-5.0 + 560.0 * uniform().powi(4), -5.0 + 30.0 * uniform(), -2.0 + 6.0 * uniform()]
            };
            let scan: Vec<u32> = (0..faces.len() as u32)
                .filter(|&f| {
                    let (lo, hi) = face_box(&faces[f as usize], &x, reach);
                    (0..3).all(|d| p[d] >= lo[d] && p[d] <= hi[d])
                })
                .collect();
            let near: Vec<u32> = grid.near(p).collect();
            assert_eq!(near, scan, "at {p:?}");
            found += scan.len();
            queries += 1;
        }
        // The check means something: many queries hit faces, some several.
        assert!(found > queries / 4, "{found} hits in {queries} queries");
    }

    /// A brick leaning +x by 0.2 (its top face spans x in [0.2, 1.2]): a node beside it, past
    /// its leaning side face, lies behind the top face's plane within the search depth with its
    /// projection inside the face, yet it has not come through the top face.
    #[test]
    fn a_node_beside_a_brick_has_not_come_through_its_top_face() {
        let mut mesh = crate::fe::mesh::block([0.0; 3], [1.0; 3], [1, 1, 1]).unwrap();
        mesh.coords.iter_mut().filter(|p| p[2] > 0.5).for_each(|p| p[0] += 0.2);
        let (x, hex) = (mesh.coords.clone(), mesh.hexes[0]);
        let beside = [1.15, 0.5, 0.3];
        let top = crate::fe::mesh::HEX_FACES[1].map(|k| x[hex[k] as usize]);
        assert!(behind_triangle(beside, [top[0], top[1], top[2]], 1.0, 0.0).is_some());
        assert!(!inside_brick(beside, &hex, &x));
        assert!(inside_brick([0.9, 0.5, 0.3], &hex, &x));
    }

    /// The candidate lists hold while the contact nodes stay within half the margin of where
    /// they were built, whatever other nodes do: a free node of an eroded brick (in no pair)
    /// drifting away does not rebuild them; a surface node moving half the margin does.
    #[test]
    fn only_contact_nodes_trigger_a_rebuild() {
        let mut mesh = crate::fe::mesh::block([0.0; 3], [2.0, 1.0, 1.0], [2, 1, 1]).unwrap();
        mesh.coords.push([5.0, 5.0, 5.0]);
        let mut x = mesh.coords.clone();
        let faces: Vec<Face> = mesh.faces().into_iter().filter(|f| f.elements[1] == crate::fe::mesh::NO_ELEMENT).collect();
        let nodes: Vec<u32> = (0..x.len() as u32 - 1).collect();
        let family: Vec<u32> = (0..x.len() as u32).collect();
        let (v, mass) = (vec![[0.0; 3]; x.len()], vec![1.0; x.len()]);
        let p = SelfContactParams { penalty_factor: 0.1, friction: 0.0, depth: 0.5, margin: 0.2 };
        let mut sc = SelfContact::default();
        let call = |sc: &mut SelfContact, x: &[Vec3]| sc.penetrations(&p, &nodes, &faces, &mesh.hexes, &family, x, &v, &mass, 1e-3, 1e-3, false);
        assert!(call(&mut sc, &x).is_empty());
        assert_eq!(sc.rebuilds(), 1);
        let free = x.len() - 1;
        x[free] = [50.0, -20.0, -30.0];
        call(&mut sc, &x);
        assert_eq!(sc.rebuilds(), 1, "a node in no pair moved");
        x[0][2] -= 0.09;
        call(&mut sc, &x);
        assert_eq!(sc.rebuilds(), 1, "within half the margin");
        x[0][2] -= 0.02;
        call(&mut sc, &x);
        assert_eq!(sc.rebuilds(), 2, "past half the margin");
    }

    /// The closest-point distance against a dense sampling of the triangle: never above the
    /// sampled minimum, and within the sampling's spacing of it (points in every Voronoi
    /// region of random triangles).
    #[test]
    fn distance_to_a_triangle_against_sampling() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut uniform = move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        const N: usize = 200;
        for _ in 0..200 {
            let t: [Vec3; 3] = std::array::from_fn(|_| std::array::from_fn(|_| uniform()));
            let q: Vec3 = std::array::from_fn(|_| 3.0 * uniform() - 1.0);
            let exact = distance_sq_to_triangle(q, t).sqrt();
            let mut sampled = f64::INFINITY;
            for i in 0..=N {
                for j in 0..=N - i {
                    let (u, w) = (i as f64 / N as f64, j as f64 / N as f64);
                    let p: Vec3 = std::array::from_fn(|d| t[0][d] + u * (t[1][d] - t[0][d]) + w * (t[2][d] - t[0][d]));
                    let d = sub(q, p);
                    sampled = sampled.min(dot(d, d).sqrt());
                }
            }
            let spacing = (0..3).map(|k| dot(sub(t[(k + 1) % 3], t[k]), sub(t[(k + 1) % 3], t[k])).sqrt()).fold(0.0, f64::max) / N as f64;
            assert!(exact <= sampled + 1e-12 && sampled - exact <= spacing, "{q:?} {t:?}: {exact} vs {sampled}");
        }
    }

    /// The candidate test at a rebuild keeps every pair that can meet before the next one: 40
    /// free bricks of rubble (0.8 x 0.8 x 0.26 m, the 303 sheet's, turned at random and packed
    /// so that many overlap) are searched at their built positions, then every node moves by a
    /// random displacement just under half the margin (no rebuild); the penetrations found
    /// with the kept lists equal those of a search built afresh at the moved positions (which
    /// finds them: the check means something). Measured: the test keeps about a third of the
    /// padded boxes' pairs.
    #[test]
    fn the_candidate_test_keeps_every_pair_that_can_meet() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let brick = crate::fe::mesh::block([-0.4, -0.4, -0.13], [0.8, 0.8, 0.26], [1, 1, 1]).unwrap();
        let mut mesh = crate::fe::mesh::Mesh { coords: vec![], hexes: vec![], node_sets: Default::default(), element_sets: Default::default() };
        for _ in 0..40 {
            let (a, b) = (std::f64::consts::PI * uniform(), 2.0 * std::f64::consts::PI * uniform());
            let axis = [a.sin() * b.cos(), a.sin() * b.sin(), a.cos()];
            let angle = 2.0 * std::f64::consts::PI * uniform();
            let centre = [2.0 * uniform(), 2.0 * uniform(), 0.8 * uniform()];
            let base = mesh.coords.len() as u32;
            for &c in &brick.coords {
                // Rodrigues' rotation of the corner about the axis, then the shift.
                let (cos, sin) = (angle.cos(), angle.sin());
                let r = add(add(c.map(|k| k * cos), cross(axis, c).map(|k| k * sin)), axis.map(|k| k * dot(axis, c) * (1.0 - cos)));
                mesh.coords.push(add(r, centre));
            }
            mesh.hexes.push(brick.hexes[0].map(|k| k + base));
        }
        let faces = mesh.faces();
        let n = mesh.coords.len();
        let nodes: Vec<u32> = (0..n as u32).collect();
        let family = nodes.clone();
        let (v, mass) = (vec![[0.0; 3]; n], vec![100.0; n]);
        let p = SelfContactParams { penalty_factor: 0.1, friction: 0.25, depth: 0.13, margin: 0.065 };
        let call = |sc: &mut SelfContact, x: &[Vec3]| sc.penetrations(&p, &nodes, &faces, &mesh.hexes, &family, x, &v, &mass, 1e-4, 1e-4, false);
        let (mut kept, mut fresh_found) = (0, 0);
        for trial in 0..20 {
            let x0 = mesh.coords.clone();
            let mut sc = SelfContact::default();
            call(&mut sc, &x0);
            let x1: Vec<Vec3> = x0
                .iter()
                .map(|&q| {
                    let dir = [uniform() - 0.5, uniform() - 0.5, uniform() - 0.5];
                    let len = dot(dir, dir).sqrt();
                    add(q, dir.map(|k| k / len * 0.4999 * p.margin))
                })
                .collect();
            let moved = call(&mut sc, &x1);
            assert_eq!(sc.rebuilds(), 1, "trial {trial}: no rebuild within half the margin");
            let fresh = call(&mut SelfContact::default(), &x1);
            assert_eq!(moved, fresh, "trial {trial}");
            kept += sc.candidates.iter().map(|c| c.1.len()).sum::<usize>();
            fresh_found += fresh.len();
            mesh.coords = x1;
        }
        println!("{kept} candidate pairs kept over 20 trials, {fresh_found} penetrations found");
        assert!(fresh_found > 100, "{fresh_found} penetrations: the rubble should overlap");
    }

    #[test]
    fn point_behind_a_triangle() {
        let t = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let (d, w, n) = behind_triangle([0.25, 0.25, -0.1], t, 0.5, 0.0).unwrap();
        assert!((d - 0.1).abs() < 1e-15 && n == [0.0, 0.0, 1.0]);
        assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert!(behind_triangle([0.25, 0.25, 0.1], t, 0.5, 0.0).is_none(), "in front");
        assert!(behind_triangle([0.25, 0.25, -0.6], t, 0.5, 0.0).is_none(), "deeper than the search");
        assert!(behind_triangle([0.9, 0.9, -0.1], t, 0.5, 0.0).is_none(), "outside the triangle");
        assert!(behind_triangle([0.5005, 0.5005, -0.1], t, 0.5, 1e-3).is_some(), "within the edge band");
    }
}
