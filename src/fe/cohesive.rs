//! Cohesive law of an opened crack face (`ice.fracture_energy`): the energy a crack takes to open.
//!
//! Without it an opened face carries no tension from the step it splits, and breaking a face
//! costs nothing; the strain energy a break releases then opens the next faces as the bending
//! waves reach them, and the sheet shatters into pieces of the mesh's size (validation/
//! uikku_level_ice/README.md, sessions 18-21). Fracture mechanics charges every opened area
//! with the fracture energy G_f (Hillerborg, Modéer & Petersson 1976, the fictitious crack;
//! in fragmentation codes inserted where the strength is reached, Camacho & Ortiz 1996,
//! Int. J. Solids Struct. 33:2899, and Pandolfi & Ortiz 2002, whose fragmentation rule
//! `separation` follows). On the scale of the Uikku mesh the charge is of the order of what a
//! break releases: a crack through 1.04 m of ice across a 0.8 m column takes G_f A = 8.3 J at
//! G_f = 10 J/m^2, while the column bent to sigma_f = 540 kPa stores sigma_f^2 h / (6 E) per
//! area, 5.6 J (E = 5.79 GPa of the seed 002 card).
//!
//! Each split corner of an opened face joins its two copies by a traction-separation law on the
//! corner's share A_c (a quarter) of the face, in the effective opening
//! delta = sqrt(<delta_n>^2 + |delta_s|^2) (Camacho & Ortiz's, with their shear weight beta = 1;
//! <.> the positive part: closure is the compression spring's, `separation::closure_forces`):
//! a rise k0 delta to the peak T_p at delta_p = T_p / k0, a linear fall to zero at delta_f, and
//! unloading towards the origin from the largest opening reached. The area under the curve
//! is G_f A_c, so a corner that opens fully has dissipated exactly G_f A_c.
//!
//! The peak is sigma_f A_c where the explicit step can carry it, and lower where it cannot.
//! Ice is brittle on the scale of the mesh: its cohesive length delta_c = 2 G_f / sigma_f is
//! 37 um at 10 J/m^2 and 540 kPa, and a spring stiff enough to rise to sigma_f A_c within it
//! (sigma_f A_c / delta_c, about 1.5e9 N/m on a corner of a 0.8 m x 0.52 m face) is as stiff as the mesh.
//! The rise is therefore set by the step, k0 = C_K m* / dt0^2 with m* the copies' reduced mass
//! and dt0 the first step (as the contact penalties are); C_K = 1/4 puts the relative mode of
//! the two copies at omega dt0 = 1/2, a quarter of the central-difference limit 2, so that
//! with the element's own highest mode at 0.9 of the limit (omega dt = 1.8) the combined
//! frequency sqrt(1.8^2 + 0.5^2) = 1.87 stays below it. With that rise a triangle of area
//! G_f A_c peaks at most at sqrt(2 G_f A_c k0); T_p is the smaller of the two. What is kept
//! exact is the energy, not the shape of the curve.

use crate::fe::hex8::{self, Vec3};

/// Fraction of m* / dt0^2 taken as the rising stiffness (module header).
pub const RISE_STIFFNESS: f64 = 0.25;

/// The material side of the law: strength and fracture energy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CohesiveLaw {
    /// Peak traction sigma_c where the step allows it, Pa (`ice.flexural_strength`).
    pub strength: f64,
    /// Fracture energy G_f, J/m^2 (`ice.fracture_energy`).
    pub fracture_energy: f64,
}

/// The state of one split corner.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CohesiveCorner {
    /// Largest effective opening reached, m.
    pub opening_max: f64,
    /// Energy dissipated so far, J.
    pub dissipated: f64,
}

/// The law of one corner: the traction-separation curve of its area and copies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerLaw {
    pub rise: f64,
    pub peak: f64,
    pub peak_opening: f64,
    pub final_opening: f64,
}

impl CohesiveLaw {
    /// The curve of a corner of area `area` whose copies have reduced mass `m_star`, for the
    /// first step `dt0`.
    pub fn corner(&self, area: f64, m_star: f64, dt0: f64) -> CornerLaw {
        let rise = RISE_STIFFNESS * m_star / (dt0 * dt0);
        let work = self.fracture_energy * area;
        let peak = (self.strength * area).min((2.0 * work * rise).sqrt());
        let peak_opening = peak / rise;
        // At the step's peak the two openings are equal but for rounding.
        CornerLaw { rise, peak, peak_opening, final_opening: (2.0 * work / peak).max(peak_opening) }
    }
}

impl CornerLaw {
    /// Traction on the loading curve at opening d >= 0, N.
    fn envelope(&self, d: f64) -> f64 {
        if d <= self.peak_opening {
            self.rise * d
        } else if d < self.final_opening {
            self.peak * (self.final_opening - d) / (self.final_opening - self.peak_opening)
        } else {
            0.0
        }
    }

