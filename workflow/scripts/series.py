"""Numbers read from a point's archived series (results/<point>/archive, docs/archive.md), for the
claims that no summary holds: whether avalanches run on both slopes at once, how closely K(t)
and its median filter follow x_top(t), the single-segment fits of alpha, the long intervals of
K(t) and how long the top stays on one side.

Each number is measured in every one of the run's M segments (T_s time units each, after the
transient) and given as the mean over the segments with the error of that mean, SD / sqrt(M),
with M - 1 degrees of freedom: the error rule of stats.py, applied to the segments as the
spectra's alpha is. K(t)'s median filter and its waiting times are sandpile-analyze's
(analysis/src/switching/binary_series.cpp), written again here on the archived K(t) and
checked against the summaries' counts.

It also reads series files as their text, for the scripts that join or inspect them
(join_series.py, archive_fidelity.py): a text series (SPEC's format, as libsandpile reads it:
'# key: value' parameter lines, one '# name ...' column line, rows of numbers) line by line as
written, and an archive as the text series it keeps (read_series_text).
"""

import functools
import math
import os

import h5py
import numpy as np

# Thresholds of a slope's kinetic energy (units m g d, d = 1: a disc of mean diameter 0.9 has
# mass about 0.64 and so about 0.6 of energy per diameter of fall) at which "both slopes at
# once" is counted: 0.05, where the avalanche rule of `sandpile-analyze avalanches` starts an
# avalanche (any disc moving), and 0.5, 1 and 2, about the median of K_l at T = 2, H = 20 and
# the energy of one or more discs falling a diameter or more: a flow, not a single rolling disc.
BOTH_SLOPES_THRESHOLDS = (0.05, 0.5, 1.0, 2.0)


# The columns an archive keeps as integers (written as integers in its text, read_archive_text)
INTEGER_COLUMNS = {"n_pile", "top_id", "n_removed", "K"}


def read_text_series(path):
    """A text series file as written: its parameter lines ('# key: value'), its column-name line
    and its rows as (time, line), every line as the file has it (blank lines left out)."""
    params, names, rows = [], None, []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if line.startswith("#"):
                body = line[1:].strip()
                if ": " in body:
                    params.append(line)
                else:
                    names = line
                continue
            if not line.strip():
                continue
            try:
                t = float(line.split(None, 1)[0])
            except ValueError:
                raise SystemExit(f"{path}:{n}: not a number in the time column: {line.strip()!r}")
            rows.append((t, line))
    if names is None:
        raise SystemExit(f"{path}: no column-name line")
    return params, names, rows


def read_archive_text(path):
    """An archive (.h5, `sandpile-analyze archive`) as read_text_series reads a text series: its
    root attributes but `columns` as parameter lines (the `archive` statement of its rounding
    among them), its columns as the name line, and its rows with every value exact: the time as
    LAMMPS prints it (%.3f), the integer columns as integers, the others as the shortest text
    that reads back to the stored value."""
    with h5py.File(path, "r") as f:
        def text(v):
            return v.decode() if isinstance(v, bytes) else str(v)
        names = text(f.attrs["columns"]).split()
        params = [f"# {k}: {text(v)}\n" for k, v in f.attrs.items() if k != "columns"]
        data = [f[c][:] for c in names]
    if not data or len(data[0]) == 0:
        return params, "# " + " ".join(names) + "\n", []

    def fmt(c, v):
        if c == "time":
            return "%.3f" % v
        if c in INTEGER_COLUMNS:
            return "%d" % int(v)
        return repr(float(v))
    it = names.index("time")
    rows = [(float(row[it]), " ".join(fmt(c, v) for c, v in zip(names, row)) + "\n")
            for row in zip(*data)]
    return params, "# " + " ".join(names) + "\n", rows


def read_series_text(path):
    """(parameter lines, column-name line, rows as (time, line)) of a series file: an archive
    (.h5, read_archive_text) or a text series (read_text_series)."""
    return read_archive_text(path) if path.endswith(".h5") else read_text_series(path)


def text_parameters(path):
    """The parameters of a text series file (its '# key: value' lines before the first row) as
    a dict of str."""
    out = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            body = line[1:].strip()
            if ": " in body:
                key, value = body.split(": ", 1)
                out[key] = value
    return out


def archive_path(archives, pid, kind):
    """results/<pid>/archive/run.<kind>.h5 under ARCHIVES, None when the point has none."""
    path = os.path.join(archives, pid, "archive", f"run.{kind}.h5")
    return path if os.path.isfile(path) else None


