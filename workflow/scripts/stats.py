"""The error rule, the verdict rules and the fits of the generated reports, written once.

Used by report.py (docs/reproduction.md), beyond.py (docs/beyond.md), tables.py
(results/tables/alpha_{T,H}.tsv) and figures.py; tested by test_stats.py on made-up inputs.

Error of a point (one run of M segments): SD of the M single-segment alphas / sqrt(M), the
standard error of the mean over segments, with M - 1 degrees of freedom. A verdict compares
ours with a reference value at 95 % coverage: the interval is t(0.975, dof) times the error
(Student's t; t = 12.7 for dof = 1, 4.30 for 2, 3.18 for 3, 2.26 for 9, 1.96 for many), so
that "agrees" means the same with 2 segments as with 10. An error that comes from many
samples (a least-squares fit over many frequencies) has MANY degrees of freedom: the normal
quantile 1.96.
"""

import math

# two-sided 95 % quantiles of Student's t, t(0.975, dof), dof = 1 .. 30
_T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
         2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
         2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]

# degrees of freedom of an error from many samples: any number above 30 gives t = 1.960
MANY = 1000


def t975(dof):
    """t(0.975, dof); the normal 1.960 beyond 30 degrees of freedom (dof > 30: within 2 %)."""
    if dof is None or dof < 1:
        raise ValueError(f"degrees of freedom {dof}: need at least 1")
    if dof > len(_T975):
        return 1.960
    return _T975[int(dof) - 1]


def segment_error(segment_sd, segments):
    """The error of a point: SD over its segments / sqrt(M), and its degrees of freedom M - 1."""
    if segments < 2:
        return None, 0
    return segment_sd / math.sqrt(segments), segments - 1


def combine_runs(runs):
    """Several independent runs of one point, each (alpha, segment_sd, M): the mean alpha, its
    error, the error's degrees of freedom, the SD over runs (None for one run) and the number
    of runs. The error is that of the mean over all the runs' segments, sqrt(sum e_i^2) / n
    with e_i = segment_sd_i / sqrt(M_i) (sum of M_i - 1 degrees of freedom); with several runs,
    the SD over runs / sqrt(n) (n - 1 degrees of freedom) when that is larger
    (combine_estimates)."""
    return combine_estimates([(a, *segment_error(sd, M)) for a, sd, M in runs])


def combine_estimates(runs):
    """Several independent runs' estimates of one number, each (value, error, dof): the mean,
    its error, the error's degrees of freedom, the SD over runs (None for one run) and the
    number of runs. The error is sqrt(sum e_i^2) / n with the sum of the runs' degrees of
    freedom; with several runs, the SD over runs / sqrt(n) (n - 1 degrees of freedom) when that
    is larger. A run without an error gives the mean alone (error None, 0 dof)."""
    runs = [r for r in runs if r[0] is not None]
    n = len(runs)
    if n == 0:
        return None, None, 0, None, 0
    mean = sum(r[0] for r in runs) / n
    if any(e is None or dof < 1 for _, e, dof in runs):
        return mean, None, 0, None, n
    err = math.sqrt(sum(e * e for _, e, _ in runs)) / n
    dof = sum(d for _, _, d in runs)
    run_sd = None
    if n > 1:
        run_sd = math.sqrt(sum((r[0] - mean) ** 2 for r in runs) / (n - 1))
        if run_sd / math.sqrt(n) > err:
            err, dof = run_sd / math.sqrt(n), n - 1
    return mean, err, dof, run_sd, n


def sigmas(ours, err, reference, reference_err=0.0):
    """How many standard errors ours lies from a reference: |ours - reference| over the two
    errors in quadrature."""
    return abs(ours - reference) / math.hypot(err, reference_err or 0.0)


def agrees(ours, err, dof, reference, reference_err=0.0):
    """Whether ours lies within the 95 % interval of the reference (verdict's 'agrees')."""
    return sigmas(ours, err, reference, reference_err) <= t975(dof)


def verdict(ours, err, dof, reference, reference_err=0.0):
    """'agrees' or 'differs' with the numbers: ours against a reference value at 95 % coverage
    (agrees); 'not run yet' without a number or an error."""
    if ours is None or err is None or dof < 1:
        return "not run yet"
    sigma = math.hypot(err, reference_err or 0.0)
    if sigma == 0:
        return "n/a"
    t = t975(dof)
    n = sigmas(ours, err, reference, reference_err)
    if agrees(ours, err, dof, reference, reference_err):
        return f"agrees ({n:.1f} σ, 95 % interval ±{t * sigma:.2f})"
    return f"differs ({ours - reference:+.2f}, {n:.1f} σ; 95 % interval ±{t * sigma:.2f})"


