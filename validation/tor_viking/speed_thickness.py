#!/usr/bin/env python3
"""Speed-thickness curve of Tor Viking II (reduced mode, net thrust), static and dynamic
bending side by side (seed 003 compares the two), with the attained speed the Lindqvist (1989)
and Riska et al. (1997) resistances give for the same net thrust. Writes speed_thickness.csv
and speed_thickness.png beside this file.

Usage: python3 validation/tor_viking/speed_thickness.py [--shipice target/release/shipice]
"""
import argparse
import csv
import json
import os
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
THICKNESS = [0.2, 0.4, 0.6, 0.8, 1.0, 1.2]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shipice", default="target/release/shipice")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for h in THICKNESS:
            row = {"h_m": h}
            for bending in ("static", "dynamic"):
                out = os.path.join(tmp, f"{h}_{bending}")
                subprocess.run([a.shipice, "run", os.path.join(HERE, "tor_viking.toml"), "--set", f"ice.thickness={h}",
                                "--set", f"reduced.bending={bending}", "--out", out, "--quiet"], check=True, stdout=subprocess.DEVNULL)
                s = json.load(open(os.path.join(out, "summary.json")))
                row[f"speed_{bending}_m_s"] = s["attained_speed_m_s"]
                row[f"resistance_{bending}_kN"] = (s["ice_resistance_mean_N"] or float("nan")) / 1e3
                row["lindqvist_speed_m_s"] = s["empirical"]["lindqvist_attained_speed_m_s"]
                row["riska_speed_m_s"] = s["empirical"]["riska_attained_speed_m_s"]
            rows.append(row)
            print(row, flush=True)
    with open(os.path.join(HERE, "speed_thickness.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for b in ("static", "dynamic"):
        ax.plot([r["h_m"] for r in rows], [r[f"speed_{b}_m_s"] for r in rows], "o-", label=f"shipice reduced, {b} bending")
    for k, lab in (("lindqvist_speed_m_s", "Lindqvist (1989)"), ("riska_speed_m_s", "Riska et al. (1997)")):
        ax.plot([r["h_m"] for r in rows], [r[k] if r[k] is not None else float("nan") for r in rows], "--", label=lab)
    ax.set(xlabel="ice thickness (m)", ylabel="attained speed (m/s)", title="Tor Viking II, net thrust (T_B 2 MN, v_ow 8.23 m/s)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "speed_thickness.png"), dpi=120)


if __name__ == "__main__":
    main()
