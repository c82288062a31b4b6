//! Typed case: every key, its SI unit and its default.
//!
//! Defaults: `ice` = Aalto ice-tank test 301 of MT Uikku at full scale (Hu & Zhou 2016,
//! Table 3; shared/reference/data/uikku_level_ice.csv) unless noted; `fe.material` = seed 002
//! Table 3 (LS-DYNA *MAT_013); numerical controls = LS-DYNA/OpenRadioss defaults.
//! Allowed ranges are checked in `validate.rs` and listed in docs/case-reference.md.

use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// A whole case file.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Case {
    pub mode: Mode,
    pub title: String,
    pub ice: Ice,
    pub ship: Ship,
    pub channel: Channel,
    pub water: Water,
    pub run: Run,
    pub fe: Fe,
    pub reduced: Reduced,
}

/// Which model runs the case.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Explicit finite elements for the ice.
    #[default]
    Fe,
    /// Semi-empirical (reduced) icebreaking model.
    Reduced,
}

/// Level ice properties.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Ice {
    /// Ice thickness h, m (test 301: 1.04).
    pub thickness: f64,
    /// Ice density, kg/m^3 (seed 002 Table 3).
    pub density: f64,
    /// Flexural strength sigma_f, Pa (test 301: 540 kPa).
    pub flexural_strength: f64,
    /// Compressive (crushing) strength sigma_c, Pa (test 301: 2477 kPa).
    pub crushing_strength: f64,
    /// Elastic modulus of the ice sheet E, Pa (test 301: 1474 MPa).
    pub elastic_modulus: f64,
    /// Poisson's ratio, - (customary sea-ice value).
    pub poisson_ratio: f64,
    /// Hull-ice Coulomb friction coefficient, - (seed 002 Table 5).
    pub friction: f64,
    /// Fracture energy G_f of the FE ice's discrete cracks, J/m^2 (`fe::cohesive`; 0: an
    /// opened face carries no tension).
    pub fracture_energy: f64,
    /// Speed at which a crack crosses an opened face of the FE ice, m/s (`fe::crack_release`;
    /// 0: the face drops its load at once).
    pub crack_speed: f64,
}

impl Default for Ice {
    fn default() -> Self {
        Self {
            thickness: 1.04,
            density: 910.0,
            flexural_strength: 540e3,
            crushing_strength: 2.477e6,
            elastic_modulus: 1.474e9,
            poisson_ratio: 0.3,
            friction: 0.1,
            fracture_energy: 0.0,
            crack_speed: 0.0,
        }
    }
}

/// The ship.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Ship {
    /// Ship speed, m/s (test 301 towing speed: 0.2): the tow speed, or the initial speed of a
    /// self-propelled ship.
    pub speed: f64,
    /// Parametric hull (`hull::parametric`), used when `hull_file` is not given.
    pub hull: HullName,
    /// Hull surface mesh (STL or OBJ), relative to the case file's directory.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hull_file: Option<PathBuf>,
    /// Draught T: depth of the keel (the hull's lowest point) below the waterline, m; 0 = the
    /// parametric hull's design draught (MT Uikku 9.5 m, seed 002 Table 1); required with
    /// `hull_file`. Both modes.
    pub draught: f64,
    /// Height of the centre of gravity above the keel, m; 0 = the metacentre less 0.1 B
    /// (GM_T = 0.1 B).
    pub vertical_centre_of_gravity: f64,
    pub propulsion: Propulsion,
    /// Bollard pull T_B, N (net-thrust propulsion).
    pub bollard_pull: f64,
    /// Open-water speed at the same power v_ow, m/s (net-thrust propulsion).
    pub open_water_speed: f64,
}

impl Ship {
    /// The parametric hull named by `hull`.
    pub fn particulars(&self) -> crate::hull::HullParticulars {
        match self.hull {
            HullName::Uikku => crate::hull::HullParticulars::uikku(),
            HullName::TorVikingIi => crate::hull::HullParticulars::tor_viking_ii(),
        }
    }

