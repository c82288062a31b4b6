//! Closed-form references of `shipice::empirical` checked against their sources.
//!
//! References (all in /work/shared/reference unless stated):
//! - ISO 19906 local pressure-area and the 45-degree cone: models.md section 3 "Cone
//!   indentation" and the table of fe-algorithms.md section 4.8 (F = 6.9, 10.4, 15.8, 20.2,
//!   24.0 MN at d = 0.5, 1, 2, 3, 4 m; P = 8.76, 3.32, 1.26, 0.713, 0.477 MPa). The table is
//!   the bare power law 7.4 A^0.3 MN (seed 002 eq. 9, no area cap); tolerance: half a unit of
//!   the last printed digit (0.05 MN; 0.005 / 0.0005 MPa).
//! - ISO 19906 global crushing: models.md section 4; hand values at 1e-12 relative.
//! - Lindqvist (1989): models.md section 4. Hand-computed terms (python, double precision,
//!   values in the test) at 1e-9 relative. MT Uikku (models.md section 1) against the six
//!   Aalto level-ice tests of data/uikku_level_ice.csv (Hu & Zhou 2016, Table 3; copied
//!   below): only the models.md section 3 claim is asserted, "Lindqvist's submersion term
//!   alone (rho_i 910, mu 0.1) is 0.5-0.9 of the measured Uikku mean resistance in five of
//!   the six Aalto tests", read at the one-decimal precision it is stated in.
//! - Riska et al. (1997): models.md section 4; monotonic in v and h; hand value at 1e-9.
//! - Juva & Riska (2002) net thrust: models.md section 2 item 11; T(0) = T_B, T(v_ow) = 0
//!   (1e-12 relative to T_B); attained speed against a quadratic resistance with the
//!   closed-form root at 1e-9 relative.
//! - Characteristic length and Hertz (1884) floating plate: models.md sections 2 item 7
//!   and 3; seed 002 Table 3 ice (E 5.79 GPa, nu 0.3165), h = 1 m, k = rho_w g with
//!   rho_w = 1025 kg/m^3 (stated here: models.md does not fix rho_w for this check),
//!   g = 9.81: l = 15.2 m and w0 = 5.4 cm per MN, within the rounding of those figures
//!   (0.05 m; 0.05 cm).

use shipice::empirical::{
    attained_speed, characteristic_length, cone_indentation_force, cone_indentation_force_uncapped,
    flexural_rigidity, global_pressure, global_pressure_exponent, hertz_center_deflection,
    lindqvist, local_pressure_area, net_thrust, pressure_area_power_law, riska, riska_coefficients,
    LindqvistInput, RiskaInput, LINDQVIST_BENDING_CONSTANT,
};
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

// ------------------------------------------------------------------------------------
// ISO 19906

#[test]
fn iso_cone_table_fe_algorithms_4_8() {
    // (d [m], P [MPa], half-unit of P's last digit, F [MN]) from fe-algorithms.md s. 4.8.
    let table = [
        (0.5, 8.76, 0.005, 6.9),
        (1.0, 3.32, 0.005, 10.4),
        (2.0, 1.26, 0.005, 15.8),
        (3.0, 0.713, 0.0005, 20.2),
        (4.0, 0.477, 0.0005, 24.0),
    ];
    println!("d [m]  A [m2]   P law [MPa]  F law [MN]  F capped ISO [MN]  table F [MN]");
    for &(d, p_mpa, p_tol, f_mn) in &table {
        let a = PI * d * d;
        let p = pressure_area_power_law(a) / 1e6;
        let f = cone_indentation_force_uncapped(d) / 1e6;
        let fc = cone_indentation_force(d) / 1e6;
        println!("{d:5.1} {a:7.3} {p:12.4} {f:11.3} {fc:18.3} {f_mn:13.1}");
        assert!(
            (p - p_mpa).abs() <= p_tol + 1e-12,
            "P at d = {d}: {p} vs {p_mpa}"
        );
        assert!(
            (f - f_mn).abs() <= 0.05 + 1e-12,
            "F at d = {d}: {f} vs {f_mn}"
        );
        if a <= 10.0 {
            // Capped and bare curves agree below the ISO area limit.
            assert!(rel(fc, f) < 1e-14);
        } else {
            // Above it the capped ISO curve gives 1.48 MPa x A, not the table.
            assert!(rel(fc, 1.48 * a) < 1e-14);
            assert!(fc > f);
        }
    }
}

