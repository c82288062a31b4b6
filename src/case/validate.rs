//! Range checks on a typed case. Every error names the dotted key and, through `Origins`,
//! the line or `--set` that gave the value. Ranges are listed in docs/case-reference.md.

use super::error::CaseError;
use super::origins::Origins;
use super::schema::{Case, Dof, Fe, Propulsion, Reduced, Scenario, Ship};
use std::path::Path;
use Hi::{Le, Lt};
use Lo::{Ge, Gt};

/// Checks every key of `case`; `base_dir` is where relative paths (ship.hull_file) start.
pub(crate) fn validate(case: &Case, base_dir: &Path, origins: &Origins) -> Result<(), CaseError> {
    let c = Checker { origins };
    for (key, value, lo, hi, unit) in ranges(case) {
        c.range(key, value, lo, hi, unit)?;
    }
    for (key, value, max, scale) in pressures(case) {
        c.pascals(key, value, max, scale)?;
    }
    hull_file(&c, &case.ship, base_dir)?;
    ship_consistent(&c, case)?;
    if case.fe.scenario == Scenario::PlateBending {
        plate_fits(&c, &case.fe)?;
    }
    if case.fe.scenario == Scenario::Cone {
        cone_fits(&c, &case.fe)?;
    }
    if case.fe.scenario == Scenario::Ship {
        sheet_fits(&c, &case.fe)?;
    }
    Ok(())
}

/// The ship scenario's sheet bends: at least two layers through the thickness (one brick
/// through the depth has no bending strain at its centre point), and at least two elements
/// along a given sheet length and width.
fn sheet_fits(c: &Checker, fe: &Fe) -> Result<(), CaseError> {
    if fe.layers < 2 {
        let message = format!("fe.layers = {}: must be >= 2 for fe.scenario = \"ship\" (the sheet must bend)", fe.layers);
        return Err(c.cross_error("fe.layers", "fe.scenario", message));
    }
    for (key, side) in [("fe.sheet.length", fe.sheet.length), ("fe.sheet.width", fe.sheet.width)] {
        if let Some(side) = side {
            if side < 2.0 * fe.element_size {
                let message = format!("{key} = {}: must be >= 2 fe.element_size = {} m", num(side), num(2.0 * fe.element_size));
                return Err(c.cross_error(key, "fe.element_size", message));
            }
        }
    }
    Ok(())
}

/// The cone needs several elements across its radius and height.
fn cone_fits(c: &Checker, fe: &Fe) -> Result<(), CaseError> {
    for (other, side) in [("fe.cone.radius", fe.cone.radius), ("fe.cone.height", fe.cone.height)] {
        if fe.element_size >= 0.5 * side {
            let message = format!("fe.element_size = {}: must be < half of {other} = {} m", num(fe.element_size), num(side));
            return Err(c.cross_error("fe.element_size", other, message));
        }
    }
    Ok(())
}

/// (dotted key, value, lower bound, upper bound, unit) of every plain range check.
type Range = (&'static str, f64, Lo, Hi, &'static str);

