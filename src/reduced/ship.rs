//! The ship as a rigid body for the reduced mode (seed 003 eq. 2; seed 001 1.2):
//!   (M + A) r'' + B r' + C r = F
//! in ship axes (x forward, y port, z up; roll, pitch, yaw right-handed about them, so positive
//! pitch is bow down), r = (surge, sway, heave, roll, pitch, yaw). Linear, as in seed 003: no
//! Coriolis or centripetal terms, small roll and pitch, the waterline polygon taken at the
//! design draught whatever the heave and trim. Any subset of the DOFs can be fixed (the
//! reduced-order variants of seed 001); a fixed DOF moves at its prescribed velocity (the tow
//! speed in surge for a towed ship, 0 otherwise).
//!
//! # Constants (docs/reduced-model.md)
//! M = rho_w V (mass of the displaced water); radii of gyration k_xx = 0.35 B, k_yy = k_zz =
//! 0.25 L (customary ship values, e.g. ITTC 7.5-02-07-04.1). Added mass, constant, from
//! strip-theory estimates with unit section coefficients: A11 = 0.05 M (surge, typical 2-7 %);
//! A22 = rho_w pi T^2 L / 2 (a flat plate of draught T at the free surface); A33 =
//! rho_w pi B^2 L / 8 (a half circle of diameter B); A44 = 0.2 I_xx; A55 = A33 L^2 / 12,
//! A66 = A22 L^2 / 12 (uniform distribution along L). Damping B = 2 zeta sqrt((M + A) C) on
//! heave, roll and pitch with the damping ratio zeta of the case (seed 003 has B = 0; a small
//! zeta keeps free heave and pitch from ringing for ever), zero on surge, sway and yaw.
//! C from the hull's hydrostatics (`hull::hydrostatics`), about the centre of gravity.

/// DOF indices.
pub const SURGE: usize = 0;
pub const SWAY: usize = 1;
pub const HEAVE: usize = 2;
pub const ROLL: usize = 3;
pub const PITCH: usize = 4;
pub const YAW: usize = 5;
pub const DOF_NAMES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

#[derive(Debug, Clone, PartialEq)]
pub struct ShipModel {
    pub mass: f64,
    /// Diagonal of M + A.
    pub inertia: [f64; 6],
    /// Added-mass diagonal A.
    pub added_mass: [f64; 6],
    pub damping: [f64; 6],
    /// Hydrostatic restoring matrix C about the centre of gravity.
    pub restoring: [[f64; 6]; 6],
    pub free: [bool; 6],
    /// Velocity of the fixed DOFs (ship axes).
    pub prescribed: [f64; 6],
}

/// Position (X, Y, heave, roll, pitch, yaw; X and Y in global axes) and velocity (ship axes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ShipState {
    pub position: [f64; 6],
    pub velocity: [f64; 6],
}

/// Particulars the mass model needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassInput {
    pub volume: f64,
    pub length: f64,
    pub breadth: f64,
    pub draught: f64,
    pub water_density: f64,
    pub damping_ratio: f64,
}

impl ShipModel {
    /// Mass, added mass and damping (module header) with the restoring matrix `c`.
    pub fn new(m: &MassInput, restoring: [[f64; 6]; 6], free: [bool; 6], prescribed: [f64; 6]) -> ShipModel {
        let mass = m.water_density * m.volume;
        let (l, b, t, rho) = (m.length, m.breadth, m.draught, m.water_density);
        let pi = std::f64::consts::PI;
        let rigid = [mass, mass, mass, mass * (0.35 * b).powi(2), mass * (0.25 * l).powi(2), mass * (0.25 * l).powi(2)];
        let a22 = rho * pi * t * t * l / 2.0;
        let a33 = rho * pi * b * b * l / 8.0;
        let added_mass = [0.05 * mass, a22, a33, 0.2 * rigid[ROLL], a33 * l * l / 12.0, a22 * l * l / 12.0];
        let mut inertia = [0.0; 6];
        let mut damping = [0.0; 6];
        for i in 0..6 {
            inertia[i] = rigid[i] + added_mass[i];
        }
        for i in [HEAVE, ROLL, PITCH] {
            damping[i] = 2.0 * m.damping_ratio * (inertia[i] * restoring[i][i].max(0.0)).sqrt();
        }
        ShipModel { mass, inertia, added_mass, damping, restoring, free, prescribed }
    }

