#!/usr/bin/env python3
"""Check an XDMF 3 file written by shipice against the HDF5 file it references.

Checks that the XML parses, that it is a temporal collection of uniform
hexahedral grids with strictly increasing times, that every HDF DataItem names
an existing dataset whose shape and number type match the declared
Dimensions/NumberType/Precision, that Function items combine items of their
own dimensions, that attribute sizes match their Center (Node or Cell), and
that the connectivity indexes existing nodes. Exits 0 when all holds, 1 with a
list of the problems otherwise, 2 when a file cannot be read.
"""

import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET

NUMBER_KINDS = {"Float": "f", "Int": "i", "UInt": "u", "UChar": "u", "Char": "i"}


class Checker:
    def __init__(self, h5py, base_dir):
        self.h5py = h5py
        self.base_dir = base_dir
        self.files = {}
        self.problems = []
        self.hdf_items = 0

    def close(self):
        for f in self.files.values():
            f.close()

    def problem(self, where, text):
        self.problems.append(f"{where}: {text}")

    def dataset(self, ref, where):
        """The h5py dataset named by 'file.h5:/path', or None (with a problem)."""
        name, sep, path = ref.strip().partition(":/")
        if not sep:
            self.problem(where, f"HDF reference {ref!r} is not 'FILE:/PATH'")
            return None
        fname = os.path.join(self.base_dir, name)
        if fname not in self.files:
            self.files[fname] = self.h5py.File(fname, "r")
        obj = self.files[fname].get(path)
        if not isinstance(obj, self.h5py.Dataset):
            self.problem(where, f"{name}:/{path} is not a dataset in {fname}")
            return None
        return obj

    def data_item(self, item, where):
        """Declared dimensions of a DataItem (checked against its data), or None."""
        dims = [int(d) for d in item.get("Dimensions", "").split()]
        kind = item.get("ItemType", "Uniform")
        if kind == "Function":
            return self.function_item(item, dims, where)
        if item.get("Format") != "HDF":
            self.problem(where, f"DataItem format {item.get('Format')!r} is not HDF")
            return None
        self.hdf_items += 1
        ds = self.dataset(item.text or "", where)
        if ds is None:
            return None
        if list(ds.shape) != dims:
            self.problem(where, f"{ds.name}: declared Dimensions {dims}, dataset shape {list(ds.shape)}")
        want_kind = NUMBER_KINDS.get(item.get("NumberType", "Float"))
        want_size = int(item.get("Precision", "4"))
        if ds.dtype.kind != want_kind or ds.dtype.itemsize != want_size:
            self.problem(where, f"{ds.name}: declared {item.get('NumberType')}/{want_size}, dataset dtype {ds.dtype}")
        return dims

    def function_item(self, item, dims, where):
        args = [self.data_item(c, f"{where}/${i}") for i, c in enumerate(item.findall("DataItem"))]
        used = {int(i) for i in re.findall(r"\$(\d+)", item.get("Function", ""))}
        if not used or max(used) >= len(args):
            self.problem(where, f"Function {item.get('Function')!r} uses ${sorted(used)} of {len(args)} items")
        for i, a in enumerate(args):
            if a is not None and a != dims:
                self.problem(where, f"Function argument ${i} has Dimensions {a}, function declares {dims}")
        return dims

    def single_item(self, parent, where):
        items = parent.findall("DataItem")
        if len(items) != 1:
            self.problem(where, f"expected one DataItem, found {len(items)}")
            return None
        return self.data_item(items[0], where)

    def connectivity(self, topo, n_nodes, where):
        ds = self.dataset(topo.find("DataItem").text or "", where)
        if ds is not None and ds.size and n_nodes is not None:
            lo, hi = int(ds[...].min()), int(ds[...].max())
            if lo < 0 or hi >= n_nodes:
                self.problem(where, f"connectivity indices span [{lo}, {hi}], nodes are [0, {n_nodes})")

    def grid(self, grid, where):
        topo, geom = grid.find("Topology"), grid.find("Geometry")
        if topo is None or geom is None:
            self.problem(where, "missing Topology or Geometry")
            return
        if topo.get("TopologyType") != "Hexahedron":
            self.problem(where, f"TopologyType {topo.get('TopologyType')!r} is not Hexahedron")
        tdims = self.single_item(topo, f"{where}/Topology")
        n_cells = int(topo.get("NumberOfElements", "-1"))
        if tdims is not None and tdims != [n_cells, 8]:
            self.problem(where, f"topology Dimensions {tdims}, expected [{n_cells}, 8]")
        gdims = self.single_item(geom, f"{where}/Geometry")
        if geom.get("GeometryType") != "XYZ" or (gdims is not None and (len(gdims) != 2 or gdims[1] != 3)):
            self.problem(where, f"geometry must be XYZ with Dimensions [n, 3], got {geom.get('GeometryType')} {gdims}")
        n_nodes = gdims[0] if gdims else None
        if tdims is not None:
            self.connectivity(topo, n_nodes, f"{where}/Topology")
        for attr in grid.findall("Attribute"):
            self.attribute(attr, {"Node": n_nodes, "Cell": n_cells}, f"{where}/Attribute[{attr.get('Name')}]")

    def attribute(self, attr, sizes, where):
        dims = self.single_item(attr, where)
        center, kind = attr.get("Center"), attr.get("AttributeType", "Scalar")
        if center not in sizes:
            self.problem(where, f"Center {center!r} is not Node or Cell")
            return
        want = {"Scalar": [sizes[center]], "Vector": [sizes[center], 3]}.get(kind)
        if want is None:
            self.problem(where, f"AttributeType {kind!r} is not Scalar or Vector")
        elif dims is not None and dims != want:
            self.problem(where, f"{kind} on {center}: Dimensions {dims}, expected {want}")

    def document(self, root):
        if root.tag != "Xdmf" or not root.get("Version", "").startswith("3"):
            self.problem("/", f"root is <{root.tag} Version={root.get('Version')!r}>, expected <Xdmf Version=\"3.x\">")
        coll = root.find("Domain/Grid")
        if coll is None or coll.get("GridType") != "Collection" or coll.get("CollectionType") != "Temporal":
            self.problem("/Domain", "first Grid is not a temporal collection")
            return []
        times = []
        for i, grid in enumerate(coll.findall("Grid")):
            where = f"frame {i} ({grid.get('Name')})"
            t = grid.find("Time")
            times.append(float(t.get("Value")) if t is not None else float("nan"))
            self.grid(grid, where)
        if any(not (b > a) for a, b in zip(times, times[1:])) or any(t != t for t in times):
            self.problem("/Domain/Grid", f"times are not strictly increasing numbers: {times}")
        return times


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("xdmf", help="XDMF file; HDF references are resolved relative to its directory")
    args = ap.parse_args()
    try:
        import h5py
    except ImportError as e:
        print(f"error: {e}; install with: pip install h5py numpy", file=sys.stderr)
        return 2
    checker = Checker(h5py, os.path.dirname(os.path.abspath(args.xdmf)))
    try:
        times = checker.document(ET.parse(args.xdmf).getroot())
    except (OSError, ET.ParseError, ValueError) as e:
        print(f"error: {args.xdmf}: {e}", file=sys.stderr)
        return 2
    finally:
        checker.close()
    if checker.problems or not times:
        print(f"MISMATCH: {args.xdmf} ({len(checker.problems)} problems):")
        for p in checker.problems or ["no frames"]:
            print(f"  {p}")
        return 1
    print(f"OK: {args.xdmf}: {len(times)} frames, times {times}, {checker.hdf_items} HDF DataItems verified")
    return 0


if __name__ == "__main__":
    sys.exit(main())