    /// The draught T in use: `draught`, or the parametric hull's design draught when 0.
    pub fn draught_or_design(&self) -> f64 {
        if self.draught > 0.0 {
            self.draught
        } else {
            self.particulars().draught
        }
    }
}

impl Default for Ship {
    fn default() -> Self {
        Self {
            speed: 0.2,
            hull: HullName::default(),
            hull_file: None,
            draught: 0.0,
            vertical_centre_of_gravity: 0.0,
            propulsion: Propulsion::default(),
            bollard_pull: 0.0,
            open_water_speed: 0.0,
        }
    }
}

/// The parametric hulls of `hull::parametric`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum HullName {
    /// MT Uikku, 150 x 21 x 9.5 m (seed 002 Table 1).
    #[default]
    Uikku,
    /// Tor Viking II, 75.2 x 18 x 6.5 m (models.md 1; partly assumed).
    TorVikingIi,
}

/// How the ship is driven.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum Propulsion {
    /// Towed at `ship.speed` (the Aalto tests): surge is prescribed.
    #[default]
    Towed,
    /// Self-propelled by the Juva-Riska net thrust from `bollard_pull` and `open_water_speed`.
    NetThrust,
}

/// Pre-broken channel.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Channel {
    /// gamma = channel width / ship breadth, -; 0 = level ice (test 301 is level ice).
    pub width_ratio: f64,
}

/// Water.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Water {
    /// Water density, kg/m^3 (sea water).
    pub density: f64,
    /// z of the still-water surface, m.
    pub level: f64,
    /// Pressure-drag coefficient on submerged exterior ice faces, -.
    pub drag_coefficient: f64,
}

impl Default for Water {
    fn default() -> Self {
        Self {
            density: 1025.0,
            level: 0.0,
            drag_coefficient: 1.0,
        }
    }
}

/// Time span and output of a run.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Run {
    /// Simulated time, s.
    pub end_time: f64,
    /// Interval between field frames, s.
    pub output_interval: f64,
    /// Interval between time-history rows, s; 0 = every step.
    pub history_interval: f64,
    /// Gravitational acceleration, m/s^2.
    pub gravity: f64,
    /// Worker threads; 0 = all cores.
    pub threads: usize,
    /// Interval between restart checkpoints (OUT/checkpoint.bin), s of simulated time;
    /// 0 = none (an interrupted run still writes one).
    pub checkpoint_interval: f64,
}

impl Default for Run {
    fn default() -> Self {
        Self {
            end_time: 0.4,
            output_interval: 0.02,
            history_interval: 0.0,
            gravity: 9.81,
            threads: 0,
            checkpoint_interval: 0.0,
        }
    }
}

/// Explicit finite-element controls.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Fe {
    pub scenario: Scenario,
    /// Target element edge length in the plane of the ice, m.
    pub element_size: f64,
    /// Elements through the ice thickness.
    pub layers: usize,
    /// Courant time-step scale factor, - (LS-DYNA TSSFAC / Radioss /DT default 0.9).
    pub time_step_scale: f64,
    /// Largest relative growth of the step from one step to the next, - (`fe::solver`,
    /// "Step control": the step falls at once, and grows back slowly).
    pub time_step_growth: f64,
    pub erosion: Erosion,
    pub hourglass: Hourglass,
    pub bulk_viscosity: BulkViscosity,
    pub material: FeMaterial,
    pub plate: PlateScenario,
    pub cone: ConeScenario,
    pub sheet: SheetScenario,
    pub contact: ContactSettings,
    /// Largest relative energy-balance error before the run stops with a diagnosis, -.
    pub max_energy_error: f64,
    /// The run stops when the stable step falls below this fraction of the initial one, -.
    pub min_time_step_fraction: f64,
    /// After a `ship` run, run the reduced mode for the same condition into OUT/reduced/ and
    /// report its resistance beside the FE one.
    pub compare_reduced: bool,
}

