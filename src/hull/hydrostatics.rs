//! Hydrostatics of a closed surface floating upright at z = draught (axes: `hull` module header).
//!
//! # Method
//! Every triangle is clipped against the plane z = T (T = `draught`, the z coordinate of the
//! waterplane in mesh axes; it equals the draught when the keel is at z = 0). A vertex with
//! z < T is wet, z >= T dry (the same rule as `waterline`). The wet part of a triangle is a
//! polygon of 3 or 4 corners; where its boundary leaves the triangle along the plane it adds an
//! edge to the waterplane polygon ("lid", outward normal +z, counter-clockwise seen from above).
//! Wet pieces plus lid form a closed surface S, and the divergence theorem gives, exactly for a
//! faceted mesh, with the fields chosen to vanish on the lid (z = T):
//!   V       = int_S (z - T) n_z dS,            F = (0, 0, z - T)
//!   V x_b   = int_S x (z - T) n_z dS,          F = (0, 0, x (z - T))     (same for y)
//!   V z_b   = int_S (z^2 - T^2)/2 n_z dS,      F = (0, 0, (z^2 - T^2)/2)
//! The integrands are at most quadratic, so the three-edge-midpoint rule on each flat piece is
//! exact. The waterplane moments come from the lid edges by Green's theorem (polygon moment
//! formulas: A = 1/2 sum (x_i y_j - x_j y_i), ... ); the lid edges need not be chained, so
//! several waterplane loops (multi-hulls, moonpools) are handled.
//!
//! # Results
//! I_T = int (y - y_f)^2 dA and I_L = int (x - x_f)^2 dA are about the axes through the centre of
//! flotation (x_f, y_f); BM = I / V; KB = z_b - z_keel with z_keel = the lowest z of the mesh;
//! GM = KB + BM - KG. Quantities with a zero denominator (no volume or no waterplane) are NaN.
//!
//! # Restoring matrix
//! `restoring_matrix(kg, reference)` is the 6x6 linear hydrostatic + gravity restoring matrix C
//! (F = -C r, r = (surge, sway, heave, roll, pitch, yaw), moments about `reference`) for the
//! hull floating freely in equilibrium at this waterline: mass m = rho V and centre of gravity
//! G = (x_b, y_b, z_keel + kg), i.e. vertically above the centre of buoyancy. With
//! x' = x - x_ref, y' = y - y_ref (Newman 1977, Marine Hydrodynamics, 6.16; WAMIT manual 3.1):
//!   C33 = rho g A_wp
//!   C34 = C43 =  rho g A_wp y_f'
//!   C35 = C53 = -rho g A_wp x_f'   (x forward, pitch positive bow down: a waterplane forward of
//!                                   the reference sinks the bow when heaving down)
//!   C44 = rho g (int y'^2 dA + V (z_b - z_g)) = rho g V GM_T + rho g A_wp y_f'^2
//!   C55 = rho g (int x'^2 dA + V (z_b - z_g)) = rho g V GM_L + rho g A_wp x_f'^2
//!   C45 = C54 = -rho g int x' y' dA
//!   C46 = -rho g V x_b' + m g x_g' = 0 and C56 = 0 (G above B); all other terms 0.
//! The height of the reference point does not enter. About the centre of flotation
//! (`reference = [x_f, y_f, anything]`) C35 = 0, C44 = rho g V GM_T and C55 = rho g V GM_L.

use super::surface::{add, cross, norm, scale, sub, TriSurface};
use super::waterline::edge_cut;

/// Hydrostatic particulars at one waterline (module header). Lengths in m, mass in kg.
#[derive(Debug, Clone, PartialEq)]
pub struct Hydrostatics {
    /// z of the waterplane in mesh axes.
    pub draught: f64,
    pub water_density: f64,
    pub gravity: f64,
    /// Lowest z of the mesh (the keel for the module's conventions: 0).
    pub keel_z: f64,
    /// Displaced volume V.
    pub volume: f64,
    /// rho V.
    pub displacement_mass: f64,
    /// (x_b, y_b, z_b) in mesh axes.
    pub centre_of_buoyancy: [f64; 3],
    /// z_b - keel_z.
    pub kb: f64,
    /// Area of the wet part of the hull surface.
    pub wetted_area: f64,
    pub waterplane_area: f64,
    /// (x_f, y_f): centroid of the waterplane.
    pub centre_of_flotation: [f64; 2],
    /// Extent of the waterplane in x and in y.
    pub waterline_length: f64,
    pub waterline_breadth: f64,
    /// int (y - y_f)^2 dA (transverse second moment, about the longitudinal axis through F).
    pub i_t: f64,
    /// int (x - x_f)^2 dA (longitudinal second moment, about the transverse axis through F).
    pub i_l: f64,
    /// int (x - x_f)(y - y_f) dA.
    pub i_tl: f64,
    pub bm_t: f64,
    pub bm_l: f64,
    /// KB + BM_T, KB + BM_L (heights of the metacentres above the keel).
    pub km_t: f64,
    pub km_l: f64,
}

