"""docs/beyond.md, part B: the follow-up's claim tested on avalanches of the outflow.

The follow-up (C. Urabe, arXiv:0706.3432) is known here by its abstract alone: alpha depends on
T and on the floor width; the surface is characterised by the lifetime of an avalanche, T_a,
and the time needed to cause one (called T_s there, T_c here); it is fluid-like at T_a ~ T_c,
solid-like at T_a << T_c; alpha is a function of T_c / T_a. The avalanches are those of the
outflow (sandpile-analyze's `outflow_avalanches`, docs/analysis.md): every number here is read
from the points' summaries; this module selects, tests (stats.py) and draws (figures.py).

The points: every reference-DEM point in paper mode with the truncated Coulomb rule, continuous
diameters and H = 20 that RESULTS holds, at every width; of one run (a setup, T and seed) its
longest (a run with more segments continues the one with fewer).
"""

import glob
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures  # noqa: E402
import naming  # noqa: E402
import points as pts  # noqa: E402
import stats  # noqa: E402
import tables  # noqa: E402
from points import fnum  # noqa: E402
from tables import pm  # noqa: E402

# the model of the collapse, the same at every merge gap and for both variables: alpha as a
# quadratic in the logarithm of the variable
DEGREE = 2


def load(results):
    """The points (dicts: floor, T, seed, M, pid, summary), one per run, its longest."""
    best = {}
    for path in sorted(glob.glob(os.path.join(results, "dem_truncate_continuous*", "*",
                                              "summary.json"))):
        point_dir = os.path.dirname(path)
        setup, name = os.path.basename(os.path.dirname(point_dir)), os.path.basename(point_dir)
        try:
            ms, mp = naming.parse_setup(setup), naming.parse_point(name, naming.SEGMENT_LENGTH)
        except ValueError:
            continue
        if (ms["engine"], ms["coulomb"], ms["diameters"]) != ("dem", "truncate", "continuous") \
                or mp["H"] != "20":
            continue
        with open(path) as f:
            s = json.load(f)
        p = dict(floor=ms["floor"], T=float(mp["T"]), seed=int(mp["seed"]), M=mp["M"],
                 pid=f"{setup}/{name}", summary=s)
        key = (p["floor"], p["T"], p["seed"])
        if key not in best or p["M"] > best[key]["M"]:
            best[key] = p
    return [best[k] for k in sorted(best)]


def ratio_at(o, gap):
    """(T_c / T_a, its block error) of the outflow avalanches at merge gap GAP, from the
    primary detection (gap == merge_gap) or the scan."""
    if gap == o["merge_gap"]:
        return o["T_c_over_T_a"], o["T_c_over_T_a_block_stderr"]
    for r in o["merge_gap_scan"]:
        if r["merge_gap"] == gap:
            return r["T_c_over_T_a"], r["T_c_over_T_a_block_stderr"]
    return None, None


def collapse_points(ps, gap):
    """The points with alpha's error and T_c / T_a with its block error at merge gap GAP."""
    out = []
    for p in ps:
        o = p["summary"].get("outflow_avalanches")
        al, err, _ = pts.alpha_of(p["summary"]["spectrum"]["x_top"])
        if not o or al is None or not err:
            continue
        r, re_ = ratio_at(o, gap)
        if r is None or not re_ or r <= 0:
            continue
        out.append(dict(floor=p["floor"], T=p["T"], seed=p["seed"], alpha=al, alpha_err=err,
                        ratio=r, ratio_err=re_))
    return out


def fit(cs):
    """alpha as a quadratic in ln(T_c/T_a), errors of both weighed (effective variance), and in
    ln T (alpha's errors alone: T is set): coefficients, chi2, dof, one curve? for each."""
    xs = [math.log(c["ratio"]) for c in cs]
    ys = [c["alpha"] for c in cs]
    es = [c["alpha_err"] for c in cs]
    coef, chi2, dof, _ = stats.weighted_fit_xy(xs, ys, [c["ratio_err"] / c["ratio"] for c in cs],
                                               es, DEGREE)
    coef_t, chi2_t, dof_t = stats.weighted_fit([math.log(c["T"]) for c in cs], ys, es, DEGREE)
    return dict(coef=coef, chi2=chi2, dof=dof, one=stats.consistent(chi2, dof), coef_t=coef_t,
                chi2_t=chi2_t, dof_t=dof_t, one_t=stats.consistent(chi2_t, dof_t))


def verdict(f):
    """The criterion, stated once: the claim holds when alpha is one curve of ln(T_c/T_a) and not
    one of ln T (T_c/T_a then orders the widths, as T alone cannot); it does not hold when alpha
    is not one curve of ln(T_c/T_a); inconclusive when both are one curve."""
    if not f["one"]:
        return "does not hold"
    return "inconclusive" if f["one_t"] else "holds"


def is_locked(a):
    """Whether the starts of avalanche statistics A are locked to the feed: Rayleigh's p < 1e-3
    (the one criterion of this part)."""
    ph = (a or {}).get("start_phase")
    return bool(ph and ph["rayleigh_p"] is not None and ph["rayleigh_p"] < 1e-3)


