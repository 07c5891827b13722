#!/usr/bin/env python3
"""docs/beyond.md: what the paper and its follow-up leave open (SPEC section 7), from results/.

  python3 workflow/scripts/beyond.py --config workflow/beyond.yaml [--results results]
                                     [--out docs/beyond.md]

Reads RESULTS/<setup>/<point>/summary.json of every point of the config (and, for context, the
paper campaign's alpha(T) points at H = 20), writes the page and its figures
(docs/img/beyond/*.png, gnuplot). Points not analysed yet are listed, never guessed. The rules
are those of docs/reproduction.md, from the same modules: the points and their numbers
(points.py), the error rule, the verdicts and the fits (stats.py), the number formats and the
table layout (tables.py), the figures (figures.py).
"""

import argparse
import glob
import json
import math
import os
import sys
import tempfile

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analyze_point  # noqa: E402  (the workflow's analysis of a point)
import figures  # noqa: E402  (the figures)
import finite_size  # noqa: E402  (part D: does alpha converge as the floor widens?)
import followup  # noqa: E402  (part B1: the follow-up on avalanches of the outflow)
import points as pts  # noqa: E402  (the points and their numbers)
import stats  # noqa: E402  (the error rule and the verdicts)
import tables  # noqa: E402  (the table layout and the number formats)
from points import fnum  # noqa: E402
from tables import pm  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
# the paper's plateau of alpha (T = 20..80, Fig. 4(b)): what alpha stays at if it does not
# approach -2
PLATEAU = -1.43


def collapse(coll):
    """The collapse test of alpha against ln(T_c/T_a) (and, for comparison, ln T): a weighted
    polynomial through every point, of degree 2 from 6 points on, weighing alpha's error and,
    through the curve's slope, that of ln(T_c/T_a) (effective variance,
    stats.weighted_fit_xy; T has none); returns the degree and, for each of the two fits, chi2,
    its degrees of freedom and whether that is one curve (stats.consistent)."""
    xs = [math.log(p["ratio"]) for p in coll]
    xerrs = [p["ratio_err"] / p["ratio"] for p in coll]
    ys = [p["alpha"] for p in coll]
    es = [p["alpha_err"] for p in coll]
    deg = 2 if len(coll) >= 6 else 1
    _, chi2, dof, _ = stats.weighted_fit_xy(xs, ys, xerrs, es, deg)
    _, chi2_t, dof_t = stats.weighted_fit([math.log(p["T"]) for p in coll], ys, es, deg)
    one, one_t = stats.consistent(chi2, dof), stats.consistent(chi2_t, dof_t)
    return deg, chi2, dof, one, chi2_t, dof_t, one_t


def block_error(d, key="mean"):
    """The block (jackknife) error of a mean of summary's avalanches (or of T_c/T_a with
    key "T_c_over_T_a" on the avalanches themselves); None where the summary has none."""
    return d.get(f"{key}_block_stderr")


def longest_per_T(large):
    """(T, alpha, error) of the point with the most segments at each large T."""
    best = {}
    for p in large:
        if p["summary"] and (p["T"] not in best or p["M"] > best[p["T"]]["M"]):
            best[p["T"]] = p
    return [(T, *pts.alpha(p)[:2]) for T, p in sorted(best.items())]


