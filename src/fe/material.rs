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
//! An optional third trigger, the largest principal stress reaching a tensile strength
//! (LS-DYNA *MAT_ADD_EROSION SIGP1), is a deviation from seed 002 (docs/fe-model.md). It either
//! fails the element or opens a smeared crack normal to the principal direction (`Crack`).

use crate::fe::hex8::{cross, dot};
use crate::fe::lanes::{Lanes, Mask, Real};

/// Symmetric tensor in Voigt order xx, yy, zz, xy, yz, zx (tensor shear components).
pub type Sym = [f64; 6];

/// Material point state carried by each element.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MaterialPoint {
    pub deviator: Sym,
    pub pressure: f64,
    pub plastic_strain: f64,
    pub failed: bool,
    /// Unit normal of the smeared crack in the current configuration, rotated with the element
    /// spin; zero while the element is uncracked.
    #[serde(default)]
    pub crack_normal: [f64; 3],
    /// Crack opening strain e_c >= 0: the normal strain across the crack taken by the crack
    /// rather than by the solid.
    #[serde(default)]
    pub crack_strain: f64,
}

impl MaterialPoint {
    pub fn cracked(&self) -> bool {
        self.crack_normal != [0.0; 3]
    }
    /// Rotates the crack normal with the spin increments w = W dt: n += w x n, renormalised.
    #[inline(always)]
    pub fn rotate_crack(&mut self, w: [f64; 3]) {
        if !self.cracked() {
            return;
        }
        let n = self.crack_normal;
        let wn = cross(w, n);
        let r = [n[0] + wn[0], n[1] + wn[1], n[2] + wn[2]];
        let len = dot(r, r).sqrt();
        self.crack_normal = r.map(|c| c / len);
    }
}

pub trait Material: Sync + Send {
    /// Updates the deviator and pressure for the strain increment `de` (= D dt) at the new
    /// relative volume `vol_ratio` = V/V0. Returns true in the step the material fails.
    fn update(&self, mp: &mut MaterialPoint, de: &Sym, vol_ratio: f64) -> bool;
    fn bulk_modulus(&self) -> f64;
    fn shear_modulus(&self) -> f64;
    /// Largest principal stress at which the element samples a tensile failure, Pa (the
    /// element chooses where it samples: `element::step`).
    fn tensile_strength(&self) -> f64 {
        f64::INFINITY
    }
    /// The material as the four-lane kernel (`fe::element_lanes`) advances it, where it can.
    fn four_lanes(&self) -> Option<&ElasticPlasticFailure> {
        None
    }
    /// The element's largest principal stress has reached `tensile_strength` with principal
    /// direction `normal`: what happens to it.
    fn tensile_failure(&self, _mp: &mut MaterialPoint, _normal: [f64; 3]) -> TensileOutcome {
        TensileOutcome::Separate
    }
    /// Modulus of the dilatational wave, K + 4G/3 (K alone once the material has failed).
    fn wave_modulus(&self, mp: &MaterialPoint) -> f64 {
        if mp.failed {
            self.bulk_modulus()
        } else {
            self.bulk_modulus() + 4.0 / 3.0 * self.shear_modulus()
        }
    }
    /// Lame constants (lambda, mu) of the stiffness the stable step must allow for: K - 2G/3
    /// and G, or K and 0 once the material has failed (it keeps its bulk modulus only).
    fn step_lame(&self, mp: &MaterialPoint) -> (f64, f64) {
        if mp.failed {
            (self.bulk_modulus(), 0.0)
        } else {
            (self.bulk_modulus() - 2.0 / 3.0 * self.shear_modulus(), self.shear_modulus())
        }
    }
}

#[inline(always)]
pub fn trace<T: Real>(a: &[T; 6]) -> T {
    a[0] + a[1] + a[2]
}

/// a : b for symmetric tensors stored with tensor (not engineering) shear.
#[inline(always)]
pub fn contract<T: Real>(a: &[T; 6], b: &[T; 6]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + T::splat(2.0) * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5])
}

