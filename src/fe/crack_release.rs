//! The release of an opened face at the speed a crack crosses it (`ice.crack_speed`).
//!
//! Without it a face that opens drops the load it carried within one step. A sheet that breaks
//! so is overloaded next to the break: an Euler-Bernoulli floating strip cut at its moment peak
//! M_f reaches 1.53 M_f in the edge piece 9 ms after the cut and 1.34-1.36 M_f in the rest of
//! the strip over 5-50 ms, with or without the water's inertia under it; released linearly
//! over 10 ms it reaches 1.14 M_f, over 50 ms no more than M_f
//! (validation/uikku_level_ice/beam_release.py). One break then sets off the next, and the FE
//! sheet shatters into pieces of the mesh's size (validation/uikku_level_ice/README.md,
//! sessions 18-24). Cracks in sea ice are slow: in beam bending tests filmed at 6000 frames/s
//! they crossed the beam at 3.6-20.5 m/s on average, 30-62 m/s at their fastest, intermittently
//! (Gagnon, Williams & Sinha 1999, "High speed video observations of fracture from beam bending
//! experiments on sea ice", NRC Canada). A face of area A is crossed in about sqrt(A) / v_c:
//! 32 ms for a 0.8 m x 0.52 m face of the Uikku sheets at 20 m/s.
//!
//! So when a face opens, each cluster of copies of a split corner (two copies, or all the
//! copies of a node where cracks cross) takes over the load that held it together: at the
//! first step after the split, the forces R_i = m_i / M sum_j F_j - F_i that would give every
//! copy i the joined node's acceleration (F the copy's total force: element forces, gravity,
//! buoyancy, drag, loads and contact; M the copies' mass), which sum to zero. Each copy keeps
//! s R_i, s = 1 - (t - t0) / t_r, t_r = sqrt(A) / v_c of the cluster's largest young face, until
//! s reaches zero: the load across the face falls linearly in time from what it carried when
//! it opened, as in the beam model, instead of within one step (the time continuity an
//! inserted crack needs, Papoulia, Sam & Vavasis 2003, "Time continuity in cohesive finite
//! element modeling", Int. J. Numer. Meth. Engng 58:679). The holds are fixed forces, not a
//! stiffness: the copies move apart under what the holds no longer carry, and the holds' work
//! on that motion is energy the release takes out (it counts with the contact forces, as the
//! closure springs' does). A cluster that gains a copy (the node splits again) takes new holds.
//! Measured, the floating strip of tests/floating_strip_edge_breaking.rs breaks once, through
//! its thickness at the moment peak, on two meshes; released at once it opens 11-12 lines.

use std::collections::BTreeSet;

use crate::fe::hex8::{self, Vec3};
use crate::fe::separation::OpenedFace;

/// The crack speed of the release.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrackRelease {
    /// v_c, m/s (`ice.crack_speed`).
    pub crack_speed: f64,
}

impl CrackRelease {
    /// t_r = sqrt(A) / v_c for a face of area `area`.
    pub fn release_time(&self, area: f64) -> f64 {
        area.sqrt() / self.crack_speed
    }

    /// The hold forces at time `time` on the copies of split corners whose faces are still
    /// releasing, as (node, force) in node order, updating `holds`: a cluster of copies joined
    /// by young faces that has a copy without a hold (new, or split again) gets the ties R_i of
    /// this step's total forces `force`, to be shed linearly over the longest release time of
    /// its young faces; a hold past its time is dropped.
    #[allow(clippy::too_many_arguments)]
    pub fn holds(&self, faces: &[OpenedFace], holds: &mut Vec<Hold>, hexes: &[[u32; 8]], alive: impl Fn(u32) -> bool, x: &[Vec3], mass: &[f64], force: impl Fn(usize) -> Vec3, time: f64) -> Vec<(u32, Vec3)> {
        // Clusters of copies: (members, the longest release time of their young faces).
        let mut clusters: Vec<(Vec<u32>, f64)> = Vec::new();
        for face in faces {
            let [e0, e1] = face.elements;
            if !(alive(e0) && alive(e1)) {
                continue;
            }
            let side = |s: usize| face.corners[s].map(|k| hexes[face.elements[s] as usize][k as usize]);
            let (a, b) = (side(0), side(1));
            let pa = a.map(|n| x[n as usize]);
            let c = hex8::cross(hex8::sub(pa[2], pa[0]), hex8::sub(pa[3], pa[1]));
            let release = self.release_time(0.5 * hex8::dot(c, c).sqrt());
            if time - face.opened_at >= release {
                continue;
            }
            for i in 0..4 {
                if a[i] != b[i] {
                    join(&mut clusters, a[i], b[i], release);
                }
            }
        }
        // The clusters share no copy, so the copies held before this step tell each cluster
        // whether it is new.
        let held: BTreeSet<u32> = holds.iter().map(|h| h.node).collect();
        for (members, release) in clusters {
            if members.iter().all(|n| held.contains(n)) {
                continue;
            }
            holds.retain(|h| !members.contains(&h.node));
            let m_total: f64 = members.iter().map(|&n| mass[n as usize]).sum();
            let f_total = members.iter().fold([0.0; 3], |acc, &n| hex8::add(acc, force(n as usize)));
            for n in members {
                // R_i = m_i / M sum F - F_i: every copy then has the joined node's
                // acceleration; the R_i sum to zero.
                let share = f_total.map(|q| q * mass[n as usize] / m_total);
                holds.push(Hold { node: n, force: hex8::sub(share, force(n as usize)), start: time, release });
            }
        }
        holds.retain(|h| time - h.start < h.release);
        holds.sort_by_key(|h| h.node);
        holds.iter().map(|h| (h.node, h.force.map(|q| q * (1.0 - (time - h.start) / h.release)))).collect()
    }
}

