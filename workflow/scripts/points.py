"""The points of a campaign and what results/ holds of each, read the same way by every page.

A point is one run: a setup (engine, Coulomb rule, diameters, floor width) and T, H, seed, M
and T_s, named as workflow/Snakefile names it (naming.py). This module holds the reading of
RESULTS/<setup>/<point>/ (summary.json, observables.json, the figure tables, run.log), and
the quantities of a point that the pages, the tables and the figures share: alpha with the
error rule of stats.py, the runs of a point combined, and alpha fitted over a part of the
fit range.
"""

import glob
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import naming  # noqa: E402  (the names of setups and points)
import stats  # noqa: E402  (the error rule)

FLOOR = naming.FLOOR  # the paper's floor; another width adds _w<floor> to the setup's name
fnum = naming.fnum  # a number as point names (and the pages) write it: 2 not 2.0, 0.5 stays 0.5
# The parts of the fit range 5/T_s..1/(2T) fitted apart: long times (longer than 100 time
# units) below LONG_TIMES_FMAX, short times (shorter than 20) above SHORT_TIMES_FMIN.
LONG_TIMES_FMAX = 0.01
SHORT_TIMES_FMIN = 0.05


def expand(cfg):
    """The points of a config, in the config's order, duplicates merged, named as
    workflow/Snakefile names them (naming.expand_groups)."""
    seg = naming.segment_length(cfg)
    return [dict(pid=naming.point_id(p, seg),
                 setup=naming.setup_id(p["engine"], p["coulomb"], p["diameters"], p["floor"]),
                 group=p["group"], engine=p["engine"], coulomb=p["coulomb"], T=float(p["T"]),
                 H=float(p["H"]), seed=p["seed"], M=p["segments"], floor=p["floor"], Ts=p["Ts"])
            for p in naming.expand_groups(cfg["groups"], seg)]


def load(points, results):
    """Each point's directory under RESULTS, its summary (None when not analysed yet), its
    avalanche statistics by threshold (the summary's and avalanches_E*.json), and from its
    run.log the simulation's wall time and whether it was resumed."""
    for p in points:
        p["dir"] = os.path.join(results, p["pid"])
        path = os.path.join(p["dir"], "summary.json")
        p["summary"] = None
        if os.path.exists(path):
            with open(path) as f:
                p["summary"] = json.load(f)
        p["avalanches"] = {}
        if p["summary"] and p["summary"].get("avalanches"):
            a = p["summary"]["avalanches"]
            p["avalanches"][a["threshold_on"]] = a
        for path in glob.glob(os.path.join(p["dir"], "avalanches_E*.json")):
            with open(path) as f:
                a = json.load(f)
            p["avalanches"][a["threshold_on"]] = a
        p["wall_s"] = None
        p["resumed"] = False
        log = os.path.join(p["dir"], "run.log")
        if os.path.exists(log):
            p["wall_s"] = wall_time(log)
            with open(log) as f:
                p["resumed"] = "resuming from" in f.read()
    return points


def wall_time(log):
    """Seconds of simulation the run's log reports (sum over resumed parts)."""
    total = 0.0
    found = False
    with open(log) as f:
        for line in f:
            # sandpile-dem: N steps in X s (...)
            if line.startswith("sandpile-dem:") and " steps in " in line:
                try:
                    total += float(line.split(" steps in ", 1)[1].split(" s", 1)[0])
                    found = True
                except ValueError:
                    pass
            # LAMMPS: Loop time of X on P procs for N steps
            elif line.startswith("Loop time of "):
                total += float(line.split()[3])
                found = True
    return total if found else None


def find(points, **kw):
    """The points whose fields equal kw (T and H compared as numbers)."""
    out = []
    for p in points:
        if all((float(p[k]) == float(v)) if k in ("T", "H") else p[k] == v for k, v in kw.items()):
            out.append(p)
    return out


def have(p, name):
    """Whether the point is analysed and keeps the file NAME."""
    return p is not None and p["summary"] and os.path.exists(os.path.join(p["dir"], name))


def read_tsv(path):
    """The rows of a figure table (figure_data.py), as floats, comment lines left out."""
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(v) for v in line.split()])
    return rows