/// Von Mises equivalent stress sqrt(3/2 s:s) of a deviator.
#[inline(always)]
pub fn von_mises<T: Real>(s: &[T; 6]) -> T {
    (T::splat(1.5) * contract(s, s)).sqrt()
}

/// Largest eigenvalue of a deviator (trace 0), in closed form: with J2 = s:s/2 and J3 = det s,
/// s1 = 2 sqrt(J2/3) cos(theta), cos(3 theta) = (3 sqrt 3 / 2) J3 / J2^(3/2), theta in [0, pi/3]
/// (the Lode angle form, e.g. Chen & Han, Plasticity for Structural Engineers, 1988, 2.3).
#[inline]
pub fn largest_eigenvalue(s: &Sym) -> f64 {
    let j2 = 0.5 * contract(s, s);
    if j2 <= 0.0 {
        return 0.0;
    }
    let [xx, yy, zz, xy, yz, zx] = *s;
    let j3 = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * zx) + zx * (xy * yz - yy * zx);
    let c = (1.5 * 3f64.sqrt() * j3 / j2.powf(1.5)).clamp(-1.0, 1.0);
    2.0 * (j2 / 3.0).sqrt() * (c.acos() / 3.0).cos()
}

/// An upper bound of `largest_eigenvalue` without its acos and cos: 2 sqrt(J2/3) (the Lode
/// form at theta = 0, reached for a deviator of uniaxial tension), computed as there so that
/// the bound is not below it by a rounding.
#[inline(always)]
pub fn largest_eigenvalue_bound<T: Real>(s: &[T; 6]) -> T {
    let j2 = T::splat(0.5) * contract(s, s);
    T::splat(2.0) * (j2 / T::splat(3.0)).sqrt()
}

/// The direction of the largest principal stress sigma_1 = s_1 - p of a deviator and pressure
/// where sigma_1 reaches `strength` (the eigenvector is only worked out then).
pub fn principal_tension(deviator: &Sym, pressure: f64, strength: f64) -> Option<[f64; 3]> {
    if largest_eigenvalue_bound(deviator) - pressure < strength {
        return None;
    }
    let s1 = largest_eigenvalue(deviator);
    (s1 - pressure >= strength).then(|| eigenvector(deviator, s1))
}

/// Unit eigenvector of the symmetric tensor `a` for its eigenvalue `lambda`: the largest cross
/// product of two rows of a - lambda I (they span the plane normal to the eigenvector). Where
/// `lambda` is a double eigenvalue (equibiaxial tension) the rows are parallel and any unit
/// vector normal to them is one; where it is triple, any vector is (x).
pub fn eigenvector(a: &Sym, lambda: f64) -> [f64; 3] {
    let rows = [[a[0] - lambda, a[3], a[5]], [a[3], a[1] - lambda, a[4]], [a[5], a[4], a[2] - lambda]];
    let norm2 = |u: [f64; 3]| dot(u, u);
    let unit = |u: [f64; 3]| u.map(|c| c / norm2(u).sqrt());
    let largest = |vs: [[f64; 3]; 3]| vs.into_iter().max_by(|u, v| norm2(*u).total_cmp(&norm2(*v))).unwrap_or([0.0; 3]);
    let best = largest([cross(rows[0], rows[1]), cross(rows[1], rows[2]), cross(rows[2], rows[0])]);
    let row = largest(rows);
    let scale = norm2(row);
    if norm2(best) > 1e-20 * scale * scale {
        return unit(best);
    }
    if scale == 0.0 {
        return [1.0, 0.0, 0.0];
    }
    // Double eigenvalue: normal to the row, across its smallest component's axis.
    let k = (0..3).min_by(|&i, &j| row[i].abs().total_cmp(&row[j].abs())).unwrap_or(0);
    let mut axis = [0.0; 3];
    axis[k] = 1.0;
    unit(cross(row, axis))
}

/// The traction a n of a symmetric tensor on the plane of normal n.
#[inline(always)]
fn traction(a: &Sym, n: &[f64; 3]) -> [f64; 3] {
    [a[0] * n[0] + a[3] * n[1] + a[5] * n[2], a[3] * n[0] + a[1] * n[1] + a[4] * n[2], a[5] * n[0] + a[4] * n[1] + a[2] * n[2]]
}