fn ranges(case: &Case) -> Vec<Range> {
    let (ice, ship, water, run, fe) = (&case.ice, &case.ship, &case.water, &case.run, &case.fe);
    let (bv, m, p) = (&fe.bulk_viscosity, &fe.material, &fe.plate);
    let mut list = vec![
        ("ice.thickness", ice.thickness, Gt(0.0), Le(20.0), "m"),
        ("ice.density", ice.density, Ge(700.0), Le(1000.0), "kg/m^3"),
        ("ice.poisson_ratio", ice.poisson_ratio, Ge(0.0), Lt(0.5), ""),
        ("ice.friction", ice.friction, Ge(0.0), Le(1.0), ""),
        // Sea ice: K_IC^2 / E' of a few to some 20 J/m^2 (fe::cohesive); kJ/m^2 is a unit slip.
        ("ice.fracture_energy", ice.fracture_energy, Ge(0.0), Le(1000.0), "J/m^2"),
        // Sea ice: 3.6-62 m/s measured (fe::crack_release); above the shear wave speed is a slip.
        ("ice.crack_speed", ice.crack_speed, Ge(0.0), Le(2000.0), "m/s"),
        // Of the order of the ice thickness (fe::nonlocal); beyond some 100 m a unit slip.
        ("fe.material.nonlocal_radius", m.nonlocal_radius, Ge(0.0), Le(100.0), "m"),
        ("ship.speed", ship.speed, Ge(0.0), Le(20.0), "m/s"),
        (
            "channel.width_ratio",
            case.channel.width_ratio,
            Ge(0.0),
            Le(1.0),
            "",
        ),
        (
            "water.density",
            water.density,
            Ge(900.0),
            Le(1100.0),
            "kg/m^3",
        ),
        ("water.level", water.level, Lo::Any, Hi::Any, "m"),
        (
            "water.drag_coefficient",
            water.drag_coefficient,
            Ge(0.0),
            Le(10.0),
            "",
        ),
        ("run.end_time", run.end_time, Gt(0.0), Le(1e5), "s"),
        (
            "run.output_interval",
            run.output_interval,
            Gt(0.0),
            Hi::Any,
            "s",
        ),
        (
            "run.history_interval",
            run.history_interval,
            Ge(0.0),
            Hi::Any,
            "s",
        ),
        ("run.gravity", run.gravity, Ge(0.0), Le(100.0), "m/s^2"),
        ("run.checkpoint_interval", run.checkpoint_interval, Ge(0.0), Hi::Any, "s"),
        ("fe.element_size", fe.element_size, Gt(0.0), Le(100.0), "m"),
        // Exact for any sensible count; a huge one still fails the bound.
        ("fe.layers", fe.layers as f64, Ge(1.0), Le(50.0), ""),
        (
            "fe.time_step_scale",
            fe.time_step_scale,
            Gt(0.0),
            Le(1.0),
            "",
        ),
        // 0: the step never grows; 1: it may double from one step to the next.
        ("fe.time_step_growth", fe.time_step_growth, Ge(0.0), Le(1.0), ""),
        (
            "fe.hourglass.coefficient",
            fe.hourglass.coefficient,
            Ge(0.0),
            Le(0.5),
            "",
        ),
        (
            "fe.bulk_viscosity.quadratic",
            bv.quadratic,
            Ge(0.0),
            Hi::Any,
            "",
        ),
        ("fe.bulk_viscosity.linear", bv.linear, Ge(0.0), Hi::Any, ""),
        (
            "fe.max_energy_error",
            fe.max_energy_error,
            Gt(0.0),
            Le(10.0),
            "",
        ),
        // Below 1e-9 the run would grind on for 1e9 times its planned steps.
        ("fe.min_time_step_fraction", fe.min_time_step_fraction, Ge(1e-9), Lt(1.0), ""),
        (
            "fe.material.hardening_modulus",
            m.hardening_modulus,
            Ge(0.0),
            Hi::Any,
            "Pa",
        ),
        (
            "fe.material.failure_strain",
            m.failure_strain,
            Gt(0.0),
            Le(10.0),
            "",
        ),
        (
            "fe.material.cutoff_pressure",
            m.cutoff_pressure,
            Lo::Any,
            Le(0.0),
            "Pa",
        ),
        ("fe.plate.length", p.length, Gt(0.0), Hi::Any, "m"),
        ("fe.plate.width", p.width, Gt(0.0), Hi::Any, "m"),
        ("fe.plate.push_speed", p.push_speed, Ge(0.0), Hi::Any, "m/s"),
        ("fe.plate.push_length", p.push_length, Gt(0.0), Hi::Any, "m"),
        ("fe.cone.radius", fe.cone.radius, Gt(0.0), Hi::Any, "m"),
        ("fe.cone.height", fe.cone.height, Gt(0.0), Hi::Any, "m"),
        ("fe.cone.gap", fe.cone.gap, Ge(0.0), Hi::Any, "m"),
        ("fe.cone.speed", fe.cone.speed, Ge(0.0), Hi::Any, "m/s"),
        ("fe.cone.plate_size", fe.cone.plate_size, Gt(0.0), Hi::Any, "m"),
        ("fe.sheet.bow_gap", fe.sheet.bow_gap, Ge(0.0), Hi::Any, "m"),
        ("fe.sheet.bow_in_ice", fe.sheet.bow_in_ice, Ge(0.0), Le(1e4), "m"),
        // 1.5 at most: beyond that it is a jump in size, not a grading (docs/fe-model.md "Ship in ice").
        ("fe.sheet.growth", fe.sheet.growth, Ge(1.0), Le(1.5), ""),
        // Beyond 16 the step gains nothing more (the in-plane modes set it) and the thickness
        // stretch slows four times (fe::thickness_inertia).
        ("fe.sheet.thickness_inertia", fe.sheet.thickness_inertia, Ge(1.0), Le(16.0), ""),
        // sqrt(f) < 2 keeps a node on its penalty spring stable; 1 is already stiff.
        ("fe.contact.penalty_factor", fe.contact.penalty_factor, Gt(0.0), Le(1.0), ""),
        ("fe.contact.decay", fe.contact.decay, Ge(0.0), Hi::Any, "s/m"),
        ("fe.contact.self_friction", fe.contact.self_friction, Ge(0.0), Le(1.0), ""),
        ("ship.draught", ship.draught, Ge(0.0), Le(50.0), "m"),
        ("ship.vertical_centre_of_gravity", ship.vertical_centre_of_gravity, Ge(0.0), Le(100.0), "m"),
        ("ship.bollard_pull", ship.bollard_pull, Ge(0.0), Le(1e8), "N"),
        ("ship.open_water_speed", ship.open_water_speed, Ge(0.0), Le(30.0), "m/s"),
    ];
    list.extend(reduced_ranges(&case.reduced));
    for (key, mu) in [("fe.contact.static_friction", fe.contact.static_friction), ("fe.contact.dynamic_friction", fe.contact.dynamic_friction)] {
        if let Some(mu) = mu {
            list.push((key, mu, Ge(0.0), Le(1.0), ""));
        }
    }
    for (key, side) in [("fe.sheet.length", fe.sheet.length), ("fe.sheet.width", fe.sheet.width), ("fe.sheet.max_element_size", fe.sheet.max_element_size)] {
        if let Some(side) = side {
            list.push((key, side, Gt(0.0), Le(1e4), "m"));
        }
    }
    if let Some(density) = m.density {
        list.push(("fe.material.density", density, Gt(0.0), Le(1e5), "kg/m^3"));
    }
    list
}

