#!/usr/bin/python3
"""analysis.h5 is readable by h5py, and what it holds agrees with an independent
computation: numpy's FFT of the same series (eqs. Sm and S of the paper) and the
JSON summary written by the same run.

usage: h5py_reads_outputs.py SANDPILE_ANALYZE WORKDIR
"""
import json
import os
import subprocess
import sys

import h5py
import numpy as np

analyze, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
prefix = os.path.join(work, "run")

# x_top: a sinusoid exactly on bin j0 of each segment plus a little noise; M segments of N.
M, N, j0, A = 4, 1000, 50, 3.0
rng = np.random.default_rng(7)
t = np.arange(M * N, dtype=float)
x = A * np.sin(2 * np.pi * j0 * t / N) + 0.01 * rng.standard_normal(t.size)
with open(prefix + ".top.txt", "w") as f:
    f.write("# engine: test\n# T: 2\n# H: 20\n# time x_top y_top n_pile\n")
    for ti, xi in zip(t, x):
        f.write(f"{ti:.17g} {xi:.17g} 10 100\n")
te = np.arange(M * N * 10, dtype=float) * 0.1
kl, kr = rng.exponential(1.0, te.size), rng.exponential(1.0, te.size)
with open(prefix + ".energy.txt", "w") as f:
    f.write("# engine: test\n# T: 2\n# H: 20\n# time K_l K_r\n")
    for row in zip(te, kl, kr):
        f.write(" ".join(f"{v:.17g}" for v in row) + "\n")

out = os.path.join(work, "out")
subprocess.run([analyze, "all", prefix, "--out", out, "--no-plots", "--segments", str(M)],
               check=True, stdout=subprocess.DEVNULL)

failures = []
def check(cond, what):
    if not cond:
        failures.append(what)

with h5py.File(os.path.join(out, "analysis.h5"), "r") as h5:
    g = h5["spectrum/x_top"]
    freq, power = g["frequency"][()], g["power"][()]
    # the paper's S(f_j) = (1/M) sum_m (1/N) |sum_n x_n exp(-2 pi i n j / N)|^2, f_j = j / T_s
    segs = x.reshape(M, N)
    ref = np.mean(np.abs(np.fft.rfft(segs, axis=1)) ** 2, axis=0) / N
    check(power.shape == ref.shape, f"power has shape {power.shape}, expected {ref.shape}")
    if power.shape == ref.shape:
        # two FFT libraries on the same doubles: rounding-level agreement
        rel = np.max(np.abs(power - ref)) / np.max(ref)
        check(rel < 1e-10, f"S(f) differs from numpy's by {rel:g} (relative to the peak)")
        check(int(np.argmax(power)) == j0, f"peak at bin {np.argmax(power)}, expected {j0}")
        # a sine of amplitude A on an exact bin: S = N A^2 / 4
        check(abs(power[j0] / (N * A * A / 4) - 1) < 1e-3, f"peak power {power[j0]:g}")
    check(np.allclose(freq[: min(len(freq), 3)], np.arange(min(len(freq), 3)) / N),
          "f_j != j / T_s")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    check(g.attrs["alpha"] == summary["spectrum"]["x_top"]["alpha"],
          "alpha attribute differs from summary.json")
    check(float(h5.attrs["T"]) == 2.0 and float(h5.attrs["H"]) == 20.0,
          "T, H attributes not those of the input")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("analysis.h5 read by h5py agrees with numpy and summary.json")