#[test]
fn iso_local_curve_at_the_area_limit() {
    // 7.4 x 10^-0.7 = 1.476494 MPa (power law kept at A = 10), 1.48 MPa just above.
    let at = local_pressure_area(10.0);
    let above = local_pressure_area(10.0 * (1.0 + 1e-12));
    assert!(rel(at, 1.476494113076971e6) < 1e-12, "{at}");
    assert_eq!(above, 1.48e6);
    let step = above - at;
    println!(
        "step at A = 10 m2: {step:.1} Pa ({:.3} %)",
        100.0 * step / at
    );
    assert!(step > 0.0 && step / at < 0.0025);
}

#[test]
fn iso_global_pressure_hand_values() {
    // n continuous at h = 1 m.
    assert!((global_pressure_exponent(1.0 - 1e-12) - -0.3).abs() < 1e-12);
    assert_eq!(global_pressure_exponent(1.0), -0.3);
    assert!((global_pressure_exponent(0.5) - -0.4).abs() < 1e-15);
    // C_R = 2.8 MPa (an input, not a claim about a region), python:
    // 2.8e6 * 0.5**-0.4 * 20**-0.16 = 2287732.438893806
    // 2.8e6 * 1.5**-0.3 * (10/1.5)**-0.16 = 1830228.2524075182
    assert!(rel(global_pressure(2.8e6, 0.5, 10.0), 2287732.438893806) < 1e-12);
    assert!(rel(global_pressure(2.8e6, 1.5, 10.0), 1830228.2524075182) < 1e-12);
}

// ------------------------------------------------------------------------------------
// Lindqvist

/// MT Uikku (models.md section 1) with E, sigma_f, h, v of one test.
/// Stated inputs: rho_w = 1025 kg/m^3, rho_i = 910, mu = 0.1, nu = 0.3, g = 9.81, L = 150 m.
fn uikku(h: f64, sigma_f: f64, e: f64, v: f64) -> LindqvistInput {
    LindqvistInput {
        thickness: h,
        flexural_strength: sigma_f,
        elastic_modulus: e,
        poisson_ratio: 0.3,
        ice_density: 910.0,
        water_density: 1025.0,
        gravity: 9.81,
        friction: 0.1,
        speed: v,
        length: 150.0,
        breadth: 21.0,
        draught: 9.5,
        stem_angle_rad: 30f64.to_radians(),
        waterline_angle_rad: 21f64.to_radians(),
    }
}

#[test]
fn lindqvist_terms_hand_computed() {
    // Uikku, test 301 ice: h 1.04 m, sigma_f 540 kPa, E 1474 MPa, v 0.2 m/s. Python (double):
    //   psi = atan(tan(30 deg)/sin(21 deg))                  = 1.015286824742471 rad
    //   Rc = 0.5*sf*h^2*(tan(phi)+mu*cos(phi)/cos(psi))/(1-mu*sin(phi)/cos(psi))
    //                                                        = 239242.85156161786 N
    //   Rb = 27/64*sf*B*h^1.5/sqrt(E/(12*(1-nu^2)*rw*g))
    //        *(tan(psi)+mu*cos(phi)/(sin(alpha)*cos(psi)))*(1+1/cos(psi))
    //                                                        = 262452.63404928974 N
    //   Rs = (rw-ri)*g*h*B*(T*(B+T)/(B+2T) + mu*(0.7L - T/tan(phi) - B/(4 tan(alpha))
    //        + T*cos(phi)*cos(psi)*sqrt(1/sin(phi)^2+1/tan(alpha)^2)))
    //                                                        = 398055.27117706026 N
    //   1+1.4 v/sqrt(g h) = 1.08766108828929, 1+9.4 v/sqrt(g L) = 1.0490092115856953
    //   R = (Rc+Rb)*1.08766... + Rs*1.04900...               = 963238.3040543618 N
    assert_eq!(LINDQVIST_BENDING_CONSTANT, 27.0 / 64.0);
    let r = lindqvist(&uikku(1.04, 540e3, 1474e6, 0.2));
    assert!(rel(r.crushing, 239242.85156161786) < 1e-9, "{r:?}");
    assert!(rel(r.bending, 262452.63404928974) < 1e-9, "{r:?}");
    assert!(rel(r.submersion, 398055.27117706026) < 1e-9, "{r:?}");
    assert!(rel(r.total, 963238.3040543618) < 1e-9, "{r:?}");
    assert!(
        rel(
            shipice::empirical::lindqvist::lindqvist_psi(30f64.to_radians(), 21f64.to_radians()),
            1.015286824742471
        ) < 1e-12
    );
}

