//! Energy bookkeeping (LS-DYNA GLSTAT quantities): kinetic, internal (stress and bulk
//! viscosity work), hourglass, eroded (internal + hourglass energy of deleted elements),
//! contact (sliding-interface energy: penalty energy stored plus friction dissipated, = work
//! of the rigid bodies' contact forces minus the contact work done on the ice) and the work of
//! external forces (gravity, water, loads, support reactions, damping, and the drivers of the
//! rigid bodies). Balance: E_kin + E_int + E_hg + E_eroded + E_contact - E_kin(0) = W_ext.

#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Energies {
    pub kinetic: f64,
    pub internal: f64,
    pub hourglass: f64,
    pub eroded: f64,
    pub contact: f64,
    pub external_work: f64,
    pub initial_kinetic: f64,
    /// Running maximum of max(|W_ext|, E, E_kin(0)) over the run: the energy scale of the
    /// error, so that it does not blow up when the work cancels (damping, a load cycle).
    pub scale: f64,
}

impl Energies {
    pub fn total(&self) -> f64 {
        self.kinetic + self.internal + self.hourglass + self.eroded + self.contact
    }

    /// Folds the current energies into the running scale (called once per step).
    pub fn update_scale(&mut self) {
        self.scale = self.scale.max(self.external_work.abs()).max(self.total()).max(self.initial_kinetic);
    }

    /// Relative energy error |E - E_kin(0) - W_ext| / scale, 0 while nothing has happened.
    pub fn error(&self) -> f64 {
        if self.scale <= 0.0 {
            0.0
        } else {
            (self.total() - self.initial_kinetic - self.external_work).abs() / self.scale
        }
    }
}
