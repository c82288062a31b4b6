//! Plane geometry of the reduced mode: 2-D vectors, the planar ship pose (ship axes to global
//! axes) and segment intersection. Ship axes: x forward, y to port, z up; global axes: the ice
//! sheet's, with the ship sailing along +x at t = 0.

pub type P2 = [f64; 2];

pub fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}
pub fn add(a: P2, b: P2) -> P2 {
    [a[0] + b[0], a[1] + b[1]]
}
pub fn scale(a: P2, s: f64) -> P2 {
    [a[0] * s, a[1] * s]
}
pub fn dot(a: P2, b: P2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
/// z component of the 3-D cross product a x b.
pub fn cross(a: P2, b: P2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
pub fn norm(a: P2) -> f64 {
    // Not hypot: it is several times slower and the values here never overflow.
    (a[0] * a[0] + a[1] * a[1]).sqrt()
}
pub fn dist(a: P2, b: P2) -> f64 {
    norm(sub(a, b))
}
/// The vector turned +90 deg (counter-clockwise): the left normal of a direction.
pub fn left(a: P2) -> P2 {
    [-a[1], a[0]]
}

/// Planar pose of the ship: position of the ship-axes origin in global axes and heading (yaw).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub origin: P2,
    pub yaw: f64,
}

impl Pose {
    /// Ship-axes point to global.
    pub fn to_global(&self, p: P2) -> P2 {
        let (s, c) = self.yaw.sin_cos();
        [self.origin[0] + c * p[0] - s * p[1], self.origin[1] + s * p[0] + c * p[1]]
    }
    /// Global point to ship axes.
    pub fn to_ship(&self, p: P2) -> P2 {
        let (s, c) = self.yaw.sin_cos();
        let d = sub(p, self.origin);
        [c * d[0] + s * d[1], -s * d[0] + c * d[1]]
    }
    /// Ship-axes direction to global.
    pub fn rotate(&self, d: P2) -> P2 {
        let (s, c) = self.yaw.sin_cos();
        [c * d[0] - s * d[1], s * d[0] + c * d[1]]
    }
}

/// Intersection of segments p0->p1 and q0->q1 as the parameters (t on p, s on q), each in
/// [0, 1). The half-open ranges make a crossing through a shared end point count once.
/// Parallel segments do not intersect.
pub fn segment_intersection(p0: P2, p1: P2, q0: P2, q1: P2) -> Option<(f64, f64)> {
    let r = sub(p1, p0);
    let s = sub(q1, q0);
    let denom = cross(r, s);
    if denom == 0.0 {
        return None;
    }
    let qp = sub(q0, p0);
    let t = cross(qp, s) / denom;
    let u = cross(qp, r) / denom;
    ((0.0..1.0).contains(&t) && (0.0..1.0).contains(&u)).then_some((t, u))
}

/// The point of segment a->b nearest to p, as (parameter t in [0, 1], point); t = 0 for a
/// segment of zero length.
pub fn nearest_on_segment(p: P2, a: P2, b: P2) -> (f64, P2) {
    let ab = sub(b, a);
    let l2 = dot(ab, ab);
    let t = if l2 > 0.0 { (dot(sub(p, a), ab) / l2).clamp(0.0, 1.0) } else { 0.0 };
    (t, add(a, scale(ab, t)))
}

/// Distance from point p to segment a->b.
pub fn point_segment_distance(p: P2, a: P2, b: P2) -> f64 {
    dist(p, nearest_on_segment(p, a, b).1)
}

/// Signed area of a closed polygon (shoelace; positive counter-clockwise).
pub fn polygon_area(points: &[P2]) -> f64 {
    let n = points.len();
    (0..n).map(|i| cross(points[i], points[(i + 1) % n])).sum::<f64>() * 0.5
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_round_trip() {
        let pose = Pose { origin: [3.0, -2.0], yaw: 0.7 };
        let p = [1.5, 4.0];
        let q = pose.to_ship(pose.to_global(p));
        assert!(dist(p, q) < 1e-12);
    }

    #[test]
    fn crossing_segments_and_half_open_ends() {
        let (t, s) = segment_intersection([0.0, 0.0], [2.0, 0.0], [1.0, -1.0], [1.0, 1.0]).unwrap();
        assert!((t - 0.5).abs() < 1e-15 && (s - 0.5).abs() < 1e-15);
        // Through the end point of q: counted on the next segment, not this one.
        assert!(segment_intersection([0.0, 0.0], [2.0, 0.0], [1.0, -1.0], [1.0, 0.0]).is_none());
        assert!(segment_intersection([0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 1.0]).is_some());
    }

    #[test]
    fn unit_square_area() {
        assert_eq!(polygon_area(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]), 1.0);
    }
}
