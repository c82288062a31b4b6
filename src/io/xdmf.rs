//! XDMF 3 light-data file for a temporal collection of hexahedral meshes whose
//! heavy data lives in one HDF5 results file (ParaView: "XDMF Reader"
//! `Xdmf3ReaderS`; also read by meshio's XDMF reader? no: see below).
//!
//! Layout expected in the HDF5 file (paths relative to its root):
//! * `coords_path`: initial node coordinates, f64 `[n_nodes, 3]`;
//! * `connectivity_path`: hexahedra, i64 `[n_cells, 8]`, 0-based node indices
//!   in LS-DYNA order (N1..N4 bottom face, N5..N8 top face, each face counted
//!   the same way round), which is also XDMF's/VTK's `Hexahedron` order;
//! * per frame, `<h5_group>/<field>` for each field: f64 `[n, 3]` for a
//!   3-component field (written as an XDMF `Vector`) and f64 `[n]` for a
//!   1-component field (`Scalar`), with n = n_nodes (`Center="Node"`) or
//!   n = n_cells (`Center="Cell"`).
//!
//! Deformed geometry: when a frame has a 3-component node field named
//! `displacement`, that frame's geometry is the XDMF function `$0 + $1` of the
//! initial coordinates and the displacement, so no per-frame coordinates are
//! stored; otherwise the frame uses the initial coordinates. The topology and
//! initial coordinates are referenced, not copied, by every frame.

use std::path::Path;

use super::writer::write_text_atomic;
use super::IoError;

/// One output time of the temporal collection.
#[derive(Debug, Clone, PartialEq)]
pub struct XdmfFrame {
    pub time: f64,
    /// HDF5 group holding this frame's fields, e.g. "frames/0003".
    pub h5_group: String,
    /// (field name, components: 1 or 3), one value per node.
    pub node_fields: Vec<(String, usize)>,
    /// (field name, components: 1 or 3), one value per cell.
    pub cell_fields: Vec<(String, usize)>,
}

/// The node field that, when present with 3 components, deforms the geometry.
pub const DISPLACEMENT: &str = "displacement";

/// Writes the XDMF file `path` (atomically) describing `frames` whose heavy
/// data is in `h5_file_name`, given relative to the directory of `path`.
pub fn write_xdmf(
    path: &Path,
    h5_file_name: &str,
    n_nodes: usize,
    n_cells: usize,
    coords_path: &str,
    connectivity_path: &str,
    frames: &[XdmfFrame],
) -> Result<(), IoError> {
    let mesh = Mesh { h5: h5_file_name, n_nodes, n_cells, coords: coords_path, hexes: connectivity_path };
    let xml = xdmf_text(&mesh, frames).map_err(|e| e.in_file(path))?;
    write_text_atomic(path, &xml)
}

struct Mesh<'a> {
    h5: &'a str,
    n_nodes: usize,
    n_cells: usize,
    coords: &'a str,
    hexes: &'a str,
}

#[derive(Clone, Copy)]
enum Number {
    Float,
    Int,
}

fn xdmf_text(mesh: &Mesh, frames: &[XdmfFrame]) -> Result<String, IoError> {
    if mesh.n_nodes == 0 || mesh.n_cells == 0 {
        return Err(IoError::invalid("XDMF mesh needs at least one node and one cell"));
    }
    let mut s = String::from(concat!(
        "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n",
        "<Xdmf Version=\"3.0\">\n",
        "  <Domain>\n",
        "    <Grid Name=\"frames\" GridType=\"Collection\" CollectionType=\"Temporal\">\n",
    ));
    for (i, f) in frames.iter().enumerate() {
        s.push_str(&frame_grid(mesh, i, f)?);
    }
    s.push_str("    </Grid>\n  </Domain>\n</Xdmf>\n");
    Ok(s)
}

fn frame_grid(mesh: &Mesh, index: usize, f: &XdmfFrame) -> Result<String, IoError> {
    if !f.time.is_finite() {
        return Err(IoError::invalid(format!("frame {index}: time {} is not finite", f.time)));
    }
    let group = f.h5_group.trim_matches('/');
    let mut s = format!("      <Grid Name=\"frame_{index}\" GridType=\"Uniform\">\n");
    s.push_str(&format!("        <Time Value=\"{:?}\"/>\n", f.time));
    s.push_str(&format!("        <Topology TopologyType=\"Hexahedron\" NumberOfElements=\"{}\">\n", mesh.n_cells));
    s.push_str(&data_item(mesh.h5, mesh.hexes, &[mesh.n_cells, 8], Number::Int, 10));
    s.push_str("        </Topology>\n");
    s.push_str(&geometry(mesh, group, f)?);
    for (name, nc) in &f.node_fields {
        s.push_str(&attribute(mesh.h5, group, name, *nc, "Node", mesh.n_nodes)?);
    }
    for (name, nc) in &f.cell_fields {
        s.push_str(&attribute(mesh.h5, group, name, *nc, "Cell", mesh.n_cells)?);
    }
    s.push_str("      </Grid>\n");
    Ok(s)
}