fn reduced_ranges(r: &Reduced) -> Vec<Range> {
    vec![
        ("reduced.time_step", r.time_step, Ge(0.0), Le(1.0), "s"),
        ("reduced.edge_spacing", r.edge_spacing, Ge(0.01), Le(5.0), "m"),
        ("reduced.hull_spacing", r.hull_spacing, Ge(0.01), Le(5.0), "m"),
        ("reduced.sheet_width", r.sheet_width, Ge(0.0), Le(1e4), "m"),
        ("reduced.start_gap", r.start_gap, Ge(0.0), Le(1e3), "m"),
        ("reduced.damping_ratio", r.damping_ratio, Ge(0.0), Le(2.0), ""),
        ("reduced.pressure_area_exponent", r.pressure_area_exponent, Ge(-1.0), Le(0.0), ""),
        ("reduced.pressure_area_reference", r.pressure_area_reference, Gt(0.0), Le(1e4), "m^2"),
        ("reduced.cf", r.cf, Gt(0.0), Le(100.0), ""),
        ("reduced.cl", r.cl, Gt(0.0), Le(10.0), ""),
        ("reduced.cv", r.cv, Ge(-10.0), Le(10.0), "s/m"),
        ("reduced.radius_scatter", r.radius_scatter, Ge(0.0), Lt(1.0), ""),
        ("reduced.iteration_tolerance", r.iteration_tolerance, Gt(0.0), Le(1.0), ""),
        ("reduced.max_iterations", r.max_iterations as f64, Ge(1.0), Le(1000.0), ""),
        ("reduced.steady_after", r.steady_after, Ge(0.0), Hi::Any, "m"),
        ("reduced.distance", r.distance, Ge(0.0), Le(1e5), "m"),
    ]
}

