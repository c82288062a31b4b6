#!/usr/bin/env python3
"""Mesh check of two shipice FE ship runs of one case: the ice resistance of each in time bins,
and the change of the mean from the first run (the reference, e.g. 0.8 m elements) to the
second (e.g. 0.7 m), as seed 002 did it (0.8 -> 0.7 m, "within 5 %").

R = -hull_force_x from /time_history/data of each run's results.h5, means weighted by the time
each history row stands for (as summary.json's window means are; postprocess/resistance_bins.py
for one run). The window of the overall means is [--from, the shorter run's end]; --from
defaults to the later of the two runs' steady-window starts (summary.json
`ice_resistance_window_s`), else to half the shorter run.
summary.json gives each run's brick count and wall time for the header.

Example:
  python3 postprocess/mesh_check.py out/uikku_301_h08 out/uikku_301_h07 --bin 10
"""
import argparse
import json
import pathlib
import sys


def load(run_dir):
    import numpy as np

    import ship_history

    col = ship_history.load(run_dir)
    summary_path = run_dir / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
    t = col["time"]
    return {"t": t, "w": np.diff(t, prepend=t[0]), "r": -col["hull_force_x"], "summary": summary}


def mean(run, lo, hi):
    import numpy as np

    rows = (run["t"] > lo) & (run["t"] <= hi)
    w = run["w"][rows]
    return np.sum(run["r"][rows] * w) / w.sum() if w.sum() > 0.0 else float("nan")


def change(a, b):
    return f"{100.0 * (b - a) / a:+.1f} %" if a != 0.0 else "-"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("reference", type=pathlib.Path, help="run directory of the reference mesh")
    ap.add_argument("refined", type=pathlib.Path, help="run directory of the other mesh")
    ap.add_argument("--bin", type=float, default=10.0, help="bin length, s (default 10)")
    ap.add_argument("--from", dest="start", type=float, help="start of the window of the overall means, s")
    args = ap.parse_args()
    if not args.bin > 0.0:
        sys.exit("--bin must be positive")
    a, b = load(args.reference), load(args.refined)
    end = min(a["t"][-1], b["t"][-1])
    start = args.start
    if start is None:
        starts = [(r["summary"].get("ice_resistance_window_s") or [None])[0] for r in (a, b)]
        start = max((s for s in starts if s is not None), default=0.5 * end)
    if not start < end:
        sys.exit(f"--from {start:g} s is not before the end of the shorter run ({end:g} s)")
    for name, run in ((args.reference, a), (args.refined, b)):
        s = run["summary"]
        print(f"- {name}: {s.get('elements', '?')} bricks, {s.get('simulated_time_s', run['t'][-1]):g} s simulated, "
              f"wall {s.get('wall_time_s', float('nan')):.0f} s, status {s.get('status', '?')}")
    print()
    print("| bin (s) | R reference (kN) | R other (kN) | change |")
    print("|---|---|---|---|")
    lo = 0.0
    while lo < end:
        hi = min(lo + args.bin, end)
        ra, rb = mean(a, lo, hi), mean(b, lo, hi)
        print(f"| {lo:g}-{hi:g} | {ra / 1e3:.0f} | {rb / 1e3:.0f} | {change(ra, rb)} |")
        lo += args.bin
    ra, rb = mean(a, start, end), mean(b, start, end)
    print(f"| **{start:.4g}-{end:.4g}** | **{ra / 1e3:.0f}** | **{rb / 1e3:.0f}** | **{change(ra, rb)}** |")


if __name__ == "__main__":
    main()