def read_columns(path, names):
    """The named columns of an archive as float arrays, None when one of them is absent."""
    with h5py.File(path, "r") as h5:
        if any(n not in h5 for n in names):
            return None
        return [h5[n][()].astype(float) for n in names]


def segment_of(time, t0, segment_length, segments):
    """Each sample's segment index, counted from time T0 (0..segments-1; -1 before T0 or past
    the last segment)."""
    k = np.floor((time - t0) / segment_length).astype(np.int64)
    k[(k < 0) | (k >= segments)] = -1
    return k


def mean_over_segments(values):
    """(mean, SD / sqrt(M), M - 1) of the per-segment VALUES (NaNs dropped)."""
    v = np.asarray([x for x in values if not math.isnan(x)], dtype=float)
    if len(v) < 2:
        return (float(v[0]) if len(v) else None), None, 0
    return float(v.mean()), float(v.std(ddof=1) / math.sqrt(len(v))), len(v) - 1


def both_slopes(K_l, K_r, seg, segments, thresholds=BOTH_SLOPES_THRESHOLDS):
    """Per threshold E: the shares of time with K_l > E, K_r > E and both, and the ratio of the
    last to the product of the first two (1 for slopes active independently of each other,
    below 1 when they are rarely active together), each as (mean, error, dof) over the
    segments."""
    out = {}
    for E in thresholds:
        l_, r_, b_, q_ = [], [], [], []
        for k in range(segments):
            m = seg == k
            if not m.any():
                continue
            left, right = K_l[m] > E, K_r[m] > E
            pl, pr, pb = left.mean(), right.mean(), (left & right).mean()
            l_.append(pl)
            r_.append(pr)
            b_.append(pb)
            q_.append(pb / (pl * pr) if pl * pr > 0 else math.nan)
        out[E] = {"left": mean_over_segments(l_), "right": mean_over_segments(r_),
                  "both": mean_over_segments(b_), "ratio": mean_over_segments(q_)}
    return out


def at_top_times(t_top, t_energy, values):
    """VALUES of the energy series at the times of the top series: the energy sample at each
    top sample's time (the energy series samples every 0.1 and the top series every 1, both
    from the same start, so every top time is an energy time; a top time with no energy sample
    within 1e-6 gives NaN)."""
    idx = np.clip(np.searchsorted(t_energy, t_top - 1e-6), 0, len(t_energy) - 1)
    out = np.asarray(values, dtype=float)[idx]
    out[np.abs(t_energy[idx] - t_top) > 1e-6] = math.nan
    return out


def k_at(t_top, t_energy, K_l, K_r):
    """K(t) = +1 where K_l < K_r, -1 where K_l >= K_r (the paper's eq. for K) at the times of
    the top series (at_top_times)."""
    return at_top_times(t_top, t_energy, np.where(K_l < K_r, 1.0, -1.0))


def k_xtop_correlation(x_top, K, seg, segments):
    """Pearson's correlation of K(t) and x_top(t) per segment, as (mean, error, dof)."""
    r = []
    for k in range(segments):
        m = (seg == k) & ~np.isnan(K)
        if m.sum() < 3 or x_top[m].std() == 0 or K[m].std() == 0:
            continue
        r.append(float(np.corrcoef(x_top[m], K[m])[0, 1]))
    return mean_over_segments(r)


