"""The paper's claims (Urabe 2005), each with our number per engine and its verdict.

claims(points) gives the rows of the claims table of docs/reproduction.md (tables.claims_table
lays them out): the claim, the paper's value, and per engine of ENGINES a cell (ours, verdict).
Each claim is one function of (campaign, setup) that gives its cell for one engine; claims()
lists them with their text and the paper's value. The numbers are the points' (points.py) and
every verdict is one of stats.py's rules: the 95 % interval of Student's t against the paper's
value (stats.verdict), a difference resolved or not (stats.difference_verdict), a sign
(stats.sign_verdict), one constant (stats.constancy); the few claims that rest on a criterion
of their own state it in the claim's text.
"""

import functools
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import points as pts  # noqa: E402  (the points and their numbers)
import series  # noqa: E402  (numbers of the archived series)
import stats  # noqa: E402  (the error rule and the verdicts)
from points import fnum  # noqa: E402
from tables import fmt_num, pm  # noqa: E402  (the number formats)

# The paper's plateau of alpha, 10 < T < 60, with its uncertainty (the only one it gives)
PAPER_PLATEAU = (-1.43, 0.03)
# The engines compared with the paper: (setup, name in the table)
ENGINES = [("dem_truncate_continuous", "reference DEM (paper mode, truncate)"),
           ("lammps_truncate_classes", "LAMMPS path (inputs/sandpile.in)")]
H_VALUES = (20, 40, 60, 80, 110)  # the paper's Fig. 4(a)
# "Avalanches rarely occur on both slopes at once": both slopes above a threshold together at
# least 5 % less often than independent slopes would be (a smaller deviation, however well
# resolved, is no rarity)
RARER_THAN_CHANCE = 0.95
# ... counted where a slope's kinetic energy E is that of a flow, more than one disc falling a
# diameter (series.BOTH_SLOPES_THRESHOLDS); the lowest threshold, any disc moving, is shown too
FLOW_ENERGY = 0.5
# The values of T at H = 20 along which the switchings and the error bars are followed (Fig. 4b)
SWITCHING_TS = (2, 3, 5, 10, 20, 40, 60, 80)
# "Few intervals with waiting time longer than 100": of K(t)'s intervals, longer than LONG_WAIT,
# fewer than FEW_INTERVALS of them
LONG_WAIT = 100.0
FEW_INTERVALS = 0.01
# The floor widths' campaign (workflow/beyond.yaml, the follow-up): M = 4 segments, seed 1
WIDTH_SEGMENTS = 4


class Campaign:
    """The points a claim reads, where their archives are, and the lookups every claim shares.
    ARCHIVES: the results directory whose points keep their archives (series.py reads them for
    the claims no summary holds); None: the points' own directories."""

    def __init__(self, points, archives=None):
        self.points = points
        self.archives = archives

    def archived(self, p):
        """The point's archived series (series.point_series); None without one."""
        root = self.archives if self.archives else os.path.dirname(os.path.dirname(p["dir"]))
        return series.point_series(root, p, p["Ts"])

    def absent(self, setup, *points_needed):
        """The cell of a claim an engine has no result for: its points are in the campaign
        but not analysed yet, or the campaign does not run them for this engine."""
        planned = any(pts.find(self.points, setup=setup, T=T, H=H) for T, H in points_needed)
        return ("not run yet" if planned else "not in the campaign", "—")

    def analysed(self, setup, T, H):
        """The analysed runs of a point, seed 1 first."""
        ps = [p for p in pts.find(self.points, setup=setup, T=T, H=H) if p["summary"]]
        return sorted(ps, key=lambda p: str(p["seed"]))

    def seed_one(self, setup, T, H):
        """The analysed run of seed 1 of a point, None without one."""
        ps = [p for p in self.analysed(setup, T, H) if str(p["seed"]) == "1"]
        return ps[0] if ps else None

    def results(self):
        """The results directory the points' summaries are read from."""
        return os.path.dirname(os.path.dirname(self.points[0]["dir"])) if self.points else "."


def seeds_note(n):
    """Rows that combine the runs of several seeds (points.combine_part) say how many."""
    return f" (mean of {n} seeds)" if n > 1 else ""


def seed_note(ps):
    """Rows that read one run of a point with several seeds say which."""
    return f" (seed {ps[0]['seed']}, 1 of {len(ps)} seeds)" if len(ps) > 1 else ""


def alpha_plus_d_rows(p):
    """alpha + D of point P for every pairing: alpha of K(t) and of the filtered K(t), over the
    whole fit range and over the long times (5/T_s..0.01), each with the error rule of alpha,
    plus D_lsq (its error with Student's t for the fit's bins - 2 degrees of freedom) and D_mle
    (asymptotic); the sum's error in quadrature, its degrees of freedom the smaller of the two.
    Rows: dicts of alpha_label, alpha, D_label, D, sum, err, dof."""
    sw = p["summary"].get("switching") or {}
    rows = []
    for name, label in (("K", "alpha_K"), ("K_filtered", "alpha_K filtered")):
        for part, part_label in (("whole", "whole range"), ("long", "long times")):
            fit = pts.slope_over(p, part, name)
            if not fit or fit[0] is None or not fit[1]:
                continue
            a, ae, ad = fit
            for d_key, d_dof in (("D_lsq", (sw.get("D_lsq_bins") or 3) - 2),
                                 ("D_mle", stats.MANY)):
                dv, de = sw.get(d_key), sw.get(d_key + "_stderr")
                if dv is None or de is None:
                    continue
                rows.append(dict(alpha_label=f"{label} ({part_label})", alpha=a, D_label=d_key,
                                 D=dv, sum=a + dv, err=math.hypot(ae, de),
                                 dof=max(1, min(ad, d_dof))))
    return rows