#[inline(always)]
fn add_elastic_deviator<T: Real>(s: &mut [T; 6], de: &[T; 6], g: T) {
    let mean = trace(de) / T::splat(3.0);
    let two_g = T::splat(2.0) * g;
    for i in 0..3 {
        s[i] = s[i] + two_g * (de[i] - mean);
    }
    for i in 3..6 {
        s[i] = s[i] + two_g * de[i];
    }
}

/// The failure latch: no deviatoric stress, compression only (`p` the pressure of the volume).
fn fail(mp: &mut MaterialPoint, p: f64) {
    mp.failed = true;
    mp.deviator = [0.0; 6];
    mp.pressure = p.max(0.0);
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
    #[inline(always)]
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
    /// SIGP1: the element fails when its largest principal stress reaches this, Pa
    /// (`f64::INFINITY`: never, the seed 002 card).
    pub tensile_strength: f64,
    /// What reaching `tensile_strength` does.
    pub tensile_response: TensileResponse,
}

/// Response of `ElasticPlasticFailure` at its tensile strength.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TensileResponse {
    /// The element fails (and erodes, with REM = 0): *MAT_ADD_EROSION SIGP1.
    Fail,
    /// A smeared crack opens normal to the largest principal stress (fixed crack, no tension
    /// softening; Rots & Blaauwendraad 1989): no tension across it, and shear along it limited
    /// by Coulomb friction `friction` |sigma_nn| (zero while open). The element fails once the
    /// crack opening strain reaches the failure strain EPF.
    Crack { friction: f64 },
    /// The material point is left as it is; the brick's face most nearly normal to the
    /// principal direction separates from its neighbour (a discrete crack, `fe::separation`).
    Separate,
}

/// What a tensile failure does to the element (`Material::tensile_failure`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TensileOutcome {
    /// The element has failed (and erodes with REM = 0).
    Fail,
    /// A smeared crack has opened in it.
    Crack,
    /// The solver opens a discrete crack at one of its faces.
    Separate,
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
            tensile_strength: f64::INFINITY,
            tensile_response: TensileResponse::Fail,
        }
    }
}

impl Material for ElasticPlasticFailure {
    #[inline(always)]
    fn update(&self, mp: &mut MaterialPoint, de: &Sym, vol_ratio: f64) -> bool {
        let p = log_pressure(self.bulk, vol_ratio);
        if mp.failed {
            // Failed: behaves as a fluid that carries compression only.
            fail(mp, p);
            return false;
        }
        self.elastic_plastic(&mut mp.deviator, &mut mp.plastic_strain, de);
        // The crack's opening strain is not carried by the solid's volume.
        mp.pressure = p + self.bulk * mp.crack_strain;
        if let (TensileResponse::Crack { friction }, true) = (self.tensile_response, mp.cracked()) {
            self.crack_return(mp, friction);
        }
        if mp.plastic_strain >= self.failure_strain || mp.pressure <= self.cutoff_pressure || mp.crack_strain >= self.failure_strain {
            fail(mp, p);
            return true;
        }
        false
    }
    fn tensile_strength(&self) -> f64 {
        self.tensile_strength
    }
    fn four_lanes(&self) -> Option<&ElasticPlasticFailure> {
        Some(self)
    }
    fn tensile_failure(&self, mp: &mut MaterialPoint, normal: [f64; 3]) -> TensileOutcome {
        match self.tensile_response {
            TensileResponse::Fail => {
                fail(mp, mp.pressure);
                TensileOutcome::Fail
            }
            TensileResponse::Crack { friction } => {
                mp.crack_normal = normal;
                self.crack_return(mp, friction);
                TensileOutcome::Crack
            }
            TensileResponse::Separate => TensileOutcome::Separate,
        }
    }
    fn bulk_modulus(&self) -> f64 {
        self.bulk
    }
    fn shear_modulus(&self) -> f64 {
        self.shear
    }
}

