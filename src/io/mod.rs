//! Results output: HDF5 files written whole and atomically from an in-memory
//! [`Group`] tree, the XDMF file that lets ParaView read them as a time series,
//! and the JSON run summary.
//!
//! * [`tree`]: the in-memory model ([`Group`], [`Dataset`], [`Attr`], [`Data`]);
//! * [`writer`]: the [`H5Writer`] back ends ([`PureRustWriter`] always,
//!   `CLibWriter` with the `hdf5` feature), [`default_writer`], [`write_atomic`];
//! * [`xdmf`]: [`write_xdmf`] for a temporal collection of hexahedral meshes.
//!
//! Every file here is written to `<path>.tmp`, fsynced and renamed over
//! `<path>`, so a file on disk is never half-written.

use std::path::Path;

#[cfg(feature = "hdf5")]
mod clib;
mod error;
mod pure;
#[cfg(test)]
mod test_util;
pub mod tree;
pub mod writer;
pub mod xdmf;

pub use error::IoError;
pub use tree::*;
pub use writer::*;
pub use xdmf::*;

/// Writes `summary` to `path` as pretty-printed JSON (atomically).
pub fn write_summary(path: &Path, summary: &serde_json::Value) -> Result<(), IoError> {
    let mut text = serde_json::to_string_pretty(summary)
        .map_err(|e| IoError::caused(path, "cannot encode summary as JSON", e))?;
    text.push('\n');
    writer::write_text_atomic(path, &text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_round_trips_as_pretty_json() -> Result<(), Box<dyn std::error::Error>> {
        let dir = test_util::Scratch::new("summary")?;
        let path = dir.path("summary.json");
        let v =
            serde_json::json!({"case": "level_ice", "steps": 1200, "peak_force_N": [1.5e6, 2.0e5]});
        write_summary(&path, &v)?;
        let text = std::fs::read_to_string(&path)?;
        assert!(text.contains("\n  \"case\": \"level_ice\""));
        assert_eq!(serde_json::from_str::<serde_json::Value>(&text)?, v);
        assert!(!writer::tmp_path(&path).exists());
        Ok(())
    }
}
