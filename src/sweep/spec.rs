//! The sweep file: parse and check its own keys (`base`, `combine`, `[set]`, `[vary]`,
//! `[slurm]`), remembering the line of every key so that later errors (a key that is not a
//! case key, a bad value) can point at it. Whether a key is a case key is decided in
//! `expand`, by the same `--set` path as the command line.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use toml::de::{DeTable, DeValue};
use toml::{Table, Value};

use super::SweepError;

/// How the `[vary]` lists combine into cases.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Combine {
    /// Every combination; the first key in the file is the outermost loop.
    Grid,
    /// The i-th value of every list together; all lists have the same length.
    Zip,
}

/// A fixed override (`[set]`) or one value of a varied key, with its line in the sweep file.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub key: String,
    pub value: Value,
    pub line: usize,
}

/// A varied key and its values, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub key: String,
    pub values: Vec<Value>,
    pub line: usize,
}

/// `[slurm]` resources; `None` leaves the cluster's default.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SlurmOptions {
    pub partition: Option<String>,
    pub time: Option<String>,
    pub cpus_per_task: Option<u64>,
    pub mem: Option<String>,
    pub account: Option<String>,
}

/// A parsed sweep file.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    /// The sweep file as given (used in messages).
    pub source_name: String,
    /// The base case resolved against the sweep file's directory, and the line of `base`;
    /// `None`: the embedded default case.
    pub base: Option<(PathBuf, usize)>,
    pub combine: Combine,
    /// `[set]` in file order.
    pub set: Vec<Entry>,
    /// `[vary]` in file order.
    pub vary: Vec<Axis>,
    pub slurm: SlurmOptions,
}

/// Most cases one sweep may expand to (a typo such as `step = 1e-9` should not fill the disk).
pub const MAX_CASES: usize = 100_000;

const TOP_KEYS: &[&str] = &["base", "combine", "set", "vary", "slurm"];
const SLURM_KEYS: &[&str] = &["partition", "time", "cpus_per_task", "mem", "account"];
const RANGE_KEYS: &[&str] = &["from", "to", "count", "step"];

/// Reads and parses the sweep file at `path`.
pub fn load(path: &Path) -> Result<Spec, SweepError> {
    let source_name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| SweepError(format!("{source_name}: cannot read file: {e}")))?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    parse(&text, &source_name, &dir)
}

/// Parses sweep text; `dir` is where a relative `base` starts.
pub fn parse(text: &str, source_name: &str, dir: &Path) -> Result<Spec, SweepError> {
    let p = Parser::new(text, source_name)?;
    let table: Table = toml::from_str(text).map_err(|e| p.syntax(&e))?;
    for key in table.keys() {
        if !TOP_KEYS.contains(&key.as_str()) {
            return Err(p.at(&[key], format!("unknown sweep key `{key}` (expected one of: {})", TOP_KEYS.join(", "))));
        }
    }
    let base = match table.get("base") {
        None => None,
        Some(Value::String(s)) => Some((dir.join(s), p.line(&["base"]))),
        Some(v) => return Err(p.at(&["base"], format!("`base` must be a path (string), found {}", v.type_str()))),
    };
    let combine = match table.get("combine") {
        None => Combine::Grid,
        Some(Value::String(s)) if s == "grid" => Combine::Grid,
        Some(Value::String(s)) if s == "zip" => Combine::Zip,
        Some(v) => return Err(p.at(&["combine"], format!("`combine` must be \"grid\" or \"zip\", found {v}"))),
    };
    let mut set = Vec::new();
    if let Some(v) = table.get("set") {
        p.leaves(v, &mut vec!["set".to_string()], &mut set)?;
    }
    let mut vary = Vec::new();
    if let Some(v) = table.get("vary") {
        p.axes(v, &mut vec!["vary".to_string()], &mut vary)?;
    }
    set.sort_by_key(|e| e.line);
    vary.sort_by_key(|a| a.line);
    // The same key quoted ("ship.speed") and nested ([vary.ship] speed), or in [set] and in
    // [vary], is not a TOML error.
    let all: Vec<(&str, usize)> = set.iter().map(|e| (e.key.as_str(), e.line)).chain(vary.iter().map(|a| (a.key.as_str(), a.line))).collect();
    for (i, (key, line)) in all.iter().enumerate() {
        if let Some((_, first)) = all[..i].iter().find(|(k, _)| k == key) {
            return Err(p.err(*line, format!("`{key}` is given twice (also at line {first})")));
        }
    }
    check_counts(&p, combine, &vary)?;
    let slurm = match table.get("slurm") {
        None => SlurmOptions::default(),
        Some(v) => p.slurm(v)?,
    };
    Ok(Spec { source_name: source_name.to_string(), base, combine, set, vary, slurm })
}

