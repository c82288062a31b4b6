//! The hull waterline as the reduced mode uses it: a closed counter-clockwise polygon in ship
//! axes (origin at the centre of gravity's plan position), with per segment the 3-D outward
//! normal of the hull surface it cuts (its flare angle phi from the horizontal, seed 000
//! Fig. 2.4), and a uniform grid over the segments so that the ice-edge crossings of a step
//! cost O(edge segments near the hull) instead of O(edge x hull).

use super::geometry::{cross, dist, segment_intersection, sub, P2};
use crate::hull::waterline::{flare_angle_of, Waterline};

/// One waterline segment i -> i+1.
#[derive(Debug, Clone, Copy)]
pub struct HullSegment {
    pub a: P2,
    pub b: P2,
    /// Unit horizontal part of the outward surface normal.
    pub normal_h: P2,
    /// Flare angle phi of the surface, rad (90 deg = vertical side).
    pub flare: f64,
}

pub struct HullLine {
    pub segments: Vec<HullSegment>,
    pub lo: P2,
    pub hi: P2,
    perimeter: f64,
    cell: f64,
    nx: usize,
    ny: usize,
    cells: Vec<Vec<u32>>,
}

/// A crossing of an ice-edge segment with the hull line: `t` along the edge segment, hull
/// segment `segment` at parameter `s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    pub t: f64,
    pub segment: usize,
    pub s: f64,
}

impl HullLine {
    /// From a waterline in hull-mesh axes, shifted by `-origin` (the centre of gravity in plan).
    pub fn new(waterline: &Waterline, origin: P2) -> HullLine {
        let n = waterline.nodes.len();
        let at = |i: usize| {
            let p = waterline.nodes[i % n].position;
            [p[0] - origin[0], p[1] - origin[1]]
        };
        let segments: Vec<HullSegment> = (0..n)
            .map(|i| {
                let nrm = waterline.segment_normals[i];
                let h = nrm[0].hypot(nrm[1]);
                let (a, b) = (at(i), at(i + 1));
                // A horizontal face (h = 0) cannot be cut by the waterplane; fall back to the
                // segment's right normal, which is outward for a counter-clockwise polygon.
                let normal_h = if h > 1e-12 {
                    [nrm[0] / h, nrm[1] / h]
                } else {
                    let d = sub(b, a);
                    let l = d[0].hypot(d[1]).max(1e-300);
                    [d[1] / l, -d[0] / l]
                };
                HullSegment { a, b, normal_h, flare: flare_angle_of(nrm) }
            })
            .collect();
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for s in &segments {
            for k in 0..2 {
                lo[k] = lo[k].min(s.a[k]);
                hi[k] = hi[k].max(s.a[k]);
            }
        }
        let cell = ((hi[0] - lo[0]).max(hi[1] - lo[1]) / 64.0).max(0.5);
        let nx = ((hi[0] - lo[0]) / cell).floor() as usize + 1;
        let ny = ((hi[1] - lo[1]) / cell).floor() as usize + 1;
        let perimeter = segments.iter().map(|s| dist(s.a, s.b)).sum();
        let mut line = HullLine { segments, lo, hi, perimeter, cell, nx, ny, cells: vec![Vec::new(); nx * ny] };
        let ranges: Vec<_> = line.segments.iter().map(|s| line.cell_range(s.a, s.b)).collect();
        for (i, &(i0, j0, i1, j1)) in ranges.iter().enumerate() {
            for j in j0..=j1 {
                for ii in i0..=i1 {
                    line.cells[j * nx + ii].push(i as u32);
                }
            }
        }
        line
    }

    fn cell_range(&self, a: P2, b: P2) -> (usize, usize, usize, usize) {
        // floor for the non-negative values kept by max(0): the cast truncates (no libm call).
        let inv = 1.0 / self.cell;
        let idx = |v: f64, lo: f64, n: usize| (((v - lo) * inv).max(0.0) as usize).min(n - 1);
        (
            idx(a[0].min(b[0]), self.lo[0], self.nx),
            idx(a[1].min(b[1]), self.lo[1], self.ny),
            idx(a[0].max(b[0]), self.lo[0], self.nx),
            idx(a[1].max(b[1]), self.lo[1], self.ny),
        )
    }

