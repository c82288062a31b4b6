//! The ice-edge segments that can cross the hull line while the ship stays near a reference
//! pose, so that the contact search (`contact::zones_within`) tests only those. A segment is
//! kept when its ship-axes box at the reference pose, grown by `MARGIN`, meets a cell of the
//! hull line's grid that holds a hull segment (`HullLine::may_cross`). At any pose that moves
//! every point concerned by less than `MARGIN` relative to the ship, a segment left out still
//! has its box inside cells without hull segments, so `HullLine::crossings` finds nothing on
//! it: the zones are those of a search over the whole edge.
//!
//! The ship moves about 0.05 m a step (7 m/s, dt = 1/150 s), so one list serves several steps
//! and both contact passes of each step, instead of every segment of the chunks near the hull
//! being transformed and tested in each pass. `Simulation` keeps it
//! and drops it where a step changes the edge (a crack, or crushed ice cleared).

use super::edge::IceEdge;
use super::edge_bounds::{Box2, EdgeBounds};
use super::geometry::{dist, norm, sub, Pose, P2};
use super::hull_line::HullLine;

/// Relative motion a list allows, m: about one cell of the hull's grid (the mean hull segment,
/// 0.25 m by default), so that few segments beyond the cells holding the line are kept, and
/// about five steps of travel at 7 m/s. Measured on `shipice bench reduced` (2 cores, medians):
/// 0.1, 0.25, 0.5 and 1 m gave 3.1, 2.7, 3.0-3.6 and 4.1-4.5 us a step.
pub const MARGIN: f64 = 0.25;

/// Share of `MARGIN` the motion bound may use; the rest covers the round-off of the ship-axes
/// coordinates (1e-13 m at 1 km from the origin).
const MARGIN_USE: f64 = 0.99;

#[derive(Debug, Clone, Default)]
pub struct NearHull {
    /// Pose the list was made at; None when there is none (or the edge has changed since).
    reference: Option<Pose>,
    /// Distance from the reference origin within which the points that decide the list lie
    /// (hull box corners, nodes of the segments left out), m: a yaw change d_psi moves them by
    /// at most reach d_psi relative to the ship.
    reach: f64,
    /// Per polyline: its node count when the list was made, and the kept segments (segment j
    /// joins nodes j and j + 1), ascending.
    segments: Vec<(usize, Vec<usize>)>,
}

/// Global box of the hull line's ship-axes box at `pose`, grown by `grow`.
pub fn hull_region(hull: &HullLine, pose: &Pose, grow: f64) -> Box2 {
    let corners = [[hull.lo[0], hull.lo[1]], [hull.hi[0], hull.lo[1]], [hull.hi[0], hull.hi[1]], [hull.lo[0], hull.hi[1]]].map(|c| pose.to_global(c));
    let b = corners.iter().fold([f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY], |b, p| [b[0].min(p[0]), b[1].max(p[0]), b[2].min(p[1]), b[3].max(p[1])]);
    [b[0] - grow, b[1] + grow, b[2] - grow, b[3] + grow]
}

impl NearHull {
    /// The list for the ship at `pose`.
    pub fn new(edge: &IceEdge, bounds: &EdgeBounds, hull: &HullLine, pose: &Pose) -> NearHull {
        let mut near = NearHull::default();
        near.remake(edge, bounds, hull, pose);
        near
    }