/// zip: equal lengths; grid: the product stays below `MAX_CASES`.
fn check_counts(p: &Parser, combine: Combine, vary: &[Axis]) -> Result<(), SweepError> {
    match combine {
        Combine::Zip => {
            let Some(first) = vary.first() else { return Ok(()) };
            match vary.iter().find(|a| a.values.len() != first.values.len()) {
                Some(a) => Err(p.err(
                    a.line,
                    format!(
                        "combine = \"zip\" needs lists of equal length: `{}` has {} values, `{}` (line {}) has {}",
                        a.key,
                        a.values.len(),
                        first.key,
                        first.line,
                        first.values.len()
                    ),
                )),
                None => Ok(()),
            }
        }
        Combine::Grid => {
            let mut n = 1usize;
            for a in vary {
                n = n.saturating_mul(a.values.len());
                if n > MAX_CASES {
                    return Err(p.err(a.line, format!("the grid has more than {MAX_CASES} cases at `{}`", a.key)));
                }
            }
            Ok(())
        }
    }
}

/// The text's key lines, for messages.
struct Parser<'a> {
    source_name: &'a str,
    /// Line of every key path (segments as written, quoted dotted keys kept whole).
    lines: BTreeMap<Vec<String>, usize>,
    text: &'a str,
}

impl<'a> Parser<'a> {
    fn new(text: &'a str, source_name: &'a str) -> Result<Self, SweepError> {
        let mut p = Parser { source_name, lines: BTreeMap::new(), text };
        let doc = DeTable::parse(text).map_err(|e| p.syntax(&e))?;
        p.record(doc.get_ref(), &mut Vec::new());
        Ok(p)
    }

    fn record(&mut self, table: &DeTable<'_>, path: &mut Vec<String>) {
        for (key, value) in table {
            path.push(key.get_ref().to_string());
            if let DeValue::Table(sub) = value.get_ref() {
                self.record(sub, path);
            }
            self.lines.insert(path.clone(), line_of(self.text, key.span().start));
            path.pop();
        }
    }

    fn line<S: AsRef<str>>(&self, path: &[S]) -> usize {
        let key: Vec<String> = path.iter().map(|s| s.as_ref().to_string()).collect();
        self.lines.get(&key).copied().unwrap_or(1) // every key of the parsed table was recorded
    }

    fn err(&self, line: usize, message: String) -> SweepError {
        SweepError(format!("{}:{line}: {message}", self.source_name))
    }

    fn at<S: AsRef<str>>(&self, path: &[S], message: String) -> SweepError {
        self.err(self.line(path), message)
    }

    fn syntax(&self, e: &toml::de::Error) -> SweepError {
        let line = e.span().map_or(1, |s| line_of(self.text, s.start));
        self.err(line, format!("TOML syntax error: {}", e.message().trim_end()))
    }

    /// `[set]`: nested tables are dotted paths, anything else is a value.
    fn leaves(&self, value: &Value, path: &mut Vec<String>, out: &mut Vec<Entry>) -> Result<(), SweepError> {
        match value {
            Value::Table(t) => {
                for (k, v) in t {
                    path.push(k.clone());
                    self.leaves(v, path, out)?;
                    path.pop();
                }
                Ok(())
            }
            _ if path.len() == 1 => Err(self.at(path, "`set` must be a table of case keys".into())),
            v => {
                out.push(Entry { key: path[1..].join("."), value: v.clone(), line: self.line(path) });
                Ok(())
            }
        }
    }