# --- alpha of x_top against T and H (Figs. 3, 4) ---------------------------------------------


def alpha_cell(c, setup, T, H, paper, paper_err=0.0):
    """alpha of x_top at (T, H), the seeds combined, against the paper's value."""
    m, e, dof, sd, n = pts.combine(pts.find(c.points, setup=setup, T=T, H=H))
    if m is None:
        return c.absent(setup, (T, H))
    ps = c.analysed(setup, T, H)
    M = ps[0]["M"] if ps else 0
    seg_sd = pts.spectrum(ps[0])["alpha_segment_sd"] if ps else None
    runs = f", {n} seeds, SD over seeds {sd:.3f}" if n > 1 else ""
    return (pm(m, e) + f" (M = {M}, segment SD {fmt_num(seg_sd)}{runs})",
            stats.verdict(m, e, dof, paper, paper_err))


def below_minus_one_cell(c, setup):
    """Fig. 3: at T = 80 (H = 110) the exponent is below -1."""
    m, e, dof, _, _ = pts.combine(pts.find(c.points, setup=setup, T=80, H=110))
    if m is None:
        return c.absent(setup, (80, 110))
    n = (m + 1) / e
    return (pm(m, e), {
        "agrees": f"agrees ({n:+.1f} σ from -1)",
        "not resolved": f"not resolved ({n:+.1f} σ from -1, inside t = {stats.t975(dof):.2f})",
        "differs": f"differs ({n:+.1f} σ from -1)"}[stats.sign_verdict(-(m + 1), e, dof)])


def decrease_beyond_60_cell(c, setup):
    """alpha(80) - alpha(60) at H = 20: a decrease resolved or not."""
    m60, e60, dof60, _, _ = pts.combine(pts.find(c.points, setup=setup, T=60, H=20))
    m80, e80, dof80, _, _ = pts.combine(pts.find(c.points, setup=setup, T=80, H=20))
    if m60 is None or m80 is None:
        return c.absent(setup, (60, 20), (80, 20))
    d, s = m80 - m60, math.hypot(e60, e80)
    dv = stats.difference_verdict(d, s, min(dof60, dof80))
    return (f"alpha(80) - alpha(60) = {pm(d, s)}",
            "agrees (a decrease resolved)" if dv.startswith("resolved: negative") else
            dv if dv.startswith("not resolved") else "differs (an increase)")


def insensitive_to_h_cell(c, setup):
    """alpha at T = 2 over the paper's H values: one constant or not (chi2)."""
    vals = []
    for H in H_VALUES:
        m, e = pts.combine(pts.find(c.points, setup=setup, T=2, H=H))[:2]
        if m is not None:
            vals.append((H, m, e))
    if len(vals) < 2:
        return c.absent(setup, *[(2, H) for H in H_VALUES[1:]])
    chi2, dof, constant = stats.constancy([v[1] for v in vals], [v[2] for v in vals])
    lo, hi = min(vals, key=lambda v: v[1]), max(vals, key=lambda v: v[1])
    return (f"{len(vals)} H values: alpha from {lo[1]:.3f} (H = {lo[0]}) to "
            f"{hi[1]:.3f} (H = {hi[0]}); chi2/dof = {chi2:.1f}/{dof}",
            "agrees" if constant else "differs (alpha depends on H)")


def insensitive_to_h_long_cell(c, setup):
    """alpha at T = 2 over the long times across H, the seeds combined: one constant or not
    (chi2)."""
    vals = []
    for H in H_VALUES:
        m, e, _, _, n = pts.combine_part(c.analysed(setup, 2, H), "long")
        if m is not None and e:
            vals.append((H, m, e, n))
    if len(vals) < 2:
        return c.absent(setup, *[(2, H) for H in H_VALUES[1:]])
    chi2, dof, constant = stats.constancy([v[1] for v in vals], [v[2] for v in vals])
    return (", ".join(f"H = {H}: {pm(m, e)}{seeds_note(n)}" for H, m, e, n in vals)
            + f"; chi2/dof = {chi2:.1f}/{dof}",
            "agrees" if constant else "differs (depends on H)")


def error_bars_cell(c, setup):
    """The error bars of alpha against T at H = 20 (Fig. 4b): at each T the fit range in
    decades, alpha's error (the error rule) and the single-segment SD (the paper's error bar;
    the seeds' pooled). Verdicts: ln SD falls as the fit range's decades grow, and grows as
    alpha leaves -1 (weighted least squares, ln SD's error 1 / sqrt(2 dof), Student's t for
    the points - 2)."""
    rows = []
    for T in SWITCHING_TS:
        ps = [p for p in c.analysed(setup, T, 20) if pts.spectrum(p)["alpha"] is not None]
        m, e, _, _, _ = pts.combine(ps)
        if m is None or not e:
            continue
        var = [(pts.spectrum(p)["alpha_segment_sd"] ** 2, p["M"] - 1) for p in ps]
        dof = sum(d for _, d in var)
        sd = math.sqrt(sum(v * d for v, d in var) / dof)
        fmin, fmax = pts.fit_ranges(ps[0])["whole"]
        rows.append((T, math.log10(fmax / fmin), m, e, sd, 1 / math.sqrt(2 * dof)))
    if len(rows) < 3:
        return (f"{len(rows)} values of T in the campaign: too few", "—")
    txt = "; ".join(f"T = {fnum(T)}: {d:.1f} decades, ± {e:.3f} (SD {sd:.3f})"
                    for T, d, _, e, sd, _ in rows)
    lnsd, errs = [math.log(r[4]) for r in rows], [r[5] for r in rows]
    b_d, se_d = stats.weighted_slope([r[1] for r in rows], lnsd, errs)
    b_a, se_a = stats.weighted_slope([abs(r[2] + 1) for r in rows], lnsd, errs)
    v_d = stats.sign_verdict(-b_d, se_d, len(rows) - 2)
    v_a = stats.sign_verdict(b_a, se_a, len(rows) - 2)
    return ("fit range, error and segment SD: " + txt,
            f"{v_d} on the fit range (ln SD {b_d:+.2f} ± {se_d:.2f} per decade); {v_a} on "
            f"alpha -> -1 (ln SD {b_a:+.2f} ± {se_a:.2f} per unit of |alpha + 1|)")


