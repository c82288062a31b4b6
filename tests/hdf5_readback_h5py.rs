//! Reads the HDF5 and XDMF files written by `shipice::io` back with Python.
//!
//! What is checked:
//! * Each HDF5 back end built into this crate (`PureRustWriter` always,
//!   `CLibWriter` with `--features hdf5`) writes one tree: nested and empty
//!   groups; f64, i64, string and f64-array attributes on the root, on groups
//!   and on datasets; datasets f64 [5,3], i64 [2,8], u8 [4], f64 [2,3,4] and a
//!   zero-row f64 [0,3]. `postprocess/check_h5_roundtrip.py` opens each file
//!   with h5py and compares it with the expected content, written as JSON from
//!   the same tree: member names (no more, no fewer), dtype kind and size,
//!   shapes, values (to 1e-12) and attribute kinds, strings as
//!   variable-length UTF-8. Every back end is held to the same expectation, so
//!   their files have identical content.
//! * For each back end, a 2-hexahedron mesh with 2 frames plus its XDMF file:
//!   `postprocess/check_xdmf.py` parses the XML (xml.etree) and checks that
//!   every HDF DataItem names a dataset of the declared dimensions and type.
//!
//! Why: post-processing and ParaView read these files with the HDF5 C library
//! (h5py's wheel bundles libhdf5 2.x), not with the crate that wrote them.
//! rust-hdf5 is young; a Rust-only round trip would not catch a file that only
//! it can read.
//!
//! Needs python3 with h5py and numpy (`pip install h5py numpy`; CI installs
//! them); `SHIPICE_PYTHON` names another interpreter. If they are missing the
//! test fails, unless `SHIPICE_SKIP_H5PY=1`, in which case it says it skipped.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::{json, Map, Value};
use shipice::io::*;

fn python() -> String {
    std::env::var("SHIPICE_PYTHON").unwrap_or_else(|_| "python3".to_string())
}

/// True when h5py can be used; false (after saying so) when the check is skipped.
fn h5py_ready() -> bool {
    let why = match Command::new(python())
        .args(["-c", "import h5py, numpy"])
        .output()
    {
        Ok(out) if out.status.success() => return true,
        Ok(out) => String::from_utf8_lossy(&out.stderr)
            .lines()
            .last()
            .unwrap_or("")
            .to_string(),
        Err(e) => e.to_string(),
    };
    if std::env::var("SHIPICE_SKIP_H5PY").as_deref() == Ok("1") {
        eprintln!(
            "SKIPPED h5py read-back (SHIPICE_SKIP_H5PY=1): {} cannot import h5py/numpy: {why}",
            python()
        );
        return false;
    }
    panic!(
        "{} cannot import h5py/numpy ({why}).\nInstall them with `pip install h5py numpy`, \
         point SHIPICE_PYTHON at an interpreter that has them, or set SHIPICE_SKIP_H5PY=1 to skip.",
        python()
    );
}

fn run_check(script: &str, args: &[&Path]) {
    let script = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("postprocess")
        .join(script);
    let out = Command::new(python())
        .arg(&script)
        .args(args)
        .output()
        .expect("cannot run python");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    println!("{text}");
    assert!(
        out.status.success(),
        "{} {args:?} failed ({}):\n{text}",
        script.display(),
        out.status
    );
}

/// The two tests run one after the other. The HDF5 C library opens its files without
/// close-on-exec and locks them (flock). A python child that one test spawns while the other
/// still has its file open inherits that descriptor and holds the lock until the child exits,
/// so the other test's reader failed with "unable to lock file, errno = 11" (seen once in CI).
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn writers() -> Vec<Box<dyn H5Writer>> {
    #[allow(unused_mut)]
    let mut w: Vec<Box<dyn H5Writer>> = vec![Box::new(PureRustWriter)];
    #[cfg(feature = "hdf5")]
    w.push(Box::new(CLibWriter));
    w
}

fn sample_tree() -> Result<Group, IoError> {
    let mut root = Group::default();
    root.set_attr("title", Attr::Str("shipice read-back ✓ (ü, –)".into()));
    root.set_attr("dt", Attr::F64(2.5e-5));
    root.set_attr("nsteps", Attr::I64(-123_456_789_012));
    root.set_attr("origin", Attr::F64s(vec![0.1, -2.0, 1e-300]));
    let coords: Vec<f64> = (0..15).map(|i| (i as f64).sin() * 1e3).collect();
    root.put(
        "mesh/coordinates",
        Dataset::f64(&[5, 3], coords)?.with_attr("units", Attr::Str("m".into())),
    );
    let hexes: Vec<i64> = (0..16)
        .map(|i| if i == 15 { i64::MIN } else { i * 1_000_000_007 })
        .collect();
    root.put(
        "mesh/hexahedra",
        Dataset::i64(&[2, 8], hexes)?.with_attr("base", Attr::I64(0)),
    );
    let flags = Dataset::u8(&[4], vec![0, 7, 128, 255])?.with_attr("scale", Attr::F64(0.5));
    root.put("mesh/flags", flags.with_attr("bounds", Attr::F64s(vec![])));
    root.put(
        "frames/0000/contact_points",
        Dataset::f64(&[0, 3], vec![])?.with_attr("n", Attr::I64(0)),
    );
    root.put(
        "a/b/c/field",
        Dataset::f64(&[2, 3, 4], (0..24).map(|i| i as f64 / 7.0).collect())?,
    );
    root.group_mut("a/b")
        .set_attr("note", Attr::Str("nested".into()));
    root.group_mut("frames/empty");
    Ok(root)
}

