//! XDMF 3 light-data file for a temporal collection of hexahedral meshes whose
//! heavy data lives in one HDF5 results file, for ParaView's `Xdmf3ReaderS`
//! (checked with ParaView 5.11: hexahedra, positive volumes, deformed frames,
//! all arrays). The HDF5 name is resolved relative to the XDMF file's
//! directory; in pvpython pass the XDMF path with its directory (a bare
//! `r.xdmf` made Xdmf 3 look for `r.xdmfr.h5`).
//!
//! Layout expected in the HDF5 file (paths relative to its root):
//! * `coords_path`: initial node coordinates, f64 `[n_nodes, 3]`;
//! * `connectivity_path`: hexahedra, i64 `[n_cells, 8]`, 0-based node indices
//!   in LS-DYNA order (N1..N4 bottom face, N5..N8 top face, each face counted
//!   the same way round), which is also XDMF's/VTK's `Hexahedron` order;
//! * per frame, `<h5_group>/<field>` for each listed field: f64 `[n, 3]` for a
//!   3-component field (an XDMF `Vector`) and f64 `[n]` for a 1-component
//!   field (`Scalar`), with n = n_nodes (`Center="Node"`) or n = n_cells
//!   (`Center="Cell"`).
//!
//! Deformed geometry: a frame whose `node_fields` list
//! ([`FRAME_COORDINATES`], 3) takes its geometry from
//! `<h5_group>/coordinates`, the current node coordinates the solver stores
//! for that frame (initial coordinates plus displacement); that entry is the
//! geometry, not an attribute. Any other frame uses `coords_path`. The XDMF
//! function form (`ItemType="Function"`, `$0 + $1` of coordinates and
//! displacement) would avoid the copy, but ParaView 5.11's `Xdmf3ReaderS`
//! reads such a geometry as empty ("Skipping unrecognized array type"), so
//! it is not used. Topology and initial coordinates are referenced, not
//! copied, by every frame.

use std::path::Path;

use super::writer::write_text_atomic;
use super::IoError;

/// One output time of the temporal collection.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct XdmfFrame {
    pub time: f64,
    /// HDF5 group holding this frame's fields, e.g. "frames/0003".
    pub h5_group: String,
    /// (field name, components: 1 or 3), one value per node.
    pub node_fields: Vec<(String, usize)>,
    /// (field name, components: 1 or 3), one value per cell.
    pub cell_fields: Vec<(String, usize)>,
    /// Set when the mesh's nodes have split since the start (discrete cracks): this frame's
    /// node count; its connectivity is then `<h5_group>/hexahedra`.
    #[serde(default)]
    pub nodes: Option<usize>,
}

/// The node field that, listed with 3 components, is the frame's geometry.
pub const FRAME_COORDINATES: &str = "coordinates";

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
    let mesh = Mesh {
        h5: h5_file_name,
        n_nodes,
        n_cells,
        coords: coords_path,
        hexes: connectivity_path,
    };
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
        return Err(IoError::invalid(
            "XDMF mesh needs at least one node and one cell",
        ));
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
        return Err(IoError::invalid(format!(
            "frame {index}: time {} is not finite",
            f.time
        )));
    }
    let group = f.h5_group.trim_matches('/');
    let own_hexes = join(group, "hexahedra");
    let (n_nodes, hexes) = match f.nodes {
        Some(n) => (n, own_hexes.as_str()),
        None => (mesh.n_nodes, mesh.hexes),
    };
    let mut s = format!("      <Grid Name=\"frame_{index}\" GridType=\"Uniform\">\n");
    s.push_str(&format!("        <Time Value=\"{:?}\"/>\n", f.time));
    s.push_str(&format!(
        "        <Topology TopologyType=\"Hexahedron\" NumberOfElements=\"{}\">\n",
        mesh.n_cells
    ));
    s.push_str(&data_item(
        mesh.h5,
        hexes,
        &[mesh.n_cells, 8],
        Number::Int,
        10,
    ));
    s.push_str("        </Topology>\n");
    s.push_str(&geometry(mesh, n_nodes, group, f)?);
    for (name, nc) in f.node_fields.iter().filter(|(n, _)| n != FRAME_COORDINATES) {
        s.push_str(&attribute(mesh.h5, group, name, *nc, "Node", n_nodes)?);
    }
    for (name, nc) in &f.cell_fields {
        s.push_str(&attribute(mesh.h5, group, name, *nc, "Cell", mesh.n_cells)?);
    }
    s.push_str("      </Grid>\n");
    Ok(s)
}