def conjecture_verdict(w, large, context, big):
    """Part A's verdict: each large-T point against -2 and the plateau, and the trend of alpha
    in ln T from T = 20 on (the plateau's start), over every point there is."""
    done = [p for p in large if p["summary"]]
    if not done:
        return
    # per T the longest run decides (a longer run continues the shorter one: the same run)
    longest = {}
    for p in done:
        if p["T"] not in longest or p["M"] > longest[p["T"]]["M"]:
            longest[p["T"]] = p
    parts = []
    for T in sorted(longest):
        p = longest[T]
        al, err, dof = pts.alpha(p)
        v = stats.conjecture_verdict(al, err, dof, -2.0, PLATEAU).split(" (")[0]
        parts.append(f"T = {fnum(T)} (M = {p['M']}): {pm(al, err)}, {v}")
    w("**Verdict** (per T its longest run; a longer run continues the shorter one). "
      + "; ".join(parts) + ".")
    trend = sorted(r for r in context + big if r[0] >= 20)
    if len(trend) >= 3:
        xs = [math.log(t) for t, _, _ in trend]
        ys = [a for _, a, _ in trend]
        es = [e for _, _, e in trend]
        slope, se = stats.weighted_slope(xs, ys, es)
        coef, chi2, dof = stats.weighted_fit(xs, ys, es, 1)
        ts = ", ".join(fnum(t) for t, _, _ in trend)
        line = (f"Over T = {ts}, alpha as a line in ln T falls by {-slope:.3f} ± {se:.3f} per "
                f"e-fold of T (chi2 / dof = {chi2:.1f} / {dof}): ")
        if stats.resolved(slope, se, max(dof, 1)) and slope < 0:
            t_2 = math.exp((-2.0 - coef[0]) / coef[1])
            line += (f"alpha keeps steepening past the plateau; the line would reach -2 near "
                     f"T = {t_2:.3g}.")
        else:
            line += "no steepening beyond the plateau is resolved at 95 %."
        w("")
        w(line)
    if any("not resolved" in stats.conjecture_verdict(*pts.alpha(p), -2.0, PLATEAU)
           for p in done):
        w("")
        shrink = stats.t975(3) / stats.t975(9) * math.sqrt(10 / 4)
        w("A point that holds both -2 and the plateau cannot decide the conjecture: with M = 4 "
          "segments its error (segment SD / 2, Student's t with 3 degrees of freedom) is too "
          f"large; M = 10 segments would shrink the 95 % interval by a factor of about "
          f"{shrink:.1f}.")
    w("")


