#!/usr/bin/env python3
"""Where the discrete cracks of a shipice FE ship run are, as a plan map in text.

A discrete crack (`fe.material.tensile_failure = "separate"`, docs/fe-model.md) splits the nodes
where pieces meet only across opened faces: a brick on one side of a crack then holds a node
that is not its reference node (the frame's `hexahedra` differ from `mesh/hexahedra`). For one
field frame the map marks, in cells of --cell metres over the sheet's reference plan (x down the
rows from the ice edge, y across the columns from the sheet's -y side), how many bricks with
split nodes have their reference centre in the cell (1-9, # for ten or more), eroded bricks
(x, where no split brick is) and intact ice (.). Below the map it gives two measures of the
cracks that a finite sheet can make for itself: how far ahead of the ice edge the crack along
the ship's path (|y| below one core element) runs, and how many split bricks lie in the two
outermost rows of bricks beside each side of the sheet (held in x and y with the default
`fe.sheet.far_edges = "fixed"`; validation/uikku_level_ice/README.md, session 29). Only the
bricks on one side of a crack take the new nodes, so a crack between the two rows shows in
either.

Example:
  python3 postprocess/crack_map.py out/uikku_301 --time 20 --cell 2.5
"""
import argparse
import pathlib
import sys


def frame_nearest(f, time):
    """Name of the field frame whose time is nearest `time` (the last frame for None)."""
    names = sorted(f["frames"].keys())
    if time is None:
        return names[-1]
    return min(names, key=lambda n: abs(f["frames"][n].attrs["time"] - time))


def split_bricks(base, hexes):
    """Bricks that hold at least one node other than their reference nodes."""
    return (hexes != base).any(axis=1)


def cell_char(split_count, dead_count):
    if split_count > 9:
        return "#"
    if split_count > 0:
        return str(int(split_count))
    return "x" if dead_count > 0 else "."


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=pathlib.Path)
    ap.add_argument("--time", type=float, default=None, help="frame nearest this time, s (default: the last)")
    ap.add_argument("--cell", type=float, default=2.0, help="map cell, m (default 2)")
    args = ap.parse_args()
    if not args.cell > 0.0:
        sys.exit("--cell must be positive")
    import h5py
    import numpy as np

    path = args.run_dir / "results.h5"
    if not path.exists():
        sys.exit(f"{path}: no such file")
    with h5py.File(path, "r") as f:
        base = f["mesh/hexahedra"][()]
        x0 = f["frames/0000/coordinates"][()]
        name = frame_nearest(f, args.time)
        fr = f["frames"][name]
        hexes = fr["hexahedra"][()] if "hexahedra" in fr else base
        alive = fr["alive"][()].astype(bool)
        t = fr.attrs["time"]
    centre = x0[base].mean(axis=1)
    split = split_bricks(base, hexes)
    (x_lo, y_lo), (x_hi, y_hi) = x0[:, :2].min(axis=0), x0[:, :2].max(axis=0)
    xs = np.arange(x_lo, x_hi + args.cell, args.cell)
    ys = np.arange(y_lo, y_hi + args.cell, args.cell)
    s_count, _, _ = np.histogram2d(centre[split, 0], centre[split, 1], bins=[xs, ys])
    d_count, _, _ = np.histogram2d(centre[~alive, 0], centre[~alive, 1], bins=[xs, ys])
    print(f"t = {t:g} s (frame {name}): {split.sum()} bricks with split nodes, {(~alive).sum()} eroded, of {len(base)}")
    print(f"rows: x from {x_lo:g} m by {args.cell:g} m; columns: y from {y_lo:g} to {y_hi:g} m")
    for i in range(s_count.shape[0]):
        row = "".join(cell_char(s_count[i, j], d_count[i, j]) for j in range(s_count.shape[1]))
        print(f"{xs[i]:7.1f} {row}")
    # The smallest spacing of the node lines across the sheet is the core element.
    y_lines = np.unique(np.round(x0[:, 1], 6))
    core = np.diff(y_lines).min()
    on_path = split & (np.abs(centre[:, 1]) < core)
    reach = f"{centre[on_path, 0].max() - x_lo:.1f} m" if on_path.any() else "none"
    print(f"crack along the ship's path (|y| < {core:.2f} m): runs {reach} ahead of the ice edge")
    for side, edge, inner in (("-y", y_lines[0], y_lines[2]), ("+y", y_lines[-1], y_lines[-3])):
        lo, hi = sorted((edge, inner))
        rows = split & (centre[:, 1] > lo) & (centre[:, 1] < hi)
        print(f"two outermost rows beside the {side} side (y in [{lo:.2f}, {hi:.2f}] m): {rows.sum()} bricks with split nodes")


if __name__ == "__main__":
    main()
