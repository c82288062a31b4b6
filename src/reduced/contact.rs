//! Contact between the hull waterline and the ice edge (seed 000 2.2-2.3; models.md 2 steps
//! 1-5): zones, their crushed area, and the crushing and friction forces.
//!
//! # Zones
//! Walking along an ice-edge polyline, each crossing of the hull line toggles inside/outside; a
//! zone runs from an entry crossing E to the next exit crossing X. The ice inside the hull is
//! bounded by the edge chain E .. X and by the hull arc that lies in the ice, which (hull
//! counter-clockwise, ice on the edge's left) runs counter-clockwise from X to E.
//!
//! # Crushed area (seed 000 Fig. 2.4-2.5)
//! Along the hull arc, at arc length u, the indentation depth d(u) is the distance of the hull
//! point to the edge chain. The crushed face at u has the slant length
//!   case 1, d tan(phi) <= h:  d / cos(phi);   case 2, d tan(phi) > h:  h / sin(phi),
//! i.e. min(d / cos phi, h / sin phi), and Ac = int min(d / cos phi, h / sin phi) du. For the
//! triangular cusp of seed 000 (depth rising linearly to Ld over Lh) this is exactly its
//! 1/2 Lh Ld / cos(phi) in case 1 and the triangle less its part beyond the full thickness in
//! case 2. The integral is taken by the trapezoidal rule over the hull arc's pieces, each piece
//! carrying the normal and flare angle of its hull segment.
//!
//! # Forces (seed 000 eq. 2.2-2.6) on a piece of area dA, hull point velocity v (ship axes)
//! Only pieces where the hull closes on the ice (vn > 0) carry pressure: crushing needs a
//! closing velocity, and where the hull recedes the crushed ice is cleared at the end of the step.
//!   Fcr = p dA, p = sigma_c (constant) or p = sigma_c (Ac / A_ref)^ex (pressure-area law, Tan
//!   2013, with the zone's Ac);
//!   vn = v . n_h (into the ice), vt = v . t, vn1 = vn cos(phi);
//!   fH = mu Fcr |vt| / sqrt(vt^2 + vn1^2),  fV = mu Fcr |vn1| / sqrt(vt^2 + vn1^2);
//!   on the ice: FH = Fcr sin(phi) + fV cos(phi) along +n_h, FV = Fcr cos(phi) - fV sin(phi)
//!   downward; on the hull the opposite, and fH along the waterline against the sliding.

use super::edge::IceEdge;
use super::edge_bounds::EdgeBounds;
use super::geometry::{cross, dist, dot, left, nearest_on_segment, point_segment_distance, sub, Pose, P2};
use super::hull_line::{Crossing, HullLine};
use super::near_hull::NearHull;

/// How the crushing pressure is found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CrushingLaw {
    /// p = sigma_c (seed 000 eq. 2.2).
    Constant { strength: f64 },
    /// p = sigma_c (Ac / reference_area)^exponent over the zone's area (Tan 2013).
    PressureArea { strength: f64, reference_area: f64, exponent: f64 },
}

impl CrushingLaw {
    pub fn pressure(&self, area: f64) -> f64 {
        match *self {
            CrushingLaw::Constant { strength } => strength,
            CrushingLaw::PressureArea { strength, reference_area, exponent } => {
                if area > 0.0 {
                    strength * (area / reference_area).powf(exponent)
                } else {
                    0.0
                }
            }
        }
    }
}

/// One piece of the hull arc in contact (ship axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Mid point of the piece on the waterline.
    pub point: P2,
    pub normal_h: P2,
    pub flare: f64,
    /// Crushed area of the piece, m^2.
    pub area: f64,
    /// Length of the piece along the waterline, m.
    pub length: f64,
}

/// A contact zone (module header).
#[derive(Debug, Clone, PartialEq)]
pub struct Zone {
    pub polyline: usize,
    pub entry_segment: usize,
    pub exit_segment: usize,
    /// Mid point (by arc length) of the edge chain E .. X, global axes.
    pub centre: P2,
    /// The hull arc's points in the ice, global axes (the crack must enclose them).
    pub hull_points: Vec<P2>,
    pub pieces: Vec<Piece>,
    pub area: f64,
    pub max_depth: f64,
}

