#!/usr/bin/env python3
"""Ice resistance of a shipice FE ship run in time bins, as a Markdown table.

Reads results.h5 (/time_history/data with its `columns` attribute) from a run directory and
prints, per bin of --bin seconds, the means of the ice resistance R = -hull_force_x, of its bow
part (-hull_bow_force_x; the rest of the hull is R minus it, docs/fe-model.md "Resistance"),
of the lateral force hull_force_y and of its magnitude |hull_force_y| (a symmetric hull on
a symmetric sheet has no mean lateral force; |Fy| far above |mean Fy| says the bow is loaded
on one side at a time), of the vertical force hull_force_z, and the opened faces and split nodes of the discrete cracks
at the bin's end. Means are weighted by the time each history row stands for (the interval to
the previous row), as summary.json's window means are. With a 5 s bin the table shows how far a
run is from a steady state: fragmentation makes the force chaotic, and one window's mean is
uncertain by the scatter of the bins (validation/uikku_level_ice/README.md).

Example:
  python3 postprocess/resistance_bins.py out/uikku_303 --bin 5
"""
import argparse
import pathlib
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=pathlib.Path)
    ap.add_argument("--bin", type=float, default=5.0, help="bin length, s (default 5)")
    args = ap.parse_args()
    if not args.bin > 0.0:
        sys.exit("--bin must be positive")
    import numpy as np

    import ship_history

    col = ship_history.load(args.run_dir)
    t = col["time"]
    weight = np.diff(t, prepend=t[0])
    total = -col["hull_force_x"]
    bow = -col["hull_bow_force_x"]
    print("| bin (s) | R mean (kN) | bow (kN) | rest (kN) | Fy mean (kN) | abs(Fy) mean (kN) | Fz mean (kN) | opened faces | split nodes |")
    print("|---|---|---|---|---|---|---|---|---|")
    start = 0.0
    while start < t[-1]:
        rows = (t > start) & (t <= start + args.bin)
        w = weight[rows]
        if w.sum() > 0.0:
            mean = lambda y: np.sum(y[rows] * w) / w.sum() / 1e3
            last = np.flatnonzero(rows)[-1]
            print(
                f"| {start:g}-{min(start + args.bin, t[-1]):g} | {mean(total):.0f} | {mean(bow):.0f} | "
                f"{mean(total - bow):.0f} | {mean(col['hull_force_y']):.0f} | {mean(np.abs(col['hull_force_y'])):.0f} | "
                f"{mean(col['hull_force_z']):.0f} | "
                f"{col['opened_faces'][last]:.0f} | {col['split_nodes'][last]:.0f} |"
            )
        start += args.bin


if __name__ == "__main__":
    main()
