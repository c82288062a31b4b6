//! Case files in TOML: typed schema with SI units and defaults, `--set KEY=VALUE`
//! overrides, range checks, and errors that name the file, line and dotted key.
//!
//! Loading: parse the text (keeping the line of every key) -> apply overrides to the table
//! -> deserialize into `Case` (unknown keys and wrong types rejected) -> range checks.
//! Every key is described in docs/case-reference.md.

mod error;
mod origins;
mod overrides;
mod schema;
mod validate;

pub use error::{CaseError, Location};
pub use schema::*;

use origins::Origins;
use std::path::{Path, PathBuf};

/// The embedded default case (MT Uikku in level ice, coarse FE with the reduced mode beside it).
pub const DEFAULT_CASE_TOML: &str = include_str!("default.toml");

/// Source name of the embedded default case in messages.
const DEFAULT_SOURCE: &str = "<default case>";

/// A loaded, validated case.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedCase {
    pub case: Case,
    /// The file name (or `<default case>`) used in messages.
    pub source_name: String,
    /// Directory of the case file; relative paths such as `ship.hull_file` start here.
    pub base_dir: PathBuf,
    /// The fully resolved case (defaults filled, overrides applied) as TOML text.
    pub resolved_toml: String,
}

impl LoadedCase {
    /// The same resolved case with further `--set`-style overrides applied (e.g. the reduced-mode
    /// run beside an FE run); messages name the same source.
    pub fn with_overrides(&self, sets: &[String]) -> Result<LoadedCase, CaseError> {
        load_text(&self.resolved_toml, &self.source_name, self.base_dir.clone(), sets)
    }

    /// `ship.hull_file` resolved against the case file's directory.
    pub fn hull_path(&self) -> Option<PathBuf> {
        self.case
            .ship
            .hull_file
            .as_ref()
            .map(|p| self.base_dir.join(p))
    }
}

/// Loads a case: `path = None` means the embedded default case (source name `<default case>`).
/// `overrides` are strings "dotted.key=value" applied on top of the file before typing.
pub fn load(path: Option<&Path>, overrides: &[String]) -> Result<LoadedCase, CaseError> {
    let Some(path) = path else {
        return load_text(
            DEFAULT_CASE_TOML,
            DEFAULT_SOURCE,
            PathBuf::from("."),
            overrides,
        );
    };
    let source_name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| read_error(&source_name, &e))?;
    let base_dir = match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir.to_path_buf(),
        _ => PathBuf::from("."),
    };
    load_text(&text, &source_name, base_dir, overrides)
}

/// Same as `load`, from a string (for tests); `source_name` appears in error messages and
/// relative paths start at the current directory.
pub fn load_str(
    text: &str,
    source_name: &str,
    overrides: &[String],
) -> Result<LoadedCase, CaseError> {
    load_text(text, source_name, PathBuf::from("."), overrides)
}

/// Same as `load_str` with relative paths starting at `base_dir` and no overrides: reloads
/// a resolved case saved elsewhere (a checkpoint).
pub fn load_str_in(text: &str, source_name: &str, base_dir: &Path) -> Result<LoadedCase, CaseError> {
    load_text(text, source_name, base_dir.to_path_buf(), &[])
}

fn load_text(
    text: &str,
    source_name: &str,
    base_dir: PathBuf,
    sets: &[String],
) -> Result<LoadedCase, CaseError> {
    let (mut table, mut origins) = Origins::parse(text, source_name)?;
    for raw in sets {
        let ov = overrides::parse(raw)?;
        overrides::apply(&mut table, &ov)?;
        origins.record_override(&ov.key, &ov.raw);
    }
    let case = typed(&table, &origins)?;
    validate::validate(&case, &base_dir, &origins)?;
    let resolved_toml = toml::to_string(&case).map_err(|e| {
        CaseError::new(
            origins.file(),
            None,
            format!("cannot write the resolved case: {e}"),
        )
    })?;
    Ok(LoadedCase {
        case,
        source_name: source_name.to_string(),
        base_dir,
        resolved_toml,
    })
}

/// Deserializes the table into `Case`. The table is written back to TOML text first so that
/// toml's error spans identify the offending dotted key, which `origins` maps to its source.
fn typed(table: &toml::Table, origins: &Origins) -> Result<Case, CaseError> {
    let internal = |e: toml::ser::Error| {
        CaseError::new(
            origins.file(),
            None,
            format!("internal error while typing the case: {e}"),
        )
    };
    let schema = toml::Table::try_from(Case::default()).map_err(internal)?;
    require_tables(table, &schema, "", origins)?;
    let text = toml::to_string(table).map_err(internal)?;
    toml::from_str::<Case>(&text).map_err(|e| {
        let key = e.span().and_then(|span| origins::key_at(&text, span.start));
        let location = key
            .as_deref()
            .map_or_else(|| origins.file(), |k| origins.locate(k));
        CaseError::new(
            location,
            key.as_deref(),
            error::describe(e.message(), key.as_deref()),
        )
    })
}

/// Rejects a non-table where the schema (the serialized default case) has a table; serde
/// would otherwise accept an array such as `ice = [1.0, 910.0]` as a struct, field by field.
fn require_tables(
    given: &toml::Table,
    schema: &toml::Table,
    prefix: &str,
    origins: &Origins,
) -> Result<(), CaseError> {
    for (key, value) in given {
        let Some(toml::Value::Table(expected)) = schema.get(key) else {
            continue;
        };
        let path = origins::join(prefix, key);
        match value {
            toml::Value::Table(sub) => require_tables(sub, expected, &path, origins)?,
            other => {
                let message = format!("expected a table for `{path}`, found {}", other.type_str());
                return Err(CaseError::new(origins.locate(&path), Some(&path), message));
            }
        }
    }
    Ok(())
}