# --- the slopes' energies and the binary series K(t) (Figs. 5-7) -----------------------------


def lorentzian_parts(p):
    """The slopes of S(f) of K_l and K_r of run P below f_c/3 and over 3 f_c..1 (f_c of its
    Lorentzian fit), as text, and whether both look like a Lorentzian (> -0.5 below, -2.5..-1.5
    above)."""
    parts, ok = [], True
    for k in ("K_l", "K_r"):
        z = p["summary"]["spectrum"][k].get("lorentzian")
        path = os.path.join(p["dir"], f"spectrum_{k}.tsv")
        if not z or not os.path.exists(path):
            parts.append(f"{k}: no fit")
            ok = False
            continue
        rows_k = pts.read_tsv(path)
        fc = z["f_c"]
        lo, _ = stats.power_law_slope(rows_k, pts.fit_ranges(p)["whole"][0], fc / 3)
        hi, _ = stats.power_law_slope(rows_k, 3 * fc, 1.0)
        parts.append(f"{k}: f_c = {fc:.4f}; slope {fmt_num(lo, 2)} below f_c/3, "
                     f"{fmt_num(hi, 2)} over 3 f_c..1")
        ok = ok and lo is not None and hi is not None and lo > -0.5 and -2.5 < hi < -1.5
    return "; ".join(parts), ok


def lorentzian_cell(c, setup):
    """K_l, K_r at T = 2, H = 20, every seed's run: the slopes of S(f) below and above the
    fitted f_c."""
    ps = c.analysed(setup, 2, 20)
    if not ps:
        return c.absent(setup, (2, 20))
    runs = [lorentzian_parts(p) for p in ps]
    txt = "; ".join((f"seed {p['seed']}: " if len(ps) > 1 else "") + t
                    for p, (t, _) in zip(ps, runs))
    ok = all(o for _, o in runs)
    return (txt, ("Lorentzian-like" + (" (in every run)" if len(ps) > 1 else "")) if ok else
            "differs")


def alpha_k_cell(c, setup, part):
    """alpha_K of K(t) at T = 2, H = 20 over a part of the fit range, the seeds combined,
    against -1."""
    ps = c.analysed(setup, 2, 20)
    a_k, e_k, dof_k, _, n_k = pts.combine_part(ps, part, "K") if ps else (None,) * 5
    if a_k is None:
        return c.absent(setup, (2, 20))
    return (pm(a_k, e_k) + seeds_note(n_k), stats.verdict(a_k, e_k, dof_k, -1.0))


def conditional_slope(p):
    """The slope of P(K = -1 | x_top) against x_top of run P over its bins of 20 samples or
    more, its error from blocks of the median-filter width, and the bins - 2 degrees of
    freedom; None with fewer than 3 bins."""
    bins = [b for b in p["summary"]["conditional"]["bins"]
            if b["count"] >= 20 and b["stderr"] and b["stderr"] > 0]
    if len(bins) < 3:
        return None
    slope, se = stats.weighted_slope([b["x_top"] for b in bins], [b["P"] for b in bins],
                                     [b["stderr"] for b in bins])
    # The bins' binomial errors treat the ~100,000 matched samples (one per time unit) as
    # independent; K(t) holds its value for tens of time units, so the error is taken from
    # blocks of the median-filter width W instead: counts / W, errors x sqrt(W).
    width = p["summary"]["switching"]["median_filter_width"]
    return slope, se * math.sqrt(width), len(bins) - 2


def conditional_cell(c, setup):
    """The slope of P(K = -1 | x_top) against x_top at T = 2, H = 20, every seed's run
    combined as alpha's are (stats.combine_estimates): positive or not."""
    ps = [p for p in c.analysed(setup, 2, 20) if p["summary"].get("conditional")]
    if not ps:
        return c.absent(setup, (2, 20))
    fits = [(p, conditional_slope(p)) for p in ps]
    fits = [(p, f) for p, f in fits if f]
    if not fits:
        return ("too few bins", "—")
    slope, se, dof, _, n = stats.combine_estimates([f for _, f in fits])
    width = ps[0]["summary"]["switching"]["median_filter_width"]
    each = (f" (mean of {n} seeds: " + ", ".join(f"seed {p['seed']} {pm(f[0], f[1], 3)}"
                                                  for p, f in fits) + ")" if n > 1 else "")
    return (f"slope dP/dx_top = {pm(slope, se, 3)}{each} over "
            f"{fits[0][1][2] + 2} bins (error from blocks of the median width, {width:g} time "
            "units)", stats.sign_verdict(slope, se, dof))