def conjecture_verdict(ours, err, dof, conjectured, alternative):
    """A value against a conjectured one when another, the alternative, is what it would be if
    the conjecture failed (alpha -> -2 at large T against the plateau): 'supports' when it
    agrees with the conjecture and differs from the alternative, 'against' when it differs from
    the conjecture, 'not resolved' when it agrees with both (95 % coverage, Student's t)."""
    if ours is None or err is None or dof < 1:
        return "not run yet"
    t = t975(dof)
    with_c = agrees(ours, err, dof, conjectured)
    with_a = agrees(ours, err, dof, alternative)
    interval = f"95 % interval {ours - t * err:.2f}..{ours + t * err:.2f}"
    if with_c and not with_a:
        return f"supports ({interval}: holds {conjectured:g}, not {alternative:g})"
    if not with_c:
        return f"against ({interval}: excludes {conjectured:g})"
    return f"not resolved ({interval}: holds both {conjectured:g} and {alternative:g})"


def resolved(diff, err, dof):
    """Whether a difference lies beyond its 95 % interval about zero (difference_verdict's
    'resolved')."""
    return abs(diff) > t975(dof) * err


def difference_verdict(diff, err, dof):
    """Whether a difference (e.g. alpha(80) - alpha(60)) is resolved at 95 %: 'resolved' with its
    sign, or 'not resolved' when zero lies inside the interval."""
    if diff is None or err is None or dof < 1:
        return "not run yet"
    t = t975(dof)
    if not resolved(diff, err, dof):
        return f"not resolved ({diff:+.3f} ± {err:.3f}, 95 % interval ±{t * err:.3f})"
    return f"resolved: {'negative' if diff < 0 else 'positive'} ({diff:+.3f} ± {err:.3f})"


def side_of(value, err, dof, bound):
    """Where VALUE lies against BOUND at 95 %: 'below' when its whole interval
    value ± t975(dof) err is below, 'not below' when the interval lies at or above, 'not
    resolved' when it holds BOUND (or there is no error)."""
    if value is None or err is None or dof < 1:
        return "not resolved"
    t = t975(dof)
    if value + t * err < bound:
        return "below"
    return "not below" if value - t * err >= bound else "not resolved"


def sign_verdict(value, err, dof):
    """A claim that value is positive (e.g. a slope that increases): 'agrees' when value lies
    beyond its 95 % interval above zero, 'not resolved' when it is positive but inside, 'differs'
    when it is not positive."""
    if value > t975(dof) * err:
        return "agrees"
    return "not resolved" if value > 0 else "differs"


def constancy(values, errors):
    """Whether values with errors are one constant: chi2 about their weighted mean, its degrees
    of freedom (n - 1) and whether that is consistent (see consistent)."""
    wsum = sum(1 / e ** 2 for e in errors)
    mean = sum(m / e ** 2 for m, e in zip(values, errors)) / wsum
    chi2 = sum((m - mean) ** 2 / e ** 2 for m, e in zip(values, errors))
    dof = len(values) - 1
    return chi2, dof, consistent(chi2, dof)


def power_law_slope(rows, fmin, fmax):
    """The exponent of S(f) ~ f^b over fmin <= f <= fmax: the least-squares slope of log S
    against log f over every (f, S) row of the range with S > 0, and its standard error (from
    the residuals, n - 2 degrees of freedom); (None, None) with fewer than 3 rows. The spectra's
    tables hold f to 10 digits, so the bounds are widened by a relative 1e-8."""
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


def weighted_slope(xs, ys, errs):
    """The weighted least-squares slope of y against x (weights 1/err^2) and its standard error
    1/sqrt(sum w (x - mean x)^2), which takes the errors as they are (not rescaled by chi2)."""
    wts = [1 / e ** 2 for e in errs]
    wsum = sum(wts)
    mx = sum(w * x for w, x in zip(wts, xs)) / wsum
    my = sum(w * y for w, y in zip(wts, ys)) / wsum
    sxx = sum(w * (x - mx) ** 2 for w, x in zip(wts, xs))
    slope = sum(w * (x - mx) * (y - my) for w, x, y in zip(wts, xs, ys)) / sxx
    return slope, 1 / math.sqrt(sxx)


def weighted_fit(xs, ys, errs, degree):
    """Weighted least-squares polynomial y = sum c_k x^k, k = 0..degree: coefficients, chi2 and
    degrees of freedom (n - degree - 1). Plain normal equations (a few points, a low degree)."""
    n = degree + 1
    a = [[0.0] * n for _ in range(n)]
    b = [0.0] * n
    for x, y, e in zip(xs, ys, errs):
        w = 1.0 / (e * e)
        p = [x ** k for k in range(n)]
        for i in range(n):
            b[i] += w * p[i] * y
            for j in range(n):
                a[i][j] += w * p[i] * p[j]
    # Gauss-Jordan elimination with partial pivoting
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        piv = max(range(c, n), key=lambda r: abs(m[r][c]))
        if abs(m[piv][c]) < 1e-300:
            raise ValueError("weighted_fit: singular system (too few distinct x)")
        m[c], m[piv] = m[piv], m[c]
        for r in range(n):
            if r != c:
                f = m[r][c] / m[c][c]
                for k in range(c, n + 1):
                    m[r][k] -= f * m[c][k]
    coef = [m[i][n] / m[i][i] for i in range(n)]
    chi2 = sum(((y - sum(c * x ** k for k, c in enumerate(coef))) / e) ** 2
               for x, y, e in zip(xs, ys, errs))
    return coef, chi2, len(xs) - n