impl Default for Fe {
    fn default() -> Self {
        Self {
            scenario: Scenario::default(),
            element_size: 0.5,
            layers: 2,
            time_step_scale: 0.9,
            time_step_growth: crate::fe::model::TIME_STEP_GROWTH,
            erosion: Erosion::default(),
            hourglass: Hourglass::default(),
            bulk_viscosity: BulkViscosity::default(),
            material: FeMaterial::default(),
            plate: PlateScenario::default(),
            cone: ConeScenario::default(),
            sheet: SheetScenario::default(),
            contact: ContactSettings::default(),
            max_energy_error: 0.05,
            min_time_step_fraction: 1e-3,
            compare_reduced: true,
        }
    }
}

/// Which FE problem is built.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum Scenario {
    /// Floating ice plate, clamped at x = 0, pushed down at its free end (see `PlateScenario`).
    #[default]
    PlateBending,
    /// A block of ice.
    Block,
    /// Ice cone crushed by a rigid plate: the ISO 19906 pressure-area check (see `ConeScenario`).
    Cone,
    /// A rigid hull towed into a floating ice sheet, level or with an open channel (see
    /// `SheetScenario`; the hull and its draught from `[ship]`).
    Ship,
}

/// What happens to a failed element.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum Erosion {
    /// Deleted; its mass stays on its nodes (LS-DYNA *MAT_013 REM = 0).
    #[default]
    Erode,
    /// Kept, carrying only compression (no tension, no deviatoric stress).
    Fluid,
}

/// Hourglass control of the one-point hexahedron.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Hourglass {
    pub form: HourglassForm,
    /// Hourglass coefficient QH, - (LS-DYNA/OpenRadioss default 0.1).
    pub coefficient: f64,
}

impl Default for Hourglass {
    fn default() -> Self {
        Self {
            form: HourglassForm::default(),
            coefficient: 0.1,
        }
    }
}

/// Hourglass force form.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum HourglassForm {
    /// Flanagan-Belytschko viscous form.
    #[default]
    Viscous,
    /// Flanagan-Belytschko stiffness form.
    Stiffness,
    /// Physical stabilisation: exact bending stiffness of one brick (co-rotational).
    Physical,
}

/// Bulk viscosity q = rho l (Q1^2 l trD^2 - Q2 c trD) for trD < 0, l = V^(1/3).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct BulkViscosity {
    /// Q1, - (LS-DYNA default 1.5).
    pub quadratic: f64,
    /// Q2, - (LS-DYNA default 0.06).
    pub linear: f64,
}

impl Default for BulkViscosity {
    fn default() -> Self {
        Self {
            quadratic: 1.5,
            linear: 0.06,
        }
    }
}

/// Ice material of the FE model (seed 002 Table 3, LS-DYNA *MAT_013).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct FeMaterial {
    pub model: MaterialModel,
    /// Density, kg/m^3; `None` = use `ice.density`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    /// Shear modulus G, Pa.
    pub shear_modulus: f64,
    /// Bulk modulus K, Pa.
    pub bulk_modulus: f64,
    /// Initial yield stress sigma_y0, Pa.
    pub yield_stress: f64,
    /// Plastic hardening modulus E_p, Pa: sigma_y = sigma_y0 + E_p eps_p.
    pub hardening_modulus: f64,
    /// Effective plastic strain at failure, -.
    pub failure_strain: f64,
    /// Failure (cut-off) pressure, Pa, <= 0; pressure is positive in compression.
    pub cutoff_pressure: f64,
    /// Tensile failure: "none" (seed 002); "flexural_strength": an element also fails when its
    /// largest principal stress reaches ice.flexural_strength (n-1)/n, n = fe.layers; "crack":
    /// at that stress a smeared crack opens instead (no tension across it, Coulomb friction
    /// fe.contact.self_friction along it; the element fails when the crack strain reaches
    /// failure_strain); "separate": at that stress the brick's face most nearly normal to the
    /// principal direction separates from its neighbour and nodes split where the pieces meet
    /// only across separated faces (a discrete crack, fe::separation).
    pub tensile_failure: TensileFailure,
    /// With "separate": may a brick with a node pressed by a rigid body (the hull) open a
    /// crack? false (default): it crushes instead, by the yield and erosion above.
    pub crack_in_rigid_contact: bool,
    /// With "separate": may a face across a brick's third natural direction (zeta: between
    /// the layers of a sheet) open? false (default): cracks run through the thickness only.
    pub crack_between_layers: bool,
    /// With "separate": radius of the nonlocal mean of the stress that the crack trigger
    /// compares with the strength, m (fe::nonlocal); 0 (default): each brick's own stress.
    pub nonlocal_radius: f64,
}

