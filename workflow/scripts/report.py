#!/usr/bin/env python3
"""Write docs/reproduction.md, the paper set beside our results, from results/ alone.

    report.py --config workflow/paper.yaml [--results results] [--out docs/reproduction.md]
              [--img docs/img/reproduction]

Reads the campaign's points from the config and every RESULTS/<setup>/<point>/summary.json and
figure table that exists; draws the figures with gnuplot into --img and writes the report.
Points not analysed yet are listed as missing; nothing is guessed. Every number in the report
comes from these files.

This script writes the page's text; each rule it prints lives in one module, shared with
beyond.py and tables.py: the points and their numbers in points.py, the error rule, the
verdicts and the fits in stats.py, the paper's claims with their verdicts in claims.py, the
tables and the number formats in tables.py, the figures in figures.py.
"""

import argparse
import math
import os
import statistics
import subprocess
import sys
import tempfile

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analyze_point  # noqa: E402  (the workflow's analysis of a point)
import claims  # noqa: E402  (the paper's claims and their verdicts)
import figures  # noqa: E402  (the figures)
import points as pts  # noqa: E402  (the points and their numbers)
import series  # noqa: E402  (numbers of the archived series)
import stats  # noqa: E402  (the error rule and the verdicts, written once)
import tables  # noqa: E402  (the tables and the number formats)
from points import fnum  # noqa: E402
from tables import fmt_num, pm  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


# --- which code produced the results ---------------------------------------------------------

# (analysis/include, analysis/src/io and analysis/src/pile held the series and pile libraries
# before libsandpile/; kept so that runs of older commits are compared with the same folders)
ENGINE_SOURCES = {"dem": ["reference-dem", "libsandpile", "analysis/include", "analysis/src/io",
                          "analysis/src/pile"],
                  "lammps": ["lammps-plugin", "libsandpile/include/sandpile/pile_rule.hpp",
                             "inputs", "cmake"]}


def engine_commits(w, done):
    """The engine commits of the analysed runs, and whether the engine's sources differ
    between them (git diff of the engine's folders)."""
    for engine, paths in ENGINE_SOURCES.items():
        commits = {}
        for p in done:
            if p["engine"] != engine:
                continue
            c = p["summary"]["parameters"].get("engine_commit", "unknown")
            commits.setdefault(c, []).append(p)
        if not commits:
            continue
        names = ", ".join(f"`{c[:10]}` ({len(ps)} run{'s' if len(ps) > 1 else ''})"
                          for c, ps in sorted(commits.items()))
        clean = [c.replace("-dirty", "") for c in commits]
        same, changed = None, set()
        if len(set(clean)) > 1 and "unknown" not in clean:
            try:
                for c in clean[1:]:
                    r = subprocess.run(["git", "-C", REPO, "diff", "--name-only", clean[0], c,
                                        "--", *paths], capture_output=True, text=True)
                    if r.returncode != 0:
                        raise OSError(r.stderr)
                    changed.update(r.stdout.split())
                same = not changed
            except OSError:
                same = None
        note = ""
        if same is True:
            note = f"; the engine's sources ({', '.join(paths)}) are the same in all of them"
        elif same is False:
            # by folder (two levels), with the command that lists them
            folders = {}
            for f in changed:
                top = "/".join(f.split("/")[:2]) if "/" in f else f
                folders[top] = folders.get(top, 0) + 1
            by = ", ".join(f"{k}: {n}" for k, n in sorted(folders.items()))
            note = (f"; the engine's sources ({', '.join(paths)}) differ between them in "
                    f"{len(changed)} files ({by}; `git diff --name-only A B -- "
                    f"{' '.join(paths)}` lists them for two of the commits)")
        if any(c.endswith("-dirty") for c in commits):
            note += "; `-dirty`: built from a tree with uncommitted changes"
        w(f"{'Reference DEM' if engine == 'dem' else 'LAMMPS path'} runs built from {names}"
          f"{note}.")
    w("")


# --- what differs, and why ------------------------------------------------------------------