/// data/uikku_level_ice.csv (Hu & Zhou 2016, Table 3; full scale):
/// (test, h [m], sigma_f [kPa], E [MPa], v [m/s], measured mean R [kN]).
const UIKKU_TESTS: [(u32, f64, f64, f64, f64, f64); 6] = [
    (301, 1.04, 540.0, 1474.0, 0.2, 540.0),
    (302, 1.04, 669.0, 1273.0, 0.5, 830.0),
    (303, 1.04, 592.0, 1390.0, 1.0, 780.0),
    (401, 0.63, 808.0, 1616.0, 0.2, 150.0),
    (402, 0.63, 1029.0, 2058.0, 0.5, 290.0),
    (403, 0.63, 903.0, 1805.0, 1.0, 390.0),
];

#[test]
fn lindqvist_uikku_aalto_table_and_submersion_share() {
    println!(
        "Uikku, Lindqvist (27/64), rho_w 1025, rho_i 910, mu 0.1, nu 0.3, L 150, B 21, T 9.5, \
         phi 30, alpha 21 deg"
    );
    println!(
        "test  h     v    meas[kN]  Rc[kN]  Rb[kN]  Rs[kN]  total[kN]  total/meas  Rs/meas  \
         Rs*(1+9.4v/sqrt(gL))/meas"
    );
    let (mut in_rounded, mut in_strict, mut in_rounded_dyn) = (0, 0, 0);
    for &(id, h, sf_kpa, e_mpa, v, meas_kn) in &UIKKU_TESTS {
        let i = uikku(h, sf_kpa * 1e3, e_mpa * 1e6, v);
        let r = lindqvist(&i);
        let meas = meas_kn * 1e3;
        let share = r.submersion / meas;
        let share_dyn = r.submersion
            * shipice::empirical::lindqvist::submersion_speed_factor(v, i.gravity, i.length)
            / meas;
        println!(
            "{id}  {h:.2}  {v:.1}  {meas_kn:8.0}  {:6.1}  {:6.1}  {:6.1}  {:9.1}  {:10.2}  \
             {share:7.3}  {share_dyn:7.3}",
            r.crushing / 1e3,
            r.bending / 1e3,
            r.submersion / 1e3,
            r.total / 1e3,
            r.total / meas,
        );
        // The claim is stated to one decimal ("0.5-0.9"): compare the ratio so rounded.
        let rounded = (share * 10.0).round() / 10.0;
        if (0.5..=0.9).contains(&rounded) {
            in_rounded += 1;
        }
        if (0.5..=0.9).contains(&share) {
            in_strict += 1;
        }
        let rounded_dyn = (share_dyn * 10.0).round() / 10.0;
        if (0.5..=0.9).contains(&rounded_dyn) {
            in_rounded_dyn += 1;
        }
    }
    println!(
        "Rs/meas in 0.5-0.9: {in_rounded} of 6 at one decimal, {in_strict} of 6 unrounded; \
         speed-corrected Rs: {in_rounded_dyn} of 6 at one decimal"
    );
    // models.md section 3: the submersion term alone is 0.5-0.9 of the measured mean in
    // five of the six tests.
    assert_eq!(in_rounded, 5, "models.md submersion-share claim");
}

// ------------------------------------------------------------------------------------
// Riska

fn riska_input(h: f64, v: f64) -> RiskaInput {
    // Illustrative Uikku-like particulars; L_par and L_bow are not Uikku data.
    RiskaInput {
        breadth: 21.0,
        length: 150.0,
        parallel_midbody_length: 70.0,
        bow_length: 40.0,
        draught: 9.5,
        thickness: h,
        stem_angle_rad: 30f64.to_radians(),
        speed: v,
    }
}

