//! Closed-form and semi-empirical references for cross-checks (models.md section 4).
//!
//! Everything here is a plain function of its inputs, in SI units (m, s, kg, N, Pa, rad)
//! in and out. Where the original formula is written in other units (kN, MPa, degrees)
//! the conversion is done inside the function and said so in its doc comment.
//!
//! | Item | Source | Here |
//! |---|---|---|
//! | Level-ice resistance, crushing + bending + submersion | Lindqvist (1989), models.md s. 4 | [`lindqvist()`] |
//! | Level-ice resistance, `R = C1 + C2 v` | Riska et al. (1997), models.md s. 4 | [`riska()`] |
//! | Local pressure-area, cone indentation, global crushing | ISO 19906 (2010), models.md s. 3-4 | [`iso19906`] |
//! | Net thrust in ice, attained speed | Juva & Riska (2002), models.md s. 2 item 11 | [`propulsion`] |
//! | Plate on a Winkler base: D, characteristic length, Hertz deflection | models.md s. 2 item 7, s. 3 | this file |
//!
//! None of these is fitted to anything by this crate: constants are those of the cited
//! forms, and the tests in `tests/empirical_closed_forms.rs` state which reference each
//! check comes from.

pub mod iso19906;
pub mod lindqvist;
pub mod propulsion;
pub mod riska;

pub use iso19906::{
    cone_indentation_force, cone_indentation_force_uncapped, global_crushing_force,
    global_pressure, global_pressure_exponent, local_pressure_area, pressure_area_power_law,
};
pub use lindqvist::{lindqvist, LindqvistInput, LindqvistResistance, LINDQVIST_BENDING_CONSTANT};
pub use propulsion::{attained_speed, net_thrust};
pub use riska::{riska, riska_coefficients, RiskaInput};

/// Flexural rigidity of an elastic plate (ice sheet), N m:
///
/// `D = E h^3 / (12 (1 - nu^2))`
///
/// Source: models.md section 3, "Floating plate (Hertz 1884)"; classical Kirchhoff plate.
/// `e` Young's modulus (Pa), `nu` Poisson's ratio (-), `h` thickness (m).
pub fn flexural_rigidity(e: f64, nu: f64, h: f64) -> f64 {
    e * h.powi(3) / (12.0 * (1.0 - nu * nu))
}

/// Characteristic length of a floating ice sheet (plate on a Winkler base `k = rho_w g`), m:
///
/// `l = (E h^3 / (12 (1 - nu^2) rho_w g))^(1/4) = (D / k)^(1/4)`
///
/// Source: models.md section 2 item 7 (crack radius `R = Cl lc (1 + Cv vn)`) and section 3
/// (Winkler foundation `k = rho_w g`).
/// `e` (Pa), `nu` (-), `h` (m), `rho_w` water density (kg/m^3), `g` (m/s^2).
pub fn characteristic_length(e: f64, nu: f64, h: f64, rho_w: f64, g: f64) -> f64 {
    (flexural_rigidity(e, nu, h) / (rho_w * g)).powf(0.25)
}

/// Centre deflection of an infinite floating plate under a point load (Hertz 1884), m:
///
/// `w0 = P / (8 sqrt(k D))`, `k = rho_w g`, `D` from [`flexural_rigidity`].
///
/// Source: models.md section 3, "Verification references", floating plate.
/// `load` P (N), `e` (Pa), `nu` (-), `h` (m), `rho_w` (kg/m^3), `g` (m/s^2).
pub fn hertz_center_deflection(load: f64, e: f64, nu: f64, h: f64, rho_w: f64, g: f64) -> f64 {
    let k = rho_w * g;
    load / (8.0 * (k * flexural_rigidity(e, nu, h)).sqrt())
}
