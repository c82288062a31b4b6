//! `CaseError`: what went wrong in a case, and where the bad input came from
//! (`file:line:` for keys in the case file, `--set KEY=VALUE` for overrides).

use std::fmt;

/// Where a bad input came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Location {
    /// The case file (or the embedded default case). `line` is 1-based; `None` when the
    /// problem is not tied to a line (unreadable file, or a key left at its default).
    File {
        source_name: String,
        line: Option<usize>,
    },
    /// A `--set` override, exactly as given.
    Set(String),
}

/// An error in a case file or in a `--set` override.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseError {
    pub location: Location,
    /// The dotted key the error is about, when there is one (e.g. `ice.thickness`).
    pub key: Option<String>,
    /// The message without the location prefix; it names the key itself.
    pub message: String,
}

impl CaseError {
    pub(crate) fn new(location: Location, key: Option<&str>, message: impl Into<String>) -> Self {
        Self {
            location,
            key: key.map(str::to_string),
            message: message.into(),
        }
    }
}

impl fmt::Display for CaseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.location {
            Location::File {
                source_name,
                line: Some(line),
            } => write!(f, "{source_name}:{line}: ")?,
            Location::File {
                source_name,
                line: None,
            } => write!(f, "{source_name}: ")?,
            Location::Set(raw) => write!(f, "--set {raw}: ")?,
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for CaseError {}

/// Rewrites a serde/toml deserialisation message about `key` in the user's terms.
/// The patterns are serde's fixed wordings (`unknown field`, `unknown variant`,
/// `invalid type`, `invalid value`); anything else is passed through with the key.
pub(crate) fn describe(message: &str, key: Option<&str>) -> String {
    let Some(key) = key else {
        return message.to_string();
    };
    if message.starts_with("unknown field `") {
        return match message.split_once(", expected ") {
            Some((_, names)) => format!(
                "unknown key `{key}` (expected one of: {})",
                name_list(names)
            ),
            None => format!("unknown key `{key}` (this table takes no keys)"),
        };
    }
    if let Some(rest) = message.strip_prefix("unknown variant `") {
        let (value, names) = rest.split_once("`, expected ").unwrap_or((rest, ""));
        return format!(
            "unknown value `{value}` for `{key}` (expected one of: {})",
            name_list(names)
        );
    }
    let bad = message
        .strip_prefix("invalid type: ")
        .or_else(|| message.strip_prefix("invalid value: "));
    match bad.and_then(|rest| rest.rsplit_once(", expected ")) {
        Some((found, expected)) => format!(
            "expected {} for `{key}`, found {}",
            friendly(expected),
            toml_words(found)
        ),
        None => format!("`{key}`: {message}"),
    }
}

/// serde lists names as "`a`", "`a` or `b`" or "one of `a`, `b`, `c`"; make it "a, b, c".
fn name_list(names: &str) -> String {
    names
        .trim_start_matches("one of ")
        .replace('`', "")
        .replace(" or ", ", ")
}

/// serde's data-model names in TOML's words.
fn toml_words(found: &str) -> &str {
    match found {
        "map" => "a table",
        "sequence" => "an array",
        other => other,
    }
}

/// Plain words for the Rust type names serde reports.
fn friendly(expected: &str) -> String {
    match expected {
        "f64" => "a number (float)".to_string(),
        "usize" => "a non-negative integer".to_string(),
        "a boolean" => "a boolean (true or false)".to_string(),
        "path string" => "a file path (string)".to_string(),
        s if s.starts_with("struct ") => "a table".to_string(),
        s => s.to_string(),
    }
}
