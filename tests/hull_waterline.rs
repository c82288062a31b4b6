//! Waterline polygons and their hull angles (issue 3; `shipice::hull::waterline`; models.md 2
//! and seed 000 2.2 for the meaning of phi and alpha).
//!
//! References (all exact for these faceted prisms, tolerance 1e-9 in angles and lengths unless
//! stated):
//! - box L x B: rectangle of area L B and perimeter 2 (L + B), counter-clockwise, flare 90 deg
//!   everywhere, waterline angle 0 on the sides, 90 deg on the ends, 45 deg at the corners;
//! - prism with sides inclined at 60 deg from the horizontal, widening upward: flare 60 deg on the
//!   sides (normal (0, +-sin 60, -cos 60)); narrowing upward (tumblehome): 120 deg;
//! - two separate boxes: `waterline` refuses with the loop count, `waterline_loops` gives both;
//! - resampling keeps the stem and the corners (turn > 15 deg): for the box, arcs of b/2, l, b,
//!   l, b/2 get ceil(arc / spacing) segments, perimeter and area exact; without corners,
//!   ceil(perimeter / spacing) nodes from the stem. On the Uikku hull (stem and pointed stern
//!   kept) the stem keeps flare 30 deg and a waterline angle within 1 deg of 21 deg, and the
//!   perimeter and area are kept within the chord error (1e-4 and 1e-3 relative at 0.5 m).

use std::collections::HashMap;

use shipice::hull::{generate, waterline, waterline_loops, HullParticulars, HullResolution, TriSurface};

