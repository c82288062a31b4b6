//! Pressure-area output of a rigid body crushing ice (the cone-indentation check).
//!
//! Definitions (per step, from the time history):
//! - penetration d: distance the body has moved along its velocity since the start, minus
//!   the initial gap (0 before first contact);
//! - force F: contact force on the body along its direction of motion (the crushing force);
//! - contact area A_c: area of the live exterior ice faces in contact, each face weighted by the
//!   fraction of its 4 nodes that penetrate the body (so a face fully pressed against the plate
//!   counts whole, a face touching at one corner a quarter);
//! - nominal area A_n = pi d^2: the cone's cross-section at the plate (45-degree cone);
//! - mean pressure p = F / A_c, and the nominal pressure F / A_n that ISO 19906 curves use.
//! The histories are averaged in bins of penetration (`bin` m) to give the arrays of
//! `summary.json` `pressure_area`; the ISO 19906 values P = 7.4 A_n^-0.7 MPa (uncapped power
//! law, as seed 002 eq. 9 compares) and F_iso = P A_n are given at the same nominal areas.

use serde_json::{json, Value};

use crate::empirical::iso19906;

pub struct PressureArea {
    pub penetration_m: Vec<f64>,
    pub force_n: Vec<f64>,
    pub area_m2: Vec<f64>,
}

/// Bins the per-step samples (penetration, force, contact area) by penetration.
pub fn binned(samples: &[(f64, f64, f64)], bin: f64) -> PressureArea {
    let mut out = PressureArea { penetration_m: vec![], force_n: vec![], area_m2: vec![] };
    let mut k = 0;
    while k < samples.len() {
        let index = (samples[k].0 / bin).floor();
        let (mut n, mut d, mut f, mut a) = (0.0, 0.0, 0.0, 0.0);
        while k < samples.len() && (samples[k].0 / bin).floor() == index {
            n += 1.0;
            d += samples[k].0;
            f += samples[k].1;
            a += samples[k].2;
            k += 1;
        }
        out.penetration_m.push(d / n);
        out.force_n.push(f / n);
        out.area_m2.push(a / n);
    }
    out
}

impl PressureArea {
    pub fn to_json(&self) -> Value {
        let nominal: Vec<f64> = self.penetration_m.iter().map(|&d| iso19906::cone_contact_area(d)).collect();
        let pressure: Vec<f64> = self.force_n.iter().zip(&self.area_m2).map(|(f, a)| if *a > 0.0 { f / a } else { 0.0 }).collect();
        let nominal_pressure: Vec<f64> = self.force_n.iter().zip(&nominal).map(|(f, a)| f / a).collect();
        let iso: Vec<f64> = nominal.iter().map(|&a| iso19906::pressure_area_power_law(a)).collect();
        let iso_force: Vec<f64> = self.penetration_m.iter().map(|&d| iso19906::cone_indentation_force_uncapped(d)).collect();
        json!({
            "penetration_m": self.penetration_m,
            "force_N": self.force_n,
            "area_m2": self.area_m2,
            "pressure_Pa": pressure,
            "nominal_area_m2": nominal,
            "nominal_pressure_Pa": nominal_pressure,
            "iso_pressure_Pa": iso,
            "iso_force_N": iso_force,
        })
    }
}
