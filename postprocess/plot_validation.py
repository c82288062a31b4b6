#!/usr/bin/env python3
"""Plots of the validation report: reads the tables `shipice validate` writes
(validation/report/validation.json) and draws one PNG per table into --out-dir:
model vs measurement bars (Uikku level ice), resistance over gamma with quadratic fits per speed
and thickness (narrow channels, seed 002 Fig. 15 style), attained speed over thickness (Tor
Viking II) and force over penetration against ISO 19906 (cone)."""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def num(v):
    return v if isinstance(v, (int, float)) and v is not None and math.isfinite(v) else float("nan")


def columns(table):
    rows = [r for r in table["rows"] if not (isinstance(r[0], str) and r[0] == "MAE")]
    return {c: [num(r[i]) if not isinstance(r[i], str) else r[i] for r in rows] for i, c in enumerate(table["columns"])}


def level_ice(t, ax):
    c = columns(t)
    x = np.arange(len(c["test"]))
    for k, (col, lab) in enumerate((("measured (kN)", "measured"), ("reduced (kN)", "reduced"), ("FE (kN)", "FE"))):
        ax.bar(x + (k - 1) * 0.27, [num(v) for v in c[col]], 0.27, label=lab)
    ax.set_xticks(x, c["test"])
    ax.set(xlabel="Aalto test", ylabel="mean ice resistance (kN)")
    ax.legend()


def channel(t, ax):
    c = columns(t)
    groups = sorted(set(zip(c["h (m)"], c["v (m/s)"])))
    for h, v in groups:
        idx = [i for i in range(len(c["gamma"])) if c["h (m)"][i] == h and c["v (m/s)"][i] == v]
        g = np.array([c["gamma"][i] for i in idx])
        for col, style in (("reduced (kN)", "o-"), ("FE (kN)", "s--"), ("seed 002 (kN)", "k*")):
            y = np.array([num(c[col][i]) for i in idx])
            ok = np.isfinite(y)
            if not ok.any():
                continue
            order = np.argsort(g[ok])
            line, = ax.plot(g[ok][order], y[ok][order], style, ms=5, label=f"{col.split(' ')[0]} h={h} v={v}")
            if col != "seed 002 (kN)" and ok.sum() >= 3:
                a = np.polyfit(g[ok], y[ok], 2)
                gg = np.linspace(0, 1, 50)
                ax.plot(gg, np.polyval(a, gg), ":", color=line.get_color(), lw=0.8)
                print(f"{t['name']} {col} h={h} v={v}: R = {a[2]:.1f} + {a[1]:.1f} gamma + {a[0]:.1f} gamma^2 kN")
    ax.set(xlabel="channel width ratio gamma", ylabel="mean resistance (kN)")
    ax.legend(fontsize=6, ncol=2)


def tor_viking(t, ax):
    c = columns(t)
    for col in t["columns"][1:]:
        ax.plot(c["h (m)"], [num(v) for v in c[col]], "o-", label=col)
    ax.set(xlabel="ice thickness (m)", ylabel="attained speed (m/s)")
    ax.legend(fontsize=8)


def cone(t, ax):
    c = columns(t)
    ax.plot(c["penetration (m)"], c["ISO force (MN)"], "k-", label="ISO 19906 7.4 A^-0.7 MPa")
    ax.plot(c["penetration (m)"], c["FE force (MN)"], "o-", label="shipice FE")
    ax.set(xlabel="penetration (m)", ylabel="force (MN)")
    ax.legend()


DRAW = {"uikku_level_ice": level_ice, "uikku_narrow_channel": channel, "tor_viking": tor_viking, "cone_indentation": cone}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("tables", help="validation.json written by shipice validate")
    ap.add_argument("--out-dir", default=None, help="where the PNGs go (default: beside the JSON)")
    ap.add_argument("--pdf", action="store_true", help="also write PDFs")
    a = ap.parse_args()
    try:
        data = json.load(open(a.tables))
    except (OSError, ValueError) as e:
        sys.exit(f"error: cannot read {a.tables}: {e}")
    out = a.out_dir or os.path.dirname(os.path.abspath(a.tables))
    for t in data["tables"]:
        if t["name"] not in DRAW or not t["rows"]:
            continue
        fig, ax = plt.subplots(figsize=(7, 4.2))
        DRAW[t["name"]](t, ax)
        ax.set_title(t["title"], fontsize=9)
        fig.tight_layout()
        path = os.path.join(out, f"{t['name']}.png")
        fig.savefig(path, dpi=110)
        if a.pdf:
            fig.savefig(path[:-4] + ".pdf")
        plt.close(fig)
        print(path)


if __name__ == "__main__":
    main()
