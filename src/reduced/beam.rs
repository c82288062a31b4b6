//! Dynamic bending of the ice edge: a semi-infinite beam on a Winkler foundation with the
//! inertia of the ice and of the water under it, whose free edge is pushed down at a constant
//! rate. The dynamic bending criterion (`bending::Criterion::Dynamic`) takes from it how the
//! failure load and the distance of the crack from the edge change with the loading rate, in
//! the spirit of Tan et al. (2014, seed 003) after Varsta (1983): failure load rising and piece
//! size falling with the normal velocity.
//!
//! # Model (stated here; the seed does not give its law)
//! Per unit width: D w'''' + m w_tt + k w = 0 on x > 0, with D the plate rigidity
//! E h^3 / (12 (1 - nu^2)), k = rho_w g, m = rho_i h + rho_w lc (ice plus the added mass of deep
//! water under a deflection that decays over lc: the added mass of a wavenumber-1/lc surface
//! deflection is rho_w lc). Edge: no moment, and a load rising at the rate k_e w_dot, k_e the
//! static edge stiffness (the crushing force grows as the hull advances; a prescribed edge
//! velocity jump would instead give the Euler-Bernoulli beam an infinite edge curvature at
//! once). Failure when the largest |curvature| reaches that of the static failure,
//! kappa_f = 2 sigma_f / (E' h).
//! Scales: x by lc = (D/k)^(1/4), t by sqrt(m/k), w by the static edge deflection at failure
//!   w_f = kappa_f lc^2 / c_k,  c_k = e^(-pi/4) sin(pi/4) = 0.3224 (Hetenyi 1946),
//! which leaves w'''' + w_tt + w = 0 with one parameter, the rate number
//!   Pi = w_dot sqrt(m / k) / w_f.
//! Static limit (Pi -> 0): w = e^(-x/sqrt 2) cos(x/sqrt 2), edge load 1/sqrt 2, largest
//! curvature 0.3224 at x = pi/(2 sqrt 2) = 1.1107; the static beam fails at t = 1/Pi. The table
//! holds, for a range of Pi, the edge load at failure over the static one (Pi t_f) and the crack
//! distance over the static one.
//!
//! # Numerics
//! Central differences, h = 0.05, beam length 12 (the static deflection has decayed to 2e-4),
//! ghost nodes for w'' = 0 at both ends and w = 0 at the far end, dt = 0.8 h^2/2 (the explicit
//! limit of the fourth-order operator is h^2/2); the edge load enters through the second ghost
//! node (the shear by central differences).

use std::sync::OnceLock;

/// Hetenyi's constant: the largest curvature of the static semi-infinite beam per unit edge
/// deflection, in lc units.
pub const STATIC_CURVATURE: f64 = 0.322_396_941_945;
/// Static edge load per unit edge deflection (lc units): 1/sqrt 2.
pub const STATIC_LOAD: f64 = std::f64::consts::FRAC_1_SQRT_2;
/// Static crack distance from the edge, in lc: pi / (2 sqrt 2).
pub const STATIC_CRACK_DISTANCE: f64 = 1.110_720_734_539_591_6;

/// Failure of the edge-loaded beam at rate number Pi.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamFailure {
    pub rate: f64,
    /// Edge load at failure over the static failure load.
    pub load_ratio: f64,
    /// Distance of the largest curvature from the edge over the static one.
    pub distance_ratio: f64,
}