/// The third failure trigger of the FE ice (`fe.material.tensile_failure`).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum TensileFailure {
    #[default]
    None,
    FlexuralStrength,
    Crack,
    Separate,
}

impl Default for FeMaterial {
    fn default() -> Self {
        Self {
            model: MaterialModel::default(),
            density: None,
            shear_modulus: 2.2e9,
            bulk_modulus: 5.26e9,
            yield_stress: 2.12e6,
            hardening_modulus: 0.0,
            failure_strain: 0.35,
            cutoff_pressure: -4.0e6,
            tensile_failure: TensileFailure::None,
            crack_in_rigid_contact: false,
            crack_between_layers: false,
            nonlocal_radius: 0.0,
        }
    }
}

impl FeMaterial {
    /// Young's modulus E = 9KG/(3K+G), Pa (5.79 GPa for the defaults).
    pub fn youngs_modulus(&self) -> f64 {
        let (k, g) = (self.bulk_modulus, self.shear_modulus);
        9.0 * k * g / (3.0 * k + g)
    }

    /// Poisson's ratio nu = (3K-2G)/(6K+2G), - (0.3165 for the defaults).
    pub fn poisson_ratio(&self) -> f64 {
        let (k, g) = (self.bulk_modulus, self.shear_modulus);
        (3.0 * k - 2.0 * g) / (6.0 * k + 2.0 * g)
    }
}

/// Constitutive model of the FE ice.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum MaterialModel {
    /// Isotropic elastic-plastic with failure (*MAT_013).
    #[default]
    ElasticPlasticFailure,
    /// Linear elastic, never fails.
    Elastic,
}

/// The default FE demo: a floating ice plate, clamped at x = 0, pushed down at its free end.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct PlateScenario {
    /// Plate length along x, m.
    pub length: f64,
    /// Plate width along y, m.
    pub width: f64,
    /// Fix all nodes at x = 0.
    pub clamp_root: bool,
    /// Prescribed downward speed of the top nodes within `push_length` of the free end, m/s.
    pub push_speed: f64,
    /// Length of the pushed strip at the free end, m.
    pub push_length: f64,
}

impl Default for PlateScenario {
    fn default() -> Self {
        Self {
            length: 12.0,
            width: 2.0,
            clamp_root: true,
            push_speed: 0.5,
            push_length: 0.5,
        }
    }
}

/// Cone indentation (seed 002 section 2): an ice cone on a fixed base, crushed by a rigid
/// square plate driven down along the cone axis.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ConeScenario {
    /// Base radius, m.
    pub radius: f64,
    /// Height, m.
    pub height: f64,
    /// Initial gap between the plate and the tip, m.
    pub gap: f64,
    /// Plate speed, m/s.
    pub speed: f64,
    /// Edge length of the square plate, m.
    pub plate_size: f64,
}

impl Default for ConeScenario {
    fn default() -> Self {
        Self { radius: 5.0, height: 5.0, gap: 0.001, speed: 10.0, plate_size: 10.0 }
    }
}