impl ElasticPlasticFailure {
    /// Elastic predictor and radial return (Krieg & Krieg 1977), one step:
    /// d_eps_p = (q* - sigma_y)/(3G + E_p) where the trial von Mises stress q* exceeds
    /// sigma_y = SIGY + E_p eps_p, and the deviator scaled by (sigma_y + E_p d_eps_p) / q*.
    #[inline(always)]
    fn elastic_plastic<T: Real>(&self, deviator: &mut [T; 6], plastic_strain: &mut T, de: &[T; 6]) {
        add_elastic_deviator(deviator, de, T::splat(self.shear));
        let q_trial = von_mises(deviator);
        let hardening = T::splat(self.hardening);
        let sigma_y = T::splat(self.yield_stress) + hardening * *plastic_strain;
        let d_eps_p = (q_trial - sigma_y) / T::splat(3.0 * self.shear + self.hardening);
        let scale = (sigma_y + hardening * d_eps_p) / q_trial;
        for s in deviator.iter_mut() {
            *s = T::select_lt(sigma_y, q_trial, *s * scale, *s);
        }
        *plastic_strain = T::select_lt(sigma_y, q_trial, *plastic_strain + d_eps_p, *plastic_strain);
    }

    /// `update` for four material points that have neither failed nor cracked (the four-lane
    /// kernel, `fe::element_lanes`): the deviator and plastic strain in place; returns the new
    /// pressures and the lanes whose material fails in this step.
    #[inline(always)]
    pub fn update_lanes(&self, deviator: &mut [Lanes; 6], plastic_strain: &mut Lanes, crack_strain: Lanes, de: &[Lanes; 6], vol_ratio: Lanes) -> (Lanes, Mask) {
        let p = vol_ratio.map(|r| log_pressure(self.bulk, r));
        self.elastic_plastic(deviator, plastic_strain, de);
        let pressure = p + Lanes::splat(self.bulk) * crack_strain;
        let fails = crate::fe::lanes::array(|i| {
            plastic_strain.0[i] >= self.failure_strain || pressure.0[i] <= self.cutoff_pressure || crack_strain.0[i] >= self.failure_strain
        });
        (pressure, fails)
    }

