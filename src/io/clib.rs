//! The HDF5 C library back end (`hdf5-metno`), built with the `hdf5` feature.
//!
//! Needs `libhdf5-dev` and `pkg-config` at build time (Debian 12 gives HDF5
//! 1.10.8) and the shared library at run time. It writes the same structure as
//! [`crate::io::PureRustWriter`]: contiguous datasets, scalar attributes,
//! scalar variable-length UTF-8 strings and 1-D f64 array attributes.

use std::path::Path;

use hdf5::types::VarLenUnicode;
use hdf5::{Dataset as H5Dataset, File, Group as H5Group, H5Type, Location};
use ndarray::{ArrayViewD, IxDyn};

use super::{Attr, Data, Dataset, Group, H5Writer, IoError};

/// Writes HDF5 files with the HDF5 C library through `hdf5-metno`.
#[derive(Debug, Clone, Copy, Default)]
pub struct CLibWriter;

/// A failed step: what was being done (with the object's HDF5 path), and why.
type Step<T> = Result<T, (String, hdf5::Error)>;

impl H5Writer for CLibWriter {
    fn name(&self) -> &'static str {
        "hdf5-c"
    }

    fn write_file(&self, path: &Path, root: &Group) -> Result<(), IoError> {
        root.validate().map_err(|e| e.in_file(path))?;
        let file =
            File::create(path).map_err(|e| IoError::caused(path, "cannot create HDF5 file", e))?;
        write_group(&file, root).map_err(|(what, e)| IoError::caused(path, what, e))?;
        file.close()
            .map_err(|e| IoError::caused(path, "cannot close HDF5 file", e))
    }
}

fn step<T>(r: hdf5::Result<T>, what: impl FnOnce() -> String) -> Step<T> {
    r.map_err(|e| (what(), e))
}

fn child_path(h: &H5Group, name: &str) -> String {
    format!("{}/{}", h.name().trim_end_matches('/'), name)
}

fn write_group(h: &H5Group, g: &Group) -> Step<()> {
    for (name, a) in &g.attrs {
        step(write_attr(h, name, a), || {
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
        step(write_attr(&ds, an, a), || {
            format!("cannot write attribute {an:?} of dataset {p}")
        })?;
    }
    Ok(())
}

fn create<T: H5Type>(h: &H5Group, name: &str, shape: &[usize], v: &[T]) -> hdf5::Result<H5Dataset> {
    let view = ArrayViewD::from_shape(IxDyn(shape), v)?;
    // no_chunk: hdf5-metno would otherwise chunk a zero-size dataset.
    h.new_dataset_builder()
        .no_chunk()
        .with_data(&view)
        .create(name)
}

fn write_attr(loc: &Location, name: &str, a: &Attr) -> hdf5::Result<()> {
    match a {
        Attr::F64(x) => loc.new_attr::<f64>().create(name)?.write_scalar(x),
        Attr::I64(x) => loc.new_attr::<i64>().create(name)?.write_scalar(x),
        Attr::Str(s) => {
            let v: VarLenUnicode = s.parse().map_err(|e| hdf5::Error::from(format!("{e}")))?;
            loc.new_attr::<VarLenUnicode>()
                .create(name)?
                .write_scalar(&v)
        }
        Attr::F64s(v) => loc
            .new_attr::<f64>()
            .shape(v.len())
            .create(name)?
            .write(v.as_slice()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::test_util::{sample_tree, Scratch};

    fn sorted(mut v: Vec<String>) -> Vec<String> {
        v.sort();
        v
    }

    fn names<T>(items: &[(String, T)]) -> Vec<String> {
        sorted(items.iter().map(|(n, _)| n.clone()).collect())
    }

    fn check_attrs(loc: &Location, attrs: &[(String, Attr)]) -> Result<(), Box<dyn std::error::Error>> {
        assert_eq!(
            sorted(loc.attr_names()?),
            names(attrs),
            "attrs of {}",
            loc.name()
        );
        for (n, expected) in attrs {
            let a = loc.attr(n)?;
            match expected {
                Attr::F64(x) => assert_eq!(a.read_scalar::<f64>()?, *x),
                Attr::I64(x) => assert_eq!(a.read_scalar::<i64>()?, *x),
                Attr::Str(s) => assert_eq!(a.read_scalar::<VarLenUnicode>()?.as_str(), s),
                Attr::F64s(v) => assert_eq!(&a.read_raw::<f64>()?, v),
            }
        }
        Ok(())
    }

    fn check_dataset(ds: &H5Dataset, d: &Dataset) -> Result<(), Box<dyn std::error::Error>> {
        assert_eq!(ds.shape(), d.shape);
        assert!(!ds.is_chunked(), "{} should be contiguous", ds.name());
        match &d.data {
            Data::F64(v) => assert_eq!(&ds.read_raw::<f64>()?, v),
            Data::I64(v) => assert_eq!(&ds.read_raw::<i64>()?, v),
            Data::U8(v) => assert_eq!(&ds.read_raw::<u8>()?, v),
        }
        check_attrs(ds, &d.attrs)
    }

    fn check_group(h: &H5Group, g: &Group) -> Result<(), Box<dyn std::error::Error>> {
        check_attrs(h, &g.attrs)?;
        assert_eq!(
            sorted(
                h.datasets()?
                    .iter()
                    .map(|d| base(&d.name()))
                    .collect()
            ),
            names(&g.datasets)
        );
        assert_eq!(
            sorted(
                h.groups()?
                    .iter()
                    .map(|g| base(&g.name()))
                    .collect()
            ),
            names(&g.groups)
        );
        for (n, d) in &g.datasets {
            check_dataset(&h.dataset(n)?, d)?;
        }
        for (n, sub) in &g.groups {
            check_group(&h.group(n)?, sub)?;
        }
        Ok(())
    }

    fn base(path: &str) -> String {
        path.rsplit('/').next().unwrap_or(path).to_string()
    }

    #[test]
    fn round_trip_through_hdf5_c_library() -> Result<(), Box<dyn std::error::Error>> {
        let dir = Scratch::new("clib")?;
        let path = dir.path("roundtrip.h5");
        let tree = sample_tree()?;
        CLibWriter.write_file(&path, &tree)?;
        let file = File::open(&path)?;
        check_group(&file, &tree)?;
        Ok(())
    }

    fn strip_string_attrs(g: &mut Group) {
        g.attrs.retain(|(_, a)| !matches!(a, Attr::Str(_)));
        for (_, d) in &mut g.datasets {
            d.attrs.retain(|(_, a)| !matches!(a, Attr::Str(_)));
        }
        g.groups
            .iter_mut()
            .for_each(|(_, sub)| strip_string_attrs(sub));
    }

    /// rust-hdf5 0.7.16 gives its UTF-8 variable-length strings a UTF-8 base
    /// character type (libhdf5 uses H5T_C_S1, ASCII), and libhdf5 1.10.8 finds
    /// no conversion path from it to `VarLenUnicode`. Everything else must read.
    #[test]
    fn c_library_reads_pure_rust_file_except_strings() -> Result<(), Box<dyn std::error::Error>> {
        let dir = Scratch::new("clib-cross")?;
        let path = dir.path("from_pure.h5");
        let mut tree = sample_tree()?;
        strip_string_attrs(&mut tree);
        crate::io::PureRustWriter.write_file(&path, &tree)?;
        let file = File::open(&path)?;
        check_group(&file, &tree)?;
        Ok(())
    }
}