/// Solves the beam at rate number `rate` (module header) until it fails.
pub fn failure(rate: f64) -> BeamFailure {
    const H: f64 = 0.05;
    const LENGTH: f64 = 12.0;
    let n = (LENGTH / H).round() as usize;
    let dt = 0.8 * H * H / 2.0;
    let h4 = H.powi(4);
    let mut w = vec![0.0; n + 1];
    let mut w_old = vec![0.0; n + 1];
    let mut next = vec![0.0; n + 1];
    let mut t = 0.0;
    loop {
        // Edge load P = Pi t / sqrt 2 (the static beam fails at t = 1/Pi). Ghosts at the edge:
        // w'' = 0 gives w[-1] = 2 w0 - w1; the shear w''' = P gives w[-2].
        let load = STATIC_LOAD * rate * t;
        let g1 = 2.0 * w[0] - w[1];
        let g2 = w[2] - 2.0 * w[1] + 2.0 * g1 - 2.0 * H * H * H * load;
        // Far end: w = 0, w'' = 0 (ghost -w[n-1]).
        let at = |w: &[f64], i: isize| -> f64 {
            match i {
                -2 => g2,
                -1 => g1,
                i if i as usize > n => -w[n - 1],
                i => w[i as usize],
            }
        };
        for i in 0..n {
            let ii = i as isize;
            let d4 = (at(&w, ii - 2) - 4.0 * at(&w, ii - 1) + 6.0 * w[i] - 4.0 * at(&w, ii + 1) + at(&w, ii + 2)) / h4;
            next[i] = 2.0 * w[i] - w_old[i] - dt * dt * (d4 + w[i]);
        }
        next[n] = 0.0;
        t += dt;
        // Rotate: old <- w <- next (next is overwritten on the next pass).
        std::mem::swap(&mut w_old, &mut w);
        std::mem::swap(&mut w, &mut next);
        let g1 = 2.0 * w[0] - w[1];
        let curvature = |i: usize| {
            let left = if i == 0 { g1 } else { w[i - 1] };
            (left - 2.0 * w[i] + w[i + 1]) / (H * H)
        };
        let (mut k_max, mut i_max) = (0.0f64, 0usize);
        for i in 1..n {
            let k = curvature(i).abs();
            if k > k_max {
                k_max = k;
                i_max = i;
            }
        }
        if k_max >= STATIC_CURVATURE || t > 50.0 / rate.max(1e-3) {
            return BeamFailure { rate, load_ratio: rate * t, distance_ratio: i_max as f64 * H / STATIC_CRACK_DISTANCE };
        }
    }
}

/// Rate numbers of the table: 0 (static, solved at Pi = 1e-3) and log-spaced 0.01 .. 30.
const TABLE_RATES: [f64; 15] = [0.001, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 10.0, 30.0];

/// The failure table, computed once per process (about 0.3 s).
pub fn table() -> &'static [BeamFailure] {
    static TABLE: OnceLock<Vec<BeamFailure>> = OnceLock::new();
    TABLE.get_or_init(|| TABLE_RATES.iter().map(|&r| failure(r)).collect())
}

/// Load and distance ratios at rate number `rate`, interpolated linearly in log(Pi) and held
/// constant outside the table (below 1e-3 the static values 1, 1 up to the solver's error).
pub fn ratios(rate: f64) -> (f64, f64) {
    let t = table();
    let r = rate.abs();
    if r <= t[0].rate {
        return (t[0].load_ratio, t[0].distance_ratio);
    }
    for w in t.windows(2) {
        if r <= w[1].rate {
            let s = (r.ln() - w[0].rate.ln()) / (w[1].rate.ln() - w[0].rate.ln());
            return (
                w[0].load_ratio + s * (w[1].load_ratio - w[0].load_ratio),
                w[0].distance_ratio + s * (w[1].distance_ratio - w[0].distance_ratio),
            );
        }
    }
    let last = t[t.len() - 1];
    (last.load_ratio, last.distance_ratio)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hetenyi (1946): a slowly pushed edge fails at load 1/sqrt 2 with the crack at
    /// pi/(2 sqrt 2) lc. The finite-difference solution at Pi = 1e-3 reproduces both within
    /// 2 % (h = 0.05: the O(h) one-sided shear and the node spacing of the crack position).
    #[test]
    fn quasi_static_limit_is_hetenyi() {
        let f = failure(1e-3);
        assert!((f.load_ratio - 1.0).abs() < 0.02, "load ratio {}", f.load_ratio);
        assert!((f.distance_ratio - 1.0).abs() < 0.05, "distance ratio {}", f.distance_ratio);
    }

    /// Seed 003's trend: faster loading, higher failure load and a crack nearer the edge.
    #[test]
    fn faster_loading_raises_the_load_and_shortens_the_piece() {
        let (slow, fast) = (failure(0.05), failure(2.0));
        assert!(fast.load_ratio > slow.load_ratio * 1.1, "{slow:?} {fast:?}");
        assert!(fast.distance_ratio < slow.distance_ratio, "{slow:?} {fast:?}");
    }

    #[test]
    fn static_constants() {
        let c = (-std::f64::consts::FRAC_PI_4).exp() * std::f64::consts::FRAC_PI_4.sin();
        assert!((c - STATIC_CURVATURE).abs() < 1e-12);
    }
}