/// Ice properties the contact needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactIce {
    pub thickness: f64,
    pub friction: f64,
    pub crushing: CrushingLaw,
}

/// The ship's vertical motions from its floating position: heave (m, up), roll and pitch
/// (rad, right-handed about x forward and y to port), so that the hull at (x, y) in ship axes
/// stands `heave + y roll - x pitch` higher than at rest (small angles).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Rise {
    pub heave: f64,
    pub roll: f64,
    pub pitch: f64,
}

impl Rise {
    /// How far the waterline contour moves inward (along -n_h) at the hull point p whose
    /// surface has flare `flare` (from the horizontal), m: the hull standing dz higher meets the
    /// ice (at the water level) dz lower on its side, which lies dz cot(flare) further in
    /// (first order in dz; 0 on a vertical side).
    pub fn inward_shift(&self, p: P2, flare: f64) -> f64 {
        let dz = self.heave + p[1] * self.roll - p[0] * self.pitch;
        if dz == 0.0 {
            return 0.0;
        }
        dz * flare.cos() / flare.sin().max(1e-3)
    }
}

/// Forces of one zone on the hull (ship axes; moments about the centre of gravity, the
/// waterline lying `waterline_height` above it), and the vertical load on the ice.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ZoneForce {
    pub force: [f64; 3],
    pub moment: [f64; 3],
    /// Downward force on the ice, N (the bending load, seed 000 eq. 2.6).
    pub vertical_on_ice: f64,
    /// Horizontal force on the ice normal to the hull, sum of FH, N (the in-plane load), and
    /// the waterline length of the pieces that carry it, m.
    pub horizontal_on_ice: f64,
    pub loaded_length: f64,
    /// Normal relative velocity vn sin(phi) at the zone's first and last pieces, m/s
    /// (models.md 2 step 7), and the area-weighted mean.
    pub normal_speed_first: f64,
    pub normal_speed_last: f64,
    pub normal_speed_mean: f64,
    /// Mean flare angle (area weighted), rad.
    pub flare_mean: f64,
}

/// Slant length of the crushed face at depth d (module header).
pub fn slant_length(depth: f64, flare: f64, thickness: f64) -> f64 {
    let (s, c) = flare.sin_cos();
    let case1 = if c.abs() > 1e-12 { depth / c.abs() } else { f64::INFINITY };
    let case2 = if s > 1e-12 { thickness / s } else { f64::INFINITY };
    case1.min(case2)
}

/// The contact zones of the hull at `pose` (at rest vertically) with every ice-edge polyline.
pub fn zones(edge: &IceEdge, hull: &HullLine, pose: &Pose, thickness: f64) -> Vec<Zone> {
    let near = NearHull::new(edge, &EdgeBounds::new(edge), hull, pose);
    zones_within(edge, &near, hull, pose, &Rise::default(), thickness)
}

/// `zones` with the ship's vertical motions `rise` and the list of the edge segments near the
/// hull kept by the caller (`Simulation`), which must cover `edge` and `pose`
/// (`NearHull::covers`): only those segments are transformed to ship axes and tested for
/// crossings (the others have none).
/// The zones are found with the waterline at rest; the heave, roll and pitch enter the depths:
/// the indentation at a hull point is its depth behind the line at rest less
/// `Rise::inward_shift` (a rising bow crushes less). Ice outside the line at rest that a
/// sinking hull would reach is not seen.
pub fn zones_within(edge: &IceEdge, near: &NearHull, hull: &HullLine, pose: &Pose, rise: &Rise, thickness: f64) -> Vec<Zone> {
    let mut out = Vec::new();
    let mut hits = Vec::new();
    // Crossings along a polyline: (segment, crossing).
    let mut all: Vec<(usize, Crossing)> = Vec::new();
    let (sin, cos) = pose.yaw.sin_cos();
    let to_ship = |p: P2| {
        let d = sub(p, pose.origin);
        [cos * d[0] + sin * d[1], -sin * d[0] + cos * d[1]]
    };
    for (k, q) in edge.polylines.iter().enumerate() {
        all.clear();
        for &j in near.segments(k) {
            hull.crossings(to_ship(q[j]), to_ship(q[j + 1]), &mut hits);
            all.extend(hits.iter().map(|&c| (j, c)));
        }
        if all.is_empty() {
            continue;
        }
        let mut inside = hull.contains(to_ship(q[0]));
        let mut entry: Option<(usize, Crossing)> = None;
        for &(j, c) in &all {
            if !inside {
                entry = Some((j, c));
            } else if let Some((je, ce)) = entry.take() {
                if let Some(z) = zone(k, q, &to_ship, hull, (pose, rise), (je, ce), (j, c), thickness) {
                    out.push(z);
                }
            }
            inside = !inside;
        }
    }
    out
}

