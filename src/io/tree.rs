//! The in-memory model of a results file: nested groups holding datasets and
//! attributes. A writer back end ([`crate::io::H5Writer`]) turns one tree into
//! one HDF5 file.
//!
//! Rules (checked by [`Group::validate`], which every writer calls before it
//! creates a file, so a bad tree never produces a file):
//! * names are non-empty, contain no `/` or NUL and are not `.`; within a
//!   group, datasets and sub-groups share one namespace (as HDF5 links do);
//! * a dataset has rank >= 1 and `shape.iter().product() == data.len()`;
//!   zero-length dimensions (e.g. `[0, 3]`) are allowed; scalars belong in
//!   attributes;
//! * string attributes contain no NUL.
//!
//! Data is row-major (C order), as HDF5 and numpy store it.

use std::collections::HashSet;

use super::IoError;

/// An attribute value. `F64s` is a 1-D array (possibly empty).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Attr {
    F64(f64),
    I64(i64),
    Str(String),
    F64s(Vec<f64>),
}

/// The flat, row-major values of a dataset.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Data {
    F64(Vec<f64>),
    I64(Vec<i64>),
    U8(Vec<u8>),
}

impl Data {
    /// Number of elements.
    pub fn len(&self) -> usize {
        match self {
            Data::F64(v) => v.len(),
            Data::I64(v) => v.len(),
            Data::U8(v) => v.len(),
        }
    }

    /// True when there are no elements.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// An n-dimensional array with its attributes.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Dataset {
    pub shape: Vec<usize>,
    pub data: Data,
    pub attrs: Vec<(String, Attr)>,
}

impl Dataset {
    /// An f64 dataset; fails if `shape` does not fit `data`.
    pub fn f64(shape: &[usize], data: Vec<f64>) -> Result<Dataset, IoError> {
        Dataset::new(shape, Data::F64(data))
    }

    /// An i64 dataset; fails if `shape` does not fit `data`.
    pub fn i64(shape: &[usize], data: Vec<i64>) -> Result<Dataset, IoError> {
        Dataset::new(shape, Data::I64(data))
    }

    /// A u8 dataset; fails if `shape` does not fit `data`.
    pub fn u8(shape: &[usize], data: Vec<u8>) -> Result<Dataset, IoError> {
        Dataset::new(shape, Data::U8(data))
    }

    /// Adds (or replaces) an attribute.
    pub fn with_attr(mut self, name: &str, a: Attr) -> Self {
        set_named(&mut self.attrs, name, a);
        self
    }

    fn new(shape: &[usize], data: Data) -> Result<Dataset, IoError> {
        let d = Dataset {
            shape: shape.to_vec(),
            data,
            attrs: Vec::new(),
        };
        d.check_shape()?;
        Ok(d)
    }

    /// Checks rank >= 1 and that the shape's element count equals the data length.
    pub fn check_shape(&self) -> Result<(), IoError> {
        if self.shape.is_empty() {
            return Err(IoError::invalid(
                "a dataset needs rank >= 1 (use an attribute for a scalar)",
            ));
        }
        let n = self
            .shape
            .iter()
            .try_fold(1usize, |acc, &d| acc.checked_mul(d));
        match n {
            Some(n) if n == self.data.len() => Ok(()),
            Some(n) => Err(IoError::invalid(format!(
                "shape {:?} needs {n} values, data has {}",
                self.shape,
                self.data.len()
            ))),
            None => Err(IoError::invalid(format!(
                "shape {:?} overflows usize",
                self.shape
            ))),
        }
    }
}

/// A group: attributes, datasets and sub-groups, each kept in insertion order.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Group {
    pub attrs: Vec<(String, Attr)>,
    pub datasets: Vec<(String, Dataset)>,
    pub groups: Vec<(String, Group)>,
}

impl Group {
    /// The sub-group at `path` ("a/b/c"), created with its parents as needed.
    /// An empty path is this group.
    pub fn group_mut(&mut self, path: &str) -> &mut Group {
        segments(path).fold(self, |g, name| g.child_mut(name))
    }

    /// Adds (or replaces) an attribute of this group.
    pub fn set_attr(&mut self, name: &str, a: Attr) {
        set_named(&mut self.attrs, name, a);
    }

    /// Adds (or replaces) the dataset at `path`: "name" in this group, or
    /// "a/b/name", creating groups `a/b` as needed.
    pub fn put(&mut self, path: &str, d: Dataset) {
        let (parent, name) = split_last(path);
        set_named(&mut self.group_mut(parent).datasets, name, d);
    }

    /// The sub-group at `path`, if it exists. An empty path is this group.
    pub fn get_group(&self, path: &str) -> Option<&Group> {
        segments(path).try_fold(self, |g, name| find(&g.groups, name))
    }

    /// The dataset at `path` ("a/b/name"), if it exists.
    pub fn get_dataset(&self, path: &str) -> Option<&Dataset> {
        let (parent, name) = split_last(path);
        find(&self.get_group(parent)?.datasets, name)
    }

    /// Checks the whole tree against the rules in the module documentation.
    /// The error names the offending object by its absolute HDF5 path.
    pub fn validate(&self) -> Result<(), IoError> {
        self.validate_at("/")
    }

    fn validate_at(&self, at: &str) -> Result<(), IoError> {
        check_attrs(&self.attrs, at)?;
        let mut links = HashSet::new();
        let names = self
            .datasets
            .iter()
            .map(|(n, _)| n)
            .chain(self.groups.iter().map(|(n, _)| n));
        for name in names {
            check_name(name, at)?;
            if !links.insert(name.as_str()) {
                return Err(IoError::invalid(format!(
                    "{}: name used twice",
                    join(at, name)
                )));
            }
        }
        for (name, d) in &self.datasets {
            let p = join(at, name);
            d.check_shape()
                .map_err(|e| IoError::invalid(format!("dataset {p}: {}", e.what())))?;
            check_attrs(&d.attrs, &p)?;
        }
        self.groups
            .iter()
            .try_for_each(|(name, g)| g.validate_at(&join(at, name)))
    }