/// Cross-key checks of the ship: a towed ship's surge is prescribed; a self-propelled one
/// needs its thrust curve; an imported hull needs its draught.
fn ship_consistent(c: &Checker, case: &Case) -> Result<(), CaseError> {
    let (ship, r) = (&case.ship, &case.reduced);
    let surge_free = r.free_dofs.contains(&Dof::Surge);
    match ship.propulsion {
        Propulsion::Towed if surge_free => {
            let message = "reduced.free_dofs contains \"surge\", but ship.propulsion = \"towed\" prescribes it (use ship.propulsion = \"net_thrust\")".to_string();
            return Err(c.cross_error("reduced.free_dofs", "ship.propulsion", message));
        }
        Propulsion::NetThrust => {
            for (key, value) in [("ship.bollard_pull", ship.bollard_pull), ("ship.open_water_speed", ship.open_water_speed)] {
                if value <= 0.0 {
                    let message = format!("{key} = {}: must be > 0 with ship.propulsion = \"net_thrust\"", num(value));
                    return Err(c.cross_error(key, "ship.propulsion", message));
                }
            }
        }
        Propulsion::Towed => {}
    }
    if ship.hull_file.is_some() && ship.draught <= 0.0 {
        let message = "ship.draught must be given (> 0: the keel's depth below the waterline) with ship.hull_file".to_string();
        return Err(c.cross_error("ship.draught", "ship.hull_file", message));
    }
    Ok(())
}

/// Strengths and moduli in Pa: (dotted key, value, upper bound, unit-mistake scale).
fn pressures(case: &Case) -> [(&'static str, f64, f64, Scale); 6] {
    let (ice, m) = (&case.ice, &case.fe.material);
    [
        (
            "ice.flexural_strength",
            ice.flexural_strength,
            10e6,
            Scale::Strength,
        ),
        (
            "ice.crushing_strength",
            ice.crushing_strength,
            50e6,
            Scale::Strength,
        ),
        (
            "ice.elastic_modulus",
            ice.elastic_modulus,
            20e9,
            Scale::Modulus,
        ),
        (
            "fe.material.shear_modulus",
            m.shear_modulus,
            1e12,
            Scale::Modulus,
        ),
        (
            "fe.material.bulk_modulus",
            m.bulk_modulus,
            1e12,
            Scale::Modulus,
        ),
        (
            "fe.material.yield_stress",
            m.yield_stress,
            1e10,
            Scale::Strength,
        ),
    ]
}

/// `ship.hull_file`, when given, must be an existing .stl or .obj file.
fn hull_file(c: &Checker, ship: &Ship, base_dir: &Path) -> Result<(), CaseError> {
    let Some(path) = &ship.hull_file else {
        return Ok(());
    };
    let shown = format!("ship.hull_file = {:?}", path.display().to_string());
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if !matches!(extension.as_deref(), Some("stl" | "obj")) {
        return Err(c.error(
            "ship.hull_file",
            format!("{shown}: must be an .stl or .obj file"),
        ));
    }
    let full = base_dir.join(path);
    if !full.is_file() {
        let message = format!("{shown}: file not found ({})", full.display());
        return Err(c.error("ship.hull_file", message));
    }
    // The hull must be a closed, outward-oriented surface (holes and inverted normals are
    // reported with the hull file's own line).
    if let Err(e) = crate::hull::import(&full) {
        return Err(c.error("ship.hull_file", format!("{shown}: not a usable hull: {e}")));
    }
    Ok(())
}

/// Cross-key checks of the plate scenario: at least one element along each side, and the
/// pushed strip lies on the plate.
fn plate_fits(c: &Checker, fe: &Fe) -> Result<(), CaseError> {
    let size = fe.element_size;
    for (other, side) in [
        ("fe.plate.length", fe.plate.length),
        ("fe.plate.width", fe.plate.width),
    ] {
        if size > side {
            let message = format!(
                "fe.element_size = {}: must be <= {other} = {} m",
                num(size),
                num(side)
            );
            return Err(c.cross_error("fe.element_size", other, message));
        }
    }
    let (push, length) = (fe.plate.push_length, fe.plate.length);
    if push > length {
        let message = format!(
            "fe.plate.push_length = {}: must be <= fe.plate.length = {} m",
            num(push),
            num(length)
        );
        return Err(c.cross_error("fe.plate.push_length", "fe.plate.length", message));
    }
    Ok(())
}

/// Lower bound of a range.
#[derive(Clone, Copy)]
enum Lo {
    Gt(f64),
    Ge(f64),
    Any,
}

/// Upper bound of a range.
#[derive(Clone, Copy)]
enum Hi {
    Lt(f64),
    Le(f64),
    Any,
}

impl Lo {
    /// The rule `value` breaks, e.g. "> 0".
    fn broken(&self, value: f64) -> Option<String> {
        match *self {
            Gt(b) if value <= b => Some(format!("> {}", num(b))),
            Ge(b) if value < b => Some(format!(">= {}", num(b))),
            _ => None,
        }
    }
}

impl Hi {
    fn broken(&self, value: f64) -> Option<String> {
        match *self {
            Lt(b) if value >= b => Some(format!("< {}", num(b))),
            Le(b) if value > b => Some(format!("<= {}", num(b))),
            _ => None,
        }
    }
}

/// Which unit prefixes a too-small pressure value probably was written in.
#[derive(Clone, Copy)]
enum Scale {
    /// Strengths: kPa or MPa.
    Strength,
    /// Elastic moduli: MPa or GPa.
    Modulus,
}

impl Scale {
    /// Smallest plausible value in Pa, and the suggested rewrites of `value`.
    fn plausible(&self, value: f64) -> (f64, String) {
        match self {
            Scale::Strength => (1e3, format!("{value}e3 (kPa) or {value}e6 (MPa)")),
            Scale::Modulus => (1e6, format!("{value}e6 (MPa) or {value}e9 (GPa)")),
        }
    }
}

struct Checker<'a> {
    origins: &'a Origins,
}