def waiting_exponent_cell(c, setup, key, paper):
    """D of the waiting times at T = 2, H = 40 (KEY: D_lsq or D_mle) against the paper's."""
    ps = c.analysed(setup, 2, 40)
    if not ps or ps[0]["summary"].get("switching") is None:
        return c.absent(setup, (2, 40))
    sw = ps[0]["summary"]["switching"]
    v, e = sw.get(key), sw.get(key + "_stderr")
    # a least-squares D: Student's t for its fit's bins - 2 degrees of freedom
    dof = max(1, (sw.get("D_lsq_bins") or 3) - 2) if key == "D_lsq" else stats.MANY
    return (pm(v, e) + seed_note(ps), stats.verdict(v, e, dof, paper) if v is not None else "n/a")


def long_intervals(p, s, filtered):
    """K(t)'s intervals between switchings of run P (archive S; FILTERED: of its median
    filter): their number, how many are longer than LONG_WAIT and the share of the time those
    cover. The numbers of intervals must be the summary's."""
    sw = p["summary"]["switching"]
    k = s["K_energy"]
    if filtered:
        k = series.median_filter(k, int(sw["median_filter_samples"]))
    tau = series.waiting_times(k, float(s["t_energy"][1] - s["t_energy"][0]))
    want = sw["n_waiting_times" if filtered else "n_waiting_times_unfiltered"]
    if len(tau) != want:
        raise ValueError(f"{p['pid']}: {len(tau)} intervals of K(t) in the archive, the "
                         f"summary has {want}")
    long_ = tau[tau > LONG_WAIT]
    return len(tau), len(long_), float(long_.sum() / tau.sum()) if len(tau) else math.nan


def few_long_intervals_cell(c, setup):
    """Few intervals of the unfiltered K(t) longer than 100 (T = 2, H = 20, every seed), beside
    the median-filtered K(t)'s."""
    runs = [(p, c.archived(p)) for p in c.analysed(setup, 2, 20)
            if p["summary"].get("switching")]
    runs = [(p, s) for p, s in runs if s]
    if not runs:
        return c.absent(setup, (2, 20)) if not c.analysed(setup, 2, 20) else \
            ("not measured: no archive at T = 2, H = 20", "—")
    parts, few = [], True
    for p, s in runs:
        n, k, share = long_intervals(p, s, False)
        nf, kf, share_f = long_intervals(p, s, True)
        if not n or not nf:
            return ("too few switchings", "—")
        few = few and k < FEW_INTERVALS * n
        parts.append((f"seed {p['seed']}: " if len(runs) > 1 else "") +
                     f"{k} of {n} ({100 * k / n:.2f} %), {100 * share:.0f} % of the time; "
                     f"median-filtered {kf} of {nf} ({100 * kf / nf:.0f} %), "
                     f"{100 * share_f:.0f} % of the time")
    return ("; ".join(parts), ("agrees" if few else "differs") +
            (" (in every run)" if few and len(runs) > 1 else ""))


def power_law_fit_cell(c, setup):
    """Goodness of fit of p(tau') at T = 2, H = 40: the KS bootstrap p-value and the
    likelihood ratios against other laws (Clauset, Shalizi and Newman 2009)."""
    ps = c.analysed(setup, 2, 40)
    sw = ps[0]["summary"].get("switching") if ps else None
    if not sw or sw.get("D_mle_ks_p_value") is None:
        return c.absent(setup, (2, 40)) if not ps else ("n/a", "—")
    sets = sw["D_mle_bootstrap_sets"]
    k_ = round(sw["D_mle_ks_p_value"] * sets)
    digits = max(2, math.ceil(math.log10(sets))) if sets > 1 else 2
    txt = (f"KS p = {sw['D_mle_ks_p_value']:.{digits}f} ({k_} of {sets} "
           f"bootstrap sets at least as far; tail {sw.get('n_tail_mle')} of "
           f"{sw.get('n_waiting_times')}, tau' >= {fmt_num(sw.get('tau_min_mle'), 0)})")
    lr = []
    for alt in ("exponential", "lognormal"):
        R, pv = sw.get(f"lr_{alt}_R"), sw.get(f"lr_{alt}_p")
        if R is not None:
            lr.append(f"vs {alt.replace('lognormal', 'log-normal')}: R = {R:+.2f}, p = {pv:.3f}")
    txt += "; LR " + "; ".join(lr) if lr else ""
    ok = sw["D_mle_ks_p_value"] > 0.1
    return (txt, "power law not rejected (p > 0.1)" if ok else "power law rejected (p <= 0.1)")


def alpha_plus_d_cell(c, setup):
    """alpha + D at T = 2, H = 40, every pairing of alpha_plus_d_rows, against -3."""
    ps = c.analysed(setup, 2, 40)
    if not ps or ps[0]["summary"].get("switching") is None:
        return c.absent(setup, (2, 40))
    parts, verdicts = [], []
    for row in alpha_plus_d_rows(ps[0]):
        parts.append(f"{row['alpha_label']} {row['alpha']:.3f} + {row['D_label']} "
                     f"{row['D']:.3f} = {pm(row['sum'], row['err'])}")
        verdicts.append(stats.verdict(row["sum"], row["err"], row["dof"], -3.0))
    return ("; ".join(parts) + seed_note(ps) or "n/a", "; ".join(verdicts) or "—")


# --- claims the paper makes in passing -------------------------------------------------------


def above_feed_frequency_cell(c, setup):
    """Fig. 3: above f = 1/T (T = 80, H = 110) the exponent is not the fitted one."""
    ps = c.analysed(setup, 80, 110)
    path = os.path.join(ps[0]["dir"], "spectrum_x_top.tsv") if ps else None
    if not path or not os.path.exists(path):
        return c.absent(setup, (80, 110))
    a_, e_, _ = pts.alpha(ps[0])
    hi, hi_e = stats.power_law_slope(pts.read_tsv(path), 1.0 / ps[0]["T"], 0.5)
    d, de = hi - a_, math.hypot(hi_e or 0, e_ or 0)
    dv = stats.difference_verdict(d, de, ps[0]["M"] - 1)
    return (f"above 1/T (1/80..0.5): {pm(hi, hi_e)}; fitted 5/T_s..1/(2T): {pm(a_, e_)}",
            "agrees (the exponent changes)" if dv.startswith("resolved") else dv)


