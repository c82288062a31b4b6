//! Discrete cracks by inter-element separation (`fe.material.tensile_failure = "separate"`).
//!
//! When a brick's largest principal stress reaches the tensile strength (`element::step`
//! samples it at the extreme fibres), the face of that brick most nearly normal to the
//! principal direction separates from the brick across it: the pair joins the set of opened
//! faces. A node then splits into as many nodes as there are groups of its live bricks that
//! are still joined to each other through faces that contain the node and have not opened
//! (the fragmentation rule of Pandolfi & Ortiz 2002, "An efficient adaptive procedure for
//! three-dimensional fragmentation simulations", Eng. Comput. 18:148-159, without cohesive
//! law: an opened face carries no tension). A crack therefore opens where it reaches the
//! surface or where a line of opened faces runs through a node; at a crack tip inside the ice
//! the node stays whole. The pieces keep their bricks' full stiffness.
//!
//! Closing: the two sides of an opened face start on top of each other, every node of one side
//! on a vertex of the other, where the node-to-face self-contact is not conservative (a node
//! on a vertex is behind one face or another as it moves; measured on the Uikku case: the
//! contact made 1.9 kJ in 0.05 s). So the self-contact leaves out the faces that hold a copy of
//! the node (`family`), and each split corner of an opened face is held instead by a
//! unilateral penalty spring between its two copies along the face's normal n (outward of the
//! first brick): with gap g = (x_b - x_a) . n < 0, f_b = k (-g) n - friction, f_a = -f_b, k a
//! quarter (the corner's share of the face) of the self-contact's f m*/dt0^2, Coulomb friction
//! `fe.contact.self_friction` regularised by the slip in one step, as in `self_contact`. The
//! spring holds while the copies are within the self-contact's search depth of each other
//! along the face; beyond that the self-contact with the neighbouring faces takes over. A
//! spring that comes into play with its copies already past each other (they slid apart and
//! met again the wrong way round) pushes only with the gap its motion makes from then on: the
//! revealed-penetration rule of the rigid contact (`contact` module header).
//!
//! A split node keeps its position and velocity in every copy; the mass and volume of its
//! bricks go with the copy they now belong to (lumped, 1/8 of each brick), so mass and
//! momentum are conserved. The copy that keeps the node's number is the group of its lowest
//! brick; new nodes are numbered after the existing ones in the order the split finds them
//! (nodes in ascending order), so a run is the same for any thread count.

use std::collections::BTreeSet;

use crate::fe::cohesive::{CohesiveCorner, CohesiveLaw};
use crate::fe::crack_release::Hold;
use crate::fe::contact::{pushing_depth, Revealed};
use crate::fe::hex8::{self, Vec3};
use crate::fe::mesh::{Face, HEX_FACES, NO_ELEMENT};
use crate::fe::self_contact::SelfContactParams;

/// A face turns only where its normal is within 45 degrees of the principal direction.
const MIN_ALIGNMENT: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// The opened faces and the nodes the separation has added.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Separation {
    /// Pairs of bricks (lower id first) whose shared face has opened.
    pub opened: BTreeSet<(u32, u32)>,
    /// For every node added by splitting (numbered from the initial node count on, in this
    /// order), the node it was split from.
    pub parents: Vec<u32>,
    /// The opened faces in the order they opened, with their corners in both bricks.
    pub faces: Vec<OpenedFace>,
    /// The loads the copies of young faces still carry over (`crack_release`).
    #[serde(default)]
    pub holds: Vec<Hold>,
}

/// A face opened between two bricks: corner i is local node `corners[0][i]` of `elements[0]`
/// and `corners[1][i]` of `elements[1]`; the first brick's corners go round its face outward.
/// Local numbers do not change when nodes split.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OpenedFace {
    pub elements: [u32; 2],
    pub corners: [[u8; 4]; 2],
    /// Revealed-penetration state of each corner's closure spring (None: open).
    pub closing: [Option<Revealed>; 4],
    /// Cohesive state of each corner (`cohesive`).
    pub cohesion: [CohesiveCorner; 4],
    /// Time the face opened, s (`crack_release`).
    #[serde(default)]
    pub opened_at: f64,
}