def discussion(w, cfg, points):
    """Where ours differs from the paper: what the committed results say about it. The text
    is written around numbers read from results/; a paragraph is left out while its points
    are missing."""
    dem = "dem_truncate_continuous"
    w("## Where ours differs, and what we checked")
    w("")
    base = sorted((p for p in pts.find(points, setup=dem, T=2, H=20)
                   if p["summary"] and p["M"] == 10), key=lambda p: str(p["seed"]))
    if base:
        a, e, _, _, n = pts.combine(base)
        seeds = f" (the mean of {n} seeds)" if n > 1 else ""
        lo, lo_e, _, _, _ = pts.combine_part(base, "long")
        hi, hi_e, _, _, _ = pts.combine_part(base, "short")
        if lo is not None and hi is not None:
            w(f"**alpha at T = 2, H = 20{seeds}.** Over the paper's fit range alpha = {pm(a, e)}, "
              f"{abs(a + 1):.2f} from the paper's 1/f. The least squares run over every "
              "frequency of that range, so most of the weight sits at its upper end. Fitted "
              f"apart, the long times (5/T_s <= f <= 0.01) give {pm(lo, lo_e)} and the short "
              f"times (0.05 <= f <= 1/(2T)) {pm(hi, hi_e)}: at time scales longer than 100 time "
              "units (50 fed discs) the spectrum is 1/f as the paper says; it flattens "
              "below about 20 time units, where single feeds move the top (a disc landing on "
              "the summit is the highest disc of the pile for a moment), and the sharp line at "
              "f = 1/T is the feed itself. The paper's own wording, S(f) \"approximately\" "
              "1/f at T = 2, gives no error to compare with.")
            w("")
        k = pts.combine_part(base, "whole", "K")[0]
        lo_k, lo_ke, _, _, _ = pts.combine_part(base, "long", "K")
        if k is not None and lo_k is not None:
            counts = "; ".join(
                (f"seed {p['seed']}: " if n > 1 else "") +
                f"{p['summary']['switching'].get('n_waiting_times_unfiltered')} switchings "
                f"unfiltered, {p['summary']['switching'].get('n_waiting_times')} median-filtered"
                for p in base)
            w(f"**The spectrum of K(t){seeds}.** Over the whole fit range alpha_K = {k:.2f}, "
              f"steeper than -1; at long times (5/T_s..0.01) {pm(lo_k, lo_ke)}. The paper says "
              "\"-1 in the long time scale\" without a range; ours comes near -1 only there. "
              "Between 0.01 and 0.25 the binarised series falls faster: single avalanches "
              f"switch K(t) back and forth within a few time units ({counts}).")
            w("")
    hs = sorted((p for p in points if p["setup"] == dem and float(p["T"]) == 2 and p["M"] == 10
                 and p["summary"] and str(p["seed"]) == "1"), key=lambda p: float(p["H"]))
    if len(hs) >= 2:
        w("**alpha against H.** The paper finds alpha insensitive to H over 20..110. Ours, at "
          "T = 2 (alpha over the paper's range, over the long times alone, the top's height, "
          "its spread, the fraction of 1-time-unit steps in which it jumps by more than two "
          "diameters; seed 1 at every H, the one seed of the other H, so that the rows compare "
          "runs alike; seed 2 of H = 20 is in the table of the fit's parts above):")
        w("")
        for line in tables.header(["H", "alpha", "alpha, 5/T_s..0.01", "alpha, 0.05..1/(2T)",
                                   "y_top", "x_top sd", "jumps"]):
            w(line)
        for p in hs:
            a, e, _ = pts.alpha(p)
            parts = pts.parts_of(p) or ((None, None, 0), (None, None, 0))
            o = pts.observables(p) or {}
            w(tables.row([fnum(p["H"]), pm(a, e), pm(*parts[0][:2]), pm(*parts[1][:2]),
                          fmt_num(o.get("y_top", {}).get("mean"), 2),
                          fmt_num(o.get("x_top", {}).get("sd"), 2),
                          fmt_num(o.get("x_top_jump_fraction"), 3)]))
        w("")
        first, last = hs[0], hs[-1]
        a0, e0, dof0 = pts.alpha(first)
        a1, e1, dof1 = pts.alpha(last)
        o0, o1 = pts.observables(first) or {}, pts.observables(last) or {}
        n = stats.sigmas(a1, e1, a0, e0)
        if stats.resolved(a1 - a0, math.hypot(e0, e1), min(dof0, dof1)) and o0 and o1:
            w(f"alpha at H = {fnum(last['H'])} differs from H = {fnum(first['H'])} by "
              f"{n:.1f} σ. A disc dropped from H = {fnum(last['H'])} lands with speed "
              f"{math.sqrt(2 * float(last['H'])):.0f} (against "
              f"{math.sqrt(2 * float(first['H'])):.0f}): the summit is lower "
              f"(y_top {o1['y_top']['mean']:.2f} against {o0['y_top']['mean']:.2f}), the top "
              f"wanders further (x_top sd {o1['x_top']['sd']:.2f} against "
              f"{o0['x_top']['sd']:.2f}) and jumps between distant discs more often "
              f"({o1['x_top_jump_fraction']:.3f} of the steps against "
              f"{o0['x_top_jump_fraction']:.3f}). Those jumps are a short-time, white-noise "
              "part of x_top, and the least squares over every frequency weigh short times "
              "most.")
            p0, p1 = pts.parts_of(first), pts.parts_of(last)
            if p0 and p1 and p0[0][0] is not None and p1[0][0] is not None:
                (l0, le0, ld0), (h0, he0, _) = p0
                (l1, le1, ld1), (h1, he1, _) = p1
                nl = stats.sigmas(l1, le1, l0, le0)
                nh = stats.sigmas(h1, he1, h0, he0)
                both_one_over_f = (stats.agrees(l0, le0, ld0, -1.0)
                                   and stats.agrees(l1, le1, ld1, -1.0))
                w("")
                if not stats.resolved(l1 - l0, math.hypot(le0, le1), min(ld0, ld1)):
                    w(f"Over the long times alone the exponent does not depend on H: "
                      f"{pm(l0, le0)} at H = {fnum(first['H'])} and {pm(l1, le1)} at "
                      f"H = {fnum(last['H'])} ({nl:.1f} σ apart)"
                      f"{', both the paper’s 1/f' if both_one_over_f else ''}, while "
                      f"the short times differ by {nh:.1f} σ ({pm(h0, he0)} against "
                      f"{pm(h1, he1)}). So the paper's claim holds for the long-time "
                      "exponent, and the H dependence of the fit over the paper's range comes "
                      "from the short-time motion of the top: a disc falling from high up "
                      "lowers the summit and makes its highest disc change place often. The "
                      "paper warns of the summit collapsing into a caldera beyond its range of "
                      "H; in our runs the impacts already show at the upper end of that range.")
                else:
                    w(f"The long-time exponent differs too ({pm(l0, le0)} against "
                      f"{pm(l1, le1)}, {nl:.1f} σ).")
        else:
            w(f"alpha at H = {fnum(last['H'])} and H = {fnum(first['H'])} agree within "
              f"{n:.1f} σ.")
        w("")
    fr = [p for p in points if p["setup"] == "dem_freeze-growth_continuous"]
    if fr:
        w("**The friction rule.** The paper's literal rule holds no pile together (SPEC "
          "section 2); `freeze-growth`, the literal Theta applied to the growth of |u_t| only, "
          "is the closest rule that does. alpha of x_top under it, beside the truncation "
          "(seed 1 of each rule; error: segment SD / sqrt(M)):")
        w("")
        for line in tables.header(["T, H", "freeze-growth", "M", "truncate", "M"]):
            w(line)
        for p in fr:
            a_, e_, _ = pts.alpha(p)
            tr = [q for q in pts.find(points, setup=dem, T=p["T"], H=p["H"]) if q["summary"]]
            ta, te, _ = pts.alpha(tr[0]) if tr else (None, None, 0)
            w(tables.row([f"{fnum(p['T'])}, {fnum(p['H'])}",
                          pm(a_, e_) if p["summary"] else "not run yet", p["M"],
                          pm(ta, te) if tr else "not run yet", tr[0]["M"] if tr else ""]))
        w("")
    tr = float(cfg["transient"])
    t_max = max(float(p["T"]) for p in points)
    pd = cfg["pile"]["dem"]
    w(f"**What the runs share.** Every point starts from the same grown pile per rule (grown "
      f"at T = {fnum(pd['T'])}, H = {fnum(pd['H'])}) and discards {fnum(tr)} time units; at "
      f"T = {fnum(t_max)} that is {tr / t_max:.0f} fed discs, so a pile grown at "
      f"T = {fnum(pd['T'])} may still be relaxing at the start of the record (the means of "
      "y_top over tenths of each run, in the table of every point, show how much); the "
      "released disc's x is 0 plus a uniform offset of ±0.01 (SPEC section 2), the paper's "
      "\"just above the center\".")
    w("")


