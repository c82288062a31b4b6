//! Hydrostatics of closed meshes against closed-form references (issue 3; `shipice::hull`).
//!
//! References and tolerances:
//! - Box barge L x B x D at draught T (subdivided faces, the waterplane both between and on a row
//!   of vertices): V = L B T, KB = T/2, x_b = x_f = L/2, A_wp = L B, I_T = L B^3/12,
//!   I_L = B L^3/12, BM_T = B^2/(12 T), BM_L = L^2/(12 T), C33 = rho g L B, C35 = -rho g A x_f
//!   about the origin, C44 = rho g V GM_T, C55 = rho g V GM_L about the centre of flotation.
//!   Exact for a faceted box: relative tolerance 1e-9.
//! - Horizontal circular cylinder, axis along x at z = R (keel at z = 0), N = 256 facets around
//!   with vertices on the waterline, at half draught T = R. Continuous references: V = pi R^2 L/2,
//!   KB = R - 4R/(3 pi) (semicircle centroid), A_wp = 2 R L, BM_T = (2R)^3 L/12 / V. Faceting error
//!   of the inscribed 256-gon: area 1 - sin(b)/b = 1.0e-4 (b = 2 pi/N), centroid
//!   1 - (b/4) cot(b/4) = 5.0e-5, so tolerance 2e-4 relative. The same quantities for the faceted
//!   half 256-gon in closed form (V = (N/4) R^2 sin(b) L, centroid depth (2R/(3M)) cot(pi/(2M)),
//!   M = N/2) to 1e-10.
//! - The same cylinder at T = R/2, the plane cutting facets mid-way: circular segment of depth h,
//!   A = R^2 acos(1 - h/R) - (R - h) c, c = sqrt(2 R h - h^2), centroid 2c^3/(3A) below the axis,
//!   A_wp = 2 c L, I_T = (2c)^3 L/12. Tolerance 1e-3 (chord sag (pi/N)^2/2 = 7.5e-5 of R on c
//!   and 3x that on I_T, plus the area defect).
//! - Vertical cylinder, radius R, N = 256, draught T between vertex rows: V = A T, KB = T/2,
//!   A_wp = A, BM = I/V with the regular-polygon closed forms A = N R^2 sin(b)/2,
//!   I = N R^4 sin(b)(2 + cos b)/24 to 1e-10, and the circle (pi R^2, pi R^4/4) to 3e-4.
//! - Restoring matrix C44, C55, C35 (and C33) against central finite differences of the heave
//!   force and the roll and pitch moments of buoyancy + weight computed by clipping the rotated
//!   mesh (box off the origin and the parametric Uikku hull), relative 1e-5: checks the signs
//!   and the parallel-axis terms independently of the waterplane formulas.

use std::f64::consts::PI;

use shipice::hull::{generate, hydrostatics, HullParticulars, HullResolution, TriSurface};

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

fn close(name: &str, got: f64, want: f64, tol: f64) {
    let r = rel(got, want);
    println!("{name:>28}: {got:.12e}  reference {want:.12e}  rel {r:.2e}");
    assert!(r <= tol, "{name}: {got} vs {want} (rel {r:.3e} > {tol:.1e})");
}

