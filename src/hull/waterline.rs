//! The waterline: the section of a closed hull surface by the plane z = const, as closed polygons
//! with the hull angles the reduced mode needs at each node (models.md 2, seed 000 2.2).
//!
//! # Construction
//! A vertex with z < z0 is below, z >= z0 above (the same rule as `hydrostatics`). Each triangle
//! with vertices on both sides contributes one segment, from the point on its edge that goes from
//! above to below to the point on its edge that goes from below to above (taken in the
//! triangle's own order). For an outward surface this runs counter-clockwise seen from above
//! around the waterplane (clockwise around holes). A cut point is identified by its mesh edge, or
//! by the vertex when that vertex lies exactly on the plane, so segments chain exactly; the point
//! on an edge is interpolated from the lower-indexed vertex, identically for both triangles.
//! Segments of zero length (the surface touching the plane at one vertex) are dropped.
//! Because vertices on the plane count as above, the triangles that give the segments, and hence
//! the normals, are those just below the waterline.
//!
//! # Per-node quantities (node i between segment i-1 -> i and segment i -> i+1)
//! - `normal`: outward unit normal of the hull surface, the normalised mean of the unit normals
//!   of the two triangles whose segments meet at the node (3-D).
//! - `flare_angle` phi = atan2(sqrt(n_x^2 + n_y^2), -n_z): the angle of the hull surface from the
//!   horizontal, measured in the plane normal to the waterline (seed 000 Fig. 2.4-2.5): 90 deg is
//!   a vertical side; below 90 deg the normal points downward (the usual flared icebreaking bow,
//!   which pushes the ice down); above 90 deg it points upward (tumblehome).
//! - `waterline_angle` alpha: the mean of the acute angles (0..90 deg) that the two adjacent
//!   segments make with the x axis. On smooth parts it is the tangent's angle to the x axis; at a
//!   corner on the centreline such as the stem it is the half-angle of the waterline there (the
//!   entrance angle), not the 90 deg of the averaged tangent.
//! - `tangent`: unit vector along the polygon (counter-clockwise direction), the normalised sum of
//!   the unit directions of the adjacent segments.
//!
//! At a sharp stem the two triangles are the port and starboard bow faces, with normals
//! (sin phi sin a, +-sin phi cos a, -cos phi sin a)/|.| for stem angle phi (from the horizontal) and
//! entrance half-angle a; their mean lies in the centreplane and the node's flare angle is the
//! stem angle phi. The bow face itself, one node aft, has the normal-based flare
//! psi = atan(tan phi / sin a) (Lindqvist 1989's psi; 58.2 deg for Uikku's phi = 30, a = 21 deg).

use std::collections::HashMap;

use super::surface::{add, unit, TriSurface};
use super::HullError;

/// Identity of a cut point: a mesh vertex on the plane, or a mesh edge (lower index first).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum CutKey {
    Vertex(u32),
    Edge(u32, u32),
}

/// The point where the plane z = z0 cuts edge (i, j), whose ends lie on opposite sides of it
/// (one z < z0, the other z >= z0). Deterministic in the edge, not in the order of i and j.
pub(crate) fn edge_cut(vertices: &[[f64; 3]], i: u32, j: u32, z0: f64) -> ([f64; 3], CutKey) {
    let (a, b) = (i.min(j), i.max(j));
    let pa = vertices[a as usize];
    let pb = vertices[b as usize];
    if pa[2] == z0 {
        return (pa, CutKey::Vertex(a));
    }
    if pb[2] == z0 {
        return (pb, CutKey::Vertex(b));
    }
    let s = (z0 - pa[2]) / (pb[2] - pa[2]);
    let p = [pa[0] + s * (pb[0] - pa[0]), pa[1] + s * (pb[1] - pa[1]), z0];
    (p, CutKey::Edge(a, b))
}

/// One node of a waterline polygon (module header). Angles in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaterlineNode {
    /// (x, y) in ship axes.
    pub position: [f64; 2],
    /// Outward unit normal of the hull surface (3-D).
    pub normal: [f64; 3],
    /// Unit tangent in the counter-clockwise direction.
    pub tangent: [f64; 2],
    /// Hull surface angle from the horizontal, 90 deg = vertical side (seed 000 phi).
    pub flare_angle: f64,
    /// Angle of the waterline to the x axis, 0..90 deg (alpha).
    pub waterline_angle: f64,
}

impl WaterlineNode {
    pub fn flare_angle_deg(&self) -> f64 {
        self.flare_angle.to_degrees()
    }
    pub fn waterline_angle_deg(&self) -> f64 {
        self.waterline_angle.to_degrees()
    }
}