# --- the report ------------------------------------------------------------------------------


def alpha_plus_d(w, points):
    """alpha + D = -3 as a table of every pairing at T = 2, H = 40 (claims.alpha_plus_d_rows),
    and D with its KS p-value at every T = 2 point of the reference DEM."""
    dem = "dem_truncate_continuous"
    ps = [p for p in pts.find(points, setup=dem, T=2, H=40) if p["summary"]]
    if ps:
        w("**alpha + D = -3** (T = 2, H = 40, reference DEM): the relation ties the spectrum of a "
          "binary series to the waiting times of that series; D is measured on the filtered "
          "K(t), so the filtered K(t)'s alpha over the long times (f well below 1/60, the "
          "filter's width) is the one the relation is about. Every pairing, each alpha with "
          "the error rule (segment SD / sqrt(M), M - 1 degrees of freedom), D_lsq with "
          "Student's t for its fit's bins - 2, D_mle asymptotic:")
        w("")
        w("| alpha | D | alpha + D | against -3 at 95 % |")
        w("|---|---|---|---|")
        for r in claims.alpha_plus_d_rows(ps[0]):
            w(tables.row([f"{r['alpha_label']}: {r['alpha']:.3f}", f"{r['D_label']}: "
                          f"{r['D']:.3f}", pm(r["sum"], r["err"]),
                          stats.verdict(r["sum"], r["err"], r["dof"], -3.0)]))
        w("")
    t2 = sorted((p for p in points if p["setup"] == dem and float(p["T"]) == 2 and p["summary"]
                 and p["summary"].get("switching")), key=lambda p: (float(p["H"]), str(p["seed"])))
    if t2:
        w("D of the waiting times at every T = 2 point (reference DEM; the paper: D = -2 at "
          "H = 40):")
        w("")
        w("| H | seed | M | D_mle | tau_min | tail | KS p | D_lsq |")
        w("|---|---|---|---|---|---|---|---|")
        for p in t2:
            sw = p["summary"]["switching"]
            w(tables.row([fnum(p["H"]), p["seed"], p["M"], pm(sw.get("D_mle"),
                          sw.get("D_mle_stderr")), fmt_num(sw.get("tau_min_mle"), 1),
                          sw.get("n_tail_mle"), fmt_num(sw.get("D_mle_ks_p_value"), 3),
                          pm(sw.get("D_lsq"), sw.get("D_lsq_stderr"))]))
        w("")