    /// Natural period of an uncoupled DOF, 2 pi sqrt((M + A) / C), s (infinite without C).
    pub fn natural_period(&self, dof: usize) -> f64 {
        let c = self.restoring[dof][dof];
        if c > 0.0 {
            std::f64::consts::TAU * (self.inertia[dof] / c).sqrt()
        } else {
            f64::INFINITY
        }
    }

    /// Acceleration (ship axes) under generalised force `f` (ship axes).
    pub fn acceleration(&self, s: &ShipState, f: &[f64; 6]) -> [f64; 6] {
        let r = [0.0, 0.0, s.position[HEAVE], s.position[ROLL], s.position[PITCH], 0.0];
        let mut a = [0.0; 6];
        for i in 0..6 {
            if self.free[i] {
                let restoring: f64 = (0..6).map(|j| self.restoring[i][j] * r[j]).sum();
                a[i] = (f[i] - self.damping[i] * s.velocity[i] - restoring) / self.inertia[i];
            }
        }
        a
    }

    /// The state after dt with accelerations a0 at the start and a1 at the end (trapezoidal
    /// rule on velocity and position; the plan position follows the heading).
    pub fn advance(&self, s0: &ShipState, a0: &[f64; 6], a1: &[f64; 6], dt: f64) -> ShipState {
        let mut v1 = [0.0; 6];
        for i in 0..6 {
            v1[i] = if self.free[i] { s0.velocity[i] + 0.5 * dt * (a0[i] + a1[i]) } else { self.prescribed[i] };
        }
        let v0 = s0.velocity;
        let mut p = s0.position;
        let psi0 = p[YAW];
        let psi1 = psi0 + 0.5 * dt * (v0[YAW] + v1[YAW]);
        let earth = |v: &[f64; 6], psi: f64| {
            let (sn, cs) = psi.sin_cos();
            [v[SURGE] * cs - v[SWAY] * sn, v[SURGE] * sn + v[SWAY] * cs]
        };
        let (e0, e1) = (earth(&v0, psi0), earth(&v1, psi1));
        p[0] += 0.5 * dt * (e0[0] + e1[0]);
        p[1] += 0.5 * dt * (e0[1] + e1[1]);
        for i in [HEAVE, ROLL, PITCH] {
            p[i] += 0.5 * dt * (v0[i] + v1[i]);
        }
        p[YAW] = psi1;
        ShipState { position: p, velocity: v1 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Free heave of a box barge 100 x 20 x 5 m released 0.1 m down: period 2 pi sqrt((M + A33) / C33).
    #[test]
    fn free_heave_period_of_a_box_barge() {
        let m = MassInput { volume: 100.0 * 20.0 * 5.0, length: 100.0, breadth: 20.0, draught: 5.0, water_density: 1025.0, damping_ratio: 0.0 };
        let mut c = [[0.0; 6]; 6];
        c[HEAVE][HEAVE] = 1025.0 * 9.81 * 2000.0;
        let mut free = [false; 6];
        free[HEAVE] = true;
        let ship = ShipModel::new(&m, c, free, [0.0; 6]);
        let period = ship.natural_period(HEAVE);
        let dt = period / 2000.0;
        let mut s = ShipState::default();
        s.position[HEAVE] = -0.1;
        let mut a = ship.acceleration(&s, &[0.0; 6]);
        let mut crossings = Vec::new();
        let mut t = 0.0;
        while crossings.len() < 3 {
            // Trapezoidal rule iterated to convergence (linear: a few passes).
            let mut a1 = a;
            let mut s1 = s;
            for _ in 0..20 {
                s1 = ship.advance(&s, &a, &a1, dt);
                a1 = ship.acceleration(&s1, &[0.0; 6]);
            }
            if s.position[HEAVE] < 0.0 && s1.position[HEAVE] >= 0.0 {
                let frac = -s.position[HEAVE] / (s1.position[HEAVE] - s.position[HEAVE]);
                crossings.push(t + frac * dt);
            }
            s = s1;
            a = a1;
            t += dt;
        }
        let measured = crossings[2] - crossings[1];
        // The trapezoidal rule's period error is (omega dt)^2 / 12 = 8e-7 here.
        assert!((measured - period).abs() / period < 1e-5, "{measured} vs {period}");
    }
}
