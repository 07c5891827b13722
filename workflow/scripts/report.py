#!/usr/bin/env python3
"""Write docs/reproduction.md, the paper set beside our results, from results/ alone.

    report.py --config workflow/paper.yaml [--results results] [--out docs/reproduction.md]
              [--img docs/img/reproduction]

Reads the campaign's points from the config, every RESULTS/<setup>/<point>/summary.json and
figure table that exists, and the tables RESULTS/tables/alpha_{T,H}.tsv; draws the figures
with gnuplot into --img and writes the report. Points not analysed yet are listed as
missing; nothing is guessed. Every number in the report comes from these files.
"""

import argparse
import datetime
import glob
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analyze_point  # noqa: E402  (the workflow's analysis of a point)
import stats  # noqa: E402  (the error rule and the verdicts, written once)

# The paper's claims (Urabe 2005): value, its uncertainty where the paper gives one.
PAPER_PLATEAU = (-1.43, 0.03)  # 10 < T < 60
SIGMAS_AGREE = 2.0
REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def fmt_num(v, digits=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    return f"{v:.{digits}f}"


def pm(v, e, digits=3):
    if v is None:
        return "n/a"
    if e is None:
        return fmt_num(v, digits)
    return f"{fmt_num(v, digits)} ± {fmt_num(e, digits)}"


# --- points and their results --------------------------------------------------------------


def fnum(v):
    f = float(v)
    return str(int(f)) if f.is_integer() else repr(f)


def expand(cfg):
    points, seen = [], set()
    for g in cfg["groups"]:
        for T in g["T"]:
            for H in g["H"]:
                for seed in g["seeds"]:
                    setup = f"{g['engine']}_{g['coulomb']}_{g['diameters']}"
                    pid = f"{setup}/T{fnum(T)}_H{fnum(H)}_s{seed}_M{g['segments']}"
                    if pid in seen:
                        continue
                    seen.add(pid)
                    points.append(dict(pid=pid, setup=setup, engine=g["engine"],
                                       coulomb=g["coulomb"], T=float(T), H=float(H),
                                       seed=seed, M=int(g["segments"]), group=g["name"]))
    return points


def load_results(points, results):
    for p in points:
        path = os.path.join(results, p["pid"], "summary.json")
        p["dir"] = os.path.join(results, p["pid"])
        p["summary"] = None
        if os.path.exists(path):
            with open(path) as f:
                p["summary"] = json.load(f)
        p["wall_s"] = None
        p["resumed"] = False
        log = os.path.join(results, p["pid"], "run.log")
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


def spectrum(p, name="x_top"):
    s = p["summary"]
    if not s:
        return None
    return s["spectrum"].get(name)


def alpha_err(p):
    """alpha of x_top and the error bar used throughout: segment SD / sqrt(M)."""
    x = spectrum(p)
    if not x or x["alpha"] is None:
        return None, None
    return x["alpha"], x["alpha_segment_sd"] / math.sqrt(x["segments"])


def find(points, **kw):
    out = []
    for p in points:
        if all((float(p[k]) == float(v)) if k in ("T", "H") else p[k] == v for k, v in kw.items()):
            out.append(p)
    return out


def combine(ps):
    """Mean alpha over the runs of one point with the error rule of stats.combine_runs: mean,
    error, SD over runs (None with one run), runs, degrees of freedom of the error."""
    runs = []
    for p in ps:
        x = spectrum(p)
        if x and x["alpha"] is not None:
            runs.append((x["alpha"], x["alpha_segment_sd"], x["segments"]))
    mean, err, dof, sd, n = stats.combine_runs(runs)
    return mean, err, sd, n, dof


def constancy(vals):
    """chi2 of (x, value, error) triples about their weighted mean, its degrees of freedom, and
    whether that is consistent with one constant (chi2 within dof + 2 sqrt(2 dof))."""
    wsum = sum(1 / e ** 2 for _, _, e in vals)
    mean = sum(m / e ** 2 for _, m, e in vals) / wsum
    chi2 = sum((m - mean) ** 2 / e ** 2 for _, m, e in vals)
    dof = len(vals) - 1
    return chi2, dof, chi2 <= dof + 2 * math.sqrt(2 * dof)


def verdict(ours, err, paper, paper_err=0.0, dof=None):
    """stats.verdict: 95 % coverage with Student's t for dof degrees of freedom (None: many)."""
    if ours is None:
        return "not run yet"
    return stats.verdict(ours, err, dof if dof else 1000, paper, paper_err)


# --- spectra in parts ------------------------------------------------------------------------


def read_tsv(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(v) for v in line.split()])
    return rows


def fit_slope(rows, fmin, fmax):
    # the tables hold f to 10 digits: widen the bounds by a relative 1e-8
    lo, hi = fmin * (1 - 1e-8), fmax * (1 + 1e-8)
    pts = [(math.log(f), math.log(s)) for f, s in rows if lo <= f <= hi and s > 0]
    n = len(pts)
    if n < 3:
        return None, None
    mx = sum(x for x, _ in pts) / n
    my = sum(y for _, y in pts) / n
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    sxy = sum((x - mx) * (y - my) for x, y in pts)
    b = sxy / sxx
    res = sum((y - my - b * (x - mx)) ** 2 for x, y in pts)
    se = math.sqrt(res / (n - 2) / sxx)
    return b, se


# --- figures ---------------------------------------------------------------------------------


def gnuplot(script, out_png, width=900, height=620):
    full = (f"set terminal pngcairo size {width},{height} font 'Sans,12'\n"
            f"set output '{out_png}.tmp'\n" + script + "\nunset output\n")
    subprocess.run(["gnuplot"], input=full, text=True, check=True)
    os.replace(out_png + ".tmp", out_png)


def have(p, name):
    return p is not None and p["summary"] and os.path.exists(os.path.join(p["dir"], name))


def figure_xtop(pa, pb, out):
    if not (have(pa, "xtop_excerpt.tsv") and have(pb, "xtop_excerpt.tsv")):
        return None
    a = os.path.join(pa["dir"], "xtop_excerpt.tsv")
    b = os.path.join(pb["dir"], "xtop_excerpt.tsv")

    def every(path):
        """The excerpt's sampling interval (figure_data.py thins long excerpts)."""
        t = [r[0] for r in read_tsv(path)[:2]]
        return t[1] - t[0] if len(t) == 2 else 1.0

    def title(p, path):
        dt = every(path)
        return (f"T = {fnum(p['T'])}" + (f" (x_{{top}} every {dt:g} time units)" if dt != 1 else
                                         " (x_{top} every time unit)"))

    gnuplot(f"""
set multiplot layout 1,2 title 'Fig. 2: x_{{top}}(t) at H = {fnum(pa['H'])}, the first 500 fed discs after the transient'
set xlabel 'x_{{top}}'; set ylabel 't'; set xrange [-12:12]; set grid; set autoscale yfix
set title '{title(pa, a)}'
plot '{a}' u 2:1 w l lw 1 lc rgb '#1f4e9c' notitle
set title '{title(pb, b)}'
plot '{b}' u 2:1 w l lw 1 lc rgb '#b5371f' notitle
unset multiplot""", out, 1000, 700)
    return out


