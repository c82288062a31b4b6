#!/usr/bin/env python3
"""Plot a column of a shipice sweep table (sweep.csv) against a varied key, one curve per value
of another key, optionally with a quadratic fit y = a + b x + c x^2 per curve (as seed 002
Fig. 15 fits resistance against channel width ratio gamma: R = a + b gamma + c gamma^2).

Only cases with status "completed" are plotted. Without --x the first varied key of the sweep
is used and without --group the second one (from cases.csv next to sweep.csv); without --y,
ice_resistance_mean_N when the table has it. The fit coefficients are printed, one line per
curve.

Example:
  python3 postprocess/plot_sweep.py out/plate/sweep.csv --x fe.plate.push_speed \\
      --group ice.thickness --y push_force_max_N --fit --out out/plate/force.png
"""
import argparse
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DEFAULT_Y = "ice_resistance_mean_N"


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no cases in the table")
    return rows


def varied_keys(csv_path):
    """The varied keys of the sweep: the columns of cases.csv after index and dir."""
    cases = csv_path.parent / "cases.csv"
    if not cases.is_file():
        return []
    with open(cases, newline="") as f:
        header = next(csv.reader(f), [])
    return header[2:]


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table", help="sweep.csv, or the sweep's output directory")
    ap.add_argument("--x", help="column on the x axis (default: the first varied key)")
    ap.add_argument("--y", help=f"column on the y axis (default: {DEFAULT_Y} when present)")
    ap.add_argument("--group", help="one curve per value of this column (default: the second varied key; 'none' for one curve)")
    ap.add_argument("--fit", action="store_true", help="fit and draw y = a + b x + c x^2 per curve; print a, b, c")
    ap.add_argument("--out", help="PNG file (default: <table dir>/sweep_<y>_vs_<x>.png)")
    ap.add_argument("--pdf", action="store_true", help="also write a PDF next to the PNG")
    args = ap.parse_args()

    path = pathlib.Path(args.table)
    if path.is_dir():
        path = path / "sweep.csv"
    rows = read_table(path)
    columns = list(rows[0].keys())
    keys = varied_keys(path)
    x = args.x or (keys[0] if keys else None)
    y = args.y or (DEFAULT_Y if DEFAULT_Y in columns else None)
    group = args.group if args.group is not None else (keys[1] if len(keys) > 1 else "none")
    if x is None or y is None:
        numeric = [c for c in columns if number(rows[0][c]) is not None]
        sys.exit(f"{path}: give --x and --y; numeric columns: {', '.join(numeric)}")
    for name in [x, y] + ([] if group == "none" else [group]):
        if name not in columns:
            sys.exit(f"{path}: no column {name!r} (columns: {', '.join(columns)})")

    done = [r for r in rows if r.get("status") == "completed"]
    if len(done) < len(rows):
        print(f"{path}: {len(rows) - len(done)} of {len(rows)} cases not completed, left out")
    curves = {}
    for r in done:
        xv, yv = number(r[x]), number(r[y])
        if xv is not None and yv is not None:
            curves.setdefault("" if group == "none" else r[group], []).append((xv, yv))
    if not curves:
        sys.exit(f"{path}: no completed case with numeric {x} and {y}")

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label, points in sorted(curves.items(), key=lambda kv: (number(kv[0]) is None, number(kv[0]) or 0, kv[0])):
        pts = np.array(sorted(points))
        name = f"{group} = {label}" if label else y
        line = ax.plot(pts[:, 0], pts[:, 1], "o", label=name)[0]
        if args.fit:
            if len(np.unique(pts[:, 0])) < 3:
                print(f"{name}: fewer than 3 distinct {x} values, no quadratic fit")
                continue
            c, b, a = np.polyfit(pts[:, 0], pts[:, 1], 2)
            print(f"{name}: {y} = a + b x + c x^2 with x = {x}: a = {a:.6g}, b = {b:.6g}, c = {c:.6g}")
            xs = np.linspace(pts[:, 0].min(), pts[:, 0].max(), 100)
            ax.plot(xs, a + b * xs + c * xs**2, "-", color=line.get_color())
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title(f"{y} vs {x}" + (" (quadratic fit)" if args.fit else ""))
    fig.tight_layout()
    out = pathlib.Path(args.out) if args.out else path.parent / f"sweep_{y}_vs_{x}.png"
    fig.savefig(out, dpi=150)
    print(f"wrote {out}")
    if args.pdf:
        fig.savefig(out.with_suffix(".pdf"))
        print(f"wrote {out.with_suffix('.pdf')}")


if __name__ == "__main__":
    main()
