//! Where each dotted key of a case came from: a line of the case file or a `--set` override.
//! Lines come from the spans of toml's spanned document (`toml::de::DeTable`), so `[table]`
//! headers, dotted keys and inline tables are all located exactly.

use super::error::{CaseError, Location};
use std::collections::BTreeMap;
use toml::de::{DeTable, DeValue};

enum Origin {
    /// 1-based line in the case file.
    Line(usize),
    /// The raw `--set` string that set the key.
    Set(String),
}

pub(crate) struct Origins {
    source_name: String,
    keys: BTreeMap<String, Origin>,
}

impl Origins {
    /// Parses case text into a table and records the line of every key in it.
    pub(crate) fn parse(text: &str, source_name: &str) -> Result<(toml::Table, Self), CaseError> {
        let syntax = |e: toml::de::Error| syntax_error(text, source_name, &e);
        let doc = DeTable::parse(text).map_err(syntax)?;
        let mut keys = BTreeMap::new();
        record_lines(doc.get_ref(), "", text, &mut keys);
        let table = toml::from_str(text).map_err(syntax)?;
        Ok((
            table,
            Self {
                source_name: source_name.to_string(),
                keys,
            },
        ))
    }

    /// `key` (and any key below it) now comes from the override `raw`; so do the tables
    /// above it that the override created.
    pub(crate) fn record_override(&mut self, key: &str, raw: &str) {
        let below = format!("{key}.");
        self.keys.retain(|k, _| !k.starts_with(&below));
        for (dot, _) in key.match_indices('.') {
            self.keys
                .entry(key[..dot].to_string())
                .or_insert_with(|| Origin::Set(raw.to_string()));
        }
        self.keys
            .insert(key.to_string(), Origin::Set(raw.to_string()));
    }

    /// Where `key` was given, or `None` when it was left at its default.
    pub(crate) fn given(&self, key: &str) -> Option<Location> {
        self.keys.get(key).map(|origin| match origin {
            Origin::Line(line) => Location::File {
                source_name: self.source_name.clone(),
                line: Some(*line),
            },
            Origin::Set(raw) => Location::Set(raw.clone()),
        })
    }

    /// Where `key` was given; the case file without a line when it was not given.
    pub(crate) fn locate(&self, key: &str) -> Location {
        self.given(key).unwrap_or_else(|| self.file())
    }

    /// The case file as a whole.
    pub(crate) fn file(&self) -> Location {
        Location::File {
            source_name: self.source_name.clone(),
            line: None,
        }
    }
}

/// Dotted key of the innermost entry of the TOML `text` whose key or value span holds byte `pos`.
pub(crate) fn key_at(text: &str, pos: usize) -> Option<String> {
    let doc = DeTable::parse(text).ok()?;
    find_key(doc.get_ref(), "", pos)
}

fn find_key(table: &DeTable<'_>, prefix: &str, pos: usize) -> Option<String> {
    table.iter().find_map(|(key, value)| {
        let path = join(prefix, key.get_ref());
        if key.span().contains(&pos) {
            return Some(path);
        }
        // A `[a.b]` header is the value span of `b`, so a key span above wins over it.
        let inner = match value.get_ref() {
            DeValue::Table(sub) => find_key(sub, &path, pos),
            _ => None,
        };
        inner.or(value.span().contains(&pos).then_some(path))
    })
}

fn record_lines(
    table: &DeTable<'_>,
    prefix: &str,
    text: &str,
    keys: &mut BTreeMap<String, Origin>,
) {
    for (key, value) in table {
        let path = join(prefix, key.get_ref());
        if let DeValue::Table(sub) = value.get_ref() {
            record_lines(sub, &path, text, keys);
        }
        keys.insert(path, Origin::Line(line_of(text, key.span().start)));
    }
}

fn syntax_error(text: &str, source_name: &str, error: &toml::de::Error) -> CaseError {
    let span = error.span();
    let line = span.as_ref().map(|s| line_of(text, s.start));
    let near = span
        .and_then(|s| text.get(s))
        .filter(|s| !s.is_empty() && s.len() <= 40 && !s.contains('\n'));
    let at = near
        .map(|near| format!(" (at `{near}`)"))
        .unwrap_or_default();
    let message = format!("TOML syntax error: {}{at}", error.message().trim_end());
    CaseError::new(
        Location::File {
            source_name: source_name.to_string(),
            line,
        },
        None,
        message,
    )
}

/// 1-based line of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    1 + text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

/// `prefix.key`, or `key` at the top level.
pub(crate) fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}