    /// Makes the list anew at `pose`, reusing its storage. Only the chunks (`EdgeBounds`) that
    /// meet the hull's global box grown by `MARGIN` are visited: a chunk outside it stays clear
    /// of the hull line at every pose the list covers.
    pub fn remake(&mut self, edge: &IceEdge, bounds: &EdgeBounds, hull: &HullLine, pose: &Pose) {
        let (sin, cos) = pose.yaw.sin_cos();
        let to_ship = |p: P2| {
            let d = sub(p, pose.origin);
            [cos * d[0] + sin * d[1], -sin * d[0] + cos * d[1]]
        };
        let region = hull_region(hull, pose, MARGIN);
        let mut reach = [hull.lo, [hull.hi[0], hull.lo[1]], hull.hi, [hull.lo[0], hull.hi[1]]].iter().map(|&c| norm(c)).fold(0.0, f64::max);
        self.segments.resize_with(edge.polylines.len(), Default::default);
        for (k, q) in edge.polylines.iter().enumerate() {
            let (nodes, kept) = &mut self.segments[k];
            *nodes = q.len();
            kept.clear();
            for range in bounds.near_segments(k, q, region) {
                for j in range {
                    let (a, b) = (to_ship(q[j]), to_ship(q[j + 1]));
                    if hull.may_cross(a, b, MARGIN) {
                        kept.push(j);
                    } else {
                        reach = reach.max(norm(a)).max(norm(b));
                    }
                }
            }
        }
        self.reach = reach;
        self.reference = Some(*pose);
    }

    /// Drops the list (the edge has changed).
    pub fn invalidate(&mut self) {
        self.reference = None;
    }

    /// Whether the list holds for `edge` with the ship at `pose`: no point within `reach` of the
    /// reference origin has moved by `MARGIN` relative to the ship (a shift d_o and a turn d_psi
    /// move a point at distance r by at most |d_o| + r |d_psi| in ship axes), and the polylines
    /// have their node counts of then (a guard against an edge changed without `invalidate`).
    pub fn covers(&self, edge: &IceEdge, pose: &Pose) -> bool {
        let moved = |r: &Pose| dist(pose.origin, r.origin) + (pose.yaw - r.yaw).abs() * self.reach;
        self.reference.is_some_and(|r| moved(&r) <= MARGIN_USE * MARGIN)
            && self.segments.len() == edge.polylines.len()
            && self.segments.iter().zip(&edge.polylines).all(|((n, _), q)| *n == q.len())
    }

    /// The kept segments of polyline `k`, ascending.
    pub fn segments(&self, k: usize) -> &[usize] {
        &self.segments[k].1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reduced::contact;
    use crate::reduced::hull_line::tests::box_line;

    /// A long straight edge across the 10 x 4 box hull at x = 4: only the segments near the
    /// hull line are kept, the zones found with the list equal those of a search over every
    /// segment at poses the list covers, and it holds for a shift of 0.2 m but not 0.3 m.
    #[test]
    fn keeps_the_segments_near_the_hull_line() {
        let hull = box_line();
        let edge = IceEdge { polylines: vec![(0..200).map(|i| [4.0, 50.0 - 0.5 * i as f64]).collect()], spacing: 0.5 };
        let bounds = EdgeBounds::new(&edge);
        let pose = Pose { origin: [0.0, 0.0], yaw: 0.0 };
        let near = NearHull::new(&edge, &bounds, &hull, &pose);
        let kept = near.segments(0);
        assert!(!kept.is_empty() && kept.len() < 20, "{kept:?}");
        assert!(kept.iter().all(|&j| edge.polylines[0][j][1].abs() < 4.0));
        let every = NearHull { reference: Some(pose), reach: 0.0, segments: vec![(200, (0..199).collect())] };
        for p in [pose, Pose { origin: [0.15, 0.1], yaw: 0.0005 }] {
            assert!(near.covers(&edge, &p));
            let with_list = contact::zones_within(&edge, &near, &hull, &p, &contact::Rise::default(), 1.0);
            assert_eq!(with_list, contact::zones_within(&edge, &every, &hull, &p, &contact::Rise::default(), 1.0));
            assert_eq!(with_list.len(), 1);
        }
        assert!(near.covers(&edge, &Pose { origin: [0.2, 0.0], yaw: 0.0 }));
        assert!(!near.covers(&edge, &Pose { origin: [0.3, 0.0], yaw: 0.0 }));
    }
}
