#!/usr/bin/env python3
"""The tables of the generated pages and of results/tables/, and the number formats they use.

As a script, alpha of x_top against T or H over the analysed runs under RESULTS:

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

As a module (report.py, beyond.py): the pages' number formats (fmt_num, pm), the layout of a
markdown table (header, row), and the tables of docs/reproduction.md that list points: every
point (point_table), alpha over parts of the fit range (parts_table), the paper's claims
beside ours (claims_table).
"""

import glob
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import points as pts  # noqa: E402  (the points and their numbers)
import stats  # noqa: E402  (the error rule, shared with the reports)


# --- number formats and the markdown layout -----------------------------------------------------


def fmt_num(v, digits=3):
    """A number with DIGITS decimals; 'n/a' for None, inf and nan."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    return f"{v:.{digits}f}"


def pm(v, e, digits=3):
    """'value ± error' (fmt_num), the value alone without an error, 'n/a' without a value."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    if e is None:
        return fmt_num(v, digits)
    return f"{fmt_num(v, digits)} ± {fmt_num(e, digits)}"


def pm_sig(v, e, sig=2):
    """'value ± error' with the error to SIG significant digits and the value to the same
    decimal place (0.0623 ± 0.0031 -> '0.0623 ± 0.0031', 30.16 ± 1.36 -> '30.2 ± 1.4'); a zero
    or missing error falls back to pm's three decimals."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    if e is None or not math.isfinite(e) or e <= 0:
        return pm(v, e)
    decimals = max(0, sig - 1 - math.floor(math.log10(e)))
    return f"{v:.{decimals}f} ± {e:.{decimals}f}"


def header(names):
    """The first two lines of a markdown table: the column names and the rule below them."""
    return [row(names), "|" + "---|" * len(names)]


def row(cells):
    """One line of a markdown table; an empty cell is written '| |'."""
    return "|" + "".join(f" {c} |" if str(c) != "" else " |" for c in cells)


# --- the tables of docs/reproduction.md ----------------------------------------------------------


def point_table(points, segment_means=None):
    """Every point: alpha of x_top with its error, the mean of its single-segment fits with
    that mean's error (SEGMENT_MEANS: pid -> (mean, error, dof), as series.segment_fit_mean
    gives them), the switching numbers, the observables, the engine commit and the
    simulation's wall time."""
    segment_means = segment_means or {}
    lines = header(["point", "alpha of x_top (± segment SD/sqrt(M))",
                    "mean of the segment fits (± SD/sqrt(M))", "fit stderr", "alpha_K",
                    "alpha_K filtered", "D lsq", "D MLE", "waiting times", "x_top sd",
                    "y_top (tenths: min..max)", "n_pile", "engine commit", "wall"])
    for p in points:
        if not p["summary"]:
            lines.append(row([f"`{p['pid']}`", "not run yet"] + [""] * 12))
            continue
        s = p["summary"]
        a_, e_, _ = pts.alpha(p)
        x = s["spectrum"]["x_top"]
        sw = s.get("switching") or {}
        commit = s["parameters"].get("engine_commit", "")[:10] or "n/a"
        wall = ""
        if p["wall_s"]:
            wall = f"{p['wall_s'] / 60:.0f} min" if p["wall_s"] >= 60 else f"{p['wall_s']:.0f} s"
        if p["resumed"]:
            wall += " (resumed: last part)"
        obs = pts.observables(p) or {}

        def mean(k, digits):
            return fmt_num(obs[k]["mean"], digits) if k in obs else ""

        tenths = ""
        if "y_top" in obs and "tenths" in obs["y_top"]:
            tenths = f" ({min(obs['y_top']['tenths']):.2f}..{max(obs['y_top']['tenths']):.2f})"
        lines.append(row([
            f"`{p['pid']}`", pm(a_, e_), pm(*segment_means.get(p["pid"], (None, None))[:2]),
            fmt_num(x["alpha_stderr"]), fmt_num(sw.get("alpha_K")),
            fmt_num(sw.get("alpha_K_filtered")), pm(sw.get("D_lsq"), sw.get("D_lsq_stderr"), 2),
            pm(sw.get("D_mle"), sw.get("D_mle_stderr"), 2), sw.get("n_waiting_times", ""),
            fmt_num(obs["x_top"]["sd"], 2) if "x_top" in obs else "", mean("y_top", 2) + tenths,
            mean("n_pile", 0), f"`{commit}`", wall]))
    return lines


def parts_table(points):
    """alpha over the parts of the fit range (points.fit_ranges) of the points at T = 2, with
    the height of the top, the spread of x_top and the fraction of jumps of x_top."""
    lines = header(["point", "5/T_s..0.01", "0.01..0.05", "0.05..1/(2T)", "whole range",
                    "y_top", "x_top sd", "jumps of x_top > 2 d"])
    for p in points:
        if not p["summary"] or float(p["T"]) != 2:
            continue
        fits = [pts.slope_over(p, part) or (None, None, 0)
                for part in ("long", "middle", "short", "whole")]
        obs = pts.observables(p) or {}
        lines.append(row([f"`{p['pid']}`"] + [pm(b, e) for b, e, _ in fits] + [
            fmt_num(obs["y_top"]["mean"], 2) if "y_top" in obs else "",
            fmt_num(obs["x_top"]["sd"], 2) if "x_top" in obs else "",
            fmt_num(obs.get("x_top_jump_fraction"), 3) if obs else ""]))
    return lines


def claims_table(engines, claims):
    """The paper's claims beside ours: ENGINES, (setup, name) per engine; CLAIMS, (claim, the
    paper's value, one (ours, verdict) cell per engine)."""
    names = ["claim", "paper"]
    for _, name in engines:
        names += [name, "verdict"]
    lines = header(names)
    for text, paper, cells in claims:
        lines.append(row([text, paper] + [c for cell in cells for c in cell]))
    return lines


# --- results/tables/alpha_{T,H}.tsv --------------------------------------------------------------


def load(results):
    """alpha of x_top and its errors of every analysed run under RESULTS, with its setup,
    point, T, H, seed and M."""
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
    """The name of the other parameter and one row per setup, M, value of the other parameter
    and value of BY (see the module's docstring)."""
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
            mean, err, _, run_sd, n = stats.combine_runs(
                [(r["alpha"], r["segment_sd"], r["M"]) for r in rs])
            seg_sd = statistics.mean(r["segment_sd"] for r in rs)
            out.append(dict(setup=setup, M=M, other=o, value=v, runs=n, alpha=mean, run_sd=run_sd,
                            stderr=statistics.mean(r["stderr"] for r in rs),
                            segment_sd=seg_sd, error=err))
    return other, out


def main(argv):
    """The script: writes the table of alpha against T or H (see the module's docstring)."""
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