/// A closed waterline polygon, counter-clockwise seen from above (the last node connects to the
/// first). `segment_normals[i]` is the unit normal of the triangle cut by segment i -> i+1.
#[derive(Debug, Clone, PartialEq)]
pub struct Waterline {
    pub z: f64,
    pub nodes: Vec<WaterlineNode>,
    pub segment_normals: Vec<[f64; 3]>,
}

/// Turning angle above which `Waterline::resample` keeps a node as a corner (degrees).
pub const CORNER_TURN_DEG: f64 = 15.0;

/// Flare angle from an outward normal (module header).
pub fn flare_angle_of(n: [f64; 3]) -> f64 {
    (n[0] * n[0] + n[1] * n[1]).sqrt().atan2(-n[2])
}

fn acute_angle(d: [f64; 2]) -> f64 {
    d[1].abs().atan2(d[0].abs())
}

/// Builds the nodes' tangents and waterline angles from positions, and flare from normals.
fn make_nodes(z: f64, pos: &[[f64; 2]], normals: &[[f64; 3]], segment_normals: Vec<[f64; 3]>) -> Waterline {
    let n = pos.len();
    let mut nodes = Vec::with_capacity(n);
    for i in 0..n {
        let prev = pos[(i + n - 1) % n];
        let next = pos[(i + 1) % n];
        let din = [pos[i][0] - prev[0], pos[i][1] - prev[1]];
        let dout = [next[0] - pos[i][0], next[1] - pos[i][1]];
        let lin = din[0].hypot(din[1]);
        let lout = dout[0].hypot(dout[1]);
        let uin = if lin > 0.0 { [din[0] / lin, din[1] / lin] } else { [0.0, 0.0] };
        let uout = if lout > 0.0 { [dout[0] / lout, dout[1] / lout] } else { [0.0, 0.0] };
        let ts = [uin[0] + uout[0], uin[1] + uout[1]];
        let tl = ts[0].hypot(ts[1]);
        let tangent = if tl > 0.0 { [ts[0] / tl, ts[1] / tl] } else { uout };
        let alpha = 0.5 * (acute_angle(uin) + acute_angle(uout));
        let normal = normals[i];
        nodes.push(WaterlineNode {
            position: pos[i],
            normal,
            tangent,
            flare_angle: flare_angle_of(normal),
            waterline_angle: alpha,
        });
    }
    Waterline { z, nodes, segment_normals }
}

/// All closed waterline loops at height z (module header), each as cut from the mesh; outer
/// loops counter-clockwise, holes clockwise. Ordered by decreasing enclosed |area|. Each loop
/// starts at its stem node (largest x; ties: smallest |y|).
pub fn waterline_loops(surface: &TriSurface, z: f64) -> Result<Vec<Waterline>, HullError> {
    if !z.is_finite() {
        return Err(HullError::Waterline { z, message: "the height is not finite".into() });
    }
    let verts = surface.vertices();
    // Segments: (key_in, key_out, p_in, p_out, triangle).
    type Segment = (CutKey, CutKey, [f64; 3], [f64; 3], usize);
    let mut segs: Vec<Segment> = Vec::new();
    for (t, tri) in surface.triangles().iter().enumerate() {
        let above = tri.map(|i| verts[i as usize][2] >= z);
        if above.iter().all(|&a| a) || above.iter().all(|&a| !a) {
            continue;
        }
        let mut cin = None;
        let mut cout = None;
        for k in 0..3 {
            let k1 = (k + 1) % 3;
            if above[k] != above[k1] {
                let c = edge_cut(verts, tri[k], tri[k1], z);
                if above[k] {
                    cin = Some(c);
                } else {
                    cout = Some(c);
                }
            }
        }
        if let (Some((pi, ki)), Some((po, ko))) = (cin, cout) {
            if ki != ko {
                segs.push((ki, ko, pi, po, t));
            }
        }
    }
    if segs.is_empty() {
        return Err(HullError::Waterline { z, message: "the plane does not cut the hull".into() });
    }
    let mut start_of: HashMap<CutKey, usize> = HashMap::with_capacity(segs.len());
    for (s, seg) in segs.iter().enumerate() {
        if let Some(&other) = start_of.get(&seg.0) {
            return Err(HullError::Waterline {
                z,
                message: format!(
                    "the hull touches the plane at one point from two sides (cut point {:?} begins the \
                     segments of triangles {} and {}); move the plane slightly",
                    seg.0, segs[other].4, seg.4
                ),
            });
        }
        start_of.insert(seg.0, s);
    }
    let mut used = vec![false; segs.len()];
    let mut loops = Vec::new();
    for first in 0..segs.len() {
        if used[first] {
            continue;
        }
        let mut order = Vec::new();
        let mut s = first;
        loop {
            if used[s] {
                return Err(HullError::Waterline {
                    z,
                    message: format!("the cut segments do not form closed loops (at triangle {})", segs[s].4),
                });
            }
            used[s] = true;
            order.push(s);
            let next = match start_of.get(&segs[s].1) {
                Some(&n) => n,
                None => {
                    return Err(HullError::Waterline {
                        z,
                        message: format!(
                            "the cut segment of triangle {} ends at a point where no other segment starts \
                             (open or non-manifold surface near the plane)",
                            segs[s].4
                        ),
                    })
                }
            };
            if next == first {
                break;
            }
            s = next;
        }
        // Node i is the start of segment order[i]; its normal averages segments i-1 and i.
        let m = order.len();
        let pos: Vec<[f64; 2]> = order.iter().map(|&s| [segs[s].2[0], segs[s].2[1]]).collect();
        let seg_n: Vec<[f64; 3]> = order.iter().map(|&s| surface.normal(segs[s].4)).collect();
        let normals: Vec<[f64; 3]> = (0..m).map(|i| unit(add(seg_n[(i + m - 1) % m], seg_n[i]))).collect();
        let wl = make_nodes(z, &pos, &normals, seg_n);
        loops.push(wl.rotated_to_stem());
    }
    loops.sort_by(|a, b| b.area().abs().total_cmp(&a.area().abs()));
    Ok(loops)
}