fn geometry(mesh: &Mesh, n_nodes: usize, group: &str, f: &XdmfFrame) -> Result<String, IoError> {
    let path = match f.node_fields.iter().find(|(n, _)| n == FRAME_COORDINATES) {
        None => mesh.coords.to_string(),
        Some((_, 3)) => join(group, FRAME_COORDINATES),
        Some((_, nc)) => {
            return Err(IoError::invalid(format!(
                "node field {FRAME_COORDINATES:?} has {nc} components, needs 3"
            )))
        }
    };
    Ok(format!(
        "        <Geometry GeometryType=\"XYZ\">\n{}        </Geometry>\n",
        data_item(mesh.h5, &path, &[n_nodes, 3], Number::Float, 10)
    ))
}

fn attribute(
    h5: &str,
    group: &str,
    name: &str,
    nc: usize,
    center: &str,
    n: usize,
) -> Result<String, IoError> {
    let (kind, dims) = match nc {
        1 => ("Scalar", vec![n]),
        3 => ("Vector", vec![n, 3]),
        _ => {
            return Err(IoError::invalid(format!(
                "field {name:?} has {nc} components; 1 or 3 are supported"
            )))
        }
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
    dims.iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join(" ")
}

fn join(group: &str, name: &str) -> String {
    if group.is_empty() {
        name.to_string()
    } else {
        format!("{group}/{name}")
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(time: f64, node_fields: &[(&str, usize)]) -> XdmfFrame {
        XdmfFrame {
            time,
            h5_group: "frames/0001".into(),
            node_fields: node_fields
                .iter()
                .map(|(n, c)| (n.to_string(), *c))
                .collect(),
            cell_fields: vec![("stress_vm".into(), 1)],
            nodes: None,
        }
    }

    fn mesh() -> Mesh<'static> {
        Mesh {
            h5: "r&d.h5",
            n_nodes: 12,
            n_cells: 2,
            coords: "mesh/coordinates",
            hexes: "/mesh/hexahedra",
        }
    }

    #[test]
    fn frame_with_coordinates_uses_them_as_geometry() -> Result<(), Box<dyn std::error::Error>> {
        let s = xdmf_text(
            &mesh(),
            &[frame(
                0.5,
                &[("coordinates", 3), ("displacement", 3), ("temp", 1)],
            )],
        )?;
        assert!(s.contains("<Time Value=\"0.5\"/>"));
        assert!(s.contains("Dimensions=\"2 8\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">r&amp;d.h5:/mesh/hexahedra<"));
        assert!(s.contains(concat!(
            "<Geometry GeometryType=\"XYZ\">\n          <DataItem Dimensions=\"12 3\" NumberType=\"Float\" ",
            "Precision=\"8\" Format=\"HDF\">r&amp;d.h5:/frames/0001/coordinates</DataItem>\n        </Geometry>"
        )));
        assert!(!s.contains("Attribute Name=\"coordinates\""));
        assert!(s.contains(
            "<Attribute Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\">"
        ));
        assert!(s.contains("<Attribute Name=\"temp\" AttributeType=\"Scalar\" Center=\"Node\">"));
        assert!(s.contains("Dimensions=\"12\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">r&amp;d.h5:/frames/0001/temp<"));
        assert!(
            s.contains("<Attribute Name=\"stress_vm\" AttributeType=\"Scalar\" Center=\"Cell\">")
        );
        Ok(())
    }

    #[test]
    fn frame_without_coordinates_uses_initial_coordinates() -> Result<(), Box<dyn std::error::Error>> {
        let s = xdmf_text(&mesh(), &[frame(0.0, &[("displacement", 3)])])?;
        assert!(s.contains(">r&amp;d.h5:/mesh/coordinates</DataItem>\n        </Geometry>"));
        Ok(())
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(xdmf_text(&mesh(), &[frame(f64::NAN, &[])]).is_err());
        assert!(xdmf_text(&mesh(), &[frame(0.0, &[("strain", 6)])]).is_err());
        assert!(xdmf_text(&mesh(), &[frame(0.0, &[("coordinates", 1)])]).is_err());
        let empty = Mesh {
            n_cells: 0,
            ..mesh()
        };
        assert!(xdmf_text(&empty, &[]).is_err());
    }

    #[test]
    fn write_xdmf_writes_the_file_and_names_it_on_error() -> Result<(), Box<dyn std::error::Error>> {
        let dir = crate::io::test_util::Scratch::new("xdmf")?;
        let path = dir.path("r.xdmf");
        write_xdmf(
            &path,
            "r.h5",
            12,
            2,
            "mesh/coordinates",
            "mesh/hexahedra",
            &[frame(0.0, &[])],
        )?;
        assert!(std::fs::read_to_string(&path)?.starts_with("<?xml"));
        let e = write_xdmf(&path, "r.h5", 0, 2, "c", "h", &[]).unwrap_err();
        assert!(
            e.to_string().starts_with(&path.display().to_string()),
            "{e}"
        );
        Ok(())
    }
}
