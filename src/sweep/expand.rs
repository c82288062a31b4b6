//! Expansion: the sweep's cases in a fixed order, each loaded through `case::load` with the
//! sweep's values as `--set` overrides (so a sweep key obeys exactly the rules of `--set`), and
//! the case directories under OUT with their resolved `case.toml`, `cases.csv` and `cases.txt`.

use std::path::{Path, PathBuf};

use toml::Value;

use super::spec::{Combine, Spec};
use super::SweepError;
use crate::case::{self, CaseError, Location};

/// One case of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub index: usize,
    /// Directory name under OUT: `case_003_ship.speed=0.6_ice.thickness=1`.
    pub name: String,
    /// The varied keys and their values for this case, in `[vary]` order.
    pub varied: Vec<(String, Value)>,
    /// The resolved case file (`shipice run` loads it as is).
    pub toml: String,
    /// `run.threads` of the case (0 = all cores).
    pub threads: usize,
}

/// Threads per case unless `[set]` says otherwise, so that parallel jobs do not oversubscribe.
const DEFAULT_THREADS: &str = "run.threads=1";

/// Longest directory name (file systems allow 255 bytes; the index keeps names unique).
const MAX_NAME: usize = 120;

/// The cases of `spec`, every one loaded and checked as a case.
pub fn cases(spec: &Spec) -> Result<Vec<Case>, SweepError> {
    if let Some((base, line)) = &spec.base {
        if let Err(e) = std::fs::metadata(base) {
            return Err(SweepError(format!("{}:{line}: base = {}: cannot read the base case: {e}", spec.source_name, base.display())));
        }
    }
    let combos = combinations(spec);
    let width = combos.len().saturating_sub(1).to_string().len().max(3);
    combos
        .into_iter()
        .enumerate()
        .map(|(index, picks)| {
            let varied: Vec<(String, Value)> = spec.vary.iter().zip(&picks).map(|(a, &i)| (a.key.clone(), a.values[i].clone())).collect();
            // (override, line in the sweep file) in the order they apply.
            let mut sets: Vec<(String, Option<usize>)> = vec![(DEFAULT_THREADS.into(), None)];
            sets.extend(spec.set.iter().map(|e| (format!("{}={}", e.key, e.value), Some(e.line))));
            sets.extend(spec.vary.iter().zip(&varied).map(|(a, (k, v))| (format!("{k}={v}"), Some(a.line))));
            let raw: Vec<String> = sets.iter().map(|(s, _)| s.clone()).collect();
            let loaded = case::load(spec.base.as_ref().map(|(p, _)| p.as_path()), &raw)
                .map_err(|e| case_error(spec, &sets, index, &varied, e))?;
            let mut typed = loaded.case.clone();
            // A relative hull file starts at the base case's directory, not at OUT/case_i.
            if let Some(hull) = loaded.hull_path() {
                typed.ship.hull_file = Some(std::path::absolute(&hull).unwrap_or(hull));
            }
            let body = toml::to_string(&typed).map_err(|e| SweepError(format!("{}: cannot write case {index}: {e}", spec.source_name)))?;
            let label = label(&varied);
            // No path in the header: the same sweep run from another directory must resume.
            let header = format!("# shipice sweep case {index}: {label}\n");
            Ok(Case { index, name: dir_name(index, width, &varied), varied, toml: header + &body, threads: typed.run.threads })
        })
        .collect()
}

/// Index lists into the `[vary]` value lists, one per case: grid with the last key fastest, or
/// zip (the lengths were checked when parsing). No `[vary]`: one case.
fn combinations(spec: &Spec) -> Vec<Vec<usize>> {
    match spec.combine {
        Combine::Zip => {
            let n = spec.vary.first().map_or(1, |a| a.values.len());
            (0..n).map(|i| vec![i; spec.vary.len()]).collect()
        }
        Combine::Grid => spec.vary.iter().fold(vec![Vec::new()], |acc, axis| {
            acc.iter().flat_map(|prefix| (0..axis.values.len()).map(move |i| [prefix.as_slice(), &[i]].concat())).collect()
        }),
    }
}

/// Re-addresses a case error from an override to the sweep line it came from.
fn case_error(spec: &Spec, sets: &[(String, Option<usize>)], index: usize, varied: &[(String, Value)], e: CaseError) -> SweepError {
    let line = match &e.location {
        Location::Set(raw) => sets.iter().find(|(s, _)| s == raw).and_then(|(_, l)| *l),
        Location::File { .. } => None,
    };
    match line {
        Some(line) => SweepError(format!("{}:{line}: {}", spec.source_name, e.message)),
        None => SweepError(format!("{e} (base case of {}, case {index}: {})", spec.source_name, label(varied))),
    }
}

/// `key=value key=value` of a case's varied keys (strings without quotes), for messages.
pub fn label(varied: &[(String, Value)]) -> String {
    if varied.is_empty() {
        return "no varied keys".into();
    }
    varied.iter().map(|(k, v)| format!("{k}={}", plain(v))).collect::<Vec<_>>().join(" ")
}

