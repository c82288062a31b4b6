//! Collect: one row per case with its index, directory, status, error, varied keys and every
//! numeric or boolean scalar of its summary.json (nested tables flattened with dots, arrays
//! left out), written to OUT/sweep.csv and OUT/sweep.json. A case without summary.json is
//! "failed" when the runner left failed.txt, else "missing"; so is a case whose directory holds
//! another case.toml (the sweep file changed and was not run again).

use std::collections::BTreeSet;
use std::path::Path;

use serde_json::{json, Map, Value};

use super::expand::{self, Case};
use super::spec::Spec;
use super::{SweepError, FAILED};

/// The collected table.
#[derive(Debug)]
pub struct Table {
    pub columns: Vec<String>,
    /// One row per case in case order, one value per column (null = no value).
    pub rows: Vec<Vec<Value>>,
}

const FIXED: [&str; 4] = ["index", "dir", "status", "error"];

/// Reads every case's summary under `out` and writes OUT/sweep.csv and OUT/sweep.json.
pub fn collect(out: &Path, spec: &Spec, cases: &[Case]) -> Result<Table, SweepError> {
    let keys: Vec<String> = spec.vary.iter().map(|a| a.key.clone()).collect();
    let mut scalars = Vec::new();
    let mut names = BTreeSet::new();
    for c in cases {
        let mut flat = Map::new();
        let dir = expand::dir(out, c);
        // A case directory left by a different sweep (another case.toml) does not count.
        let current = std::fs::read_to_string(dir.join("case.toml")).is_ok_and(|t| t == c.toml);
        let (status, error) = match super::read_summary(&dir).filter(|_| current) {
            Some(s) => {
                flatten(&s, "", &mut flat);
                let status = s["status"].as_str().unwrap_or("unknown").to_string();
                (status, s["error"].clone())
            }
            None => match std::fs::read_to_string(dir.join(FAILED)) {
                Ok(why) if current => ("failed".to_string(), Value::String(why.trim().to_string())),
                _ => ("missing".to_string(), Value::Null),
            },
        };
        names.extend(flat.keys().filter(|k| !keys.contains(k) && !FIXED.contains(&k.as_str())).cloned());
        scalars.push((status, error, flat));
    }
    let mut columns: Vec<String> = FIXED.iter().map(|s| s.to_string()).collect();
    columns.extend(keys.iter().cloned());
    columns.extend(names.iter().cloned());
    let rows = cases
        .iter()
        .zip(scalars)
        .map(|(c, (status, error, flat))| {
            let mut row = vec![json!(c.index), json!(c.name), json!(status), error];
            row.extend(c.varied.iter().map(|(_, v)| toml_to_json(v)));
            row.extend(names.iter().map(|n| flat.get(n).cloned().unwrap_or(Value::Null)));
            row
        })
        .collect();
    let table = Table { columns, rows };
    table.write(out, spec)?;
    Ok(table)
}

impl Table {
    fn write(&self, out: &Path, spec: &Spec) -> Result<(), SweepError> {
        std::fs::create_dir_all(out).map_err(|e| SweepError(format!("{}: {e}", out.display())))?;
        let mut csv = csv_line(self.columns.iter().cloned());
        for row in &self.rows {
            csv += &csv_line(row.iter().map(cell));
        }
        expand::write_text(&out.join("sweep.csv"), &csv)?;
        let cases: Vec<Value> = self.rows.iter().map(|row| Value::Object(self.columns.iter().cloned().zip(row.iter().cloned()).collect())).collect();
        let doc = json!({ "sweep": spec.source_name, "columns": self.columns, "cases": cases });
        let text = serde_json::to_string_pretty(&doc).map_err(|e| SweepError(format!("cannot encode sweep.json: {e}")))?;
        expand::write_text(&out.join("sweep.json"), &(text + "\n"))
    }

    /// How many cases have `status`.
    pub fn count(&self, status: &str) -> usize {
        self.rows.iter().filter(|r| r[2] == status).count()
    }

    /// "collected 4 cases (3 completed, 1 failed, 0 missing) into OUT/sweep.csv and OUT/sweep.json".
    pub fn report(&self, out: &Path) -> String {
        let (done, missing) = (self.count("completed"), self.count("missing"));
        format!(
            "collected {} cases ({done} completed, {} failed or interrupted, {missing} missing) into {} and {}",
            self.rows.len(),
            self.rows.len() - done - missing,
            out.join("sweep.csv").display(),
            out.join("sweep.json").display()
        )
    }
}

/// Numeric and boolean leaves of `v` under dotted names; strings, nulls and arrays are left out.
fn flatten(v: &Value, prefix: &str, out: &mut Map<String, Value>) {
    let Value::Object(m) = v else { return };
    for (k, v) in m {
        let name = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
        match v {
            Value::Number(_) | Value::Bool(_) => {
                out.insert(name, v.clone());
            }
            Value::Object(_) => flatten(v, &name, out),
            _ => {}
        }
    }
}

fn toml_to_json(v: &toml::Value) -> Value {
    match v {
        toml::Value::Integer(i) => json!(i),
        toml::Value::Float(f) => json!(f),
        toml::Value::Boolean(b) => json!(b),
        other => Value::String(expand::plain(other)),
    }
}

/// A JSON value as a CSV cell: null is empty, strings without JSON quotes.
fn cell(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// One CSV line (RFC 4180: fields with `,`, `"` or a line break quoted, `"` doubled).
pub fn csv_line(fields: impl IntoIterator<Item = String>) -> String {
    let quoted: Vec<String> = fields
        .into_iter()
        .map(|f| if f.contains([',', '"', '\n', '\r']) { format!("\"{}\"", f.replace('"', "\"\"")) } else { f })
        .collect();
    quoted.join(",") + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flatten_keeps_numeric_and_boolean_leaves() {
        let s = json!({"steps": 3, "ok": true, "title": "x", "energy": {"kinetic_J": 1.5}, "pa": {"f": [1, 2]}, "e": null});
        let mut m = Map::new();
        flatten(&s, "", &mut m);
        assert_eq!(Value::Object(m), json!({"steps": 3, "ok": true, "energy.kinetic_J": 1.5}));
    }

    #[test]
    fn csv_quotes_only_when_needed() {
        assert_eq!(csv_line(["a".into(), "b,c".into(), "say \"x\"".into()]), "a,\"b,c\",\"say \"\"x\"\"\"\n");
    }
}