def parse_args(argv):
    """The command line (see the module's docstring)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", required=True)
    ap.add_argument("--results", default="results")
    ap.add_argument("--out", default="docs/reproduction.md")
    ap.add_argument("--img", default=None)
    ap.add_argument("--from-archives", action="store_true",
                    help="analyse every point that keeps an archive again from it (with "
                    "BUILD's sandpile-analyze, as the workflow does) and build the page from "
                    "those results alone")
    ap.add_argument("--build", default="build")
    return ap.parse_args(argv[1:])


def preamble(w, config, points, committed):
    """The page's title, how to regenerate it, and which points it holds: analysed, archived,
    the simulation time and the engine commits."""
    done = [p for p in points if p["summary"]]
    missing = [p for p in points if not p["summary"]]
    w("# Reproduction of Urabe 2005, figure by figure")
    w("")
    w("Generated from `results/` by `workflow/scripts/report.py`; do not edit by hand. "
      "Regenerate with")
    w("")
    w("```sh")
    cfg_rel = os.path.relpath(os.path.abspath(config), REPO)
    w(f"snakemake --cores 2 --configfile {cfg_rel}   # runs what is missing, then this page")
    w(f"python3 workflow/scripts/report.py --config {cfg_rel}"
      "   # this page from the committed results only")
    w("```")
    w("")
    w(f"{len(done)} of {len(points)} points of the campaign are analysed"
      + (f"; missing: {', '.join('`' + p['pid'] + '`' for p in missing)}." if missing else "."))
    archived = [p for p in done
                if os.path.isfile(os.path.join(committed, p["pid"], "archive", "run.top.h5"))]
    bare = [p for p in done if p not in archived]
    w(f"{len(archived)} of the {len(done)} analysed points keep their series in `results/` "
      "(`archive/`, docs/archive.md), from which their numbers here are computed, and which "
      "`ctest -R Results.` analyses again, number for number"
      + (f"; without an archive (their summaries only): "
         f"{', '.join('`' + p['pid'] + '`' for p in bare)}." if bare else "."))
    walls = [p["wall_s"] for p in done if p["wall_s"]]
    if walls:
        resumed = sum(1 for p in done if p["wall_s"] and p["resumed"])
        w(f"Simulation time of the analysed runs: {sum(walls) / 3600:.1f} core-hours in all "
          f"(median {statistics.median(walls) / 60:.0f} min per run, from the runs' logs" +
          (f"; a lower bound: {resumed} runs were resumed, and their logs time the last part "
           "only)." if resumed else ")."))
    w("")
    engine_commits(w, done)


def segment_fit_means(points, archives):
    """alpha of x_top as the mean of the single-segment fits of every analysed point with an
    archive (series.segment_fit_mean): pid -> (mean, error, dof)."""
    out = {}
    for p in points:
        s = series.point_series(archives, p, p["Ts"]) if p["summary"] else None
        if s is not None and pts.spectrum(p)["alpha"] is not None:
            out[p["pid"]] = series.segment_fit_mean(s, pts.spectrum(p))
    return out


def two_estimators(w, points, segment_means):
    """Which estimator of alpha the verdicts use, and how far the other lies from it."""
    apart = []
    for p in points:
        if p["pid"] in segment_means and segment_means[p["pid"]][1]:
            m, e, dof = segment_means[p["pid"]]
            apart.append((abs(pts.alpha(p)[0] - m) / e, p["pid"], dof))
    if not apart:
        return
    n, pid, dof = max(apart)
    t = stats.t975(dof)
    w("**Two estimators of alpha.** alpha on this page is the fit to the spectrum averaged over "
      "the M segments, the paper's S(f); its error above is that of the mean of the M "
      "single-segment fits, which is another estimator of alpha. Every verdict uses the fit "
      "to the averaged spectrum with that error. The table of every point gives the mean of "
      "the single-segment fits beside it, with its own error (the same SD / sqrt(M)): over "
      f"the {len(apart)} points with an archive the two lie at most {n:.1f} of those errors "
      f"apart (`{pid}`, where a verdict's 95 % interval is ±{t:.2f} of them), "
      + ("so only a verdict near its interval's edge could turn on the choice." if n < t else
         "enough to turn a verdict there."))
    w("")


def protocol(w, cfg):
    """The paper's protocol as the runs follow it, and the error rule and the verdicts."""
    w("Protocol (SPEC section 3, the paper's): every run starts from a pile grown on the empty "
      f"floor (one pile per engine and Coulomb rule, grown at T = {cfg['pile']['dem']['T']}, "
      f"H = {cfg['pile']['dem']['H']}), discards a transient of {fnum(cfg['transient'])} time "
      f"units, then records M segments of T_s = {fnum(cfg['segment_length'])} (x_top every "
      "time unit, K_l and K_r every 0.1). alpha is the least-squares slope of log S against "
      "log f over 5/T_s <= f <= 1/(2T). **Error bars** (one rule, `workflow/scripts/stats.py`, "
      "also used by the tables): the SD of the M single-segment alphas divided by sqrt(M), the "
      "error of the mean over segments, with M - 1 degrees of freedom; where a point has "
      "several seeds, the error of the mean over all their segments (each run's error "
      "combined in quadrature and divided by the number of runs), or the SD over seeds "
      "divided by sqrt(seeds) with seeds - 1 degrees of freedom when that is larger. Beside "
      "it the tables give the single-segment SD itself, which is what the paper's Fig. 4 "
      "error bars are. A verdict *agrees* when ours and the paper's differ by no more than "
      "the 95 % interval, t(0.975, dof) σ (Student's t: 12.7 σ for M = 2, 3.18 for M = 4, "
      "2.26 for M = 10, 1.96 for many; σ: ours and the paper's error in quadrature; the paper "
      "gives an error only for the plateau, so elsewhere σ is ours alone); *not resolved* "
      "when a difference the claim is about lies inside its 95 % interval.")
    w("")


