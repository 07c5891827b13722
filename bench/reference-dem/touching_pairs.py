#!/usr/bin/env python3
"""How many of a pile's listed pairs touch, and how many blocks of the pair loop hold one.

    python3 bench/reference-dem/touching_pairs.py PILE.data [--skin 0.3] [--block 8]
                                                  [--floor-discs 80]

PILE.data: a LAMMPS data file as `sandpile-dem --write-lammps-data` writes it (atom style
sphere: id, type, diameter, density, x, y, z). The pairs are those the reference DEM lists: the
discs closer than r_i + r_j + skin, floor disc pairs left out (the first FLOOR_DISCS ids). A
pair touches when its centres are closer than r_i + r_j. The blocks are BLOCK consecutive pairs
in (i, j) order; the DEM's list keeps the pairs of each i together, in its own order of j, so
its blocks can differ a little. Prints the counts and the fractions: the contact law and the
accumulation run over every pair of a block that holds a touching one.
"""

import argparse
import sys

import numpy as np


def read_discs(path):
    """(diameter, x, y) of the Atoms section, ordered by id."""
    rows, atoms = [], False
    with open(path) as f:
        for line in f:
            s = line.split("#")[0].strip()
            if line.startswith("Atoms"):
                atoms = True
                continue
            if atoms and s and s[0].isalpha():
                break
            if atoms and s:
                p = s.split()
                rows.append((int(p[0]), float(p[2]), float(p[4]), float(p[5])))
    if not rows:
        sys.exit(f"touching_pairs: {path}: no Atoms section")
    rows.sort()
    a = np.array([r[1:] for r in rows])
    return a[:, 0], a[:, 1], a[:, 2]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("data")
    ap.add_argument("--skin", type=float, default=0.3)
    ap.add_argument("--block", type=int, default=8)
    ap.add_argument("--floor-discs", type=int, default=80)
    a = ap.parse_args(argv[1:])
    d, x, y = read_discs(a.data)
    r = d / 2
    i, j = np.triu_indices(len(x), 1)
    keep = ~((i < a.floor_discs) & (j < a.floor_discs))
    i, j = i[keep], j[keep]
    dist = np.hypot(x[i] - x[j], y[i] - y[j])
    listed = dist < r[i] + r[j] + a.skin
    touch = (dist < r[i] + r[j])[listed]
    n = len(touch)
    nb = (n + a.block - 1) // a.block
    live = np.array([touch[b * a.block:(b + 1) * a.block].any() for b in range(nb)])
    print(f"{len(x)} discs, {n} listed pairs (skin {a.skin:g}), {int(touch.sum())} touching "
          f"({touch.mean():.3f}); blocks of {a.block}: {nb}, {int(live.sum())} with a touching "
          f"pair ({live.mean():.3f}); pairs evaluated {min(n, int(live.sum()) * a.block)} "
          f"against {int(touch.sum())} touching")


if __name__ == "__main__":
    main(sys.argv)