/// The ice sheet of the `ship` scenario: level ice (`channel.width_ratio` = 0) or intact ice on
/// both sides of a straight open channel, its near edge at x = 0, extending to x = `length`.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct SheetScenario {
    /// Sheet length along x from the ice edge, m; `None` = the stem's path v T plus two
    /// characteristic lengths (`fe::scenario::sheet_extent`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length: Option<f64>,
    /// Sheet width along y, m (channel included); `None` = the ship breadth plus two
    /// characteristic lengths on each side.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub width: Option<f64>,
    /// Distance from the ice edge to the foremost hull point in the ice's depth band at t = 0, m.
    pub bow_gap: f64,
    /// How far the hull starts forward of that position, m (0: before the ice edge). With
    /// `bow_in_ice` > 0 the stem starts `bow_in_ice - bow_gap` into the sheet, in a notch of the
    /// hull's shape: the bricks with a node inside the hull or within `bow_gap` of it are left
    /// out (`fe::scenario::notch`): the whole bow meets the ice from the start instead of after
    /// the bow's length of travel (50 m for the Uikku). A study option: on test 301 it loads
    /// the unbroken flank at once (docs/fe-model.md "Hull").
    pub bow_in_ice: f64,
    /// Far end and outer sides of the sheet: fixed in the horizontal plane, or free.
    pub far_edges: FarEdges,
    /// Ratio of successive in-plane element sizes outside the refined core (the hull's path
    /// widened by l_c / 2 on each side, and l_c ahead of the final stem position); 1 = uniform
    /// (`fe::scenario::Grading`, docs/fe-model.md "Ship in ice").
    pub growth: f64,
    /// Largest in-plane element size of the graded part, m; `None` = four times the ice
    /// thickness (the cap verified on the floating plate with the sheets' two layers,
    /// tests/hertz_floating_plate.rs). No grading where it is below `growth` x `fe.element_size`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_element_size: Option<f64>,
    /// Factor on the inertia of the bricks' thickness stretch (selective mass scaling,
    /// `fe::thickness_inertia`); 1 = lumped mass alone. Default 8: a 1.43 times longer step for
    /// the Uikku sheet's 0.8 x 0.8 x 0.52 m bricks, the 80 s run of test 301 within 0.3 % of the
    /// lumped mass's (docs/fe-model.md "Thickness inertia").
    pub thickness_inertia: f64,
}

impl Default for SheetScenario {
    fn default() -> Self {
        Self { length: None, width: None, bow_gap: 0.05, bow_in_ice: 0.0, far_edges: FarEdges::default(), growth: 1.2, max_element_size: None, thickness_inertia: 8.0 }
    }
}

/// Boundary condition on the far end and the outer sides of the ice sheet.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum FarEdges {
    /// x and y fixed, z free: the surrounding sheet restrains the edge in its plane and the
    /// edge still floats.
    #[default]
    Fixed,
    /// No support: a floe of the sheet's size.
    Free,
}

/// Penalty contact between the ice and rigid bodies.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ContactSettings {
    pub stiffness: PenaltyForm,
    /// Penalty factor f, - (0.1: LS-DYNA SLSFAC / OpenRadioss STFAC_MDT default).
    pub penalty_factor: f64,
    /// Static and dynamic Coulomb coefficients; absent = `ice.friction`.
    pub static_friction: Option<f64>,
    pub dynamic_friction: Option<f64>,
    /// Exponential decay coefficient of the friction with slip speed, s/m (LS-DYNA DC).
    pub decay: f64,
    /// Ice-ice eroding self-contact on/off, and its Coulomb coefficient (seed 002 Table 5: 0.25).
    pub self_contact: bool,
    pub self_friction: f64,
}

impl Default for ContactSettings {
    fn default() -> Self {
        Self {
            stiffness: PenaltyForm::default(),
            penalty_factor: 0.1,
            static_friction: None,
            dynamic_friction: None,
            decay: 0.0,
            self_contact: true,
            self_friction: 0.25,
        }
    }
}

/// Penalty stiffness form.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum PenaltyForm {
    /// k = f m / dt0^2 (LS-DYNA SOFT=1-like).
    #[default]
    Mass,
    /// k = f K A^2 / V (LS-DYNA SOFT=0).
    Geometric,
}

impl Case {
    /// Density of the FE ice, kg/m^3: `fe.material.density`, else `ice.density`.
    pub fn ice_density_fe(&self) -> f64 {
        self.fe.material.density.unwrap_or(self.ice.density)
    }
}