impl Hydrostatics {
    /// Transverse metacentric height for a centre of gravity `kg` above the keel.
    pub fn gm_t(&self, kg: f64) -> f64 {
        self.km_t - kg
    }

    /// Longitudinal metacentric height for a centre of gravity `kg` above the keel.
    pub fn gm_l(&self, kg: f64) -> f64 {
        self.km_l - kg
    }

    /// Block coefficient V / (L_wl B_wl T) with T = draught - keel_z.
    pub fn block_coefficient(&self) -> f64 {
        self.volume / (self.waterline_length * self.waterline_breadth * (self.draught - self.keel_z))
    }

    /// 6x6 restoring matrix about `reference` (module header), centre of gravity `kg` above the
    /// keel on the vertical through the centre of buoyancy. Entries in N/m, N, N m/rad.
    pub fn restoring_matrix(&self, kg: f64, reference: [f64; 3]) -> [[f64; 6]; 6] {
        let rg = self.water_density * self.gravity;
        let a = self.waterplane_area;
        let xf = self.centre_of_flotation[0] - reference[0];
        let yf = self.centre_of_flotation[1] - reference[1];
        let mut c = [[0.0; 6]; 6];
        if a > 0.0 {
            c[2][2] = rg * a;
            c[2][3] = rg * a * yf;
            c[3][2] = c[2][3];
            c[2][4] = -rg * a * xf;
            c[4][2] = c[2][4];
            c[3][4] = -rg * (self.i_tl + a * xf * yf);
            c[4][3] = c[3][4];
        }
        let v = self.volume;
        let ay2 = if a > 0.0 { a * yf * yf } else { 0.0 };
        let ax2 = if a > 0.0 { a * xf * xf } else { 0.0 };
        let zb_minus_zg = if v > 0.0 { self.kb - kg } else { 0.0 };
        let it = if a > 0.0 { self.i_t } else { 0.0 };
        let il = if a > 0.0 { self.i_l } else { 0.0 };
        c[3][3] = rg * (it + ay2 + v * zb_minus_zg);
        c[4][4] = rg * (il + ax2 + v * zb_minus_zg);
        c
    }
}

/// Accumulated integrals (coordinates relative to `origin` in x and y).
#[derive(Default)]
struct Sums {
    vol: f64,
    mx: f64,
    my: f64,
    mz: f64,
    wet: f64,
    a: f64,
    sx: f64,
    sy: f64,
    sxx: f64,
    syy: f64,
    sxy: f64,
    xmin: f64,
    xmax: f64,
    ymin: f64,
    ymax: f64,
}

impl Sums {
    fn wet_triangle(&mut self, p: [[f64; 3]; 3], t: f64) {
        let n = scale(cross(sub(p[1], p[0]), sub(p[2], p[0])), 0.5);
        let nz = n[2];
        let m = [scale(add(p[0], p[1]), 0.5), scale(add(p[1], p[2]), 0.5), scale(add(p[2], p[0]), 0.5)];
        let zc = (p[0][2] + p[1][2] + p[2][2]) / 3.0;
        self.vol += nz * (zc - t);
        let (mut fx, mut fy, mut fz) = (0.0, 0.0, 0.0);
        for q in &m {
            fx += q[0] * (q[2] - t);
            fy += q[1] * (q[2] - t);
            fz += 0.5 * (q[2] * q[2] - t * t);
        }
        self.mx += nz * fx / 3.0;
        self.my += nz * fy / 3.0;
        self.mz += nz * fz / 3.0;
        self.wet += norm(n);
    }

    /// A lid edge p -> q (counter-clockwise seen from above).
    fn lid_edge(&mut self, p: [f64; 3], q: [f64; 3]) {
        let (x0, y0, x1, y1) = (p[0], p[1], q[0], q[1]);
        let c = x0 * y1 - x1 * y0;
        self.a += 0.5 * c;
        self.sx += c * (x0 + x1) / 6.0;
        self.sy += c * (y0 + y1) / 6.0;
        self.sxx += c * (x0 * x0 + x0 * x1 + x1 * x1) / 12.0;
        self.syy += c * (y0 * y0 + y0 * y1 + y1 * y1) / 12.0;
        self.sxy += c * (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0) / 24.0;
        for r in [p, q] {
            self.xmin = self.xmin.min(r[0]);
            self.xmax = self.xmax.max(r[0]);
            self.ymin = self.ymin.min(r[1]);
            self.ymax = self.ymax.max(r[1]);
        }
    }
}

