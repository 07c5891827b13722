#!/usr/bin/env python3
"""How many of a pile's listed pairs touch, and how many blocks of the pair loop hold one.

    python3 bench/reference-dem/touching_pairs.py PILE.data [--skin 0.3] [--block 8]
                                                  [--floor-discs 80]

PILE.data: a LAMMPS data file as `sandpile-dem --write-lammps-data` writes it (atom style
sphere: id, type, diameter, density, x, y, z). The pairs are those the reference DEM lists: the
discs closer than r_i + r_j + skin, floor disc pairs left out (the first FLOOR_DISCS ids). A
pair touches when its centres are closer than r_i + r_j. The blocks are BLOCK consecutive pairs,
in two orders: (i, j), and the DEM's, where a list build puts the touching pairs first (each part
in (i, j) order, verlet_list.hpp). Prints the counts and the fractions: the contact law and the
accumulation run over every pair of a block that holds a touching one. In the DEM's order this
is the share at a build; over a run it grows as the pairs listed apart come into contact
(`sandpile-dem-passes` prints a run's mean).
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

    def live_blocks(t):
        return np.array([t[b * a.block:(b + 1) * a.block].any() for b in range(nb)])

    live = live_blocks(touch)
    live_dem = live_blocks(np.concatenate([touch[touch], touch[~touch]]))
    print(f"{len(x)} discs, {n} listed pairs (skin {a.skin:g}), {int(touch.sum())} touching "
          f"({touch.mean():.3f}); blocks of {a.block}: {nb}, with a touching pair: "
          f"{int(live.sum())} in (i, j) order ({live.mean():.3f}), {int(live_dem.sum())} in the "
          f"DEM's order, touching first ({live_dem.mean():.3f})")

if __name__ == "__main__":
    main(sys.argv)
