#!/usr/bin/env python3
"""Pressure-area and force-penetration of cone-indentation runs against ISO 19906.

Reads the `pressure_area` arrays of one or more shipice run directories (summary.json), draws
(1) mean contact pressure vs contact area and nominal pressure vs nominal area with the ISO 19906
curve P = 7.4 A^-0.7 MPa, (2) crushing force vs penetration with the ISO force 7.4 (pi d^2)^0.3 MN,
and prints a markdown table of the force and pressure at d = 0.5, 1, 2, 3, 4 m per run.

Example:
  python3 postprocess/plot_pressure_area.py out/cone_h0.4 out/cone_h0.2 --labels 0.4 0.2 \
      --out validation/cone_indentation/pressure_area.png
"""
import argparse
import json
import math
import pathlib
import sys


def load(run_dir):
    s = json.loads((pathlib.Path(run_dir) / "summary.json").read_text())
    pa = s.get("pressure_area")
    if not pa:
        sys.exit(f"{run_dir}: summary.json has no pressure_area (not a contact run?)")
    return s, pa


def at_depth(pa, d, width=0.1):
    """Mean of the binned arrays within +-width of penetration d (None outside the run)."""
    idx = [i for i, x in enumerate(pa["penetration_m"]) if abs(x - d) <= width]
    if not idx:
        return None
    mean = lambda key: sum(pa[key][i] for i in idx) / len(idx)
    return {k: mean(k) for k in ("force_N", "area_m2", "pressure_Pa", "nominal_pressure_Pa", "iso_force_N")}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run directories with summary.json")
    ap.add_argument("--labels", nargs="*", help="legend labels (default: directory names)")
    ap.add_argument("--out", default="pressure_area.png", help="output PNG (a .pdf beside it with --pdf)")
    ap.add_argument("--pdf", action="store_true", help="also write a PDF")
    args = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = args.labels or [pathlib.Path(r).name for r in args.runs]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    a_iso = [10 ** (k / 20) for k in range(-40, 41)]
    ax1.loglog(a_iso, [7.4 * a ** -0.7 for a in a_iso], "k-", lw=2, label="ISO 19906: 7.4 A$^{-0.7}$")
    print("| run | d (m) | F (MN) | F_ISO (MN) | A_c (m²) | F/A_c (MPa) | F/(π d²) (MPa) | P_ISO (MPa) |")
    print("|---|---|---|---|---|---|---|---|")
    for run, label in zip(args.runs, labels):
        s, pa = load(run)
        d = pa["penetration_m"]
        ax1.loglog([a for a in pa["area_m2"] if a > 0], [p / 1e6 for p, a in zip(pa["pressure_Pa"], pa["area_m2"]) if a > 0],
                   ".", ms=3, label=f"h = {label} m: F / contact area")
        ax1.loglog(pa["nominal_area_m2"][1:], [p / 1e6 for p in pa["nominal_pressure_Pa"][1:]], "--", lw=1,
                   label=f"h = {label} m: F / (π d²)")
        ax2.plot(d, [f / 1e6 for f in pa["force_N"]], lw=1, label=f"h = {label} m")
        for depth in (0.5, 1.0, 2.0, 3.0, 4.0):
            v = at_depth(pa, depth)
            if v is None:
                continue
            iso_p = 7.4 * (math.pi * depth ** 2) ** -0.7
            print(f"| {label} | {depth:.1f} | {v['force_N'] / 1e6:.1f} | {v['iso_force_N'] / 1e6:.1f} | {v['area_m2']:.2f} | "
                  f"{v['pressure_Pa'] / 1e6:.2f} | {v['nominal_pressure_Pa'] / 1e6:.2f} | {iso_p:.2f} |")
    dd = [k / 50 for k in range(1, 201)]
    ax2.plot(dd, [7.4 * (math.pi * x * x) ** 0.3 for x in dd], "k-", lw=2, label="ISO: 7.4 (π d²)$^{0.3}$ MN")
    ax1.set(xlabel="area (m²)", ylabel="pressure (MPa)", title="Pressure-area")
    ax2.set(xlabel="penetration d (m)", ylabel="crushing force (MN)", title="Force-penetration")
    for ax in (ax1, ax2):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    out = pathlib.Path(args.out)
    fig.savefig(out, dpi=120)
    if args.pdf:
        fig.savefig(out.with_suffix(".pdf"))
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