def median_filter(k, width_samples):
    """The median filter of a binary series of +1 and -1 as sandpile-analyze applies it: sample
    i is the sign of the sum over the window i - W/2 .. i + (W-1)/2 (cut to the series), and a
    tie keeps sample i - 1's filtered value (sample 0: its own)."""
    k = np.asarray(k, dtype=float)
    n = len(k)
    csum = np.concatenate([[0.0], np.cumsum(k)])
    i = np.arange(n)
    lo = np.maximum(i - width_samples // 2, 0)
    hi = np.minimum(n, i + (width_samples - 1) // 2 + 1)
    sign = np.sign(csum[hi] - csum[lo])
    # a tie: the last filtered value before it that is no tie (or k[0] at the start)
    last = np.maximum.accumulate(np.where(sign != 0, i, -1))
    return np.where(last >= 0, sign[np.maximum(last, 0)], k[0] if n else 0.0)


def waiting_times(k, dt):
    """The intervals between successive switchings of a binary series (the time from one change
    of sign to the next; the parts before the first and after the last are no interval)."""
    k = np.asarray(k)
    switches = np.nonzero(k[1:] != k[:-1])[0] + 1
    return np.diff(switches) * dt


def k_filtered_at_top(s, width_samples):
    """K(t) median-filtered over WIDTH_SAMPLES energy samples (median_filter), at the times of
    the top series, of point_series' S."""
    return at_top_times(s["t_top"], s["t_energy"], median_filter(s["K_energy"], width_samples))


def segment_alphas(x, segments, samples_per_segment, sample_interval, fmin, fmax):
    """alpha of each segment's spectrum and of their average, the paper's S(f) (eqs. Sm and S;
    sandpile-analyze's spectrum and fit: the least-squares slope of log S against log f over
    the frequencies fmin <= f <= fmax, relative slack 1e-9, no window, the mean kept):
    (alpha of the average, [alpha of each segment])."""
    N = int(samples_per_segment)
    seg = np.asarray(x[:segments * N], dtype=float).reshape(segments, N)
    power = np.abs(np.fft.rfft(seg, axis=1)) ** 2 / N
    f = np.arange(N // 2 + 1) / (N * sample_interval)
    use = (f >= fmin * (1 - 1e-9)) & (f <= fmax * (1 + 1e-9))
    use[0] = False

    def slope(p):
        ok = p > 0
        if ok.sum() < 3:
            return math.nan
        return float(np.polyfit(np.log10(f[use][ok]), np.log10(p[ok]), 1)[0])

    return slope(power.mean(axis=0)[use]), [slope(p[use]) for p in power]


def segment_fit_mean(s, x):
    """alpha of x_top as the mean of the single-segment fits, the estimator the error rule's
    error belongs to: (mean, SD / sqrt(M), M - 1) over the segments of point_series' S, fitted
    as the summary's spectrum entry X was (its range, segments and sampling). The fit to the
    averaged spectrum recomputed here must be X's alpha (a ValueError otherwise)."""
    avg, each = segment_alphas(s["x_top"], int(x["segments"]), int(x["samples_per_segment"]),
                               float(x["sample_interval"]), x["fit_fmin"], x["fit_fmax"])
    if not abs(avg - x["alpha"]) <= 1e-9 * max(1.0, abs(x["alpha"])):
        raise ValueError(f"alpha of the averaged spectrum from the archive, {avg!r}, is not the "
                         f"summary's {x['alpha']!r}")
    return mean_over_segments(each)


def side_stays(x, t, seg, segments):
    """How long x stays on one side of 0 (x > 0 against x <= 0): per segment the stays between
    its changes of side, within the segment (the parts before the first change and after the
    last are no stay), as (durations, start times), of the series X sampled at times T."""
    side = np.where(np.asarray(x) > 0, 1, -1)
    out = []
    for k in range(segments):
        m = seg == k
        s_k, t_k = side[m], np.asarray(t)[m]
        switches = np.nonzero(s_k[1:] != s_k[:-1])[0] + 1
        out.append((np.diff(t_k[switches]), t_k[switches[:-1]]))
    return out


def point_series(archives, p, segment_length):
    """What the claims and figures read of point P's archives under ARCHIVES: x_top, K(t) at
    x_top's times, the segment of each top sample, and K_l, K_r with the segment of each energy
    sample (those None where the archive keeps K(t) alone), K(t) at the energy series' own times
    (K_energy, t_energy) and the top's times (t_top). Each series' segments count from its own
    first sample, as the analysis cuts them. None when the point has no archive. Read once
    per point and process (the claims and a figure may ask for the same point)."""
    return _read_point(archives, p["pid"], int(p["M"]), float(segment_length))


@functools.lru_cache(maxsize=None)
def _read_point(archives, pid, M, segment_length):
    top_path = archive_path(archives, pid, "top")
    energy_path = archive_path(archives, pid, "energy")
    if not top_path or not energy_path:
        return None
    t_top, x_top = read_columns(top_path, ["time", "x_top"])
    out = {"M": M, "x_top": x_top, "top_segment": segment_of(t_top, t_top[0], segment_length, M),
           "t_top": t_top, "K_l": None, "K_r": None, "energy_segment": None}
    energies = read_columns(energy_path, ["time", "K_l", "K_r"])
    if energies:
        t_e, K_l, K_r = energies
        K = np.where(K_l < K_r, 1.0, -1.0)
        out.update(K_l=K_l, K_r=K_r, energy_segment=segment_of(t_e, t_e[0], segment_length, M))
    else:
        t_e, K = read_columns(energy_path, ["time", "K"])
        K = np.where(K > 0, 1.0, -1.0)
    out.update(K=at_top_times(t_top, t_e, K), K_energy=K, t_energy=t_e)
    return out
