"""The figures of the generated pages, drawn with gnuplot: every figure's drawing code, once.

docs/reproduction.md (report.py): Fig. 2 (x_top(t)), Figs. 3, 5, 6 (spectra, with reference
power laws and fit ranges), Fig. 4 (alpha against H and T, error bars by points.combine, the
error rule of stats.py that the tables use too), Fig. 7 (waiting times with the fitted power
laws), P(K = -1 | x_top). docs/beyond.md (beyond.py): alpha against T at large T, alpha against
T_c / T_a. Each figure function takes the points (points.py) or the numbers it draws, writes
a PNG and returns its path, or None when its data are missing.
"""

import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import points as pts  # noqa: E402  (the points and their numbers)
from points import fnum  # noqa: E402

# Fig. 4: one colour per setup, one symbol per number of segments M
SETUP_STYLES = {"dem_truncate_continuous": ("#1f4e9c", "reference DEM, truncate"),
                "dem_freeze-growth_continuous": ("#2e8b57", "reference DEM, freeze-growth"),
                "lammps_truncate_classes": ("#b5371f", "LAMMPS path")}
SEGMENT_SYMBOLS = {10: 7, 4: 5, 2: 9}
# the collapse figure: one colour per floor width
FLOOR_COLOURS = {40: "#1f77b4", 80: "#2ca02c", 160: "#d62728", 240: "#ff7f0e",
                 320: "#9467bd"}


def gnuplot(script, out_png, width=900, height=620):
    """Run a gnuplot script with the pages' terminal (pngcairo, Sans 12) into OUT_PNG, written
    under a temporary name and renamed when complete."""
    full = (f"set terminal pngcairo size {width},{height} font 'Sans,12'\n"
            f"set output '{out_png}.tmp'\n" + script + "\nunset output\n")
    subprocess.run(["gnuplot"], input=full, text=True, check=True)
    os.replace(out_png + ".tmp", out_png)


def write_data(path, rows):
    """A gnuplot data file: one line per row, each number as repr(float)."""
    with open(path, "w") as f:
        for r in rows:
            f.write(" ".join(repr(float(v)) for v in r) + "\n")


# --- docs/reproduction.md ----------------------------------------------------------------------


def figure_xtop(pa, pb, out):
    """Fig. 2: x_top(t) of points PA and PB side by side, from their excerpts (xtop_excerpt.tsv),
    each title saying how often the excerpt samples x_top."""
    if not (pts.have(pa, "xtop_excerpt.tsv") and pts.have(pb, "xtop_excerpt.tsv")):
        return None
    a = os.path.join(pa["dir"], "xtop_excerpt.tsv")
    b = os.path.join(pb["dir"], "xtop_excerpt.tsv")

    def every(path):
        """The excerpt's sampling interval (figure_data.py thins long excerpts)."""
        t = [r[0] for r in pts.read_tsv(path)[:2]]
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
    data = [pts.read_tsv(c[0]) for c in curves]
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


