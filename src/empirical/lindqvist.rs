//! Lindqvist (1989) level-ice resistance: crushing, bending and submersion.
//!
//! Source: G. Lindqvist (1989), "A straightforward method for calculation of ice resistance
//! of ships", POAC'89, Luleå (bibliographic details from memory); in the form written in
//! models.md section 4 ("Closed-form references for cross-checks"). The original paper
//! was not read for this module; the implemented form is exactly the models.md one,
//! including its 27/64 bending constant and its bending bracket
//! `(tan psi + mu cos phi/(sin alpha cos psi)) (1 + 1/cos psi)`.
//! models.md notes that the constant also circulates as 37/64 and that the bending
//! bracket circulates in another form; neither alternative is implemented.
//!
//! In this project the submersion term is also the floe-clearing resistance of the
//! reduced (crushing-bending cycle) mode, models.md section 2 item 9.

use serde::{Deserialize, Serialize};

/// Constant of the Lindqvist bending term, `27/64` (models.md section 4).
///
/// The same constant circulates as `37/64` in secondary sources; models.md flags the
/// ambiguity and writes 27/64, which is what is implemented. Changing it to 37/64 raises
/// the bending term (only) by a factor 37/27 = 1.370.
pub const LINDQVIST_BENDING_CONSTANT: f64 = 27.0 / 64.0;

/// Coefficient of the breaking (crushing + bending) speed factor `1 + 1.4 v / sqrt(g h)`.
pub const LINDQVIST_BREAKING_SPEED_COEFF: f64 = 1.4;

/// Coefficient of the submersion speed factor `1 + 9.4 v / sqrt(g L)`.
pub const LINDQVIST_SUBMERSION_SPEED_COEFF: f64 = 9.4;

/// Inputs of [`lindqvist`], all SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LindqvistInput {
    /// Level-ice thickness h (m).
    pub thickness: f64,
    /// Flexural strength of the ice sigma_f (Pa).
    pub flexural_strength: f64,
    /// Young's modulus of the ice sheet E (Pa).
    pub elastic_modulus: f64,
    /// Poisson's ratio of the ice nu (-).
    pub poisson_ratio: f64,
    /// Ice density rho_i (kg/m^3).
    pub ice_density: f64,
    /// Water density rho_w (kg/m^3).
    pub water_density: f64,
    /// Gravitational acceleration g (m/s^2).
    pub gravity: f64,
    /// Ice-hull friction coefficient mu (-).
    pub friction: f64,
    /// Ship speed v (m/s).
    pub speed: f64,
    /// Ship length L (m) (waterline / between perpendiculars).
    pub length: f64,
    /// Moulded breadth B (m).
    pub breadth: f64,
    /// Draught T (m).
    pub draught: f64,
    /// Stem angle phi (rad), measured from the horizontal at the centreline.
    pub stem_angle_rad: f64,
    /// Waterline (entrance) angle alpha (rad), measured from the centreline.
    pub waterline_angle_rad: f64,
}

/// Components of the Lindqvist resistance (N).
///
/// `crushing`, `bending` and `submersion` are the speed-independent (v = 0) terms;
/// `total` applies the speed factors:
/// `total = (crushing + bending)(1 + 1.4 v/sqrt(g h)) + submersion (1 + 9.4 v/sqrt(g L))`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LindqvistResistance {
    /// R_c, crushing at the stem (N) (static).
    pub crushing: f64,
    /// R_b, bending (N) (static).
    pub bending: f64,
    /// R_s, submersion (buoyancy + friction of the submerged floes) (N) (static).
    pub submersion: f64,
    /// R, total with the speed factors (N).
    pub total: f64,
}

/// Normal angle `psi = atan(tan(phi) / sin(alpha))` (rad) (models.md section 4).
pub fn lindqvist_psi(stem_angle_rad: f64, waterline_angle_rad: f64) -> f64 {
    (stem_angle_rad.tan() / waterline_angle_rad.sin()).atan()
}

