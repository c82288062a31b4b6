//! `--set KEY=VALUE` overrides, applied to the parsed case table before it is typed.
//!
//! KEY is a dotted path (`fe.material.yield_stress`). VALUE is read as a TOML value
//! (`0.77`, `3e6`, `true`, `"reduced"`, `[1, 2]`); if it is not valid TOML it is taken
//! as a plain string, so `mode=reduced` and `ship.hull_file=hulls/uikku.stl` work unquoted.
//! Missing tables on the path are created; unknown keys are rejected later, when typed.

use super::error::{CaseError, Location};
use toml::{Table, Value};

/// One parsed override.
pub(crate) struct Override {
    /// The string as given, for error messages.
    pub raw: String,
    /// The dotted key, segments trimmed.
    pub key: String,
    pub value: Value,
}

/// Splits `raw` at the first `=` into a dotted key and a value.
pub(crate) fn parse(raw: &str) -> Result<Override, CaseError> {
    let fail = |message: &str| CaseError::new(Location::Set(raw.to_string()), None, message);
    let (key, value) = raw
        .split_once('=')
        .ok_or_else(|| fail("expected KEY=VALUE, e.g. ice.thickness=0.8"))?;
    let segments: Vec<&str> = key.split('.').map(str::trim).collect();
    if segments.iter().any(|s| s.is_empty()) {
        return Err(fail(
            "the key must be dotted names, e.g. fe.material.yield_stress",
        ));
    }
    Ok(Override {
        raw: raw.to_string(),
        key: segments.join("."),
        value: parse_value(value.trim()),
    })
}

/// Reads `text` as one TOML value; falls back to the plain string.
fn parse_value(text: &str) -> Value {
    let parsed = toml::from_str::<Table>(&format!("v = {text}")).ok();
    match parsed {
        Some(mut table) if table.len() == 1 => table
            .remove("v")
            .unwrap_or_else(|| Value::String(text.to_string())),
        _ => Value::String(text.to_string()),
    }
}

/// Sets the override's key in `table`, creating missing tables along the way.
pub(crate) fn apply(table: &mut Table, ov: &Override) -> Result<(), CaseError> {
    let mut segments: Vec<&str> = ov.key.split('.').collect();
    let last = segments.pop().unwrap_or_default(); // ok: `parse` guarantees at least one segment
    let mut current = table;
    let mut path = String::new();
    for segment in segments {
        path = if path.is_empty() {
            segment.to_string()
        } else {
            format!("{path}.{segment}")
        };
        let entry = current
            .entry(segment.to_string())
            .or_insert_with(|| Value::Table(Table::new()));
        current = match entry {
            Value::Table(sub) => sub,
            other => {
                let message = format!("`{path}` is a {}, not a table", other.type_str());
                return Err(CaseError::new(
                    Location::Set(ov.raw.clone()),
                    Some(&path),
                    message,
                ));
            }
        };
    }
    current.insert(last.to_string(), ov.value.clone());
    Ok(())
}