def figure_alpha(points, by, fixed, out, paper_lines):
    """alpha against T or H (BY) at the other parameter = FIXED, for each setup and M, with the
    error bars of points.combine (several seeds of a point combined), one colour per setup
    (SETUP_STYLES) and one symbol per M; lines join only a setup's full sweep (3 values or
    more), and such a sweep of the truncated reference DEM also gets its long-time alpha
    (points.parts_of, seed 1, the error rule of alpha). PAPER_LINES: gnuplot commands drawing the
    paper's values. The y range follows the data and their error bars."""
    other = "H" if by == "T" else "T"
    series = {}
    for p in points:
        if not p["summary"] or float(p[other]) != fixed:
            continue
        series.setdefault((p["setup"], p["M"]), {}).setdefault(p[by], []).append(p)
    tmpdir = os.path.dirname(out)
    plots, files, ys, last = [], [], [], []
    for (setup, M), vals in sorted(series.items()):
        path = os.path.join(tmpdir, f".alpha_{by}_{setup}_{M}.dat")
        # the LAMMPS path shares points with the reference DEM: drawn last and a little to the
        # right (x 1.07 in T on the log axis, + 2 in H) so that it is not hidden under it
        lammps = setup.startswith("lammps")
        shift = ("*1.07" if by == "T" else "+2") if lammps else ""
        n, means = 0, []
        with open(path, "w") as f:
            for v, ps in sorted(vals.items()):
                a, e, _, _, runs = pts.combine(ps)
                if a is not None:
                    f.write(f"{v} {a} {e}\n")
                    ys += [a - e, a + e]
                    n += 1
                    if runs > 1:
                        means.append(f"{by} = {fnum(v)}: mean of {runs} seeds")
        files.append(path)
        col, label = SETUP_STYLES.get(setup, ("gray", setup))
        style = "yerrorlines" if n >= 3 else "yerrorbars"
        title = f"{label}, M = {M}"
        if M == 2:
            title += " (2 segments: error with 1 degree of freedom)"
        if shift:
            title += f" (drawn at {by}{shift.replace('*', ' x ').replace('+', ' + ')})"
        if means:
            title += f" ({'; '.join(means)})"
        (last if lammps else plots).append(
            f"'{path}' u ($1{shift}):2:3 w {style} pt {SEGMENT_SYMBOLS.get(M, 6)} ps 1.4 lw 1.5 "
            f"lc rgb '{col}' t '{title}'")
        if setup.startswith("dem_truncate") and n >= 3:
            lpath = os.path.join(tmpdir, f".alpha_long_{by}_{setup}_{M}.dat")
            with open(lpath, "w") as f:
                for v, ps in sorted(vals.items()):
                    parts = pts.parts_of(sorted(ps, key=lambda q: str(q["seed"]))[0])
                    if parts and parts[0][0] is not None:
                        f.write(f"{v} {parts[0][0]} {parts[0][1]}\n")
                        ys += [parts[0][0] - parts[0][1], parts[0][0] + parts[0][1]]
            files.append(lpath)
            seed1 = ", seed 1" if means else ""
            plots.append(f"'{lpath}' u 1:2:3 w yerrorlines pt 6 ps 1.4 lw 1.2 dt 2 "
                         f"lc rgb '{col}' t '{label}, M = {M}: long times, 5/T_s..min(0.01, 1/(2T)) "
                         f"(segment error{seed1})'")
    plots += last
    if not plots:
        return None
    lo, hi = min(ys + [-1.0]), max(ys + [-1.0])
    pad = 0.08 * (hi - lo) + 0.02
    script = f"""
set title 'Fig. 4({"b" if by == "T" else "a"}): alpha against {by} at {other} = {fnum(fixed)} (error bars: the error of the mean over segments)'
set xlabel '{by}'; set ylabel 'alpha'; set grid
set key outside below center vertical maxrows 5 Left reverse
set yrange [{lo - pad:.3f}:{hi + pad:.3f}]
{"set logscale x; set xrange [1.5:120]" if by == "T" else "set xrange [0:130]"}
{paper_lines}
plot {', '.join(plots)}"""
    gnuplot(script, out, 980, 760)
    for f in files:
        os.remove(f)
    return out


def lsq_line(rows, tau_min, d_lsq):
    """The least-squares line of a waiting-time density (ROWS of waiting_times.tsv with a
    positive count): log10 p against log10 tau over the bins with centre >= TAU_MIN, unweighted,
    as sandpile-analyze fits D_lsq (waiting_time_density.cpp). Returns (slope, intercept of
    log10 p at log10 tau = 0, number of bins,
    their centroid's tau), or None with fewer than 2 bins; the slope must
    equal D_LSQ, the summary's (else the table and the summary disagree: ValueError)."""
    xy = [(math.log10(r[0]), math.log10(r[4])) for r in rows if r[0] >= tau_min and r[4] > 0]
    if d_lsq is None or len(xy) < 2:
        return None
    mx = sum(x for x, _ in xy) / len(xy)
    my = sum(y for _, y in xy) / len(xy)
    slope = (sum((x - mx) * (y - my) for x, y in xy) / sum((x - mx) ** 2 for x, _ in xy))
    if abs(slope - d_lsq) > 1e-4 * max(1.0, abs(d_lsq)):
        raise ValueError(f"waiting-time table's least-squares slope {slope} is not the "
                         f"summary's D_lsq {d_lsq}")
    return slope, my - slope * mx, len(xy), 10 ** mx