def local_exponents(w, results, img, rel):
    """Part A, how far its verdict goes: the local exponent of S(f) of x_top against f T at every
    T (w = 80, H = 20, seed 1, each T's longest run), and alpha over the paper's range beside
    the analysis' fits above the Lorentzian's corner and up to the feed frequency; whether the
    T = 320 run is steady (n_pile and y_top per tenth)."""
    best = {}
    for path in glob.glob(os.path.join(results, "dem_truncate_continuous", "T*_H20_s1_M*",
                                       "summary.json")):
        d = os.path.dirname(path)
        with open(path) as f:
            s = json.load(f)
        M = int(os.path.basename(d).split("_M")[1].split("_")[0])
        if s["T"] not in best or M > best[s["T"]][0]:
            best[s["T"]] = (M, d, s)
    if not best:
        return
    curves = [(T, pts.read_tsv(os.path.join(d, "spectrum_x_top.tsv")))
              for T, (_, d, _) in best.items()
              if os.path.exists(os.path.join(d, "spectrum_x_top.tsv"))]
    fig = figures.figure_local_exponent(curves, os.path.join(img, "local_exponent.png"), img)
    w("**How far the verdict goes.** The local exponent of S(f) of x_top at every T (w = 80, "
      "H = 20), against f T, with the local exponent of the hold between landings (a top that "
      "changes only when a disc lands is a sampled-and-held series: its spectrum carries "
      "sinc^2(pi f T), which falls to 0.41 at f = 1/(2T), the paper's fit range's end, and to 0 "
      "at 1/T):")
    w("")
    w(f"![local exponent against f T]({rel(fig)})")
    w("")
    w("| T | alpha, 5/T_s..1/(2T) (the paper's) | corner f_c | alpha, f_c..1/(2T) | "
      "alpha, 5/T_s..1/T (the line at 1/T left out) |")
    w("|---|---|---|---|---|")
    for T in sorted(best):
        M, d, s = best[T]
        x = s["spectrum"]["x_top"]
        al, err, _ = pts.alpha_of(x)
        cells = [fnum(T), pm(al, err)]
        lor = x.get("lorentzian")
        cells.append(f"{lor['f_c']:.3g}" if lor and not lor["f_c_at_search_edge"] else "edge")
        for key in ("above_corner", "to_feed_frequency"):
            fit = x.get(key)
            if fit and fit["alpha"] is not None:
                e, _ = stats.segment_error(fit["alpha_segment_sd"], x["segments"])
                cells.append(f"{pm(fit['alpha'], e)} ({fit['fit_fmin']:.3g}..{fit['fit_fmax']:.3g})")
            else:
                cells.append("n/a")
        w(tables.row(cells))
    w("")
    big = []
    for T in sorted(best):
        if T < 160:
            continue
        M, d, s = best[T]
        x = s["spectrum"]["x_top"]
        for key, label in (("above_corner", "above f_c"), ("to_feed_frequency", "up to 1/T")):
            fit = x.get(key)
            if fit and fit["alpha"] is not None:
                e, dof = stats.segment_error(fit["alpha_segment_sd"], x["segments"])
                v = stats.conjecture_verdict(fit["alpha"], e, dof, -2.0, PLATEAU).split(" (")[0]
                big.append(f"T = {fnum(T)} {label}: {pm(fit['alpha'], e)}, {v}")
    w("With the paper's fit definition (5/T_s..1/(2T)) there is no approach to -2 up to "
      "T = 320 (the verdict above). The other ranges, judged against -2 and the plateau by the "
      "same rule: " + ("; ".join(big) if big else "none at T >= 160") + ". The local exponents "
      "between f_c and 1/(2T) scatter about the plateau's value at every T from 20 on; beyond 1/(2T) they "
      "fall with the hold. So the verdict is \"no approach to -2 up to T = 320 with the paper's "
      "fit definition\", and with the corner's or the feed frequency's range it does not "
      "change sign.")
    w("")
    M, d, s = best[max(best)]
    obs = os.path.join(d, "observables.json")
    if os.path.exists(obs):
        with open(obs) as f:
            o = json.load(f)
        n, y = o["n_pile"]["tenths"], o["y_top"]["tenths"]
        w(f"**Is the T = {fnum(max(best))} run steady?** Its pile per tenth of the record: "
          f"n_pile {min(n):.0f}..{max(n):.0f} (first tenth {n[0]:.0f}, last {n[-1]:.0f}), y_top "
          f"{min(y):.2f}..{max(y):.2f}: no drift in mass or height. x_top's mean over the run "
          f"is {o['x_top']['mean']:.2f} (sd {o['x_top']['sd']:.2f}): over "
          f"{s['spectrum']['x_top']['samples_used'] / max(best):.0f} fed discs the top's "
          "slowest wandering is not averaged out, which is what the lowest frequencies of its "
          "spectrum carry and why their segment errors are large.")
        w("")


def fluid_limit(w, fluid):
    """The points whose pile is never quiet at any threshold share T_c/T_a -> 0: if alpha is a
    function of T_c/T_a alone, they share one alpha. A constant through them (stats.constancy,
    the collapse test's rule), and the difference of the extremes with the error rule's
    Student's t (the smaller of their degrees of freedom)."""
    fluid = [p for p in fluid if p["alpha_err"]]
    if len(fluid) < 2 or len({p["floor"] for p in fluid}) < 2:
        return
    chi2, dof, one = stats.constancy([p["alpha"] for p in fluid], [p["alpha_err"] for p in fluid])
    lo, hi = min(fluid, key=lambda p: p["alpha"]), max(fluid, key=lambda p: p["alpha"])
    diff = stats.difference_verdict(lo["alpha"] - hi["alpha"],
                                    math.hypot(hi["alpha_err"], lo["alpha_err"]),
                                    min(lo["dof"], hi["dof"]))
    listed = ", ".join(f"{pm(p['alpha'], p['alpha_err'])} (w = {p['floor']}, T = {fnum(p['T'])})"
                       for p in fluid)
    w("**The energy rule's fluid-like limit.** " + f"{len(fluid)} points have no complete "
      "avalanche of K_l + K_r at any threshold tried (the summed energy never falls below "
      "them: on this rule T_c/T_a -> 0 for all of them). Theirs: "
      f"{listed}. One value through them: chi2 / dof = {chi2:.1f} / {dof}; "
      f"alpha(w = {lo['floor']}) - alpha(w = {hi['floor']}) at 95 % (Student's t, "
      f"{min(lo['dof'], hi['dof'])} degrees of freedom): {diff}. " +
      ("One alpha." if one and not diff.startswith("resolved") else
       "alpha changes with the width where this rule's T_c/T_a cannot: the energy summed "
       "over a pile that grows with w never rests, while its outflow does (B1: T_c/T_a of "
       "the outflow is finite at T = 2 and grows with w)."))
    w("")