/// Box [0, l] x [-b/2, b/2] x [0, d] with the given z levels, nx x ny cells on the other axes.
fn box_mesh(l: f64, b: f64, zl: &[f64], nx: usize, ny: usize) -> TriSurface {
    use std::collections::HashMap;
    let nz = zl.len() - 1;
    let mut ids: HashMap<(usize, usize, usize), u32> = HashMap::new();
    let mut v: Vec<[f64; 3]> = Vec::new();
    let mut t: Vec<[u32; 3]> = Vec::new();
    let mut id = |i: usize, j: usize, k: usize| -> u32 {
        *ids.entry((i, j, k)).or_insert_with(|| {
            v.push([l * i as f64 / nx as f64, -0.5 * b + b * j as f64 / ny as f64, zl[k]]);
            (v.len() - 1) as u32
        })
    };
    let mut quads: Vec<[(usize, usize, usize); 4]> = Vec::new();
    // Each quad listed counter-clockwise seen from outside.
    for i in 0..nx {
        for j in 0..ny {
            quads.push([(i, j, 0), (i, j + 1, 0), (i + 1, j + 1, 0), (i + 1, j, 0)]);
            quads.push([(i, j, nz), (i + 1, j, nz), (i + 1, j + 1, nz), (i, j + 1, nz)]);
        }
    }
    for i in 0..nx {
        for k in 0..nz {
            quads.push([(i, 0, k), (i + 1, 0, k), (i + 1, 0, k + 1), (i, 0, k + 1)]);
            quads.push([(i, ny, k), (i, ny, k + 1), (i + 1, ny, k + 1), (i + 1, ny, k)]);
        }
    }
    for j in 0..ny {
        for k in 0..nz {
            quads.push([(0, j, k), (0, j, k + 1), (0, j + 1, k + 1), (0, j + 1, k)]);
            quads.push([(nx, j, k), (nx, j + 1, k), (nx, j + 1, k + 1), (nx, j, k + 1)]);
        }
    }
    for q in quads {
        let [a, bb, c, d] = q.map(|(i, j, k)| id(i, j, k));
        t.push([a, bb, c]);
        t.push([a, c, d]);
    }
    TriSurface::new(v, t).expect("box mesh is closed and outward")
}

/// Cylinder along x: axis at (y, z) = (0, r), length l, n facets (vertices at theta = 2 pi k/n,
/// y = r cos theta, z = r + r sin theta, so theta = 0, pi lie on z = r), nx segments along x.
fn horizontal_cylinder(r: f64, l: f64, n: usize, nx: usize) -> TriSurface {
    let mut v = Vec::new();
    let mut t = Vec::new();
    for i in 0..=nx {
        let x = l * i as f64 / nx as f64;
        for k in 0..n {
            let th = 2.0 * PI * k as f64 / n as f64;
            v.push([x, r * th.cos(), r + r * th.sin()]);
        }
    }
    let at = |i: usize, k: usize| (i * n + k % n) as u32;
    for i in 0..nx {
        for k in 0..n {
            let (a, b, c, d) = (at(i, k), at(i + 1, k), at(i + 1, k + 1), at(i, k + 1));
            t.push([a, c, b]);
            t.push([a, d, c]);
        }
    }
    let c0 = v.len() as u32;
    v.push([0.0, 0.0, r]);
    let c1 = v.len() as u32;
    v.push([l, 0.0, r]);
    for k in 0..n {
        t.push([c0, at(0, k + 1), at(0, k)]);
        t.push([c1, at(nx, k), at(nx, k + 1)]);
    }
    TriSurface::new(v, t).expect("cylinder mesh is closed and outward")
}

/// Vertical cylinder, axis z through the origin, radius r, rings at the given z levels.
fn vertical_cylinder(r: f64, zl: &[f64], n: usize) -> TriSurface {
    let mut v = Vec::new();
    let mut t = Vec::new();
    for &z in zl {
        for k in 0..n {
            let th = 2.0 * PI * k as f64 / n as f64;
            v.push([r * th.cos(), r * th.sin(), z]);
        }
    }
    let at = |i: usize, k: usize| (i * n + k % n) as u32;
    let m = zl.len() - 1;
    for i in 0..m {
        for k in 0..n {
            let (a, b, c, d) = (at(i, k), at(i, k + 1), at(i + 1, k + 1), at(i + 1, k));
            t.push([a, b, c]);
            t.push([a, c, d]);
        }
    }
    let c0 = v.len() as u32;
    v.push([0.0, 0.0, zl[0]]);
    let c1 = v.len() as u32;
    v.push([0.0, 0.0, zl[m]]);
    for k in 0..n {
        t.push([c0, at(0, k + 1), at(0, k)]);
        t.push([c1, at(m, k), at(m, k + 1)]);
    }
    TriSurface::new(v, t).expect("vertical cylinder mesh is closed and outward")
}

