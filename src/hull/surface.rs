//! Closed triangle surface: vertices `[f64; 3]`, triangles `[u32; 3]` (counter-clockwise seen
//! from outside). `TriSurface::new` checks, in this order, reporting the first fault found in
//! triangle order:
//!   1. at least one triangle; every vertex finite; every index in range;
//!   2. no degenerate triangle: |(b - a) x (c - a)| > 1e-12 * (longest edge)^2, i.e. no repeated
//!      vertex and no angle below about 1e-12 rad;
//!   3. closed: every (undirected) edge shared by exactly two triangles (else `OpenEdge` or
//!      `NonManifoldEdge`), which use it in opposite directions (else `InconsistentOrientation`);
//!   4. outward: the signed volume sum_t a . (b x c) / 6 of every edge-connected component is
//!      positive (else `InwardNormals`; exactly zero: `ZeroVolume`).
//!
//! Unused vertices are allowed (they do not affect any result).

use std::collections::HashMap;

use super::HullError;

/// Relative bound below which a triangle counts as degenerate (see module header).
pub const DEGENERATE_REL: f64 = 1e-12;

#[inline]
pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline]
pub(crate) fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
#[inline]
pub(crate) fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}
#[inline]
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
#[inline]
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline]
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
/// Unit vector, or zero for a zero vector.
#[inline]
pub(crate) fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = norm(a);
    if n > 0.0 {
        scale(a, 1.0 / n)
    } else {
        [0.0; 3]
    }
}

/// A closed, outward-oriented triangle surface (see the module header for the checks).
#[derive(Debug, Clone, PartialEq)]
pub struct TriSurface {
    vertices: Vec<[f64; 3]>,
    triangles: Vec<[u32; 3]>,
}

impl TriSurface {
    /// Checks the surface (module header) and takes ownership of it.
    pub fn new(vertices: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>) -> Result<Self, HullError> {
        check_closed_surface(&vertices, &triangles)?;
        Ok(TriSurface { vertices, triangles })
    }

    pub fn vertices(&self) -> &[[f64; 3]] {
        &self.vertices
    }

    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    pub fn into_parts(self) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
        (self.vertices, self.triangles)
    }

    /// The three corner positions of triangle `t` (panics if `t` is out of range, like slicing).
    pub fn corners(&self, t: usize) -> [[f64; 3]; 3] {
        let [a, b, c] = self.triangles[t];
        [self.vertices[a as usize], self.vertices[b as usize], self.vertices[c as usize]]
    }

    /// (b - a) x (c - a) / 2: the outward normal times the area of triangle `t`.
    pub fn area_vector(&self, t: usize) -> [f64; 3] {
        let [a, b, c] = self.corners(t);
        scale(cross(sub(b, a), sub(c, a)), 0.5)
    }

    /// Outward unit normal of triangle `t`.
    pub fn normal(&self, t: usize) -> [f64; 3] {
        unit(self.area_vector(t))
    }

    /// Enclosed volume (positive for a valid surface).
    pub fn signed_volume(&self) -> f64 {
        signed_volume_of(&self.vertices, &self.triangles, self.triangles.iter().enumerate().map(|(i, _)| i))
    }

    /// Total surface area.
    pub fn area(&self) -> f64 {
        (0..self.triangles.len()).map(|t| norm(self.area_vector(t))).sum()
    }

    /// Axis-aligned bounds (min, max) over the vertices used by triangles.
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        bounds_of(&self.vertices, &self.triangles)
    }

    /// The same surface moved by `d`.
    pub fn translated(&self, d: [f64; 3]) -> TriSurface {
        TriSurface { vertices: self.vertices.iter().map(|&v| add(v, d)).collect(), triangles: self.triangles.clone() }
    }

    /// The same surface scaled about the origin by `s > 0` (e.g. 1/31.56 for the Uikku model).
    pub fn scaled(&self, s: f64) -> Result<TriSurface, HullError> {
        if !(s.is_finite() && s > 0.0) {
            return Err(HullError::InvalidParameter {
                name: "scale factor",
                value: s,
                message: "must be finite and positive (a negative factor would turn the surface inside out)".into(),
            });
        }
        TriSurface::new(self.vertices.iter().map(|&v| scale(v, s)).collect(), self.triangles.clone())
    }
}

pub(crate) fn bounds_of(vertices: &[[f64; 3]], triangles: &[[u32; 3]]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for tri in triangles {
        for &i in tri {
            if let Some(v) = vertices.get(i as usize) {
                for k in 0..3 {
                    lo[k] = lo[k].min(v[k]);
                    hi[k] = hi[k].max(v[k]);
                }
            }
        }
    }
    (lo, hi)
}

/// Signed volume of the triangles `which`, about the centre of the bounding box of the whole
/// surface (translation invariant for closed components; the shift limits round-off).
fn signed_volume_of(vertices: &[[f64; 3]], triangles: &[[u32; 3]], which: impl Iterator<Item = usize>) -> f64 {
    let (lo, hi) = bounds_of(vertices, triangles);
    let c = scale(add(lo, hi), 0.5);
    let mut v6 = 0.0;
    for t in which {
        let [a, b, cc] = triangles[t];
        let pa = sub(vertices[a as usize], c);
        let pb = sub(vertices[b as usize], c);
        let pc = sub(vertices[cc as usize], c);
        v6 += dot(pa, cross(pb, pc));
    }
    v6 / 6.0
}

fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// The checks of `TriSurface::new` on raw data (module header). Deterministic: the first fault in
/// triangle order is reported.
pub fn check_closed_surface(vertices: &[[f64; 3]], triangles: &[[u32; 3]]) -> Result<(), HullError> {
    if triangles.is_empty() {
        return Err(HullError::Empty);
    }
    for (i, v) in vertices.iter().enumerate() {
        if !v.iter().all(|c| c.is_finite()) {
            return Err(HullError::NonFiniteVertex { vertex: i, position: *v });
        }
    }
    let n = vertices.len();
    for (t, tri) in triangles.iter().enumerate() {
        for &i in tri {
            if i as usize >= n {
                return Err(HullError::IndexOutOfRange { triangle: t, index: i, vertex_count: n });
            }
        }
    }
    for (t, tri) in triangles.iter().enumerate() {
        let [a, b, c] = tri.map(|i| vertices[i as usize]);
        let cr = norm(cross(sub(b, a), sub(c, a)));
        let lmax = norm(sub(b, a)).max(norm(sub(c, b))).max(norm(sub(a, c)));
        if tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0] || !(cr > DEGENERATE_REL * lmax * lmax) {
            return Err(HullError::DegenerateTriangle { triangle: t, vertices: *tri, twice_area: cr });
        }
    }
    // Undirected edge -> list of (triangle, uses it as (min, max)).
    let mut edges: HashMap<(u32, u32), Vec<(usize, bool)>> = HashMap::with_capacity(triangles.len() * 2);
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            edges.entry((a.min(b), a.max(b))).or_default().push((t, a < b));
        }
    }
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            let users = &edges[&(a.min(b), a.max(b))]; // ok: every edge of every triangle was inserted above
            match users.len() {
                1 => {
                    return Err(HullError::OpenEdge {
                        edge: [a, b],
                        triangle: t,
                        from: vertices[a as usize],
                        to: vertices[b as usize],
                    })
                }
                2 => {
                    if users[0].1 == users[1].1 {
                        return Err(HullError::InconsistentOrientation {
                            edge: [a, b],
                            triangles: [users[0].0, users[1].0],
                        });
                    }
                }
                _ => {
                    return Err(HullError::NonManifoldEdge {
                        edge: [a.min(b), a.max(b)],
                        triangles: users.iter().map(|u| u.0).collect(),
                    })
                }
            }
        }
    }
    // Edge-connected components and their signed volumes.
    let mut parent: Vec<usize> = (0..triangles.len()).collect();
    for users in edges.values() {
        // ok: the loop above returned unless every edge has exactly two users
        let r0 = find(&mut parent, users[0].0);
        let r1 = find(&mut parent, users[1].0);
        if r0 != r1 {
            let (lo, hi) = (r0.min(r1), r0.max(r1));
            parent[hi] = lo;
        }
    }
    let mut comp_of_root: HashMap<usize, usize> = HashMap::new();
    let mut members: Vec<Vec<usize>> = Vec::new();
    for t in 0..triangles.len() {
        let r = find(&mut parent, t);
        let c = *comp_of_root.entry(r).or_insert_with(|| {
            members.push(Vec::new());
            members.len() - 1
        });
        members[c].push(t);
    }
    for (c, tris) in members.iter().enumerate() {
        let v = signed_volume_of(vertices, triangles, tris.iter().copied());
        let first = tris[0]; // ok: every component has at least one triangle
        if v < 0.0 {
            return Err(HullError::InwardNormals { component: c, first_triangle: first, signed_volume: v });
        }
        if v == 0.0 {
            return Err(HullError::ZeroVolume { component: c, first_triangle: first });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tetra() -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
        let v = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let t = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        (v, t)
    }

    #[test]
    fn tetrahedron_is_valid_with_volume_one_sixth() -> Result<(), Box<dyn std::error::Error>> {
        let (v, t) = tetra();
        let s = TriSurface::new(v, t)?;
        assert!((s.signed_volume() - 1.0 / 6.0).abs() < 1e-15);
        Ok(())
    }

    #[test]
    fn faults_are_named() {
        let (v, mut t) = tetra();
        t.pop();
        let e = check_closed_surface(&v, &t).unwrap_err();
        assert!(matches!(e, HullError::OpenEdge { .. }), "{e}");
        let (v, mut t) = tetra();
        t[1] = [0, 3, 1];
        let e = check_closed_surface(&v, &t).unwrap_err();
        assert!(matches!(e, HullError::InconsistentOrientation { .. }), "{e}");
        let (v, t) = tetra();
        let flipped: Vec<[u32; 3]> = t.iter().map(|&[a, b, c]| [a, c, b]).collect();
        let e = check_closed_surface(&v, &flipped).unwrap_err();
        assert!(e.to_string().contains("normals point inward"), "{e}");
        let (v, mut t) = tetra();
        t[0] = [0, 0, 1];
        assert!(matches!(check_closed_surface(&v, &t).unwrap_err(), HullError::DegenerateTriangle { triangle: 0, .. }));
        let (v, mut t) = tetra();
        t[2] = [0, 9, 2];
        assert!(matches!(check_closed_surface(&v, &t).unwrap_err(), HullError::IndexOutOfRange { .. }));
        let (mut v, t) = tetra();
        v[3][2] = f64::NAN;
        assert!(matches!(check_closed_surface(&v, &t).unwrap_err(), HullError::NonFiniteVertex { vertex: 3, .. }));
        let (v, mut t) = tetra();
        t.push([0, 1, 3]);
        assert!(matches!(check_closed_surface(&v, &t).unwrap_err(), HullError::NonManifoldEdge { .. }));
        assert_eq!(check_closed_surface(&[], &[]), Err(HullError::Empty));
    }
}
