//! Reading surfaces from STL (ASCII and binary) and OBJ. Every result passes the checks of
//! `TriSurface::new` (closed, outward, no degenerate triangles); a fault found there is reported as
//! `HullError::InFile` naming the file and, for the text formats, the line of the face or facet
//! of the triangle at fault (triangle numbers count the triangles after fan triangulation).
//! Syntax errors name the file and, for the text formats, the 1-based line. No input, however
//! malformed, makes these functions panic.
//!
//! STL: binary when the size is exactly 84 + 50 n bytes for the count n in bytes 80..84 (even if
//! the header starts with "solid"), otherwise ASCII when the text starts with `solid`. ASCII:
//! `solid` / `facet normal nx ny nz` / `outer loop` / three `vertex x y z` / `endloop` /
//! `endfacet` ... `endsolid`; several solids are merged. The stored normals are read and ignored:
//! the orientation comes from the vertex order. STL stores no connectivity: vertices with exactly
//! equal coordinates are merged (binary STL is single precision, so points closer than f32
//! resolution become one, which may produce degenerate triangles).
//!
//! OBJ: `v x y z [w]` (further numbers such as vertex colours are ignored), `f` with 3 or more
//! vertex references of the forms `i`, `i/t`, `i/t/n`, `i//n` (negative i counts back from the
//! last vertex read); polygons are fan-triangulated (v1, vk, vk+1). Comments (`#`), blank lines
//! and the other standard statements (vt, vn, vp, g, o, s, usemtl, mtllib, l, p, ...) are
//! ignored; an unknown statement is an error.

use std::collections::HashMap;
use std::path::Path;

use super::surface::TriSurface;
use super::HullError;

fn parse_err(path: &str, line: Option<usize>, message: impl Into<String>) -> HullError {
    HullError::Parse { path: path.to_string(), line, message: message.into() }
}

/// Wraps a surface error with the file name and the line of the triangle at fault (`lines[t]`).
fn in_file(path: &str, lines: &[usize], e: HullError) -> HullError {
    let line = e.triangle().and_then(|t| lines.get(t).copied());
    HullError::InFile { path: path.to_string(), line, source: Box::new(e) }
}

fn read_bytes(path: &Path) -> Result<Vec<u8>, HullError> {
    std::fs::read(path)
        .map_err(|e| HullError::Io { path: path.display().to_string(), message: format!("cannot read: {e}") })
}

/// Reads a mesh by extension: `.stl` or `.obj` (case-insensitive).
pub fn import(path: impl AsRef<Path>) -> Result<TriSurface, HullError> {
    let path = path.as_ref();
    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    match ext.as_str() {
        "stl" => read_stl(path),
        "obj" => read_obj(path),
        _ => Err(HullError::Io {
            path: path.display().to_string(),
            message: "unknown mesh format: use the extension .stl or .obj".into(),
        }),
    }
}

pub fn read_stl(path: impl AsRef<Path>) -> Result<TriSurface, HullError> {
    let path = path.as_ref();
    parse_stl(&read_bytes(path)?, &path.display().to_string())
}

pub fn read_obj(path: impl AsRef<Path>) -> Result<TriSurface, HullError> {
    let path = path.as_ref();
    parse_obj(&read_bytes(path)?, &path.display().to_string())
}

/// Merges vertices with exactly equal coordinates, in order of first appearance.
struct Merger {
    vertices: Vec<[f64; 3]>,
    index: HashMap<[u64; 3], u32>,
}

impl Merger {
    fn new() -> Self {
        Merger { vertices: Vec::new(), index: HashMap::new() }
    }
    fn id(&mut self, p: [f64; 3]) -> u32 {
        let p = [p[0] + 0.0, p[1] + 0.0, p[2] + 0.0]; // -0.0 and +0.0 are the same point
        let key = p.map(f64::to_bits);
        let vertices = &mut self.vertices;
        *self.index.entry(key).or_insert_with(|| {
            vertices.push(p);
            (vertices.len() - 1) as u32
        })
    }
}