/// The waterline at height z as one closed counter-clockwise polygon (module header); an error
/// when the plane does not cut the hull or cuts it in more than one loop.
pub fn waterline(surface: &TriSurface, z: f64) -> Result<Waterline, HullError> {
    let mut loops = waterline_loops(surface, z)?;
    if loops.len() != 1 {
        let areas: Vec<String> = loops.iter().map(|l| format!("{:.4}", l.area())).collect();
        return Err(HullError::Waterline {
            z,
            message: format!(
                "the plane cuts the hull in {} separate loops (signed areas {} m^2); one is expected \
                 (use waterline_loops for multi-hulls or waterplanes with holes)",
                loops.len(),
                areas.join(", ")
            ),
        });
    }
    let wl = loops.remove(0);
    if wl.area() <= 0.0 {
        return Err(HullError::Waterline {
            z,
            message: "the loop runs clockwise (the surface is inside out near the plane)".into(),
        });
    }
    Ok(wl)
}

impl Waterline {
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Signed enclosed area (positive counter-clockwise).
    pub fn area(&self) -> f64 {
        let n = self.nodes.len();
        let mut a = 0.0;
        for i in 0..n {
            let p = self.nodes[i].position;
            let q = self.nodes[(i + 1) % n].position;
            a += p[0] * q[1] - q[0] * p[1];
        }
        0.5 * a
    }

    /// Length of the closed polygon.
    pub fn perimeter(&self) -> f64 {
        let n = self.nodes.len();
        (0..n)
            .map(|i| {
                let p = self.nodes[i].position;
                let q = self.nodes[(i + 1) % n].position;
                (q[0] - p[0]).hypot(q[1] - p[1])
            })
            .sum()
    }

    /// Index of the stem node: largest x, ties broken by smallest |y|, then lowest index
    /// (0 for an empty polygon).
    pub fn stem_index(&self) -> usize {
        if self.nodes.is_empty() {
            return 0;
        }
        let mut best = 0;
        for (i, nd) in self.nodes.iter().enumerate() {
            let b = self.nodes[best].position;
            let p = nd.position;
            if p[0] > b[0] || (p[0] == b[0] && p[1].abs() < b[1].abs()) {
                best = i;
            }
        }
        best
    }

    /// The same polygon starting at the stem node.
    fn rotated_to_stem(mut self) -> Waterline {
        let s = self.stem_index();
        self.nodes.rotate_left(s);
        self.segment_normals.rotate_left(s);
        self
    }