impl OpenedFace {
    /// The face shared by bricks `a` and `b` (before their nodes split).
    pub fn between(a: u32, b: u32, hexes: &[[u32; 8]]) -> Option<OpenedFace> {
        let (ha, hb) = (&hexes[a as usize], &hexes[b as usize]);
        let local = HEX_FACES
            .iter()
            .find(|f| f.iter().all(|&k| hb.contains(&ha[k])))?;
        let in_b = local.map(|k| hb.iter().position(|&n| n == ha[k]).unwrap_or(0) as u8);
        Some(OpenedFace {
            elements: [a, b],
            corners: [local.map(|k| k as u8), in_b],
            closing: [None; 4],
            cohesion: [CohesiveCorner::default(); 4],
            opened_at: 0.0,
        })
    }
}

/// A crack-closure force: `force` on node `b`, its negative on node `a`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Closure {
    pub a: u32,
    pub b: u32,
    pub force: Vec3,
}

/// Closure springs of the split corners of the opened faces (module header), and with a
/// cohesive `law` the corners' cohesive tractions (`cohesive`), in face order.
#[allow(clippy::too_many_arguments)]
pub fn closure_forces(
    sep: &mut Separation,
    hexes: &[[u32; 8]],
    alive: impl Fn(u32) -> bool,
    x: &[Vec3],
    v: &[Vec3],
    mass: &[f64],
    p: &SelfContactParams,
    law: Option<&CohesiveLaw>,
    dt: f64,
    dt_initial: f64,
) -> Vec<Closure> {
    let mut out = Vec::new();
    for face in &mut sep.faces {
        let [e0, e1] = face.elements;
        if !(alive(e0) && alive(e1)) {
            face.closing = [None; 4];
            continue;
        }
        let side = |s: usize| face.corners[s].map(|k| hexes[face.elements[s] as usize][k as usize]);
        let (a, b) = (side(0), side(1));
        let pa = a.map(|n| x[n as usize]);
        let c = hex8::cross(hex8::sub(pa[2], pa[0]), hex8::sub(pa[3], pa[1]));
        let c_len = hex8::dot(c, c).sqrt();
        let normal = c.map(|q| q / c_len);
        // A corner's share of the face: a quarter of |d1 x d2| / 2.
        let corner_area = c_len / 8.0;
        for i in 0..4 {
            let (na, nb) = (a[i] as usize, b[i] as usize);
            if na == nb {
                face.closing[i] = None;
                continue;
            }
            let d = hex8::sub(x[nb], x[na]);
            let gap = hex8::dot(d, normal);
            let along = hex8::sub(d, normal.map(|q| q * gap));
            let m_star = mass[na] * mass[nb] / (mass[na] + mass[nb]);
            let mut force = [0.0; 3];
            let mut acts = false;
            if gap < 0.0 && hex8::dot(along, along) <= p.depth * p.depth {
                let v_rel = hex8::sub(v[nb], v[na]);
                let approach = (-hex8::dot(v_rel, normal)).max(0.0) * dt;
                let pushing = pushing_depth(&mut face.closing[i], -gap, approach, true, false);
                let k = 0.25 * p.penalty_factor * m_star / (dt_initial * dt_initial);
                let f_n = k * pushing;
                let v_t = hex8::sub(v_rel, normal.map(|q| q * hex8::dot(v_rel, normal)));
                let slip = hex8::dot(v_t, v_t).sqrt();
                let f_t = if slip > 0.0 { (p.friction * f_n).min(k * slip * dt) / slip } else { 0.0 };
                force = hex8::add(normal.map(|q| q * f_n), v_t.map(|q| -q * f_t));
                acts = true;
            } else {
                face.closing[i] = None;
            }
            if let Some(law) = law {
                if let Some(pull) = law.corner(corner_area, m_star, dt_initial).force(normal, gap, along, &mut face.cohesion[i]) {
                    force = hex8::add(force, pull);
                    acts = true;
                }
            }
            if acts {
                out.push(Closure { a: na as u32, b: nb as u32, force });
            }
        }
    }
    out
}

impl Separation {
    pub fn is_open(&self, a: u32, b: u32) -> bool {
        self.opened.contains(&(a.min(b), a.max(b)))
    }

    /// Energy the cohesive law has dissipated in the opened faces' corners, J.
    pub fn fracture_energy(&self) -> f64 {
        self.faces.iter().flat_map(|f| f.cohesion.iter()).map(|c| c.dissipated).sum()
    }
}

