//! The pure-Rust back end (`rust-hdf5`): needs no C library, always built.
//!
//! Limitations of rust-hdf5 0.7.16 met here:
//! * it refuses `write_raw` on a dataset with zero elements ("dataset has no
//!   data allocated"), so zero-length datasets are created and left unwritten;
//!   h5py and libhdf5 read them as empty arrays of the declared shape;
//! * its variable-length UTF-8 strings get a UTF-8 base character type where
//!   libhdf5 writes `H5T_C_S1` (ASCII; h5dump shows
//!   `CTYPE unknown_one_character_type`). h5py (libhdf5 2.0) and h5dump 1.10.8
//!   read such string attributes, but libhdf5 1.10.8 finds no conversion path
//!   to a variable-length UTF-8 memory type, so hdf5-metno on Debian 12 cannot
//!   read the string attributes of these files (all else reads).

use std::path::Path;

use rust_hdf5::{H5Dataset, H5File, H5Group, H5Type, Hdf5Error, VarLenUnicode};

use super::{Attr, Data, Dataset, Group, H5Writer, IoError};

/// Writes HDF5 files with the pure-Rust `rust-hdf5` crate.
#[derive(Debug, Clone, Copy, Default)]
pub struct PureRustWriter;

/// A failed step: what was being done (with the object's HDF5 path), and why.
type Step<T> = Result<T, (String, Hdf5Error)>;

impl H5Writer for PureRustWriter {
    fn name(&self) -> &'static str {
        "rust-hdf5"
    }

    fn write_file(&self, path: &Path, root: &Group) -> Result<(), IoError> {
        root.validate().map_err(|e| e.in_file(path))?;
        let file = H5File::create(path)
            .map_err(|e| IoError::caused(path, "cannot create HDF5 file", e))?;
        write_group(&file.root_group(), root)
            .map_err(|(what, e)| IoError::caused(path, what, e))?;
        file.close()
            .map_err(|e| IoError::caused(path, "cannot close HDF5 file", e))
    }
}

fn step<T>(r: rust_hdf5::Result<T>, what: impl FnOnce() -> String) -> Step<T> {
    r.map_err(|e| (what(), e))
}

fn child_path(h: &H5Group, name: &str) -> String {
    format!("{}/{}", h.name().trim_end_matches('/'), name)
}

fn write_group(h: &H5Group, g: &Group) -> Step<()> {
    for (name, a) in &g.attrs {
        step(group_attr(h, name, a), || {
            format!("cannot write attribute {name:?} of group {}", h.name())
        })?;
    }
    for (name, d) in &g.datasets {
        write_dataset(h, name, d)?;
    }
    for (name, sub) in &g.groups {
        let hs = step(h.create_group(name), || {
            format!("cannot create group {}", child_path(h, name))
        })?;
        write_group(&hs, sub)?;
    }
    Ok(())
}

fn group_attr(h: &H5Group, name: &str, a: &Attr) -> rust_hdf5::Result<()> {
    match a {
        Attr::F64(x) => h.set_attr_numeric(name, x),
        Attr::I64(x) => h.set_attr_numeric(name, x),
        Attr::Str(s) => h.set_attr_string(name, s),
        Attr::F64s(v) => h.set_attr_array_numeric(name, v),
    }
}

fn write_dataset(h: &H5Group, name: &str, d: &Dataset) -> Step<()> {
    let p = child_path(h, name);
    let ds = step(
        match &d.data {
            Data::F64(v) => create(h, name, &d.shape, v),
            Data::I64(v) => create(h, name, &d.shape, v),
            Data::U8(v) => create(h, name, &d.shape, v),
        },
        || format!("cannot write dataset {p}"),
    )?;
    for (an, a) in &d.attrs {
        step(dataset_attr(&ds, an, a), || {
            format!("cannot write attribute {an:?} of dataset {p}")
        })?;
    }
    Ok(())
}