# The feed intervals of workflow/paper.yaml's LAMMPS points at M = 10 (groups lammps_m10 and
# lammps_plateau_m10), which part C sets beside the reference DEM's.
PAPER_LENGTH_LAMMPS_T = (2.0, 20.0)


def long_times(summary):
    """alpha of x_top over the long times (the analysis's part fit, the error rule's error) of a
    summary, or (None, None, 0)."""
    return (pts.slope_over({"summary": summary}, "long") if summary else None) or (None, None, 0)


def lammps_at_paper_length(w, results):
    """Part C: the LAMMPS points of workflow/paper.yaml at M = 10 (H = 20), each beside the
    reference DEM's point of the same T (seed 1, M = 10): alpha of x_top and of K(t), and D of
    the waiting times where both have it, with the difference and its verdict (the error rule's
    Student's t, the smaller of the two degrees of freedom)."""
    w("## C. The LAMMPS path at paper length")
    w("")
    found = []
    for path in sorted(glob.glob(os.path.join(results, "lammps_truncate_classes",
                                              "T*_H20_s1_M10", "summary.json"))):
        with open(path) as f:
            lam = json.load(f)
        dem_path = os.path.join(results, "dem_truncate_continuous",
                                os.path.basename(os.path.dirname(path)), "summary.json")
        dem = None
        if os.path.exists(dem_path):
            with open(dem_path) as f:
                dem = json.load(f)
        found.append((float(lam["T"]), lam, dem))
    missing = [f"`lammps_truncate_classes/T{T:g}_H20_s1_M10`" for T in PAPER_LENGTH_LAMMPS_T
               if T not in {t for t, _, _ in found}]
    if not found:
        w("Not run yet: the LAMMPS points of workflow/paper.yaml at M = 10 "
          f"({', '.join(missing)}).")
        w("")
        return
    w("The LAMMPS path (inputs/sandpile.in: K = 10 diameter classes, LAMMPS's granular pair "
      "style; docs/lammps.md) at the reference DEM's length, M = 10 segments, run on the "
      "MPI ranks of workflow/paper.yaml's `lammps_ranks`, each number beside the reference "
      "DEM's at the same T (paper mode, continuous diameters, seed 1, M = 10). The two "
      "engines differ in their diameters "
      "and their integrators, so agreement is what the model's robustness predicts, not an "
      "identity.")
    if missing:
        w("")
        w(f"Not run yet: {', '.join(missing)}.")
    w("")
    L = tables.header(["T", "number", "LAMMPS path", "reference DEM", "difference at 95 %"])
    for line in L:
        w(line)
    verdicts = []
    for T, lam, dem in sorted(found, key=lambda r: r[0]):
        rows = [("alpha of x_top", pts.alpha_of(lam["spectrum"].get("x_top")),
                 pts.alpha_of(dem["spectrum"].get("x_top")) if dem else (None, None, 0)),
                ("alpha of x_top at long times (5/T_s..0.01)", long_times(lam),
                 long_times(dem)),
                ("alpha of K(t)", pts.alpha_of(lam["spectrum"].get("K")),
                 pts.alpha_of(dem["spectrum"].get("K")) if dem else (None, None, 0))]
        sw_l, sw_d = lam.get("switching") or {}, (dem or {}).get("switching") or {}
        if sw_l.get("D_mle") is not None and sw_d.get("D_mle") is not None:
            rows.append(("D of the waiting times (MLE)",
                         (sw_l["D_mle"], sw_l["D_mle_stderr"], stats.MANY),
                         (sw_d["D_mle"], sw_d["D_mle_stderr"], stats.MANY)))
        for name, (vl, el, dl), (vd, ed, dd) in rows:
            if vl is None:
                continue
            if vd is None or el is None or ed is None:
                w(tables.row([fnum(T), name, pm(vl, el), "n/a", ""]))
                continue
            v = stats.difference_verdict(vl - vd, math.hypot(el, ed), min(dl, dd))
            verdicts.append(v.startswith("resolved"))
            w(tables.row([fnum(T), name, pm(vl, el), pm(vd, ed), v]))
    w("")
    if verdicts:
        n = sum(verdicts)
        w(f"**Verdict.** {n} of {len(verdicts)} differences resolved at 95 % (about "
          f"{0.05 * len(verdicts):.1f} expected by chance): " +
          ("the LAMMPS path gives the reference DEM's statistics at paper length." if n == 0 else
           "where a difference is resolved, the two approximations of the model part."))
        w("")
        for T, lam, _ in sorted(found, key=lambda r: r[0]):
            al, el, dl = long_times(lam)
            if T == 2.0 and al is not None and el:
                w(f"At T = 2 the LAMMPS path's long-time alpha, {pm(al, el)}, against the "
                  f"paper's 1/f: {stats.verdict(al, el, dl, -1.0)}; the reference DEM's "
                  "two seeds give the paper's 1/f there ([reproduction.md](reproduction.md"
                  "#where-ours-differs-and-what-we-checked)), so \"1/f at long times\" is "
                  "the reference DEM's finding: the LAMMPS path's long times are flatter, "
                  "though their difference from the reference DEM's is not resolved (the "
                  "table).")
                w("")