def one_over_f_h110_cell(c, setup):
    """Fig. 3 at T = 2, H = 110: S ~ 1/f over the whole fit range and over the long times."""
    ps = c.analysed(setup, 2, 110)
    if not ps:
        return c.absent(setup, (2, 110))
    a_, e_, dof = pts.alpha(ps[0])
    parts = pts.parts_of(ps[0])
    lo = parts[0] if parts else (None, None, 0)
    long_verdict = stats.verdict(*lo, -1.0) if lo[0] is not None else "n/a"
    return (f"whole range {pm(a_, e_)}; long times 5/T_s..0.01 {pm(*lo[:2])}",
            f"whole range: {stats.verdict(a_, e_, dof, -1.0)}; long times: {long_verdict}")


def alpha_k_like_x_top_cell(c, setup):
    """alpha_K against alpha of x_top at T = 2, H = 20, both at long times, the seeds
    combined: a difference resolved or not."""
    ps = c.analysed(setup, 2, 20)
    ak, ake, akd, _, nk = pts.combine_part(ps, "long", "K") if ps else (None,) * 5
    if ak is None:
        return c.absent(setup, (2, 20))
    ax, axe, axd, _, _ = pts.combine_part(ps, "long")
    if ax is None:
        return ("n/a", "—")
    d, de = ak - ax, math.hypot(ake, axe)
    dv = stats.difference_verdict(d, de, min(akd, axd))
    return (f"long times: alpha_K {pm(ak, ake)}, alpha of x_top {pm(ax, axe)}" + seeds_note(nk),
            "agrees" if dv.startswith("not resolved") else f"differs ({d:+.2f} ± {de:.2f})")


def switchings_cell(c, setup):
    """Switchings ill-defined as T grows: the filtered K switches about as often as discs are
    fed, i.e. a switching is one avalanche, no longer a collective mode (the mean over the
    seeds of a point)."""
    rows_sw = []
    for T in SWITCHING_TS:
        per_run = [p["summary"]["switching"]["n_waiting_times"]
                   / (p["summary"]["spectrum"]["x_top"]["samples_used"] / T)
                   for p in c.analysed(setup, T, 20) if p["summary"].get("switching")]
        if per_run:
            rows_sw.append((T, sum(per_run) / len(per_run), len(per_run)))
    if len(rows_sw) < 3:
        return (f"{len(rows_sw)} values of T in the campaign: too few", "—")
    txt = "; ".join(f"T = {fnum(T)}: {n:.3f}{seeds_note(k)}" for T, n, k in rows_sw)
    first, last = rows_sw[0][1], rows_sw[-1][1]
    ok = last > 10 * first and last > 0.5
    return ("switchings of the filtered K per fed disc: " + txt,
            f"agrees: from one switching per {1 / first:.0f} fed discs at T = "
            f"{fnum(rows_sw[0][0])} to one per {1 / last:.1f} at T = "
            f"{fnum(rows_sw[-1][0])}, where a switching is a single avalanche" if ok else "differs")


# at T = 80, a stay of at most SHORT_STAY time units is counted as the top's flicker
SHORT_STAY = 5.0


def side_stays_of(c, setup, T, H):
    """How long x_top stays on one side of the centre in seed 1's run at (T, H): the mean stay
    over the segments (mean, error, dof), the median stay, the share of the time in stays
    longer than T, the share of the stays of SHORT_STAY or less, and the feed phase (time
    after a release, at t = k T) of those short stays' starts, 10th and 90th percentiles.
    None without an archive."""
    p = c.seed_one(setup, T, H)
    s = c.archived(p) if p else None
    if s is None:
        return None
    per = series.side_stays(s["x_top"], s["t_top"], s["top_segment"], s["M"])
    m, e, dof = series.mean_over_segments([float(d.mean()) for d, _ in per if len(d)])
    stays = np.concatenate([d for d, _ in per])
    starts = np.concatenate([t for _, t in per])
    short = stays <= SHORT_STAY
    phase = np.percentile(starts[short] % T, [10, 90]) if short.any() else (math.nan,) * 2
    return dict(mean=(m, e, dof), median=float(np.median(stays)),
                long_share=float(stays[stays > T].sum() / stays.sum()),
                short_share=float(short.mean()), short_phase=phase)


def top_stays_cell(c, setup):
    """How long the top stays on one side of the centre at T = 80 (H = 110, Fig. 2), against
    T, with T = 2 beside it (side_stays_of). Agrees when the mean stay is above T at 95 %."""
    big, small = side_stays_of(c, setup, 80, 110), side_stays_of(c, setup, 2, 110)
    if big is None or small is None:
        return c.absent(setup, (80, 110), (2, 110))
    (m, e, dof), (m2, e2, _) = big["mean"], small["mean"]
    verdict = {"not below": "agrees", "below": "differs"}.get(
        stats.side_of(m / 80, e / 80, dof, 1.0), "not resolved")
    lo, hi = big["short_phase"]
    return (f"T = 80: mean stay {pm(m / 80, e / 80, 2)} T ({m:.0f} time units), median "
            f"{big['median'] / 80:.2f} T ({100 * big['short_share']:.0f} % of the stays last "
            f"{SHORT_STAY:g} time units or less, starting {lo:.0f}..{hi:.0f} time units after "
            f"a release: a landing disc tops the pile for a moment), "
            f"{100 * big['long_share']:.0f} % of the time in stays longer than T; T = 2: mean "
            f"{pm(m2 / 2, e2 / 2, 2)} T ({m2:.1f} time units), median {small['median'] / 2:.2f} "
            f"T, {100 * small['long_share']:.0f} % in stays longer than T",
            f"{verdict} (the mean stay above T at 95 %); in units of T the top stays as long "
            f"at T = 2: the paper's contrast is one of time ({m2:.1f} against {m:.0f})")


