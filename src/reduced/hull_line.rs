//! The hull waterline as the reduced mode uses it: a closed counter-clockwise polygon in ship
//! axes (origin at the centre of gravity's plan position), with per segment the 3-D outward
//! normal of the hull surface it cuts (its flare angle phi from the horizontal, seed 000
//! Fig. 2.4), and a uniform grid over the segments so that the ice-edge crossings of a step
//! cost O(edge segments near the hull) instead of O(edge x hull).

use super::geometry::{cross, dist, segment_intersection, sub, P2};
use crate::hull::waterline::{flare_angle_of, Waterline};

/// Most grid cells along the hull's length or breadth (bounds the grid of a finely resampled
/// waterline).
const MAX_CELLS_ALONG: f64 = 1024.0;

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
    /// The hull segments under each grid cell (row-major, x fastest): those of cell c are
    /// `cell_segments[cell_start[c]..cell_start[c + 1]]`, so a run of cells in a row is one slice.
    cell_start: Vec<u32>,
    cell_segments: Vec<u32>,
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
        let perimeter: f64 = segments.iter().map(|s| dist(s.a, s.b)).sum();
        // Cells of the mean segment length: an occupied cell holds one or two hull segments,
        // and the cells that hold any hug the line (`may_cross` keeps few far edge segments).
        let cell = (perimeter / n as f64).max((hi[0] - lo[0]).max(hi[1] - lo[1]) / MAX_CELLS_ALONG);
        let nx = ((hi[0] - lo[0]) / cell).floor() as usize + 1;
        let ny = ((hi[1] - lo[1]) / cell).floor() as usize + 1;
        let mut line = HullLine { segments, lo, hi, perimeter, cell, nx, ny, cell_start: Vec::new(), cell_segments: Vec::new() };
        line.fill_cells();
        line
    }

    /// Lists each hull segment under every cell its box covers (`cell_start`, `cell_segments`).
    fn fill_cells(&mut self) {
        let ranges: Vec<_> = self.segments.iter().map(|s| self.cell_range(s.a, s.b)).collect();
        let mut count = vec![0u32; self.nx * self.ny + 1];
        for &(i0, j0, i1, j1) in &ranges {
            for j in j0..=j1 {
                count[j * self.nx + i0..=j * self.nx + i1].iter_mut().for_each(|c| *c += 1);
            }
        }
        // Exclusive prefix sum: count[c] becomes the start of cell c.
        let mut start = 0;
        for c in count.iter_mut() {
            (*c, start) = (start, start + *c);
        }
        let mut next = count.clone();
        self.cell_segments = vec![0; start as usize];
        for (k, &(i0, j0, i1, j1)) in ranges.iter().enumerate() {
            for j in j0..=j1 {
                for slot in &mut next[j * self.nx + i0..=j * self.nx + i1] {
                    self.cell_segments[*slot as usize] = k as u32;
                    *slot += 1;
                }
            }
        }
        self.cell_start = count;
    }

    /// The hull segments under cells i0..=i1 of row j (a segment over several is repeated).
    fn row_segments(&self, j: usize, i0: usize, i1: usize) -> &[u32] {
        let row = j * self.nx;
        &self.cell_segments[self.cell_start[row + i0] as usize..self.cell_start[row + i1 + 1] as usize]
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

    /// Whether some segment within `margin` of a->b (ship axes) may cross the hull line: its
    /// box grown by `margin` meets the hull's box and a grid cell that holds a hull segment.
    /// When not, `crossings` finds nothing on any such segment (it only tests the hull
    /// segments of the cells under its box).
    pub fn may_cross(&self, a: P2, b: P2, margin: f64) -> bool {
        let lo = [a[0].min(b[0]) - margin, a[1].min(b[1]) - margin];
        let hi = [a[0].max(b[0]) + margin, a[1].max(b[1]) + margin];
        if !self.near(lo, hi) {
            return false;
        }
        let (i0, j0, i1, j1) = self.cell_range(lo, hi);
        (j0..=j1).any(|j| !self.row_segments(j, i0, i1).is_empty())
    }

    /// Crossings of the ice-edge segment a->b (ship axes) with the hull line, sorted along a->b.
    pub fn crossings(&self, a: P2, b: P2, out: &mut Vec<Crossing>) {
        out.clear();
        if !self.near(a, b) {
            return;
        }
        let (i0, j0, i1, j1) = self.cell_range(a, b);
        for j in j0..=j1 {
            for &k in self.row_segments(j, i0, i1) {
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
pub(crate) mod tests {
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