    /// True when segment a->b (ship axes) may touch the hull's bounding box.
    pub fn near(&self, a: P2, b: P2) -> bool {
        a[0].max(b[0]) >= self.lo[0] && a[0].min(b[0]) <= self.hi[0] && a[1].max(b[1]) >= self.lo[1] && a[1].min(b[1]) <= self.hi[1]
    }

    /// Crossings of the ice-edge segment a->b (ship axes) with the hull line, sorted along a->b.
    pub fn crossings(&self, a: P2, b: P2, out: &mut Vec<Crossing>) {
        out.clear();
        if !self.near(a, b) {
            return;
        }
        let (i0, j0, i1, j1) = self.cell_range(a, b);
        for j in j0..=j1 {
            for i in i0..=i1 {
                for &k in &self.cells[j * self.nx + i] {
                    let k = k as usize;
                    // A hull segment listed in several of these cells is tested once (a
                    // segment crosses a->b at most once; `out` holds a few entries).
                    if out.iter().any(|c| c.segment == k) {
                        continue;
                    }
                    let s = &self.segments[k];
                    if let Some((t, u)) = segment_intersection(a, b, s.a, s.b) {
                        out.push(Crossing { t, segment: k, s: u });
                    }
                }
            }
        }
        out.sort_by(|x, y| x.t.total_cmp(&y.t).then(x.segment.cmp(&y.segment)));
    }

    /// Point-in-polygon by the crossing rule (ship axes).
    pub fn contains(&self, p: P2) -> bool {
        if p[0] < self.lo[0] || p[0] > self.hi[0] || p[1] < self.lo[1] || p[1] > self.hi[1] {
            return false;
        }
        let mut inside = false;
        for s in &self.segments {
            if (s.a[1] > p[1]) != (s.b[1] > p[1]) {
                let x = s.a[0] + (p[1] - s.a[1]) * (s.b[0] - s.a[0]) / (s.b[1] - s.a[1]);
                if p[0] < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// The point at parameter s of segment k.
    pub fn point(&self, k: usize, s: f64) -> P2 {
        let g = &self.segments[k];
        [g.a[0] + s * (g.b[0] - g.a[0]), g.a[1] + s * (g.b[1] - g.a[1])]
    }

    /// Signed area (positive: counter-clockwise), m^2.
    pub fn area(&self) -> f64 {
        self.segments.iter().map(|s| cross(s.a, s.b)).sum::<f64>() * 0.5
    }

    pub fn perimeter(&self) -> f64 {
        self.perimeter
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hull::waterline::{Waterline, WaterlineNode};

    /// A 10 x 4 box waterline with vertical sides, centred on the origin.
    pub(crate) fn box_line() -> HullLine {
        let pos = [[-5.0, -2.0], [5.0, -2.0], [5.0, 2.0], [-5.0, 2.0]];
        let normals = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]];
        let nodes = pos
            .iter()
            .map(|&p| WaterlineNode { position: p, normal: [0.0, 0.0, 1.0], tangent: [1.0, 0.0], flare_angle: 0.0, waterline_angle: 0.0 })
            .collect();
        HullLine::new(&Waterline { z: 0.0, nodes, segment_normals: normals.to_vec() }, [0.0, 0.0])
    }

    #[test]
    fn box_contains_and_crossings() {
        let h = box_line();
        assert_eq!(h.area(), 40.0);
        assert!(h.contains([4.9, 1.9]) && !h.contains([5.1, 0.0]) && !h.contains([0.0, -2.1]));
        let mut c = Vec::new();
        h.crossings([-10.0, 0.0], [10.0, 0.0], &mut c);
        assert_eq!(c.len(), 2);
        assert!((c[0].t - 0.25).abs() < 1e-12 && c[0].segment == 3);
        assert!((c[1].t - 0.75).abs() < 1e-12 && c[1].segment == 1);
        assert!((h.segments[1].flare - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }
}