/// The face of brick `e` to open for a tension along `normal`: among its faces within 45
/// degrees of the normal that have a live brick across and `may_open`, the one across which
/// that brick's stress pulls hardest. None when one of those faces has opened already (the
/// brick has its crack in this direction) or none has a neighbour.
#[allow(clippy::too_many_arguments)]
pub fn face_to_open(
    e: u32,
    normal: Vec3,
    element_faces: &[u32; 6],
    faces: &[Face],
    x: &[Vec3],
    alive: impl Fn(u32) -> bool,
    may_open: impl Fn(&Face) -> bool,
    stress_across: impl Fn(u32, Vec3) -> f64,
    sep: &Separation,
) -> Option<(u32, u32)> {
    let mut best: Option<(f64, u32)> = None;
    for &f in element_faces {
        let face = &faces[f as usize];
        if !may_open(face) {
            continue;
        }
        let other = if face.elements[0] == e {
            face.elements[1]
        } else {
            face.elements[0]
        };
        let n = face_normal(face, x);
        if hex8::dot(n, normal).abs() < MIN_ALIGNMENT {
            continue;
        }
        if other == NO_ELEMENT || !alive(other) {
            continue;
        }
        if sep.is_open(e, other) {
            return None;
        }
        let pull = stress_across(other, n);
        if best.is_none_or(|(p, _)| pull > p) {
            best = Some((pull, other));
        }
    }
    best.map(|(_, other)| (e.min(other), e.max(other)))
}

/// Is `face` one of the two faces of brick `hex` across its third natural direction (zeta:
/// local nodes 0-3 and 4-7, `HEX_FACES[0..2]`)? In a sheet of bricks stacked through the
/// thickness these are the faces between the layers.
pub fn between_layers(face: &Face, hex: &[u32; 8]) -> bool {
    HEX_FACES[..2].iter().any(|local| local.iter().all(|&k| face.nodes.contains(&hex[k])))
}

/// The faces above and below the face between bricks `pair` in their column: from the pair
/// (e, o), the bricks b and c across e's and o's faces between layers on one side, if b and c
/// share a face within 45 degrees of `normal`; then on from (b, c), away from (e, o), and the
/// same on the other side. The through-thickness crack of a plate that the nonlocal trigger
/// (`fe::nonlocal`) starts. Pairs lower id first, nearest first on each side.
pub fn column_of(pair: (u32, u32), normal: Vec3, element_faces: &[[u32; 6]], faces: &[Face], hexes: &[[u32; 8]], x: &[Vec3]) -> Vec<(u32, u32)> {
    // The bricks across `e`'s two faces between layers (NO_ELEMENT where none).
    let stacked = |e: u32| -> Vec<u32> {
        element_faces[e as usize]
            .iter()
            .map(|&f| &faces[f as usize])
            .filter(|face| between_layers(face, &hexes[e as usize]))
            .map(|face| if face.elements[0] == e { face.elements[1] } else { face.elements[0] })
            .filter(|&b| b != NO_ELEMENT)
            .collect()
    };
    let shared = |b: u32, c: u32| {
        element_faces[b as usize].iter().map(|&f| &faces[f as usize]).find(|face| face.elements.contains(&c) && face.elements.contains(&b))
    };
    // The pairs (b, c) one layer on from (e, o), not back to `from`.
    let on = |(e, o): (u32, u32), from: (u32, u32)| -> Vec<(u32, u32)> {
        let aligned = |b: u32, c: u32| shared(b, c).is_some_and(|face| hex8::dot(face_normal(face, x), normal).abs() >= MIN_ALIGNMENT);
        stacked(e).into_iter().filter(|&b| b != from.0).filter_map(|b| stacked(o).into_iter().filter(|&c| c != from.1).find(|&c| aligned(b, c)).map(|c| (b, c))).collect()
    };
    let mut column = Vec::new();
    for start in on(pair, (NO_ELEMENT, NO_ELEMENT)) {
        let (mut from, mut at) = (pair, start);
        loop {
            column.push((at.0.min(at.1), at.0.max(at.1)));
            let Some(&next) = on(at, from).first() else { break };
            (from, at) = (at, next);
        }
    }
    column
}

/// Unit normal of a quadrilateral face (cross product of its diagonals).
fn face_normal(face: &Face, x: &[Vec3]) -> Vec3 {
    let p = face.nodes.map(|i| x[i as usize]);
    let c = hex8::cross(hex8::sub(p[2], p[0]), hex8::sub(p[3], p[1]));
    let len = hex8::dot(c, c).sqrt();
    c.map(|a| a / len)
}