/// The zone between entry `e` and exit `x` on polyline `k` = `q` (global axes; `to_ship` maps
/// its nodes to ship axes); None when its hull arc would be longer than half the waterline,
/// which no real contact is: a crossing pair made by round-off (an edge node exactly on the hull
/// line) rather than by ice inside the hull.
fn zone(k: usize, q: &[P2], to_ship: &impl Fn(P2) -> P2, hull: &HullLine, (pose, rise): (&Pose, &Rise), e: (usize, Crossing), x: (usize, Crossing), h: f64) -> Option<Zone> {
    let point_on = |(j, c): (usize, Crossing)| {
        let (a, b) = (to_ship(q[j]), to_ship(q[j + 1]));
        [a[0] + c.t * (b[0] - a[0]), a[1] + c.t * (b[1] - a[1])]
    };
    // Edge chain E, interior nodes, X (ship axes).
    let mut chain = vec![point_on(e)];
    chain.extend(q[e.0 + 1..=x.0].iter().map(|&p| to_ship(p)));
    chain.push(point_on(x));
    // Depth at a hull point: along the inward normal to the edge chain (the indentation of seed
    // 000 Fig. 2.4), or the nearest distance where that ray misses the chain.
    let depth = |p: P2, normal_h: P2| {
        let inward = [-normal_h[0], -normal_h[1]];
        let mut along = f64::INFINITY;
        for w in chain.windows(2) {
            let e = sub(w[1], w[0]);
            let denom = cross(inward, e);
            if denom.abs() > 1e-300 {
                let q = sub(w[0], p);
                let s = cross(q, e) / denom;
                let t = cross(q, inward) / denom;
                if s >= 0.0 && (0.0..=1.0).contains(&t) {
                    along = along.min(s);
                }
            }
        }
        if along.is_finite() {
            along
        } else {
            chain.windows(2).map(|w| point_segment_distance(p, w[0], w[1])).fold(f64::INFINITY, f64::min)
        }
    };
    // Hull arc from X counter-clockwise to E: (point, segment it lies on).
    let n = hull.segments.len();
    let mut arc: Vec<(P2, usize)> = vec![(hull.point(x.1.segment, x.1.s), x.1.segment)];
    let mut s = x.1.segment;
    let same_segment_forward = x.1.segment == e.1.segment && e.1.s >= x.1.s;
    if !same_segment_forward {
        loop {
            s = (s + 1) % n;
            arc.push((hull.segments[s].a, s));
            if s == e.1.segment {
                break;
            }
        }
    }
    arc.push((hull.point(e.1.segment, e.1.s), e.1.segment));
    if arc.windows(2).map(|w| dist(w[0].0, w[1].0)).sum::<f64>() > 0.5 * hull.perimeter() {
        return None;
    }
    // Samples along the arc: its points plus the feet of the chain's interior nodes (where the
    // depth profile has its kinks), each with the hull segment of the piece that starts there.
    // (arc length, point, hull segment, depth).
    let mut samples: Vec<(f64, P2, usize, f64)> = Vec::with_capacity(arc.len() + chain.len());
    let mut u = 0.0;
    let mut piece_start = Vec::with_capacity(arc.len());
    let end = arc.len() - 1;
    for i in 0..arc.len() {
        piece_start.push(u);
        let g = &hull.segments[arc[i].1];
        let d = if i == 0 || i == end { 0.0 } else { depth(arc[i].0, g.normal_h) };
        samples.push((u, arc[i].0, arc[i].1, d - rise.inward_shift(arc[i].0, g.flare)));
        if i + 1 < arc.len() {
            u += dist(arc[i].0, arc[i + 1].0);
        }
    }
    for &c in &chain[1..chain.len() - 1] {
        let mut best = (f64::INFINITY, 0usize, 0.0, c);
        for i in 0..arc.len() - 1 {
            let (t, foot) = nearest_on_segment(c, arc[i].0, arc[i + 1].0);
            let d = dist(c, foot);
            if d < best.0 {
                best = (d, i, t, foot);
            }
        }
        let (d, i, t, foot) = best;
        let d = d - rise.inward_shift(foot, hull.segments[arc[i].1].flare);
        samples.push((piece_start[i] + t * dist(arc[i].0, arc[i + 1].0), foot, arc[i].1, d));
    }
    samples.sort_by(|x, y| x.0.total_cmp(&y.0));
    // Depths after the rise can be negative (the line in motion lies inside the ice there): a
    // piece whose ends differ in sign is cut where its linear depth passes zero.
    let mut pieces = Vec::with_capacity(samples.len());
    let mut max_depth: f64 = 0.0;
    for w in samples.windows(2) {
        let ((u0, mut p, seg, mut d0), (u1, mut q, _, mut d1)) = (w[0], w[1]);
        max_depth = max_depth.max(d1);
        if d0 <= 0.0 && d1 <= 0.0 {
            continue;
        }
        let mut length = u1 - u0;
        if d0 < 0.0 || d1 < 0.0 {
            let cut = [p[0] + (q[0] - p[0]) * d0 / (d0 - d1), p[1] + (q[1] - p[1]) * d0 / (d0 - d1)];
            length *= d0.max(d1) / (d0 - d1).abs();
            if d0 < 0.0 {
                (p, d0) = (cut, 0.0);
            } else {
                (q, d1) = (cut, 0.0);
            }
        }
        let g = &hull.segments[seg];
        let area = 0.5 * (slant_length(d0, g.flare, h) + slant_length(d1, g.flare, h)) * length;
        if area > 0.0 {
            pieces.push(Piece { point: [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])], normal_h: g.normal_h, flare: g.flare, area, length });
        }
    }
    let area = pieces.iter().map(|p| p.area).sum();
    // Centre: mid point of the chain by arc length.
    let total: f64 = chain.windows(2).map(|w| dist(w[0], w[1])).sum();
    let mut centre = chain[0];
    let mut run = 0.0;
    for w in chain.windows(2) {
        let l = dist(w[0], w[1]);
        if run + l >= 0.5 * total && l > 0.0 {
            let t = (0.5 * total - run) / l;
            centre = [w[0][0] + t * (w[1][0] - w[0][0]), w[0][1] + t * (w[1][1] - w[0][1])];
            break;
        }
        run += l;
    }
    Some(Zone {
        polyline: k,
        entry_segment: e.0,
        exit_segment: x.0,
        centre: pose.to_global(centre),
        hull_points: arc.iter().map(|&(p, _)| pose.to_global(p)).collect(),
        pieces,
        area,
        max_depth,
    })
}

