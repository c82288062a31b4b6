#!/usr/bin/env python3
"""Broken ice pieces of a shipice FE run with discrete cracks, frame by frame, as a Markdown table.

A piece is a set of live bricks joined through shared nodes (after the discrete crack splits a
node, the bricks on the two sides of an opened face no longer share it; docs/fe-model.md,
"separate"). Per field frame of results.h5 the table gives the number of pieces, the plan area
of the largest one (the intact sheet, while it holds), and for the others (the broken pieces):
their count, the median and largest plan area, the median equivalent length sqrt(area), the
depth of the deepest piece's centroid, and the area-weighted median: the plan area of the
piece that holds the broken ice's median square metre (half the broken area lies in pieces at
least that large; the count median is set by the many smallest pieces). Plan area = piece volume / ice thickness (from the
case stored in results.h5); a brick's volume is 8 det J at its centre (exact for
parallelepipeds). Pieces of fewer than --min-bricks bricks (default 1: all) are left out of the
broken-piece figures but counted.

Example:
  python3 postprocess/ice_pieces.py out/s18_sep_303 --every 5
"""
import argparse
import pathlib
import sys

NATURAL = [
    [-1, 1, 1, -1, -1, 1, 1, -1],
    [-1, -1, 1, 1, -1, -1, 1, 1],
    [-1, -1, -1, -1, 1, 1, 1, 1],
]


def brick_volumes(np, x, hexes):
    """8 det J at the centre of each brick (J columns (1/8) sum_k xi_mk x_k)."""
    nat = np.array(NATURAL, dtype=float)  # 3 x 8
    pts = x[hexes]  # n x 8 x 3
    jac = 0.125 * np.einsum("mk,nki->nmi", nat, pts)  # n x 3 (m) x 3 (i)
    return 8.0 * np.linalg.det(jac)


def pieces(np, hexes, alive, n_nodes):
    """Labels of the connected groups of live bricks (shared nodes), by union-find on nodes."""
    parent = np.arange(n_nodes)

    def find(a):
        root = a
        while parent[root] != root:
            root = parent[root]
        while parent[a] != root:
            parent[a], a = root, parent[a]
        return root

    live = np.flatnonzero(alive)
    for e in live:
        r0 = find(hexes[e][0])
        for n in hexes[e][1:]:
            r = find(n)
            if r != r0:
                parent[r] = r0
    return live, np.array([find(hexes[e][0]) for e in live])


def area_weighted_median(np, areas):
    """The area of the piece holding the median square metre of the pieces `areas`."""
    a = np.sort(np.asarray(areas, dtype=float))
    cum = np.cumsum(a)
    return a[np.searchsorted(cum, 0.5 * cum[-1])]


def case(f):
    """The run's case as a dict (the TOML results.h5 stores in /case)."""
    import tomllib

    text = f["case"].attrs["toml"]
    if isinstance(text, bytes):
        text = text.decode()
    return tomllib.loads(text)


def thickness(f):
    return case(f)["ice"]["thickness"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=pathlib.Path)
    ap.add_argument("--every", type=int, default=1, help="every n-th frame (default 1)")
    ap.add_argument("--min-bricks", type=int, default=1, help="smallest piece counted as broken ice")
    args = ap.parse_args()
    if args.every < 1 or args.min_bricks < 1:
        sys.exit("--every and --min-bricks must be at least 1")
    import h5py
    import numpy as np

    path = args.run_dir / "results.h5"
    if not path.exists():
        sys.exit(f"{path}: no such file")
    with h5py.File(path, "r") as f:
        h = thickness(f)
        base_hexes = f["mesh/hexahedra"][()]
        names = sorted(f["frames"].keys())[:: args.every]
        print(
            "| time (s) | live bricks | pieces | sheet (m^2) | broken pieces | median area (m^2) | "
            "largest broken (m^2) | median sqrt(area) (m) | deepest centroid z (m) | "
            "area-weighted median (m^2) |"
        )
        print("|---|---|---|---|---|---|---|---|---|---|")
        for name in names:
            fr = f["frames"][name]
            x = fr["coordinates"][()]
            hexes = fr["hexahedra"][()] if "hexahedra" in fr else base_hexes
            alive = fr["alive"][()].astype(bool)
            live, label = pieces(np, hexes, alive, len(x))
            vol = brick_volumes(np, x, hexes[live])
            centre_z = x[hexes[live]][:, :, 2].mean(axis=1)
            groups, inverse = np.unique(label, return_inverse=True)
            count = np.bincount(inverse)
            area = np.bincount(inverse, weights=vol) / h
            zc = np.bincount(inverse, weights=vol * centre_z) / (area * h)
            sheet = int(np.argmax(area))
            broken = [g for g in range(len(groups)) if g != sheet and count[g] >= args.min_bricks]
            t = fr.attrs["time"]
            if broken:
                a = area[broken]
                print(
                    f"| {t:g} | {len(live)} | {len(groups)} | {area[sheet]:.0f} | {len(broken)} | "
                    f"{np.median(a):.2f} | {a.max():.1f} | {np.median(np.sqrt(a)):.2f} | {zc[broken].min():.2f} | "
                    f"{area_weighted_median(np, a):.2f} |"
                )
            else:
                print(f"| {t:g} | {len(live)} | {len(groups)} | {area[sheet]:.0f} | 0 | - | - | - | - | - |")


if __name__ == "__main__":
    main()
