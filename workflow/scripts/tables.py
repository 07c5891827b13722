#!/usr/bin/env python3
"""alpha of x_top against T or H over the analysed runs under RESULTS.

    tables.py T|H RESULTS OUT.tsv

Reads every RESULTS/<setup>/<point>/summary.json, groups the runs of one setup (engine,
Coulomb rule, diameters), one number of segments M and one value of the other parameter,
and writes one row per value of the swept one (T or H): the mean alpha over runs, the SD
over runs (empty with one run), the mean least-squares standard error, the mean SD of the
single-segment alphas and the error bar the report draws, stats.combine_runs: the
single-segment SD divided by sqrt(M) (the error of the mean of M segments; with several
runs, of the mean over all their segments), or the SD over runs divided by sqrt(runs) when
there are several runs and that is larger. Groups with one value of the
swept parameter are left out. The same grouping as `sandpile-analyze sweep`, read from the
summaries so that the raw series are not needed. Written to OUT.tmp, then renamed.
"""

import glob
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import stats  # noqa: E402  (the error rule, shared with the reports)


def load(results):
    runs = []
    for path in sorted(glob.glob(os.path.join(results, "*", "*", "summary.json"))):
        setup = os.path.basename(os.path.dirname(os.path.dirname(path)))
        point = os.path.basename(os.path.dirname(path))
        with open(path) as f:
            s = json.load(f)
        x = s["spectrum"]["x_top"]
        runs.append(dict(setup=setup, point=point, T=float(s["T"]), H=float(s["H"]),
                         seed=s["parameters"].get("seed", ""), M=int(x["segments"]),
                         alpha=x["alpha"], stderr=x["alpha_stderr"],
                         segment_sd=x["alpha_segment_sd"]))
    return runs


def rows(runs, by):
    other = "H" if by == "T" else "T"
    groups = {}
    for r in runs:
        if r["alpha"] is None:
            continue
        groups.setdefault((r["setup"], r["M"], r[other]), {}).setdefault(r[by], []).append(r)
    out = []
    for (setup, M, o), values in sorted(groups.items()):
        if len(values) < 2:
            continue
        for v, rs in sorted(values.items()):
            a = [r["alpha"] for r in rs]
            seg_sd = statistics.mean(r["segment_sd"] for r in rs)
            _, err, _, run_sd, _ = stats.combine_runs(
                [(r["alpha"], r["segment_sd"], r["M"]) for r in rs])
            out.append(dict(setup=setup, M=M, other=o, value=v, runs=len(a),
                            alpha=statistics.mean(a), run_sd=run_sd,
                            stderr=statistics.mean(r["stderr"] for r in rs),
                            segment_sd=seg_sd, error=err))
    return other, out


def main(argv):
    if len(argv) != 4 or argv[1] not in ("T", "H"):
        raise SystemExit(__doc__)
    by, results, out = argv[1:]
    other, table = rows(load(results), by)
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        f.write(f"# alpha of x_top against {by} (workflow/scripts/tables.py)\n")
        f.write(f"# setup\tM\t{other}\t{by}\truns\talpha\talpha_run_sd\talpha_stderr"
                "\talpha_segment_sd\terror\n")
        for r in table:
            sd = "" if r["run_sd"] is None else f"{r['run_sd']:.4f}"
            f.write(f"{r['setup']}\t{r['M']}\t{r['other']:g}\t{r['value']:g}\t{r['runs']}"
                    f"\t{r['alpha']:.4f}\t{sd}\t{r['stderr']:.4f}\t{r['segment_sd']:.4f}"
                    f"\t{r['error']:.4f}\n")
    os.replace(tmp, out)
    print(f"tables: {out}: {len(table)} rows")


if __name__ == "__main__":
    main(sys.argv)