def observables(p):
    """observables.json of the point (figure_data.py), None when it has none."""
    path = os.path.join(p["dir"], "observables.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def spectrum(p, name="x_top"):
    """The summary's spectrum of series NAME (x_top, K, K_l, ...), None when not analysed."""
    s = p["summary"]
    if not s:
        return None
    return s["spectrum"].get(name)


def alpha_of(x):
    """alpha of a summary's spectrum entry with the error rule (stats.segment_error): alpha,
    its error and the error's degrees of freedom; (None, None, 0) without an alpha."""
    if not x or x["alpha"] is None:
        return None, None, 0
    err, dof = stats.segment_error(x["alpha_segment_sd"], x["segments"])
    return x["alpha"], err, dof


def alpha(p, name="x_top"):
    """alpha of series NAME of the point, its error and degrees of freedom (alpha_of)."""
    return alpha_of(spectrum(p, name))


def combine(ps):
    """The runs of one point (several seeds) combined, stats.combine_runs: mean alpha of x_top,
    its error, the error's degrees of freedom, the SD over runs and the number of runs."""
    runs = []
    for p in ps:
        x = spectrum(p)
        if x and x["alpha"] is not None:
            runs.append((x["alpha"], x["alpha_segment_sd"], x["segments"]))
    return stats.combine_runs(runs)


def fit_ranges(p):
    """The parts of the point's fit range 5/T_s..1/(2T) by name: long, middle, short, whole."""
    fmin, fmax = 5.0 / p["Ts"], 1 / (2 * float(p["T"]))
    return {"long": (fmin, min(LONG_TIMES_FMAX, fmax)),
            "middle": (LONG_TIMES_FMAX, SHORT_TIMES_FMIN),
            "short": (SHORT_TIMES_FMIN, fmax),
            "whole": (fmin, fmax)}


PART_KEYS = {"long": "long_times", "middle": "middle_times", "short": "short_times"}


def slope_over(p, part, name="x_top"):
    """alpha of series NAME over a part of the fit range (fit_ranges: long, middle, short or
    whole), fitted by sandpile-analyze on the raw frequencies of the part with the error rule
    of alpha (stats.segment_error: the SD of the single-segment fits / sqrt(M), M - 1 degrees
    of freedom): (alpha, error, degrees of freedom), or None when the summary has no such fit."""
    x = spectrum(p, name) if p is not None and p.get("summary") else None
    if not x:
        return None
    if part == "whole":
        return alpha_of(x) if x["alpha"] is not None else None
    f = x.get(PART_KEYS[part])
    if not f or f["alpha"] is None:
        return None
    err, dof = stats.segment_error(f["alpha_segment_sd"], x["segments"])
    return f["alpha"], err, dof


def parts_of(p):
    """alpha of x_top over the long times and over the short times (slope_over), or None."""
    lo, hi = slope_over(p, "long"), slope_over(p, "short")
    if lo is None and hi is None:
        return None
    return lo or (None, None, 0), hi or (None, None, 0)


def combine_part(ps, part, name="x_top"):
    """alpha of series NAME over a part of the fit range (slope_over's parts, or "whole") for the
    runs of one point (several seeds) combined by stats.combine_runs: (mean, error, degrees of
    freedom, SD over runs, number of runs)."""
    runs = []
    for p in ps:
        x = spectrum(p, name) if p.get("summary") else None
        if not x:
            continue
        f = x if part == "whole" else x.get(PART_KEYS[part])
        if f and f["alpha"] is not None:
            runs.append((f["alpha"], f["alpha_segment_sd"], x["segments"]))
    return stats.combine_runs(runs)


def width_points(results, setup, segments):
    """The runs of SETUP at every floor width that RESULTS holds: SETUP itself (the paper's
    floor) and SETUP_w<floor>, each analysed point of H = 20, seed 1, SEGMENTS segments and the
    default T_s (named as expand names them): dicts of floor, T, pid, dir, M and summary, by T
    and floor. Also whether another width is planned, i.e. has a directory under RESULTS (its
    grown pile's) with or without points."""
    runs, planned = [], False
    for d in sorted(glob.glob(os.path.join(results, setup + "*"))):
        name = os.path.basename(d)
        floor = FLOOR if name == setup else None
        if name.startswith(setup + "_w") and name[len(setup) + 2:].isdigit():
            floor = int(name[len(setup) + 2:])
            planned = True
        if floor is None:
            continue
        for path in sorted(glob.glob(os.path.join(d, f"T*_H20_s1_M{segments}", "summary.json"))):
            point = os.path.basename(os.path.dirname(path))
            with open(path) as f:
                summary = json.load(f)
            runs.append(dict(floor=floor, T=float(point[1:point.index("_")]), M=segments,
                             pid=f"{name}/{point}", dir=os.path.dirname(path), summary=summary))
    return sorted(runs, key=lambda p: (p["T"], p["floor"])), planned