/// "case.toml: cannot read file: No such file or directory" (the OS error code dropped).
fn read_error(source_name: &str, error: &std::io::Error) -> CaseError {
    let text = error.to_string();
    let reason = text.split(" (os error").next().unwrap_or(&text); // split always yields one item
    let location = Location::File {
        source_name: source_name.to_string(),
        line: None,
    };
    CaseError::new(location, None, format!("cannot read file: {reason}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sets(items: &[&str]) -> Vec<String> {
        items.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn default_case_loads() -> Result<(), Box<dyn std::error::Error>> {
        let loaded = load(None, &[]).map_err(|e| format!("default case must load: {e}"))?;
        let case = &loaded.case;
        assert_eq!(loaded.source_name, "<default case>");
        assert_eq!(case.mode, Mode::Fe);
        assert_eq!(case.fe.scenario, Scenario::Ship);
        assert_eq!(case.ice.thickness, 1.04);
        assert_eq!(case.ship.speed, 1.0);
        assert_eq!(case.fe.element_size, 2.0);
        assert_eq!(case.fe.layers, 2);
        assert!(case.fe.compare_reduced);
        assert_eq!(case.run.end_time, 15.0);
        Ok(())
    }

    #[test]
    fn empty_file_gives_schema_defaults() -> Result<(), Box<dyn std::error::Error>> {
        let loaded = load_str("", "empty.toml", &[]).map_err(|e| format!("empty case must load: {e}"))?;
        assert_eq!(loaded.case, Case::default());
        Ok(())
    }

    #[test]
    fn overrides_apply() -> Result<(), Box<dyn std::error::Error>> {
        let ov = sets(&[
            "ice.thickness=0.77",
            "fe.material.yield_stress=3e6",
            "mode=\"reduced\"",
        ]);
        let case = load(None, &ov).map_err(|e| format!("overrides must apply: {e}"))?.case;
        assert_eq!(case.ice.thickness, 0.77);
        assert_eq!(case.fe.material.yield_stress, 3e6);
        assert_eq!(case.mode, Mode::Reduced);
        Ok(())
    }

    #[test]
    fn unquoted_string_and_integer_overrides() -> Result<(), Box<dyn std::error::Error>> {
        let ov = sets(&[
            "mode=reduced",
            "fe.material.density = 900",
            "title=Uikku test 301",
        ]);
        let case = load(None, &ov).map_err(|e| format!("overrides must apply: {e}"))?.case;
        assert_eq!(case.mode, Mode::Reduced);
        assert_eq!(case.ice_density_fe(), 900.0);
        assert_eq!(case.title, "Uikku test 301");
        Ok(())
    }

    #[test]
    fn type_error_on_override() {
        let err = load(None, &sets(&["ice.thickness=abc"])).unwrap_err();
        assert_eq!(err.location, Location::Set("ice.thickness=abc".into()));
        assert_eq!(err.key.as_deref(), Some("ice.thickness"));
        let text = err.to_string();
        assert!(
            text.starts_with(
                "--set ice.thickness=abc: expected a number (float) for `ice.thickness`"
            ),
            "{text}"
        );
    }

    #[test]
    fn override_replaces_file_line() {
        let err = load_str(
            "[ice]\nthickness = 1.0\n",
            "c.toml",
            &sets(&["ice.thickness=-2"]),
        )
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            "--set ice.thickness=-2: ice.thickness = -2: must be > 0 m"
        );
    }

    #[test]
    fn resolved_toml_round_trips() -> Result<(), Box<dyn std::error::Error>> {
        let loaded =
            load(None, &sets(&["ship.speed=1.0", "fe.material.density=905"])).map_err(|e| format!("loads: {e}"))?;
        let again =
            load_str(&loaded.resolved_toml, "resolved.toml", &[]).map_err(|e| format!("resolved case must load: {e}"))?;
        assert_eq!(again.case, loaded.case);
        assert!(loaded.resolved_toml.contains("yield_stress"));
        Ok(())
    }

    #[test]
    fn derived_elastic_constants_of_seed_002_ice() {
        // seed 002 Table 3: G = 2.2 GPa, K = 5.26 GPa -> E = 5.79 GPa, nu = 0.3165.
        let m = FeMaterial::default();
        assert!(
            (m.youngs_modulus() - 5.792e9).abs() < 1e6,
            "{}",
            m.youngs_modulus()
        );
        assert!(
            (m.poisson_ratio() - 0.3165).abs() < 1e-4,
            "{}",
            m.poisson_ratio()
        );
    }

    #[test]
    fn every_key_is_documented() -> Result<(), Box<dyn std::error::Error>> {
        let doc = include_str!("../../docs/case-reference.md");
        let mut case = Case::default();
        case.ship.hull_file = Some(PathBuf::from("hull.stl"));
        case.fe.material.density = Some(910.0);
        case.fe.sheet.length = Some(50.0);
        case.fe.sheet.width = Some(80.0);
        let table = toml::Table::try_from(case).map_err(|e| format!("the case serializes: {e}"))?;
        let mut stack = vec![(String::new(), &table)];
        while let Some((prefix, table)) = stack.pop() {
            for (key, value) in table {
                let path = origins::join(&prefix, key);
                match value {
                    toml::Value::Table(sub) => {
                        assert!(
                            doc.contains(&format!("`[{path}]`")),
                            "no section for [{path}]"
                        );
                        stack.push((path, sub));
                    }
                    _ => assert!(
                        doc.contains(&format!("| `{key}` |")),
                        "`{path}` is not documented"
                    ),
                }
            }
        }
        Ok(())
    }
}