def figure_waiting(p, out):
    """Fig. 7: the density of waiting times of the point (waiting_times.tsv) with Poisson error
    bars; the least-squares line with its own intercept (lsq_line); the maximum-likelihood
    power law as the fitted density, the tail's share of the waiting times times the normalised
    (D - 1)/tau_min (tau/tau_min)^-D; the paper's D = -2 through the least-squares line at the
    centroid of its bins."""
    if not pts.have(p, "waiting_times.tsv"):
        return None
    s = p["summary"]["switching"]
    path = os.path.join(p["dir"], "waiting_times.tsv")
    rows = [r for r in pts.read_tsv(path) if r[4] > 0]
    if not rows:
        return None
    t0 = s.get("D_lsq_tau_min") or rows[0][0]
    plots = [f"'{path}' u 1:($5>0?$5:1/0):($5/sqrt($4)) w yerrorbars pt 7 ps 1.4 "
             "lc rgb '#1f4e9c' t 'p(tau''), error bars: Poisson, density / sqrt(count)'"]
    line = lsq_line(rows, t0, s.get("D_lsq"))
    if line is not None:
        slope, c, nb, _ = line
        plots.append(f"(x >= {t0} ? 10**({c})*x**({slope}) : 1/0) w l lw 1.5 lc rgb '#b5371f' "
                     f"t 'least squares D = {slope:.2f}, fitted with its intercept to the {nb} "
                     f"bins tau'' >= {t0:.0f}'")
    if s.get("D_mle") is not None and s.get("tau_min_mle") and s.get("n_tail_mle"):
        # the fitted density itself: the tail's share of the waiting times times the
        # normalised power law (a - 1)/tau_min (tau/tau_min)^-a, on the histogram's scale
        a_, tmin = -s["D_mle"], s["tau_min_mle"]
        share = s["n_tail_mle"] / s["n_waiting_times"]
        plots.append(f"(x >= {tmin} ? {share}*({a_} - 1)/{tmin}*(x/{tmin})**(-{a_}) : 1/0) "
                     "w l dt 2 lw 2 lc rgb 'black' "
                     f"t 'MLE D = {s['D_mle']:.2f}, tau'' >= {tmin:.0f} ({s['n_tail_mle']} of "
                     f"{s['n_waiting_times']} waiting times)'")
    if line is not None:  # the paper's slope through the least-squares line at its centroid
        tc = line[3]
        plots.append(f"(x >= {t0} ? 10**({line[1]})*{tc}**({line[0]})*(x/{tc})**(-2) : 1/0) "
                     "w l dt 4 lw 2.5 lc rgb '#2e8b57' "
                     f"t 'paper: D = -2 (through the least-squares line at its centroid, "
                     f"tau'' = {tc:.0f})'")
    gnuplot(f"""
set title "Fig. 7: waiting times of the median-filtered K(t), T = {fnum(p['T'])}, H = {fnum(p['H'])}"
set logscale xy; set format y '10^{{%L}}'; set xlabel "tau'"; set ylabel "p(tau')"
set grid; set key outside below vertical; set samples 400
plot {', '.join(plots)}""", out, 900, 720)
    return out


def figure_conditional(p, out):
    """P(K = -1 | x_top) of the point (conditional.tsv), the bins with at least 20 samples. The
    error bars are those of blocks of the median-filter width W, as the claim of claims.py takes
    them: the table's binomial error of the samples (one a time unit, K holding its value for
    tens of them) times sqrt(W). The key sits below the plot, off the points."""
    if not pts.have(p, "conditional.tsv"):
        return None
    path = os.path.join(p["dir"], "conditional.tsv")
    width = p["summary"]["switching"].get("median_filter_width")
    if not width:
        return None
    gnuplot(f"""
set title 'P(K = -1 | x_{{top}}), T = {fnum(p['T'])}, H = {fnum(p['H'])}: error bars from blocks of the median width W = {width:g}'
set xlabel 'x_{{top}}'; set ylabel 'P(K = -1 | x_{{top}})'; set grid; set yrange [0:1]
set key outside below vertical
plot '{path}' u 1:($2>=20?$3:1/0):($2>=20?$4*sqrt({width}):1/0) w yerrorlines pt 7 lw 1.5 lc rgb '#1f4e9c' \\
     t 'bins with >= 20 samples; error: binomial x sqrt(W = {width:g}), blocks of the median width'""", out, 900, 680)
    return out