def claims_section(w, points, committed):
    """The claims table (claims.py) and how many of its verdicts chance alone would turn."""
    w("## The paper's claims beside ours")
    w("")
    cl = claims.claims(points, committed)
    for line in tables.claims_table(claims.ENGINES, cl):
        w(line)
    w("")
    n_verdicts, n95 = claims.verdict_count(cl)
    w(f"**Multiplicity.** The table holds {n_verdicts} verdicts, {n95} of them at 95 % (the "
      "others rest on a criterion their claim states): about "
      f"{0.05 * n95:.0f} of those would differ by chance alone were every claim true, so "
      "a single \"differs\" near its interval's edge is weak evidence on its own. The table "
      "of alpha + D below repeats the verdicts of its row.")
    w("")


def lammps_note(w, done):
    """What the LAMMPS path runs, and whether its points are as long as the reference DEM's."""
    lam = [p for p in done if p["engine"] == "lammps"]
    if not lam:
        return
    segs = ", ".join(f"M = {p['M']} at T = {float(p['T']):g}" for p in lam)
    dem_m = max(int(p["M"]) for p in done if p["engine"] == "dem")
    shorter = [p for p in lam if int(p["M"]) < dem_m]
    length = (f"some of its points have fewer segments than the reference DEM's M = {dem_m} "
              f"({segs}), so their errors are larger" if shorter else
              f"its points have the reference DEM's length ({segs})")
    w("The LAMMPS path runs the paper's contact law with LAMMPS's velocity Verlet and "
      f"K = 10 diameter classes (docs/lammps.md); {length}.")
    w("")