fn create<T: H5Type>(
    h: &H5Group,
    name: &str,
    shape: &[usize],
    v: &[T],
) -> rust_hdf5::Result<H5Dataset> {
    let ds = h.new_dataset::<T>().shape(shape).create(name)?;
    if !v.is_empty() {
        ds.write_raw(v)?;
    }
    Ok(ds)
}

fn dataset_attr(ds: &H5Dataset, name: &str, a: &Attr) -> rust_hdf5::Result<()> {
    match a {
        Attr::F64(x) => ds
            .new_attr::<f64>()
            .shape(())
            .create(name)?
            .write_numeric(x),
        Attr::I64(x) => ds
            .new_attr::<i64>()
            .shape(())
            .create(name)?
            .write_numeric(x),
        Attr::Str(s) => ds
            .new_attr::<VarLenUnicode>()
            .shape(())
            .create(name)?
            .write_string(s),
        Attr::F64s(v) => ds
            .new_attr::<f64>()
            .shape([v.len()])
            .create(name)?
            .write_array(v),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::test_util::{sample_tree, Scratch};
    use rust_hdf5::H5Attribute;

    fn sorted(mut v: Vec<String>) -> Vec<String> {
        v.sort();
        v
    }

    fn names<T>(items: &[(String, T)]) -> Vec<String> {
        sorted(items.iter().map(|(n, _)| n.clone()).collect())
    }

    fn check_attr(a: &H5Attribute, expected: &Attr) -> Result<(), Box<dyn std::error::Error>> {
        match expected {
            Attr::F64(x) => assert_eq!(a.read_numeric::<f64>()?, *x),
            Attr::I64(x) => assert_eq!(a.read_numeric::<i64>()?, *x),
            Attr::Str(s) => assert_eq!(&a.read_string()?, s),
            Attr::F64s(v) => assert_eq!(&a.read_numeric_as::<f64>()?, v),
        }
        Ok(())
    }

    fn check_dataset(ds: &H5Dataset, d: &Dataset) -> Result<(), Box<dyn std::error::Error>> {
        assert_eq!(ds.shape(), d.shape);
        match &d.data {
            Data::F64(v) => assert_eq!(&ds.read_raw::<f64>()?, v),
            Data::I64(v) => assert_eq!(&ds.read_raw::<i64>()?, v),
            Data::U8(v) => assert_eq!(&ds.read_raw::<u8>()?, v),
        }
        assert_eq!(sorted(ds.attr_names()?), names(&d.attrs));
        for (n, a) in &d.attrs {
            check_attr(&ds.attr(n)?, a)?;
        }
        Ok(())
    }

    fn check_group(f: &H5File, h: &H5Group, g: &Group) -> Result<(), Box<dyn std::error::Error>> {
        assert_eq!(
            sorted(h.attr_names()?),
            names(&g.attrs),
            "attrs of {}",
            h.name()
        );
        assert_eq!(
            sorted(h.dataset_names()?),
            names(&g.datasets),
            "datasets of {}",
            h.name()
        );
        assert_eq!(
            sorted(h.group_names()?),
            names(&g.groups),
            "groups of {}",
            h.name()
        );
        for (n, a) in &g.attrs {
            check_attr(&h.attr(n)?, a)?;
        }
        for (n, d) in &g.datasets {
            check_dataset(&f.dataset(&child_path(h, n))?, d)?;
        }
        for (n, sub) in &g.groups {
            check_group(f, &h.group(n)?, sub)?;
        }
        Ok(())
    }

    #[test]
    fn round_trip_through_rust_hdf5_reader() -> Result<(), Box<dyn std::error::Error>> {
        let dir = Scratch::new("pure")?;
        let path = dir.path("roundtrip.h5");
        let tree = sample_tree()?;
        PureRustWriter.write_file(&path, &tree)?;
        let f = H5File::open(&path)?;
        check_group(&f, &f.root_group(), &tree)?;
        Ok(())
    }
}