def pile_size_cell(c, setup):
    """The size of the pile at every point: its largest SD within a run."""
    vals = []
    for p in c.points:
        if p["setup"] != setup or not p["summary"]:
            continue
        obs = pts.observables(p) or {}
        if "n_pile" in obs:
            vals.append((p["pid"].split("/")[1], obs["n_pile"]["mean"], obs["n_pile"]["sd"]))
    if not vals:
        return ("no observables", "—")
    worst = max(vals, key=lambda v: v[2] / v[1])
    return (f"{len(vals)} points: n_pile {min(v[1] for v in vals):.0f}..."
            f"{max(v[1] for v in vals):.0f}, SD within a run at most "
            f"{100 * worst[2] / worst[1]:.1f} % ({worst[0]})",
            "agrees" if worst[2] / worst[1] < 0.1 else "differs")


def restitution_cell(c, setup):
    """The restitution of a head-on collision: measured by the reference DEM's test alone."""
    return {"dem_truncate_continuous": (
        "0.298 analytic with the paper's Theta cut (no attractive force), 0.163 without it; "
        "measured 0.3106 (AB2, dt = 1e-3) and 0.2986 (dt = 1e-5) "
        "(`Collision.AnalyticRestitutionOfTheseParameters`)",
        "differs: the paper's parameters give 0.30 with its own Theta; its 0.2 lies between "
        "the cut and the uncut law")}.get(setup, (
            "not measured (the same contact law, granular hooke with limit_damping; velocity "
            "Verlet)", "—"))


def both_slopes_verdict(state, several):
    """The verdict of both_slopes_cell from each threshold's state (rare, not rare, not
    resolved): rare at every flow threshold agrees, not rare at one of them differs."""
    flows = [E for E in state if E >= FLOW_ENERGY]
    if flows and all(state[E] == "rare" for E in flows):
        word = "agrees"
    elif any(state[E] == "not rare" for E in flows):
        word = "differs"
    else:
        word = "not resolved"
    by_state = {}
    for E in sorted(state):
        by_state.setdefault(state[E], []).append(f"{E:g}")
    said = {"rare": "rarer than independent slopes", "not rare": "as often as independent "
            "slopes or more", "not resolved": "not resolved"}
    return word + ": " + "; ".join(f"{said[k]} at E = {', '.join(v)}"
                                   for k, v in by_state.items()) + \
        (" (in every run)" if several else "")


def both_slopes_cell(c, setup):
    """Both slopes at once at T = 2, H = 20: every seed's run that keeps K_l and K_r."""
    runs = [(p, c.archived(p)) for p in c.analysed(setup, 2, 20)]
    runs = [(p, s) for p, s in runs if s and s["K_l"] is not None]
    if not runs:
        return (c.absent(setup, (2, 20))[0] if not c.analysed(setup, 2, 20) else
                "not measured: no run at T = 2, H = 20 keeps K_l and K_r", "—")
    parts, state = [], {}
    for p, s in runs:
        b = series.both_slopes(s["K_l"], s["K_r"], s["energy_segment"], s["M"])
        cells = []
        for E, v in b.items():
            q, qe, dof = v["ratio"]
            cells.append(f"E = {E:g}: {100 * v['both'][0]:.1f} %, ratio {pm(q, qe)}")
            # rare: the ratio's 95 % interval below RARER_THAN_CHANCE; not rare: above it
            run_state = {"below": "rare", "not below": "not rare"}.get(
                stats.side_of(q, qe, dof, RARER_THAN_CHANCE), "not resolved")
            # a threshold's state: the runs' where they agree, else not resolved
            state[E] = run_state if state.get(E, run_state) == run_state else "not resolved"
        parts.append(f"seed {p['seed']}: " + "; ".join(cells))
    return ("; ".join(parts) + f" (M = {runs[0][1]['M']}; the ratio ± its error over the "
            "segments)", both_slopes_verdict(state, len(runs) > 1))


def k_xtop_at(c, setup, T, filtered):
    """Pearson's correlation of K(t) (FILTERED: its median filter, the summary's width) and
    x_top(t) at (T, H = 20), every seed's archived run combined (stats.combine_estimates):
    (mean, error, dof, runs), None without an archive."""
    runs = []
    for p in c.analysed(setup, T, 20):
        s = c.archived(p)
        sw = p["summary"].get("switching")
        if s is None or (filtered and not sw):
            continue
        K = series.k_filtered_at_top(s, int(sw["median_filter_samples"])) if filtered else s["K"]
        r = series.k_xtop_correlation(s["x_top"], K, s["top_segment"], s["M"])
        if r[0] is not None and r[1] is not None:
            runs.append(r)
    if not runs:
        return None
    m, e, dof, _, n = stats.combine_estimates(runs)
    return m, e, dof, n


