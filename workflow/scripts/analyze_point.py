#!/usr/bin/env python3
"""The analysis of one point, as the workflow's `analyze` rule runs it (and report.py and
beyond.py with --from-archives): written once here.

    analyze_point.py --analyze BIN --top TOP --energy ENERGY --segments M --work DIR
                     --results RES [--thresholds E ...]

Runs `sandpile-analyze all` on the point's series (its archive) with M segments into
DIR/analysis, copies the plots to RES, writes RES's figure tables (figure_data.py), runs
`sandpile-analyze avalanches` at each extra threshold E (its block errors over the same M) into RES/avalanches_E<E>.json, and
copies summary.json to RES last: a RES with a summary.json is a whole analysis.
"""

import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figure_data  # noqa: E402
import naming  # noqa: E402


def analyze_point(analyze, top, energy, segments, work, results, thresholds=(0.02, 0.1)):
    ana = os.path.join(work, "analysis")
    os.makedirs(results, exist_ok=True)
    subprocess.run([analyze, "all", "--top", top, "--energy", energy, "--segments", str(segments),
                    "--out", ana], check=True)
    for png in sorted(glob.glob(os.path.join(ana, "*.png"))):
        shutil.copy(png, results)
    figure_data.main(["figure_data.py", os.path.join(ana, "analysis.h5"), top, results])
    # the avalanche statistics at more thresholds, a third and twice the default's
    # (docs/analysis.md, "Avalanches"): what a conclusion resting on the choice shows; none
    # where the archive keeps K(t) alone (`all` then finds no avalanches either)
    with open(os.path.join(ana, "summary.json")) as f:
        if json.load(f).get("avalanches") is None:
            thresholds = ()
    for e in thresholds:
        name = f"avalanches_E{e}"
        subprocess.run([analyze, "avalanches", energy, "--avalanche-threshold", str(e),
                        "--segments", str(segments), "--out", os.path.join(ana, name)],
                       check=True)
        shutil.copy(os.path.join(ana, name, "avalanches.json"),
                    os.path.join(results, name + ".json"))
    shutil.copy(os.path.join(ana, "summary.json"), os.path.join(results, "summary.json"))


def rederive_results(results, analyze, work):
    """results/ rebuilt from its archives, in WORK/results: every point that keeps an archive
    has everything but its archive and run.log removed and is analysed again from the archive
    (with its M from the point's name and the avalanche thresholds it had), and the tables
    are made again from the new summaries; points without an archive are copied as they are.
    Returns (the new results directory, the points rederived, the points copied)."""
    out = os.path.join(work, "results")
    shutil.rmtree(out, ignore_errors=True)
    shutil.copytree(results, out, ignore=shutil.ignore_patterns("archive"))
    rederived, copied = [], []
    for summary in sorted(glob.glob(os.path.join(results, "*", "*", "summary.json"))):
        point = os.path.dirname(summary)
        pid = os.path.relpath(point, results)
        archive = os.path.join(point, "archive", "run")
        if not os.path.isfile(archive + ".top.h5"):
            copied.append(pid)
            continue
        res = os.path.join(out, pid)
        for f in os.listdir(res):
            if f != "run.log":
                os.remove(os.path.join(res, f))
        segments = naming.parse_point(os.path.basename(pid), naming.SEGMENT_LENGTH)["M"]
        thresholds = sorted(re.match(r"avalanches_E(.+)\.json$", f).group(1)
                            for f in os.listdir(point) if re.match(r"avalanches_E.+\.json$", f))
        analyze_point(analyze, archive + ".top.h5", archive + ".energy.h5", segments,
                      os.path.join(work, "runs", pid), res, thresholds)
        rederived.append(pid)
    tables = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tables.py")
    for by in ("T", "H"):
        subprocess.run([sys.executable, tables, by, out,
                        os.path.join(out, "tables", f"alpha_{by}.tsv")], check=True)
    print(f"from the archives: {len(rederived)} points analysed again, {len(copied)} without an "
          f"archive taken as committed: {', '.join(copied) if copied else 'none'}",
          file=sys.stderr)
    return out, rederived, copied


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--analyze", required=True)
    ap.add_argument("--top", required=True)
    ap.add_argument("--energy", required=True)
    ap.add_argument("--segments", required=True, type=int)
    ap.add_argument("--work", required=True)
    ap.add_argument("--results", required=True)
    ap.add_argument("--thresholds", nargs="*", default=["0.02", "0.1"])
    a = ap.parse_args(argv[1:])
    sys.stdout.reconfigure(line_buffering=True)  # in order with the commands it runs
    analyze_point(a.analyze, a.top, a.energy, a.segments, a.work, a.results, a.thresholds)


if __name__ == "__main__":
    main(sys.argv)