def weighted_fit_xy(xs, ys, xerrs, yerrs, degree, iterations=50):
    """weighted_fit with errors in x too, by effective variance: each point weighs
    1 / (yerr^2 + (p'(x) xerr)^2), p' the slope of the current fit at x, refitted until the
    coefficients settle (a point's x error counts as much y error as the curve turns it into).
    With all x errors 0 it is weighted_fit. Returns (coefficients, chi2, degrees of freedom,
    the effective errors)."""
    eff = list(yerrs)
    coef, chi2, dof = weighted_fit(xs, ys, eff, degree)
    for _ in range(iterations):
        slope = [sum(k * c * x ** (k - 1) for k, c in enumerate(coef) if k) for x in xs]
        eff = [math.hypot(e, d * s) for e, d, s in zip(yerrs, xerrs, slope)]
        new, chi2, dof = weighted_fit(xs, ys, eff, degree)
        settled = all(abs(a - b) <= 1e-12 * max(1.0, abs(a)) for a, b in zip(new, coef))
        coef = new
        if settled:
            break
    return coef, chi2, dof, eff


def weighted_line(xs, ys, errs):
    """The weighted least-squares line y = a + b x (weights 1/err^2) with the errors of a and b
    from the errors as they are (not rescaled by chi2): (a, b, error of a, error of b, chi2,
    degrees of freedom n - 2)."""
    wts = [1 / e ** 2 for e in errs]
    s, sx, sy = sum(wts), sum(w * x for w, x in zip(wts, xs)), sum(w * y for w, y in zip(wts, ys))
    sxx = sum(w * x * x for w, x in zip(wts, xs))
    sxy = sum(w * x * y for w, x, y in zip(wts, xs, ys))
    det = s * sxx - sx * sx
    if det <= 0:
        raise ValueError("weighted_line: singular system (fewer than 2 distinct x)")
    a, b = (sxx * sy - sx * sxy) / det, (s * sxy - sx * sy) / det
    chi2 = sum(((y - a - b * x) / e) ** 2 for x, y, e in zip(xs, ys, errs))
    return a, b, math.sqrt(sxx / det), math.sqrt(s / det), chi2, len(xs) - 2


def limit_fit(ws, ys, errs, thetas=None):
    """y = y_inf + c w^-theta with theta free, by profiling: for each theta of the grid THETAS
    (default 0.02..4 in steps of 0.01) the line in x = w^-theta (weighted_line) gives y_inf, c
    and chi2; the best theta is the grid's least chi2. The interval of y_inf is the profile's:
    every y_inf whose least chi2 over (theta, c) is within 1 of the minimum, found on each
    theta's own parabola chi2(y_inf) = chi2_min(theta) + ((y_inf - y_inf(theta)) / err)^2.
    Needs at least 4 widths for a degree of freedom. Returns a dict: y_inf, its interval
    (lo, hi) (None where it reaches the grid's end, i.e. unbounded), theta, c, chi2, dof."""
    if len({float(w) for w in ws}) < 3:
        raise ValueError("limit_fit: needs 3 or more distinct widths")
    thetas = thetas or [0.02 + 0.01 * k for k in range(399)]
    fits = []
    for th in thetas:
        xs = [w ** -th for w in ws]
        a, b, ea, _, chi2, dof = weighted_line(xs, ys, errs)
        fits.append((chi2, th, a, b, ea))
    best = min(fits)
    chi2, th, a, b, _ = best
    lo, hi = a, a
    for c2, _, ai, _, ea in fits:
        room = chi2 + 1 - c2
        if room >= 0:
            half = ea * math.sqrt(room)
            lo, hi = min(lo, ai - half), max(hi, ai + half)
    edge = {fits[0][1], fits[-1][1]}
    # an interval that still grows at the grid's ends is open: the data do not bound y_inf
    open_end = any(c2 <= chi2 + 1 for c2, t, *_ in fits if t in edge)
    return dict(y_inf=a, interval=None if open_end else (lo, hi), theta=th, c=b, chi2=chi2,
                dof=len(ws) - 3)


def consistent(chi2, dof):
    """chi2 within dof + 2 sqrt(2 dof) (about the 95 % point for a few to tens of dof)."""
    return dof >= 1 and chi2 <= dof + 2 * math.sqrt(2 * dof)