def figures_of_the_top(w, figs, img, rel, points):
    """Figs. 2, 3 and 4: x_top(t) at H = 110, its spectra, and alpha against H and T."""
    f2 = figures.figure_xtop(figs.get("fig2_T2"), figs.get("fig2_T80"),
                             os.path.join(img, "fig2.png"))
    if f2:
        w(f"![Fig. 2]({rel(f2)})")
    else:
        w("Fig. 2 (x_top(t) at H = 110, T = 2 and 80): not run yet.")
    w("")
    pa, pb = figs.get("fig2_T2"), figs.get("fig2_T80")
    f3 = figures.figure_spectra(
        [(os.path.join(pa["dir"], "spectrum_x_top.tsv") if pts.have(pa, "spectrum_x_top.tsv")
          else None, "T = 2", "#1f4e9c"),
         (os.path.join(pb["dir"], "spectrum_x_top.tsv") if pts.have(pb, "spectrum_x_top.tsv")
          else None, "T = 80", "#b5371f")],
        "Fig. 3: S(f) of x_{top} at H = 110", os.path.join(img, "fig3.png"),
        refs=((-1, 2e-3, "f^{-1}", 0), (-2, 3e-3, "f^{-2}", 1)),
        ranges=[(x["fit_fmin"], x["fit_fmax"], col, f"fit range, T = {fnum(q['T'])}")
                for q, col in ((pa, "#1f4e9c"), (pb, "#b5371f"))
                if q and q["summary"] for x in [pts.spectrum(q)]])
    w(f"![Fig. 3]({rel(f3)})" if f3 else "Fig. 3 (S(f) at H = 110): not run yet.")
    w("")
    f4a = figures.figure_alpha(
        points, "H", 2, os.path.join(img, "fig4a.png"),
        "set arrow from graph 0, first -1 to graph 1, first -1 nohead dt 2 lc rgb 'black'\n"
        "set label 'dashed line: the paper, alpha near -1 at T = 2, insensitive to H' "
        "at graph 0.02, graph 0.04")
    w(f"![Fig. 4(a)]({rel(f4a)})" if f4a else "Fig. 4(a): not run yet.")
    w("")
    f4b = figures.figure_alpha(
        points, "T", 20, os.path.join(img, "fig4b.png"),
        "set object 1 rect from 10, first -1.46 to 60, first -1.40 fc rgb '#dddddd' fs solid 0.6 "
        "noborder behind\n"
        "set label 'grey band: the paper, plateau -1.43 ± 0.03 (10 < T < 60)' "
        "at graph 0.35, graph 0.05\n"
        "set arrow from 2, first -1 to 3, first -1 nohead lw 2 lc rgb 'black'\n"
        "set label 'paper: -1' at 1.62, first -1.12")
    w(f"![Fig. 4(b)]({rel(f4b)})" if f4b else "Fig. 4(b): not run yet.")
    w("")


