#!/usr/bin/env python3
"""Small, committed figure data of one analysed run.

    figure_data.py ANALYSIS_H5 TOP_SERIES OUT_DIR

Reads what `sandpile-analyze all` wrote (analysis.h5) and the run's top series, and writes
to OUT_DIR the tab-separated tables the report's figures are drawn from, so that the report
can be rebuilt from results/ alone (the raw series are too large for git):

  spectrum_x_top.tsv       f, S(f) of x_top, every frequency (N/2 rows)
  spectrum_K_l.tsv, spectrum_K_r.tsv, spectrum_K.tsv, spectrum_K_filtered.tsv
                           f, S(f) averaged over logarithmic frequency bins (BINS per
                           decade; the lowest frequencies, one per bin, are kept as they are)
  waiting_times.tsv        tau' bin centre, lower, upper, count, density p(tau')
  conditional.tsv          x_top bin centre, count, P(K = -1 | x_top), its standard error
  xtop_excerpt.tsv         time, x_top over the first FED discs fed after the transient
                           (at most MAX_ROWS rows, evenly strided), for Fig. 2
  observables.json         mean and SD of x_top, y_top and n_pile over the recorded run,
                           their means over each tenth of the record (stationarity), the
                           number of samples, and the fraction of consecutive samples whose
                           x_top differ by more than 2 diameters

Every file is written under a temporary name and renamed when complete.
"""

import json
import math
import os
import sys

import h5py
import numpy as np

BINS = 50
FED = 500
MAX_ROWS = 4000


def write_tsv(path, header, columns):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("# " + " ".join(header) + "\n")
        for row in zip(*columns):
            f.write("\t".join(f"{v:.10g}" for v in row) + "\n")
    os.replace(tmp, path)


def log_binned(f, s, per_decade):
    """Mean of S over bins of equal width in log10(f); bins holding one frequency keep it."""
    keep = f > 0
    f, s = f[keep], s[keep]
    edges = np.floor(np.log10(f) * per_decade).astype(np.int64)
    out_f, out_s = [], []
    start = 0
    for i in range(1, len(f) + 1):
        if i == len(f) or edges[i] != edges[start]:
            out_f.append(math.exp(np.mean(np.log(f[start:i]))))
            out_s.append(float(np.mean(s[start:i])))
            start = i
    return np.array(out_f), np.array(out_s)


def read_top(path):
    """The columns (by name) and parameters of a top series, text or HDF5 (an archive)."""
    if path.endswith((".h5", ".hdf5")):
        with h5py.File(path, "r") as h5:
            params = {k: (v.decode() if isinstance(v, bytes) else str(v))
                      for k, v in h5.attrs.items() if k != "columns"}
            names = h5.attrs["columns"]
            names = (names.decode() if isinstance(names, bytes) else str(names)).split()
            return {n: h5[n][()].astype(float) for n in names}, params
    names, rows, params = None, [], {}
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                body = line[1:].strip()
                if ": " in body:
                    k, v = body.split(": ", 1)
                    params[k] = v
                else:
                    names = body.split()
                continue
            if line.strip():
                rows.append(line.split())
    if names is None:
        raise SystemExit(f"{path}: no column-name line")
    data = np.array(rows, dtype=float)
    return {n: data[:, k] for k, n in enumerate(names)}, params


def main(argv):
    if len(argv) != 4:
        raise SystemExit(__doc__)
    h5_path, top_path, out = argv[1:]
    os.makedirs(out, exist_ok=True)
    with h5py.File(h5_path, "r") as h5:
        sp = h5["spectrum"]
        x = sp["x_top"]
        write_tsv(os.path.join(out, "spectrum_x_top.tsv"), ["f", "S"],
                  [x["frequency"][1:], x["power"][1:]])
        for name in ("K_l", "K_r", "K", "K_filtered"):
            if name not in sp:
                continue
            f, s = log_binned(sp[name]["frequency"][()], sp[name]["power"][()], BINS)
            write_tsv(os.path.join(out, f"spectrum_{name}.tsv"), ["f", "S"], [f, s])
        if "switching" in h5 and "density" in h5["switching"]:
            d = h5["switching"]["density"]
            write_tsv(os.path.join(out, "waiting_times.tsv"),
                      ["tau", "tau_lower", "tau_upper", "count", "density"],
                      [d["bin_centre"][()], d["bin_lower"][()], d["bin_upper"][()],
                       d["count"][()], d["density"][()]])
        if "conditional" in h5:
            c = h5["conditional"]["bins"]
            write_tsv(os.path.join(out, "conditional.tsv"), ["x_top", "count", "P", "stderr"],
                      [c["x_top"][()], c["count"][()], c["P"][()], c["stderr"][()]])
    cols, params = read_top(top_path)
    t, xt = cols["time"], cols["x_top"]
    T = float(params.get("T", "nan"))
    if math.isfinite(T) and T > 0:
        keep = t < t[0] + FED * T
        t, xt = t[keep], xt[keep]
    obs = {"samples": int(len(cols["time"]))}
    for name in ("x_top", "y_top", "n_pile"):
        if name in cols:
            obs[name] = {"mean": float(np.mean(cols[name])), "sd": float(np.std(cols[name]))}
    # stationarity: the means of y_top and n_pile over each tenth of the record
    for name in ("y_top", "n_pile"):
        if name in cols:
            obs[name]["tenths"] = [float(np.mean(c)) for c in np.array_split(cols[name], 10)]
    # how often the top jumps by more than two diameters between samples (the highest disc
    # moves to another place of the summit)
    dx = np.abs(np.diff(cols["x_top"]))
    obs["x_top_jump_fraction"] = float(np.mean(dx > 2.0)) if len(dx) else None
    tmp = os.path.join(out, "observables.json.tmp")
    with open(tmp, "w") as f:
        json.dump(obs, f, indent=1)
        f.write("\n")
    os.replace(tmp, os.path.join(out, "observables.json"))
    stride = max(1, math.ceil(len(t) / MAX_ROWS))
    write_tsv(os.path.join(out, "xtop_excerpt.tsv"), ["time", "x_top"],
              [t[::stride], xt[::stride]])
    print(f"figure_data: wrote {out}/*.tsv")


if __name__ == "__main__":
    main(sys.argv)