impl Checker<'_> {
    fn error(&self, key: &str, message: String) -> CaseError {
        CaseError::new(self.origins.locate(key), Some(key), message)
    }

    /// An error about `key` that depends on `other`: located where `key` was given, else
    /// where `other` was given.
    fn cross_error(&self, key: &str, other: &str, message: String) -> CaseError {
        let origins = self.origins;
        let location = origins
            .given(key)
            .or_else(|| origins.given(other))
            .unwrap_or_else(|| origins.file());
        CaseError::new(location, Some(key), message)
    }

    /// `value` must be finite and within (lo, hi); `unit` is appended to the bound.
    fn range(&self, key: &str, value: f64, lo: Lo, hi: Hi, unit: &str) -> Result<(), CaseError> {
        let rule = if value.is_finite() {
            lo.broken(value)
                .or_else(|| hi.broken(value))
                .map(|rule| format!("must be {rule} {unit}"))
        } else {
            Some("must be a finite number".to_string())
        };
        match rule {
            Some(rule) => {
                Err(self.error(key, format!("{key} = {}: {}", num(value), rule.trim_end())))
            }
            None => Ok(()),
        }
    }

    /// A pressure in Pa within (0, max], and not so small that it was likely given in kPa,
    /// MPa or GPa (a unit mistake that would otherwise run silently).
    fn pascals(&self, key: &str, value: f64, max: f64, scale: Scale) -> Result<(), CaseError> {
        self.range(key, value, Gt(0.0), Le(max), "Pa")?;
        let (min, suggestion) = scale.plausible(value);
        if value < min {
            let message = format!(
                "{key} = {}: implausibly small for a value in Pa (below {} Pa); did you mean {suggestion}?",
                num(value),
                num(min)
            );
            return Err(self.error(key, message));
        }
        Ok(())
    }
}

/// Short number display: 0.5, 910, 2.5e6, -4e6.
fn num(value: f64) -> String {
    let size = value.abs();
    if size != 0.0 && !(1e-3..1e5).contains(&size) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}