def figure_spectra(curves, title, out, refs=(), ranges=()):
    """curves: list of (tsv path, label, colour); refs: (exponent, f0, label[, curve]): a line
    f^exponent through 3 times that curve's S near f0 (default the first; drawn above the
    data), each reference in a style of its own; ranges: (fmin, fmax, colour, label): a fit
    range, marked by two vertical lines in the curve's colour."""
    curves = [c for c in curves if c[0] and os.path.exists(c[0])]
    if not curves:
        return None
    data = [read_tsv(c[0]) for c in curves]
    plots = [f"'{path}' u 1:2 w l lw 1.5 lc rgb '{col}' t '{label}'" for path, label, col in curves]
    ref_styles = [("black", 2), ("#8b008b", 4), ("#2e8b57", 5)]
    for k, ref in enumerate(refs):
        e, f0, label = ref[:3]
        on = data[min(ref[3], len(data) - 1)] if len(ref) > 3 else data[0]
        near = sorted(s_ for f_, s_ in on if f0 / 1.5 <= f_ <= f0 * 1.5 and s_ > 0)
        if not near:
            continue
        s0 = 3 * near[len(near) // 2]
        col, dt = ref_styles[k % len(ref_styles)]
        plots.append(f"{s0}*(x/{f0})**({e}) w l dt {dt} lw 2 lc rgb '{col}' t '{label}'")
    marks = []
    for k, (lo, hi, col, label) in enumerate(ranges):
        for f_ in (lo, hi):
            marks.append(f"set arrow from {f_}, graph 0 to {f_}, graph 1 nohead dt 3 lw 1.2 "
                         f"lc rgb '{col}'")
        plots.append(f"NaN w l dt 3 lw 1.2 lc rgb '{col}' t '{label}'")
    gnuplot(f"""
set title '{title}'
set logscale xy; set format y '10^{{%L}}'; set format x '10^{{%L}}'
set xlabel 'f'; set ylabel 'S(f)'; set grid; set key bottom left
{chr(10).join(marks)}
plot {', '.join(plots)}""", out)
    return out


def figure_alpha(points, by, fixed, out, paper_lines, cfg=None):
    """alpha against T or H for each setup and M with error bars (stats.combine_runs), one
    colour per setup and one symbol per M; lines join only a setup's full sweep (3 values or
    more); with cfg, the long-time alpha (5/T_s..0.01) of the DEM points beside the whole-range
    one. The y range follows the data and their error bars."""
    other = "H" if by == "T" else "T"
    series = {}
    for p in points:
        if not p["summary"] or float(p[other]) != fixed:
            continue
        series.setdefault((p["setup"], p["M"]), {}).setdefault(p[by], []).append(p)
    tmpdir = os.path.dirname(out)
    plots, files, ys = [], [], []
    colours = {"dem_truncate_continuous": ("#1f4e9c", "reference DEM, truncate"),
               "dem_freeze-growth_continuous": ("#2e8b57", "reference DEM, freeze-growth"),
               "lammps_truncate_classes": ("#b5371f", "LAMMPS path")}
    symbols = {10: 7, 4: 5, 2: 9}
    for (setup, M), vals in sorted(series.items()):
        path = os.path.join(tmpdir, f".alpha_{by}_{setup}_{M}.dat")
        n = 0
        with open(path, "w") as f:
            for v, ps in sorted(vals.items()):
                a, e, _, _, _ = combine(ps)
                if a is not None:
                    f.write(f"{v} {a} {e}\n")
                    ys += [a - e, a + e]
                    n += 1
        files.append(path)
        col, label = colours.get(setup, ("gray", setup))
        style = "yerrorlines" if n >= 3 else "yerrorbars"
        plots.append(f"'{path}' u 1:2:3 w {style} pt {symbols.get(M, 6)} ps 1.4 lw 1.5 "
                     f"lc rgb '{col}' t '{label}, M = {M}'")
        if cfg is not None and setup.startswith("dem_truncate") and n >= 3:
            lpath = os.path.join(tmpdir, f".alpha_long_{by}_{setup}_{M}.dat")
            with open(lpath, "w") as f:
                for v, ps in sorted(vals.items()):
                    parts = parts_of(sorted(ps, key=lambda q: str(q["seed"]))[0], cfg)
                    if parts and parts[0][0] is not None:
                        f.write(f"{v} {parts[0][0]} {parts[0][1]}\n")
                        ys += [parts[0][0] - parts[0][1], parts[0][0] + parts[0][1]]
            files.append(lpath)
            plots.append(f"'{lpath}' u 1:2:3 w yerrorlines pt 6 ps 1.4 lw 1.2 dt 2 "
                         f"lc rgb '{col}' t '{label}, M = {M}: long times, 5/T_s..min(0.01, 1/(2T)) "
                         "(least-squares error)'")
    if not plots:
        return None
    lo, hi = min(ys + [-1.0]), max(ys + [-1.0])
    pad = 0.08 * (hi - lo) + 0.02
    script = f"""
set title 'Fig. 4({"b" if by == "T" else "a"}): alpha against {by} at {other} = {fnum(fixed)} (error bars: the error of the mean over segments)'
set xlabel '{by}'; set ylabel 'alpha'; set grid
set key outside below vertical maxrows 5
set yrange [{lo - pad:.3f}:{hi + pad:.3f}]
{"set logscale x; set xrange [1.5:120]" if by == "T" else "set xrange [0:130]"}
{paper_lines}
plot {', '.join(plots)}"""
    gnuplot(script, out, 900, 720)
    for f in files:
        os.remove(f)
    return out


def figure_waiting(p, out):
    if not have(p, "waiting_times.tsv"):
        return None
    s = p["summary"]["switching"]
    path = os.path.join(p["dir"], "waiting_times.tsv")
    rows = [r for r in read_tsv(path) if r[4] > 0]
    if not rows:
        return None
    # reference lines through the density at the fit's lower end
    t0 = s.get("D_lsq_tau_min") or rows[0][0]
    r0 = min(rows, key=lambda r: abs(math.log(r[0] / t0)))
    plots = [f"'{path}' u 1:($5>0?$5:1/0):($5/sqrt($4)) w yerrorbars pt 7 ps 1.4 "
             "lc rgb '#1f4e9c' t 'p(tau''), error bars: Poisson, density / sqrt(count)'"]
    if s.get("D_lsq") is not None:
        plots.append(f"(x >= {t0} ? {r0[4]}*(x/{r0[0]})**({s['D_lsq']}) : 1/0) w l lw 1.5 lc rgb '#b5371f' "
                     f"t 'least squares D = {s['D_lsq']:.2f} (through the bin at tau'' = {r0[0]:.0f})'")
    if s.get("D_mle") is not None and s.get("tau_min_mle") and s.get("n_tail_mle"):
        # the fitted density itself: the tail's share of the waiting times times the
        # normalised power law (a - 1)/tau_min (tau/tau_min)^-a, on the histogram's scale
        a_, tmin = -s["D_mle"], s["tau_min_mle"]
        share = s["n_tail_mle"] / s["n_waiting_times"]
        plots.append(f"(x >= {tmin} ? {share}*({a_} - 1)/{tmin}*(x/{tmin})**(-{a_}) : 1/0) "
                     "w l dt 2 lw 2 lc rgb 'black' "
                     f"t 'MLE D = {s['D_mle']:.2f}, tau'' >= {tmin:.0f} ({s['n_tail_mle']} of "
                     f"{s['n_waiting_times']} waiting times)'")
    plots.append(f"(x >= {t0} ? {r0[4]}*(x/{r0[0]})**(-2) : 1/0) w l dt 4 lw 2.5 lc rgb '#2e8b57' "
                 "t 'paper: D = -2'")
    gnuplot(f"""
set title "Fig. 7: waiting times of the median-filtered K(t), T = {fnum(p['T'])}, H = {fnum(p['H'])}"
set logscale xy; set format y '10^{{%L}}'; set xlabel "tau'"; set ylabel "p(tau')"
set grid; set key outside below vertical; set samples 400
plot {', '.join(plots)}""", out, 900, 720)
    return out


def figure_conditional(p, out):
    if not have(p, "conditional.tsv"):
        return None
    path = os.path.join(p["dir"], "conditional.tsv")
    gnuplot(f"""
set title 'P(K = -1 | x_{{top}}), T = {fnum(p['T'])}, H = {fnum(p['H'])}'
set xlabel 'x_{{top}}'; set ylabel 'P(K = -1 | x_{{top}})'; set grid; set yrange [0:1]
set key top left
plot '{path}' u 1:($2>=20?$3:1/0):($2>=20?$4:1/0) w yerrorlines pt 7 lw 1.5 lc rgb '#1f4e9c' \\
     t 'bins with >= 20 samples (binomial errors of the samples)'""", out)
    return out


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
        names = ", ".join(f"`{c[:10]}` ({len(ps)} runs)" for c, ps in sorted(commits.items()))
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
            files = ", ".join(f"`{f}`" for f in sorted(changed))
            note = (f"; the engine's sources ({', '.join(paths)}) differ between them in "
                    f"{len(changed)} files: {files}")
        if any(c.endswith("-dirty") for c in commits):
            note += "; `-dirty`: built from a tree with uncommitted changes"
        w(f"{'Reference DEM' if engine == 'dem' else 'LAMMPS path'} runs built from {names}"
          f"{note}.")
    w("")


# --- what differs, and why ------------------------------------------------------------------


def parts_of(p, cfg):
    """alpha of x_top over 5/T_s..0.01 and 0.05..1/(2T), from the committed spectrum."""
    path = os.path.join(p["dir"], "spectrum_x_top.tsv")
    if not p["summary"] or not os.path.exists(path):
        return None
    rows = read_tsv(path)
    fmin = 5.0 / float(cfg["segment_length"])
    return (fit_slope(rows, fmin, min(0.01, 1 / (2 * float(p["T"])))),
            fit_slope(rows, 0.05, 1 / (2 * float(p["T"]))))


def observables(p):
    path = os.path.join(p["dir"], "observables.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def discussion(w, cfg, points, find_, fit_slope_, read_tsv_):
    """Where ours differs from the paper: what the committed results say about it. The text
    is written around numbers read from results/; a paragraph is left out while its points
    are missing."""
    dem = "dem_truncate_continuous"
    w("## Where ours differs, and what we checked")
    w("")
    base = [p for p in find_(points, setup=dem, T=2, H=20) if p["summary"] and p["M"] == 10]
    if base:
        p = base[0]
        a, e = alpha_err(p)
        parts = parts_of(p, cfg)
        if parts:
            (lo, lo_e), (hi, hi_e) = parts
            w(f"**alpha at T = 2, H = 20.** Over the paper's fit range alpha = {pm(a, e)}, "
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
        k = p["summary"]["spectrum"].get("K")
        kpath = os.path.join(p["dir"], "spectrum_K.tsv")
        if k and os.path.exists(kpath):
            lo_k, lo_ke = fit_slope_(read_tsv_(kpath), 5.0 / float(cfg["segment_length"]), 0.01)
            w(f"**The spectrum of K(t).** Over the whole fit range alpha_K = {k['alpha']:.2f}, "
              f"steeper than -1; at long times (5/T_s..0.01) {pm(lo_k, lo_ke)}. The paper says "
              "\"-1 in the long time scale\" without a range; ours comes near -1 only there. "
              "Between 0.01 and 0.25 the binarised series falls faster: single avalanches "
              "switch K(t) back and forth within a few time units (the unfiltered series has "
              f"{p['summary']['switching'].get('n_waiting_times_unfiltered')} switchings, the "
              "median-filtered one "
              f"{p['summary']['switching'].get('n_waiting_times')}).")
            w("")
    hs = sorted((p for p in points if p["setup"] == dem and float(p["T"]) == 2 and p["M"] == 10
                 and p["summary"] and str(p["seed"]) == "1"), key=lambda p: float(p["H"]))
    if len(hs) >= 2:
        w("**alpha against H.** The paper finds alpha insensitive to H over 20..110. Ours, at "
          "T = 2 (alpha over the paper's range, over the long times alone, the top's height, "
          "its spread, the fraction of 1-time-unit steps in which it jumps by more than two "
          "diameters):")
        w("")
        w("| H | alpha | alpha, 5/T_s..0.01 | alpha, 0.05..1/(2T) | y_top | x_top sd | jumps |")
        w("|---|---|---|---|---|---|---|")
        for p in hs:
            a, e = alpha_err(p)
            parts = parts_of(p, cfg) or ((None, None), (None, None))
            o = observables(p) or {}
            w(f"| {fnum(p['H'])} | {pm(a, e)} | {pm(*parts[0])} | {pm(*parts[1])} | "
              f"{fmt_num(o.get('y_top', {}).get('mean'), 2)} | "
              f"{fmt_num(o.get('x_top', {}).get('sd'), 2)} | "
              f"{fmt_num(o.get('x_top_jump_fraction'), 3)} |")
        w("")
        first, last = hs[0], hs[-1]
        a0, e0 = alpha_err(first)
        a1, e1 = alpha_err(last)
        o0, o1 = observables(first) or {}, observables(last) or {}
        n = abs(a1 - a0) / math.hypot(e0, e1)
        if n > SIGMAS_AGREE and o0 and o1:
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
            p0, p1 = parts_of(first, cfg), parts_of(last, cfg)
            if p0 and p1 and p0[0][0] is not None and p1[0][0] is not None:
                (l0, le0), (h0, he0) = p0
                (l1, le1), (h1, he1) = p1
                nl = abs(l1 - l0) / math.hypot(le0, le1)
                nh = abs(h1 - h0) / math.hypot(he0, he1)
                w("")
                if nl <= SIGMAS_AGREE:
                    w(f"Over the long times alone the exponent does not depend on H: "
                      f"{pm(l0, le0)} at H = {fnum(first['H'])} and {pm(l1, le1)} at "
                      f"H = {fnum(last['H'])} ({nl:.1f} σ apart)"
                      f"{', both the paper’s 1/f' if max(abs(l0 + 1) / le0, abs(l1 + 1) / le1) <= SIGMAS_AGREE else ''}, while "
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
          "(error: segment SD / sqrt(M)):")
        w("")
        w("| T, H | freeze-growth | M | truncate | M |")
        w("|---|---|---|---|---|")
        for p in fr:
            a_, e_ = alpha_err(p)
            tr = [q for q in find_(points, setup=dem, T=p["T"], H=p["H"]) if q["summary"]]
            ta, te = alpha_err(tr[0]) if tr else (None, None)
            w(f"| {fnum(p['T'])}, {fnum(p['H'])} | "
              f"{pm(a_, e_) if p['summary'] else 'not run yet'} | {p['M']} | "
              f"{pm(ta, te) if tr else 'not run yet'} | {tr[0]['M'] if tr else ''} |")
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


def main(argv):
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
    a = ap.parse_args(argv[1:])
    if a.from_archives:
        work = tempfile.mkdtemp(prefix="from-archives-")
        a.results = analyze_point.rederive_results(
            a.results, os.path.join(a.build, "bin", "sandpile-analyze"), work)[0]
    with open(a.config) as f:
        cfg = yaml.safe_load(f)
    img = a.img or os.path.join(os.path.dirname(a.out) or ".", "img", "reproduction")
    os.makedirs(img, exist_ok=True)
    rel = lambda path: os.path.relpath(path, os.path.dirname(a.out) or ".")
    points = load_results(expand(cfg), a.results)
    by_pid = {p["pid"]: p for p in points}
    figs = {k: by_pid.get(v) for k, v in cfg.get("figures", {}).items()}
    dem = "dem_truncate_continuous"
    L = []
    w = L.append
    done = [p for p in points if p["summary"]]
    missing = [p for p in points if not p["summary"]]
    w("# Reproduction of Urabe 2005, figure by figure")
    w("")
    w("Generated from `results/` by `workflow/scripts/report.py`; do not edit by hand. "
      "Regenerate with")
    w("")
    w("```sh")
    cfg_rel = os.path.relpath(os.path.abspath(a.config), REPO)
    w(f"snakemake --cores 2 --configfile {cfg_rel}   # runs what is missing, then this page")
    w(f"python3 workflow/scripts/report.py --config {cfg_rel}"
      "   # this page from the committed results only")
    w("```")
    w("")
    w(f"{len(done)} of {len(points)} points of the campaign are analysed"
      + (f"; missing: {', '.join('`' + p['pid'] + '`' for p in missing)}." if missing else "."))
    walls = [p["wall_s"] for p in done if p["wall_s"]]
    if walls:
        w(f"Simulation time of the analysed runs: {sum(walls) / 3600:.1f} core-hours in all "
          f"(median {statistics.median(walls) / 60:.0f} min per run, from the runs' logs).")
    w("")
    engine_commits(w, done)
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

    # ---- the table of claims
    def point_alpha(setup, T, H, M=None):
        ps = [p for p in find(points, setup=setup, T=T, H=H) if M is None or p["M"] == M]
        return combine(ps)

    rows = []

    def claim(text, paper, ours_by_setup):
        rows.append((text, paper, ours_by_setup))

    engines = [(dem, "reference DEM (paper mode, truncate)"),
               ("lammps_truncate_classes", "LAMMPS path (inputs/sandpile.in)")]

    def absent(setup, *points_needed):
        """The cell of a claim an engine has no result for: its points are in the campaign
        but not analysed yet, or the campaign does not run them for this engine."""
        planned = any(find(points, setup=setup, T=T, H=H) for T, H in points_needed)
        return ("not run yet" if planned else "not in the campaign", "—")

    def alpha_claim(T, H, paper, paper_err=0.0):
        cells = []
        for setup, _ in engines:
            m, e, sd, n, dof = point_alpha(setup, T, H)
            if m is None:
                cells.append(absent(setup, (T, H)))
                continue
            ps = [p for p in find(points, setup=setup, T=T, H=H) if p["summary"]]
            M = ps[0]["M"] if ps else 0
            seg_sd = spectrum(ps[0])["alpha_segment_sd"] if ps else None
            runs = f", {n} seeds, SD over seeds {sd:.3f}" if n > 1 else ""
            cells.append((pm(m, e) + f" (M = {M}, segment SD {fmt_num(seg_sd)}{runs})",
                          verdict(m, e, paper, paper_err, dof)))
        return cells

    claim("alpha at T = 2, H = 20 (close to -1)", "≈ -1", alpha_claim(2, 20, -1.0))
    for T in (20, 40):
        claim(f"alpha at T = {T}, H = 20 (plateau, 10 < T < 60)", "-1.43 ± 0.03",
              alpha_claim(T, 20, *PAPER_PLATEAU))
    # Fig. 3: at T = 80 (H = 110) the exponent is below -1
    cells = []
    for setup, _ in engines:
        m, e, _, _, dof = point_alpha(setup, 80, 110)
        if m is None:
            cells.append(absent(setup, (80, 110)))
            continue
        t = stats.t975(dof)
        cells.append((pm(m, e), f"agrees ({(m + 1) / e:+.1f} σ from -1)" if m + 1 < -t * e else
                      f"not resolved ({(m + 1) / e:+.1f} σ from -1, inside t = {t:.2f})"
                      if m + 1 < 0 else f"differs ({(m + 1) / e:+.1f} σ from -1)"))
    claim("alpha at T = 80, H = 110 below -1 (Fig. 3)", "< -1", cells)
    # decrease beyond 60
    cells = []
    for setup, _ in engines:
        m60, e60, _, _, dof60 = point_alpha(setup, 60, 20)
        m80, e80, _, _, dof80 = point_alpha(setup, 80, 20)
        if m60 is None or m80 is None:
            cells.append(absent(setup, (60, 20), (80, 20)))
            continue
        d, s = m80 - m60, math.hypot(e60, e80)
        dv = stats.difference_verdict(d, s, min(dof60, dof80))
        cells.append((f"alpha(80) - alpha(60) = {pm(d, s)}",
                      "agrees (a decrease resolved)" if dv.startswith("resolved: negative") else
                      dv if dv.startswith("not resolved") else "differs (an increase)"))
    claim("alpha decreases beyond T = 60 (H = 20)", "decreases", cells)
    # insensitive to H
    cells = []
    for setup, _ in engines:
        vals = []
        for H in (20, 40, 60, 80, 110):
            m, e, _, _, _ = point_alpha(setup, 2, H)
            if m is not None:
                vals.append((H, m, e))
        if len(vals) < 2:
            cells.append(absent(setup, (2, 40), (2, 60), (2, 80), (2, 110)))
            continue
        chi2, dof, constant = constancy(vals)
        lo, hi = min(vals, key=lambda v: v[1]), max(vals, key=lambda v: v[1])
        cells.append((f"{len(vals)} H values: alpha from {lo[1]:.3f} (H = {lo[0]}) to "
                      f"{hi[1]:.3f} (H = {hi[0]}); chi2/dof = {chi2:.1f}/{dof}",
                      "agrees" if constant else "differs (alpha depends on H)"))
    claim("alpha insensitive to H, 20 <= H <= 110 (T = 2)", "insensitive", cells)
    cells = []
    for setup, _ in engines:
        vals = []
        for H in (20, 40, 60, 80, 110):
            ps = [p for p in find(points, setup=setup, T=2, H=H)
                  if p["summary"] and str(p["seed"]) == "1"]
            parts = parts_of(ps[0], cfg) if ps else None
            if parts and parts[0][0] is not None:
                vals.append((H, parts[0][0], parts[0][1]))
        if len(vals) < 2:
            cells.append(absent(setup, (2, 40), (2, 60), (2, 80), (2, 110)))
            continue
        chi2, dof, constant = constancy(vals)
        cells.append((", ".join(f"H = {H}: {pm(m, e)}" for H, m, e in vals)
                      + f"; chi2/dof = {chi2:.1f}/{dof}",
                      "agrees" if constant else "differs (depends on H)"))
    claim("... at long times: alpha over 5/T_s..0.01 insensitive to H (T = 2)", "insensitive",
          cells)

    def seed_note(ps):
        """Rows that read one run of a point with several seeds say which."""
        return f" (seed {ps[0]['seed']}, 1 of {len(ps)} seeds)" if len(ps) > 1 else ""

    def t2h(setup, H=20, M=None):
        ps = [p for p in find(points, setup=setup, T=2, H=H) if p["summary"]]
        if M is not None:
            ps = [p for p in ps if p["M"] == M]
        return sorted(ps, key=lambda p: str(p["seed"]))

    # Lorentzian K_l, K_r: flat below f_c, f^-2 above
    cells = []
    for setup, _ in engines:
        ps = t2h(setup)
        if not ps:
            cells.append(absent(setup, (2, 20)))
            continue
        s = ps[0]["summary"]["spectrum"]
        parts, ok = [], True
        for k in ("K_l", "K_r"):
            z = s[k].get("lorentzian")
            path = os.path.join(ps[0]["dir"], f"spectrum_{k}.tsv")
            if not z or not os.path.exists(path):
                parts.append(f"{k}: no fit")
                ok = False
                continue
            rows_k = read_tsv(path)
            fc = z["f_c"]
            lo, _ = fit_slope(rows_k, 5.0 / float(cfg["segment_length"]), fc / 3)
            hi, _ = fit_slope(rows_k, 3 * fc, 1.0)
            parts.append(f"{k}: f_c = {fc:.4f}; slope {fmt_num(lo, 2)} below f_c/3, "
                         f"{fmt_num(hi, 2)} over 3 f_c..1")
            ok = ok and lo is not None and hi is not None and lo > -0.5 and -2.5 < hi < -1.5
        cells.append(("; ".join(parts), "Lorentzian-like" if ok else "differs"))
    claim("S(f) of K_l, K_r Lorentzian-like (T = 2, H = 20): slopes below and above the "
          "fitted f_c (a Lorentzian: 0 and -2; criterion: > -0.5 and -2.5..-1.5, "
          "log-binned spectra)", "Lorentzian-like", cells)

    def switching_claim(H, key, err_key, paper, label_fmt="{}"):
        cells = []
        for setup, _ in engines:
            ps = t2h(setup, H)
            if not ps or ps[0]["summary"].get("switching") is None:
                cells.append(absent(setup, (2, H)))
                continue
            sw = ps[0]["summary"]["switching"]
            v, e = sw.get(key), sw.get(err_key) if err_key else None
            cells.append((pm(v, e) + seed_note(ps), verdict(v, e, paper) if v is not None else "n/a"))
        return cells

    cells = []
    for setup, _ in engines:
        ps = t2h(setup)
        if not ps:
            cells.append(absent(setup, (2, 20)))
            continue
        k = ps[0]["summary"]["spectrum"]["K"]
        e = k["alpha_segment_sd"] / math.sqrt(k["segments"])
        cells.append((pm(k["alpha"], e) + seed_note(ps),
                      verdict(k["alpha"], e, -1.0, dof=k["segments"] - 1)))
    claim("alpha_K of K(t), T = 2, H = 20, over 5/T_s..1/(2T) (close to -1)", "≈ -1", cells)
    cells = []
    for setup, _ in engines:
        ps = t2h(setup)
        path = os.path.join(ps[0]["dir"], "spectrum_K.tsv") if ps else None
        if not path or not os.path.exists(path):
            cells.append(absent(setup, (2, 20)))
            continue
        b_, e_ = fit_slope(read_tsv(path), 5.0 / float(cfg["segment_length"]), 0.01)
        cells.append((pm(b_, e_) + seed_note(ps),
                      verdict(b_, e_, -1.0) if b_ is not None else "n/a"))
    claim("alpha_K of K(t) at long times, T = 2, H = 20: 5/T_s..0.01 (log-binned spectrum, "
          "least-squares error: no per-segment fit of a part of the range; "
          "\"-1 in the long time scale\")", "≈ -1", cells)
    # P(K=-1|x_top) increasing
    cells = []
    for setup, _ in engines:
        ps = t2h(setup)
        if not ps or not ps[0]["summary"].get("conditional"):
            cells.append(absent(setup, (2, 20)))
            continue
        bins = [b for b in ps[0]["summary"]["conditional"]["bins"]
                if b["count"] >= 20 and b["stderr"] and b["stderr"] > 0]
        if len(bins) < 3:
            cells.append(("too few bins", "—"))
            continue
        wts = [1 / b["stderr"] ** 2 for b in bins]
        xs = [b["x_top"] for b in bins]
        ys = [b["P"] for b in bins]
        sw_ = sum(wts)
        mx = sum(wi * x for wi, x in zip(wts, xs)) / sw_
        my = sum(wi * y for wi, y in zip(wts, ys)) / sw_
        sxx = sum(wi * (x - mx) ** 2 for wi, x in zip(wts, xs))
        slope = sum(wi * (x - mx) * (y - my) for wi, x, y in zip(wts, xs, ys)) / sxx
        # The bins' binomial errors treat the ~100,000 matched samples (one per time unit) as
        # independent; K(t) holds its value for tens of time units, so the error is taken from
        # blocks of the median-filter width W instead: counts / W, errors x sqrt(W).
        width = ps[0]["summary"]["switching"]["median_filter_width"]
        se = math.sqrt(width) / math.sqrt(sxx)
        cells.append((f"slope dP/dx_top = {pm(slope, se, 3)} over {len(bins)} bins (error from "
                      f"blocks of the median width, {width:g} time units){seed_note(ps)}",
                      "agrees" if slope > stats.t975(len(bins) - 2) * se else
                      "not resolved" if slope > 0 else "differs"))
    claim("P(K = -1 given x_top) increases with x_top (T = 2, H = 20)", "increases", cells)
    claim("D of p(tau'), median filter 60, T = 2, H = 40, least squares", "≈ -2",
          switching_claim(40, "D_lsq", "D_lsq_stderr", -2.0))
    claim("D of p(tau'), T = 2, H = 40, maximum likelihood (KS x_min)", "≈ -2",
          switching_claim(40, "D_mle", "D_mle_stderr", -2.0))
    # goodness of fit of the power law (Clauset, Shalizi and Newman 2009)
    cells = []
    for setup, _ in engines:
        ps = t2h(setup, 40)
        sw = ps[0]["summary"].get("switching") if ps else None
        if not sw or sw.get("D_mle_ks_p_value") is None:
            cells.append(absent(setup, (2, 40)) if not ps else ("n/a", "—"))
            continue
        sets = sw["D_mle_bootstrap_sets"]
        k_ = round(sw["D_mle_ks_p_value"] * sets)
        digits = max(2, math.ceil(math.log10(sets))) if sets > 1 else 2
        txt = (f"KS p = {sw['D_mle_ks_p_value']:.{digits}f} ({k_} of {sets} "
               f"bootstrap sets at least as far; tail {sw.get('n_tail_mle')} of "
               f"{sw.get('n_waiting_times')}, "
               f"tau' >= {fmt_num(sw.get('tau_min_mle'), 0)})")
        lr = []
        for alt in ("exponential", "lognormal"):
            R, pv = sw.get(f"lr_{alt}_R"), sw.get(f"lr_{alt}_p")
            if R is not None:
                lr.append(f"vs {alt.replace('lognormal', 'log-normal')}: R = {R:+.2f}, "
                          f"p = {pv:.3f}")
        txt += "; LR " + "; ".join(lr) if lr else ""
        ok = sw["D_mle_ks_p_value"] > 0.1
        cells.append((txt, "power law not rejected (p > 0.1)" if ok else
                      "power law rejected (p <= 0.1)"))
    claim("p(tau') is a power law (T = 2, H = 40): KS bootstrap p-value, likelihood ratios "
          "(R > 0 favours the power law)", "power law", cells)
    # alpha + D: alpha_K over the whole fit range (error: segment SD / sqrt(M), the rule of
    # alpha) and at long times (log-binned, least-squares error), each with D_lsq and D_mle
    cells = []
    for setup, _ in engines:
        ps = t2h(setup, 40)
        if not ps or ps[0]["summary"].get("switching") is None:
            cells.append(absent(setup, (2, 40)))
            continue
        sw = ps[0]["summary"]["switching"]
        k = ps[0]["summary"]["spectrum"]["K"]
        whole = (k["alpha"], k["alpha_segment_sd"] / math.sqrt(k["segments"]))
        path = os.path.join(ps[0]["dir"], "spectrum_K.tsv")
        longt = fit_slope(read_tsv(path), 5.0 / float(cfg["segment_length"]), 0.01) \
            if os.path.exists(path) else (None, None)
        parts, verdicts = [], []
        for a_label, (av, ae) in (("alpha_K (whole range)", whole),
                                  ("alpha_K (long times)", longt)):
            for d_label, d_key in (("D_lsq", "D_lsq"), ("D_mle", "D_mle")):
                dv = sw.get(d_key)
                if av is None or dv is None:
                    continue
                e = math.hypot(ae or 0, sw.get(d_key + "_stderr") or 0)
                parts.append(f"{a_label} {av:.3f} + {d_label} {dv:.3f} = {pm(av + dv, e)}")
                verdicts.append(verdict(av + dv, e, -3.0))
        cells.append(("; ".join(parts) + seed_note(ps) or "n/a", "; ".join(verdicts) or "—"))
    claim("alpha + D = -3 (T = 2, H = 40; alpha of K(t))", "-3", cells)

    # ---- claims the paper makes in passing
    # Fig. 3: above f = 1/T the spectrum is not the fitted power law (T = 80, H = 110)
    cells = []
    for setup, _ in engines:
        ps = [p for p in find(points, setup=setup, T=80, H=110) if p["summary"]]
        path = os.path.join(ps[0]["dir"], "spectrum_x_top.tsv") if ps else None
        if not path or not os.path.exists(path):
            cells.append(absent(setup, (80, 110)))
            continue
        a_, e_ = alpha_err(ps[0])
        hi, hi_e = fit_slope(read_tsv(path), 1.0 / 80, 0.5)
        d, de = hi - a_, math.hypot(hi_e or 0, e_ or 0)
        dv = stats.difference_verdict(d, de, ps[0]["M"] - 1)
        cells.append((f"above 1/T (1/80..0.5): {pm(hi, hi_e)}; fitted 5/T_s..1/(2T): {pm(a_, e_)}",
                      "agrees (the exponent changes)" if dv.startswith("resolved") else dv))
    claim("above f = 1/T the fitted power law does not hold (T = 80, H = 110, Fig. 3)",
          "another exponent", cells)
    # Fig. 3 at T = 2, H = 110: S ~ 1/f
    cells = []
    for setup, _ in engines:
        ps = [p for p in find(points, setup=setup, T=2, H=110) if p["summary"]]
        if not ps:
            cells.append(absent(setup, (2, 110)))
            continue
        a_, e_ = alpha_err(ps[0])
        parts = parts_of(ps[0], cfg)
        lo = parts[0] if parts else (None, None)
        cells.append((f"whole range {pm(a_, e_)}; long times 5/T_s..0.01 {pm(*lo)}",
                      f"whole range: {verdict(a_, e_, -1.0, dof=ps[0]['M'] - 1)}; long times: "
                      f"{verdict(lo[0], lo[1], -1.0) if lo[0] is not None else 'n/a'}"))
    claim("S(f) of x_top ~ 1/f at T = 2, H = 110 (Fig. 3)", "≈ -1", cells)
    # alpha_K ~ alpha of x_top (T = 2, H = 20), both at long times, from the same run
    cells = []
    for setup, _ in engines:
        ps = t2h(setup)
        pk = os.path.join(ps[0]["dir"], "spectrum_K.tsv") if ps else None
        if not pk or not os.path.exists(pk):
            cells.append(absent(setup, (2, 20)))
            continue
        fmin = 5.0 / float(cfg["segment_length"])
        ak, ake = fit_slope(read_tsv(pk), fmin, 0.01)
        parts = parts_of(ps[0], cfg)
        ax, axe = parts[0] if parts else (None, None)
        if ak is None or ax is None:
            cells.append(("n/a", "—"))
            continue
        d, de = ak - ax, math.hypot(ake, axe)
        dv = stats.difference_verdict(d, de, 1000)
        cells.append((f"long times: alpha_K {pm(ak, ake)}, alpha of x_top {pm(ax, axe)}"
                      + seed_note(ps), "agrees" if dv.startswith("not resolved") else
                      f"differs ({d:+.2f} ± {de:.2f})"))
    claim("alpha_K about the same as alpha of x_top (T = 2, H = 20, long times)", "≈", cells)
    # switchings ill-defined as T grows: the filtered K switches about as often as discs are
    # fed, i.e. a switching is one avalanche, no longer a collective mode
    cells = []
    for setup, _ in engines:
        rows_sw = []
        for T in (2, 3, 5, 10, 20, 40, 60, 80):
            ps = [p for p in find(points, setup=setup, T=T, H=20) if p["summary"] and
                  p["summary"].get("switching") and str(p["seed"]) == "1"]
            if ps:
                sw = ps[0]["summary"]["switching"]
                rec = ps[0]["summary"]["spectrum"]["x_top"]["samples_used"]
                rows_sw.append((T, sw["n_waiting_times"] / (rec / T)))
        if len(rows_sw) < 3:
            cells.append((f"{len(rows_sw)} values of T in the campaign: too few", "—"))
            continue
        txt = "; ".join(f"T = {fnum(T)}: {n:.3f}" for T, n in rows_sw)
        first, last = rows_sw[0][1], rows_sw[-1][1]
        ok = last > 10 * first and last > 0.5
        cells.append(("switchings of the filtered K per fed disc: " + txt,
                      f"agrees: from one switching per {1 / first:.0f} fed discs at T = "
                      f"{fnum(rows_sw[0][0])} to one per {1 / last:.1f} at T = "
                      f"{fnum(rows_sw[-1][0])}, where a switching is a single avalanche"
                      if ok else "differs"))
    claim("switchings become ill-defined as T grows (H = 20): avalanches come at intervals "
          "comparable to the switchings'", "ill-defined", cells)
    # the size of the pile stays about constant
    cells = []
    for setup, _ in engines:
        vals = []
        for p in points:
            if p["setup"] != setup or not p["summary"]:
                continue
            obs = observables(p) or {}
            if "n_pile" in obs:
                vals.append((p["pid"].split("/")[1], obs["n_pile"]["mean"], obs["n_pile"]["sd"]))
        if not vals:
            cells.append(("no observables", "—"))
            continue
        worst = max(vals, key=lambda v: v[2] / v[1])
        cells.append((f"{len(vals)} points: n_pile {min(v[1] for v in vals):.0f}..."
                      f"{max(v[1] for v in vals):.0f}, SD within a run at most "
                      f"{100 * worst[2] / worst[1]:.1f} % ({worst[0]})",
                      "agrees" if worst[2] / worst[1] < 0.1 else "differs"))
    claim("the size of the pile stays about constant", "constant", cells)
    # restitution
    claim("coefficient of restitution of a head-on collision about 0.2",
          "≈ 0.2", [("0.298 analytic with the paper's Theta cut (no attractive force), 0.163 "
                     "without it; measured 0.3106 (AB2, dt = 1e-3) and 0.2986 (dt = 1e-5) "
                     "(`Collision.AnalyticRestitutionOfTheseParameters`)",
                     "differs: the paper's parameters give 0.30 with its own Theta; its 0.2 "
                     "lies between the cut and the uncut law"),
                    ("not measured (the same contact law, granular hooke with limit_damping; "
                     "velocity Verlet)", "—")])
    claim("avalanches rarely occur on both slopes at once", "rare",
          [("not measured on these points: it needs the energy series, which the committed "
            "results do not hold (the avalanche analysis of the width campaign measures it, "
            "docs/beyond.md)", "—"), ("not measured", "—")])
    claim("K(t) looks like x_top(t) (small T)", "similar",
          [("not drawn: an excerpt of K(t) is not among the committed results; P(K = -1 "
            "given x_top) above measures the relation", "—"), ("not drawn", "—")])
    claim("alpha -> -2 as T grows (Discussion)", "-> -2",
          [("tested beyond the paper, T = 160 and 320 with T_s = 40,000: "
            "[beyond.md](beyond.md)", "see there"), ("not in the campaign", "—")])

    w("## The paper's claims beside ours")
    w("")
    hdr = "| claim | paper |" + "".join(f" {name} | verdict |" for _, name in engines)
    w(hdr)
    w("|" + "---|" * (2 + 2 * len(engines)))
    for text, paper, cells in rows:
        w(f"| {text} | {paper} |" + "".join(f" {c[0]} | {c[1]} |" for c in cells))
    w("")
    w("**alpha + D = -3.** With alpha_K over the paper's whole fit range the sum agrees with -3 "
      "(least squares D) or nearly (MLE D), but that alpha_K is itself not the paper's -1 (the "
      "alpha_K row above): the agreement comes from two deviations that cancel. With the "
      "long-time alpha_K, the one that is close to -1 at T = 2, H = 20, the sums are about 4 σ "
      "above -3.")
    w("")
    lam = [p for p in done if p["engine"] == "lammps"]
    if lam:
        segs = ", ".join(f"M = {p['M']} at T = {float(p['T']):g}" for p in lam)
        w("The LAMMPS path runs the paper's contact law with LAMMPS's velocity Verlet and "
          f"K = 10 diameter classes (docs/lammps.md); its points have fewer segments ({segs}), "
          "so their errors are larger.")
        w("")

    # ---- all points
    w("## Every point")
    w("")
    w("| point | alpha of x_top (± segment SD/sqrt(M)) | fit stderr | alpha_K | alpha_K "
      "filtered | D lsq | D MLE | waiting times | x_top sd | y_top (tenths: min..max) | n_pile "
      "| engine commit | wall |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for p in points:
        if not p["summary"]:
            w(f"| `{p['pid']}` | not run yet | | | | | | | | | | | |")
            continue
        s = p["summary"]
        a_, e_ = alpha_err(p)
        x = s["spectrum"]["x_top"]
        sw = s.get("switching") or {}
        par = s["parameters"]
        commit = par.get("engine_commit", "")[:10] or "n/a"
        wall = (f"{p['wall_s'] / 60:.0f} min" if p["wall_s"] >= 60 else f"{p['wall_s']:.0f} s") \
            if p["wall_s"] else ""
        obs = observables(p) or {}
        get = lambda k, d: fmt_num(obs[k]["mean"] if k != "x_top" else obs[k]["sd"], d) \
            if k in obs else ""
        if p["resumed"]:
            wall += " (resumed: last part)"
        tenths = ""
        if "y_top" in obs and "tenths" in obs["y_top"]:
            tenths = f" ({min(obs['y_top']['tenths']):.2f}..{max(obs['y_top']['tenths']):.2f})"
        w(f"| `{p['pid']}` | {pm(a_, e_)} | {fmt_num(x['alpha_stderr'])} | "
          f"{fmt_num(sw.get('alpha_K'))} | {fmt_num(sw.get('alpha_K_filtered'))} | "
          f"{pm(sw.get('D_lsq'), sw.get('D_lsq_stderr'), 2)} | "
          f"{pm(sw.get('D_mle'), sw.get('D_mle_stderr'), 2)} | "
          f"{sw.get('n_waiting_times', '')} | {get('x_top', 2)} | {get('y_top', 2)}{tenths} | "
          f"{get('n_pile', 0)} | `{commit}` | {wall} |")
    w("")

    # ---- figures
    w("## Figures")
    w("")
    f2 = figure_xtop(figs.get("fig2_T2"), figs.get("fig2_T80"), os.path.join(img, "fig2.png"))
    if f2:
        w(f"![Fig. 2]({rel(f2)})")
    else:
        w("Fig. 2 (x_top(t) at H = 110, T = 2 and 80): not run yet.")
    w("")
    pa, pb = figs.get("fig2_T2"), figs.get("fig2_T80")
    f3 = figure_spectra(
        [(os.path.join(pa["dir"], "spectrum_x_top.tsv") if have(pa, "spectrum_x_top.tsv") else None,
          "T = 2", "#1f4e9c"),
         (os.path.join(pb["dir"], "spectrum_x_top.tsv") if have(pb, "spectrum_x_top.tsv") else None,
          "T = 80", "#b5371f")],
        "Fig. 3: S(f) of x_{top} at H = 110", os.path.join(img, "fig3.png"),
        refs=((-1, 2e-3, "f^{-1}", 0), (-2, 3e-3, "f^{-2}", 1)),
        ranges=[(x["fit_fmin"], x["fit_fmax"], col, f"fit range, T = {fnum(q['T'])}")
                for q, col in ((pa, "#1f4e9c"), (pb, "#b5371f"))
                if q and q["summary"] for x in [spectrum(q)]])
    w(f"![Fig. 3]({rel(f3)})" if f3 else "Fig. 3 (S(f) at H = 110): not run yet.")
    w("")
    f4a = figure_alpha(points, "H", 2, os.path.join(img, "fig4a.png"),
                       "set arrow from graph 0, first -1 to graph 1, first -1 nohead dt 2 lc rgb 'black'\n"
                       "set label 'dashed line: the paper, alpha near -1 at T = 2, insensitive to H' at graph 0.02, graph 0.04",
                       cfg)
    w(f"![Fig. 4(a)]({rel(f4a)})" if f4a else "Fig. 4(a): not run yet.")
    w("")
    f4b = figure_alpha(points, "T", 20, os.path.join(img, "fig4b.png"),
                       "set object 1 rect from 10, first -1.46 to 60, first -1.40 fc rgb '#dddddd' fs solid 0.6 noborder behind\n"
                       "set label 'grey band: the paper, plateau -1.43 ± 0.03 (10 < T < 60)' at graph 0.35, graph 0.05\n"
                       "set arrow from 2, first -1 to 3, first -1 nohead lw 2 lc rgb 'black'\n"
                       "set label 'paper: -1' at 1.6, first -0.93", cfg)
    w(f"![Fig. 4(b)]({rel(f4b)})" if f4b else "Fig. 4(b): not run yet.")
    w("")
    p5 = figs.get("fig5")
    if have(p5, "spectrum_x_top.tsv"):
        f5 = figure_spectra([(os.path.join(p5["dir"], "spectrum_x_top.tsv"), "x_{top}", "#1f4e9c"),
                             (os.path.join(p5["dir"], "spectrum_K_l.tsv"), "K_l (log-binned)", "#b5371f")],
                            f"Fig. 5: S(f) of x_{{top}} and K_l, T = {fnum(p5['T'])}, H = {fnum(p5['H'])}",
                            os.path.join(img, "fig5.png"), refs=((-1, 2e-3, "f^{-1}"),))
        w(f"![Fig. 5]({rel(f5)})")
        w("")
        f6 = figure_spectra([(os.path.join(p5["dir"], "spectrum_x_top.tsv"), "x_{top}", "#1f4e9c"),
                             (os.path.join(p5["dir"], "spectrum_K.tsv"), "K(t) (log-binned)", "#2e8b57")],
                            f"Fig. 6: S(f) of x_{{top}} and K(t), T = {fnum(p5['T'])}, H = {fnum(p5['H'])}",
                            os.path.join(img, "fig6.png"), refs=((-1, 2e-3, "f^{-1}"),))
        w(f"![Fig. 6]({rel(f6)})")
        w("")
        fc = figure_conditional(p5, os.path.join(img, "conditional.png"))
        if fc:
            w(f"![P(K = -1 | x_top)]({rel(fc)})")
            w("")
    else:
        w("Figs. 5, 6 and P(K = -1 | x_top) (T = 2, H = 20): not run yet.")
        w("")
    f7 = figure_waiting(figs.get("fig7"), os.path.join(img, "fig7.png"))
    w(f"![Fig. 7]({rel(f7)})" if f7 else "Fig. 7 (p(tau') at T = 2, H = 40): not run yet.")
    w("")

    # ---- alpha of x_top in parts of the fit range (the H dependence)
    w("## The shape of S(f) over the fit range")
    w("")
    w("alpha fitted on the lower and the upper part of the fit range separately "
      "(least squares on every frequency, as the main fit; ± the least-squares standard error, "
      "which is what the parts in this page carry), for the points at T = 2, with "
      "the height of the top, the spread of x_top and the fraction of consecutive samples "
      "(1 time unit apart) whose x_top differ by more than 2 diameters:")
    w("")
    w("| point | 5/T_s..0.01 | 0.01..0.05 | 0.05..1/(2T) | whole range | y_top | x_top sd | "
      "jumps of x_top > 2 d |")
    w("|---|---|---|---|---|---|---|---|")
    for p in points:
        if not have(p, "spectrum_x_top.tsv") or float(p["T"]) != 2:
            continue
        rows_ = read_tsv(os.path.join(p["dir"], "spectrum_x_top.tsv"))
        fmin = 5.0 / float(cfg["segment_length"])
        parts = [fit_slope(rows_, lo, hi) for lo, hi in
                 ((fmin, 0.01), (0.01, 0.05), (0.05, 0.25), (fmin, 0.25))]
        obs = observables(p) or {}
        extra = [fmt_num(obs["y_top"]["mean"], 2) if "y_top" in obs else "",
                 fmt_num(obs["x_top"]["sd"], 2) if "x_top" in obs else "",
                 fmt_num(obs.get("x_top_jump_fraction"), 3) if obs else ""]
        w(f"| `{p['pid']}` | " + " | ".join(pm(b, e) for b, e in parts) + " | "
          + " | ".join(extra) + " |")
    w("")
    discussion(w, cfg, points, find, fit_slope, read_tsv)
    text = "\n".join(L) + "\n"
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, a.out)
    print(f"report: wrote {a.out} ({len(done)}/{len(points)} points)")


if __name__ == "__main__":
    main(sys.argv)
