#!/usr/bin/env python3
"""A numerics option's statistics against the committed campaign's: points of results/ run again
with other numerics (by default --rebuild-rule local, against the global rule every committed
run was made with), analysed as the workflow analyses a point, and each number set beside the
committed one with the difference and its 95 % verdict.

    python3 bench/reference-dem/numerics_statistics.py [--build build] [--numerics ARGS]
        [--work DIR] [POINT ...]

ARGS come last, so they may also override the point's own options: --numerics "--rebuild-rule
global --seed 2" is the control, another realisation under the committed numerics, which shows
how far two runs of one process lie apart by these errors.

POINT: a results/ point such as dem_truncate_continuous_w40/T2_H20_s1_M4 (default: the three
w = 40 points, then T = 2 and T = 20 at w = 80, M = 10). Each is run as the workflow's dem_run
runs it (the setup's committed pile, transient 2000, M segments of 10,000, the point's T, H and
seed) with ARGS added, checkpointed every 5,000 time units (run the script again and a stopped
run resumes), then analysed by workflow/scripts/analyze_point.py. Numerics change the
order of the force sums, so the two runs part within a few time units and are two realisations
of one process: their numbers must agree within the errors of both. Errors: alpha's as the
report's (segment SD / sqrt(M), Student's t with M - 1 degrees of freedom); means of events
(T_a, T_c) with their block errors over the M segments (jackknife, M - 1 degrees of freedom) and
the waiting-time exponent D with the standard error the analysis prints (many degrees of
freedom). Prints a
Markdown table; runs a paper-length w = 80 point in about 30 min of a free core.
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.abspath(os.path.join(here, "..", ".."))
sys.path.insert(0, os.path.join(repo, "workflow", "scripts"))
import analyze_point  # noqa: E402
import naming  # noqa: E402
import stats  # noqa: E402

DEFAULT_POINTS = ["dem_truncate_continuous_w40/T2_H20_s1_M4",
                  "dem_truncate_continuous_w40/T5_H20_s1_M4",
                  "dem_truncate_continuous_w40/T20_H20_s1_M4",
                  "dem_truncate_continuous/T2_H20_s1_M10",
                  "dem_truncate_continuous/T20_H20_s1_M10"]


def parse(point):
    """A reference-DEM point of results/ by its name (workflow/scripts/naming.py)."""
    try:
        setup, name = point.split("/")
        s, q = naming.parse_setup(setup), naming.parse_point(name, naming.SEGMENT_LENGTH)
    except ValueError:
        s = None
    if s is None or s["engine"] != "dem":
        raise SystemExit(f"numerics_statistics: '{point}' is not a reference-DEM point of results/")
    return dict(coulomb=s["coulomb"], diameters=s["diameters"], floor=s["floor"], T=q["T"],
                H=q["H"], seed=q["seed"], M=q["M"], Ts=int(q["Ts"]))


def numbers(summary):
    """The numbers compared, each (value, error, degrees of freedom) or None."""
    out = {}
    for series in ("x_top", "K"):
        x = (summary.get("spectrum") or {}).get(series)
        if x and x.get("alpha") is not None:
            err, dof = stats.segment_error(x["alpha_segment_sd"], x["segments"])
            out[f"alpha of {series}"] = (x["alpha"], err, dof)
    av = summary.get("avalanches")
    if av and av.get("n_avalanches"):
        # the block (jackknife) error over the run's segments where the summary has it, with
        # blocks - 1 degrees of freedom; else sd / sqrt(n)
        blocks = av.get("blocks") or 0
        for name in ("T_a", "T_c"):
            block = av[name].get("mean_block_stderr")
            out[f"mean {name}"] = ((av[name]["mean"], block, blocks - 1) if block is not None and
                                   blocks >= 2 else
                                   (av[name]["mean"], av[name]["mean_stderr"], stats.MANY))
    sw = summary.get("switching") or {}
    if sw.get("D_mle") is not None and sw.get("D_mle_stderr") is not None:
        out["D of the waiting times (MLE)"] = (sw["D_mle"], sw["D_mle_stderr"], stats.MANY)
    return out


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(repo, "build"))
    ap.add_argument("--numerics", default="--rebuild-rule local")
    ap.add_argument("--work", default=os.path.join(repo, "runs", "numerics-statistics"))
    ap.add_argument("points", nargs="*", default=DEFAULT_POINTS)
    a = ap.parse_args(argv[1:])
    dem = os.path.join(a.build, "bin", "sandpile-dem")
    analyze = os.path.join(a.build, "bin", "sandpile-analyze")
    for exe in (dem, analyze):
        if not os.access(exe, os.X_OK):
            raise SystemExit(f"numerics_statistics: {exe} is not an executable (build first)")
    rows = []
    for point in a.points:
        p = parse(point)
        committed = os.path.join(repo, "results", point, "summary.json")
        setup = point.split("/")[0]
        pile = os.path.join(repo, "results", setup, "pile.ckpt")
        for f in (committed, pile):
            if not os.path.isfile(f):
                raise SystemExit(f"numerics_statistics: {f}: missing (a committed point needs both)")
        work = os.path.join(a.work, re.sub(r"[^A-Za-z0-9.]+", "_", a.numerics).strip("_"), point)
        os.makedirs(work, exist_ok=True)
        prefix = os.path.join(work, "run")
        duration = 2000 + p["M"] * p["Ts"]
        options = {"--mode": "paper", "--diameters": p["diameters"], "--coulomb": p["coulomb"],
                   "--floor-discs": str(p["floor"]), "--initial": pile, "--transient": "2000",
                   "--duration": str(duration), "-T": p["T"], "-H": p["H"], "--seed": p["seed"],
                   "--formats": "h5", "-o": prefix}
        extra = a.numerics.split()
        if len(extra) % 2:
            raise SystemExit(f"numerics_statistics: --numerics '{a.numerics}': not option-value pairs")
        options.update(zip(extra[0::2], extra[1::2]))  # the point's own options may be replaced
        # checkpointed, so that a run stopped part way resumes when the script is run again
        ckpt = prefix + ".ckpt"
        options.update({"--checkpoint": ckpt, "--checkpoint-interval": "5000"})
        if os.path.isfile(ckpt):
            del options["--initial"]
            options["--restart"] = ckpt
        cmd = [dem, *(t for kv in options.items() for t in kv), "--quiet"]
        t0, c0 = time.time(), os.times()
        if not os.path.isfile(prefix + ".energy.h5"):
            print(f"numerics_statistics: {point}: {' '.join(cmd[1:])}", file=sys.stderr)
            subprocess.run(cmd, check=True)
        wall, cpu = time.time() - t0, os.times().children_user - c0.children_user
        res = os.path.join(work, "results")
        # the analysis's own report goes to stderr, the table alone to stdout
        sys.stdout.flush()
        saved = os.dup(1)
        os.dup2(2, 1)
        try:
            analyze_point.analyze_point(analyze, prefix + ".top.h5", prefix + ".energy.h5",
                                        p["M"], work, res, thresholds=())
        finally:
            os.dup2(saved, 1)
            os.close(saved)
        with open(committed) as f:
            old = numbers(json.load(f))
        with open(os.path.join(res, "summary.json")) as f:
            new = numbers(json.load(f))
        for name in old:
            if name not in new:
                continue
            (v0, e0, d0), (v1, e1, d1) = old[name], new[name]
            if e0 is None or e1 is None:
                continue
            diff, err = v1 - v0, math.hypot(e0, e1)
            rows.append([point, name, f"{v0:.4g} ± {e0:.2g}", f"{v1:.4g} ± {e1:.2g}",
                         stats.difference_verdict(diff, err, min(d0, d1))])
        print(f"numerics_statistics: {point}: {wall:.0f} s wall, {cpu:.0f} s CPU", file=sys.stderr)
    print(f"| point | number | committed (global rule) | `{a.numerics}` | difference at 95 % |")
    print("| --- | --- | --- | --- | --- |")
    for r in rows:
        print("| " + " | ".join(str(c) for c in r) + " |")
    resolved = [r for r in rows if r[4].startswith("resolved")]
    print(f"\n{len(rows)} numbers, {len(resolved)} resolved apart at 95 %"
          f" (about {0.05 * len(rows):.1f} expected by chance)")


if __name__ == "__main__":
    main(sys.argv)
