//! Constitutive models for the one-point brick, behind one trait.
//!
//! Stress is split into the deviator `s` (integrated incrementally with the Jaumann rate,
//! the rotation done by the element before calling `update`) and the pressure
//! p = -K ln(V/V0) (positive in compression; the logarithmic volumetric strain is the
//! integral of tr(D) dt, so the incremental and total forms agree exactly).
//!
//! `ElasticPlasticFailure` follows LS-DYNA *MAT_013 (ISOTROPIC_ELASTIC_FAILURE) as
//! reconstructed in fe-algorithms.md section 1.2: radial return with linear hardening
//! sigma_y = SIGY + ETAN eps_p (E_p = ETAN, the OpenRadioss reading of the card), and a failure
//! latch when eps_p >= EPF or p <= PRF; after failure no deviatoric stress and no tension.

/// Symmetric tensor in Voigt order xx, yy, zz, xy, yz, zx (tensor shear components).
pub type Sym = [f64; 6];

/// Material point state carried by each element.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MaterialPoint {
    pub deviator: Sym,
    pub pressure: f64,
    pub plastic_strain: f64,
    pub failed: bool,
}

pub trait Material: Sync + Send {
    /// Updates the deviator and pressure for the strain increment `de` (= D dt) at the new
    /// relative volume `vol_ratio` = V/V0. Returns true in the step the material fails.
    fn update(&self, mp: &mut MaterialPoint, de: &Sym, vol_ratio: f64) -> bool;
    fn bulk_modulus(&self) -> f64;
    fn shear_modulus(&self) -> f64;
    /// Modulus of the dilatational wave, K + 4G/3 (K alone once the material has failed).
    fn wave_modulus(&self, mp: &MaterialPoint) -> f64 {
        if mp.failed {
            self.bulk_modulus()
        } else {
            self.bulk_modulus() + 4.0 / 3.0 * self.shear_modulus()
        }
    }
    /// Modulus of the fastest mode of a free brick with lumped mass: max(K + 4G/3, 3K), the
    /// uniaxial mode (2 c / L) or the breathing mode (omega^2 = 12 K / (rho L^2)).
    fn step_modulus(&self, mp: &MaterialPoint) -> f64 {
        self.wave_modulus(mp).max(3.0 * self.bulk_modulus())
    }
}

#[inline(always)]
pub fn trace(a: &Sym) -> f64 {
    a[0] + a[1] + a[2]
}

/// a : b for symmetric tensors stored with tensor (not engineering) shear.
#[inline(always)]
pub fn contract(a: &Sym, b: &Sym) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + 2.0 * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5])
}

/// Von Mises equivalent stress sqrt(3/2 s:s) of a deviator.
#[inline(always)]
pub fn von_mises(s: &Sym) -> f64 {
    (1.5 * contract(s, s)).sqrt()
}

#[inline(always)]
fn add_elastic_deviator(s: &mut Sym, de: &Sym, g: f64) {
    let mean = trace(de) / 3.0;
    for i in 0..3 {
        s[i] += 2.0 * g * (de[i] - mean);
    }
    for i in 3..6 {
        s[i] += 2.0 * g * de[i];
    }
}

#[inline(always)]
fn log_pressure(k: f64, vol_ratio: f64) -> f64 {
    -k * vol_ratio.ln()
}

/// Isotropic (hypo)elastic material, for verification.
#[derive(Debug, Clone, Copy)]
pub struct Elastic {
    pub bulk: f64,
    pub shear: f64,
}

impl Material for Elastic {
    #[inline]
    fn update(&self, mp: &mut MaterialPoint, de: &Sym, vol_ratio: f64) -> bool {
        add_elastic_deviator(&mut mp.deviator, de, self.shear);
        mp.pressure = log_pressure(self.bulk, vol_ratio);
        false
    }
    fn bulk_modulus(&self) -> f64 {
        self.bulk
    }
    fn shear_modulus(&self) -> f64 {
        self.shear
    }
}

/// LS-DYNA *MAT_013 semantics (cards G SIGY ETAN BULK / EPF PRF).
#[derive(Debug, Clone, Copy)]
pub struct ElasticPlasticFailure {
    pub bulk: f64,
    pub shear: f64,
    pub yield_stress: f64,
    /// E_p: sigma_y = yield_stress + hardening * eps_p.
    pub hardening: f64,
    /// EPF: effective plastic strain at failure.
    pub failure_strain: f64,
    /// PRF (<= 0): the element fails when p <= PRF (hydrostatic tension).
    pub cutoff_pressure: f64,
}

impl ElasticPlasticFailure {
    /// The ice of seed 002 Table 3 (LS-DYNA *MAT_013 card): G 2.2 GPa, K 5.26 GPa,
    /// SIGY 2.12 MPa, ETAN 0, EPF 0.35, PRF -4 MPa.
    pub fn seed_002_ice() -> Self {
        ElasticPlasticFailure {
            bulk: 5.26e9,
            shear: 2.2e9,
            yield_stress: 2.12e6,
            hardening: 0.0,
            failure_strain: 0.35,
            cutoff_pressure: -4.0e6,
        }
    }
}

impl Material for ElasticPlasticFailure {
    #[inline]
    fn update(&self, mp: &mut MaterialPoint, de: &Sym, vol_ratio: f64) -> bool {
        let p = log_pressure(self.bulk, vol_ratio);
        if mp.failed {
            // Failed: behaves as a fluid that carries compression only.
            mp.deviator = [0.0; 6];
            mp.pressure = p.max(0.0);
            return false;
        }
        add_elastic_deviator(&mut mp.deviator, de, self.shear);
        // Radial return (Krieg & Krieg 1977), one step: d_eps_p = (q* - sigma_y)/(3G + E_p).
        let q_trial = von_mises(&mp.deviator);
        let sigma_y = self.yield_stress + self.hardening * mp.plastic_strain;
        if q_trial > sigma_y {
            let d_eps_p = (q_trial - sigma_y) / (3.0 * self.shear + self.hardening);
            let scale = (sigma_y + self.hardening * d_eps_p) / q_trial;
            mp.deviator.iter_mut().for_each(|s| *s *= scale);
            mp.plastic_strain += d_eps_p;
        }
        mp.pressure = p;
        if mp.plastic_strain >= self.failure_strain || p <= self.cutoff_pressure {
            mp.failed = true;
            mp.deviator = [0.0; 6];
            mp.pressure = p.max(0.0);
            return true;
        }
        false
    }
    fn bulk_modulus(&self) -> f64 {
        self.bulk
    }
    fn shear_modulus(&self) -> f64 {
        self.shear
    }
}