    /// `[vary]`: an array is a list of values, a table with `from` is a range, any other
    /// table is a level of a dotted path.
    fn axes(&self, value: &Value, path: &mut Vec<String>, out: &mut Vec<Axis>) -> Result<(), SweepError> {
        let key = path[1..].join(".");
        let line = self.line(path);
        match value {
            Value::Array(values) if path.len() > 1 => {
                if values.is_empty() {
                    return Err(self.err(line, format!("vary `{key}`: the list of values is empty")));
                }
                out.push(Axis { key, values: values.clone(), line });
                Ok(())
            }
            Value::Table(t) if path.len() > 1 && t.keys().any(|k| RANGE_KEYS.contains(&k.as_str())) => {
                let values = range(t).map_err(|m| self.err(line, format!("vary `{key}`: {m}")))?;
                out.push(Axis { key, values, line });
                Ok(())
            }
            Value::Table(t) => {
                for (k, v) in t {
                    path.push(k.clone());
                    self.axes(v, path, out)?;
                    path.pop();
                }
                Ok(())
            }
            _ if path.len() == 1 => Err(self.at(path, "`vary` must be a table of case keys".into())),
            v => Err(self.err(
                line,
                format!("vary `{key}`: expected a list of values or a range {{ from, to, count }} / {{ from, to, step }}, found {}", v.type_str()),
            )),
        }
    }

    fn slurm(&self, value: &Value) -> Result<SlurmOptions, SweepError> {
        let Value::Table(t) = value else {
            return Err(self.at(&["slurm"], "`slurm` must be a table".into()));
        };
        let mut o = SlurmOptions::default();
        for (k, v) in t {
            let bad = |what: &str| self.at(&["slurm", k], format!("slurm.{k} must be {what}, found {v}"));
            let text = || v.as_str().map(str::to_string).ok_or_else(|| bad("a string"));
            match k.as_str() {
                "partition" => o.partition = Some(text()?),
                "time" => o.time = Some(text()?),
                "mem" => o.mem = Some(text()?),
                "account" => o.account = Some(text()?),
                "cpus_per_task" => {
                    o.cpus_per_task = Some(v.as_integer().filter(|&n| n >= 1).ok_or_else(|| bad("an integer >= 1"))? as u64)
                }
                _ => {
                    return Err(self.at(&["slurm", k], format!("unknown key `slurm.{k}` (expected one of: {})", SLURM_KEYS.join(", "))));
                }
            }
        }
        Ok(o)
    }
}

/// Values of `{ from, to, count }` (count >= 2, both ends included) or `{ from, to, step }`
/// (from, from + step, ... up to to; step towards to). Integers stay integers when every
/// value is a whole number and the ends are integers (for keys such as `fe.layers`).
fn range(t: &Table) -> Result<Vec<Value>, String> {
    if let Some(k) = t.keys().find(|k| !RANGE_KEYS.contains(&k.as_str())) {
        return Err(format!("unknown range key `{k}` (expected from, to and count or step)"));
    }
    let num = |k: &str| -> Result<Option<f64>, String> {
        match t.get(k) {
            None => Ok(None),
            Some(Value::Integer(i)) => Ok(Some(*i as f64)),
            Some(Value::Float(f)) if f.is_finite() => Ok(Some(*f)),
            Some(v) => Err(format!("`{k}` must be a finite number, found {v}")),
        }
    };
    let (Some(from), Some(to)) = (num("from")?, num("to")?) else {
        return Err("a range needs `from` and `to`".into());
    };
    let values: Vec<f64> = match (t.get("count"), num("step")?) {
        (Some(_), Some(_)) => return Err("give `count` or `step`, not both".into()),
        (None, None) => return Err("a range needs `count` or `step`".into()),
        (Some(c), None) => {
            let n = c.as_integer().ok_or_else(|| format!("`count` must be an integer, found {c}"))?;
            if n < 2 {
                return Err(format!("count = {n}: a range needs count >= 2 (use a list for one value)"));
            }
            if n as usize > MAX_CASES {
                return Err(format!("count = {n}: more than {MAX_CASES} values"));
            }
            let n = n as usize;
            (0..n).map(|i| from + (to - from) * i as f64 / (n - 1) as f64).collect()
        }
        (None, Some(step)) => {
            if step == 0.0 || (to - from) * step < 0.0 {
                return Err(format!("step = {step} never goes from {from} to {to}: the range is empty"));
            }
            let n = ((to - from) / step * (1.0 + 1e-12) + 1e-9).floor() + 1.0;
            if n > MAX_CASES as f64 {
                return Err(format!("step = {step}: more than {MAX_CASES} values"));
            }
            (0..n as usize).map(|i| from + step * i as f64).collect()
        }
    };
    let ends_integer = [t.get("from"), t.get("to"), t.get("step")].iter().flatten().all(|v| v.is_integer());
    let whole = values.iter().all(|v| v.fract() == 0.0 && v.abs() < 9e15);
    Ok(values
        .into_iter()
        .map(|v| if ends_integer && whole { Value::Integer(v as i64) } else { Value::Float(tidy(v)) })
        .collect())
}