    /// Whether (x, y) lies inside the polygon (even-odd rule; points on the boundary may go
    /// either way).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        let n = self.nodes.len();
        let mut inside = false;
        let mut j = n.wrapping_sub(1);
        for i in 0..n {
            let pi = self.nodes[i].position;
            let pj = self.nodes[j].position;
            if (pi[1] > y) != (pj[1] > y) && x < pj[0] + (y - pj[1]) * (pi[0] - pj[0]) / (pi[1] - pj[1]) {
                inside = !inside;
            }
            j = i;
        }
        inside
    }

    /// The polygon resampled at a spacing of at most `spacing`, keeping its corners:
    /// `resample_with_corners(spacing, CORNER_TURN_DEG)`.
    pub fn resample(&self, spacing: f64) -> Result<Waterline, HullError> {
        self.resample_with_corners(spacing, CORNER_TURN_DEG)
    }

    /// The polygon resampled at nearly equal arc-length spacing. Kept exactly: the stem node
    /// (the first node of the result) and every node where the polygon turns by more than
    /// `corner_turn_deg` (the stern of a pointed hull, the corners of a box; 180 or more keeps only
    /// the stem). Each arc between kept nodes, of length l, gets ceil(l / spacing) equal
    /// sub-segments. New positions lie on the original polygon; normals are interpolated
    /// linearly along it between the node normals and renormalised (kept nodes keep theirs);
    /// tangents and waterline angles are recomputed from the new polygon by the node rule of the
    /// module header, flare angles from the interpolated normals. `segment_normals` of the result
    /// are those of the original segments on which the new segments start.
    pub fn resample_with_corners(&self, spacing: f64, corner_turn_deg: f64) -> Result<Waterline, HullError> {
        if !(spacing.is_finite() && spacing > 0.0) {
            return Err(HullError::InvalidParameter {
                name: "resampling spacing",
                value: spacing,
                message: "must be finite and positive".into(),
            });
        }
        if corner_turn_deg.is_nan() {
            return Err(HullError::InvalidParameter {
                name: "corner turn angle",
                value: corner_turn_deg,
                message: "must be a number (degrees)".into(),
            });
        }
        let n = self.nodes.len();
        let per = self.perimeter();
        if n < 3 || !(per > 0.0) {
            return Err(HullError::Waterline { z: self.z, message: "the polygon is degenerate".into() });
        }
        if per / spacing > 1e8 {
            return Err(HullError::InvalidParameter {
                name: "resampling spacing",
                value: spacing,
                message: format!("gives more than 1e8 nodes for a perimeter of {per:.3} m"),
            });
        }
        let s0 = self.stem_index();
        let pos_of = |k: usize| self.nodes[(s0 + k) % n].position;
        let seg_len = |k: usize| {
            let (p, q) = (pos_of(k), pos_of(k + 1));
            (q[0] - p[0]).hypot(q[1] - p[1])
        };
        // Kept nodes, as offsets from the stem.
        let mut kept = vec![0usize];
        let cos_lim = corner_turn_deg.to_radians().cos();
        for k in 1..n {
            let (a, b, c) = (pos_of(k + n - 1), pos_of(k), pos_of(k + 1));
            let din = [b[0] - a[0], b[1] - a[1]];
            let dout = [c[0] - b[0], c[1] - b[1]];
            let (li, lo) = (din[0].hypot(din[1]), dout[0].hypot(dout[1]));
            if li > 0.0 && lo > 0.0 && corner_turn_deg < 180.0 {
                let cos_turn = (din[0] * dout[0] + din[1] * dout[1]) / (li * lo);
                if cos_turn < cos_lim {
                    kept.push(k);
                }
            }
        }
        let mut pos = Vec::new();
        let mut nrm = Vec::new();
        let mut segn = Vec::new();
        for (ci, &k0) in kept.iter().enumerate() {
            let k1 = if ci + 1 < kept.len() { kept[ci + 1] } else { n };
            let arc: f64 = (k0..k1).map(seg_len).sum();
            let m = ((arc / spacing).ceil() as usize).max(1);
            let h = arc / m as f64;
            let mut seg = k0;
            let mut seg_start = 0.0;
            for j in 0..m {
                let s = j as f64 * h;
                loop {
                    let l = seg_len(seg);
                    if s <= seg_start + l || seg + 1 >= k1 {
                        let i = (s0 + seg) % n;
                        let i1 = (i + 1) % n;
                        let f = if l > 0.0 { ((s - seg_start) / l).clamp(0.0, 1.0) } else { 0.0 };
                        let (p, q) = (self.nodes[i].position, self.nodes[i1].position);
                        let (na, nb) = (self.nodes[i].normal, self.nodes[i1].normal);
                        if f == 0.0 {
                            pos.push(p);
                            nrm.push(na);
                        } else {
                            pos.push([p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1])]);
                            nrm.push(unit([
                                na[0] + f * (nb[0] - na[0]),
                                na[1] + f * (nb[1] - na[1]),
                                na[2] + f * (nb[2] - na[2]),
                            ]));
                        }
                        segn.push(self.segment_normals.get(i).copied().unwrap_or(na));
                        break;
                    }
                    seg_start += l;
                    seg += 1;
                }
            }
        }
        Ok(make_nodes(self.z, &pos, &nrm, segn))
    }
}