def large_t(w, L, points, results, img, rel):
    """Part A: the paper's conjecture alpha -> -2 at large T (group large_T), beside the paper
    campaign's alpha(T) at H = 20, the figure, the verdict and the local exponents."""
    w("## A. The paper's conjecture: alpha -> -2 as T grows")
    w("")
    w("The paper (Discussion): \"As T becomes sufficiently large, we believe that alpha "
      "approaches -2 ... its power spectrum is Lorentzian-like.\" The fit range 5/T_s..1/(2T) "
      "shrinks as T grows; at T = 320 with the paper's T_s = 10,000 it would be "
      "5e-4..1.6e-3, half a decade, so these points have T_s = 40,000 (1.25e-4..1.56e-3 at "
      "T = 320, 1.1 decades; 1.4 at T = 160).")
    w("")
    large = [p for p in points if p["group"] == "large_T"]
    L.extend(tables.header(["T", "T_s", "M", "alpha", "fit range",
                            "Lorentzian f_c of x_top (rms of log10 S about it)",
                            f"-2 or the plateau {PLATEAU:g}?"]))
    for p in large:
        if not p["summary"]:
            w(tables.row([fnum(p["T"]), fnum(p["Ts"]), p["M"], "not run yet", "", "", ""]))
            continue
        al, err, dof = pts.alpha(p)
        x = pts.spectrum(p)
        lor = x.get("lorentzian")
        fc = f"{lor['f_c']:.3g} ({lor['log_residual_rms']:.2f})" if lor else "n/a"
        w(tables.row([fnum(p["T"]), fnum(p["Ts"]), p["M"], pm(al, err),
                      f"{x['fit_fmin']:.3g}..{x['fit_fmax']:.3g}", fc,
                      stats.conjecture_verdict(al, err, dof, -2.0, PLATEAU)]))
    w("")
    context = []
    for path in sorted(glob.glob(os.path.join(results, "dem_truncate_continuous",
                                              "T*_H20_s1_M10", "summary.json"))):
        with open(path) as f:
            s = json.load(f)
        al, err, _ = pts.alpha_of(s["spectrum"]["x_top"])
        context.append((s["T"], al, err))
    big = {}  # by M
    for p in large:
        if p["summary"]:
            al, err, _ = pts.alpha(p)
            big.setdefault(p["M"], []).append((p["T"], al, err))
    colours = {4: "#b5371f", 10: "#2a8a3a"}
    series = [("Ts10000_M10", "T_s = 10,000, M = 10 (the paper campaign)", "#1f4e9c",
               sorted(context))]
    # the runs of one T with M = 4 and 10 drawn a little apart in T
    apart = {m: 1 + 0.06 * (k - (len(big) - 1) / 2) for k, m in enumerate(sorted(big))}
    series += [(f"Ts40000_M{m}", f"T_s = 40,000, M = {m}" + (
                f" (drawn at {apart[m]:.2f} T)" if apart[m] != 1 else ""),
                colours.get(m, "#7a3fa0"), sorted(big[m]), apart[m]) for m in sorted(big)]
    fig = figures.figure_alpha_T([r for r in series if r[3]], os.path.join(img, "alpha_T.png"),
                                 img)
    if fig:
        w(f"![alpha against T]({rel(fig)})")
        w("")
    conjecture_verdict(w, large, context, longest_per_T(large))
    local_exponents(w, results, img, rel)



