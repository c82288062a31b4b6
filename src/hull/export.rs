//! Writing surfaces: STL binary (single precision, as the format is), STL ASCII and OBJ (both
//! with the shortest decimal that reads back to the same f64, so they round-trip exactly).
//! Facet normals in STL are computed from the vertex order (outward); readers here ignore them.

use std::fmt::Write as _;
use std::path::Path;

use super::surface::TriSurface;
use super::HullError;

/// Binary STL: 80-byte header (`header`, truncated or padded with spaces), u32 triangle count,
/// then per triangle the normal and three vertices as little-endian f32 and a zero u16.
pub fn stl_binary_bytes(surface: &TriSurface, header: &str) -> Vec<u8> {
    let tris = surface.triangles();
    let mut out = Vec::with_capacity(84 + 50 * tris.len());
    let mut h = [b' '; 80];
    for (i, b) in header.bytes().take(80).enumerate() {
        h[i] = b;
    }
    // A binary header must not look like ASCII STL to naive readers.
    if h.starts_with(b"solid") {
        h[..5].copy_from_slice(b"SOLID");
    }
    out.extend_from_slice(&h);
    out.extend_from_slice(&(tris.len() as u32).to_le_bytes());
    for t in 0..tris.len() {
        let n = surface.normal(t);
        for c in n {
            out.extend_from_slice(&(c as f32).to_le_bytes());
        }
        for p in surface.corners(t) {
            for c in p {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&0u16.to_le_bytes());
    }
    out
}

/// ASCII STL text with one solid named `name`.
pub fn stl_ascii_string(surface: &TriSurface, name: &str) -> String {
    let name: String = name.chars().filter(|c| !c.is_control()).collect();
    let mut s = String::with_capacity(surface.triangles().len() * 260);
    let _ = writeln!(s, "solid {name}");
    for t in 0..surface.triangles().len() {
        let n = surface.normal(t);
        let _ = writeln!(s, "  facet normal {:e} {:e} {:e}", n[0], n[1], n[2]);
        let _ = writeln!(s, "    outer loop");
        for p in surface.corners(t) {
            let _ = writeln!(s, "      vertex {:e} {:e} {:e}", p[0], p[1], p[2]);
        }
        let _ = writeln!(s, "    endloop");
        let _ = writeln!(s, "  endfacet");
    }
    let _ = writeln!(s, "endsolid {name}");
    s
}

/// OBJ text: all vertices (`v x y z`) in order, then faces (`f i j k`, 1-based).
pub fn obj_string(surface: &TriSurface) -> String {
    let mut s = String::with_capacity(surface.vertices().len() * 60 + surface.triangles().len() * 24);
    let _ = writeln!(s, "# shipice hull surface: x forward, y to port, z up (m)");
    for v in surface.vertices() {
        let _ = writeln!(s, "v {} {} {}", v[0], v[1], v[2]);
    }
    for t in surface.triangles() {
        let _ = writeln!(s, "f {} {} {}", t[0] as u64 + 1, t[1] as u64 + 1, t[2] as u64 + 1);
    }
    s
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<(), HullError> {
    std::fs::write(path, bytes)
        .map_err(|e| HullError::Io { path: path.display().to_string(), message: format!("cannot write: {e}") })
}

pub fn write_stl_binary(surface: &TriSurface, path: impl AsRef<Path>) -> Result<(), HullError> {
    write_file(path.as_ref(), &stl_binary_bytes(surface, "shipice hull (binary STL, m; x fwd, y port, z up)"))
}

pub fn write_stl_ascii(surface: &TriSurface, path: impl AsRef<Path>) -> Result<(), HullError> {
    let name = path.as_ref().file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    write_file(path.as_ref(), stl_ascii_string(surface, &name).as_bytes())
}

pub fn write_obj(surface: &TriSurface, path: impl AsRef<Path>) -> Result<(), HullError> {
    write_file(path.as_ref(), obj_string(surface).as_bytes())
}

/// Writes by extension: `.stl` binary STL, `.obj` OBJ (case-insensitive).
pub fn export(surface: &TriSurface, path: impl AsRef<Path>) -> Result<(), HullError> {
    let path = path.as_ref();
    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    match ext.as_str() {
        "stl" => write_stl_binary(surface, path),
        "obj" => write_obj(surface, path),
        _ => Err(HullError::Io {
            path: path.display().to_string(),
            message: "unknown mesh format: use the extension .stl or .obj".into(),
        }),
    }
}