/// Parses STL bytes (module header); `name` is used in messages.
pub fn parse_stl(bytes: &[u8], name: &str) -> Result<TriSurface, HullError> {
    if bytes.is_empty() {
        return Err(parse_err(name, None, "empty file"));
    }
    if bytes.len() >= 84 {
        let mut c = [0u8; 4];
        c.copy_from_slice(&bytes[80..84]);
        let n = u32::from_le_bytes(c) as u64;
        if 84 + 50 * n == bytes.len() as u64 {
            return parse_stl_binary(bytes, n as usize, name);
        }
    }
    let head: Vec<u8> = bytes.iter().copied().skip_while(|b| b.is_ascii_whitespace()).take(5).collect();
    if head.eq_ignore_ascii_case(b"solid") {
        return parse_stl_ascii(bytes, name);
    }
    let detail = if bytes.len() >= 84 {
        let mut c = [0u8; 4];
        c.copy_from_slice(&bytes[80..84]);
        let n = u32::from_le_bytes(c) as u64;
        format!(
            "not an STL file: it does not start with 'solid' (ASCII), and its size {} bytes does not match the \
             binary layout (84 + 50 x {n} triangles = {} bytes)",
            bytes.len(),
            84 + 50 * n
        )
    } else {
        format!("not an STL file: {} bytes, too short for binary STL and not starting with 'solid'", bytes.len())
    };
    Err(parse_err(name, None, detail))
}

fn parse_stl_binary(bytes: &[u8], n: usize, name: &str) -> Result<TriSurface, HullError> {
    if n == 0 {
        return Err(parse_err(name, None, "binary STL with 0 triangles"));
    }
    let mut m = Merger::new();
    let mut tris = Vec::with_capacity(n);
    for t in 0..n {
        let rec = &bytes[84 + 50 * t..84 + 50 * (t + 1)]; // ok: the size was checked to be 84 + 50 n
        let f = |k: usize| {
            let mut c = [0u8; 4];
            c.copy_from_slice(&rec[4 * k..4 * k + 4]);
            f32::from_le_bytes(c) as f64
        };
        let mut idx = [0u32; 3];
        for (v, slot) in idx.iter_mut().enumerate() {
            let p = [f(3 + 3 * v), f(4 + 3 * v), f(5 + 3 * v)];
            if !p.iter().all(|c| c.is_finite()) {
                return Err(parse_err(name, None, format!("triangle {t}: vertex {} is not finite: {p:?}", v + 1)));
            }
            *slot = m.id(p);
        }
        tris.push(idx);
    }
    TriSurface::new(m.vertices, tris).map_err(|e| in_file(name, &[], e))
}

fn numbers<const N: usize>(toks: &[&str], name: &str, line: usize, what: &str) -> Result<[f64; N], HullError> {
    if toks.len() != N {
        return Err(parse_err(name, Some(line), format!("'{what}' needs {N} numbers, found {}", toks.len())));
    }
    let mut out = [0.0; N];
    for (o, t) in out.iter_mut().zip(toks) {
        let v: f64 = t.parse().map_err(|_| parse_err(name, Some(line), format!("'{t}' is not a number")))?;
        if !v.is_finite() {
            return Err(parse_err(name, Some(line), format!("'{t}' is not a finite number")));
        }
        *o = v;
    }
    Ok(out)
}