fn check_box(s: &TriSurface, l: f64, b: f64, t: f64) {
    let h = hydrostatics(s, t, RHO, G);
    let tol = 1e-9;
    close("V", h.volume, l * b * t, tol);
    close("mass", h.displacement_mass, RHO * l * b * t, tol);
    close("KB", h.kb, t / 2.0, tol);
    close("x_b", h.centre_of_buoyancy[0], l / 2.0, tol);
    assert!(h.centre_of_buoyancy[1].abs() < 1e-9 * b);
    close("A_wp", h.waterplane_area, l * b, tol);
    close("x_f", h.centre_of_flotation[0], l / 2.0, tol);
    assert!(h.centre_of_flotation[1].abs() < 1e-9 * b);
    close("I_T", h.i_t, l * b.powi(3) / 12.0, tol);
    close("I_L", h.i_l, b * l.powi(3) / 12.0, tol);
    assert!(h.i_tl.abs() < 1e-9 * h.i_l);
    close("BM_T", h.bm_t, b * b / (12.0 * t), tol);
    close("BM_L", h.bm_l, l * l / (12.0 * t), tol);
    close("wetted area", h.wetted_area, l * b + 2.0 * (l + b) * t, tol);
    close("L_wl", h.waterline_length, l, tol);
    close("B_wl", h.waterline_breadth, b, tol);
    let kg = 0.8 * t;
    let gm_t = t / 2.0 + b * b / (12.0 * t) - kg;
    let gm_l = t / 2.0 + l * l / (12.0 * t) - kg;
    close("GM_T", h.gm_t(kg), gm_t, tol);
    close("GM_L", h.gm_l(kg), gm_l, tol);
    let v = l * b * t;
    let c0 = h.restoring_matrix(kg, [0.0, 0.0, 0.0]);
    close("C33", c0[2][2], RHO * G * l * b, tol);
    close("C35 about origin", c0[2][4], -RHO * G * l * b * (l / 2.0), tol);
    close("C53 about origin", c0[4][2], -RHO * G * l * b * (l / 2.0), tol);
    // About the origin: rho g (int x^2 dA + V (z_b - z_g)) = rho g (B L^3/3 + V (T/2 - KG)).
    close("C55 about origin", c0[4][4], RHO * G * (b * l.powi(3) / 3.0 + v * (t / 2.0 - kg)), tol);
    let cf = h.restoring_matrix(kg, [l / 2.0, 0.0, t]);
    close("C44", cf[3][3], RHO * G * v * gm_t, tol);
    close("C55 about F", cf[4][4], RHO * G * v * gm_l, tol);
    assert!(cf[2][4].abs() < 1e-9 * cf[2][2] * l);
    for (i, row) in cf.iter().enumerate() {
        for (j, &c) in row.iter().enumerate() {
            let main = matches!((i, j), (2, 2) | (3, 3) | (4, 4));
            if !main {
                assert!(c.abs() < 1e-9 * cf[4][4], "C{}{} = {c} should vanish about F", i + 1, j + 1);
            }
        }
    }
}

#[test]
fn box_barge_between_vertex_rows() {
    let (l, b, d, t) = (100.0, 20.0, 12.0, 7.3);
    let zl: Vec<f64> = (0..=6).map(|k| d * k as f64 / 6.0).collect();
    check_box(&box_mesh(l, b, &zl, 10, 4), l, b, t);
}

#[test]
fn box_barge_on_a_vertex_row_and_coarse() {
    let (l, b, d, t) = (150.0, 21.0, 14.0, 9.5);
    check_box(&box_mesh(l, b, &[0.0, 3.0, t, d], 7, 3), l, b, t);
    check_box(&box_mesh(l, b, &[0.0, d], 1, 1), l, b, t);
}

#[test]
fn box_barge_waterplane_at_the_deck_and_out_of_the_water() {
    let (l, b, d) = (50.0, 10.0, 5.0);
    let s = box_mesh(l, b, &[0.0, 2.5, d], 4, 2);
    // Plane exactly at the deck: the deck vertices count as dry, the box is just submerged.
    let h = hydrostatics(&s, d, RHO, G);
    close("V at deck", h.volume, l * b * d, 1e-12);
    close("A_wp at deck", h.waterplane_area, l * b, 1e-12);
    let h = hydrostatics(&s, d + 1.0, RHO, G);
    close("V submerged", h.volume, l * b * d, 1e-12);
    assert_eq!(h.waterplane_area, 0.0);
    let h = hydrostatics(&s, -1.0, RHO, G);
    assert_eq!(h.volume, 0.0);
    assert!(h.kb.is_nan());
}

