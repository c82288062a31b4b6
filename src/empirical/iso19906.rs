//! ISO 19906 (2010) ice pressures: local pressure-area curve, cone indentation force,
//! global crushing pressure.
//!
//! Source: ISO 19906:2010 (Arctic offshore structures) as quoted in models.md sections 3
//! ("Cone indentation") and 4, and the cone table of fe-algorithms.md section 4.8. The
//! standard itself was not read for this module. The local curve is Palmer et al.'s,
//! quoted by seed 002 (eq. 9) as `P = 7.4 A^-0.7` (MPa, m^2) without an upper area limit;
//! models.md adds the ISO limit (A <= 10 m^2, 1.48 MPa above).
//!
//! Two versions of the cone force are therefore given:
//! [`cone_indentation_force`] uses the capped ISO curve [`local_pressure_area`];
//! [`cone_indentation_force_uncapped`] uses the bare power law [`pressure_area_power_law`]
//! (`F = 7.4 (pi d^2)^0.3` MN), which is what seed 002 eq. 9, models.md's force expression
//! ("24.0 MN at d = 4 m") and the fe-algorithms.md table use. They agree while
//! `pi d^2 <= 10 m^2` (d <= 1.784 m) and differ above (at d = 4 m: 74.4 vs 24.0 MN).

/// Upper area limit of the ISO power law (m^2).
pub const ISO_LOCAL_AREA_LIMIT_M2: f64 = 10.0;
/// ISO local pressure above the area limit (Pa) (1.48 MPa).
pub const ISO_LOCAL_PRESSURE_ABOVE_LIMIT_PA: f64 = 1.48e6;

/// Bare pressure-area power law `P = 7.4 A^-0.7` (Pa), no area limit.
///
/// Source: seed 002 eq. (9) (Palmer et al., as included in ISO/CD 19906), P in MPa and A in
/// m^2 there; converted here: `area_m2` in m^2, result in Pa (x 1e6).
pub fn pressure_area_power_law(area_m2: f64) -> f64 {
    7.4e6 * area_m2.powf(-0.7)
}

/// ISO 19906 local pressure-area curve (Pa):
///
/// `P = 7.4 A^-0.7` MPa for `A <= 10 m^2`, `P = 1.48 MPa` for `A > 10 m^2`.
///
/// Source: models.md sections 3 ("Cone indentation") and 4; MPa in the source, Pa here.
///
/// Continuity: at A = 10 m^2 the power law gives `7.4 x 10^-0.7 = 1.47649 MPa`, so the curve
/// steps up by 0.0035 MPa (+0.24 %) just above 10 m^2. At exactly A = 10 m^2 the power-law
/// value (1.47649 MPa) is returned; for A > 10 m^2 the constant 1.48 MPa. The rounded 1.48
/// is kept as written (not replaced by the continuous 1.4765) because that is the quoted
/// ISO value. Non-positive areas give +infinity (power law) as the formula does.
pub fn local_pressure_area(area_m2: f64) -> f64 {
    if area_m2 <= ISO_LOCAL_AREA_LIMIT_M2 {
        pressure_area_power_law(area_m2)
    } else {
        ISO_LOCAL_PRESSURE_ABOVE_LIMIT_PA
    }
}

/// Nominal contact area of the 45-degree ice cone (base radius = height) at penetration d:
/// `A = pi d^2` (m^2) (models.md section 3 "Cone indentation"; fe-algorithms.md section 4.8).
pub fn cone_contact_area(penetration_m: f64) -> f64 {
    std::f64::consts::PI * penetration_m * penetration_m
}

/// ISO force on the flat plate indenting the 45-degree cone, with the capped ISO curve (N):
///
/// `F = P(A) A`, `A = pi d^2`, `P` = [`local_pressure_area`].
///
/// Source: models.md section 3 "Cone indentation". Note that above d = 1.784 m
/// (A > 10 m^2) this is `1.48 MPa x pi d^2`, not the table of fe-algorithms.md section 4.8
/// (which uses [`cone_indentation_force_uncapped`]).
pub fn cone_indentation_force(penetration_m: f64) -> f64 {
    let a = cone_contact_area(penetration_m);
    local_pressure_area(a) * a
}

/// Force on the 45-degree cone from the bare power law (N):
///
/// `F = 7.4 A^0.3` MN with `A = pi d^2` (models.md section 3: "the ISO force is
/// 7.4 (pi d^2)^0.3 MN (10.4 MN at d = 1 m, 24.0 MN at d = 4 m)"; fe-algorithms.md section 4.8
/// table; seed 002 eq. 9). MN in the source, N here. This is the curve seed 002 compares its
/// cone simulation with.
pub fn cone_indentation_force_uncapped(penetration_m: f64) -> f64 {
    let a = cone_contact_area(penetration_m);
    pressure_area_power_law(a) * a
}

/// Exponent of the ISO global crushing law: `n = -0.5 + h/5` for `h < 1 m`, else `-0.3`
/// (h in m; continuous at h = 1 m). Source: models.md section 4.
pub fn global_pressure_exponent(thickness: f64) -> f64 {
    if thickness < 1.0 {
        -0.5 + thickness / 5.0
    } else {
        -0.3
    }
}

/// ISO 19906 global ice crushing pressure (Pa):
///
/// `p_G = C_R (h / h1)^n (w / h)^-0.16`, `h1 = 1 m`, `n` = [`global_pressure_exponent`].
///
/// Source: models.md section 4. `c_r` ice strength coefficient C_R (Pa) (the standard quotes
/// it in MPa; pass Pa), `thickness` h (m), `width` w of the structure (m). Result in the
/// units of `c_r`, i.e. Pa.
pub fn global_pressure(c_r: f64, thickness: f64, width: f64) -> f64 {
    let n = global_pressure_exponent(thickness);
    c_r * thickness.powf(n) * (width / thickness).powf(-0.16)
}

/// ISO 19906 global crushing force `F_G = p_G w h` (N) (models.md section 4; ISO 19906).
pub fn global_crushing_force(c_r: f64, thickness: f64, width: f64) -> f64 {
    global_pressure(c_r, thickness, width) * width * thickness
}