def figures_of_the_switching(w, figs, img, rel, committed):
    """Figs. 5 to 7: the spectra of K_l and K(t) beside x_top's, P(K = -1 | x_top), x_top(t)
    with K(t), and the waiting times."""
    p5 = figs.get("fig5")
    if pts.have(p5, "spectrum_x_top.tsv"):
        x_top = (os.path.join(p5["dir"], "spectrum_x_top.tsv"), "x_{top}", "#1f4e9c")
        at = f"T = {fnum(p5['T'])}, H = {fnum(p5['H'])}"
        f5 = figures.figure_spectra(
            [x_top, (os.path.join(p5["dir"], "spectrum_K_l.tsv"), "K_l (log-binned)", "#b5371f")],
            f"Fig. 5: S(f) of x_{{top}} and K_l, {at}", os.path.join(img, "fig5.png"),
            refs=((-1, 2e-3, "f^{-1}"),))
        w(f"![Fig. 5]({rel(f5)})")
        w("")
        f6 = figures.figure_spectra(
            [x_top, (os.path.join(p5["dir"], "spectrum_K.tsv"), "K(t) (log-binned)", "#2e8b57")],
            f"Fig. 6: S(f) of x_{{top}} and K(t), {at}", os.path.join(img, "fig6.png"),
            refs=((-1, 2e-3, "f^{-1}"),))
        w(f"![Fig. 6]({rel(f6)})")
        w("")
        fc = figures.figure_conditional(p5, os.path.join(img, "conditional.png"))
        if fc:
            w(f"![P(K = -1 | x_top)]({rel(fc)})")
            w("")
        fk = figures.figure_k_xtop(p5, series.point_series(committed, p5, p5["Ts"]),
                                   os.path.join(img, "k_xtop.png"), img)
        if fk:
            w(f"![x_top(t) and K(t)]({rel(fk)})")
            w("")
    else:
        w("Figs. 5, 6 and P(K = -1 | x_top) (T = 2, H = 20): not run yet.")
        w("")
    f7 = figures.figure_waiting(figs.get("fig7"), os.path.join(img, "fig7.png"))
    w(f"![Fig. 7]({rel(f7)})" if f7 else "Fig. 7 (p(tau') at T = 2, H = 40): not run yet.")
    w("")


def parts_section(w, points):
    """alpha of x_top in parts of the fit range (the H dependence)."""
    w("## The shape of S(f) over the fit range")
    w("")
    w("alpha fitted on the parts of the fit range separately by sandpile-analyze (least "
      "squares on every frequency of the part, as the main fit; ± the error rule of alpha, "
      "the SD of the single-segment fits / sqrt(M), as every fit on this page), for the "
      "points at T = 2, with "
      "the height of the top, the spread of x_top and the fraction of consecutive samples "
      "(1 time unit apart) whose x_top differ by more than 2 diameters:")
    w("")
    for line in tables.parts_table(points):
        w(line)
    w("")


def main(argv):
    """The script: writes the page and its figures (see the module's docstring)."""
    a = parse_args(argv)
    committed = a.results  # where the archives are (--from-archives analyses a copy)
    if a.from_archives:
        work = tempfile.mkdtemp(prefix="from-archives-")
        a.results = analyze_point.rederive_results(
            a.results, os.path.join(a.build, "bin", "sandpile-analyze"), work)[0]
    with open(a.config) as f:
        cfg = yaml.safe_load(f)
    img = a.img or os.path.join(os.path.dirname(a.out) or ".", "img", "reproduction")
    os.makedirs(img, exist_ok=True)
    rel = lambda path: os.path.relpath(path, os.path.dirname(a.out) or ".")
    points = pts.load(pts.expand(cfg), a.results)
    by_pid = {p["pid"]: p for p in points}
    figs = {k: by_pid.get(v) for k, v in cfg.get("figures", {}).items()}
    done = [p for p in points if p["summary"]]
    L = []
    w = L.append
    segment_means = segment_fit_means(points, committed)
    preamble(w, a.config, points, committed)
    protocol(w, cfg)
    two_estimators(w, points, segment_means)
    claims_section(w, points, committed)
    alpha_plus_d(w, points)
    lammps_note(w, done)
    w("## Every point")
    w("")
    L.extend(tables.point_table(points, segment_means))
    w("")
    w("## Figures")
    w("")
    figures_of_the_top(w, figs, img, rel, points)
    figures_of_the_switching(w, figs, img, rel, committed)
    parts_section(w, points)
    discussion(w, cfg, points)
    text = "\n".join(L) + "\n"
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, a.out)
    print(f"report: wrote {a.out} ({len(done)}/{len(points)} points)")


if __name__ == "__main__":
    main(sys.argv)