/// Controls and calibrated constants of the reduced (semi-empirical) mode; see
/// docs/reduced-model.md for the model, the calibration and the sources.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Reduced {
    /// Time step, s; 0 = the time the ship needs for 0.02 m (within 0.005 .. 0.1 s).
    pub time_step: f64,
    /// Node spacing of the ice edge and of the crack arcs, m.
    pub edge_spacing: f64,
    /// Node spacing of the hull waterline, m.
    pub hull_spacing: f64,
    /// Width of the ice sheet across the track, m; 0 = 4 B.
    pub sheet_width: f64,
    /// Distance from the stem to the ice edge at t = 0, m.
    pub start_gap: f64,
    /// Degrees of freedom free to move (surge only when self-propelled).
    pub free_dofs: Vec<Dof>,
    /// Damping ratio of heave, roll and pitch, -.
    pub damping_ratio: f64,
    pub bending: Bending,
    pub crushing: Crushing,
    /// Exponent of the pressure-area law p = sigma_c (A / A_ref)^ex, -.
    pub pressure_area_exponent: f64,
    /// Reference area A_ref of the pressure-area law, m^2.
    pub pressure_area_reference: f64,
    /// Bending-failure coefficient Cf of Pf = Cf (theta/pi)^2 sigma_f h^2, -.
    pub cf: f64,
    /// Breaking-radius coefficient Cl of R = Cl lc (1 + Cv vn), -.
    pub cl: f64,
    /// Speed coefficient Cv of the breaking radius, s/m.
    pub cv: f64,
    /// Half-width s of the uniform scatter of the breaking radius: each crack's R is times a
    /// factor in [1 - s, 1 + s], -.
    pub radius_scatter: f64,
    /// Seed of the scatter's draws.
    pub seed: u64,
    /// Add the Lindqvist (1989) submersion resistance of the broken pieces.
    pub clearing: bool,
    /// Relative change of the contact force that ends the per-step iteration, -.
    pub iteration_tolerance: f64,
    /// Most iterations per step.
    pub max_iterations: usize,
    /// Distance the stem travels into the ice before the steady window opens, m; 0 = L (the
    /// clearing of the broken pieces is fully developed once the stem is one ship length in).
    pub steady_after: f64,
    /// Run until the stem has travelled this far into the ice, m, instead of to run.end_time;
    /// 0 = to run.end_time. Bounded by 10 times the time at the initial speed.
    pub distance: f64,
}

impl Default for Reduced {
    fn default() -> Self {
        Self {
            time_step: 0.0,
            edge_spacing: 0.25,
            hull_spacing: 0.25,
            sheet_width: 0.0,
            start_gap: 0.5,
            free_dofs: vec![Dof::Heave, Dof::Pitch],
            damping_ratio: 0.1,
            bending: Bending::default(),
            crushing: Crushing::default(),
            pressure_area_exponent: -0.3,
            pressure_area_reference: 1.0,
            cf: REDUCED_CF,
            cl: REDUCED_CL,
            cv: REDUCED_CV,
            radius_scatter: REDUCED_RADIUS_SCATTER,
            seed: 1,
            clearing: true,
            iteration_tolerance: 1e-3,
            max_iterations: 20,
            steady_after: 0.0,
            distance: 0.0,
        }
    }
}

/// Calibrated constants of the reduced mode, set once for every case and ship
/// (docs/reduced-model.md, "Constants and calibration").
pub const REDUCED_CF: f64 = 1.5;
pub const REDUCED_CL: f64 = 0.8;
pub const REDUCED_CV: f64 = -0.1;
pub const REDUCED_RADIUS_SCATTER: f64 = 0.3;

/// A rigid-body degree of freedom.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Dof {
    Surge,
    Sway,
    Heave,
    Roll,
    Pitch,
    Yaw,
}

/// Bending-failure criterion of the reduced mode.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum Bending {
    /// Kashtelyan wedge load, radius Cl lc (1 + Cv vn) (seed 000).
    #[default]
    Static,
    /// Load and radius from the rate-dependent beam on a foundation (seed 003, after Varsta).
    Dynamic,
}

/// Crushing pressure of the reduced mode.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum Crushing {
    /// p = ice.crushing_strength (seed 000).
    #[default]
    Constant,
    /// p = ice.crushing_strength (A / A_ref)^ex (Tan 2013).
    PressureArea,
}
