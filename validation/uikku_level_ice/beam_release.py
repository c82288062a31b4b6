#!/usr/bin/env python3
"""Release of a broken floating beam: does one break overload the ice next to it?

The reference for what the FE mode's discrete crack does after a face opens
(tests/floating_strip_edge_breaking.rs; README.md here, session 24). An Euler-Bernoulli beam on
the buoyancy foundation k = rho_w g (Hetenyi 1946, semi-infinite beam with an end load: the
moment peaks at x_m = 1.1107 l at M_f = 0.4559 q l, l = (D / k)^(1/4)) is loaded statically by
a line load q at its edge and then cut at the moment peak. The moment carried across the cut is
released over `release_time` (0: at once, as an opened face of the FE mode releases it within
one step). What is printed is the largest moment of either sign that the edge piece and the
remaining beam reach afterwards, as a multiple of M_f: where it exceeds 1 the ice there breaks
too, and a break sets off the next.

Optionally the water under the beam has inertia (`--depth H`): potential flow in a basin of
depth H with walls at the beam's ends, so that a cosine mode of wavenumber k_n carries the added
mass rho_w coth(k_n H) / k_n per area (the uniform mode, which a closed basin does not allow, is
held by a large mass). The buoyancy foundation of the FE mode has none (docs/fe-model.md, Water).

Discretisation: Hermite beam elements (consistent mass, the Winkler foundation consistent),
Newmark average acceleration, mass damping 2 omega0 as the FE test. The moment is taken at
element mid-points. Parameters of tests/floating_strip_edge_breaking.rs: h = 1 m, l = 8 h,
rho_i 910, rho_w 1000, a strip 6 l long with free ends.

    python3 beam_release.py                 # the table of session 24
    python3 beam_release.py --check         # quick assertions (CI)
"""
import argparse
import sys

import numpy as np

RHO_W, RHO_I, G, H, L_OVER_H = 1000.0, 910.0, 9.81, 1.0, 8.0


class Beam:
    def __init__(self, dx, length=6 * L_OVER_H * H):
        self.k = RHO_W * G
        self.l = L_OVER_H * H
        self.D = self.k * self.l ** 4
        self.m = RHO_I * H
        self.n = int(round(length / dx))
        self.le = length / self.n
        self.length = length
        le, D, k, m = self.le, self.D, self.k, self.m
        self.ke = D / le ** 3 * np.array([[12, 6 * le, -12, 6 * le], [6 * le, 4 * le ** 2, -6 * le, 2 * le ** 2],
                                          [-12, -6 * le, 12, -6 * le], [6 * le, 2 * le ** 2, -6 * le, 4 * le ** 2]])
        self.me = le / 420 * np.array([[156, 22 * le, 54, -13 * le], [22 * le, 4 * le ** 2, 13 * le, -3 * le ** 2],
                                       [54, 13 * le, 156, -22 * le], [-13 * le, -3 * le ** 2, -22 * le, 4 * le ** 2]])
        self.ke_f = self.ke + k * self.me

    def assemble(self, elements):
        nodes = max(max(e) for e in elements) + 1
        K = np.zeros((2 * nodes, 2 * nodes))
        M = np.zeros((2 * nodes, 2 * nodes))
        B = np.zeros((len(elements), 2 * nodes))
        le = self.le
        # mid-point curvature of a Hermite element: (w2 - w1) 0 + (t2 - t1) / le
        for e, (a, b) in enumerate(elements):
            idx = [2 * a, 2 * a + 1, 2 * b, 2 * b + 1]
            K[np.ix_(idx, idx)] += self.ke_f
            M[np.ix_(idx, idx)] += self.m * self.me
            B[e, 2 * a + 1] += self.D / le   # M = -D w'' with w'' = (t2 - t1) / le at mid-element
            B[e, 2 * b + 1] -= self.D / le
        return nodes, K, M, B