    /// Return to the crack conditions (fixed smeared crack, normal n):
    /// 1. normal: the crack takes the strain d e_c = sigma_nn / (K + 4G/3) that brings sigma_nn to
    ///    zero while it is open (e_c > 0) or opening (sigma_nn > 0), bounded by e_c >= 0 (closed:
    ///    compression crosses it); the strain d e_c n (x) n leaves the solid's deviator and volume;
    /// 2. shear: the traction along the crack plane is limited to mu max(-sigma_nn, 0).
    fn crack_return(&self, mp: &mut MaterialPoint, friction: f64) {
        let n = mp.crack_normal;
        let normal = dot(traction(&mp.deviator, &n), n) - mp.pressure;
        if normal > 0.0 || mp.crack_strain > 0.0 {
            let d_open = (normal / (self.bulk + 4.0 / 3.0 * self.shear)).max(-mp.crack_strain);
            let dev_nn = [n[0] * n[0], n[1] * n[1], n[2] * n[2], n[0] * n[1], n[1] * n[2], n[2] * n[0]];
            for i in 0..6 {
                let iso = if i < 3 { 1.0 / 3.0 } else { 0.0 };
                mp.deviator[i] -= 2.0 * self.shear * d_open * (dev_nn[i] - iso);
            }
            mp.crack_strain += d_open;
            mp.pressure += self.bulk * d_open;
        }
        let t = traction(&mp.deviator, &n);
        let tn = dot(t, n);
        let normal = tn - mp.pressure;
        let shear: [f64; 3] = std::array::from_fn(|i| t[i] - tn * n[i]);
        let magnitude = dot(shear, shear).sqrt();
        let limit = friction * (-normal).max(0.0);
        if magnitude > limit {
            // Remove the excess traction d = tau (1 - limit/|tau|) along the plane: s -= n d + d n.
            let f = 1.0 - limit / magnitude;
            let d = shear.map(|c| c * f);
            let sym = [2.0 * n[0] * d[0], 2.0 * n[1] * d[1], 2.0 * n[2] * d[2], n[0] * d[1] + d[0] * n[1], n[1] * d[2] + d[1] * n[2], n[2] * d[0] + d[2] * n[0]];
            for i in 0..6 {
                mp.deviator[i] -= sym[i];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed form against the eigenvalues of a rotated diagonal tensor: R diag(a, b, c) R^T
    /// with a rotation of 0.7 rad about (1, 2, 2)/3 keeps its eigenvalues (a, b, c) = (3, -1, -2)
    /// (a deviator); also a uniaxial deviator (2, -1, -1) and the zero tensor. Round-off: 1e-12.
    #[test]
    fn largest_eigenvalue_of_rotated_deviators() {
        let axis = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
        let (c, s) = (0.7f64.cos(), 0.7f64.sin());
        let k = [[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]];
        // Rodrigues: R = I + sin K + (1 - cos) K^2.
        let r: [[f64; 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| (if i == j { 1.0 } else { 0.0 }) + s * k[i][j] + (1.0 - c) * (0..3).map(|m| k[i][m] * k[m][j]).sum::<f64>())
        });
        for (diag, expect) in [([3.0, -1.0, -2.0], 3.0), ([2.0, -1.0, -1.0], 2.0), ([1.0, 1.0, -2.0], 1.0)] {
            let t = |i: usize, j: usize| (0..3).map(|m| r[i][m] * diag[m] * r[j][m]).sum::<f64>();
            let sym = [t(0, 0), t(1, 1), t(2, 2), t(0, 1), t(1, 2), t(2, 0)];
            let got = largest_eigenvalue(&sym);
            assert!((got - expect).abs() < 1e-12, "{diag:?}: {got}");
        }
        assert_eq!(largest_eigenvalue(&[0.0; 6]), 0.0);
    }

    /// The cheap bound is never below the closed form (it must not hide a tensile failure) and
    /// is exact for uniaxial tension: 2000 pseudo-random deviators (a fixed linear congruential
    /// sequence), the uniaxial (2, -1, -1) and the zero tensor.
    #[test]
    fn eigenvalue_bound_is_an_upper_bound() {
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for _ in 0..2000 {
            let [a, b, xy, yz, zx] = [next(), next(), next(), next(), next()];
            let s = [a, b, -a - b, xy, yz, zx];
            assert!(largest_eigenvalue_bound(&s) >= largest_eigenvalue(&s), "{s:?}");
        }
        let uniaxial = [2.0, -1.0, -1.0, 0.0, 0.0, 0.0];
        assert!((largest_eigenvalue_bound(&uniaxial) - 2.0).abs() < 1e-12);
        assert_eq!(largest_eigenvalue_bound(&[0.0; 6]), 0.0);
    }

    /// Eigenvectors: a distinct eigenvalue of the rotated tensor above gives its axis; a double
    /// one (equibiaxial, diag(1, 1, -2)) a unit vector in its plane; a triple one a unit vector.
    #[test]
    fn eigenvectors_distinct_double_and_triple() {
        let (c, s) = (0.6f64.cos(), 0.6f64.sin());
        // R about z by 0.6 rad applied to diag(3, -1, -2): the eigenvector of 3 is (c, s, 0).
        let t = [3.0 * c * c - s * s, 3.0 * s * s - c * c, -2.0, 4.0 * s * c, 0.0, 0.0];
        let n = eigenvector(&t, 3.0);
        assert!((n[0] * c + n[1] * s).abs() > 1.0 - 1e-12, "{n:?}");
        let n = eigenvector(&[1.0, 1.0, -2.0, 0.0, 0.0, 0.0], 1.0);
        assert!(n[2].abs() < 1e-12 && (n[0] * n[0] + n[1] * n[1] - 1.0).abs() < 1e-12, "{n:?}");
        let n = eigenvector(&[0.0; 6], 0.0);
        assert_eq!(n, [1.0, 0.0, 0.0]);
    }
}
