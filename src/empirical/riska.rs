//! Riska et al. (1997) level-ice resistance `R = C1 + C2 v`.
//!
//! Source: K. Riska, M. Wilhelmson, K. Englund, T. Leiviskä (1997), "Performance of
//! merchant vessels in ice in the Baltic", Winter Navigation Research Board report 52
//! (bibliographic details from memory); in the form written in models.md section 4. The
//! original report was not read for this module. The coefficients f1..f4 are in kN/m^3
//! and g1..g3 in kN s/m per the appropriate power of m, so that `C1` comes out in kN and
//! `C2` in kN s/m when lengths are in m; the functions here multiply by 1000 and return
//! N and N s/m. The stem angle enters in degrees; the functions take radians and convert
//! inside.

use serde::{Deserialize, Serialize};

/// f1..f4 of Riska et al. (1997) (kN/m^3) (models.md section 4).
pub const RISKA_F: [f64; 4] = [0.23, 4.58, 1.47, 0.29];
/// g1..g3 of Riska et al. (1997) (kN s/m^(2.5)), (kN s/m^3), (kN s/m^(3.5)) (models.md section 4).
pub const RISKA_G: [f64; 3] = [18.9, 0.67, 1.55];

/// Inputs of [`riska`], all SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RiskaInput {
    /// Moulded breadth B (m).
    pub breadth: f64,
    /// Ship length L (m).
    pub length: f64,
    /// Length of the parallel midbody L_par (m).
    pub parallel_midbody_length: f64,
    /// Length of the bow L_bow (m).
    pub bow_length: f64,
    /// Draught T (m).
    pub draught: f64,
    /// Level-ice thickness h (m).
    pub thickness: f64,
    /// Stem angle phi (rad) (converted to degrees inside the formula).
    pub stem_angle_rad: f64,
    /// Ship speed v (m/s).
    pub speed: f64,
}

/// Riska et al. (1997) coefficients `(C1, C2)` in N and N s/m.
///
/// ```text
/// C1 = f1 B L_par h / (2T/B + 1) + (1 + 0.021 phi)(f2 B h^2 + f3 L_bow h^2 + f4 B L_bow h)
/// C2 = (1 + 0.063 phi)(g1 h^1.5 + g2 B h) + g3 h (1 + 1.2 T/B) B^2 / sqrt(L)
/// ```
///
/// phi in degrees (converted here from `stem_angle_rad`), lengths in m; the source gives
/// C1 in kN and C2 in kN s/m, both multiplied by 1000 here. Source: models.md section 4.
pub fn riska_coefficients(i: &RiskaInput) -> (f64, f64) {
    let [f1, f2, f3, f4] = RISKA_F;
    let [g1, g2, g3] = RISKA_G;
    let (b, l, t, h) = (i.breadth, i.length, i.draught, i.thickness);
    let (lpar, lbow) = (i.parallel_midbody_length, i.bow_length);
    let phi_deg = i.stem_angle_rad.to_degrees();
    let c1_kn = f1 * b * lpar * h / (2.0 * t / b + 1.0)
        + (1.0 + 0.021 * phi_deg) * (f2 * b * h * h + f3 * lbow * h * h + f4 * b * lbow * h);
    let c2_kn = (1.0 + 0.063 * phi_deg) * (g1 * h.powf(1.5) + g2 * b * h)
        + g3 * h * (1.0 + 1.2 * t / b) * b * b / l.sqrt();
    (c1_kn * 1e3, c2_kn * 1e3)
}

/// Riska et al. (1997) level-ice resistance `R = C1 + C2 v` (N).
///
/// See [`riska_coefficients`] for C1 and C2 (models.md section 4; kN and kN s/m in the
/// source, converted to N here; stem angle in degrees inside the formula).
pub fn riska(i: &RiskaInput) -> f64 {
    let (c1, c2) = riska_coefficients(i);
    c1 + c2 * i.speed
}