/// A value as text, strings without their quotes.
pub fn plain(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// `case_007_key=value_key=value`, with characters other than letters, digits and `.=+-` as `_`.
fn dir_name(index: usize, width: usize, varied: &[(String, Value)]) -> String {
    let mut name = format!("case_{index:0width$}");
    for (k, v) in varied {
        name.push('_');
        name.extend(format!("{k}={}", plain(v)).chars().map(|c| if c.is_ascii_alphanumeric() || ".=+-".contains(c) { c } else { '_' }));
    }
    name.truncate(MAX_NAME);
    name
}

/// Writes OUT/<case>/case.toml for every case, OUT/cases.csv (index, dir, varied keys) and
/// OUT/cases.txt (one directory a line, line i+1 = case i, for the Slurm array). A case whose
/// case.toml changed since an earlier expansion loses its old summary.json so that it runs again.
pub fn write(out: &Path, spec: &Spec, cases: &[Case]) -> Result<(), SweepError> {
    let io = |p: &Path, e: std::io::Error| SweepError(format!("{}: {e}", p.display()));
    for c in cases {
        let dir = out.join(&c.name);
        std::fs::create_dir_all(&dir).map_err(|e| io(&dir, e))?;
        let file = dir.join("case.toml");
        if std::fs::read_to_string(&file).ok().as_deref() != Some(c.toml.as_str()) {
            for stale in [super::SUMMARY, super::FAILED] {
                let _ = std::fs::remove_file(dir.join(stale)); // absent is fine
            }
            write_text(&file, &c.toml)?;
        }
    }
    let keys: Vec<&str> = spec.vary.iter().map(|a| a.key.as_str()).collect();
    let mut csv = super::collect::csv_line(["index", "dir"].into_iter().chain(keys.iter().copied()).map(String::from));
    let mut list = String::new();
    for c in cases {
        csv += &super::collect::csv_line([c.index.to_string(), c.name.clone()].into_iter().chain(c.varied.iter().map(|(_, v)| plain(v))));
        list += &format!("{}\n", c.name);
    }
    write_text(&out.join("cases.csv"), &csv)?;
    write_text(&out.join("cases.txt"), &list)
}

/// Atomic text write with the sweep's error type.
pub fn write_text(path: &Path, text: &str) -> Result<(), SweepError> {
    crate::io::writer::write_text_atomic(path, text).map_err(|e| SweepError(e.to_string()))
}

/// The case directory of `c` under `out`.
pub fn dir(out: &Path, c: &Case) -> PathBuf {
    out.join(&c.name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::spec;

    fn spec(text: &str) -> Spec {
        spec::parse(text, "s.toml", Path::new(".")).unwrap()
    }

    #[test]
    fn grid_order_names_and_resolved_case() {
        let s = spec("[set]\n\"run.end_time\" = 0.05\n[vary]\n\"ship.speed\" = [0.2, 1]\n\"ice.thickness\" = { from = 0.5, to = 1.5, count = 3 }\n");
        let cases = cases(&s).unwrap();
        assert_eq!(cases.len(), 6);
        assert_eq!(cases[0].name, "case_000_ship.speed=0.2_ice.thickness=0.5");
        assert_eq!(cases[4].name, "case_004_ship.speed=1_ice.thickness=1.0");
        let loaded = crate::case::load_str(&cases[4].toml, "case.toml", &[]).unwrap();
        assert_eq!((loaded.case.ship.speed, loaded.case.ice.thickness, loaded.case.run.end_time), (1.0, 1.0, 0.05));
        assert_eq!(loaded.case.run.threads, 1);
    }

    #[test]
    fn zip_and_no_vary() {
        let s = spec("combine = \"zip\"\n[vary]\n\"ship.speed\" = [0.2, 1]\n\"ice.thickness\" = [0.5, 1.5]\n");
        let labels: Vec<_> = cases(&s).unwrap().iter().map(|c| label(&c.varied)).collect();
        assert_eq!(labels, ["ship.speed=0.2 ice.thickness=0.5", "ship.speed=1 ice.thickness=1.5"]);
        assert_eq!(cases(&spec("")).unwrap().len(), 1);
    }

    #[test]
    fn case_errors_point_at_the_sweep_line() {
        let e = cases(&spec("[vary]\n\"ship.sped\" = [1]\n")).unwrap_err().0;
        assert!(e.starts_with("s.toml:2: unknown key `ship.sped`"), "{e}");
        let e = cases(&spec("[set]\n\"run.end_time\" = 0.1\n[vary]\n\"ice.thickness\" = [1, -1]\n")).unwrap_err().0;
        assert!(e.starts_with("s.toml:4: ice.thickness = -1"), "{e}");
        let e = cases(&spec("[set]\nfe.layers = 2.5\n")).unwrap_err().0;
        assert!(e.starts_with("s.toml:2:") && e.contains("fe.layers"), "{e}");
    }
}