#[test]
fn riska_hand_value() {
    // Python: B 21, L 150, L_par 70, L_bow 40, T 9.5, h 1.04, phi 30 deg, v 1.0:
    //   C1 = 0.23*B*Lpar*h/(2T/B+1) + (1+0.021*30)*(4.58*B*h^2 + 1.47*Lbow*h^2 + 0.29*B*Lbow*h)
    //      = 870.78429984 kN
    //   C2 = (1+0.063*30)*(18.9*h^1.5 + 0.67*B*h) + 1.55*h*(1+1.2*T/B)*B^2/sqrt(L)
    //      = 189.77334624371775 kN s/m
    //   R  = (C1 + C2 v) * 1000 = 1060557.646083718 N
    let i = riska_input(1.04, 1.0);
    let (c1, c2) = riska_coefficients(&i);
    assert!(rel(c1, 870784.29984) < 1e-9, "{c1}");
    assert!(rel(c2, 189773.34624371775) < 1e-9, "{c2}");
    assert!(rel(riska(&i), 1060557.646083718) < 1e-9);
}

#[test]
fn riska_monotonic_in_speed_and_thickness() {
    let mut last = f64::NEG_INFINITY;
    for k in 0..=40 {
        let r = riska(&riska_input(1.0, 0.1 * k as f64));
        assert!(r > last, "speed step {k}");
        last = r;
    }
    let mut last = 0.0;
    for k in 1..=40 {
        let r = riska(&riska_input(0.05 * k as f64, 1.0));
        assert!(r > last, "thickness step {k}");
        last = r;
    }
}

// ------------------------------------------------------------------------------------
// Net thrust and attained speed

#[test]
fn net_thrust_end_points() {
    let (tb, vow) = (2.0e6, 8.23);
    assert_eq!(net_thrust(tb, vow, 0.0), tb);
    assert!(net_thrust(tb, vow, vow).abs() <= 1e-12 * tb);
    // Monotone decreasing on [0, v_ow].
    let mut last = f64::INFINITY;
    for k in 0..=50 {
        let t = net_thrust(tb, vow, vow * k as f64 / 50.0);
        assert!(t < last);
        last = t;
    }
}

#[test]
fn attained_speed_quadratic_resistance() {
    // R(v) = a + b v^2, T_net = T_B (1 - v/(3 v_ow) - (2/3)(v/v_ow)^2):
    // (2 T_B/(3 v_ow^2) + b) v^2 + (T_B/(3 v_ow)) v - (T_B - a) = 0, positive root.
    let (tb, vow, a, b): (f64, f64, f64, f64) = (2.0e6, 8.0, 0.6e6, 1.5e4);
    let qa = 2.0 * tb / (3.0 * vow * vow) + b;
    let qb = tb / (3.0 * vow);
    let qc = -(tb - a);
    let exact = (-qb + (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
    // Python: 5.195027296610935
    assert!(rel(exact, 5.195027296610935) < 1e-12);
    let v = attained_speed(tb, vow, |v| a + b * v * v).expect("moves");
    println!("attained speed {v} m/s, closed form {exact} m/s");
    assert!(rel(v, exact) < 1e-9);
    // Cannot move when R(0) >= T_B.
    assert_eq!(attained_speed(tb, vow, |v| tb + b * v * v), None);
    assert_eq!(attained_speed(tb, vow, |_| 2.0 * tb), None);
    // No resistance: the thrust law's end point.
    assert_eq!(attained_speed(tb, vow, |_| 0.0), Some(vow));
}

// ------------------------------------------------------------------------------------
// Plate on a Winkler base

#[test]
fn characteristic_length_and_hertz_seed002_ice() {
    let (e, nu, h, rho_w, g) = (5.79e9, 0.3165, 1.0, 1025.0, 9.81);
    let d = flexural_rigidity(e, nu, h);
    let l = characteristic_length(e, nu, h, rho_w, g);
    let w0 = hertz_center_deflection(1.0e6, e, nu, h, rho_w, g);
    println!(
        "D = {d:.6e} N m, l = {l:.4} m, w0 = {:.4} cm per MN",
        w0 * 100.0
    );
    assert!(rel(d, 5.79e9 / (12.0 * (1.0 - 0.3165 * 0.3165))) < 1e-15);
    assert!(rel(l, (d / (rho_w * g)).powf(0.25)) < 1e-15);
    assert!((l - 15.2).abs() <= 0.05, "l = {l}");
    assert!((w0 * 100.0 - 5.4).abs() <= 0.05, "w0 = {w0}");
}
