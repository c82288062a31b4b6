#!/usr/bin/env python3
"""Compare an HDF5 file with an expected-content JSON file, using h5py.

Used by tests/hdf5_readback_h5py.rs to check that the files written by
shipice's HDF5 back ends are read back by h5py (libhdf5 2.x in its wheel) with
exactly the expected structure and values. Exits 0 when they match, 1 with a
list of every difference when they do not, 2 when a file cannot be read.
"""

import argparse
import json
import sys

EPILOG = """\
EXPECTED.json describes one group (the root) recursively:
  {"attrs":    {NAME: ATTR, ...},
   "datasets": {NAME: {"dtype": "f8" | "i8" | "u1", "shape": [..],
                       "values": [flat, row-major], "attrs": {NAME: ATTR}}},
   "groups":   {NAME: GROUP, ...}}
ATTR is {"kind": "f64" | "i64" | "str" | "f64s", "value": ...}: f64/i64 are
scalars, str a scalar variable-length UTF-8 string, f64s a 1-D f64 array.
The file must hold exactly these members, no more. Floats must agree to a
relative 1e-12, integers exactly.
"""

TOL = 1e-12


def close(a, b):
    return a == b or abs(a - b) <= TOL * max(abs(a), abs(b))


def compare_values(got, want):
    """Index and values of the first mismatch of two flat sequences, or None."""
    for i, (g, w) in enumerate(zip(got, want)):
        ok = close(float(g), float(w)) if isinstance(w, float) else int(g) == w
        if not ok:
            return i, g, w
    return None


def check_attr(h5py, np, obj, name, spec, where):
    """Problems with attribute `name` of `obj` against `spec`."""
    kind, want = spec["kind"], spec["value"]
    aid = h5py.h5a.open(obj.id, name.encode())
    dtype, shape = aid.dtype, aid.shape
    got = obj.attrs[name]
    at = f"{where}: attribute {name!r}"
    if kind == "str":
        t = aid.get_type()
        if not (isinstance(t, h5py.h5t.TypeStringID) and t.is_variable_str() and t.get_cset() == h5py.h5t.CSET_UTF8):
            return [f"{at}: expected a variable-length UTF-8 string, got {dtype}"]
        if shape != ():
            return [f"{at}: expected a scalar string, got shape {shape}"]
        return [] if got == want else [f"{at}: expected {want!r}, got {got!r}"]
    want_kind = "i" if kind == "i64" else "f"
    want_shape = (len(want),) if kind == "f64s" else ()
    if dtype.kind != want_kind or dtype.itemsize != 8:
        return [f"{at}: expected dtype {want_kind}8, got {dtype}"]
    if shape != want_shape:
        return [f"{at}: expected shape {want_shape}, got {shape}"]
    flat_got = np.asarray(got).reshape(-1).tolist()
    flat_want = want if kind == "f64s" else [want]
    bad = compare_values(flat_got, flat_want)
    return [] if bad is None else [f"{at}: value [{bad[0]}] expected {bad[2]!r}, got {bad[1]!r}"]


def check_dataset(h5py, np, ds, spec, where):
    problems = []
    want_kind, want_size = spec["dtype"][0], int(spec["dtype"][1:])
    if ds.dtype.kind != want_kind or ds.dtype.itemsize != want_size:
        problems.append(f"{where}: expected dtype {spec['dtype']}, got {ds.dtype}")
    if list(ds.shape) != spec["shape"]:
        problems.append(f"{where}: expected shape {spec['shape']}, got {list(ds.shape)}")
    if not problems:
        got = ds[...].reshape(-1).tolist()
        if len(got) != len(spec["values"]):
            problems.append(f"{where}: expected {len(spec['values'])} values, got {len(got)}")
        elif (bad := compare_values(got, spec["values"])) is not None:
            problems.append(f"{where}: value [{bad[0]}] (flat index) expected {bad[2]!r}, got {bad[1]!r}")
    return problems + check_attrs(h5py, np, ds, spec.get("attrs", {}), where)


def check_attrs(h5py, np, obj, specs, where):
    problems = member_diff(where, "attribute", set(obj.attrs.keys()), set(specs))
    for name in sorted(set(specs) & set(obj.attrs.keys())):
        problems += check_attr(h5py, np, obj, name, specs[name], where)
    return problems


def member_diff(where, what, got, want):
    return [f"{where}: missing {what} {n!r}" for n in sorted(want - got)] + [
        f"{where}: unexpected {what} {n!r}" for n in sorted(got - want)
    ]


def check_group(h5py, np, grp, spec, where, counts):
    counts["groups"] += 1
    problems = check_attrs(h5py, np, grp, spec.get("attrs", {}), where)
    counts["attrs"] += len(spec.get("attrs", {}))
    datasets = {k for k, v in grp.items() if isinstance(v, h5py.Dataset)}
    groups = {k for k, v in grp.items() if isinstance(v, h5py.Group)}
    problems += member_diff(where, "dataset", datasets, set(spec.get("datasets", {})))
    problems += member_diff(where, "group", groups, set(spec.get("groups", {})))
    base = where.rstrip("/")
    for name, dspec in sorted(spec.get("datasets", {}).items()):
        if name in datasets:
            counts["datasets"] += 1
            counts["attrs"] += len(dspec.get("attrs", {}))
            problems += check_dataset(h5py, np, grp[name], dspec, f"{base}/{name}")
    for name, gspec in sorted(spec.get("groups", {}).items()):
        if name in groups:
            problems += check_group(h5py, np, grp[name], gspec, f"{base}/{name}", counts)
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__, epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file", help="HDF5 file to check")
    ap.add_argument("expected", help="JSON file with the expected content")
    args = ap.parse_args()
    try:
        import h5py
        import numpy as np
    except ImportError as e:
        print(f"error: {e}; install with: pip install h5py numpy", file=sys.stderr)
        return 2
    try:
        with open(args.expected, encoding="utf-8") as f:
            spec = json.load(f)
        counts = {"groups": 0, "datasets": 0, "attrs": 0}
        with h5py.File(args.file, "r") as h5:
            problems = check_group(h5py, np, h5, spec, "/", counts)
    except (OSError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if problems:
        print(f"MISMATCH: {args.file} differs from {args.expected} ({len(problems)} problems):")
        for p in problems:
            print(f"  {p}")
        return 1
    print(
        f"OK: {args.file} matches {args.expected}: {counts['groups']} groups, {counts['datasets']} datasets, "
        f"{counts['attrs']} attributes (h5py {h5py.version.version}, libhdf5 {h5py.version.hdf5_version})"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