def k_xtop_cell(c, setup, filtered=False):
    """The correlation of K(t) (or its median filter) and x_top(t) at H = 20 for each T with an
    archive: negative at the smallest T, and fading as T grows."""
    rows_r = []
    for T in sorted({float(q["T"]) for q in c.points if q["setup"] == setup and q["H"] == 20}):
        r = k_xtop_at(c, setup, T, filtered)
        if r:
            rows_r.append((T, *r))
    if not rows_r:
        return (c.absent(setup, (2, 20))[0] if not c.analysed(setup, 2, 20) else
                "not measured: no archive at H = 20", "—")
    txt = "; ".join(f"T = {fnum(T)}: {pm(r, e)}{seeds_note(n)}" for T, r, e, _, n in rows_r) + \
        " (± the error over the segments)"
    T0, r0, e0, d0, _ = rows_r[0]
    # at the smallest T: a negative correlation resolved from 0 agrees, one resolved at or
    # above 0 differs
    if not (r0 < 0 and stats.resolved(r0, e0, d0)):
        return (txt, "differs" if r0 >= 0 and stats.resolved(r0, e0, d0) else "not resolved")
    verdict = f"agrees: K(t) follows -x_top(t) at T = {fnum(T0)} (r = {r0:.2f})"
    if len(rows_r) > 1:
        T1, r1, e1, d1, _ = rows_r[-1]
        fades = stats.resolved(r1 - r0, math.hypot(e0, e1), min(d0, d1)) and r1 > r0
        verdict += (f", and less as T grows (T = {fnum(T1)}: r = {r1:.2f})" if fades else
                    f"; its fall with T is not resolved (T = {fnum(T1)}: r = {r1:.2f})")
    return (txt, verdict)


def width_cell(c, setup):
    """alpha against the floor width w at each T of the width campaign (M = 4, seed 1; the
    follow-up): one value through the widths or not (stats.constancy), and alpha at the
    widest floor less the narrowest's."""
    runs, planned = pts.width_points(c.results(), setup, WIDTH_SEGMENTS)
    by_T = {}
    for p in runs:
        a, e, dof = pts.alpha(p)
        if a is not None and e:
            by_T.setdefault(p["T"], []).append((p["floor"], a, e, dof))
    by_T = {T: v for T, v in by_T.items() if len(v) > 1}
    if not by_T:
        return ("not run yet" if planned else "not in the campaign", "—")
    parts, verdicts = [], []
    for T, v in sorted(by_T.items()):
        chi2, dof, constant = stats.constancy([x[1] for x in v], [x[2] for x in v])
        (w0, a0, e0, d0), (w1, a1, e1, d1) = v[0], v[-1]
        diff = stats.difference_verdict(a1 - a0, math.hypot(e0, e1), min(d0, d1))
        parts.append(f"T = {fnum(T)}: " + ", ".join(f"w = {w}: {pm(a, e)}" for w, a, e, _ in v))
        verdicts.append(f"{'not resolved' if constant else 'agrees'} at T = {fnum(T)} (one value "
                        f"{'fits' if constant else 'rejected'}: chi2/dof = {chi2:.1f}/{dof}; "
                        f"alpha(w = {w1}) - alpha(w = {w0}) {diff})")
    return ("; ".join(parts) + f" (M = {WIDTH_SEGMENTS}, seed 1)", "; ".join(verdicts))


def conjecture_cell(c, setup):
    """alpha -> -2 as T grows: tested on beyond.md's page."""
    return {"dem_truncate_continuous": (
        "tested beyond the paper, T = 160 and 320 with T_s = 40,000: [beyond.md](beyond.md)",
        "see there")}.get(setup, ("not in the campaign", "—"))


# the cells whose verdict rests on a criterion their claim states, not on a 95 % interval
CRITERION_CELLS = ("lorentzian_cell", "power_law_fit_cell", "switchings_cell", "pile_size_cell",
                   "restitution_cell", "few_long_intervals_cell")