/// Prism along x from 0 to l over the convex section polygon `sec` ((y, z), counter-clockwise
/// seen from +x, i.e. from the bow looking aft... as listed: y to port, z up), `nx` segments.
fn prism(l: f64, sec: &[[f64; 2]], nx: usize, x0: f64) -> TriSurface {
    let n = sec.len();
    let mut v = Vec::new();
    let mut t = Vec::new();
    for i in 0..=nx {
        let x = x0 + l * i as f64 / nx as f64;
        for p in sec {
            v.push([x, p[0], p[1]]);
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
    let cy = sec.iter().map(|p| p[0]).sum::<f64>() / n as f64;
    let cz = sec.iter().map(|p| p[1]).sum::<f64>() / n as f64;
    let c0 = v.len() as u32;
    v.push([x0, cy, cz]);
    let c1 = v.len() as u32;
    v.push([x0 + l, cy, cz]);
    for k in 0..n {
        t.push([c0, at(0, k + 1), at(0, k)]);
        t.push([c1, at(nx, k), at(nx, k + 1)]);
    }
    TriSurface::new(v, t).expect("prism is closed and outward")
}

/// Box section with extra points on the bottom and deck so the ends have interior nodes.
fn box_section(b: f64, d: f64) -> Vec<[f64; 2]> {
    let h = 0.5 * b;
    vec![[0.0, 0.0], [h, 0.0], [h, 0.5 * d], [h, d], [0.0, d], [-h, d], [-h, 0.5 * d], [-h, 0.0]]
}

#[test]
fn box_waterline_is_the_rectangle_with_vertical_sides() {
    let (l, b, d, t) = (40.0, 10.0, 6.0, 2.2);
    let s = prism(l, &box_section(b, d), 8, 0.0);
    let wl = waterline(&s, t).expect("box waterline");
    assert!((wl.area() - l * b).abs() < 1e-9 * l * b, "area {}", wl.area());
    assert!((wl.perimeter() - 2.0 * (l + b)).abs() < 1e-9);
    let stem = wl.nodes[wl.stem_index()];
    assert_eq!(wl.stem_index(), 0);
    assert_eq!(stem.position, [l, 0.0]);
    let mut seen = HashMap::new();
    for nd in &wl.nodes {
        let [x, y] = nd.position;
        assert!((nd.flare_angle_deg() - 90.0).abs() < 1e-9);
        assert!(nd.normal[2].abs() < 1e-12);
        let corner = (x == 0.0 || x == l) && y.abs() == 0.5 * b;
        let want = if corner {
            45.0
        } else if x == 0.0 || x == l {
            90.0
        } else {
            0.0
        };
        assert!(
            (nd.waterline_angle_deg() - want).abs() < 1e-9,
            "alpha at {:?}: {}",
            nd.position,
            nd.waterline_angle_deg()
        );
        *seen.entry(want as i64).or_insert(0) += 1;
    }
    assert_eq!(seen.get(&45), Some(&4));
    assert!(wl.contains(l / 2.0, 0.0) && !wl.contains(-1.0, 0.0) && !wl.contains(l / 2.0, b));
    // Counter-clockwise: the node after the stem is on the port side (y > 0).
    assert!(wl.nodes[1].position[1] > 0.0);
    // Resampling.
    // Resampling keeps the stem and the four corners: arcs of b/2, l, b, l, b/2.
    let r = wl.resample(0.7).expect("resample");
    let per = 2.0 * (l + b);
    let want = 2 * (0.5 * b / 0.7).ceil() as usize + 2 * (l / 0.7).ceil() as usize + (b / 0.7).ceil() as usize;
    assert_eq!(r.len(), want);
    assert_eq!(r.nodes[0].position, [l, 0.0]);
    assert!((r.perimeter() - per).abs() < 1e-9 * per);
    assert!((r.area() - l * b).abs() < 1e-9 * l * b);
    for nd in &r.nodes {
        let [x, y] = nd.position;
        let on = (x.abs() < 1e-9 || (x - l).abs() < 1e-9) || (y.abs() - 0.5 * b).abs() < 1e-9;
        assert!(on, "resampled node {:?} off the rectangle", nd.position);
    }
    // Without corners: uniform spacing from the stem.
    let u = wl.resample_with_corners(0.7, 180.0).expect("resample");
    assert_eq!(u.len(), (per / 0.7).ceil() as usize);
    assert_eq!(u.nodes[0].position, [l, 0.0]);
    assert!(wl.resample(0.0).is_err() && wl.resample(f64::NAN).is_err());
}

#[test]
fn flared_and_tumblehome_sides() {
    let (w0, d, t) = (5.0, 8.0, 4.0);
    let c = (60f64).to_radians().cos() / (60f64).to_radians().sin();
    let flared = vec![[0.0, 0.0], [w0, 0.0], [w0 + d * c, d], [0.0, d], [-(w0 + d * c), d], [-w0, 0.0]];
    let s = prism(30.0, &flared, 5, 10.0);
    let wl = waterline(&s, t).expect("waterline");
    let mut sides = 0;
    for nd in &wl.nodes {
        let x = nd.position[0];
        if x > 10.0 && x < 40.0 {
            sides += 1;
            assert!((nd.flare_angle_deg() - 60.0).abs() < 1e-9, "flare {}", nd.flare_angle_deg());
            assert!((nd.normal[2] + 0.5).abs() < 1e-12);
            assert!((nd.position[1].abs() - (w0 + t * c)).abs() < 1e-12);
        }
    }
    assert!(sides >= 8);
    let tumble = vec![[0.0, 0.0], [w0 + d * c, 0.0], [w0, d], [0.0, d], [-w0, d], [-(w0 + d * c), 0.0]];
    let s = prism(30.0, &tumble, 5, 10.0);
    let wl = waterline(&s, t).expect("waterline");
    let nd = wl.nodes.iter().find(|nd| nd.position[0] > 10.0 && nd.position[0] < 40.0).expect("side node");
    assert!((nd.flare_angle_deg() - 120.0).abs() < 1e-9, "tumblehome flare {}", nd.flare_angle_deg());
}

#[test]
fn two_hulls_give_two_loops() {
    let a = prism(20.0, &box_section(4.0, 3.0), 2, 0.0);
    let (mut v, mut t) = a.into_parts();
    let off = v.len() as u32;
    let b = prism(20.0, &box_section(4.0, 3.0), 2, 0.0).translated([0.0, 10.0, 0.0]);
    v.extend_from_slice(b.vertices());
    t.extend(b.triangles().iter().map(|tri| tri.map(|i| i + off)));
    let cat = TriSurface::new(v, t).expect("two closed components");
    let e = waterline(&cat, 1.0).unwrap_err();
    assert!(e.to_string().contains("2 separate loops"), "{e}");
    let loops = waterline_loops(&cat, 1.0).expect("loops");
    assert_eq!(loops.len(), 2);
    for l in &loops {
        assert!((l.area() - 80.0).abs() < 1e-9);
    }
    let e = waterline(&cat, 5.0).unwrap_err();
    assert!(e.to_string().contains("does not cut"), "{e}");
}

#[test]
fn uikku_waterline_resampled() {
    let p = HullParticulars::uikku();
    let s = generate(&p, HullResolution::default()).expect("Uikku");
    let wl = waterline(&s, p.draught).expect("waterline");
    let r = wl.resample(0.5).expect("resample");
    println!("nodes {} -> {}, perimeter {:.6} -> {:.6}", wl.len(), r.len(), wl.perimeter(), r.perimeter());
    assert!((r.perimeter() / wl.perimeter() - 1.0).abs() < 1e-4);
    let st = r.nodes[0];
    println!("stem: flare {:.4} alpha {:.4}", st.flare_angle_deg(), st.waterline_angle_deg());
    assert_eq!(st.position, [p.length, 0.0]);
    assert!((st.flare_angle_deg() - 30.0).abs() < 1e-6);
    assert!((st.waterline_angle_deg() - 21.0).abs() < 1.0);
    for nd in &r.nodes {
        let n = nd.normal;
        assert!(((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt() - 1.0).abs() < 1e-12);
        assert!(nd.flare_angle_deg() > 29.0 && nd.flare_angle_deg() <= 90.0 + 1e-9);
    }
    assert!((r.area() - wl.area()).abs() < 1e-3 * wl.area());
}