/// Forces of a zone on the hull (module header). `velocity_at(p)` is the horizontal velocity
/// of the hull point p (ship axes, in ship axes).
pub fn zone_force(zone: &Zone, ice: &ContactIce, waterline_height: f64, velocity_at: impl Fn(P2) -> P2) -> ZoneForce {
    let p = ice.crushing.pressure(zone.area);
    let mut out = ZoneForce::default();
    // (vn_rel dA, phi dA, dA) over the pieces that carry pressure.
    let mut weighted = (0.0, 0.0, 0.0);
    for piece in &zone.pieces {
        let (sin_phi, cos_phi) = piece.flare.sin_cos();
        let f_cr = p * piece.area;
        let t = left(piece.normal_h);
        let v = velocity_at(piece.point);
        let (vn, vt) = (dot(v, piece.normal_h), dot(v, t));
        if vn <= 0.0 {
            // The hull is not closing on the ice here (aft of the shoulder, or moving away): no
            // crushing pressure; the crushed ice is cleared at the end of the step.
            continue;
        }
        let vn1 = vn * cos_phi;
        let slip = vt.hypot(vn1);
        let (f_h, f_v) = if slip > 1e-9 {
            (ice.friction * f_cr * vt.abs() / slip, ice.friction * f_cr * vn1.abs() / slip)
        } else {
            (0.0, 0.0)
        };
        let horizontal = f_cr * sin_phi + f_v * cos_phi;
        let vertical = f_cr * cos_phi - f_v * sin_phi;
        let tangential = -f_h * vt.signum();
        let f = [
            -horizontal * piece.normal_h[0] + tangential * t[0],
            -horizontal * piece.normal_h[1] + tangential * t[1],
            vertical,
        ];
        let r = [piece.point[0], piece.point[1], waterline_height];
        for a in 0..3 {
            out.force[a] += f[a];
        }
        out.moment[0] += r[1] * f[2] - r[2] * f[1];
        out.moment[1] += r[2] * f[0] - r[0] * f[2];
        out.moment[2] += cross([r[0], r[1]], [f[0], f[1]]);
        out.vertical_on_ice += vertical;
        out.horizontal_on_ice += horizontal;
        out.loaded_length += piece.length;
        let vn_rel = vn * sin_phi;
        if weighted.2 == 0.0 {
            out.normal_speed_first = vn_rel;
        }
        out.normal_speed_last = vn_rel;
        weighted.0 += vn_rel * piece.area;
        weighted.1 += piece.flare * piece.area;
        weighted.2 += piece.area;
    }
    if weighted.2 > 0.0 {
        out.normal_speed_mean = weighted.0 / weighted.2;
        out.flare_mean = weighted.1 / weighted.2;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::waterline::{Waterline, WaterlineNode};
    use std::f64::consts::FRAC_PI_2;

    /// Square hull |x|, |y| <= 5 with a given flare on every side.
    fn square(flare: f64) -> HullLine {
        let pos = [[-5.0, -5.0], [5.0, -5.0], [5.0, 5.0], [-5.0, 5.0]];
        let out = [[0.0, -1.0], [1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]];
        let normals: Vec<[f64; 3]> = out.iter().map(|o| [o[0] * flare.sin(), o[1] * flare.sin(), -flare.cos()]).collect();
        let nodes = pos
            .iter()
            .map(|&p| WaterlineNode { position: p, normal: [0.0, 0.0, 1.0], tangent: [1.0, 0.0], flare_angle: flare, waterline_angle: 0.0 })
            .collect();
        HullLine::new(&Waterline { z: 0.0, nodes, segment_normals: normals }, [0.0, 0.0])
    }

    fn near(edge: &IceEdge, hull: &HullLine, pose: &Pose) -> NearHull {
        NearHull::new(edge, &EdgeBounds::new(edge), hull, pose)
    }

    #[test]
    fn wedge_cusp_area_matches_seed_000_triangle_case_1() {
        // A 90-deg ice cusp with its tip 0.4 m inside the bow side x = 5: Lh = 0.8, Ld = 0.4.
        let flare = 30f64.to_radians();
        let hull = square(flare);
        let edge = IceEdge { polylines: vec![vec![[5.6, 1.0], [4.6, 0.0], [5.6, -1.0]]], spacing: 0.1 };
        let pose = Pose { origin: [0.0, 0.0], yaw: 0.0 };
        let z = zones(&edge, &hull, &pose, 1.0);
        assert_eq!(z.len(), 1);
        let (lh, ld) = (0.8, 0.4);
        // Case 1: Ld tan(30) = 0.23 <= h.
        let expected = 0.5 * lh * ld / flare.cos();
        assert!((z[0].area - expected).abs() < 1e-12 * expected.max(1.0), "{} vs {expected}", z[0].area);
        assert!((z[0].max_depth - ld).abs() < 1e-12);
    }

    /// The same cusp, 0.4 m in, with the hull risen so that its line moves 0.2 m inward
    /// (heave 0.2 tan 30 deg): the crushed area is that of a cusp 0.2 m in at rest, the
    /// depth profile max(0.4 - 0.2 - |u|, 0) being cut where it passes zero. A pitch of the
    /// same rise at the bow side x = 5 (pitch = -heave / 5) gives the same, and the ice 0.1 m in
    /// with that rise is not crushed at all.
    #[test]
    fn rising_hull_crushes_as_a_shallower_cusp() {
        let flare = 30f64.to_radians();
        let hull = square(flare);
        let pose = Pose { origin: [0.0, 0.0], yaw: 0.0 };
        let cusp = |tip: f64| IceEdge { polylines: vec![vec![[5.0 - tip + 1.0, 1.0], [5.0 - tip, 0.0], [5.0 - tip + 1.0, -1.0]]], spacing: 0.1 };
        let at_rest = zones(&cusp(0.2), &hull, &pose, 1.0)[0].area;
        let heave = 0.2 * flare.tan();
        for rise in [Rise { heave, ..Rise::default() }, Rise { pitch: -heave / 5.0, ..Rise::default() }] {
            let z = &zones_within(&cusp(0.4), &near(&cusp(0.4), &hull, &pose), &hull, &pose, &rise, 1.0)[0];
            assert!((z.area - at_rest).abs() < 1e-12, "{rise:?}: {} vs {at_rest}", z.area);
            assert!((z.max_depth - 0.2).abs() < 1e-12);
            let loaded: f64 = z.pieces.iter().map(|p| p.length).sum();
            assert!((loaded - 0.4).abs() < 1e-12, "loaded length {loaded}");
        }
        let shallow = zones_within(&cusp(0.1), &near(&cusp(0.1), &hull, &pose), &hull, &pose, &Rise { heave, ..Rise::default() }, 1.0);
        assert!(shallow[0].pieces.is_empty() && shallow[0].area == 0.0);
    }

    #[test]
    fn full_thickness_crushing_case_2_on_a_vertical_side() {
        let hull = square(FRAC_PI_2);
        let edge = IceEdge { polylines: vec![vec![[5.6, 1.0], [4.6, 0.0], [5.6, -1.0]]], spacing: 0.1 };
        let pose = Pose { origin: [0.0, 0.0], yaw: 0.0 };
        let z = zones(&edge, &hull, &pose, 0.5);
        // Vertical side: the whole contact length Lh is crushed through h.
        assert!((z[0].area - 0.8 * 0.5).abs() < 1e-12, "{}", z[0].area);
    }

    #[test]
    fn crushing_force_resolves_into_seed_000_components() {
        let flare = 40f64.to_radians();
        let hull = square(flare);
        let edge = IceEdge { polylines: vec![vec![[5.6, 1.0], [4.6, 0.0], [5.6, -1.0]]], spacing: 0.1 };
        let pose = Pose { origin: [0.0, 0.0], yaw: 0.0 };
        let z = &zones(&edge, &hull, &pose, 1.0)[0];
        let ice = ContactIce { thickness: 1.0, friction: 0.2, crushing: CrushingLaw::Constant { strength: 1e6 } };
        // Pure normal motion into the ice: vt = 0, so fH = 0 and fV = mu Fcr.
        let f = zone_force(z, &ice, 0.0, |_| [1.0, 0.0]);
        let fcr = 1e6 * z.area;
        let (s, c) = flare.sin_cos();
        let fh = fcr * s + 0.2 * fcr * c;
        let fv = fcr * c - 0.2 * fcr * s;
        assert!((f.force[0] + fh).abs() < 1e-6 * fcr, "{} vs {}", f.force[0], -fh);
        assert!(f.force[1].abs() < 1e-6 * fcr);
        assert!((f.force[2] - fv).abs() < 1e-6 * fcr);
        assert!((f.vertical_on_ice - fv).abs() < 1e-6 * fcr);
        assert!((f.normal_speed_mean - s).abs() < 1e-12);
    }

    #[test]
    fn pressure_area_law() {
        let law = CrushingLaw::PressureArea { strength: 2e6, reference_area: 1.0, exponent: -0.3 };
        assert!((law.pressure(1.0) - 2e6).abs() < 1e-6);
        assert!((law.pressure(10.0) - 2e6 * 10f64.powf(-0.3)).abs() < 1e-6);
        assert_eq!(law.pressure(0.0), 0.0);
    }
}
