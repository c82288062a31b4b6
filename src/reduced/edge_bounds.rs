//! Bounding boxes over runs of `CHUNK` segments of each ice-edge polyline, so that the contact
//! search (its list of the segments near the hull, `near_hull`) skips the far parts of a long
//! edge (the channel sides left behind the ship grow with the distance run) without visiting
//! their nodes. Kept by the simulation and refreshed for a polyline whenever its nodes change
//! (a crack, or crushed ice cleared).

use super::edge::IceEdge;
use super::geometry::P2;

/// Segments per box.
pub const CHUNK: usize = 32;

/// [x_min, x_max, y_min, y_max] of a run of segments.
pub type Box2 = [f64; 4];

#[derive(Debug, Clone, PartialEq, Default)]
pub struct EdgeBounds {
    /// Per polyline: its node count when the boxes were made, and the boxes.
    polylines: Vec<(usize, Vec<Box2>)>,
}

fn chunks(q: &[P2]) -> usize {
    q.len().saturating_sub(1).div_ceil(CHUNK)
}

/// Box of chunk c: nodes c CHUNK ..= (c + 1) CHUNK (or the last node).
fn chunk_box(q: &[P2], c: usize) -> Box2 {
    let nodes = &q[c * CHUNK..=((c + 1) * CHUNK).min(q.len() - 1)];
    nodes.iter().fold([f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY], |b, p| {
        [b[0].min(p[0]), b[1].max(p[0]), b[2].min(p[1]), b[3].max(p[1])]
    })
}

fn boxes(q: &[P2]) -> Vec<Box2> {
    (0..chunks(q)).map(|c| chunk_box(q, c)).collect()
}

impl EdgeBounds {
    pub fn new(edge: &IceEdge) -> EdgeBounds {
        EdgeBounds { polylines: edge.polylines.iter().map(|q| (q.len(), boxes(q))).collect() }
    }

    /// Recomputes the boxes of polyline `k` after its nodes `changed` (non-empty) changed, the
    /// others keeping their places: only the chunks holding changed nodes. A crack shifts the
    /// nodes after it, so it passes the whole rest of the polyline; crushed ice cleared moves a
    /// few nodes in place, and the boxes of a long edge elsewhere are not redone.
    pub fn refresh(&mut self, edge: &IceEdge, k: usize, changed: std::ops::Range<usize>) {
        let q = &edge.polylines[k];
        let (nodes, boxes) = &mut self.polylines[k];
        *nodes = q.len();
        boxes.resize(chunks(q), [0.0; 4]);
        // Node i ends chunk (i - 1) / CHUNK and starts chunk i / CHUNK.
        let first = changed.start.saturating_sub(1) / CHUNK;
        let end = ((changed.end - 1) / CHUNK + 1).min(boxes.len());
        for (c, b) in boxes.iter_mut().enumerate().take(end).skip(first) {
            *b = chunk_box(q, c);
        }
    }

    /// The segment ranges j0..j1 (segment j joins nodes j and j + 1) of polyline `q` = number
    /// `k` whose box meets `region` ([x_min, x_max, y_min, y_max]), in order. A polyline whose
    /// node count no longer matches its boxes is returned whole.
    pub fn near_segments(&self, k: usize, q: &[P2], region: Box2) -> Vec<std::ops::Range<usize>> {
        let segments = q.len().saturating_sub(1);
        match self.polylines.get(k) {
            Some((n, b)) if *n == q.len() => b
                .iter()
                .enumerate()
                .filter(|(_, b)| b[1] >= region[0] && b[0] <= region[1] && b[3] >= region[2] && b[2] <= region[3])
                .map(|(c, _)| c * CHUNK..((c + 1) * CHUNK).min(segments))
                .collect(),
            _ => vec![0..segments],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 100-node straight edge along x from 0 to 99 m: only the chunks that meet the region
    /// are returned, and together they hold every segment that meets it.
    #[test]
    fn only_chunks_near_the_square() {
        let edge = IceEdge { polylines: vec![(0..100).map(|i| [i as f64, 0.0]).collect()], spacing: 1.0 };
        let b = EdgeBounds::new(&edge);
        let q = &edge.polylines[0];
        assert_eq!(b.near_segments(0, q, [38.0, 42.0, -1.5, 2.5]), vec![32..64]);
        assert_eq!(b.near_segments(0, q, [63.5, 64.5, -0.5, 0.5]), vec![32..64, 64..96]);
        assert_eq!(b.near_segments(0, q, [98.4, 98.6, -0.1, 0.1]), vec![96..99]);
        assert!(b.near_segments(0, q, [38.0, 42.0, 3.0, 7.0]).is_empty());
        // A changed node count is returned whole.
        let mut longer = q.clone();
        longer.push([100.0, 0.0]);
        assert_eq!(b.near_segments(0, &longer, [38.0, 42.0, 3.0, 7.0]), vec![0..100]);
    }

    /// Refreshing the changed nodes gives the boxes made anew: nodes moved in place (one at a
    /// chunk's end, shared with the next chunk), and a tail replaced by a shorter one.
    #[test]
    fn refresh_of_changed_nodes_equals_new_boxes() {
        let mut edge = IceEdge { polylines: vec![(0..100).map(|i| [i as f64, 0.0]).collect()], spacing: 1.0 };
        let mut b = EdgeBounds::new(&edge);
        edge.polylines[0][64][1] = 3.0;
        edge.polylines[0][65][1] = -2.0;
        b.refresh(&edge, 0, 64..66);
        assert_eq!(b, EdgeBounds::new(&edge));
        let q = &mut edge.polylines[0];
        q.truncate(40);
        q.extend((0..10).map(|i| [40.0 + i as f64, 5.0]));
        b.refresh(&edge, 0, 40..50);
        assert_eq!(b, EdgeBounds::new(&edge));
    }
}