def figure_k_xtop(p, s, out, data_dir, span=5000.0):
    """x_top(t) and K(t) of point P over the first SPAN time units of its record, one above the
    other (S: its archived series, series.point_series; every top sample, K at the top's
    times); the data go to DATA_DIR as k_xtop.dat."""
    if s is None:
        return None
    n = int(span)  # the top series samples every time unit
    path = os.path.join(data_dir, "k_xtop.dat")
    with open(path, "w") as f:  # x_top as archived (float32: 7 digits), K an integer
        for t, x, k in zip(range(n), s["x_top"][:n], s["K"][:n]):
            f.write(f"{t} {x:.7g} {int(k)}\n")
    gnuplot(f"""
set multiplot layout 2,1 title 'x_{{top}}(t) and K(t), T = {fnum(p['T'])}, H = {fnum(p['H'])}, seed {p['seed']}: the first {n} time units of the record (every time unit)'
set grid; set xrange [0:{n}]; set lmargin 10
set ylabel 'x_{{top}}'; set format x ''
plot '{path}' u 1:2 w l lw 1 lc rgb '#1f4e9c' notitle
set ylabel 'K'; set yrange [-1.4:1.4]; set ytics (-1, 1); set format x '%g'
set xlabel 't - (start of the record)'
plot '{path}' u 1:3 w steps lw 1 lc rgb '#b5371f' t 'K = +1: K_l < K_r, -1: K_l >= K_r'
unset multiplot""", out, 1000, 620)
    return out


# --- docs/beyond.md ----------------------------------------------------------------------------


def figure_alpha_T(rows, out, data_dir):
    """alpha against T: the paper campaign's points (M = 10, T_s = 10,000) and the large-T ones.
    ROWS: (key, name, colour, [(T, alpha, error)][, x factor]) per series: a series drawn at
    T times its factor (series of the same T set a little apart; the data files keep T); the
    data files go to DATA_DIR as alpha_T_<key>.dat."""
    if not rows:
        return None
    series = []
    for key, name, colour, values, *factor in rows:
        path = os.path.join(data_dir, f"alpha_T_{key}.dat")
        write_data(path, values)
        x = f"($1*{factor[0]})" if factor and factor[0] != 1 else "1"
        series.append(f"'{path}' u {x}:2:3 w yerrorbars pt 7 ps 1.2 lc rgb '{colour}' t '{name}'")
    gnuplot(f"""
set title 'alpha of x_{{top}} against T (H = 20, reference DEM, paper mode, seed 1); error bars: segment SD / sqrt(M)'
set logscale x; set xrange [1.5:450]; set yrange [-2.3:-0.7]; set grid
set xlabel 'T'; set ylabel 'alpha'; set key top right
plot {', '.join(series)}, -2 w l dt 2 lc rgb 'black' t 'alpha = -2 (the conjecture)', \\
     -1.43 w l dt 3 lc rgb 'gray40' t 'the paper''s plateau -1.43'""", out)
    return out


def figure_collapse(points, out, data_dir):
    """alpha against T_c / T_a with the errors of both, one colour per floor width
    (FLOOR_COLOURS); POINTS: dicts of floor, ratio, ratio_err, alpha, alpha_err; the data files
    go to DATA_DIR."""
    by_w = {}
    for p in points:
        by_w.setdefault(p["floor"], []).append((p["ratio"], p["alpha"], p["alpha_err"],
                                                p["ratio_err"]))
    series = []
    for w in sorted(by_w):
        path = os.path.join(data_dir, f"collapse_w{w}.dat")
        write_data(path, sorted(by_w[w]))
        series.append(f"'{path}' u 1:2:4:3 w xyerrorbars pt 7 ps 1.3 "
                      f"lc rgb '{FLOOR_COLOURS.get(w, 'black')}' t 'w = {w}'")
    gnuplot(f"""
set title 'alpha against T_c / T_a, every (w, T) point'
set logscale x; set grid; set xlabel 'T_c / T_a (quiet time / avalanche lifetime)'
set ylabel 'alpha'; set key top right
plot {', '.join(series)}""", out)
    return out


