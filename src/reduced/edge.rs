//! The intact ice edge: open polylines in global axes with the ice on the LEFT of the walking
//! direction (seed 000 2.2: the ice edge as a string of nodes). Level ice ahead of the ship is
//! one polyline across the ship's path; a straight open channel of width gamma B (new for this
//! model family) is bounded by two polylines, one per side.
//!
//! Breaking (seed 000 2.4; models.md 2 step 7) replaces the part of a polyline inside a circle
//! of radius R about the contact zone's centre by the circular crack arc through the ice. Because
//! the ice is on the left, the broken disk must end up on the right of the new edge: the arc is
//! always swept clockwise about the centre, from the circle's crossing before the zone (P1) to
//! the one after it (P2). The swept angle is the wedge opening angle theta (seed 000 Fig. 2.8):
//! pi on a straight edge, less on a cusp, more in a concave bay.

use super::geometry::{add, dist, dot, polygon_area, scale, sub, P2};
use std::f64::consts::TAU;

#[derive(Debug, Clone, PartialEq)]
pub struct IceEdge {
    pub polylines: Vec<Vec<P2>>,
    /// Target node spacing, m (crack arcs are meshed with it).
    pub spacing: f64,
}

/// A crack arc on polyline `polyline`: the nodes `first_kept + 1 .. last_kept` are replaced by
/// P1, the arc and P2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crack {
    pub polyline: usize,
    pub centre: P2,
    pub radius: f64,
    pub first_kept: usize,
    pub p1: P2,
    pub last_kept: usize,
    pub p2: P2,
    /// Polar angle of P1 about the centre, rad.
    pub start_angle: f64,
    /// Clockwise sweep from P1 to P2 = wedge opening angle theta, rad, in (0, 2 pi).
    pub opening_angle: f64,
}

fn line(a: P2, b: P2, spacing: f64) -> Vec<P2> {
    let n = ((dist(a, b) / spacing).ceil() as usize).max(1);
    (0..=n).map(|i| add(a, scale(sub(b, a), i as f64 / n as f64))).collect()
}

impl IceEdge {
    /// Level ice x >= x0 over |y| <= half_width: one polyline from (x0, +w) to (x0, -w).
    pub fn level(x0: f64, half_width: f64, spacing: f64) -> IceEdge {
        IceEdge { polylines: vec![line([x0, half_width], [x0, -half_width], spacing)], spacing }
    }

    /// Level ice x >= x0, |y| <= half_width, with an open channel |y| < half_gap along +x up
    /// to x_end (gamma = 2 half_gap / B). Port polyline: down the edge x = x0 to the channel,
    /// then along y = +half_gap; starboard: back along y = -half_gap, then down x = x0.
    pub fn channel(x0: f64, x_end: f64, half_gap: f64, half_width: f64, spacing: f64) -> IceEdge {
        let mut port = line([x0, half_width], [x0, half_gap], spacing);
        port.extend(line([x0, half_gap], [x_end, half_gap], spacing).into_iter().skip(1));
        let mut starboard = line([x_end, -half_gap], [x0, -half_gap], spacing);
        starboard.extend(line([x0, -half_gap], [x0, -half_width], spacing).into_iter().skip(1));
        IceEdge { polylines: vec![port, starboard], spacing }
    }

    pub fn node_count(&self) -> usize {
        self.polylines.iter().map(Vec::len).sum()
    }

    /// The crack of radius `radius` about `centre` around the zone that enters the hull on
    /// segment `entry_segment` and leaves it on segment `exit_segment` of polyline `k`: walk
    /// back from the zone to the first node at distance >= R and forward likewise; P1 and P2 are
    /// where the polyline crosses the circle. A polyline that ends inside the circle ends the
    /// crack at its end node.
    pub fn crack(&self, k: usize, entry_segment: usize, exit_segment: usize, centre: P2, radius: f64) -> Crack {
        let q = &self.polylines[k];
        let outside = |i: usize| dist(q[i], centre) >= radius;
        let mut i1 = entry_segment;
        while i1 > 0 && !outside(i1) {
            i1 -= 1;
        }
        let p1 = if outside(i1) { circle_crossing(q[i1], q[i1 + 1], centre, radius, true) } else { q[i1] };
        let mut i2 = (exit_segment + 1).min(q.len() - 1);
        while i2 + 1 < q.len() && !outside(i2) {
            i2 += 1;
        }
        let p2 = if outside(i2) { circle_crossing(q[i2 - 1], q[i2], centre, radius, false) } else { q[i2] };
        let a1 = (p1[1] - centre[1]).atan2(p1[0] - centre[0]);
        let a2 = (p2[1] - centre[1]).atan2(p2[0] - centre[0]);
        let mut sweep = (a1 - a2).rem_euclid(TAU);
        if sweep == 0.0 {
            sweep = TAU;
        }
        Crack { polyline: k, centre, radius, first_kept: i1, p1, last_kept: i2, p2, start_angle: a1, opening_angle: sweep }
    }

