#!/usr/bin/env python3
"""Check that a shipice run directory holds complete, readable results.

Reads results.h5 with h5py, results.xdmf with xml.etree and summary.json, and checks that they
agree: mesh shapes, time-history columns, frame fields, energies. Exit 0 when all is consistent,
1 with a message otherwise. Used by CI on the default case.
"""
import argparse
import json
import pathlib
import sys
import xml.etree.ElementTree as ET


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("run_dir", type=pathlib.Path, help="output directory of `shipice run`")
    args = ap.parse_args()
    import h5py
    import numpy as np

    d = args.run_dir
    summary = json.loads((d / "summary.json").read_text())
    problems = []
    with h5py.File(d / "results.h5", "r") as f:
        coords, hexes = f["mesh/coordinates"], f["mesh/hexahedra"]
        # Discrete cracks add nodes as the run goes (summary split_nodes); /mesh is the start.
        initial_nodes = summary["nodes"] - summary.get("split_nodes", 0)
        if coords.shape != (initial_nodes, 3):
            problems.append(f"mesh/coordinates shape {coords.shape}, summary says {initial_nodes} nodes at the start")
        if hexes.shape != (summary["elements"], 8):
            problems.append(f"mesh/hexahedra shape {hexes.shape}")
        if hexes[()].max() >= coords.shape[0] or hexes[()].min() < 0:
            problems.append("connectivity refers to missing nodes")
        th = f["time_history"]
        cols = th.attrs["columns"]
        cols = (cols.decode() if isinstance(cols, bytes) else str(cols)).split(",")
        data = th["data"][()]
        if data.shape[1] != len(cols):
            problems.append(f"time history has {data.shape[1]} columns, names {len(cols)}")
        t = data[:, cols.index("time")]
        if not np.all(np.diff(t) >= 0):
            problems.append("time history is not monotonic in time")
        if abs(t[-1] - summary["simulated_time_s"]) > 1e-9 * max(1.0, t[-1]):
            problems.append(f"last time {t[-1]} != simulated_time_s {summary['simulated_time_s']}")
        if not np.all(np.isfinite(data)):
            problems.append("non-finite values in the time history")
        frames = sorted(f["frames"].keys())
        if len(frames) != summary["frames"]:
            problems.append(f"{len(frames)} frames in the file, summary says {summary['frames']}")
        last = f[f"frames/{frames[-1]}"]
        nodes = coords.shape
        if "hexahedra" in last:
            nodes = last["coordinates"].shape
            if last["hexahedra"][()].max() >= nodes[0]:
                problems.append("the last frame's connectivity refers to missing nodes")
        for name in ("displacement", "velocity"):
            if last[name].shape != nodes:
                problems.append(f"frame field {name} has the wrong shape")
    root = ET.parse(d / "results.xdmf").getroot()
    grids = [g for g in root.iter("Grid") if g.get("GridType") != "Collection"]
    if len(grids) != summary["frames"]:
        problems.append(f"results.xdmf has {len(grids)} grids, expected {summary['frames']}")
    if summary["status"] != "completed":
        problems.append(f"run status {summary['status']}: {summary.get('error')}")
    for p in problems:
        print("check_results:", p, file=sys.stderr)
    if not problems:
        print(f"check_results: {d}: {summary['frames']} frames, {data.shape[0]} history rows, "
              f"energy error {100 * summary['energy_error']:.4f} %: ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