def point_label(floor, T):
    """A point's label in the figures of docs/beyond.md."""
    return f"w {floor}, T {fnum(T)}"


def figure_ratio_gap(curves, out, data_dir):
    """T_c / T_a of the outflow against the merge gap, one curve per point; CURVES: (floor, T,
    seed, [(gap, ratio), ...]); the gap axis is shifted by 1 so that gap 0 shows on a log axis."""
    series = []
    for k, (floor, T, seed, rows) in enumerate(curves):
        rows = [(g + 1, r) for g, r in rows if r is not None and r > 0]
        if not rows:
            continue
        path = os.path.join(data_dir, f"ratio_gap_w{floor}_T{fnum(T)}_s{seed}.dat")
        write_data(path, rows)
        colour = FLOOR_COLOURS.get(floor, "black")
        series.append(f"'{path}' u 1:2 w lp pt {4 + k % 9} ps 1 lc rgb '{colour}' "
                      f"t '{point_label(floor, T)}{' s' + str(seed) if seed != 1 else ''}'")
    gnuplot(f"""
set title 'T_c / T_a of the outflow against the merge gap (primary: gap 0)'
set logscale xy; set grid; set xrange [0.9:70]; set xlabel 'merge gap + 1 (time units)'
set ylabel 'T_c / T_a'; set key outside right font ',9'
plot {', '.join(series)}""", out, width=1100, height=650)
    return out


def figure_collapse_fit(points, coef, out, data_dir):
    """alpha against T_c / T_a with the errors of both and the fitted curve alpha = sum c_k
    (ln x)^k, one colour per floor width, each point labelled with its T; POINTS: dicts of floor,
    T, ratio, ratio_err, alpha, alpha_err."""
    by_w = {}
    for p in points:
        by_w.setdefault(p["floor"], []).append((p["ratio"], p["alpha"], p["alpha_err"],
                                                p["ratio_err"], p["T"]))
    series, labels = [], []
    for w in sorted(by_w):
        path = os.path.join(data_dir, f"collapse_outflow_w{w}.dat")
        write_data(path, sorted(by_w[w]))
        series.append(f"'{path}' u 1:2:4:3 w xyerrorbars pt 7 ps 1.3 "
                      f"lc rgb '{FLOOR_COLOURS.get(w, 'black')}' t 'w = {w}'")
        labels.append(f"'{path}' u 1:2:(sprintf('%g', $5)) w labels offset 1.2,0.6 "
                      f"font ',9' tc rgb '{FLOOR_COLOURS.get(w, 'black')}' notitle")
    lo = min(p["ratio"] for p in points) / 1.5
    hi = max(p["ratio"] for p in points) * 1.5
    curve = " + ".join(f"({c!r})*log(x)**{k}" for k, c in enumerate(coef))
    gnuplot(f"""
set title 'alpha against T_c / T_a of the outflow (labels: T), with the fitted quadratic in ln'
set logscale x; set grid; set xrange [{lo!r}:{hi!r}]
set xlabel 'T_c / T_a (quiet time / avalanche lifetime, outflow)'
set ylabel 'alpha'; set key top right
plot {', '.join(series)}, {', '.join(labels)}, {curve} w l lw 2 lc rgb '#444444' t 'fit'""",
            out)
    return out


def local_exponents(rows, per_decade=10, half_window=0.3):
    """The local exponent d ln S / d ln f of a spectrum table (f, S rows, every frequency): ln S
    averaged over log bins (PER_DECADE a decade), then the least-squares slope of those bins
    within +- HALF_WINDOW decades of each; returns (f, slope) pairs. A figure's smoothing, not
    a reported number."""
    bins = {}
    for f, s in rows:
        if f > 0 and s > 0:
            bins.setdefault(math.floor(math.log10(f) * per_decade), []).append(
                (math.log(f), math.log(s)))
    pts_ = sorted((sum(x for x, _ in b) / len(b), sum(y for _, y in b) / len(b))
                  for b in bins.values())
    out = []
    w = half_window * math.log(10)
    for x0, _ in pts_:
        near = [(x, y) for x, y in pts_ if abs(x - x0) <= w + 1e-12]
        if len(near) < 3:
            continue
        mx = sum(x for x, _ in near) / len(near)
        my = sum(y for _, y in near) / len(near)
        sxx = sum((x - mx) ** 2 for x, _ in near)
        out.append((math.exp(x0), sum((x - mx) * (y - my) for x, y in near) / sxx))
    return out