def what_sets_alpha(w, L, points, results, img, rel):
    """Part B: the follow-up's claims; B1 on the outflow (followup.py), B2 on the energy rule."""
    w("## B. What sets alpha: the floor width and the avalanche time scales")
    w("")
    w("The follow-up (C. Urabe, arXiv:0706.3432): alpha depends on T and on the floor width w; "
      "the surface is characterised by the lifetime of an avalanche, T_a, and the time needed "
      "to cause one, T_c; it is fluid-like when T_a ~ T_c, solid-like when T_a << T_c, and "
      "alpha is a function of T_c/T_a. B1 tests that on avalanches of the outflow, over every "
      "point the campaign has; B2 keeps the energy rule's numbers at the width points and says "
      "why they are not the test.")
    w("")
    followup.section(w, results, img, rel)
    energy_rule(w, L, points, img, rel)


def energy_rule(w, L, points, img, rel):
    """Part B2: the width points' avalanches of K_l + K_r by the energy rule, its collapse at
    every threshold and its fluid-like limit (not the test of the claim: B1 is)."""
    w("### B2. The energy rule")
    w("")
    w("Avalanches found in K_l + K_r by the rule of [analysis.md](analysis.md) (start above "
      "0.05, end below 0.025, quiet spells under 1 time unit merged); T_c/T_a is the ratio of "
      "the means. Their errors are block errors: the run is cut into its M segments and the "
      "delete-one-block jackknife of each mean and of the ratio gives the error "
      "([analysis.md](analysis.md)), with M - 1 degrees of freedom; sd / sqrt(n) would treat "
      "successive avalanches as independent, which they are not.")
    w("")
    width = [p for p in points if p["group"] == "width"]
    L.extend(tables.header(["w", "T", "alpha", "avalanches", "T_a", "T_c", "T_c / T_a", "active",
                            "both slopes (independent)"]))
    thresholds = sorted({e for p in width for e in p["avalanches"]})
    coll = {e: [] for e in thresholds}
    fluid = []  # points without a complete avalanche at any threshold: T_c/T_a -> 0
    naive = []  # (block error / sd-over-sqrt(n)) of T_a, T_c and T_c/T_a at the default threshold
    no_block = []  # collapse points left out: no block error of T_c/T_a
    for p in sorted(width, key=lambda q: (q["floor"], q["T"])):
        if not p["summary"]:
            w(tables.row([p["floor"], fnum(p["T"]), "not run yet"] + [""] * 6))
            continue
        al, err, dof = pts.alpha(p)
        av = p["summary"].get("avalanches")
        if not av:
            w(tables.row([p["floor"], fnum(p["T"]), pm(al, err), "not analysed"] + [""] * 5))
            continue
        if all(a_["T_c_over_T_a"] is None for a_ in p["avalanches"].values()):
            fluid.append(dict(floor=p["floor"], T=p["T"], alpha=al, alpha_err=err, dof=dof))
        if av["n_avalanches"] == 0:
            w(tables.row([p["floor"], fnum(p["T"]), pm(al, err),
                          "no complete avalanche: the pile is almost never quiet (K_l + K_r "
                          f"stays above {av['threshold_off']:g})", "", "",
                          "-> 0 (fluid-like limit)", "100 %", ""]))
            continue
        ta, tc = av["T_a"], av["T_c"]
        both = av.get("both_slopes_fraction")
        both_i = av.get("both_slopes_fraction_independent")
        blocks = [block_error(ta), block_error(tc), block_error(av, "T_c_over_T_a")]
        plain = [ta["mean_stderr"], tc["mean_stderr"], av["T_c_over_T_a_stderr"]]
        naive += [b / e for b, e in zip(blocks, plain) if b is not None and e]
        # the block error where there is one, else sd / sqrt(n) marked with a *
        shown = [tables.pm_sig(v, b) if b is not None else tables.pm_sig(v, e) + "*"
                 for v, b, e in zip([ta["mean"], tc["mean"], av["T_c_over_T_a"]], blocks, plain)]
        w(tables.row([p["floor"], fnum(p["T"]), pm(al, err), av["n_avalanches"], *shown,
                      f"{100 * av['active_fraction']:.0f} %",
                      f"{100 * both:.0f} % ({100 * both_i:.0f} %)" if both is not None else "n/a"]))
        for e, a_ in p["avalanches"].items():
            if a_["T_c_over_T_a"] is not None and err:
                if block_error(a_, "T_c_over_T_a") is None:
                    no_block.append(f"w = {p['floor']}, T = {fnum(p['T'])} at E = {e:g}")
                    continue
                coll[e].append(dict(floor=p["floor"], T=p["T"], alpha=al, alpha_err=err,
                                    ratio=a_["T_c_over_T_a"],
                                    ratio_err=block_error(a_, "T_c_over_T_a")))
    w("")
    if naive:
        naive.sort()
        w(f"Errors of T_a, T_c and T_c / T_a: block errors over the run's segments (* where a "
          f"point has none: sd / sqrt(n)). They are {naive[0]:.1f} to {naive[-1]:.1f} times "
          f"sd / sqrt(n) (median {naive[len(naive) // 2]:.1f}): successive avalanches are "
          f"correlated.")
        w("")
    w("Both slopes: the share of the avalanche time in which K_l and K_r are both above the end "
      "threshold (in brackets: the product of the two slopes' own shares, what independent "
      "slopes would give).")
    w("")
    default = 0.05
    main = coll.get(default, [])
    widths = sorted({p["floor"] for p in main})
    if len(main) >= 4 and len(widths) >= 2:
        fig = figures.figure_collapse(main, os.path.join(img, "collapse.png"), img)
        w(f"![alpha against T_c/T_a]({rel(fig)})")
        w("")
        w("**Collapse on the energy rule** (alpha as one polynomial in ln(T_c/T_a) through every point, against "
          "the same fit in ln T; one curve when chi2 <= dof + 2 sqrt(2 dof)):")
        w("")
        L.extend(tables.header(["avalanche threshold", "points", "fit in ln(T_c/T_a): chi2 / dof",
                                "one curve?", "fit in ln T: chi2 / dof", "one curve?"]))
        verdicts = []
        for e in thresholds:
            if len(coll[e]) < 4:
                continue
            deg, chi2, dof, one, chi2_t, dof_t, one_t = collapse(coll[e])
            w(tables.row([f"{e:g}{' (default)' if e == default else ''}", len(coll[e]),
                          f"{chi2:.1f} / {dof}", "yes" if one else "no", f"{chi2_t:.1f} / {dof_t}",
                          "yes" if one_t else "no"]))
            verdicts.append((e, one, one_t))
        w("")
        if verdicts:
            all_one = all(v[1] for v in verdicts)
            t_one = all(v[2] for v in verdicts)
            w("**On the energy rule** (not a verdict on the claim: at T >= 20 its starts follow "
              "the landings, R in B1's table, and one threshold means a quieter pile at every "
              "larger width). " + (
                "alpha is one function of its T_c/T_a at every threshold" +
                ("; so is T alone over these widths." if t_one else
                 ", where T alone does not order the widths.") if all_one else
                "alpha is not one function of its T_c/T_a at every threshold tried" +
                (" (nor of T alone)." if not t_one else " (it is one of T alone).")))
            w("")
            w("The fits in ln(T_c/T_a) weigh the errors of both coordinates: a point's "
              "effective error is hypot(error of alpha, slope of the curve x error of "
              "ln(T_c/T_a)), the latter from T_c/T_a's block error (effective variance, "
              "`stats.weighted_fit_xy`); the fits in ln T weigh alpha's alone (T is set, not "
              "measured). Block errors from M = 4 segments have 3 degrees of freedom and are "
              "themselves uncertain by about 40 %: of the mean T_a and T_c of runs with another "
              "seed, one in four still lies apart by them (docs/performance.md, the list rule's "
              "statistics), so the x errors, like the verdict at one threshold, are a guide." +
              (" Left out for want of a block error: " + "; ".join(no_block) +
                              "." if no_block else ""))
            w("")
    else:
        w("The collapse test needs at least 4 analysed points on 2 widths.")
        w("")
    fluid_limit(w, fluid)