/// Hydrostatics of `surface` floating upright with its waterplane at z = `draught` (module
/// header). A waterplane below the keel gives zero volume; one above the deck gives zero
/// waterplane area; the quantities that then divide by zero are NaN.
pub fn hydrostatics(surface: &TriSurface, draught: f64, water_density: f64, gravity: f64) -> Hydrostatics {
    let (lo, hi) = surface.bounds();
    let origin = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.0];
    let t = draught;
    let mut s = Sums {
        xmin: f64::INFINITY,
        xmax: f64::NEG_INFINITY,
        ymin: f64::INFINITY,
        ymax: f64::NEG_INFINITY,
        ..Default::default()
    };
    let verts = surface.vertices();
    let local = |i: u32| sub(verts[i as usize], origin);
    for tri in surface.triangles() {
        let p = tri.map(local);
        let wet = p.map(|q| q[2] < t);
        let nwet = wet.iter().filter(|&&w| w).count();
        if nwet == 0 {
            continue;
        }
        if nwet == 3 {
            s.wet_triangle(p, t);
            continue;
        }
        // Clip: walk the edges in orientation order.
        let mut poly: Vec<[f64; 3]> = Vec::with_capacity(4);
        let mut p_in = None;
        let mut p_out = None;
        for k in 0..3 {
            let k1 = (k + 1) % 3;
            if wet[k] {
                poly.push(p[k]);
            }
            if wet[k] != wet[k1] {
                let (q, _) = edge_cut(verts, tri[k], tri[k1], t);
                let q = sub(q, origin);
                poly.push(q);
                if wet[k] {
                    p_out = Some(q);
                } else {
                    p_in = Some(q);
                }
            }
        }
        for k in 1..poly.len().saturating_sub(1) {
            s.wet_triangle([poly[0], poly[k], poly[k + 1]], t);
        }
        if let (Some(a), Some(b)) = (p_in, p_out) {
            s.lid_edge(a, b);
        }
    }
    let nan = f64::NAN;
    let v = s.vol;
    let (xb, yb, zb) = if v > 0.0 { (s.mx / v + origin[0], s.my / v + origin[1], s.mz / v) } else { (nan, nan, nan) };
    let a = s.a;
    let (xf_l, yf_l) = if a > 0.0 { (s.sx / a, s.sy / a) } else { (nan, nan) };
    let (i_t, i_l, i_tl) = if a > 0.0 {
        (s.syy - a * yf_l * yf_l, s.sxx - a * xf_l * xf_l, s.sxy - a * xf_l * yf_l)
    } else {
        (0.0, 0.0, 0.0)
    };
    let (bm_t, bm_l) = if v > 0.0 { (i_t / v, i_l / v) } else { (nan, nan) };
    let kb = zb - lo[2];
    Hydrostatics {
        draught,
        water_density,
        gravity,
        keel_z: lo[2],
        volume: v,
        displacement_mass: water_density * v,
        centre_of_buoyancy: [xb, yb, zb],
        kb,
        wetted_area: s.wet,
        waterplane_area: a,
        centre_of_flotation: [xf_l + origin[0], yf_l + origin[1]],
        waterline_length: if a > 0.0 { s.xmax - s.xmin } else { 0.0 },
        waterline_breadth: if a > 0.0 { s.ymax - s.ymin } else { 0.0 },
        i_t,
        i_l,
        i_tl,
        bm_t,
        bm_l,
        km_t: kb + bm_t,
        km_l: kb + bm_l,
    }
}

/// Volume below z = t of raw (unchecked, closed) mesh data; used by the generator's Cb loop.
pub(crate) fn volume_below(vertices: &[[f64; 3]], triangles: &[[u32; 3]], t: f64) -> f64 {
    let mut s = Sums::default();
    for tri in triangles {
        let p = tri.map(|i| vertices[i as usize]);
        let wet = p.map(|q| q[2] < t);
        let nwet = wet.iter().filter(|&&w| w).count();
        if nwet == 0 {
            continue;
        }
        if nwet == 3 {
            s.wet_triangle(p, t);
            continue;
        }
        let mut poly: Vec<[f64; 3]> = Vec::with_capacity(4);
        for k in 0..3 {
            let k1 = (k + 1) % 3;
            if wet[k] {
                poly.push(p[k]);
            }
            if wet[k] != wet[k1] {
                poly.push(edge_cut(vertices, tri[k], tri[k1], t).0);
            }
        }
        for k in 1..poly.len().saturating_sub(1) {
            s.wet_triangle([poly[0], poly[k], poly[k + 1]], t);
        }
    }
    s.vol
}
