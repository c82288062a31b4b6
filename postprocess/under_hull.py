#!/usr/bin/env python3
"""Broken ice pushed down along the hull in an FE ship run with discrete cracks, frame by frame.

The clearing (submersion) part of the resistance comes from broken pieces turned and pushed
under the hull, where their buoyancy presses them on the bottom (Lindqvist 1989: the
submersion term; issue 5). This script tells how far the FE run has got there: per field
frame, the broken pieces (every piece but the largest, the sheet; ice_pieces.py) whose
centroid lies below the ice's floating level by more than --depth (default: 2 ice thicknesses),
in three depth bands (down to a third of the draught, to two thirds, deeper: on the bottom), their
plan area, and how far aft of the stem the deepest band reaches. For a piece on the
bottom the buoyancy left after its weight, (rho_w - rho_i) g h per square metre, times the
hull-ice friction, is the bottom friction it makes: the table gives that figure for the pieces
in the deepest band (`bottom friction`), the part of the submersion term a fully covered bottom
would add.

The stem is at hull_position_x(t) - hull_position_x(0) + fe.sheet.bow_in_ice - fe.sheet.bow_gap
(docs/fe-model.md, "Ship in ice"); the draught is ship.draught, or --draught where the case leaves it to the hull's
design draught (default 9.5 m, MT Uikku).

Example:
  python3 postprocess/under_hull.py out/uikku_303 --every 5
"""
import argparse
import pathlib
import sys

import ice_pieces

G = 9.81
UIKKU_DRAUGHT = 9.5


def history_column(f, name):
    cols = f["time_history"].attrs["columns"]
    if isinstance(cols, bytes):
        cols = cols.decode()
    names = cols.split(",")
    if name not in names:
        sys.exit(f"results.h5: no time-history column {name!r} (not a ship run?)")
    return f["time_history/data"][:, names.index(name)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=pathlib.Path)
    ap.add_argument("--every", type=int, default=1, help="every n-th frame (default 1)")
    ap.add_argument("--draught", type=float, default=UIKKU_DRAUGHT, help="design draught when the case gives none, m (default 9.5, MT Uikku)")
    ap.add_argument("--depth", type=float, default=None, help="pushed-down threshold below the floating level, m (default 2 h)")
    args = ap.parse_args()
    if args.every < 1:
        sys.exit("--every must be at least 1")
    import h5py
    import numpy as np

    path = args.run_dir / "results.h5"
    if not path.exists():
        sys.exit(f"{path}: no such file")
    with h5py.File(path, "r") as f:
        case = ice_pieces.case(f)
        ice, water = case.get("ice", {}), case.get("water", {})
        h = ice["thickness"]
        rho_i = case.get("fe", {}).get("material", {}).get("density", ice.get("density", 910.0))
        rho_w = water.get("density", 1025.0)
        level = water.get("level", 0.0)
        mu = ice.get("friction", 0.1)
        draught = case.get("ship", {}).get("draught", 0.0)
        if draught <= 0.0:  # 0: the hull's design draught
            draught = args.draught
        sheet = case.get("fe", {}).get("sheet", {})
        stem0 = sheet.get("bow_in_ice", 0.0) - sheet.get("bow_gap", 0.05)
        threshold = 2.0 * h if args.depth is None else args.depth
        if threshold <= 0.0:
            sys.exit("--depth must be positive")
        floating = level - (1.0 - rho_i / rho_w) * h + 0.5 * h  # centroid z of a floating piece
        bands = [floating - threshold, level - draught / 3.0, level - 2.0 * draught / 3.0]
        t_hist = history_column(f, "time")
        hull_x = history_column(f, "hull_position_x")
        base_hexes = f["mesh/hexahedra"][()]
        names = sorted(f["frames"].keys())[:: args.every]
        print(f"pushed down: centroid more than {threshold:.2f} m below a floating piece's ({floating:.2f} m); "
              f"bands to {bands[1]:.2f} m, to {bands[2]:.2f} m, deeper (draught {draught} m)")
        print("| time (s) | stem x (m) | broken pieces | pushed down | area (m^2) to 1/3 T | 1/3-2/3 T | "
              "deeper | deepest band aft of the stem (m) | bottom friction of the deepest band (kN) |")
        print("|---|---|---|---|---|---|---|---|---|")
        for name in names:
            fr = f["frames"][name]
            t = float(fr.attrs["time"])
            stem = float(np.interp(t, t_hist, hull_x)) - hull_x[0] + stem0
            x = fr["coordinates"][()]
            hexes = fr["hexahedra"][()] if "hexahedra" in fr else base_hexes
            alive = fr["alive"][()].astype(bool)
            live, label = ice_pieces.pieces(np, hexes, alive, len(x))
            vol = ice_pieces.brick_volumes(np, x, hexes[live])
            centres = x[hexes[live]].mean(axis=1)
            groups, inverse = np.unique(label, return_inverse=True)
            volume = np.bincount(inverse, weights=vol)
            zc = np.bincount(inverse, weights=vol * centres[:, 2]) / volume
            xc = np.bincount(inverse, weights=vol * centres[:, 0]) / volume
            area = volume / h
            broken = np.ones(len(groups), dtype=bool)
            broken[int(np.argmax(area))] = False
            down = broken & (zc < bands[0])
            shallow = down & (zc >= bands[1])
            middle = down & (zc < bands[1]) & (zc >= bands[2])
            deep = down & (zc < bands[2])
            reach = f"{stem - xc[deep].min():.1f}" if deep.any() else "-"
            friction = mu * (rho_w - rho_i) * G * h * area[deep].sum() / 1e3
            print(f"| {t:g} | {stem:.1f} | {int(broken.sum())} | {int(down.sum())} | {area[shallow].sum():.0f} | "
                  f"{area[middle].sum():.0f} | {area[deep].sum():.0f} | {reach} | {friction:.0f} |")


if __name__ == "__main__":
    main()
