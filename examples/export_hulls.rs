//! Writes the parametric hulls of the two model ships, with their provenance:
//!   meshes/uikku.stl, meshes/uikku.toml, meshes/tor_viking_ii.stl, meshes/tor_viking_ii.toml
//! Run from the repository root: `cargo run --release --example export_hulls [OUT_DIR]`
//! (default OUT_DIR = meshes). The STL files are binary (single precision), in m, in the axes of
//! `shipice::hull` (x forward, y to port, z up, keel z = 0, origin at the aft perpendicular).

use std::fmt::Write as _;
use std::path::PathBuf;

use shipice::hull::{generate_with_report, hydrostatics, waterline, write_stl_binary, HullParticulars, HullResolution};

struct Ship {
    file: &'static str,
    name: &'static str,
    particulars: HullParticulars,
    published: &'static [&'static str],
    assumed: &'static [&'static str],
}

fn list(items: &[&str]) -> String {
    let mut s = String::from("[\n");
    for i in items {
        let _ = writeln!(s, "  \"{}\",", i.replace('\\', "\\\\").replace('"', "\\\""));
    }
    s + "]"
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "meshes".into()));
    std::fs::create_dir_all(&out)?;
    let resolution = HullResolution::default();
    let ships = [
        Ship {
            file: "uikku",
            name: "MT Uikku",
            particulars: HullParticulars::uikku(),
            published: &[
                "length 150 m (used as LPP = design waterline length) (seed 002 Table 1)",
                "moulded breadth 21 m (seed 002 Table 1)",
                "tested draught 9.5 m (seed 002 Table 1)",
                "bow waterline (entrance) angle 21 deg (seed 002 Table 1)",
                "bow stem angle 30 deg (seed 002 Table 1)",
                "block coefficient 0.72 (seed 002 Table 1)",
                "flat bottom without deadrise (seed 002, section 'Finite element model of the hull')",
            ],
            assumed: &[
                "ASSUMED parallel midbody fraction 0.25 (37.5 m, centred at midship): the lines are not public",
                "ASSUMED moulded depth 14.25 m (= 1.5 T, the module default); only the hull above the waterline depends on it",
                "ASSUMED hard chine (no bilge radius), vertical midbody sides, straight raked stem from keel to deck",
                "ASSUMED pointed stern with a vertical stern line at the aft perpendicular; no stern overhang, bulb or appendages",
                "ASSUMED waterline shapes of the parametric family (src/hull/parametric.rs header), exponent fitted to Cb",
            ],
        },
        Ship {
            file: "tor_viking_ii",
            name: "Tor Viking II",
            particulars: HullParticulars::tor_viking_ii(),
            published: &[
                "length overall 83.7 m (models.md 1; seeds 001, 003) - not an input: the generated LOA is shorter (no stern overhang)",
                "breadth 18.0 m (models.md 1)",
                "icebreaking draught 6.5 m (models.md 1; max 7.24 m)",
            ],
            assumed: &[
                "UNVERIFIED length between perpendiculars 75.2 m (models.md 1), used as L",
                "ASSUMED moulded depth 8.5 m",
                "ASSUMED stem angle 25 deg (not found in any source)",
                "ASSUMED entrance (waterline) half-angle 25 deg (not found in any source)",
                "ASSUMED block coefficient 0.62 (displacement not found)",
                "ASSUMED parallel midbody fraction 0.15, centred at midship",
                "ASSUMED flat bottom, hard chine, vertical midbody sides, straight raked stem, pointed stern",
            ],
        },
    ];
    for ship in &ships {
        let p = ship.particulars;
        let (surface, rep) = generate_with_report(&p, resolution)?;
        let stl = out.join(format!("{}.stl", ship.file));
        write_stl_binary(&surface, &stl)?;
        let h = hydrostatics(&surface, p.draught, 1025.0, 9.81);
        let wl = waterline(&surface, p.draught)?;
        let stem = wl.nodes[wl.stem_index()];
        let (lo, hi) = surface.bounds();
        let mut t = String::new();
        let _ = writeln!(t, "# {} parametric hull: generator inputs and provenance of {}.stl", ship.name, ship.file);
        let _ = writeln!(t, "# Written by examples/export_hulls.rs (`cargo run --release --example export_hulls`).");
        let _ =
            writeln!(t, "# Construction: src/hull/parametric.rs module header. Axes: x forward, y to port, z up, m;");
        let _ =
            writeln!(t, "# keel at z = 0, design waterline z = draught, origin at the aft perpendicular (stern line).");
        let _ = writeln!(t, "# Binary STL, single precision.\n");
        let _ = writeln!(t, "ship = \"{}\"", ship.name);
        let _ = writeln!(t, "mesh = \"{}.stl\"\n", ship.file);
        let _ = writeln!(t, "[particulars]   # shipice::hull::HullParticulars");
        let _ = writeln!(t, "length = {:?}", p.length);
        let _ = writeln!(t, "breadth = {:?}", p.breadth);
        let _ = writeln!(t, "draught = {:?}", p.draught);
        let _ = writeln!(t, "depth = {:?}", p.depth);
        let _ = writeln!(t, "stem_angle_deg = {:?}", p.stem_angle_deg);
        let _ = writeln!(t, "entrance_angle_deg = {:?}", p.entrance_angle_deg);
        let _ = writeln!(t, "block_coefficient = {:?}", p.block_coefficient);
        let _ = writeln!(t, "parallel_midbody_fraction = {:?}", p.parallel_midbody_fraction);
        let _ = writeln!(t, "flat_bottom = {}\n", p.flat_bottom);
        let _ = writeln!(t, "[resolution]    # shipice::hull::HullResolution");
        let _ = writeln!(t, "stations = {}", resolution.stations);
        let _ = writeln!(t, "points_per_section = {}\n", resolution.points_per_section);
        let _ = writeln!(t, "[provenance]");
        let _ = writeln!(t, "published = {}", list(ship.published));
        let _ = writeln!(t, "assumed = {}\n", list(ship.assumed));
        let _ = writeln!(t, "[result]        # of this mesh (sea water 1025 kg/m^3, g 9.81 m/s^2)");
        let _ = writeln!(t, "shape_exponent = {:.9}", rep.shape_exponent);
        let _ = writeln!(t, "block_coefficient_mesh = {:.9}", rep.block_coefficient);
        let _ = writeln!(t, "vertices = {}", rep.vertex_count);
        let _ = writeln!(t, "triangles = {}", rep.triangle_count);
        let _ = writeln!(t, "bounds_min_m = [{:.6}, {:.6}, {:.6}]", lo[0], lo[1], lo[2]);
        let _ = writeln!(t, "bounds_max_m = [{:.6}, {:.6}, {:.6}]", hi[0], hi[1], hi[2]);
        let _ = writeln!(t, "length_overall_m = {:.6}", rep.length_overall);
        let _ = writeln!(t, "stem_foot_x_m = {:.6}", rep.stem_foot_x);
        let _ = writeln!(t, "parallel_midbody_x_m = [{:.6}, {:.6}]", rep.aft_shoulder_x, rep.fore_shoulder_x);
        let _ = writeln!(t, "volume_m3 = {:.3}", h.volume);
        let _ = writeln!(t, "displacement_t = {:.3}", h.displacement_mass / 1000.0);
        let _ = writeln!(t, "lcb_x_m = {:.6}", h.centre_of_buoyancy[0]);
        let _ = writeln!(t, "kb_m = {:.6}", h.kb);
        let _ = writeln!(t, "waterplane_area_m2 = {:.6}", h.waterplane_area);
        let _ = writeln!(t, "lcf_x_m = {:.6}", h.centre_of_flotation[0]);
        let _ = writeln!(t, "bm_t_m = {:.6}", h.bm_t);
        let _ = writeln!(t, "bm_l_m = {:.6}", h.bm_l);
        let _ = writeln!(t, "wetted_area_m2 = {:.6}", h.wetted_area);
        let _ = writeln!(t, "stem_waterline_angle_deg = {:.6}", stem.waterline_angle_deg());
        let _ = writeln!(t, "stem_flare_angle_deg = {:.6}", stem.flare_angle_deg());
        let bow = wl.nodes[(wl.stem_index() + 1) % wl.len()];
        let _ = writeln!(
            t,
            "bow_face_flare_angle_deg = {:.6}   # psi = atan(tan(stem) / sin(entrance))",
            bow.flare_angle_deg()
        );
        let toml = out.join(format!("{}.toml", ship.file));
        std::fs::write(&toml, t)?;
        println!(
            "{}: {} ({} triangles, Cb {:.6}, n {:.4}, {:.1} t) and {}",
            ship.name,
            stl.display(),
            rep.triangle_count,
            rep.block_coefficient,
            rep.shape_exponent,
            h.displacement_mass / 1000.0,
            toml.display()
        );
    }
    Ok(())
}
