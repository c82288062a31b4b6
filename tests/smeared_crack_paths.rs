//! Smeared crack of the FE ice (`fe.material.tensile_failure = "crack"`): one material point
//! driven along strain paths whose stresses follow in closed form.
//!
//! Reference: a fixed smeared crack without tension softening (Rots & Blaauwendraad 1989,
//! "Crack models for concrete: discrete or smeared? Fixed, multi-directional or rotating?",
//! HERON 34(1)), with Coulomb friction along a closed crack. With the seed 002 Table 3 moduli
//! (K 5.26 GPa, G 2.2 GPa) and all stresses below sigma_y = 2.12 MPa the solid is linear
//! elastic, so every figure below is exact up to round-off; the tolerances (1e-9 relative, or
//! 1e-6 Pa absolute on stresses of order 1e5-1e6 Pa) only allow for it.
//!
//! Paths:
//! (a) uniaxial strain along n = (1, 2, 2)/3 (off the axes): sigma_nn = (K + 4G/3) e; the crack
//!     opens in the increment that reaches sigma_t, with its normal along n, takes the whole
//!     strain (no softening: the stress drops to zero) and all further stretch;
//! (b) closing the crack again: no stress until e_c = 0, then compression with K + 4G/3;
//! (c) shear along the closed crack under sigma_nn = -1 MPa: tau = G gamma (gamma the
//!     engineering shear) up to mu |sigma_nn| = 0.25 MPa, then held there;
//! (d) the element fails when the crack strain reaches EPF = 0.35.

use shipice::fe::material::{principal_tension, ElasticPlasticFailure, Material, MaterialPoint, Sym, TensileOutcome, TensileResponse};

const SIGMA_T: f64 = 0.3e6;
const MU: f64 = 0.25;

fn ice() -> ElasticPlasticFailure {
    ElasticPlasticFailure { tensile_strength: SIGMA_T, tensile_response: TensileResponse::Crack { friction: MU }, ..ElasticPlasticFailure::seed_002_ice() }
}

const N: [f64; 3] = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
/// A unit vector normal to N.
const T: [f64; 3] = [2.0 / 3.0, 1.0 / 3.0, -2.0 / 3.0];

/// Strain increment (tensor shear) of a stretch e along n: e n (x) n.
fn stretch(e: f64, n: [f64; 3]) -> Sym {
    [e * n[0] * n[0], e * n[1] * n[1], e * n[2] * n[2], e * n[0] * n[1], e * n[1] * n[2], e * n[2] * n[0]]
}

/// Engineering shear g between directions n and t: (g/2)(n t + t n).
fn shear(g: f64, n: [f64; 3], t: [f64; 3]) -> Sym {
    let h = 0.5 * g;
    [2.0 * h * n[0] * t[0], 2.0 * h * n[1] * t[1], 2.0 * h * n[2] * t[2], h * (n[0] * t[1] + t[0] * n[1]), h * (n[1] * t[2] + t[1] * n[2]), h * (n[2] * t[0] + t[2] * n[0])]
}

struct Point {
    mp: MaterialPoint,
    ln_volume: f64,
}