/// The load a copy of a split corner takes over from the face that opened, shed linearly.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Hold {
    pub node: u32,
    /// R_i at the start, N.
    pub force: Vec3,
    /// Time the hold started, s.
    pub start: f64,
    /// Time over which it falls to zero, s.
    pub release: f64,
}

/// Puts copies `a` and `b` in one cluster (merging theirs), keeping the largest `value`.
fn join(clusters: &mut Vec<(Vec<u32>, f64)>, a: u32, b: u32, value: f64) {
    let find = |clusters: &Vec<(Vec<u32>, f64)>, n: u32| clusters.iter().position(|(m, _)| m.contains(&n));
    match (find(clusters, a), find(clusters, b)) {
        (None, None) => clusters.push((vec![a, b], value)),
        (Some(i), None) | (None, Some(i)) => {
            let (members, s) = &mut clusters[i];
            members.push(if members.contains(&a) { b } else { a });
            *s = s.max(value);
        }
        (Some(i), Some(j)) if i == j => clusters[i].1 = clusters[i].1.max(value),
        (Some(i), Some(j)) => {
            let (lo, hi) = (i.min(j), i.max(j));
            let (members, s) = clusters.swap_remove(hi);
            clusters[lo].0.extend(members);
            clusters[lo].1 = clusters[lo].1.max(s).max(value);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fe::separation::{OpenedFace, Separation};

    /// Two bricks in a row along x sharing the face x = 1, its four nodes split into copies
    /// 12..16 for the second brick; the face opened at t = 0.
    fn split_bar() -> (Separation, Vec<[u32; 8]>, Vec<Vec3>) {
        let mut x = Vec::new();
        for i in 0..3 {
            for (y, z) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                x.push([i as f64, y, z]);
            }
        }
        let hexes0 = vec![[0, 4, 5, 1, 3, 7, 6, 2], [4, 8, 9, 5, 7, 11, 10, 6]];
        let face = OpenedFace::between(0, 1, &hexes0).unwrap();
        let mut hexes = hexes0.clone();
        for n in hexes[1].iter_mut().filter(|n| (4..8).contains(*n)) {
            *n += 8;
        }
        let copies = x[4..8].to_vec();
        x.extend(copies);
        let sep = Separation { faces: vec![face], ..Separation::default() };
        (sep, hexes, x)
    }

    /// At the opening the hold gives both copies the joined node's acceleration; half-way
    /// through the release it is half of what it was, whatever the forces have become; after
    /// it, nothing. It adds no momentum.
    #[test]
    fn the_hold_falls_from_the_joined_node_to_free_copies_over_the_release_time() {
        let (sep, hexes, x) = split_bar();
        let mut mass = vec![1.0; 16];
        for m in &mut mass[4..8] {
            *m = 3.0;
        }
        let at_opening = |n: usize| if (4..8).contains(&n) { [6.0, 1.0, -2.0] } else if n >= 12 { [-2.0, 0.5, 4.0] } else { [0.0; 3] };
        let later = |n: usize| at_opening(n).map(|q| 0.3 * q + 1.0);
        let release = CrackRelease { crack_speed: 10.0 };
        let t_r = release.release_time(1.0);
        assert!((t_r - 0.1).abs() < 1e-15);
        let mut holds = Vec::new();
        let first = release.holds(&sep.faces, &mut holds, &hexes, |_| true, &x, &mass, at_opening, 0.0);
        assert_eq!(first.len(), 8);
        let hold = |list: &[(u32, Vec3)], n: usize| list.iter().find(|h| h.0 as usize == n).map_or([0.0; 3], |h| h.1);
        for (a, b) in (4..8).zip(12..16) {
            let acc_a = hex8::add(at_opening(a), hold(&first, a)).map(|q| q / mass[a]);
            let acc_b = hex8::add(at_opening(b), hold(&first, b)).map(|q| q / mass[b]);
            for d in 0..3 {
                assert!((acc_a[d] - acc_b[d]).abs() < 1e-12, "copies {a}, {b}: {acc_a:?} against {acc_b:?}");
                assert!((hold(&first, a)[d] + hold(&first, b)[d]).abs() < 1e-12);
            }
        }
        let half = release.holds(&sep.faces, &mut holds, &hexes, |_| true, &x, &mass, later, 0.5 * t_r);
        for n in (4..8).chain(12..16) {
            for d in 0..3 {
                assert!((hold(&half, n)[d] - 0.5 * hold(&first, n)[d]).abs() < 1e-12);
            }
        }
        assert!(release.holds(&sep.faces, &mut holds, &hexes, |_| true, &x, &mass, later, 1.01 * t_r).is_empty());
        assert!(holds.is_empty());
    }
}