/// Splits the nodes in `candidates` (ascending) where their live bricks fall into groups
/// joined only across opened faces: the bricks of every group but the first (the group of
/// the lowest brick) are renumbered onto a new node. `incident[n]` lists the bricks of node
/// n. Returns the new nodes' parents, in the order of their numbers from `n_nodes` on.
pub fn split_nodes(
    candidates: &[u32],
    incident: impl Fn(u32) -> Vec<u32>,
    hexes: &mut [[u32; 8]],
    alive: impl Fn(u32) -> bool,
    sep: &Separation,
    n_nodes: usize,
) -> Vec<u32> {
    let mut parents = Vec::new();
    for &node in candidates {
        let bricks: Vec<u32> = incident(node).into_iter().filter(|&e| alive(e)).collect();
        let group = groups(&bricks, hexes, sep);
        let n_groups = group.iter().copied().max().map_or(0, |g| g + 1);
        for g in 1..n_groups {
            let new = (n_nodes + parents.len()) as u32;
            parents.push(node);
            for (&e, _) in bricks.iter().zip(&group).filter(|(_, &b)| b == g) {
                for slot in hexes[e as usize].iter_mut().filter(|n| **n == node) {
                    *slot = new;
                }
            }
        }
    }
    parents
}

/// Group number of each brick of a node (bricks ascending): bricks sharing a face that has
/// not opened are in one group; groups are numbered in the order of their lowest brick.
fn groups(bricks: &[u32], hexes: &[[u32; 8]], sep: &Separation) -> Vec<usize> {
    let m = bricks.len();
    let mut root: Vec<usize> = (0..m).collect();
    fn find(root: &mut [usize], mut i: usize) -> usize {
        while root[i] != i {
            root[i] = root[root[i]];
            i = root[i];
        }
        i
    }
    for i in 0..m {
        for j in i + 1..m {
            let (a, b) = (bricks[i], bricks[j]);
            if sep.is_open(a, b) || shared_nodes(&hexes[a as usize], &hexes[b as usize]) < 4 {
                continue;
            }
            let (ri, rj) = (find(&mut root, i), find(&mut root, j));
            if ri != rj {
                root[ri.max(rj)] = ri.min(rj);
            }
        }
    }
    let mut number = vec![usize::MAX; m];
    let mut next = 0;
    (0..m)
        .map(|i| {
            let r = find(&mut root, i);
            if number[r] == usize::MAX {
                number[r] = next;
                next += 1;
            }
            number[r]
        })
        .collect()
}