impl Point {
    fn new() -> Self {
        Point { mp: MaterialPoint::default(), ln_volume: 0.0 }
    }
    /// The material update, then the centre check `element::step` makes of a brick without
    /// the physical hourglass form.
    fn apply(&mut self, mat: &ElasticPlasticFailure, de: &Sym) -> bool {
        self.ln_volume += de[0] + de[1] + de[2];
        let failed = mat.update(&mut self.mp, de, self.ln_volume.exp());
        if failed || self.mp.cracked() {
            return failed;
        }
        principal_tension(&self.mp.deviator, self.mp.pressure, mat.tensile_strength()).is_some_and(|normal| mat.tensile_failure(&mut self.mp, normal) == TensileOutcome::Fail)
    }
    /// Traction sigma n on the plane of normal n.
    fn traction(&self, n: [f64; 3]) -> [f64; 3] {
        let (s, p) = (self.mp.deviator, self.mp.pressure);
        [(s[0] - p) * n[0] + s[3] * n[1] + s[5] * n[2], s[3] * n[0] + (s[1] - p) * n[1] + s[4] * n[2], s[5] * n[0] + s[4] * n[1] + (s[2] - p) * n[2]]
    }
    fn normal_stress(&self, n: [f64; 3]) -> f64 {
        let t = self.traction(n);
        t[0] * n[0] + t[1] * n[1] + t[2] * n[2]
    }
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn wave_modulus() -> f64 {
    let m = ice();
    m.bulk + 4.0 / 3.0 * m.shear
}

/// Stretches along N in increments of `step` until the crack opens; returns the strain reached.
fn open_crack(mat: &ElasticPlasticFailure, pt: &mut Point, step: f64) -> f64 {
    let mut e = 0.0;
    while !pt.mp.cracked() {
        assert!(e < 1e-3, "no crack by e = {e}");
        pt.apply(mat, &stretch(step, N));
        e += step;
    }
    e
}

#[test]
fn crack_opens_at_the_tensile_strength_and_carries_no_tension() {
    let mat = ice();
    let mut pt = Point::new();
    let step = 1e-7; // sigma_nn grows by (K + 4G/3) 1e-7 = 819 Pa per increment
    let e_crack = open_crack(&mat, &mut pt, step);
    // sigma_nn = M e in uniaxial strain: the crack opens in the increment that crosses sigma_t.
    let m = wave_modulus();
    assert!(m * (e_crack - step) < SIGMA_T && m * e_crack >= SIGMA_T * (1.0 - 1e-9), "cracked at sigma {}", m * e_crack);
    let n = pt.mp.crack_normal;
    assert!((dot(n, N).abs() - 1.0).abs() < 1e-9, "crack normal {n:?}");
    // The increment that opened it is taken by the crack: no traction across it.
    let t = pt.traction(N);
    assert!(dot(t, t).sqrt() < 1e-6, "traction across the fresh crack {t:?}");
    // No tension softening: the crack takes the whole normal strain of the solid, e_c = e, and
    // with it the lateral stress lambda e of uniaxial strain goes (the stress drops to zero).
    let opened = pt.mp.crack_strain;
    assert!((opened / e_crack - 1.0).abs() < 1e-9, "crack strain {opened} vs e {e_crack}");
    let lateral = pt.normal_stress(T);
    assert!(lateral.abs() < 1e-6, "lateral stress {lateral}");
    // Stretch on: all of it opens the crack, the stress does not change.
    for _ in 0..1000 {
        pt.apply(&mat, &stretch(1e-5, N));
    }
    let t = pt.traction(N);
    assert!(dot(t, t).sqrt() < 1e-6, "traction across the open crack {t:?}");
    assert!((pt.normal_stress(T) - lateral).abs() < 1e-6, "lateral stress moved: {}", pt.normal_stress(T));
    assert!((pt.mp.crack_strain - opened - 1e-2).abs() < 1e-12, "crack strain {}", pt.mp.crack_strain);
    println!("(a) cracked at e = {e_crack:.4e} (sigma_nn {:.4e} Pa), crack strain {:.6e} after 1e-2 more", m * e_crack, pt.mp.crack_strain);

    // (b) Close it: no normal stress until the opening is used up, then compression with M.
    let open = pt.mp.crack_strain;
    let mut closed_by = 0.0;
    while closed_by + 1e-5 < open {
        pt.apply(&mat, &stretch(-1e-5, N));
        closed_by += 1e-5;
        assert!(pt.normal_stress(N).abs() < 1e-6, "stress while closing: {}", pt.normal_stress(N));
    }
    let beyond = 2e-4;
    pt.apply(&mat, &stretch(-(open - closed_by) - beyond, N));
    assert!(pt.mp.crack_strain == 0.0, "crack strain after closing {}", pt.mp.crack_strain);
    let sigma = pt.normal_stress(N);
    assert!((sigma + m * beyond).abs() < 1e-9 * m * beyond, "compression {sigma} vs {}", -m * beyond);
    println!("(b) closed: sigma_nn = {sigma:.6e} Pa for {beyond:e} beyond closure (M e = {:.6e})", -m * beyond);
}

#[test]
fn closed_crack_slides_at_coulomb_friction() {
    let mat = ice();
    let mut pt = Point::new();
    open_crack(&mat, &mut pt, 1e-7);
    // Close and compress to sigma_nn = -1 MPa.
    let target = -1.0e6;
    let m = wave_modulus();
    pt.apply(&mat, &stretch(-pt.mp.crack_strain, N));
    let sigma0 = pt.normal_stress(N);
    pt.apply(&mat, &stretch((target - sigma0) / m, N));
    let sigma_nn = pt.normal_stress(N);
    assert!((sigma_nn - target).abs() < 1e-6 * 1e6, "sigma_nn {sigma_nn}");
    let tau0 = dot(pt.traction(N), T);
    let limit = MU * -sigma_nn;
    let dg = 1e-6; // tau grows by G dg = 2.2 kPa per increment
    let mut gamma = 0.0;
    let mut elastic_checked = false;
    for _ in 0..400 {
        pt.apply(&mat, &shear(dg, N, T));
        gamma += dg;
        let tau = dot(pt.traction(N), T);
        let elastic = tau0 + mat.shear * gamma;
        if elastic < limit {
            assert!((tau - elastic).abs() < 1e-9 * limit, "tau {tau} vs elastic {elastic}");
            elastic_checked = true;
        } else {
            assert!((tau - limit).abs() < 1e-9 * limit, "tau {tau} vs friction limit {limit}");
        }
        assert!((pt.normal_stress(N) - sigma_nn).abs() < 1e-6, "sigma_nn moved: {}", pt.normal_stress(N));
    }
    assert!(elastic_checked && tau0 + mat.shear * gamma > 1.5 * limit, "the path must cross the limit");
    println!("(c) tau held at {:.6e} Pa = mu |sigma_nn| after gamma = {gamma:e}", dot(pt.traction(N), T));
}

#[test]
fn open_crack_fails_the_element_at_the_failure_strain() {
    let mat = ice();
    let mut pt = Point::new();
    open_crack(&mat, &mut pt, 1e-7);
    let mut failed_at = None;
    // Increments of 1e-4: a trial deviator of 2G (2/3) 1e-4 = 0.29 MPa stays below sigma_y.
    for i in 0..4000 {
        if pt.apply(&mat, &stretch(1e-4, N)) {
            failed_at = Some(i);
            break;
        }
    }
    assert!(pt.mp.failed, "not failed: crack strain {}", pt.mp.crack_strain);
    // EPF 0.35 in increments of 1e-4 on top of the opening e_c = sigma_t / M = 3.7e-5: it fails
    // in the 3500th increment, and no plastic strain has formed.
    assert_eq!(failed_at, Some(3499), "failed at increment {failed_at:?}");
    assert_eq!(pt.mp.plastic_strain, 0.0);
    // Failed: a fluid that carries compression only, and no deviator.
    assert_eq!(pt.mp.deviator, [0.0; 6]);
    println!("(d) failed at crack strain {:.6}", pt.mp.crack_strain);
}
