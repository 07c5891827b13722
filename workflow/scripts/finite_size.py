"""docs/beyond.md, part D: finite size. Does alpha converge as the floor widens?

The width group of workflow/beyond.yaml runs the reference DEM (paper mode, truncated Coulomb
rule, continuous diameters, H = 20) at floor widths w = 40..320 and T = 2, 5 and 20, each from a
pile grown on its own floor. Every number here is read from the points' summaries and
observables (sandpile-analyze, figure_data.py); this module selects them, fits the forms of
alpha(w) (stats.py) and draws them (figures.py).

The rule, stated before any fit and the same at every T and for every quantity:
- two forms with two parameters each are fitted to alpha(w) with the error rule's errors:
  a logarithm, alpha = a + b ln w, which steepens without a limit, and a limit,
  alpha = alpha_inf + c / w; with 4 or more widths the limit's exponent is freed too
  (alpha_inf + c w^-theta, stats.limit_fit), and its interval of alpha_inf is the profile's;
- a form describes the points when chi2 <= dof + 2 sqrt(2 dof) (stats.consistent);
- "converges" when the limit describes the points and the logarithm does not; "steepens without
  a limit over these widths" when the logarithm does and the limit does not (and, with theta
  free, when the profile leaves alpha_inf unbounded); "inconclusive" otherwise, saying why.
The errors of M = 4 segments have 3 degrees of freedom and are themselves uncertain by about
40 %, so chi2 is a guide; the step between the two widest widths is judged by the error rule's
Student's t as well.
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures  # noqa: E402
import points as pts  # noqa: E402
import stats  # noqa: E402
import tables  # noqa: E402
from points import fnum  # noqa: E402
from tables import pm  # noqa: E402

# the quantities of alpha(w): the paper's fit range, and its long-time part (below
# points.LONG_TIMES_FMAX, where T = 2 gave -1.0 at w = 80)
QUANTITIES = (("whole", "alpha (5/T_s..1/(2T))"),
              ("long", f"alpha below f = {pts.LONG_TIMES_FMAX:g} (long times)"))


def width_points(points, group="width"):
    """The analysed points of GROUP by T: {T: [(w, point)]} sorted by w."""
    by_t = {}
    for p in points:
        if p["group"] == group and p["summary"]:
            by_t.setdefault(p["T"], []).append((p["floor"], p))
    return {T: sorted(v, key=lambda r: r[0]) for T, v in sorted(by_t.items())}


def alpha_rows(rows, part):
    """(w, alpha, error, dof) of each point with an alpha over PART (points.slope_over)."""
    out = []
    for w, p in rows:
        r = pts.slope_over(p, part)
        if r and r[0] is not None and r[1]:
            out.append((w, *r))
    return out


def fit_forms(rows):
    """The forms of the module's rule fitted to ROWS (w, y, error, dof): a dict with 'log' and
    'inverse' (weighted_line's tuple), 'free' (stats.limit_fit, 4 or more widths) and the
    verdict and its reason."""
    ws, ys, es = [r[0] for r in rows], [r[1] for r in rows], [r[2] for r in rows]
    # the degrees of freedom of a fitted value's error: the fewest of its points' errors
    out = dict(n=len(rows), dof=min(r[3] for r in rows))
    if len({w for w in ws}) < 3:
        out["verdict"], out["why"] = "inconclusive", f"{len(set(ws))} widths: no form is tested"
        return out
    out["log"] = stats.weighted_line([math.log(w) for w in ws], ys, es)
    out["inverse"] = stats.weighted_line([1 / w for w in ws], ys, es)
    if len(set(ws)) >= 4:
        out["free"] = stats.limit_fit(ws, ys, es)
    log_ok = stats.consistent(*out["log"][4:6])
    inv_ok = stats.consistent(*out["inverse"][4:6])
    free = out.get("free")
    free_ok = free is not None and stats.consistent(free["chi2"], free["dof"])
    bounded = free is None or free["interval"] is not None
    if (inv_ok or (free_ok and bounded)) and not log_ok:
        out["verdict"], out["why"] = "converges", "the limit describes the points, the logarithm does not"
    elif log_ok and not inv_ok and not (free_ok and bounded):
        out["verdict"] = "steepens without a limit over these widths"
        out["why"] = "the logarithm describes the points, no limit does" + (
            " (theta free leaves alpha_inf unbounded)" if free is not None else "")
    elif log_ok:
        out["verdict"], out["why"] = "inconclusive", "both the logarithm and a limit describe the points"
    else:
        out["verdict"], out["why"] = "inconclusive", "neither form describes the points"
    # the step between the two widest widths, by the error rule
    (w1, y1, e1, d1), (w2, y2, e2, d2) = rows[-2], rows[-1]
    out["last_step"] = (w1, w2, y2 - y1, stats.difference_verdict(
        y2 - y1, math.hypot(e1, e2), min(d1, d2)))
    return out


def chi2_cell(fit):
    """'chi2 / dof' of a weighted_line fit, with 'yes'/'no' for whether it describes the points."""
    chi2, dof = fit[4], fit[5]
    return f"{chi2:.1f} / {dof} ({'yes' if stats.consistent(chi2, dof) else 'no'})"


def fits_table(w, L, by_t, part):
    """One row per T: alpha at each width, the two forms' chi2, alpha_inf, the verdict.
    Returns {T: fit_forms} for the figure and the text."""
    widths = sorted({r[0] for rows in by_t.values() for r in rows})
    L.extend(tables.header(["T"] + [f"w = {x}" for x in widths] + [
        "a + b ln w: chi2 / dof (describes?)", "b (per e-fold of w)",
        "alpha_inf + c / w: chi2 / dof (describes?)", "alpha_inf (c / w)",
        "alpha_inf + c w^-theta", "verdict"]))
    fits = {}
    for T, rows in by_t.items():
        ar = alpha_rows(rows, part)
        if not ar:
            continue
        at = {r[0]: pm(r[1], r[2]) for r in ar}
        f = fits[T] = fit_forms(ar)
        cells = [at.get(x, "") for x in widths]
        if "log" in f:
            lg, inv = f["log"], f["inverse"]
            fr = f.get("free")
            free = "needs 4 widths" if fr is None else (
                f"theta = {fr['theta']:.2f}, alpha_inf = {fmt_interval(fr)}, "
                f"chi2 / dof = {fr['chi2']:.1f} / {fr['dof']}")
            cells += [chi2_cell(lg), pm(lg[1], lg[3]), chi2_cell(inv), pm(inv[0], inv[2]), free]
        else:
            cells += [""] * 5
        w(tables.row([fnum(T)] + cells + [f"{f['verdict']} ({f['why']})"]))
    w("")
    return fits


def fmt_interval(fr):
    """alpha_inf of a free-theta fit with its profile interval, or 'unbounded'."""
    if fr["interval"] is None:
        return f"{fr['y_inf']:.2f} (interval unbounded)"
    lo, hi = fr["interval"]
    return f"{fr['y_inf']:.3f} ({lo:.3f}..{hi:.3f})"


def steady_table(w, L, by_t):
    """Each width point's pile over the tenths of its record (n_pile, y_top) and its times."""
    L.extend(tables.header(["w", "T", "n_pile (tenths: min..max, first -> last)",
                            "y_top (tenths: min..max)", "simulation wall"]))
    for T, rows in by_t.items():
        for floor, p in rows:
            o = pts.observables(p)
            if not o:
                w(tables.row([floor, fnum(T), "no observables", "", ""]))
                continue
            n, y = o["n_pile"]["tenths"], o["y_top"]["tenths"]
            wall = f"{p['wall_s'] / 3600:.2f} h" if p["wall_s"] else "n/a"
            w(tables.row([floor, fnum(T), f"{min(n):.0f}..{max(n):.0f} ({n[0]:.0f} -> {n[-1]:.0f})",
                          f"{min(y):.2f}..{max(y):.2f}", wall]))
    w("")


def outflow_table(w, L, by_t):
    """The outflow avalanches (part B1's definition) against w at each T: T_a, T_c, T_c/T_a
    with block errors, and the exponent of a power law in w of each, fitted with those errors.
    Returns the power-law fits {(T, key): weighted_line}."""
    keys = (("T_a", "T_a"), ("T_c", "T_c"), ("T_c_over_T_a", "T_c / T_a"))
    L.extend(tables.header(["T", "w", "avalanches per feed", "T_a", "T_c", "T_c / T_a"]))
    laws = {}
    for T, rows in by_t.items():
        got = {k: [] for k, _ in keys}
        for floor, p in rows:
            o = p["summary"].get("outflow_avalanches")
            if not o or not o["n_avalanches"]:
                continue
            vals = [(o["T_a"]["mean"], o["T_a"]["mean_block_stderr"]),
                    (o["T_c"]["mean"], o["T_c"]["mean_block_stderr"]),
                    (o["T_c_over_T_a"], o["T_c_over_T_a_block_stderr"])]
            for (k, _), (v, e) in zip(keys, vals):
                if v and e:
                    got[k].append((floor, v, e))
            w(tables.row([fnum(T), floor, f"{o['avalanches_per_feed']:.3f}",
                          *[tables.pm_sig(v, e) for v, e in vals]]))
        for k, _ in keys:
            if len({r[0] for r in got[k]}) >= 3:
                laws[(T, k)] = stats.weighted_line([math.log(r[0]) for r in got[k]],
                                                   [math.log(r[1]) for r in got[k]],
                                                   [r[2] / r[1] for r in got[k]])
    w("")
    if laws:
        parts = []
        for T in by_t:
            cells = [f"{name} ~ w^{pm(laws[(T, k)][1], laws[(T, k)][3], 2)} "
                     f"(chi2 / dof {laws[(T, k)][4]:.1f} / {laws[(T, k)][5]})"
                     for k, name in keys if (T, k) in laws]
            if cells:
                parts.append(f"T = {fnum(T)}: " + ", ".join(cells))
        w("Power laws in w through these (weighted by the block errors, relative): "
          + "; ".join(parts) + ".")
        w("")
    return laws


def lammps_width(w, L, points, results):
    """The width effect in the other engine: the LAMMPS path at w = 40 (group width_lammps)
    against the reference DEM's w = 40 point, and each engine's alpha(40) - alpha(80) at T = 2
    (w = 80: each engine's M = 10 run of the paper campaign in results/)."""
    lmp40 = [p for p in points if p["group"] == "width_lammps"]
    w("### D2. The width effect in the other engine")
    w("")
    if not lmp40 or not lmp40[0]["summary"]:
        w("The LAMMPS path's w = 40 point (`lammps_truncate_classes_w40/T2_H20_s1_M4`, 2 ranks) "
          "is not analysed yet.")
        w("")
        return
    lp = lmp40[0]
    T = lp["T"]
    dem = {p["floor"]: p for p in points if p["group"] == "width" and p["T"] == T
           and p["summary"]}
    lmp80 = pts.load([dict(pid=f"lammps_truncate_classes/T{fnum(T)}_H20_s1_M10",
                           floor=pts.FLOOR, T=T, M=10)], results)[0]
    # w = 80: each engine's paper-campaign run (M = 10, seed 1), the same protocol for both
    dem80 = pts.load([dict(pid=f"dem_truncate_continuous/T{fnum(T)}_H20_s1_M10",
                           floor=pts.FLOOR, T=T, M=10)], results)[0]
    engines = [("LAMMPS path (classes)", {40: lp, 80: lmp80 if lmp80["summary"] else None}),
               ("reference DEM (continuous)", {40: dem.get(40),
                                               80: dem80 if dem80["summary"] else None})]
    if lp["wall_s"]:
        w(f"The LAMMPS path's w = 40 point (`{lp['pid']}`, its own pile grown by inputs/sandpile.in "
          f"at w = 40, M = {lp['M']}, {lp['summary']['spectrum']['x_top']['segments']} segments "
          f"analysed) took {lp['wall_s'] / 3600:.1f} h of LAMMPS loop time on 2 ranks (sharing "
          "the machine with the campaign). Each engine's step from w = 80 to 40, and the two "
          "engines at w = 40:")
        w("")
    L.extend(tables.header(["engine", "part", "alpha, w = 40", "alpha, w = 80 (M)",
                            "alpha(40) - alpha(80)", "resolved at 95 %?"]))
    steps = {}
    for name, at in engines:
        for part, label in QUANTITIES:
            r40 = pts.slope_over(at[40], part) if at[40] else None
            r80 = pts.slope_over(at[80], part) if at[80] else None
            if not r40 or not r80 or r40[0] is None or r80[0] is None:
                w(tables.row([name, label, "n/a", "n/a", "", ""]))
                continue
            d = r40[0] - r80[0]
            e = math.hypot(r40[1], r80[1])
            steps[(name, part)] = (d, e, min(r40[2], r80[2]))
            w(tables.row([name, label, pm(r40[0], r40[1]), f"{pm(r80[0], r80[1])} ({at[80]['M']})",
                          pm(d, e), stats.difference_verdict(d, e, min(r40[2], r80[2]))]))
    w("")
    r_l, r_d = pts.slope_over(lp, "whole"), pts.slope_over(dem.get(40), "whole")
    if r_l and r_d and r_l[0] is not None and r_d[0] is not None:
        d = r_l[0] - r_d[0]
        e = math.hypot(r_l[1], r_d[1])
        w(f"At w = 40 the two engines' alpha differ by {pm(d, e)} "
          f"({stats.difference_verdict(d, e, min(r_l[2], r_d[2]))}); the LAMMPS path's discs "
          "come in classes of diameter, the reference DEM's are continuous, so a difference "
          "of the level is the two approximations of the model, as part C says; what this "
          "part tests is the step with w.")
        w("")
    key = ("LAMMPS path (classes)", "whole"), ("reference DEM (continuous)", "whole")
    if all(k in steps for k in key):
        (dl, el, fl), (dd, ed, fd) = steps[key[0]], steps[key[1]]
        both = stats.difference_verdict(dl - dd, math.hypot(el, ed), min(fl, fd))
        in_lammps = stats.difference_verdict(dl, el, fl)
        w(f"**Verdict.** Halving the floor from 80 to 40 changes alpha by {pm(dl, el)} in the "
          f"LAMMPS path ({in_lammps}) and by {pm(dd, ed)} in the reference DEM; the two steps "
          f"differ by {pm(dl - dd, math.hypot(el, ed))} ({both}). " + (
              "The width effect is there in both engines, and their steps agree within their "
              "errors: it is not a property of one engine." if in_lammps.startswith("resolved") and dl > 0
              and not both.startswith("resolved") else
              "The LAMMPS path does not resolve the step; " + (
                  "the two steps agree within their errors, so the test cannot tell." if
                  not both.startswith("resolved") else "and it differs from the reference "
                  "DEM's: the width effect is not the same in both engines.")
              if not in_lammps.startswith("resolved") else
              "Both engines resolve a step, and the steps differ: the size of the width "
              "effect depends on the engine."))
        w("")


def section(w, L, points, results, img, rel):
    """Part D of docs/beyond.md."""
    w("## D. Finite size: does alpha converge as the floor widens?")
    w("")
    w("The paper measured its 1/f at T = 2 on one floor, 80 discs. Parts B1 and B2 find alpha "
      "steeper on wider floors at every T. If it keeps steepening, the paper's 1/f is a "
      "property of w = 80; if it converges, the limit is the sandpile's. The rule of the "
      "verdict is stated once, before any fit (`workflow/scripts/finite_size.py`): the "
      "logarithm a + b ln w (no limit) and the limit alpha_inf + c / w (with 4 or more widths "
      "also alpha_inf + c w^-theta, theta free, alpha_inf's interval from the profile of chi2, "
      "Delta chi2 = 1) are fitted with the error rule's errors; a form describes the points "
      "when chi2 <= dof + 2 sqrt(2 dof); \"converges\" when a limit does and the logarithm "
      "does not, \"steepens without a limit over these widths\" when the logarithm does and "
      "no limit does, \"inconclusive\" otherwise. The same rule at every T, for the paper's "
      "fit range and for its long-time part.")
    w("")
    by_t = width_points(points)
    if not by_t:
        w("No width point is analysed yet.")
        w("")
        return
    missing = [p["pid"] for p in points if p["group"] == "width" and not p["summary"]]
    if missing:
        w("Not analysed yet: " + ", ".join(f"`{m}`" for m in missing) + " (their piles grow "
          "5000 (w/80)^2 time units first; docs/workflow.md resumes them from `carry/`).")
        w("")
    w("**Steady state.** Each point's pile over the tenths of its record:")
    w("")
    steady_table(w, L, by_t)
    fits = {}
    for part, label in QUANTITIES:
        w(f"**{label[0].upper() + label[1:]} against w** (error: segment SD / sqrt(M)):")
        w("")
        fits[part] = fits_table(w, L, by_t, part)
    fig = figures.figure_alpha_w({part: {T: (alpha_rows(rows, part), fits[part].get(T))
                                         for T, rows in by_t.items()} for part, _ in QUANTITIES},
                                 os.path.join(img, "alpha_w.png"), img)
    if fig:
        w(f"![alpha against the floor width]({rel(fig)})")
        w("")
    verdict_on_the_paper(w, fits)
    w("**The avalanches of the outflow against w** (part B1's definition, block errors):")
    w("")
    outflow_table(w, L, by_t)
    lammps_width(w, L, points, results)


def verdict_on_the_paper(w, fits):
    """The verdict on the paper's 1/f at T = 2 (a statement about w = 80 or about the sandpile)
    and on the long-time part, from the fits of fit_forms."""
    whole, long_ = fits["whole"].get(2.0), fits["long"].get(2.0)
    if not whole or "log" not in whole:
        return
    a, b = whole["log"][0], whole["log"][1]
    text = [f"**Verdict on the paper's \"1/f at T = 2\".** Over w = 40..{whole['last_step'][1]}: "
            f"{whole['verdict']} ({whole['why']})."]
    if b < 0:
        text.append(f"On the logarithm alpha = -1 at w = {math.exp((-1 - a) / b):.0f} and alpha "
                    f"steepens by {pm(-b * math.log(2), whole['log'][3] * math.log(2))} per "
                    "doubling of the floor.")
    w1, w2, d, v = whole["last_step"]
    text.append(f"From w = {w1} to {w2} alpha moves by {d:+.3f} ({v}).")
    ai, ei = whole["inverse"][0], whole["inverse"][2]
    dof = whole["dof"]
    if whole["verdict"] == "converges":
        text.append("The paper's exponent is then a value on the way to the sandpile's limit, "
                    f"alpha_inf = {pm(ai, ei)} ({stats.verdict(ai, ei, dof, -1.0)} with -1), "
                    "not the limit itself.")
    elif d < 0 and v.startswith("resolved"):
        text.append("Whichever form holds, alpha at T = 2 is not a width-independent -1: it is "
                    f"still moving at the widest widths, and even the limit form's alpha_inf = "
                    f"{pm(ai, ei)} {stats.verdict(ai, ei, dof, -1.0).replace('agrees', 'agrees with -1').replace('differs', 'differs from -1')}. So the "
                    "paper's 1/f at T = 2 is a statement about its floor, w = 80, not about the "
                    "sandpile, as far as these widths reach.")
    else:
        text.append("The widths do not resolve a step at the widest floors: the 1/f at "
                    "T = 2 is not shown to depend on the floor beyond them.")
    if long_ and "log" in long_:
        w1, w2, d, v = long_["last_step"]
        text.append(f"The long-time part moves with w too: {long_['verdict']} ({long_['why']}); "
                    f"from w = {w1} to {w2} it moves by {d:+.3f} ({v}).")
    w(" ".join(text))
    w("")