    fn child_mut(&mut self, name: &str) -> &mut Group {
        let i = match self.groups.iter().position(|(n, _)| n == name) {
            Some(i) => i,
            None => {
                self.groups.push((name.to_string(), Group::default()));
                self.groups.len() - 1
            }
        };
        &mut self.groups[i].1
    }
}

fn segments(path: &str) -> impl Iterator<Item = &str> {
    path.split('/').filter(|s| !s.is_empty())
}

/// ("a/b", "c") for "a/b/c"; ("", "c") for "c".
fn split_last(path: &str) -> (&str, &str) {
    let path = path.trim_end_matches('/');
    path.rsplit_once('/').unwrap_or(("", path))
}

fn find<'a, T>(items: &'a [(String, T)], name: &str) -> Option<&'a T> {
    items.iter().find(|(n, _)| n == name).map(|(_, v)| v)
}

fn set_named<T>(items: &mut Vec<(String, T)>, name: &str, value: T) {
    match items.iter_mut().find(|(n, _)| n == name) {
        Some(slot) => slot.1 = value,
        None => items.push((name.to_string(), value)),
    }
}

fn join(at: &str, name: &str) -> String {
    if at.ends_with('/') {
        format!("{at}{name}")
    } else {
        format!("{at}/{name}")
    }
}

fn check_name(name: &str, at: &str) -> Result<(), IoError> {
    if name.is_empty() || name == "." || name.contains(['/', '\0']) {
        return Err(IoError::invalid(format!("{at}: invalid name {name:?}")));
    }
    Ok(())
}

fn check_attrs(attrs: &[(String, Attr)], at: &str) -> Result<(), IoError> {
    let mut seen = HashSet::new();
    for (name, a) in attrs {
        check_name(name, at)?;
        if !seen.insert(name.as_str()) {
            return Err(IoError::invalid(format!(
                "{at}: attribute {name:?} set twice"
            )));
        }
        if matches!(a, Attr::Str(s) if s.contains('\0')) {
            return Err(IoError::invalid(format!(
                "{at}: string attribute {name:?} contains NUL"
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constructors_check_shape() {
        assert!(Dataset::f64(&[2, 3], vec![0.0; 6]).is_ok());
        assert!(Dataset::i64(&[0, 8], vec![]).is_ok());
        let e = Dataset::u8(&[4], vec![1, 2, 3]).unwrap_err();
        assert_eq!(e.to_string(), "shape [4] needs 4 values, data has 3");
        assert!(Dataset::f64(&[], vec![1.0]).is_err());
        assert!(Dataset::f64(&[usize::MAX, 2], vec![]).is_err());
    }

    #[test]
    fn group_mut_creates_nested_groups_once() -> Result<(), Box<dyn std::error::Error>> {
        let mut root = Group::default();
        root.group_mut("a/b/c").set_attr("x", Attr::I64(1));
        root.group_mut("/a/b/").set_attr("y", Attr::I64(2));
        assert_eq!(root.groups.len(), 1);
        assert_eq!(root.get_group("a/b").map(|g| g.attrs.len()), Some(1));
        assert_eq!(root.get_group("a/b/c").map(|g| g.attrs.len()), Some(1));
        assert!(root.get_group("a/x").is_none());
        assert!(std::ptr::eq(root.get_group("").ok_or("no root group")?, &root));
        Ok(())
    }

    #[test]
    fn put_and_set_attr_replace() -> Result<(), Box<dyn std::error::Error>> {
        let mut root = Group::default();
        root.put("mesh/coordinates", Dataset::f64(&[1], vec![1.0])?);
        root.put(
            "mesh/coordinates",
            Dataset::f64(&[2], vec![1.0, 2.0])?,
        );
        root.set_attr("t", Attr::F64(1.0));
        root.set_attr("t", Attr::F64(2.0));
        assert_eq!(root.get_group("mesh").ok_or("no group mesh")?.datasets.len(), 1);
        assert_eq!(root.get_dataset("mesh/coordinates").ok_or("no dataset mesh/coordinates")?.shape, vec![2]);
        assert_eq!(root.attrs, vec![("t".to_string(), Attr::F64(2.0))]);
        assert!(root.get_dataset("mesh/none").is_none());
        let d = Dataset::u8(&[1], vec![1])?
            .with_attr("a", Attr::I64(1))
            .with_attr("a", Attr::I64(2));
        assert_eq!(d.attrs, vec![("a".to_string(), Attr::I64(2))]);
        Ok(())
    }

    #[test]
    fn validate_rejects_bad_trees() -> Result<(), Box<dyn std::error::Error>> {
        let mut root = Group::default();
        root.put("g/d", Dataset::f64(&[1], vec![1.0])?);
        assert!(root.validate().is_ok());

        let mut bad = root.clone();
        bad.group_mut("g").datasets[0].1.shape = vec![2];
        assert_eq!(
            bad.validate().unwrap_err().to_string(),
            "dataset /g/d: shape [2] needs 2 values, data has 1"
        );

        let mut bad = root.clone();
        bad.group_mut("g/d");
        assert_eq!(
            bad.validate().unwrap_err().to_string(),
            "/g/d: name used twice"
        );

        let mut bad = root.clone();
        bad.attrs.push(("a/b".into(), Attr::I64(1)));
        assert!(bad.validate().is_err());

        let mut bad = root;
        bad.set_attr("s", Attr::Str("x\0y".into()));
        assert!(bad.validate().is_err());
        Ok(())
    }
}