fn shared_nodes(a: &[u32; 8], b: &[u32; 8]) -> usize {
    a.iter().filter(|n| b.contains(n)).count()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fe::mesh::block;

    fn incident_of(hexes: &[[u32; 8]]) -> impl Fn(u32) -> Vec<u32> + '_ {
        move |n| {
            (0..hexes.len() as u32)
                .filter(|&e| hexes[e as usize].contains(&n))
                .collect()
        }
    }

    /// Closing a crack: the second brick's copies pushed 1 mm back into the first brick (as far
    /// as their approach speed takes them in the step) are held by k = f m*/dt0^2 / 4 per face
    /// corner along the face normal (+x, out of the first brick), the reaction on the first
    /// brick's copies; no slip, no friction. An open crack (copies apart) pushes nothing.
    #[test]
    fn a_closing_crack_is_held_by_its_corner_springs() {
        let mesh = block([0.0; 3], [2.0, 1.0, 1.0], [2, 1, 1]).unwrap();
        let mut hexes = mesh.hexes.clone();
        let mut sep = Separation::default();
        sep.opened.insert((0, 1));
        sep.faces.push(OpenedFace::between(0, 1, &hexes).unwrap());
        let shared: Vec<u32> = hexes[0].iter().copied().filter(|n| hexes[1].contains(n)).collect();
        let parents = split_nodes(&shared, incident_of(&mesh.hexes), &mut hexes, |_| true, &sep, 12);
        let mut x = mesh.coords.clone();
        x.extend(parents.iter().map(|&p| mesh.coords[p as usize]));
        let (dt, dt0, delta) = (1e-3, 1e-3, 1e-3);
        let mut v = vec![[0.0; 3]; x.len()];
        for n in 12..16 {
            x[n][0] -= delta;
            v[n][0] = -delta / dt;
        }
        let mass = vec![2.0; x.len()];
        let p = SelfContactParams { penalty_factor: 0.1, friction: 0.25, depth: 0.5, margin: 0.1 };
        let forces = closure_forces(&mut sep, &hexes, |_| true, &x, &v, &mass, &p, None, dt, dt0);
        assert_eq!(forces.len(), 4);
        let k = 0.25 * p.penalty_factor * 1.0 / (dt0 * dt0);
        for c in &forces {
            assert!(c.b >= 12 && c.a < 12, "{c:?}");
            assert!((c.force[0] - k * delta).abs() < 1e-9 * k * delta && c.force[1].abs() < 1e-12 && c.force[2].abs() < 1e-12, "{c:?}");
        }
        for n in 12..16 {
            x[n][0] += 2.0 * delta;
        }
        assert!(closure_forces(&mut sep, &hexes, |_| true, &x, &v, &mass, &p, None, dt, dt0).is_empty());
    }

    #[test]
    fn a_crack_through_a_bar_splits_its_four_nodes() {
        // Two bricks side by side share 4 nodes; opening their face splits each of them.
        let mesh = block([0.0; 3], [2.0, 1.0, 1.0], [2, 1, 1]).unwrap();
        let mut hexes = mesh.hexes.clone();
        let mut sep = Separation::default();
        sep.opened.insert((0, 1));
        let shared: Vec<u32> = hexes[0]
            .iter()
            .copied()
            .filter(|n| hexes[1].contains(n))
            .collect();
        let mut candidates = shared.clone();
        candidates.sort_unstable();
        let parents = split_nodes(
            &candidates,
            incident_of(&mesh.hexes.clone()),
            &mut hexes,
            |_| true,
            &sep,
            12,
        );
        assert_eq!(parents, candidates);
        assert_eq!(shared_nodes(&hexes[0], &hexes[1]), 0);
        // Brick 0 keeps the old numbers, brick 1 has the new ones 12..16.
        assert_eq!(hexes[0], mesh.hexes[0]);
        assert!(hexes[1].iter().filter(|&&n| n >= 12).count() == 4);
    }

    #[test]
    fn a_crack_tip_inside_the_ice_does_not_open() {
        // 2 x 2 bricks in plane, one layer: the top node at the centre has four bricks. One
        // opened face leaves them joined round the other three; two opened faces in a line
        // (a crack through the node) split it in two.
        let mesh = block([0.0; 3], [2.0, 2.0, 1.0], [2, 2, 1]).unwrap();
        let centre = mesh
            .nodes_where(|p| (p[0] - 1.0).abs() < 1e-9 && (p[1] - 1.0).abs() < 1e-9 && p[2] > 0.5)
            [0];
        let across_x = |hexes: &[[u32; 8]]| {
            // pairs of bricks side by side along x (centroids differ in x only)
            let c = |e: usize| {
                [0, 1].map(|d| {
                    hexes[e]
                        .iter()
                        .map(|&n| mesh.coords[n as usize][d])
                        .sum::<f64>()
                        / 8.0
                })
            };
            let mut pairs = Vec::new();
            for a in 0..4 {
                for b in a + 1..4 {
                    let (ca, cb) = (c(a), c(b));
                    if (ca[1] - cb[1]).abs() < 1e-9 {
                        pairs.push((a as u32, b as u32));
                    }
                }
            }
            pairs
        };
        let pairs = across_x(&mesh.hexes);
        assert_eq!(pairs.len(), 2);
        let mut sep = Separation::default();
        sep.opened.insert(pairs[0]);
        let mut hexes = mesh.hexes.clone();
        let split_centre = |sep: &Separation, hexes: &mut [[u32; 8]]| split_nodes(&[centre], incident_of(&mesh.hexes), hexes, |_| true, sep, mesh.n_nodes());
        let parents = split_centre(&sep, &mut hexes);
        assert!(parents.is_empty(), "a crack tip must not split the node");
        sep.opened.insert(pairs[1]);
        let parents = split_centre(&sep, &mut hexes);
        assert_eq!(parents, vec![centre]);
    }

    /// Cracks through the thickness only: in a 2 x 2 x 2 block (two layers), a brick pulled
    /// along z opens the face to the brick above it only where faces between layers may
    /// open; pulled along x it opens the face to its x neighbour either way. `between_layers`
    /// picks exactly the two z faces of each brick (the block's layers lie along zeta).
    /// Each brick's 6 faces (indices into `faces`).
    fn faces_of_bricks(faces: &[Face], bricks: usize) -> Vec<[u32; 6]> {
        let mut of = vec![Vec::new(); bricks];
        for (f, face) in faces.iter().enumerate() {
            for &e in face.elements.iter().filter(|&&e| e != NO_ELEMENT) {
                of[e as usize].push(f as u32);
            }
        }
        of.into_iter().map(|l| l.try_into().unwrap()).collect()
    }

    #[test]
    fn cracks_between_layers_open_only_where_allowed() {
        let mesh = block([0.0; 3], [2.0, 2.0, 1.0], [2, 2, 2]).unwrap();
        let faces: Vec<Face> = mesh.faces();
        let element_faces = faces_of_bricks(&faces, mesh.hexes.len());
        let centre = |e: usize| (0..3).map(|d| mesh.hexes[e].iter().map(|&n| mesh.coords[n as usize][d]).sum::<f64>() / 8.0).collect::<Vec<f64>>();
        for (e, list) in element_faces.iter().enumerate() {
            for &f in list.iter() {
                let face = &faces[f as usize];
                let horizontal = face.nodes.iter().all(|&n| mesh.coords[n as usize][2] == mesh.coords[face.nodes[0] as usize][2]);
                assert_eq!(between_layers(face, &mesh.hexes[e]), horizontal, "brick {e}, face {:?}", face.nodes);
            }
        }
        // The lower brick at the origin, its neighbours above (+z) and beside (+x).
        let e = (0..mesh.hexes.len()).find(|&e| centre(e) == vec![0.5, 0.5, 0.25]).unwrap();
        let above = (0..mesh.hexes.len()).find(|&b| centre(b) == vec![0.5, 0.5, 0.75]).unwrap() as u32;
        let beside = (0..mesh.hexes.len()).find(|&b| centre(b) == vec![1.5, 0.5, 0.25]).unwrap() as u32;
        let own = element_faces[e];
        let sep = Separation::default();
        let open = |normal: Vec3, layers: bool| {
            let hex = mesh.hexes[e];
            face_to_open(e as u32, normal, &own, &faces, &mesh.coords, |_| true, |f: &Face| layers || !between_layers(f, &hex), |_, _| 1.0, &sep)
        };
        let pair = |b: u32| Some(((e as u32).min(b), (e as u32).max(b)));
        assert_eq!(open([0.0, 0.0, 1.0], true), pair(above));
        assert_eq!(open([0.0, 0.0, 1.0], false), None);
        assert_eq!(open([1.0, 0.0, 0.0], true), pair(beside));
        assert_eq!(open([1.0, 0.0, 0.0], false), pair(beside));
    }

    /// The column of a face: in a 2 x 1 x 3 block (three layers), the face between the two
    /// middle bricks has the faces between the bottom and top pairs above and below it, nearest
    /// first; a face normal to the opened one (across y) is not on its column.
    #[test]
    fn the_column_of_a_face_is_the_faces_above_and_below_it() {
        let mesh = block([0.0; 3], [2.0, 1.0, 3.0], [2, 1, 3]).unwrap();
        let faces: Vec<Face> = mesh.faces();
        let element_faces = faces_of_bricks(&faces, mesh.hexes.len());
        let centre = |e: usize| (0..3).map(|d| mesh.hexes[e].iter().map(|&n| mesh.coords[n as usize][d]).sum::<f64>() / 8.0).collect::<Vec<f64>>();
        let at = |x: f64, z: f64| (0..mesh.hexes.len()).find(|&e| centre(e) == vec![x, 0.5, z]).unwrap() as u32;
        let ordered = |a: u32, b: u32| (a.min(b), a.max(b));
        let middle = ordered(at(0.5, 1.5), at(1.5, 1.5));
        let column = column_of(middle, [1.0, 0.0, 0.0], &element_faces, &faces, &mesh.hexes, &mesh.coords);
        let mut expected = vec![ordered(at(0.5, 0.5), at(1.5, 0.5)), ordered(at(0.5, 2.5), at(1.5, 2.5))];
        let mut found = column.clone();
        found.sort_unstable();
        expected.sort_unstable();
        assert_eq!(found, expected);
        // From the top face: the middle one, then the bottom one.
        let top = ordered(at(0.5, 2.5), at(1.5, 2.5));
        assert_eq!(column_of(top, [1.0, 0.0, 0.0], &element_faces, &faces, &mesh.hexes, &mesh.coords), vec![middle, ordered(at(0.5, 0.5), at(1.5, 0.5))]);
        // A tension across y finds no face of the column aligned with it.
        assert!(column_of(middle, [0.0, 1.0, 0.0], &element_faces, &faces, &mesh.hexes, &mesh.coords).is_empty());
    }
}
