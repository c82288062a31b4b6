//! Mesh import and export (issue 3; `shipice::hull::{import, export}`).
//!
//! References (exact unless stated):
//! - round trips of the parametric Uikku hull: OBJ and ASCII STL give the same surface (same
//!   vertex list, same triangles, bit for bit); binary STL is single precision, so the hull is
//!   first rounded to f32 and then comes back bit for bit (and the unrounded hull within
//!   f32 resolution, 2e-5 m on 158 m);
//! - a hull with one triangle removed: `OpenEdge` naming that triangle's edge (its two vertex
//!   indices) and, read from a file, the file name and the line of the face next to the hole;
//! - inverted orientation: "normals point inward", from memory and from an STL file;
//! - a malformed OBJ line: `Parse` error naming the file and the line;
//! - OBJ quads with `i/t/n`, `i//n` and negative indices: a unit cube of volume 1;
//! - empty, whitespace, truncated and random input: an error, never a panic (also 2,000 random
//!   mutations of valid files, which may parse or fail but must not panic).

use std::path::PathBuf;

use shipice::hull::{
    generate, import, obj_string, parse_obj, parse_stl, read_obj, read_stl, stl_ascii_string, stl_binary_bytes,
    write_obj, write_stl_ascii, write_stl_binary, HullError, HullParticulars, HullResolution, TriSurface,
};