fn parse_stl_ascii(bytes: &[u8], name: &str) -> Result<TriSurface, HullError> {
    #[derive(PartialEq, Clone, Copy)]
    enum St {
        Start,
        InSolid,
        Facet,
        Loop(usize),
        EndLoop,
        EndFacet,
        AfterSolid,
    }
    let mut st = St::Start;
    let mut m = Merger::new();
    let mut tris: Vec<[u32; 3]> = Vec::new();
    let mut cur = [0u32; 3];
    let mut facet_line = 0;
    let mut lines: Vec<usize> = Vec::new();
    let mut last_line = 0;
    for (i, raw) in bytes.split(|&b| b == b'\n').enumerate() {
        let line = i + 1;
        last_line = line;
        let text = std::str::from_utf8(raw).map_err(|_| parse_err(name, Some(line), "not valid UTF-8 text"))?;
        let toks: Vec<&str> = text.split_whitespace().collect();
        let Some(&kw) = toks.first() else { continue };
        let kw = kw.to_ascii_lowercase();
        let unexpected =
            |want: &str| parse_err(name, Some(line), format!("unexpected '{}', expected {want}", toks.join(" ")));
        st = match (st, kw.as_str()) {
            (St::Start | St::AfterSolid, "solid") => St::InSolid,
            (St::InSolid, "facet") => {
                if toks.get(1).map(|s| s.to_ascii_lowercase()) != Some("normal".into()) {
                    return Err(unexpected("'facet normal nx ny nz'"));
                }
                numbers::<3>(&toks[2..], name, line, "facet normal")?;
                facet_line = line;
                St::Facet
            }
            (St::InSolid, "endsolid") => St::AfterSolid,
            (St::Facet, "outer") => {
                if toks.len() != 2 || !toks[1].eq_ignore_ascii_case("loop") {
                    return Err(unexpected("'outer loop'"));
                }
                St::Loop(0)
            }
            (St::Loop(k), "vertex") if k < 3 => {
                let p = numbers::<3>(&toks[1..], name, line, "vertex")?;
                cur[k] = m.id(p);
                St::Loop(k + 1)
            }
            (St::Loop(3), "endloop") => St::EndLoop,
            (St::Loop(k), "endloop") => {
                return Err(parse_err(name, Some(line), format!("facet has {k} vertices; STL facets have 3")))
            }
            (St::Loop(_), "vertex") => {
                return Err(parse_err(name, Some(line), "facet has more than 3 vertices; STL facets have 3"))
            }
            (St::EndLoop, "endfacet") => {
                tris.push(cur);
                lines.push(facet_line);
                St::EndFacet
            }
            (St::EndFacet, "facet") => {
                if toks.get(1).map(|s| s.to_ascii_lowercase()) != Some("normal".into()) {
                    return Err(unexpected("'facet normal nx ny nz'"));
                }
                numbers::<3>(&toks[2..], name, line, "facet normal")?;
                facet_line = line;
                St::Facet
            }
            (St::EndFacet, "endsolid") => St::AfterSolid,
            (St::Start, _) => return Err(unexpected("'solid'")),
            (St::InSolid | St::EndFacet, _) => return Err(unexpected("'facet normal' or 'endsolid'")),
            (St::Facet, _) => return Err(unexpected("'outer loop'")),
            (St::Loop(_), _) => return Err(unexpected("'vertex x y z' or 'endloop'")),
            (St::EndLoop, _) => return Err(unexpected("'endfacet'")),
            (St::AfterSolid, _) => return Err(unexpected("'solid' or the end of the file")),
        };
    }
    if st != St::AfterSolid {
        return Err(parse_err(name, Some(last_line), "unexpected end of file: 'endsolid' missing (truncated file?)"));
    }
    if tris.is_empty() {
        return Err(parse_err(name, None, "the STL file contains no facets"));
    }
    TriSurface::new(m.vertices, tris).map_err(|e| in_file(name, &lines, e))
}

const OBJ_IGNORED: &[&str] = &[
    "vt",
    "vn",
    "vp",
    "g",
    "o",
    "s",
    "mg",
    "usemtl",
    "mtllib",
    "l",
    "p",
    "cstype",
    "deg",
    "bmat",
    "step",
    "curv",
    "curv2",
    "surf",
    "parm",
    "trim",
    "hole",
    "scrv",
    "sp",
    "end",
    "con",
    "lod",
    "shadow_obj",
    "trace_obj",
    "ctech",
    "stech",
    "bevel",
    "c_interp",
    "d_interp",
    "maplib",
    "usemap",
    "call",
    "csh",
];