def claim_list():
    """The claims in the table's order: (text, the paper's value, the cell function of
    (campaign, setup))."""
    at = functools.partial
    return [
        ("alpha at T = 2, H = 20 (close to -1)", "≈ -1", at(alpha_cell, T=2, H=20, paper=-1.0)),
        *((f"alpha at T = {T}, H = 20 (plateau, 10 < T < 60)", "-1.43 ± 0.03",
           at(alpha_cell, T=T, H=20, paper=PAPER_PLATEAU[0], paper_err=PAPER_PLATEAU[1]))
          for T in (20, 40)),
        ("alpha at T = 80, H = 110 below -1 (Fig. 3)", "< -1", below_minus_one_cell),
        ("alpha decreases beyond T = 60 (H = 20)", "decreases", decrease_beyond_60_cell),
        ("the error bars of alpha shrink as alpha -> -1 and are large at large T \"because the "
         "range of frequency used for fitting is small\" (H = 20, Fig. 4b): at each T the fit "
         "range 5/T_s..1/(2T) in decades, alpha's error and the single-segment SD (the paper's "
         "error bars); the SD against the decades and against |alpha + 1| (both follow T, so "
         "these fits cannot tell the two apart)", "shrink; large at large T", error_bars_cell),
        ("alpha insensitive to H, 20 <= H <= 110 (T = 2)", "insensitive", insensitive_to_h_cell),
        ("... at long times: alpha over 5/T_s..0.01 insensitive to H (T = 2)", "insensitive",
         insensitive_to_h_long_cell),
        ("S(f) of K_l, K_r Lorentzian-like (T = 2, H = 20): slopes below and above the fitted "
         "f_c (a Lorentzian: 0 and -2; criterion: > -0.5 and -2.5..-1.5, log-binned spectra)",
         "Lorentzian-like", lorentzian_cell),
        ("alpha_K of K(t), T = 2, H = 20, over 5/T_s..1/(2T) (close to -1)", "≈ -1",
         at(alpha_k_cell, part="whole")),
        ("alpha_K of K(t) at long times, T = 2, H = 20: 5/T_s..0.01 (the error rule of "
         "alpha; \"-1 in the long time scale\")", "≈ -1", at(alpha_k_cell, part="long")),
        ("P(K = -1 given x_top) increases with x_top (T = 2, H = 20)", "increases",
         conditional_cell),
        ("D of p(tau'), median filter 60, T = 2, H = 40, least squares", "≈ -2",
         at(waiting_exponent_cell, key="D_lsq", paper=-2.0)),
        ("D of p(tau'), T = 2, H = 40, maximum likelihood (KS x_min)", "≈ -2",
         at(waiting_exponent_cell, key="D_mle", paper=-2.0)),
        ("few intervals of K(t) longer than 100 (T = 2, H = 20): intervals between "
         "switchings of the unfiltered K(t) longer than 100 time units, and the share of the "
         "time they cover, beside the median-filtered K(t)'s (criterion: \"few\", fewer than "
         f"{100 * FEW_INTERVALS:g} % of the intervals)", "few", few_long_intervals_cell),
        ("p(tau') is a power law (T = 2, H = 40): KS bootstrap p-value, likelihood ratios "
         "(R > 0 favours the power law)", "power law", power_law_fit_cell),
        ("alpha + D = -3 (T = 2, H = 40; alpha of K(t) and of the filtered K(t))", "-3",
         alpha_plus_d_cell),
        ("above f = 1/T the fitted power law does not hold (T = 80, H = 110, Fig. 3)",
         "another exponent", above_feed_frequency_cell),
        ("S(f) of x_top ~ 1/f at T = 2, H = 110 (Fig. 3)", "≈ -1", one_over_f_h110_cell),
        ("at large T \"the top almost stays for long time in comparison with T\" (T = 80, "
         "H = 110, Fig. 2): how long x_top stays on one side of the centre (x_top > 0 or <= 0), "
         "in units of T: the mean stay (± the error over the segments), the median stay and "
         "the share of the time in stays longer than T; T = 2 beside it",
         "long compared with T", top_stays_cell),
        ("alpha_K about the same as alpha of x_top (T = 2, H = 20, long times)", "≈",
         alpha_k_like_x_top_cell),
        ("switchings become ill-defined as T grows (H = 20): avalanches come at intervals "
         "comparable to the switchings'", "ill-defined", switchings_cell),
        ("the size of the pile stays about constant", "constant", pile_size_cell),
        ("coefficient of restitution of a head-on collision about 0.2", "≈ 0.2",
         restitution_cell),
        ("avalanches rarely occur on both slopes at once (T = 2, H = 20): the share of time "
         "with K_l > E and K_r > E, and its ratio to the product of the two slopes' shares "
         f"(1: slopes active independently; rare: the ratio's 95 % interval below "
         f"{RARER_THAN_CHANCE:g} at every E >= {FLOW_ENERGY:g}, a flow; "
         f"E = {min(series.BOTH_SLOPES_THRESHOLDS):g}: any disc moving)", "rare",
         both_slopes_cell),
        ("K(t) looks like x_top(t) (small T; H = 20): Pearson's correlation of K(t) and "
         "x_top(t) per segment (K = -1 means K_l >= K_r, and the paper finds x_top mostly on "
         "the side opposite the avalanches, so the correlation it implies is negative; the "
         "figure of x_top(t) and K(t) below)", "similar", k_xtop_cell),
        ("... with the median-filtered K(t) (the filter of the waiting times, 60 time units)",
         "similar", at(k_xtop_cell, filtered=True)),
        ("alpha -> -2 as T grows (Discussion)", "-> -2", conjecture_cell),
        ("the follow-up (arXiv:0706.3432): alpha depends on the floor width w (T = 2, 5, 20; "
         "H = 20; [beyond.md](beyond.md), part B): alpha at each width, one value through the "
         "widths at each T (chi2 <= dof + 2 sqrt(2 dof)) or not", "depends on w", width_cell),
    ]


def claims(points, archives=None):
    """The rows of the claims table: (claim, paper, [(ours, verdict) per engine]). ARCHIVES:
    the results directory whose points keep their archives (series.py reads them for the claims
    no summary holds); None: the points' own directories."""
    c = Campaign(points, archives)
    return [(text, paper, [cell(c, setup) for setup, _ in ENGINES])
            for text, paper, cell in claim_list()]


VERDICT_WORDS = ("agrees", "differs", "not", "against", "for", "power", "Lorentzian-like")


def verdicts_of(cell_verdict):
    """The verdicts of one cell: a cell may hold several, separated by "; ", each starting
    with its word ("agrees (...)", "agrees: ...") or labelled ("long times: agrees (...)"); a
    part that starts otherwise qualifies the verdict before it."""
    def word(text):
        return text.split(" ")[0].rstrip(":")

    return [v for v in cell_verdict.split("; ") if word(v) in VERDICT_WORDS or
            (": " in v and word(v.split(": ", 1)[1]) in VERDICT_WORDS)]


def verdict_count(rows):
    """The verdicts of the claims table's ROWS (claims()), and how many of them rest on a 95 %
    interval (the others on a criterion of their claim, CRITERION_CELLS)."""
    n = n95 = 0
    for (_, _, cells), (_, _, cell) in zip(rows, claim_list()):
        name = getattr(cell, "func", cell).__name__
        k = sum(len(verdicts_of(v)) for _, v in cells)
        n += k
        n95 += 0 if name in CRITERION_CELLS else k
    return n, n95
