#!/usr/bin/env python3
"""Time histories of a shipice run: energies and any force columns.

Reads results.h5 (/time_history/data with its `columns` attribute) from a run directory and
draws (1) the energy balance: kinetic, internal, hourglass, eroded, contact energy and external
work, with the energy error; (2) the columns named with --force (default: every column ending
in _x/_y/_z of a reaction or a body force, magnitude-sorted, first four), with the mean over
the steady window [--from, end] as a dashed line.

Example:
  python3 postprocess/plot_time_history.py out/default --out out/default/history.png
  python3 postprocess/plot_time_history.py out/cone_h0.2 --force plate_force_z --from 0.1
"""
import argparse
import pathlib
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=pathlib.Path)
    ap.add_argument("--force", nargs="*", help="time-history columns to plot as forces")
    ap.add_argument("--from", dest="t_from", type=float, default=None, help="start of the steady window, s")
    ap.add_argument("--out", type=pathlib.Path, default=None, help="output PNG (default RUN_DIR/history.png)")
    ap.add_argument("--pdf", action="store_true", help="also write a PDF")
    args = ap.parse_args()
    import h5py
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    with h5py.File(args.run_dir / "results.h5", "r") as f:
        cols = f["time_history"].attrs["columns"]
        cols = (cols.decode() if isinstance(cols, bytes) else str(cols)).split(",")
        data = f["time_history/data"][()]
    col = {name: data[:, i] for i, name in enumerate(cols)}
    t = col["time"]
    forces = args.force
    if not forces:
        candidates = [c for c in cols if c.startswith("reaction_") or "_force_" in c or c == "ice_resistance"]
        forces = sorted(candidates, key=lambda c: -np.abs(col[c]).max())[:4]
    missing = [c for c in forces if c not in col]
    if missing:
        sys.exit(f"unknown column(s) {missing}; the file has: {', '.join(cols)}")
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for name in ("kinetic_energy", "internal_energy", "hourglass_energy", "eroded_energy", "contact_energy", "external_work"):
        if name in col:
            ax1.plot(t, col[name], label=name.replace("_", " "))
    if "energy_error" in col:
        ax1b = ax1.twinx()
        ax1b.plot(t, 100 * col["energy_error"], "k:", lw=1, label="energy error (%)")
        ax1b.set_ylabel("energy error (%)")
        ax1.set(ylabel="energy (J)", title=f"{args.run_dir.name}: energy balance")
    else:
        # Reduced mode: the ship's motions instead of the FE energy balance.
        for name in ("heave", "pitch", "surge_velocity"):
            if name in col:
                ax1.plot(t, col[name], label=name.replace("_", " "))
        ax1.set(ylabel="m, rad, m/s", title=f"{args.run_dir.name}: ship motions")
    ax1.legend(fontsize=8, loc="upper left")
    # Default window: the run's own steady window (summary.json), else the last 80 %.
    t0 = args.t_from
    summary = args.run_dir / "summary.json"
    if t0 is None and summary.exists():
        import json
        t0 = (json.loads(summary.read_text()).get("steady_window") or {}).get("start_s")
    if t0 is None:
        t0 = 0.2 * t[-1]
    window = t >= t0
    for name in forces:
        line, = ax2.plot(t, col[name], lw=0.8, label=name)
        if window.any():
            mean = col[name][window].mean()
            ax2.axhline(mean, color=line.get_color(), ls="--", lw=1)
            print(f"{name}: mean {mean:.6g}, std {col[name][window].std():.6g}, max |.| {np.abs(col[name][window]).max():.6g} over t >= {t0:g} s")
    ax2.axvline(t0, color="grey", lw=0.5)
    ax2.set(xlabel="time (s)", ylabel="force (N)", title=f"forces (dashed: mean over t >= {t0:g} s)")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    out = args.out or args.run_dir / "history.png"
    fig.savefig(out, dpi=110)
    if args.pdf:
        fig.savefig(out.with_suffix(".pdf"))
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