def phase_cell(ph):
    """R of a feed phase (and Rayleigh's p), or blank."""
    if not ph or ph["resultant"] is None:
        return ""
    return f"{ph['resultant']:.2f} (p {ph['rayleigh_p']:.1g})"


def table(w, ps):
    """One row per point: the outflow avalanches and the feed phase of both rules' starts."""
    w("| w | T | seed | M | alpha | avalanches (per feed) | size | T_a | T_c | T_c / T_a | "
      "R of the starts: outflow | R: energy rule |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for p in ps:
        s = p["summary"]
        o = s.get("outflow_avalanches")
        al, err, _ = pts.alpha_of(s["spectrum"]["x_top"])
        if not o:
            w(tables.row([p["floor"], fnum(p["T"]), p["seed"], p["M"], pm(al, err),
                          "no n_removed"] + [""] * 6))
            continue
        e = s.get("avalanches") or {}
        w(tables.row([p["floor"], fnum(p["T"]), p["seed"], p["M"], pm(al, err),
                      f"{o['n_avalanches']} ({o['avalanches_per_feed']:.2f})",
                      f"{o['size']['mean']:.2f}",
                      tables.pm_sig(o["T_a"]["mean"], o["T_a"]["mean_block_stderr"]),
                      tables.pm_sig(o["T_c"]["mean"], o["T_c"]["mean_block_stderr"]),
                      tables.pm_sig(o["T_c_over_T_a"], o["T_c_over_T_a_block_stderr"]),
                      phase_cell(o.get("start_phase")), phase_cell(e.get("start_phase"))]))
    w("")


def fluid_solid(w, ps):
    """The fluid-like / solid-like description as a statement of its own: along T_c/T_a of the
    outflow, whether the outflow's starts lock to the feed (a solid surface that one landing
    sets off; Rayleigh's p < 1e-3) and the fraction of the time the outflow runs."""
    rows = []
    for p in ps:
        o = p["summary"]["outflow_avalanches"]
        ph = o.get("start_phase")
        if o["T_c_over_T_a"] is None or not ph or ph["rayleigh_p"] is None:
            continue
        rows.append((o["T_c_over_T_a"], is_locked(o), ph["resultant"],
                     o["active_fraction"], p))
    if not rows:
        return
    rows.sort(key=lambda r: r[0])
    free = [r for r in rows if not r[1]]
    locked = [r for r in rows if r[1]]
    line = ("**Fluid-like and solid-like, as a statement of its own.** Along T_c/T_a of the "
            "outflow, the outflow runs " +
            f"{100 * rows[0][3]:.0f} % of the time at the smallest ratio ({rows[0][0]:.3g}) and "
            f"{100 * rows[-1][3]:.1f} % at the largest ({rows[-1][0]:.3g}). ")
    if locked and free:
        first_locked = locked[0]
        line += (f"Its starts are independent of the feed (Rayleigh's p >= 1e-3) at every ratio "
                 f"up to {max(r[0] for r in free):.3g} and locked to it from "
                 f"{first_locked[0]:.3g} (w = {first_locked[4]['floor']}, T = "
                 f"{fnum(first_locked[4]['T'])}, R = {first_locked[2]:.2f}) on"
                 + ("" if all(r[0] >= first_locked[0] for r in locked) and
                    all(r[0] < first_locked[0] for r in free) else
                    " (the two ranges overlap)") +
                 ": a surface whose avalanches are each set off by one landing, which is what "
                 f"solid-like means, appears from T_c/T_a ~ {first_locked[0]:.2g} on, not "
                 f"where T_c/T_a passes 1; no point here has T_c/T_a below {rows[0][0]:.2g}.")
    else:
        line += ("Its starts are " + ("all locked to" if locked else "nowhere locked to") +
                 " the feed.")
    w(line)
    w("")


def section(w, results, img, rel):
    """Part B of docs/beyond.md (w: the page's line writer; img: the figures' directory; rel:
    a figure's path relative to the page)."""
    ps = load(results)
    with_outflow = [p for p in ps if p["summary"].get("outflow_avalanches")]
    w("### B1. Avalanches that are not the feed: the outflow")
    w("")
    w("Only the follow-up's abstract is known here. It leaves open how an avalanche is "
      "detected (in which quantity, with which threshold), how T_a and T_c are averaged, over "
      "which T and widths the claim was made, and the form of the function: each verdict below "
      "is on this package's definitions, which are stated, and would change if the paper's own "
      "differed.")
    w("")
    w("An avalanche here is a burst of the outflow, the discs that leave over the floor's edges "
      "(the reference DEM's `n_removed`; docs/analysis.md, \"Avalanches of the outflow\"): a "
      "run of time units in which discs leave, T_a its length, T_c the quiet time to the next, "
      "size the discs it carried off. It counts discs, not summed energy, so it does not grow "
      "with the pile, and it sees only mass carried all the way down a slope: a landing disc "
      "that stops adds nothing. The primary rule merges nothing (no parameter, fixed before any "
      "fit); merge gaps of 2 to 50 time units are its sensitivity. R is the resultant length of "
      "the starts' phases after the last release (0: spread over the feed cycle, 1: all at one "
      "phase; Rayleigh's p for starts independent of the feed); at T <= 10 the 1-unit sampling "
      "resolves the phase to 1/T of the cycle. Errors: block errors over the run's segments.")
    w("")
    table(w, ps)
    if not with_outflow:
        w("No point has an outflow series yet.")
        w("")
        return
    locked = [p for p in with_outflow if is_locked(p["summary"]["outflow_avalanches"])]
    energy_locked = [p for p in with_outflow if is_locked(p["summary"].get("avalanches"))]
    w("**Feed locking** (Rayleigh's p < 1e-3). Outflow starts locked at (w, T) = " +
      (", ".join(f"({p['floor']}, {fnum(p['T'])})" for p in locked) or "none") +
      "; energy-rule starts locked at " +
      (", ".join(f"({p['floor']}, {fnum(p['T'])})" for p in energy_locked) or "none") +
      ". At large T the pile rests between feeds and an avalanche is set off by a landing: its "
      "outflow then follows the release by the time it takes to run down, which is the "
      "solid-like regime the follow-up describes, not the detector seeing the feed; the energy "
      "rule, by contrast, starts on the landing itself.")
    w("")
    gaps = [0] + [r["merge_gap"] for r in with_outflow[0]["summary"]["outflow_avalanches"][
        "merge_gap_scan"] if r["merge_gap"] != 0]
    fig = figures.figure_ratio_gap(
        [(p["floor"], p["T"], p["seed"],
          [(g, ratio_at(p["summary"]["outflow_avalanches"], g)[0]) for g in gaps])
         for p in with_outflow], os.path.join(img, "ratio_gap.png"), img)
    w(f"![T_c/T_a against the merge gap]({rel(fig)})")
    w("")
    fluid_solid(w, with_outflow)
    rows, primary = [], None
    for g in gaps:
        cs = collapse_points(with_outflow, g)
        if len(cs) < DEGREE + 3:
            continue
        f = fit(cs)
        rows.append((g, len(cs), f))
        if g == 0:
            primary = (cs, f)
    if not primary:
        w("The collapse needs at least 5 points with T_c / T_a and its block error.")
        w("")
        return
    cs, f = primary
    fig = figures.figure_collapse_fit(cs, f["coef"], os.path.join(img, "collapse_outflow.png"),
                                      img)
    w(f"![alpha against T_c/T_a of the outflow]({rel(fig)})")
    w("")
    w(f"**Collapse** (one model at every merge gap: alpha as a quadratic in ln(T_c/T_a), the "
      f"errors of both coordinates weighed by effective variance, against the same quadratic in "
      f"ln T; one curve when chi2 <= dof + 2 sqrt(2 dof)). Criterion, stated once: the claim "
      f"holds when alpha is one curve of ln(T_c/T_a) and not of ln T; it does not hold when it "
      f"is not one curve of ln(T_c/T_a); inconclusive when both are one curve. The primary rule "
      f"(merge gap 0) decides; the other gaps are its sensitivity.")
    w("")
    w("| merge gap | points | ln(T_c/T_a): chi2 / dof | one curve? | ln T: chi2 / dof | "
      "one curve? | verdict |")
    w("|---|---|---|---|---|---|---|")
    for g, n, fg in rows:
        w(tables.row([f"{fnum(g)}{' (primary)' if g == 0 else ''}", n,
                      f"{fg['chi2']:.1f} / {fg['dof']}", "yes" if fg["one"] else "no",
                      f"{fg['chi2_t']:.1f} / {fg['dof_t']}", "yes" if fg["one_t"] else "no",
                      verdict(fg)]))
    w("")
    agree = [g for g, _, fg in rows if verdict(fg) == verdict(f)]
    differ = [g for g, _, fg in rows if verdict(fg) != verdict(f)]
    w(f"**Verdict** (primary rule, {len(cs)} points, T = "
      f"{fnum(min(c['T'] for c in cs))}..{fnum(max(c['T'] for c in cs))}, w = "
      f"{', '.join(str(x) for x in sorted({c['floor'] for c in cs}))}): the follow-up's claim "
      f"that alpha is a function of T_c/T_a **{verdict(f)}** on these points. Merge gaps with "
      f"the same verdict: {', '.join(fnum(g) for g in agree)}" +
      (f"; with another: {', '.join(fnum(g) for g in differ)} (the collapse rests on "
       f"bursts counted at the sampling's resolution; merged into longer avalanches, the "
       f"points no longer lie on one curve)." if differ else "."))
    w("")
    w("What T_c/T_a carries. Mass balance in a steady state (every fed disc leaves once) gives "
      "mean T_a + mean T_c = T x mean size, so T_c/T_a ~ T x (size / T_a) - 1: the feed "
      "interval times the outflow's intensity within a burst. At one width the ratio grows "
      "almost in proportion to T; across widths, at one T, it grows with w because bursts "
      "carry more discs on a wider pile. It is this second dependence that lets one curve "
      "through all the widths where T alone (above) cannot order them.")
    w("")