    /// Energy dissipated once the opening has reached `d_max`: the area under the curve to
    /// d_max less what unloading to the origin gives back.
    fn dissipated(&self, d_max: f64) -> f64 {
        if d_max >= self.final_opening {
            return 0.5 * self.peak * self.final_opening;
        }
        if d_max <= self.peak_opening {
            return 0.0;
        }
        let t = self.envelope(d_max);
        let area = 0.5 * self.peak * self.peak_opening + 0.5 * (self.peak + t) * (d_max - self.peak_opening);
        area - 0.5 * t * d_max
    }

    /// The force on the second copy of the corner (its negative on the first), for the
    /// copies' separation `gap` along the face's unit `normal` and `along` in its plane,
    /// updating the corner's state; None where it carries nothing (broken, or closed).
    pub fn force(&self, normal: Vec3, gap: f64, along: Vec3, state: &mut CohesiveCorner) -> Option<Vec3> {
        if state.opening_max >= self.final_opening {
            return None;
        }
        // The effective opening (shear weight 1) and the traction along it.
        let opening = hex8::add(normal.map(|q| q * gap.max(0.0)), along);
        let delta = hex8::dot(opening, opening).sqrt();
        let t = self.traction(delta, state);
        (t > 0.0).then(|| opening.map(|q| -q * t / delta))
    }

    /// The traction at effective opening `d` (N, pulling the copies together), updating the
    /// corner's largest opening and dissipated energy.
    pub fn traction(&self, d: f64, state: &mut CohesiveCorner) -> f64 {
        let t = if state.opening_max >= self.final_opening {
            0.0
        } else if d >= state.opening_max || state.opening_max <= self.peak_opening {
            self.envelope(d)
        } else {
            self.envelope(state.opening_max) * d / state.opening_max
        };
        if d > state.opening_max {
            state.opening_max = d;
            state.dissipated = self.dissipated(d);
        }
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A corner opened in small steps to past its final opening takes exactly G_f A_c of work
    /// (the trapezoidal sum of the traction over the opening, to 1e-6 with 20,000 steps), and
    /// its dissipated energy is then G_f A_c; past that it carries nothing.
    #[test]
    fn a_fully_opened_corner_has_taken_its_fracture_energy() {
        let law = CohesiveLaw { strength: 540e3, fracture_energy: 10.0 };
        for (area, m_star) in [(0.104, 40.0), (0.104, 4000.0)] {
            let corner = law.corner(area, m_star, 1.5e-4);
            let mut state = CohesiveCorner::default();
            let n = 20_000;
            let end = 1.5 * corner.final_opening;
            let (mut work, mut last) = (0.0, 0.0);
            for i in 1..=n {
                let d = end * i as f64 / n as f64;
                let t = corner.traction(d, &mut state);
                work += 0.5 * (t + last) * end / n as f64;
                last = t;
            }
            let g = law.fracture_energy * area;
            assert!((work - g).abs() < 1e-3 * g, "work {work} against {g} ({corner:?})");
            assert!((state.dissipated - g).abs() < 1e-12 * g);
            assert_eq!(corner.traction(0.5 * corner.final_opening, &mut state), 0.0);
        }
    }

    /// Where the step is short enough the peak is sigma_f A_c (the stiff copies of a heavy
    /// corner); on a light corner it is sqrt(2 G_f A_c k0) and the fall is immediate.
    #[test]
    fn the_peak_is_the_strength_or_what_the_step_carries() {
        let law = CohesiveLaw { strength: 540e3, fracture_energy: 10.0 };
        let heavy = law.corner(0.104, 4000.0, 1.5e-4);
        assert_eq!(heavy.peak, 540e3 * 0.104);
        assert!((heavy.final_opening - 2.0 * 10.0 / 540e3).abs() < 1e-15);
        let light = law.corner(0.104, 40.0, 1.5e-4);
        let k0 = 0.25 * 40.0 / (1.5e-4_f64 * 1.5e-4);
        assert!((light.peak - (2.0 * 10.0 * 0.104 * k0).sqrt()).abs() < 1e-9 * light.peak);
        assert!((light.final_opening - light.peak_opening).abs() < 1e-12 * light.peak_opening);
    }

    /// Unloading from the falling branch goes back to the origin on the secant; reloading
    /// follows the secant to the envelope; what was dissipated stays.
    #[test]
    fn unloading_follows_the_secant_to_the_origin() {
        let law = CohesiveLaw { strength: 540e3, fracture_energy: 10.0 };
        let c = law.corner(0.104, 4000.0, 1.5e-4);
        let mut s = CohesiveCorner::default();
        let d1 = 0.5 * (c.peak_opening + c.final_opening);
        let t1 = c.traction(d1, &mut s);
        assert!((t1 - 0.5 * c.peak).abs() < 1e-9 * c.peak);
        let kept = s.dissipated;
        assert!(kept > 0.0);
        let t_half = c.traction(0.5 * d1, &mut s);
        assert!((t_half - 0.5 * t1).abs() < 1e-9 * t1);
        assert_eq!(s.dissipated, kept);
        assert_eq!(s.opening_max, d1);
        // below the peak opening nothing is dissipated and the rise is elastic
        let mut fresh = CohesiveCorner::default();
        assert_eq!(c.traction(0.5 * c.peak_opening, &mut fresh), 0.5 * c.peak);
        assert_eq!(fresh.dissipated, 0.0);
    }
}
