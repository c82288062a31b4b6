//! The writer interface and atomic file replacement.
//!
//! A results file is always written whole from a [`Group`] tree. The file is
//! first written to `<path>.tmp`, flushed to disk (fsync), then renamed over
//! `<path>`. Rename within one directory is atomic on POSIX file systems, so a
//! reader (or a restart after the process was killed) sees either the previous
//! complete file or the new complete file, never a half-written one. A stale
//! `<path>.tmp` left by a killed process is simply overwritten next time.

use std::ffi::OsString;
use std::fs;
use std::path::{Path, PathBuf};

use super::{Group, IoError};

pub use super::pure::PureRustWriter;

#[cfg(feature = "hdf5")]
pub use super::clib::CLibWriter;

/// One HDF5 back end. Every back end writes the same structure for the same
/// tree: contiguous little-endian datasets (f64, i64, u8), scalar f64/i64
/// attributes, scalar variable-length UTF-8 string attributes and 1-D f64
/// array attributes.
pub trait H5Writer {
    /// A short name for logs and reports ("rust-hdf5", "hdf5-c").
    fn name(&self) -> &'static str;

    /// Validates `root` ([`Group::validate`]) and writes it as the HDF5 file
    /// `path`, replacing any existing file. Not atomic: use [`write_atomic`].
    fn write_file(&self, path: &Path, root: &Group) -> Result<(), IoError>;
}

/// The HDF5 C library back end when the `hdf5` feature is on, else pure Rust.
pub fn default_writer() -> Box<dyn H5Writer> {
    #[cfg(feature = "hdf5")]
    return Box::new(CLibWriter);
    #[cfg(not(feature = "hdf5"))]
    return Box::new(PureRustWriter);
}

/// Writes `root` to `path` with `w`, atomically (see the module documentation).
pub fn write_atomic(w: &dyn H5Writer, path: &Path, root: &Group) -> Result<(), IoError> {
    replace_atomically(path, |tmp| w.write_file(tmp, root))
}

/// `<path>.tmp`: the same directory, so the final rename stays atomic.
pub(crate) fn tmp_path(path: &Path) -> PathBuf {
    let mut s = OsString::from(path.as_os_str());
    s.push(".tmp");
    PathBuf::from(s)
}

/// Runs `write` on `<path>.tmp`, fsyncs it and renames it to `path`. On any
/// failure the temporary file is removed and `path` is left untouched.
pub(crate) fn replace_atomically(
    path: &Path,
    write: impl FnOnce(&Path) -> Result<(), IoError>,
) -> Result<(), IoError> {
    let tmp = tmp_path(path);
    let result = write(&tmp).and_then(|()| sync_file(&tmp)).and_then(|()| {
        fs::rename(&tmp, path)
            .map_err(|e| IoError::caused(path, format!("cannot rename {} to it", tmp.display()), e))
    });
    if result.is_err() {
        // Best effort: the write may have failed before creating the file.
        let _ = fs::remove_file(&tmp);
    }
    result?;
    sync_parent_dir(path);
    Ok(())
}

/// Writes `text` to `path` atomically.
pub(crate) fn write_text_atomic(path: &Path, text: &str) -> Result<(), IoError> {
    write_bytes_atomic(path, text.as_bytes())
}

/// Writes `bytes` to `path` atomically.
pub(crate) fn write_bytes_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    replace_atomically(path, |tmp| {
        fs::write(tmp, bytes).map_err(|e| IoError::caused(tmp, "cannot write file", e))
    })
}

fn sync_file(path: &Path) -> Result<(), IoError> {
    fs::File::open(path)
        .and_then(|f| f.sync_all())
        .map_err(|e| IoError::caused(path, "cannot flush file to disk", e))
}

/// Makes the rename itself durable across a power loss. Best effort: the new
/// file is already complete and in place, and some file systems refuse to
/// fsync a directory, so a failure here is not reported.
#[cfg(unix)]
fn sync_parent_dir(path: &Path) {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if let Ok(d) = fs::File::open(dir) {
        let _ = d.sync_all();
    }
}

#[cfg(not(unix))]
fn sync_parent_dir(_path: &Path) {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::test_util::Scratch;
    use crate::io::{Attr, Dataset};

    fn tree() -> Result<Group, Box<dyn std::error::Error>> {
        let mut root = Group::default();
        root.set_attr("title", Attr::Str("t".into()));
        root.put("d", Dataset::f64(&[2], vec![1.0, 2.0])?);
        Ok(root)
    }

    #[test]
    fn tmp_path_appends_suffix() {
        assert_eq!(
            tmp_path(Path::new("out/r.h5")),
            PathBuf::from("out/r.h5.tmp")
        );
    }

    #[test]
    fn write_atomic_replaces_and_leaves_no_tmp() -> Result<(), Box<dyn std::error::Error>> {
        let dir = Scratch::new("replace")?;
        let path = dir.path("r.h5");
        fs::write(&path, b"old")?;
        write_atomic(&PureRustWriter, &path, &tree()?)?;
        assert!(fs::read(&path)?.starts_with(b"\x89HDF\r\n\x1a\n"));
        assert!(!tmp_path(&path).exists());
        Ok(())
    }

    #[test]
    fn failed_write_keeps_old_file_and_removes_tmp() -> Result<(), Box<dyn std::error::Error>> {
        let dir = Scratch::new("keep")?;
        let path = dir.path("keep.h5");
        fs::write(&path, b"old")?;
        let mut bad = tree()?;
        bad.datasets[0].1.shape = vec![3];
        let e = write_atomic(&*default_writer(), &path, &bad).unwrap_err();
        assert!(
            e.to_string().contains("keep.h5.tmp: dataset /d: shape [3]"),
            "{e}"
        );
        assert_eq!(fs::read(&path)?, b"old");
        assert!(!tmp_path(&path).exists());
        Ok(())
    }

    #[test]
    fn error_names_the_file_when_directory_is_missing() -> Result<(), Box<dyn std::error::Error>> {
        let dir = Scratch::new("missing")?;
        let path = dir.path("no/such/dir/r.h5");
        let e = write_atomic(&*default_writer(), &path, &tree()?).unwrap_err();
        assert!(
            e.to_string()
                .starts_with(&tmp_path(&path).display().to_string()),
            "{e}"
        );
        Ok(())
    }
}
