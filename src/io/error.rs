//! The one error type of `shipice::io`.

use std::error::Error;
use std::fmt;
use std::path::{Path, PathBuf};

type Source = Box<dyn Error + Send + Sync + 'static>;

/// An output failure: which file (when one is involved), what failed, and the
/// underlying error from the OS or the HDF5 library, if any.
#[derive(Debug)]
pub struct IoError {
    path: Option<PathBuf>,
    what: String,
    source: Option<Source>,
}

impl IoError {
    /// A failure with no file involved (e.g. a dataset whose shape does not
    /// match its data). A writer attaches the file path with [`IoError::in_file`].
    pub(crate) fn invalid(what: impl Into<String>) -> Self {
        IoError {
            path: None,
            what: what.into(),
            source: None,
        }
    }

    /// A failure of an operation on the file `path`, caused by `source`.
    pub(crate) fn caused(path: &Path, what: impl Into<String>, source: impl Into<Source>) -> Self {
        IoError {
            path: Some(path.to_path_buf()),
            what: what.into(),
            source: Some(source.into()),
        }
    }

    /// Names `path` as the file concerned, unless a file is already named.
    pub(crate) fn in_file(mut self, path: &Path) -> Self {
        self.path.get_or_insert_with(|| path.to_path_buf());
        self
    }

    /// The file concerned, if any.
    pub fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }

    /// What failed, without the file path or the cause.
    pub fn what(&self) -> &str {
        &self.what
    }
}

impl fmt::Display for IoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(p) = &self.path {
            write!(f, "{}: ", p.display())?;
        }
        f.write_str(&self.what)?;
        if let Some(s) = &self.source {
            write!(f, ": {s}")?;
        }
        Ok(())
    }
}

impl Error for IoError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        self.source.as_deref().map(|s| s as &(dyn Error + 'static))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_file_what_and_cause() {
        let cause = std::io::Error::new(std::io::ErrorKind::NotFound, "no such dir");
        let e = IoError::caused(Path::new("/x/r.h5"), "cannot create file", cause);
        assert_eq!(e.to_string(), "/x/r.h5: cannot create file: no such dir");
        assert!(e.source().is_some());
    }

    #[test]
    fn in_file_keeps_an_existing_path() {
        let e = IoError::invalid("bad shape").in_file(Path::new("a.h5"));
        assert_eq!(e.to_string(), "a.h5: bad shape");
        let e = e.in_file(Path::new("b.h5"));
        assert_eq!(e.path(), Some(Path::new("a.h5")));
    }
}