/// Breaking speed factor `1 + 1.4 v / sqrt(g h)` (-) (models.md section 4).
/// `v` (m/s), `g` (m/s^2), `h` ice thickness (m).
pub fn breaking_speed_factor(v: f64, g: f64, h: f64) -> f64 {
    1.0 + LINDQVIST_BREAKING_SPEED_COEFF * v / (g * h).sqrt()
}

/// Submersion speed factor `1 + 9.4 v / sqrt(g L)` (-) (models.md section 4).
/// `v` (m/s), `g` (m/s^2), `l` ship length (m).
pub fn submersion_speed_factor(v: f64, g: f64, l: f64) -> f64 {
    1.0 + LINDQVIST_SUBMERSION_SPEED_COEFF * v / (g * l).sqrt()
}

/// Lindqvist (1989) level-ice resistance, in the form of models.md section 4 (N).
///
/// With `psi = atan(tan(phi)/sin(alpha))`:
///
/// ```text
/// R_c = 0.5 sigma_f h^2 (tan(phi) + mu cos(phi)/cos(psi)) / (1 - mu sin(phi)/cos(psi))
/// R_b = (27/64) sigma_f B h^1.5 / sqrt(E / (12 (1 - nu^2) rho_w g))
///       * (tan(psi) + mu cos(phi)/(sin(alpha) cos(psi))) * (1 + 1/cos(psi))
/// R_s = (rho_w - rho_i) g h B [ T (B + T)/(B + 2T)
///       + mu (0.7 L - T/tan(phi) - B/(4 tan(alpha))
///             + T cos(phi) cos(psi) sqrt(1/sin(phi)^2 + 1/tan(alpha)^2)) ]
/// R   = (R_c + R_b)(1 + 1.4 v/sqrt(g h)) + R_s (1 + 9.4 v/sqrt(g L))
/// ```
///
/// All inputs SI (Pa, m, kg/m^3, m/s, rad); the formula is dimensionally consistent in SI,
/// so no unit conversion is done. The bending constant is [`LINDQVIST_BENDING_CONSTANT`]
/// (27/64, see its note on 37/64).
pub fn lindqvist(i: &LindqvistInput) -> LindqvistResistance {
    let h = i.thickness;
    let sf = i.flexural_strength;
    let mu = i.friction;
    let g = i.gravity;
    let (b, t, l) = (i.breadth, i.draught, i.length);
    let phi = i.stem_angle_rad;
    let alpha = i.waterline_angle_rad;
    let psi = lindqvist_psi(phi, alpha);
    let (sphi, cphi, tphi) = (phi.sin(), phi.cos(), phi.tan());
    let (salpha, talpha) = (alpha.sin(), alpha.tan());
    let (cpsi, tpsi) = (psi.cos(), psi.tan());

    let crushing = 0.5 * sf * h * h * (tphi + mu * cphi / cpsi) / (1.0 - mu * sphi / cpsi);

    let nu = i.poisson_ratio;
    let stiffness_len = (i.elastic_modulus / (12.0 * (1.0 - nu * nu) * i.water_density * g)).sqrt();
    let bending = LINDQVIST_BENDING_CONSTANT * sf * b * h.powf(1.5) / stiffness_len
        * (tpsi + mu * cphi / (salpha * cpsi))
        * (1.0 + 1.0 / cpsi);

    let friction_len = 0.7 * l - t / tphi - b / (4.0 * talpha)
        + t * cphi * cpsi * (1.0 / (sphi * sphi) + 1.0 / (talpha * talpha)).sqrt();
    let submersion = (i.water_density - i.ice_density)
        * g
        * h
        * b
        * (t * (b + t) / (b + 2.0 * t) + mu * friction_len);

    let total = (crushing + bending) * breaking_speed_factor(i.speed, g, h)
        + submersion * submersion_speed_factor(i.speed, g, l);

    LindqvistResistance {
        crushing,
        bending,
        submersion,
        total,
    }
}