fn geometry(mesh: &Mesh, group: &str, f: &XdmfFrame) -> Result<String, IoError> {
    let dims = [mesh.n_nodes, 3];
    let coords = |indent| data_item(mesh.h5, mesh.coords, &dims, Number::Float, indent);
    let mut s = String::from("        <Geometry GeometryType=\"XYZ\">\n");
    match f.node_fields.iter().find(|(n, _)| n == DISPLACEMENT) {
        None => s.push_str(&coords(10)),
        Some((_, 3)) => {
            s.push_str(&format!(
                "          <DataItem ItemType=\"Function\" Function=\"$0 + $1\" Dimensions=\"{}\">\n",
                dims_text(&dims)
            ));
            s.push_str(&coords(12));
            s.push_str(&data_item(mesh.h5, &join(group, DISPLACEMENT), &dims, Number::Float, 12));
            s.push_str("          </DataItem>\n");
        }
        Some((_, nc)) => {
            return Err(IoError::invalid(format!("node field {DISPLACEMENT:?} has {nc} components, needs 3")))
        }
    }
    s.push_str("        </Geometry>\n");
    Ok(s)
}

fn attribute(h5: &str, group: &str, name: &str, nc: usize, center: &str, n: usize) -> Result<String, IoError> {
    let (kind, dims) = match nc {
        1 => ("Scalar", vec![n]),
        3 => ("Vector", vec![n, 3]),
        _ => return Err(IoError::invalid(format!("field {name:?} has {nc} components; 1 or 3 are supported"))),
    };
    let mut s = format!(
        "        <Attribute Name=\"{}\" AttributeType=\"{kind}\" Center=\"{center}\">\n",
        escape(name)
    );
    s.push_str(&data_item(h5, &join(group, name), &dims, Number::Float, 10));
    s.push_str("        </Attribute>\n");
    Ok(s)
}

fn data_item(h5: &str, path: &str, dims: &[usize], num: Number, indent: usize) -> String {
    let kind = match num {
        Number::Float => "Float",
        Number::Int => "Int",
    };
    format!(
        "{:indent$}<DataItem Dimensions=\"{}\" NumberType=\"{kind}\" Precision=\"8\" Format=\"HDF\">{}:/{}</DataItem>\n",
        "",
        dims_text(dims),
        escape(h5),
        escape(path.trim_start_matches('/')),
    )
}

fn dims_text(dims: &[usize]) -> String {
    dims.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(" ")
}

fn join(group: &str, name: &str) -> String {
    if group.is_empty() {
        name.to_string()
    } else {
        format!("{group}/{name}")
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;").replace('\'', "&apos;")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(time: f64, node_fields: &[(&str, usize)]) -> XdmfFrame {
        XdmfFrame {
            time,
            h5_group: "frames/0001".into(),
            node_fields: node_fields.iter().map(|(n, c)| (n.to_string(), *c)).collect(),
            cell_fields: vec![("stress_vm".into(), 1)],
        }
    }

    fn mesh() -> Mesh<'static> {
        Mesh { h5: "r&d.h5", n_nodes: 12, n_cells: 2, coords: "mesh/coordinates", hexes: "/mesh/hexahedra" }
    }

    #[test]
    fn displacement_frame_uses_function_geometry() {
        let s = xdmf_text(&mesh(), &[frame(0.5, &[("displacement", 3), ("temp", 1)])]).unwrap();
        assert!(s.contains("<Time Value=\"0.5\"/>"));
        assert!(s.contains("Function=\"$0 + $1\" Dimensions=\"12 3\""));
        assert!(s.contains("Dimensions=\"2 8\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">r&amp;d.h5:/mesh/hexahedra<"));
        assert!(s.contains(">r&amp;d.h5:/frames/0001/displacement</DataItem>"));
        assert!(s.contains("<Attribute Name=\"temp\" AttributeType=\"Scalar\" Center=\"Node\">"));
        assert!(s.contains("Dimensions=\"12\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">r&amp;d.h5:/frames/0001/temp<"));
        assert!(s.contains("<Attribute Name=\"stress_vm\" AttributeType=\"Scalar\" Center=\"Cell\">"));
    }

    #[test]
    fn frame_without_displacement_uses_initial_coordinates() {
        let s = xdmf_text(&mesh(), &[frame(0.0, &[])]).unwrap();
        assert!(!s.contains("Function"));
        assert!(s.contains(">r&amp;d.h5:/mesh/coordinates</DataItem>\n        </Geometry>"));
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(xdmf_text(&mesh(), &[frame(f64::NAN, &[])]).is_err());
        assert!(xdmf_text(&mesh(), &[frame(0.0, &[("strain", 6)])]).is_err());
        assert!(xdmf_text(&mesh(), &[frame(0.0, &[("displacement", 1)])]).is_err());
        let empty = Mesh { n_cells: 0, ..mesh() };
        assert!(xdmf_text(&empty, &[]).is_err());
    }

    #[test]
    fn write_xdmf_writes_the_file_and_names_it_on_error() {
        let dir = std::env::temp_dir().join(format!("shipice-xdmf-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("r.xdmf");
        write_xdmf(&path, "r.h5", 12, 2, "mesh/coordinates", "mesh/hexahedra", &[frame(0.0, &[])]).unwrap();
        assert!(std::fs::read_to_string(&path).unwrap().starts_with("<?xml"));
        let e = write_xdmf(&path, "r.h5", 0, 2, "c", "h", &[]).unwrap_err();
        assert!(e.to_string().starts_with(&path.display().to_string()), "{e}");
    }
}