/// A scratch directory per test, removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new(test: &str) -> Scratch {
        let d = std::env::temp_dir().join(format!("shipice_hull_io_{}_{test}", std::process::id()));
        std::fs::create_dir_all(&d).expect("temp dir");
        Scratch(d)
    }
    fn path(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn hull() -> TriSurface {
    generate(&HullParticulars::uikku(), HullResolution { stations: 40, points_per_section: 14 }).expect("hull")
}

/// Triangles as coordinate triples, in order.
fn soup(s: &TriSurface) -> Vec<[[f64; 3]; 3]> {
    (0..s.triangles().len()).map(|t| s.corners(t)).collect()
}

fn raw_obj(v: &[[f64; 3]], t: &[[u32; 3]]) -> String {
    let mut s = String::new();
    for p in v {
        s += &format!("v {} {} {}\n", p[0], p[1], p[2]);
    }
    for f in t {
        s += &format!("f {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1);
    }
    s
}

fn raw_stl(v: &[[f64; 3]], t: &[[u32; 3]]) -> String {
    let mut s = String::from("solid raw\n");
    for f in t {
        s += "facet normal 0 0 0\nouter loop\n";
        for &i in f {
            let p = v[i as usize];
            s += &format!("vertex {:e} {:e} {:e}\n", p[0], p[1], p[2]);
        }
        s += "endloop\nendfacet\n";
    }
    s + "endsolid raw\n"
}

#[test]
fn obj_and_ascii_stl_round_trip_exactly() {
    let dir = Scratch::new("obj_and_ascii_stl_round_trip_exactly");
    let s = hull();
    let p = dir.path("rt.obj");
    write_obj(&s, &p).expect("write obj");
    let back = read_obj(&p).expect("read obj");
    assert_eq!(back, s, "OBJ round trip");
    let back = import(&p).expect("import obj");
    assert_eq!(back, s);

    let p = dir.path("rt_ascii.stl");
    write_stl_ascii(&s, &p).expect("write ascii stl");
    let back = read_stl(&p).expect("read ascii stl");
    assert_eq!(soup(&back), soup(&s), "ASCII STL round trip");
    assert_eq!(back.vertices().len(), s.vertices().len(), "duplicates merged back to the same vertices");
    assert_eq!(parse_stl(stl_ascii_string(&s, "x").as_bytes(), "mem").expect("ascii"), back);
    assert_eq!(parse_obj(obj_string(&s).as_bytes(), "mem").expect("obj"), s);
}

#[test]
fn binary_stl_round_trips_in_single_precision() {
    let dir = Scratch::new("binary_stl_round_trips_in_single_precision");
    let s = hull();
    let (v, t) = s.clone().into_parts();
    let v32: Vec<[f64; 3]> = v.iter().map(|p| p.map(|c| c as f32 as f64)).collect();
    let s32 = TriSurface::new(v32, t).expect("f32-rounded hull");
    let p = dir.path("rt_bin.stl");
    write_stl_binary(&s32, &p).expect("write binary stl");
    let bytes = std::fs::read(&p).expect("read back");
    assert_eq!(bytes.len(), 84 + 50 * s32.triangles().len());
    let back = read_stl(&p).expect("read binary stl");
    assert_eq!(soup(&back), soup(&s32), "binary STL round trip (f32 data)");
    assert_eq!(back.vertices().len(), s32.vertices().len());
    let back = parse_stl(&stl_binary_bytes(&s, "solid but binary"), "mem").expect("binary from f64 hull");
    let mut worst = 0.0f64;
    for (a, b) in soup(&back).iter().zip(soup(&s).iter()) {
        for k in 0..3 {
            for c in 0..3 {
                worst = worst.max((a[k][c] - b[k][c]).abs());
            }
        }
    }
    println!("binary STL of the f64 hull: largest coordinate change {worst:.3e} m");
    assert!(worst < 2e-5);
    // A binary file whose header starts with "solid" is still read as binary (size rule).
    let mut b = stl_binary_bytes(&s32, "x");
    b[..5].copy_from_slice(b"solid");
    assert_eq!(soup(&parse_stl(&b, "mem").expect("binary with solid header")), soup(&s32));
}

#[test]
fn hole_is_reported_with_its_edge_and_file() {
    let dir = Scratch::new("hole_is_reported_with_its_edge_and_file");
    let s = hull();
    let (v, mut t) = s.into_parts();
    let removed = t.remove(100);
    let e = TriSurface::new(v.clone(), t.clone()).unwrap_err();
    println!("{e}");
    match &e {
        HullError::OpenEdge { edge, .. } => {
            let mut want = [removed[0], removed[1], removed[2]];
            want.sort();
            assert!(want.contains(&edge[0]) && want.contains(&edge[1]), "edge {edge:?} of removed {removed:?}");
        }
        other => panic!("expected OpenEdge, got {other:?}"),
    }
    assert!(e.to_string().contains("open edge"));
    let p = dir.path("hole.obj");
    std::fs::write(&p, raw_obj(&v, &t)).expect("write");
    let e = read_obj(&p).unwrap_err();
    println!("{e}");
    assert!(matches!(e.root(), HullError::OpenEdge { .. }));
    // raw_obj writes one vertex per line, then one face per line: triangle k is on line nv + k + 1.
    let line = v.len() + e.triangle().expect("names a triangle") + 1;
    let msg = e.to_string();
    assert!(msg.contains(&format!("hole.obj:{line}:")) && msg.contains("open edge"), "{msg}");
}

#[test]
fn inverted_orientation_is_reported() {
    let dir = Scratch::new("inverted_orientation_is_reported");
    let (v, t) = hull().into_parts();
    let flipped: Vec<[u32; 3]> = t.iter().map(|&[a, b, c]| [a, c, b]).collect();
    let e = TriSurface::new(v.clone(), flipped.clone()).unwrap_err();
    println!("{e}");
    assert!(matches!(e, HullError::InwardNormals { .. }) && e.to_string().contains("normals point inward"));
    let p = dir.path("inverted.stl");
    std::fs::write(&p, raw_stl(&v, &flipped)).expect("write");
    let e = read_stl(&p).unwrap_err();
    println!("{e}");
    assert!(e.to_string().contains("inverted.stl") && e.to_string().contains("normals point inward"));
    // One flipped triangle: inconsistent orientation, naming both triangles.
    let mut one = t.clone();
    one[7] = [one[7][0], one[7][2], one[7][1]];
    let e = TriSurface::new(v, one).unwrap_err();
    println!("{e}");
    assert!(matches!(e, HullError::InconsistentOrientation { .. }) && e.to_string().contains("triangles"));
}

const CUBE_OBJ: &str = "# unit cube, quads\n\
o cube\n\
v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n\
v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
vn 0 0 1\nvt 0 0\n\
g faces\n\
f 1/1/1 4/1/1 3/1/1 2/1/1\n\
f 5//1 6//1 7//1 8//1\n\
f 1 2 6 5\n\
f -7 -6 -2 -3\n\
f 3/1 4/1 8/1 7/1\n\
f 4 1 5 8\n";

#[test]
fn obj_polygons_and_index_forms() {
    let s = parse_obj(CUBE_OBJ.as_bytes(), "cube.obj").expect("cube");
    assert_eq!(s.triangles().len(), 12);
    assert!((s.signed_volume() - 1.0).abs() < 1e-15);
}

#[test]
fn malformed_obj_line_names_file_and_line() {
    let dir = Scratch::new("malformed_obj_line_names_file_and_line");
    let bad = CUBE_OBJ.replace("v 1 1 0\n", "v 1.0 abc 0\n");
    let p = dir.path("malformed.obj");
    std::fs::write(&p, &bad).expect("write");
    let e = read_obj(&p).unwrap_err();
    println!("{e}");
    match &e {
        HullError::Parse { line, path, .. } => {
            assert_eq!(*line, Some(5));
            assert!(path.ends_with("malformed.obj"));
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
    assert!(e.to_string().contains("malformed.obj:5:"), "{e}");
    for (text, line) in [
        (CUBE_OBJ.replace("f 1 2 6 5\n", "f 1 2\n"), 16),
        (CUBE_OBJ.replace("f 1 2 6 5\n", "f 1 2 x\n"), 16),
        (CUBE_OBJ.replace("f 1 2 6 5\n", "f 1 2 0\n"), 16),
        (CUBE_OBJ.replace("f 1 2 6 5\n", "f 1 2 99\n"), 16),
        (CUBE_OBJ.replace("g faces\n", "bogus 1 2\n"), 13),
    ] {
        let e = parse_obj(text.as_bytes(), "m.obj").unwrap_err();
        println!("{e}");
        assert!(matches!(e, HullError::Parse { line: Some(l), .. } if l == line), "{e}");
    }
}

#[test]
fn empty_and_garbage_input_is_an_error() {
    let dir = Scratch::new("empty_and_garbage_input_is_an_error");
    let s = hull();
    let empty = dir.path("empty.stl");
    std::fs::write(&empty, b"").expect("write");
    println!("{}", read_stl(&empty).unwrap_err());
    let empty = dir.path("empty.obj");
    std::fs::write(&empty, b"").expect("write");
    println!("{}", read_obj(&empty).unwrap_err());
    let e = read_stl(dir.path("does_not_exist.stl")).unwrap_err();
    assert!(matches!(e, HullError::Io { .. }) && e.to_string().contains("does_not_exist.stl"));
    let e = import(dir.path("mesh.ply")).unwrap_err();
    assert!(e.to_string().contains("unknown mesh format"));
    let bin = stl_binary_bytes(&s, "x");
    let ascii = stl_ascii_string(&s, "x").into_bytes();
    let obj = obj_string(&s).into_bytes();
    let mut cases: Vec<Vec<u8>> = vec![
        vec![],
        b" \n\t\n".to_vec(),
        b"solid\n".to_vec(),
        b"solid x\nendsolid x\n".to_vec(),
        bin[..bin.len() - 10].to_vec(),
        ascii[..ascii.len() / 2].to_vec(),
        obj[..obj.len() / 2].to_vec(),
        b"\x00\x01\x02garbage \xff\xfe".to_vec(),
    ];
    let mut nan = stl_binary_bytes(&s, "x");
    nan[84 + 12..84 + 16].copy_from_slice(&f32::NAN.to_le_bytes());
    cases.push(nan);
    let mut rng = 0x2545F4914F6CDD1Du64;
    let mut next = move || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        rng
    };
    for _ in 0..50 {
        let n = (next() % 3000) as usize;
        cases.push((0..n).map(|_| next() as u8).collect());
    }
    for c in &cases {
        let a = parse_stl(c, "case.stl");
        let b = parse_obj(c, "case.obj");
        assert!(a.is_err(), "STL accepted {} bytes", c.len());
        assert!(b.is_err(), "OBJ accepted {} bytes", c.len());
    }
    // Random mutations of valid files: any result, but no panic.
    let sources = [bin, ascii, obj];
    let mut accepted = 0;
    for k in 0..2000 {
        let src = &sources[k % 3];
        let mut m = src.clone();
        match next() % 3 {
            0 => m.truncate((next() as usize) % m.len()),
            1 => {
                for _ in 0..1 + next() % 4 {
                    let i = (next() as usize) % m.len();
                    m[i] = next() as u8;
                }
            }
            _ => {
                let i = (next() as usize) % m.len();
                let junk: Vec<u8> = b" -1e999 nan / // f v 0 solid facet \n".to_vec();
                let j = (next() as usize) % junk.len();
                m.splice(i..i, junk[j..].iter().copied());
            }
        }
        if parse_stl(&m, "mut.stl").is_ok() {
            accepted += 1;
        }
        if parse_obj(&m, "mut.obj").is_ok() {
            accepted += 1;
        }
    }
    println!("mutations accepted (harmless changes): {accepted} of 4000 parses");
}