#[test]
fn horizontal_cylinder_at_half_draught() {
    let (r, l, n) = (5.0, 40.0, 256usize);
    let s = horizontal_cylinder(r, l, n, 8);
    let h = hydrostatics(&s, r, RHO, G);
    let v_c = PI * r * r * l / 2.0;
    let kb_c = r - 4.0 * r / (3.0 * PI);
    let bmt_c = (2.0 * r).powi(3) * l / 12.0 / v_c;
    let tol = 2e-4;
    close("V (circle)", h.volume, v_c, tol);
    close("KB (semicircle)", h.kb, kb_c, tol);
    close("A_wp", h.waterplane_area, 2.0 * r * l, 1e-12);
    close("BM_T (circle)", h.bm_t, bmt_c, tol);
    close("BM_L", h.bm_l, 2.0 * r * l.powi(3) / 12.0 / v_c, tol);
    // The faceted half 256-gon in closed form.
    let beta = 2.0 * PI / n as f64;
    let m = (n / 2) as f64;
    let v_p = n as f64 / 4.0 * r * r * beta.sin() * l;
    let kb_p = r - 2.0 * r / (3.0 * m) / (PI / (2.0 * m)).tan();
    close("V (256-gon)", h.volume, v_p, 1e-10);
    close("KB (256-gon)", h.kb, kb_p, 1e-10);
    close("BM_T (256-gon)", h.bm_t, (2.0 * r).powi(3) * l / 12.0 / v_p, 1e-10);
    println!("faceting error: V {:.2e}, KB {:.2e}", rel(v_p, v_c), rel(kb_p, kb_c));
}

#[test]
fn horizontal_cylinder_at_quarter_diameter() {
    let (r, l, n) = (5.0, 40.0, 256usize);
    let s = horizontal_cylinder(r, l, n, 8);
    let hd = 0.5 * r;
    let h = hydrostatics(&s, hd, RHO, G);
    let c = (2.0 * r * hd - hd * hd).sqrt();
    let area = r * r * (1.0 - hd / r).acos() - (r - hd) * c;
    let d = 2.0 * c.powi(3) / (3.0 * area);
    let tol = 1e-3;
    close("V (segment)", h.volume, area * l, tol);
    close("KB (segment)", h.kb, r - d, tol);
    close("A_wp", h.waterplane_area, 2.0 * c * l, tol);
    close("I_T", h.i_t, (2.0 * c).powi(3) * l / 12.0, tol);
    close("BM_T", h.bm_t, (2.0 * c).powi(3) * l / 12.0 / (area * l), tol);
}

#[test]
fn vertical_cylinder_between_vertex_rows() {
    let (r, n, t) = (3.0, 256usize, 4.1);
    let s = vertical_cylinder(r, &[0.0, 2.0, 5.0, 8.0], n);
    let h = hydrostatics(&s, t, RHO, G);
    let beta = 2.0 * PI / n as f64;
    let a_p = n as f64 * r * r * beta.sin() / 2.0;
    let i_p = n as f64 * r.powi(4) * beta.sin() * (2.0 + beta.cos()) / 24.0;
    close("A_wp (256-gon)", h.waterplane_area, a_p, 1e-10);
    close("V (256-gon)", h.volume, a_p * t, 1e-10);
    close("KB", h.kb, t / 2.0, 1e-10);
    close("I_T (256-gon)", h.i_t, i_p, 1e-10);
    close("I_L (256-gon)", h.i_l, i_p, 1e-10);
    close("BM (256-gon)", h.bm_t, i_p / (a_p * t), 1e-10);
    close("A_wp (circle)", h.waterplane_area, PI * r * r, 3e-4);
    close("BM (circle)", h.bm_t, r * r / (4.0 * t), 3e-4);
    assert!(h.centre_of_flotation[0].abs() < 1e-12 && h.centre_of_flotation[1].abs() < 1e-12);
}