/// `v` rounded to 12 significant digits, so that 0.2 + 0.4 shows as 0.6 in names and tables.
fn tidy(v: f64) -> f64 {
    format!("{v:.11e}").parse().unwrap_or(v)
}

/// 1-based line of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    1 + text.as_bytes()[..offset.min(text.len())].iter().filter(|&&b| b == b'\n').count()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(text: &str) -> Result<Spec, SweepError> {
        parse(text, "s.toml", Path::new("/sweeps"))
    }

    #[test]
    fn parses_lists_ranges_and_order() {
        let s = spec(
            "base = \"b.toml\"\ncombine = \"zip\"\n[set]\n\"run.end_time\" = 0.1\n[vary]\n\"ship.speed\" = { from = 0.2, to = 1.0, count = 3 }\nice.thickness = [0.5, 1.0, 2.0]\n\"fe.layers\" = { from = 2, to = 6, step = 2 }\n",
        )
        .unwrap();
        assert_eq!(s.base, Some((PathBuf::from("/sweeps/b.toml"), 1)));
        assert_eq!(s.combine, Combine::Zip);
        assert_eq!(s.set, vec![Entry { key: "run.end_time".into(), value: Value::Float(0.1), line: 4 }]);
        let keys: Vec<_> = s.vary.iter().map(|a| (a.key.as_str(), a.line)).collect();
        assert_eq!(keys, [("ship.speed", 6), ("ice.thickness", 7), ("fe.layers", 8)]);
        assert_eq!(s.vary[0].values, [Value::Float(0.2), Value::Float(0.6), Value::Float(1.0)]);
        assert_eq!(s.vary[2].values, [Value::Integer(2), Value::Integer(4), Value::Integer(6)]);
    }

    #[test]
    fn errors_name_line_and_key() {
        let cases = [
            ("[vary]\nice.thickness = []\n", "s.toml:2:", "ice.thickness"),
            ("[vary]\n\"ship.speed\" = { from = 1, to = 0, step = 0.5 }\n", "s.toml:2:", "empty"),
            ("[vary]\n\"ship.speed\" = { from = 0, to = 1, count = 0 }\n", "s.toml:2:", "count = 0"),
            ("[vary]\n\"ship.speed\" = { from = 0, to = 1, cout = 3 }\n", "s.toml:2:", "cout"),
            ("\nbogus = 1\n", "s.toml:2:", "unknown sweep key `bogus`"),
            ("combine = \"zip\"\n[vary]\na = [1, 2]\nb = [1]\n", "s.toml:4:", "`b` has 1 values"),
            ("[slurm]\npartition = \"debug\"\nnodes = 2\n", "s.toml:3:", "slurm.nodes"),
            ("[set]\na = 1\n[vary]\na = [1]\n", "s.toml:4:", "`a` is given twice (also at line 2)"),
            ("[vary]\n\"ship.speed\" = [1]\n[vary.ship]\nspeed = [2]\n", "s.toml:4:", "`ship.speed` is given twice"),
            ("[vary]\na = 3\n", "s.toml:2:", "vary `a`"),
        ];
        for (text, at, what) in cases {
            let e = spec(text).unwrap_err().0;
            assert!(e.starts_with(at) && e.contains(what), "{text:?}: {e}");
        }
    }
}
