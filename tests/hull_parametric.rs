//! Parametric hulls of the two model ships (issue 3; `shipice::hull::parametric`; models.md 1,
//! seed 002 Table 1 for MT Uikku).
//!
//! References and tolerances (default resolution, 160 stations x 48 points per half section):
//! - closed and outward: `TriSurface::new` accepts the mesh (exact topological check) and the
//!   signed volume is positive;
//! - block coefficient V_mesh / (L B T) = published/assumed Cb within 0.5 % (the bound;
//!   the generator fits it to 1e-7);
//! - design waterline z = T: half-breadth B/2 (10.5 m for Uikku) in the parallel midbody to 1e-9 m;
//! - entrance angle at the stem (waterline angle of the stem node, the mean angle of the two
//!   waterline segments at the stem) within 1 deg of the particular (21 deg for Uikku);
//! - flare at the stem within 1 deg of what the stem angle implies. Relation used (waterline
//!   module header): the stem node's normal is the mean of the port and starboard bow-face
//!   normals, whose flare is the stem angle phi itself (30 deg for Uikku); the bow face one node
//!   aft of the stem has the normal-based flare psi = atan(tan phi / sin alpha) (Lindqvist
//!   1989; 58.17 deg for Uikku), also within 1 deg;
//! - stem profile: every centreplane vertex forward of the shoulder lies on
//!   x = L + (z - T) cot(phi) to 1e-9 m;
//! - flat bottom: in the parallel midbody every vertex is on the bottom z = 0, on a side
//!   |y| = B/2 or on the deck z = D (exact), and every vertex below z = 1e-9 m has z = 0.

use shipice::hull::{generate, generate_with_report, waterline, HullParticulars, HullResolution, TriSurface};

fn check_ship(name: &str, p: &HullParticulars) {
    let (s, rep) = generate_with_report(p, HullResolution::default()).expect("hull generates");
    println!("{name}: {rep:?}");
    // Closed and outward.
    let (v, t) = s.clone().into_parts();
    let again = TriSurface::new(v, t).expect("closed, outward, no degenerate triangles");
    assert!(again.signed_volume() > 0.0);
    // Block coefficient.
    let h = shipice::hull::hydrostatics(&s, p.draught, 1025.0, 9.81);
    let cb = h.volume / (p.length * p.breadth * p.draught);
    println!(
        "{name}: Cb mesh {cb:.7} (target {}), rel {:.2e}",
        p.block_coefficient,
        (cb / p.block_coefficient - 1.0).abs()
    );
    assert!((cb / p.block_coefficient - 1.0).abs() < 0.005);
    assert!(h.centre_of_buoyancy[1].abs() < 1e-9, "symmetric hull: y_b = {}", h.centre_of_buoyancy[1]);
    // Waterline at the design draught.
    let wl = waterline(&s, p.draught).expect("design waterline");
    let b = 0.5 * p.breadth;
    let (xa, xs) = (rep.aft_shoulder_x, rep.fore_shoulder_x);
    let mut mid_nodes = 0;
    for nd in &wl.nodes {
        let [x, y] = nd.position;
        if x >= xa && x <= xs {
            mid_nodes += 1;
            assert!((y.abs() - b).abs() < 1e-9, "{name}: half-breadth {} at x = {x} in the midbody", y.abs());
            if x > xa && x < xs {
                assert!((nd.flare_angle_deg() - 90.0).abs() < 1e-9, "vertical midbody side");
            }
        }
    }
    assert!(mid_nodes >= 4);
    let st = wl.stem_index();
    assert_eq!(st, 0, "waterline starts at the stem");
    let stem = wl.nodes[st];
    println!(
        "{name}: stem node at ({:.6}, {:.2e}), entrance angle {:.4} deg (target {}), flare {:.4} deg (stem angle {})",
        stem.position[0],
        stem.position[1],
        stem.waterline_angle_deg(),
        p.entrance_angle_deg,
        stem.flare_angle_deg(),
        p.stem_angle_deg
    );
    assert!((stem.position[0] - p.length).abs() < 1e-9 && stem.position[1].abs() < 1e-12);
    assert!((stem.waterline_angle_deg() - p.entrance_angle_deg).abs() < 1.0);
    assert!((stem.flare_angle_deg() - p.stem_angle_deg).abs() < 1.0);
    let (phi, alpha) = (p.stem_angle_deg.to_radians(), p.entrance_angle_deg.to_radians());
    let psi = (phi.tan() / alpha.sin()).atan().to_degrees();
    let n = wl.len();
    for (side, nd) in [("port", wl.nodes[1]), ("starboard", wl.nodes[n - 1])] {
        println!(
            "{name}: bow face ({side}) at x = {:.4}: flare {:.4} deg (psi {psi:.4}), waterline angle {:.4} deg",
            nd.position[0],
            nd.flare_angle_deg(),
            nd.waterline_angle_deg()
        );
        assert!((nd.flare_angle_deg() - psi).abs() < 1.0);
        assert!((nd.waterline_angle_deg() - p.entrance_angle_deg).abs() < 1.0);
    }
    assert!(wl.nodes[1].position[1] > 0.0, "counter-clockwise: port side follows the stem");
    // Stem profile.
    let cot = phi.cos() / phi.sin();
    let mut on_stem = 0;
    for q in s.vertices() {
        if q[1] == 0.0 && q[0] > xs + 1e-6 && q[2] > 0.0 && q[2] < p.depth {
            on_stem += 1;
            let x = p.length + (q[2] - p.draught) * cot;
            assert!((q[0] - x).abs() < 1e-9, "{name}: stem vertex {q:?} off the raked line (x {x})");
        }
    }
    assert!(on_stem >= 10);
    // Flat bottom.
    for q in s.vertices() {
        if q[2] < 1e-9 {
            assert_eq!(q[2], 0.0);
        }
        if q[0] >= xa && q[0] <= xs {
            assert!(q[2] == 0.0 || q[1].abs() == b || q[2] == p.depth, "{name}: midbody vertex {q:?}");
        }
    }
    let bottom = s.vertices().iter().filter(|q| q[2] == 0.0 && q[0] >= xa && q[0] <= xs).count();
    assert!(bottom > 20);
}