fn attrs_json(attrs: &[(String, Attr)]) -> Value {
    let entry = |a: &Attr| match a {
        Attr::F64(x) => json!({"kind": "f64", "value": x}),
        Attr::I64(x) => json!({"kind": "i64", "value": x}),
        Attr::Str(s) => json!({"kind": "str", "value": s}),
        Attr::F64s(v) => json!({"kind": "f64s", "value": v}),
    };
    Value::Object(attrs.iter().map(|(n, a)| (n.clone(), entry(a))).collect())
}

fn dataset_json(d: &Dataset) -> Value {
    let (dtype, values) = match &d.data {
        Data::F64(v) => ("f8", json!(v)),
        Data::I64(v) => ("i8", json!(v)),
        Data::U8(v) => ("u1", json!(v)),
    };
    json!({"dtype": dtype, "shape": d.shape, "values": values, "attrs": attrs_json(&d.attrs)})
}

/// The expected content of a file written from `g`, in check_h5_roundtrip.py's format.
fn group_json(g: &Group) -> Value {
    let datasets: Map<String, Value> = g
        .datasets
        .iter()
        .map(|(n, d)| (n.clone(), dataset_json(d)))
        .collect();
    let groups: Map<String, Value> = g
        .groups
        .iter()
        .map(|(n, s)| (n.clone(), group_json(s)))
        .collect();
    json!({"attrs": attrs_json(&g.attrs), "datasets": datasets, "groups": groups})
}

#[test]
fn h5py_reads_every_back_end_with_identical_content() {
    let _serial = serial();
    if !h5py_ready() {
        return;
    }
    let dir = scratch("h5py_readback");
    let tree = sample_tree().unwrap();
    let expected = dir.join("expected.json");
    std::fs::write(
        &expected,
        serde_json::to_string_pretty(&group_json(&tree)).unwrap(),
    )
    .unwrap();
    for w in writers() {
        let file = dir.join(format!("{}.h5", w.name()));
        write_atomic(w.as_ref(), &file, &tree).unwrap();
        run_check("check_h5_roundtrip.py", &[&file, &expected]);
    }
}

/// Two unit cubes side by side along x: 3 x 2 x 2 = 12 nodes, 2 hexahedra,
/// and two frames with node and cell fields: t = 0 on the initial mesh, and
/// t = 1 ms deformed, with its current coordinates stored in the frame.
fn two_hex_results() -> Result<(Group, Vec<XdmfFrame>), IoError> {
    let node = |i: i64, j: i64, k: i64| i + 3 * j + 6 * k;
    let mut coords = Vec::new();
    for k in 0..2 {
        for j in 0..2 {
            for i in 0..3 {
                coords.extend([i as f64, j as f64, k as f64]);
            }
        }
    }
    let mut hexes = Vec::new();
    for e in 0..2 {
        let face = [
            node(e, 0, 0),
            node(e + 1, 0, 0),
            node(e + 1, 1, 0),
            node(e, 1, 0),
        ];
        hexes.extend(face);
        hexes.extend(face.map(|n| n + 6));
    }
    let mut root = Group::default();
    root.put("mesh/coordinates", Dataset::f64(&[12, 3], coords.clone())?);
    root.put("mesh/hexahedra", Dataset::i64(&[2, 8], hexes)?);
    let mut frames = Vec::new();
    for (f, time) in [0.0, 1e-3].into_iter().enumerate() {
        let group = format!("frames/{f:04}");
        let disp: Vec<f64> = coords.iter().map(|x| time * 100.0 * x).collect();
        let mut node_fields = vec![("displacement".to_string(), 3), ("pressure".to_string(), 1)];
        if time > 0.0 {
            let current = coords.iter().zip(&disp).map(|(x, u)| x + u).collect();
            root.put(
                &format!("{group}/{FRAME_COORDINATES}"),
                Dataset::f64(&[12, 3], current)?,
            );
            node_fields.push((FRAME_COORDINATES.to_string(), 3));
        }
        root.put(
            &format!("{group}/displacement"),
            Dataset::f64(&[12, 3], disp)?,
        );
        root.put(
            &format!("{group}/pressure"),
            Dataset::f64(&[12], vec![time; 12])?,
        );
        root.put(
            &format!("{group}/damage"),
            Dataset::f64(&[2], vec![0.0, time])?,
        );
        root.put(
            &format!("{group}/principal_stress"),
            Dataset::f64(&[2, 3], vec![-time; 6])?,
        );
        frames.push(XdmfFrame {
            time,
            h5_group: group,
            node_fields,
            cell_fields: vec![("damage".into(), 1), ("principal_stress".into(), 3)],
            nodes: None,
        });
    }
    Ok((root, frames))
}

#[test]
fn xdmf_references_match_the_h5_file() {
    let _serial = serial();
    if !h5py_ready() {
        return;
    }
    let dir = scratch("xdmf_readback");
    let (tree, frames) = two_hex_results().unwrap();
    for w in writers() {
        let h5 = format!("two_hex_{}.h5", w.name());
        write_atomic(w.as_ref(), &dir.join(&h5), &tree).unwrap();
        let xdmf = dir.join(format!("two_hex_{}.xdmf", w.name()));
        write_xdmf(
            &xdmf,
            &h5,
            12,
            2,
            "mesh/coordinates",
            "mesh/hexahedra",
            &frames,
        )
        .unwrap();
        run_check("check_xdmf.py", &[&xdmf]);
    }
}