/// Parses OBJ bytes (module header); `name` is used in messages.
pub fn parse_obj(bytes: &[u8], name: &str) -> Result<TriSurface, HullError> {
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(parse_err(name, None, "empty file"));
    }
    let mut vertices: Vec<[f64; 3]> = Vec::new();
    // Triangles with the line of their face, and the vertex index as written (for messages).
    let mut faces: Vec<([i64; 3], usize)> = Vec::new();
    for (i, raw) in bytes.split(|&b| b == b'\n').enumerate() {
        let line = i + 1;
        let text = std::str::from_utf8(raw).map_err(|_| parse_err(name, Some(line), "not valid UTF-8 text"))?;
        let text = text.split('#').next().unwrap_or(""); // ok: split always yields a first piece
        let toks: Vec<&str> = text.split_whitespace().collect();
        let Some(&kw) = toks.first() else { continue };
        match kw {
            "v" => {
                if toks.len() < 4 {
                    return Err(parse_err(
                        name,
                        Some(line),
                        format!("'v' needs x y z, found {} numbers", toks.len() - 1),
                    ));
                }
                let p = numbers::<3>(&toks[1..4], name, line, "v")?;
                for t in &toks[4..] {
                    if t.parse::<f64>().is_err() {
                        return Err(parse_err(name, Some(line), format!("'{t}' is not a number")));
                    }
                }
                vertices.push(p);
            }
            "f" => {
                if toks.len() < 4 {
                    return Err(parse_err(
                        name,
                        Some(line),
                        format!("'f' needs at least 3 vertices, found {}", toks.len() - 1),
                    ));
                }
                let mut idx = Vec::with_capacity(toks.len() - 1);
                for t in &toks[1..] {
                    let first = t.split('/').next().unwrap_or(""); // ok: split always yields a first piece
                    let k: i64 = first
                        .parse()
                        .map_err(|_| parse_err(name, Some(line), format!("'{t}' is not a vertex reference")))?;
                    let abs = if k > 0 {
                        k - 1
                    } else if k < 0 {
                        vertices.len() as i64 + k
                    } else {
                        return Err(parse_err(name, Some(line), "vertex index 0 (OBJ indices start at 1)"));
                    };
                    if abs < 0 {
                        return Err(parse_err(
                            name,
                            Some(line),
                            format!("relative vertex index {k} reaches before the first vertex"),
                        ));
                    }
                    idx.push(abs);
                }
                for k in 1..idx.len() - 1 {
                    faces.push(([idx[0], idx[k], idx[k + 1]], line));
                }
            }
            _ if OBJ_IGNORED.contains(&kw) => {}
            _ => {
                return Err(parse_err(name, Some(line), format!("unknown OBJ statement '{kw}'")));
            }
        }
    }
    if faces.is_empty() {
        return Err(parse_err(name, None, "the OBJ file contains no faces"));
    }
    let nv = vertices.len() as i64;
    let mut tris = Vec::with_capacity(faces.len());
    let lines: Vec<usize> = faces.iter().map(|f| f.1).collect();
    for (f, line) in &faces {
        for &k in f {
            if k >= nv || k > u32::MAX as i64 {
                return Err(parse_err(
                    name,
                    Some(*line),
                    format!("vertex {} does not exist (the file has {nv} vertices)", k + 1),
                ));
            }
        }
        tris.push(f.map(|k| k as u32));
    }
    TriSurface::new(vertices, tris).map_err(|e| in_file(name, &lines, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn garbage_never_panics() {
        let inputs: Vec<Vec<u8>> = vec![
            vec![],
            b"   \n".to_vec(),
            b"solid".to_vec(),
            b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 1 2\n".to_vec(),
            b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n"
                .to_vec(),
            (0..=255u8).cycle().take(5000).collect(),
            vec![0u8; 84],
            {
                let mut v = vec![0u8; 134];
                v[80] = 1;
                v
            },
            {
                let mut v = vec![0u8; 84];
                v[80..84].copy_from_slice(&u32::MAX.to_le_bytes());
                v
            },
            b"\xff\xfe garbage".to_vec(),
        ];
        for b in &inputs {
            assert!(parse_stl(b, "mem.stl").is_err());
            assert!(parse_obj(b, "mem.obj").is_err());
        }
        for t in
            ["f 1 2 3", "v 0 0 0\nf 1 1 1", "v 1 2\n", "f -5 1 2", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "v a b c"]
        {
            assert!(parse_obj(t.as_bytes(), "mem.obj").is_err(), "{t}");
        }
    }
}
