//! Helpers shared by the unit tests of `shipice::io`.

use std::path::PathBuf;

use super::{Attr, Dataset, Group};

/// A tree exercising every feature of the model: nested and empty groups, all
/// attribute kinds (including an empty array and an empty string), datasets of
/// each type with ranks 1 to 3, and a zero-row dataset.
pub(crate) fn sample_tree() -> Result<Group, Box<dyn std::error::Error>> {
    let mut root = Group::default();
    root.set_attr("title", Attr::Str("ship–ice test ✓".into()));
    root.set_attr("dt", Attr::F64(1.0e-4));
    root.set_attr("nsteps", Attr::I64(-7));
    root.set_attr("origin", Attr::F64s(vec![0.5, -1.0, 1e300]));
    root.set_attr("empty", Attr::F64s(vec![]));
    let xyz: Vec<f64> = (0..15).map(|i| i as f64 * 0.1 - 0.7).collect();
    let coords = Dataset::f64(&[5, 3], xyz)?
        .with_attr("units", Attr::Str("m".into()));
    root.put("mesh/coordinates", coords);
    let hexes = Dataset::i64(
        &[2, 8],
        (0..16).map(|i| i - 3 + i64::MAX / 2 * (i % 2)).collect(),
    )?;
    root.put(
        "mesh/hexahedra",
        hexes
            .with_attr("base", Attr::I64(0))
            .with_attr("order", Attr::F64s(vec![1.0])),
    );
    root.put(
        "flags",
        Dataset::u8(&[4], vec![0, 1, 254, 255])?
            .with_attr("scale", Attr::F64(2.5)),
    );
    root.put(
        "frames/0000/contact",
        Dataset::f64(&[0, 3], vec![])?
            .with_attr("n", Attr::I64(0)),
    );
    root.put(
        "a/b/c/cube",
        Dataset::f64(&[2, 3, 4], (0..24).map(f64::from).collect())?,
    );
    root.group_mut("a/b")
        .set_attr("note", Attr::Str(String::new()));
    root.group_mut("empty_group");
    Ok(root)
}

/// A fresh directory under the system temp dir, removed when dropped.
pub(crate) struct Scratch(PathBuf);

impl Scratch {
    pub(crate) fn new(tag: &str) -> Result<Scratch, Box<dyn std::error::Error>> {
        let dir = std::env::temp_dir().join(format!("shipice-io-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir)?;
        Ok(Scratch(dir))
    }

    pub(crate) fn path(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}