    /// Replaces the cracked part by the arc; returns the broken-off area (m^2) between the old
    /// edge and the arc.
    pub fn apply(&mut self, c: &Crack) -> f64 {
        let q = &self.polylines[c.polyline];
        let m = ((c.radius * c.opening_angle / self.spacing).ceil() as usize).max(2);
        let arc: Vec<P2> = (1..m)
            .map(|j| {
                let a = c.start_angle - c.opening_angle * j as f64 / m as f64;
                [c.centre[0] + c.radius * a.cos(), c.centre[1] + c.radius * a.sin()]
            })
            .collect();
        // The broken piece: old edge P1 .. P2 (ice on its left), back along the arc.
        let mut piece = vec![c.p1];
        piece.extend_from_slice(&q[c.first_kept + 1..c.last_kept]);
        piece.push(c.p2);
        piece.extend(arc.iter().rev());
        let area = polygon_area(&piece).abs();
        let mut new = Vec::with_capacity(q.len() + arc.len() + 2);
        new.extend_from_slice(&q[..=c.first_kept]);
        push_distinct(&mut new, c.p1);
        new.extend_from_slice(&arc);
        push_distinct(&mut new, c.p2);
        for &p in &q[c.last_kept..] {
            push_distinct(&mut new, p);
        }
        self.polylines[c.polyline] = new;
        area
    }
}

/// Nodes closer than this are one, m.
const SAME_NODE: f64 = 1e-9;

/// Pushes `p` unless it is the last node again. A coordinate difference above `SAME_NODE`
/// decides it without the square root: the computed distance is never below either
/// (sqrt(x * x) is |x| in floating point, and rounding keeps the order).
fn push_distinct(v: &mut Vec<P2>, p: P2) {
    let apart = |l: P2| (l[0] - p[0]).abs() > SAME_NODE || (l[1] - p[1]).abs() > SAME_NODE || dist(l, p) > SAME_NODE;
    if v.last().is_none_or(|&l| apart(l)) {
        v.push(p);
    }
}

/// Where segment a->b crosses the circle |p - c| = r. `from_outside`: a is outside and b
/// inside (the crossing nearest b); otherwise a is inside and b outside.
fn circle_crossing(a: P2, b: P2, c: P2, r: f64, from_outside: bool) -> P2 {
    let d = sub(b, a);
    let f = sub(a, c);
    let (qa, qb, qc) = (dot(d, d), 2.0 * dot(f, d), dot(f, f) - r * r);
    let disc = (qb * qb - 4.0 * qa * qc).max(0.0).sqrt();
    let t = if from_outside { (-qb - disc) / (2.0 * qa) } else { (-qb + disc) / (2.0 * qa) };
    add(a, scale(d, t.clamp(0.0, 1.0)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn straight_edge_crack_is_a_half_disk() {
        let mut e = IceEdge::level(0.0, 20.0, 0.05);
        let k = e.polylines[0].len() / 2;
        let centre = e.polylines[0][k];
        let c = e.crack(0, k - 1, k, centre, 2.0);
        assert!((c.opening_angle - PI).abs() < 1e-9, "theta = {}", c.opening_angle);
        let area = e.apply(&c);
        let half_disk = 0.5 * PI * 4.0;
        // The arc is a polygon with chords of at most 0.05 m: area short by < 0.1 %.
        assert!((area - half_disk).abs() / half_disk < 1e-3, "area {area}");
        // The new edge bulges into the ice (x > 0).
        let tip = e.polylines[0].iter().map(|p| p[0]).fold(f64::MIN, f64::max);
        assert!((tip - 2.0).abs() < 1e-3);
    }

    #[test]
    fn channel_edges_keep_the_ice_on_their_left() {
        let e = IceEdge::channel(0.0, 50.0, 5.0, 30.0, 1.0);
        for q in &e.polylines {
            let mid = q.len() / 2;
            let d = sub(q[mid + 1], q[mid]);
            let left = [-d[1], d[0]];
            // The left side of the along-channel part points away from the channel axis.
            assert!(left[1] * q[mid][1] > 0.0);
        }
    }
}