def figure_local_exponent(curves, out, data_dir):
    """The local exponent of S(f) of x_top against f T, one curve per T (CURVES: (T, rows of
    the spectrum table)), with the local exponent of the hold between landings, sinc^2(pi f T),
    2 (pi f T cot(pi f T) - 1), dashed: what a top held constant between feeds alone would add."""
    series = []
    for k, (T, rows) in enumerate(sorted(curves)):
        le = [(f * T, s) for f, s in local_exponents(rows) if f * T <= 0.95]
        if not le:
            continue
        path = os.path.join(data_dir, f"local_exponent_T{fnum(T)}.dat")
        write_data(path, le)
        series.append(f"'{path}' u 1:2 w l lw 2 lc palette frac {k / max(1, len(curves) - 1):.3f} "
                      f"t 'T = {fnum(T)}'")
    gnuplot(f"""
set title 'local exponent d ln S / d ln f of the top position against f T (dashed: the hold, sinc^2(pi f T))' noenhanced
set logscale x; set grid; set xrange [1e-3:1]; set yrange [-4:0.5]
set xlabel 'f T'; set ylabel 'd ln S / d ln f'; set key outside right
set palette defined (0 '#1f4e9c', 0.5 '#2ca02c', 1 '#b5371f'); unset colorbox
set arrow from 0.5, graph 0 to 0.5, graph 1 nohead dt 3 lc rgb 'gray'
plot {', '.join(series)}, 2*(pi*x/tan(pi*x) - 1) w l dt 2 lw 2 lc rgb 'black' t 'the hold'""",
            out, width=1000, height=620)
    return out


# one colour per feed interval in the finite-size figure
T_COLOURS = {2.0: "#1f4e9c", 5.0: "#2ca02c", 20.0: "#b5371f"}


def figure_alpha_w(panels, out, data_dir):
    """alpha against the floor width w (log axis), one panel per part of the fit range; PANELS:
    {part: {T: (rows (w, alpha, error, dof), fit_forms dict or None)}} (finite_size.py). Each T
    in its colour (T_COLOURS), with the logarithm a + b ln w (solid) and the limit
    alpha_inf + c / w (dashed) fitted to it; the data files go to DATA_DIR."""
    titles = {"whole": "the paper''s fit range 5/T_s..1/(2T)",
              "long": f"long times, f < {pts.LONG_TIMES_FMAX:g}"}
    plots = []
    for part, by_t in panels.items():
        series = []
        for T, (rows, fit) in sorted(by_t.items()):
            if not rows:
                continue
            colour = T_COLOURS.get(T, "black")
            path = os.path.join(data_dir, f"alpha_w_{part}_T{fnum(T)}.dat")
            write_data(path, [r[:3] for r in rows])
            series.append(f"'{path}' u 1:2:3 w yerrorbars pt 7 ps 1.2 lc rgb '{colour}' "
                          f"t 'T = {fnum(T)}'")
            if fit and "log" in fit:
                a, b = fit["log"][:2]
                ai, c = fit["inverse"][:2]
                series.append(f"{a!r} + {b!r} * log(x) w l lw 1.5 lc rgb '{colour}' notitle")
                series.append(f"{ai!r} + {c!r} / x w l lw 1.5 dt 2 lc rgb '{colour}' notitle")
        if series:
            plots.append(f"set title '{titles.get(part, part)}'\nplot " + ", ".join(series))
    if not plots:
        return None
    gnuplot(f"""
set multiplot layout 1,{len(plots)} title 'alpha of x_{{top}} against the floor width (reference DEM, H = 20, M = 4); solid: a + b ln w, dashed: alpha_{{inf}} + c / w'
set logscale x; set xrange [30:420]; set yrange [-1.9:-0.6]; set grid
set xlabel 'floor width w (discs)'; set ylabel 'alpha'; set key bottom left
set xtics (40, 80, 160, 240, 320)
{chr(10).join(plots)}
unset multiplot""", out, width=1300, height=560)
    return out
