//! Water as a buoyancy foundation (a stated deviation from seed 002, which couples the ice
//! to ALE water and air by penalty; see docs/fe-model.md).
//!
//! Buoyancy: each live element carries rho_w g V_sub upward, V_sub = V * phi with the
//! submerged fraction phi = clamp((z_w - z_min)/(z_max - z_min), 0, 1) over the element's
//! vertical extent, shared equally by its 8 nodes. phi is exact for a level brick and
//! saturates for a fully submerged one (a broken piece pushed under the hull feels
//! rho_w g V, not a growing spring); for small deflections of a floating plate it gives the
//! Winkler foundation k = rho_w g.
//!
//! Drag: pressure drag on the submerged exterior faces, f = -1/2 rho_w C_d A |v_n| v_n n,
//! with v_n the normal velocity of the face centre; C_d = `water.drag_coefficient`
//! (1.0 default: flat plate normal to the flow, Hoerner 1965, order of magnitude).
//! A node left without faces (all its bricks eroded: crushed ice) is dragged as a sphere of
//! its lumped volume V: f = -1/2 rho_w C_d (pi r^2) |v| v, r = (3 V / (4 pi))^(1/3), while it
//! is under water, with the same C_d (an irregular fragment rather than a smooth sphere, whose
//! C_d would be 0.47, Hoerner 1965). Without it such a node keeps any speed it was given.

use crate::fe::hex8::{self, Vec3};
use crate::fe::mesh::Face;

#[derive(Debug, Clone, Copy)]
pub struct Water {
    pub density: f64,
    pub level: f64,
    pub gravity: f64,
    pub drag_coefficient: f64,
}

impl Water {
    /// Upward buoyant force per node of an element (1/8 of rho_w g V_sub).
    #[inline(always)]
    pub fn nodal_buoyancy(&self, x: &[Vec3; 8], volume: f64) -> f64 {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in x {
            (lo, hi) = (lo.min(p[2]), hi.max(p[2]));
        }
        let phi = ((self.level - lo) / (hi - lo).max(1e-12)).clamp(0.0, 1.0);
        0.125 * self.density * self.gravity * volume * phi
    }

    /// The drag on one exterior face (outward node order), the force on each of its 4 nodes;
    /// None above the water or for a face with no area.
    pub fn face_drag(&self, face: &Face, x: &[Vec3], v: &[Vec3]) -> Option<Vec3> {
        if self.drag_coefficient == 0.0 {
            return None;
        }
        let n = face.nodes.map(|i| i as usize);
        let centre_z = 0.25 * n.iter().map(|&i| x[i][2]).sum::<f64>();
        if centre_z >= self.level {
            return None;
        }
        let area_vec = face.area_vector(x);
        let area = hex8::dot(area_vec, area_vec).sqrt();
        if area == 0.0 {
            return None;
        }
        let normal = area_vec.map(|a| a / area);
        let vc = n.iter().fold([0.0; 3], |acc, &i| hex8::add(acc, v[i])).map(|a| 0.25 * a);
        let vn = hex8::dot(vc, normal);
        let magnitude = -0.5 * self.density * self.drag_coefficient * area * vn.abs() * vn;
        Some(normal.map(|c| 0.25 * magnitude * c))
    }

    /// The drag on a node without faces (module header), None above the water.
    pub fn node_drag(&self, x: Vec3, v: Vec3, volume: f64) -> Option<Vec3> {
        if self.drag_coefficient == 0.0 || x[2] >= self.level {
            return None;
        }
        let radius = (3.0 * volume / (4.0 * std::f64::consts::PI)).cbrt();
        let k = 0.5 * self.density * self.drag_coefficient * std::f64::consts::PI * radius * radius;
        let speed = hex8::dot(v, v).sqrt();
        Some(v.map(|c| -k * speed * c))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brick(z0: f64, h: f64) -> [Vec3; 8] {
        std::array::from_fn(|k| {
            let (x, y) = ([0., 1., 1., 0.][k % 4], [0., 0., 1., 1.][k % 4]);
            [x, y, z0 + if k >= 4 { h } else { 0.0 }]
        })
    }

    #[test]
    fn buoyancy_saturates_and_is_linear_across_the_surface() {
        let w = Water { density: 1000.0, level: 0.0, gravity: 10.0, drag_coefficient: 0.0 };
        // fully submerged: rho g V, independent of depth
        assert_eq!(8.0 * w.nodal_buoyancy(&brick(-5.0, 1.0), 1.0), 1.0e4);
        assert_eq!(8.0 * w.nodal_buoyancy(&brick(-50.0, 1.0), 1.0), 1.0e4);
        // half submerged
        assert_eq!(8.0 * w.nodal_buoyancy(&brick(-0.5, 1.0), 1.0), 5.0e3);
        assert_eq!(w.nodal_buoyancy(&brick(0.1, 1.0), 1.0), 0.0);
    }
}