/// Heave force and roll/pitch moments (about `o`) of buoyancy plus weight for the mesh rotated
/// about `o` by roll `phi` and pitch `theta` and lowered by `zeta`, with the mass and centre of
/// gravity of the upright equilibrium (m = rho V0, G = (x_b, y_b, keel + kg)).
fn loads(s: &TriSurface, t: f64, kg: f64, o: [f64; 3], zeta: f64, phi: f64, theta: f64) -> [f64; 3] {
    let h0 = hydrostatics(s, t, RHO, G);
    let rot = |p: [f64; 3]| {
        let (x, y, z) = (p[0] - o[0], p[1] - o[1], p[2] - o[2]);
        // roll about x, then pitch about y (bow down for theta > 0)
        let (y1, z1) = (y * phi.cos() - z * phi.sin(), y * phi.sin() + z * phi.cos());
        let (x2, z2) = (x * theta.cos() + z1 * theta.sin(), -x * theta.sin() + z1 * theta.cos());
        [x2 + o[0], y1 + o[1], z2 + o[2] + zeta]
    };
    let (v, tr) = (s.vertices().iter().map(|&p| rot(p)).collect::<Vec<_>>(), s.triangles().to_vec());
    let moved = TriSurface::new(v, tr).expect("a rigid motion keeps the surface valid");
    let h = hydrostatics(&moved, t, RHO, G);
    let b = h.centre_of_buoyancy;
    let fb = RHO * G * h.volume;
    let w = RHO * G * h0.volume;
    let g = rot([h0.centre_of_buoyancy[0], h0.centre_of_buoyancy[1], h0.keel_z + kg]);
    // F3, M4 = y F_z, M5 = -x F_z (vertical forces only), about o.
    let f3 = fb - w;
    let m4 = (b[1] - o[1]) * fb - (g[1] - o[1]) * w;
    let m5 = -(b[0] - o[0]) * fb + (g[0] - o[0]) * w;
    [f3, m4, m5]
}

fn check_restoring_by_finite_differences(s: &TriSurface, t: f64, kg: f64, o: [f64; 3]) {
    let h = hydrostatics(s, t, RHO, G);
    let c = h.restoring_matrix(kg, o);
    let (dz, da) = (1e-4, 1e-5);
    let d = |f: &dyn Fn(f64) -> [f64; 3], e: f64, k: usize| -(f(e)[k] - f(-e)[k]) / (2.0 * e);
    let heave = |e: f64| loads(s, t, kg, o, e, 0.0, 0.0);
    let roll = |e: f64| loads(s, t, kg, o, 0.0, e, 0.0);
    let pitch = |e: f64| loads(s, t, kg, o, 0.0, 0.0, e);
    let scale3 = c[2][2];
    let scale5 = c[4][4].abs().max(c[3][3].abs());
    let chk = |name: &str, fd: f64, cm: f64, sc: f64| {
        println!("{name:>12}: matrix {cm:.9e}  finite difference {fd:.9e}");
        assert!((fd - cm).abs() <= 1e-5 * sc, "{name}: {cm} vs finite difference {fd}");
    };
    chk("C33", d(&heave, dz, 0), c[2][2], scale3);
    chk("C35", d(&pitch, da, 0), c[2][4], scale3 * 100.0);
    chk("C53", d(&heave, dz, 2), c[4][2], scale3 * 100.0);
    chk("C44", d(&roll, da, 1), c[3][3], scale5);
    chk("C55", d(&pitch, da, 2), c[4][4], scale5);
    chk("C45", d(&pitch, da, 1), c[3][4], scale5);
}

#[test]
fn restoring_matrix_matches_finite_differences() {
    let (l, b, t) = (60.0, 14.0, 5.0);
    let bx = box_mesh(l, b, &[0.0, 2.0, 9.0], 6, 2).translated([20.0, 3.0, 0.0]);
    check_restoring_by_finite_differences(&bx, t, 4.0, [0.0, 0.0, 0.0]);
    check_restoring_by_finite_differences(&bx, t, 4.0, [35.0, -1.0, 3.0]);
    let p = HullParticulars::uikku();
    let hull = generate(&p, HullResolution { stations: 60, points_per_section: 20 }).expect("Uikku hull");
    check_restoring_by_finite_differences(&hull, p.draught, 8.0, [0.0, 0.0, 0.0]);
    check_restoring_by_finite_differences(&hull, p.draught, 8.0, [75.0, 0.0, p.draught]);
}
