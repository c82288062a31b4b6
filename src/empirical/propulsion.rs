//! Net thrust in ice and attained speed (Juva & Riska 2002).
//!
//! Source: M. Juva, K. Riska (2002), "On the power requirement in the Finnish-Swedish ice
//! class rules", Winter Navigation Research Board report 53 (bibliographic details from
//! memory); in the form of models.md section 2 item 11. The original report was not read
//! for this module.

/// Net thrust available in ice (N):
///
/// `T_net(v) = T_B (1 - v/(3 v_ow) - (2/3) (v/v_ow)^2)`
///
/// Source: models.md section 2 item 11 (Juva & Riska 2002). `bollard_pull` T_B (N),
/// `open_water_speed` v_ow (m/s) (open-water speed at the same power), `v` ship speed (m/s).
/// `T_net(0) = T_B` and `T_net(v_ow) = T_B (1 - 1/3 - 2/3) = 0`. The law is meant for
/// `0 <= v <= v_ow`; outside that range the polynomial is evaluated as is (negative
/// above v_ow).
pub fn net_thrust(bollard_pull: f64, open_water_speed: f64, v: f64) -> f64 {
    let r = v / open_water_speed;
    bollard_pull * (1.0 - r / 3.0 - 2.0 / 3.0 * r * r)
}

/// Attained speed in ice (m/s): the speed on `[0, v_ow]` where `R(v) = T_net(v)`.
///
/// Solved by bisection on `f(v) = T_net(v) - R(v)` (models.md section 2 item 11: "Attained
/// speed = where mean resistance equals T_net"). `resistance` is the total resistance
/// R(v) (N) (ice + open water, whatever model the caller states), `bollard_pull` T_B (N),
/// `v_ow` (m/s).
///
/// Returns
/// - `None` if the ship cannot move: `R(0) >= T_B` (including equality: it stays at rest),
///   or any evaluation is not finite, or the inputs are not positive and finite;
/// - `Some(v_ow)` if `R(v_ow) <= 0` (no crossing inside the range of the thrust law);
/// - otherwise `Some(v)` with `|bracket| <= 1e-12 v_ow`. If `T_net - R` changes sign more
///   than once (a resistance curve that is not monotone), bisection returns one of the
///   crossings, not necessarily the lowest.
pub fn attained_speed(
    bollard_pull: f64,
    v_ow: f64,
    resistance: impl Fn(f64) -> f64,
) -> Option<f64> {
    if !(bollard_pull.is_finite() && bollard_pull > 0.0 && v_ow.is_finite() && v_ow > 0.0) {
        return None;
    }
    let f = |v: f64| net_thrust(bollard_pull, v_ow, v) - resistance(v);
    let f_lo = f(0.0);
    if !f_lo.is_finite() || f_lo <= 0.0 {
        return None;
    }
    let f_hi = f(v_ow);
    if !f_hi.is_finite() {
        return None;
    }
    if f_hi >= 0.0 {
        return Some(v_ow);
    }
    let (mut lo, mut hi) = (0.0_f64, v_ow);
    let tol = 1e-12 * v_ow;
    for _ in 0..200 {
        if hi - lo <= tol {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let fm = f(mid);
        if !fm.is_finite() {
            return None;
        }
        if fm > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}