def released_peaks(dx, duration, depth, release_time, dt=None):
    beam = Beam(dx)
    n, le = beam.n, beam.le
    intact = [(e, e + 1) for e in range(n)]
    nodes, K, M, B = beam.assemble(intact)
    load = np.zeros(2 * nodes)
    load[0] = -1.0  # q = 1 N/m down at the edge; moments scale with q
    u0 = np.linalg.solve(K, load)
    moment0 = B @ u0
    centres = (np.arange(n) + 0.5) * le
    peak = int(np.argmax(np.abs(moment0)))
    m_f = moment0[peak]
    x_m = np.pi / 4 * np.sqrt(2) * beam.l
    # cut at the element end nearest the peak station
    cut = int(round(x_m / le))
    broken = [(a, b) if e < cut else ((nodes if a == cut else a), b) for e, (a, b) in enumerate(intact)]
    nc, Kc, Mc, Bc = beam.assemble(broken)
    u = np.zeros(2 * nc)
    u[:2 * nodes] = u0
    u[2 * nodes:2 * nodes + 2] = u0[2 * cut:2 * cut + 2]
    if depth > 0:
        x_node = np.zeros(nc)
        share = np.zeros(nc)
        for e, (a, b) in enumerate(broken):
            x_node[a], x_node[b] = e * le, (e + 1) * le
            share[a] += 0.5 * le
            share[b] += 0.5 * le
        modes = np.arange(nc + 1)
        kn = modes * np.pi / beam.length
        safe = np.where(kn > 0, kn, 1.0)
        added = np.where(kn > 0, RHO_W / np.tanh(safe * depth) / safe, 1e3 * RHO_W * depth)
        weight = np.where(modes == 0, 1.0, 2.0) / beam.length
        phi = np.cos(np.outer(x_node, kn)) * share[:, None]
        w = 2 * np.arange(nc)
        Mc[np.ix_(w, w)] += phi @ np.diag(added * weight) @ phi.T
    C = 2 * np.sqrt(beam.k / beam.m) * Mc
    external = np.zeros(2 * nc)
    external[0] = -1.0
    # the end forces the intact beam passed across the cut, applied to the two new ends and
    # ramped to zero over the release time
    f_piece = (beam.ke_f @ u0[2 * (cut - 1):2 * (cut - 1) + 4])[2:]
    f_rest = (beam.ke_f @ u0[2 * cut:2 * cut + 4])[:2]
    hold = np.zeros(2 * nc)
    hold[2 * cut:2 * cut + 2] = f_piece
    hold[2 * nodes:2 * nodes + 2] = f_rest

    def held(t):
        return max(0.0, 1.0 - t / release_time) if release_time > 0 else 0.0

    dt = dt or (2e-5 if depth == 0 else 5e-5)
    v = np.zeros_like(u)
    a = np.linalg.solve(Mc, external + held(0.0) * hold - Kc @ u - C @ v)
    solve = np.linalg.inv(Kc + 4 / dt ** 2 * Mc + 2 / dt * C)
    sign = np.sign(m_f) / abs(m_f)
    piece = np.arange(n) < cut
    best = {}
    t = 0.0
    while t < duration:
        rhs = external + held(t + dt) * hold + Mc @ (4 / dt ** 2 * u + 4 / dt * v + a) + C @ (2 / dt * u + v)
        un = solve @ rhs
        vn = 2 / dt * (un - u) - v
        an = 4 / dt ** 2 * (un - u) - 4 / dt * v - a
        u, v, a = un, vn, an
        t += dt
        m = (Bc @ u) * sign
        for part, sel in (("edge piece", piece), ("remaining beam", ~piece)):
            for kind, values in (("same sign", m[sel]), ("opposite sign", -m[sel])):
                j = int(np.argmax(values))
                if (part, kind) not in best or values[j] > best[(part, kind)][0]:
                    best[(part, kind)] = (values[j], centres[sel][j], t)
    hetenyi = 0.4559 * beam.l
    return {"m_f_per_q": abs(m_f), "hetenyi_per_q": hetenyi, "peak_x": centres[peak], "x_m": x_m, "cut_x": cut * le, "peaks": best}


def report(dx, duration, depth, release_time):
    r = released_peaks(dx, duration, depth, release_time)
    water = f"water inertia, depth {depth:g} m" if depth > 0 else "no water inertia"
    print(f"| {release_time * 1e3:g} ms | {water} | " + " | ".join(
        f"{r['peaks'][(p, s)][0]:.2f} (x {r['peaks'][(p, s)][1]:.1f} m, {r['peaks'][(p, s)][2] * 1e3:.0f} ms)"
        for p in ("edge piece", "remaining beam") for s in ("same sign", "opposite sign")) + " |")
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dx", type=float, default=0.2, help="element length (m)")
    ap.add_argument("--duration", type=float, default=0.4, help="time after the cut (s)")
    ap.add_argument("--check", action="store_true", help="quick assertions (coarse, short)")
    args = ap.parse_args()
    if args.check:
        r0 = released_peaks(0.4, 0.1, 0.0, 0.0)
        rel = abs(r0["m_f_per_q"] / r0["hetenyi_per_q"] - 1)
        print(f"static peak {r0['m_f_per_q']:.4f} q m against Hetenyi's {r0['hetenyi_per_q']:.4f} ({rel:.2e}), at x = {r0['peak_x']:.2f} m (x_m {r0['x_m']:.3f})")
        assert rel < 2e-3, "the static moment peak is not Hetenyi's"
        assert abs(r0["peak_x"] - r0["x_m"]) <= 0.4, "the peak is not at x_m"
        fast = max(v[0] for v in r0["peaks"].values())
        slow = max(v[0] for v in released_peaks(0.4, 0.1, 0.0, 0.05)["peaks"].values())
        print(f"largest moment after the cut: {fast:.3f} M_f released at once, {slow:.3f} M_f over 50 ms")
        assert fast > 1.2, "an instant release no longer overloads the beam"
        assert slow <= 1.0 + 1e-6, "a slow release overloads the beam"
        return 0
    print(f"Euler-Bernoulli floating strip (l = {L_OVER_H:g} h), cut at the moment peak; dx = {args.dx} m, {args.duration} s after the cut.")
    print("Largest moment after the cut / M_f (where, when):\n")
    print("| release over | water | edge piece, same sign | edge piece, opposite | remaining beam, same sign | remaining beam, opposite |")
    print("|---|---|---|---|---|---|")
    for release_time, depth in ((0.0, 0.0), (0.0, 10.0), (0.0, 50.0), (0.002, 0.0), (0.01, 0.0), (0.05, 0.0)):
        report(args.dx, args.duration, depth, release_time)
    return 0


if __name__ == "__main__":
    sys.exit(main())
