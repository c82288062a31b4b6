#!/usr/bin/env python3
"""Draw the ice-edge breaking pattern of a reduced-mode run (seed 003 Fig. 1b style): the ice
edge polylines at chosen output frames, the hull waterline at that time, and the broken-piece
centres coloured by time.

Reads results.h5 of `shipice run` with mode = "reduced" (layout: docs/results-layout.md).
"""
import argparse
import math
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", help="output directory of a reduced-mode run (with results.h5)")
    ap.add_argument("--frame", type=int, default=-1, help="edge frame to draw (default: the last)")
    ap.add_argument("--out", default=None, help="PNG file (default RUN_DIR/breaking_pattern.png)")
    ap.add_argument("--pdf", action="store_true", help="also write a PDF beside the PNG")
    ap.add_argument("--behind", type=float, default=1.2, help="ship lengths shown behind the stem")
    a = ap.parse_args()
    path = f"{a.run_dir}/results.h5"
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        sys.exit(f"error: cannot read {path}: {e}")
    with f:
        if f.attrs.get("mode", b"") not in ("reduced", b"reduced"):
            sys.exit(f"error: {path} is not a reduced-mode result (attribute mode)")
        frames = sorted(f["edge"].keys())
        g = f["edge"][frames[a.frame]]
        t = float(g.attrs["time"])
        sx, sy, yaw = (float(g.attrs[k]) for k in ("ship_x", "ship_y", "ship_yaw"))
        polylines = [g[k][()] for k in sorted(g.keys())]
        wl = f["hull/waterline"][()]
        br = f["breaks/data"][()]
    c, s = math.cos(yaw), math.sin(yaw)
    hull = np.column_stack([sx + c * wl[:, 0] - s * wl[:, 1], sy + s * wl[:, 0] + c * wl[:, 1]])
    hull = np.vstack([hull, hull[:1]])
    length = wl[:, 0].max() - wl[:, 0].min()
    stem = hull[:, 0].max()
    fig, ax = plt.subplots(figsize=(11, 4.5))
    for q in polylines:
        ax.plot(q[:, 0], q[:, 1], "-", color="tab:blue", lw=0.8)
    ax.fill(hull[:, 0], hull[:, 1], color="0.75", ec="k", lw=0.8, label="hull waterline")
    if len(br):
        done = br[br[:, 0] <= t]
        sc = ax.scatter(done[:, 1], done[:, 2], c=done[:, 0], s=6, cmap="viridis", label="broken pieces (centre)")
        fig.colorbar(sc, ax=ax, label="time of break (s)")
    ax.set_xlim(stem - a.behind * length, stem + 0.3 * length)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"Ice edge at t = {t:.1f} s ({len(br)} pieces broken in the run)")
    ax.legend(loc="upper left", fontsize=8)
    out = a.out or f"{a.run_dir}/breaking_pattern.png"
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    if a.pdf:
        fig.savefig(out.rsplit(".", 1)[0] + ".pdf")
    print(out)


if __name__ == "__main__":
    main()