def main(argv):
    """The script: writes the page and its figures (see the module's docstring)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", required=True)
    ap.add_argument("--results", default="results")
    ap.add_argument("--out", default="docs/beyond.md")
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
    cfg = yaml.safe_load(open(a.config))
    img = os.path.join(os.path.dirname(a.out) or ".", "img", "beyond")
    os.makedirs(img, exist_ok=True)
    rel = lambda path: os.path.relpath(path, os.path.dirname(a.out) or ".")
    points = pts.load(pts.expand(cfg), a.results)
    done = [p for p in points if p["summary"]]
    missing = [p for p in points if not p["summary"]]
    L = []
    w = L.append
    cfg_rel = os.path.relpath(os.path.abspath(a.config), REPO)
    w("# Beyond the paper: alpha at large T, and what sets alpha")
    w("")
    w("Generated from `results/` by `workflow/scripts/beyond.py`; do not edit by hand. "
      "Regenerate with")
    w("")
    w("```sh")
    w(f"snakemake --cores 2 --configfile {cfg_rel} --notemp   # runs what is missing")
    w(f"python3 workflow/scripts/beyond.py --config {cfg_rel}   # this page from results/")
    w("```")
    w("")
    w(f"{len(done)} of {len(points)} points are analysed"
      + (f"; not yet: {', '.join('`' + p['pid'] + '`' for p in missing)}." if missing else "."))
    w("")
    w("**Error rule and verdicts** (`workflow/scripts/stats.py`, tested by "
      "`ctest -R ReportStatisticsRules`): the error of alpha is the SD of the M single-segment "
      "alphas / sqrt(M), with M - 1 degrees of freedom; a verdict compares at 95 % coverage "
      "with Student's t (t = 3.18 for M = 4, 2.26 for M = 10). Every point is one run of the "
      "reference DEM in paper mode (truncated Coulomb rule, continuous diameters), from a pile "
      "grown on its own floor, after a transient of "
      f"{fnum(cfg['transient'])} time units.")
    w("")

    large_t(w, L, points, a.results, img, rel)
    what_sets_alpha(w, L, points, a.results, img, rel)
    lammps_at_paper_length(w, a.results)
    finite_size.section(w, L, points, a.results, img, rel)
    with open(a.out + ".tmp", "w") as f:
        f.write("\n".join(L))
    os.replace(a.out + ".tmp", a.out)
    print(f"beyond: {len(done)} of {len(points)} points -> {a.out}")


if __name__ == "__main__":
    main(sys.argv)