#[test]
fn uikku() {
    let p = HullParticulars::uikku();
    assert_eq!((p.length, p.breadth, p.draught), (150.0, 21.0, 9.5));
    assert_eq!((p.stem_angle_deg, p.entrance_angle_deg, p.block_coefficient), (30.0, 21.0, 0.72));
    assert!(p.flat_bottom);
    check_ship("Uikku", &p);
}

#[test]
fn tor_viking_ii() {
    let p = HullParticulars::tor_viking_ii();
    assert_eq!((p.breadth, p.draught), (18.0, 6.5));
    check_ship("Tor Viking II", &p);
}

#[test]
fn block_coefficient_is_met_at_coarse_resolution_and_deterministic() {
    let p = HullParticulars::uikku();
    let r = HullResolution { stations: 24, points_per_section: 8 };
    let (a, ra) = generate_with_report(&p, r).expect("coarse hull");
    let b = generate(&p, r).expect("coarse hull");
    assert_eq!(a, b);
    println!("coarse: {ra:?}");
    assert!((ra.block_coefficient / 0.72 - 1.0).abs() < 1e-6);
    // Other particulars: a vertical stem and no midbody.
    let q = HullParticulars::new(100.0, 16.0, 6.0, 90.0, 18.0, 0.65, 0.0);
    let (s, rq) = generate_with_report(&q, r).expect("vertical stem, no midbody");
    println!("vertical stem: {rq:?}");
    assert!((rq.stem_foot_x - 100.0).abs() < 1e-12 && (rq.stem_head_x - 100.0).abs() < 1e-12);
    let wl = waterline(&s, 6.0).expect("waterline");
    assert!((wl.nodes[0].flare_angle_deg() - 90.0).abs() < 1e-6);
}
