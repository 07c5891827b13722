"""sandpile: the sandpile-top analysis from Python (docs/python.md).

A thin layer over the project's C++ libraries (libsandpile and the analysis library
behind ``sandpile-analyze``): every number is computed by the same code as the command
line, and the results are the dicts of its summary.json plus the arrays behind them.

Series files (text or HDF5, SPEC section 5)
    read_series(path) -> Series       columns as numpy arrays (views, no copy), parameters
    write_series(path, data, parameters=None)
    Series(columns, parameters=None)  a series made from numpy arrays
LAMMPS dumps (plain or gzipped) and the pile observables (SPEC section 2)
    DumpReader(path, floor_type=1)    iterates over Snapshot objects (numpy arrays per column)
    measure_pile(snapshot | arrays)   x_top, y_top, K_l, K_r, n_pile, top_id (the one pile rule)
    pile_membership(snapshot | arrays)
Analysis (SPEC section 4; the options are sandpile-analyze's, see ANALYSIS_OPTIONS)
    spectrum(data, column=..., **options)       S(f), alpha and its errors
    switching(energy, top=None, **options)      K(t), filtered K, waiting times, D
    avalanches(energy, **options)               avalanches of K_l + K_r: T_a, T_c
    analyze(prefix, top=None, energy=None, **options)  what `sandpile-analyze all` writes
                                                       to summary.json, as a dict

Errors are Python exceptions with the library's message, the one the command line prints
(file, line, problem): SeriesError and DumpError (both ValueError) for bad files, ValueError
for bad values, TypeError for unknown options and for options the function does not use. A
file that does not exist raises FileNotFoundError (an OSError), as open() does.
"""

import errno as _errno
import os as _os
import re as _re
import textwrap as _textwrap

from . import _core
from ._core import (DumpError, Hdf5Error, PileObservables, Series, SeriesError, Snapshot,
                    __version__, measure_pile, pile_membership)

__all__ = [
    "ANALYSIS_OPTIONS", "DumpError", "DumpReader", "Hdf5Error", "PileObservables", "Series",
    "SeriesError", "Snapshot", "analyze", "avalanches", "measure_pile", "pile_membership",
    "read_series", "spectrum", "switching", "write_series", "__version__",
]

def _python_spelling(text):
    """sandpile-analyze's option listing spelled for Python: the entry --segment-samples N is
    segment_samples=N, a switch --hann is hann=True (the columns kept), and --fmin in the text
    is fmin."""
    def entry(match):
        indent, name, value, gap = match.groups()
        keyword = name.replace("-", "_") + "=" + (value or "True")
        width = len(match.group(0)) - len(indent)
        return indent + keyword.ljust(width - 1) + " "
    text = _re.sub(r"^( +)--([A-Za-z][A-Za-z-]*)(?: ([A-Z_]+))?( +)", entry, text, flags=_re.M)
    return _re.sub(r"--([A-Za-z][A-Za-z-]*)", lambda m: m.group(1).replace("-", "_"), text)


# The options' listing of sandpile-analyze's --help, made from the same declarations.
ANALYSIS_OPTIONS = """
Options: keyword arguments, sandpile-analyze's options spelled for Python (segment_samples=N is
--segment-samples N, hann=True the switch --hann); an option absent or None keeps the default
in brackets, the command line's; the values are checked as the command line checks them, with
its messages; an option the function does not use is a TypeError:
""" + _python_spelling(_core.analysis_options_help())


SeriesError.__doc__ = """A series file the library refuses (a ValueError): the message names the
file, the line and the problem, as sandpile-analyze prints it after 'error:'."""
DumpError.__doc__ = """A LAMMPS dump the library refuses (a ValueError): the message names the
file, the line and the problem, as sandpile-analyze prints it after 'error:'."""
Hdf5Error.__doc__ = """An HDF5 failure outside a series file (a ValueError), with HDF5's
message."""


def _not_found(path, note=""):
    return FileNotFoundError(_errno.ENOENT, _os.strerror(_errno.ENOENT) + note,
                             _os.fsdecode(path))


def _is_path(data):
    return isinstance(data, (str, bytes, _os.PathLike))


def _calling(function, *args, files=(), runs=(), into=None):
    """function(*args); when the library refuses a file (SeriesError, DumpError, Hdf5Error)
    and the reason is that an input does not exist, FileNotFoundError instead, as open() raises
    it (errno ENOENT, the file's name), chained to the library's error. ``files``: input paths
    (other data are not paths); ``runs``: (prefix, kind) pairs, the files PREFIX.KIND.txt, .h5
    or .hdf5; ``into``: a path written, whose directory must exist. The library checks the
    options first, so a bad option is reported before a missing file, as on the command line."""
    try:
        return function(*args)
    except (SeriesError, DumpError, Hdf5Error) as error:
        for path in files:
            if _is_path(path) and not _os.path.exists(path):
                raise _not_found(path) from error
        for prefix, kind in runs:
            names = [f"{_os.fsdecode(prefix)}.{kind}{ext}" for ext in (".txt", ".h5", ".hdf5")]
            if not any(_os.path.exists(n) for n in names):
                raise _not_found(names[0], f" (nor .{kind}.h5 / .{kind}.hdf5)") from error
        if _is_path(into) and not _os.path.isdir(_os.path.dirname(_os.path.abspath(into))):
            raise _not_found(into) from error
        raise


# The option groups of ANALYSIS_OPTIONS by their first word (Input, Spectrum, Switching,
# Avalanche), the keywords as Python spells them.
_OPTION_GROUPS = {title.split()[0].rstrip(":"): set(names)
                  for title, names in _core.analysis_option_groups()}
# The options each function does not use: spectrum neither the switching statistics (but the
# Lorentzian fit's range) nor the avalanches; avalanches no spectrum fit (their jackknife
# blocks are the spectra's segments) and no switching statistics; switching no avalanches.
_NOT_USED = {
    "spectrum": (_OPTION_GROUPS["Switching"] - {"lorentz_fmin", "lorentz_fmax"})
                | _OPTION_GROUPS["Avalanche"],
    "avalanches": _OPTION_GROUPS["Switching"] | {"hann", "remove_mean", "fmin", "fmax",
                                                 "log_bins"},
    "switching": _OPTION_GROUPS["Avalanche"],
}


def _refuse_unused(function, options):
    """TypeError for an option ``function`` takes but does not use (it would be ignored)."""
    for keyword, value in options.items():
        if value is not None and keyword in _NOT_USED[function]:
            group = next(g for g, names in _OPTION_GROUPS.items() if keyword in names)
            raise TypeError(f"{function}() does not use {keyword} (one of the {group.lower()} "
                            f"options); its options are in help(sandpile.{function})")


class DumpReader(_core.DumpReader):
    """The snapshots of one LAMMPS dump file (plain or gzipped), read as they are iterated.

    ``DumpReader(path, floor_type=1)`` is a one-pass iterator over Snapshot objects, as a file
    object is over its lines: it reads the file once, from the start to the end, and a second
    loop over the same reader yields nothing; make a new DumpReader to read the file again.
    The atoms of type ``floor_type`` are the floor (Snapshot.fixed). Properties: path, bytes,
    text_bytes, compressed, coordinate_digits, low_precision (the coordinates were written
    with LAMMPS's default %g). A bad snapshot raises DumpError (a ValueError) naming the file,
    the line and the problem; a missing file raises FileNotFoundError.
    """

    def __init__(self, path, floor_type=1):
        _calling(super().__init__, path, floor_type, files=[path])


def _with_options(function):
    """Appends ANALYSIS_OPTIONS to a function's docstring, at its indentation."""
    function.__doc__ += _textwrap.indent(ANALYSIS_OPTIONS, "    ")
    return function


def read_series(path):
    """Read a series file: text, or HDF5 if the name ends in .h5 or .hdf5.

    Returns a Series: ``s.parameters`` (dict of str, the '# key: value' lines or the HDF5
    attributes, in order), ``s.names`` (the columns in order), ``s["x_top"]`` or
    ``s.columns["x_top"]`` (a numpy float64 array viewing the Series' own storage: no copy),
    ``len(s)`` rows, ``s.source`` the path.

    Raises SeriesError (a ValueError) naming the file, the line and the problem: an
    empty file, no header, duplicate column names, ragged rows, non-numeric fields, NaN or
    infinite values, no data rows; FileNotFoundError if there is no such file.
    """
    return _calling(_core.read_series, path, files=[path])


def write_series(path, data, parameters=None):
    """Write a series file, text or HDF5 by the extension (as read_series reads it).

    ``data`` is a Series or a mapping column name -> 1-D array (in the mapping's order; the
    analysis wants a "time" column). ``parameters`` (a mapping key -> str or number; numbers
    are written in the shortest form that reads back to the same double) replaces the
    Series' own. The file is written under a temporary name and renamed when complete;
    doubles read back bit for bit. FileNotFoundError if the directory does not exist.
    """
    if not isinstance(data, Series):
        data = dict(data)
    if parameters is not None:
        parameters = dict(parameters)
    _calling(_core.write_series, path, data, parameters, into=path)


@_with_options
def spectrum(data, column=None, *, lorentzian=False, dt=None, **options):
    """Power spectrum S(f) of one column of a series and its exponent alpha, as
    `sandpile-analyze spectrum FILE --column NAME` computes them.

    ``data``: a series file (path), a Series, or a 1-D array sampled every ``dt``.
    ``column``: the column to analyse [x_top]; for an array, its name in the result.
    S(f) over M segments of N samples, alpha by least squares over [fmin, fmax] (default
    [5/T_s, 1/(2T)]; without T up to the Nyquist frequency), with its standard error and
    the SD over single-segment fits; ``lorentzian=True`` also fits A / (1 + (f/f_c)^2).

    Normalisation (eqs. Sm and S of the paper, docs/analysis.md): the series is cut into M
    consecutive segments of N samples from its start, and
    S(f_j) = (1/M) sum_m (1/N) |sum_n x_(m,n) exp(-2 pi i n j / N)|^2,
    f_j = j / (N dt), j = 0 .. N/2: no factor dt, and one-sided without doubling. With
    hann=True each segment is multiplied by w_n = sin^2(pi n / N) and S divided by mean(w^2);
    remove_mean=True subtracts each segment's mean first. S equals
    scipy.signal.welch(x[:M*N], fs=1/dt, window="boxcar", nperseg=N, noverlap=0,
    detrend=False)[1] divided by 2 dt, and by 1 dt at f = 0 and at the Nyquist frequency
    (window="hann" for hann=True, detrend="constant" for remove_mean=True).

    Returns a dict: every field of a spectrum under the names summary.json and analysis.h5 use
    (docs/analysis.md, "summary.json keys"): summary.json's "spectrum" entry (alpha,
    alpha_stderr, alpha_segment_sd, fit_fmin, fit_fmax, n_fit_points, log_binned, lorentzian,
    ...), and the arrays frequency, power (S(f_j), j = 0 .. N/2), segment_power
    (M x (N/2+1)), segment_alpha, fit_frequency and fit_power (the points fitted; also in
    log_binned and the parts), with name and T (the feed interval used, or None).
    """
    _refuse_unused("spectrum", options)
    if column is not None:
        options["column"] = column
    return _calling(_core.spectrum, data, lorentzian, dt, options, files=[data])


@_with_options
def switching(energy, top=None, **options):
    """The switching statistics of an energy series, as `sandpile-analyze switching
    ENERGYFILE [--top TOPFILE]` computes them.

    ``energy`` (and ``top``): a series file (path) or a Series. K(t) = +1 if K_l < K_r else
    -1, its median filter over median_width time units, the waiting times between successive
    switchings, p(tau') on log bins, D by least squares (D_lsq) and by maximum likelihood with
    x_min from the KS distance (D_mle), the KS p-value of the MLE fit, likelihood ratios
    against exponential and log-normal tails, alpha_K and alpha + D. With ``top`` also
    P(K = -1 | x_top).

    Returns a dict: the keys of summary.json's "switching" entry (docs/analysis.md) and
    "conditional" (None without top; its bins, and the arrays bin_lower, bin_upper), and the
    arrays time, K, K_filtered (int8, +-1), waiting_times, waiting_times_unfiltered,
    bootstrap_ks_distance (with a bootstrap), and density (the waiting-time density p(tau'):
    a dict of arrays bin_lower, bin_upper, bin_centre, density, count), named as in
    analysis.h5's switching group.
    """
    _refuse_unused("switching", options)
    return _calling(_core.switching, energy, top, options, files=[energy, top])


@_with_options
def avalanches(energy, **options):
    """The avalanches of the pile's kinetic energy E = K_l + K_r of an energy series, as
    `sandpile-analyze avalanches ENERGYFILE` finds them.

    ``energy``: a series file (path) or a Series. An avalanche starts at the first sample
    with E above avalanche_threshold after a quiet spell and ends at the first sample below
    avalanche_end_fraction times it; quiet spells shorter than avalanche_merge_gap do not end
    it. T_a = its lifetime, T_c = the quiet time to the next one.

    Returns a dict: the keys of avalanches.json (T_a, T_c, T_c_over_T_a, ...; docs/analysis.md),
    and the arrays events (a dict of start, end, peak, work), lifetimes and causing (T_c).
    """
    _refuse_unused("avalanches", options)
    return _calling(_core.avalanches, energy, options, files=[energy])


@_with_options
def analyze(prefix=None, top=None, energy=None, **options):
    """The full analysis of one run: what `sandpile-analyze all PREFIX` writes to
    summary.json, as a dict (no file is written).

    Reads PREFIX.top.txt and PREFIX.energy.txt (or their .h5 / .hdf5 versions), or the files
    ``top`` and ``energy``. Spectrum and alpha of x_top; spectra of K_l and K_r with
    Lorentzian fits; K(t), its median filter, waiting times, D_lsq, D_mle with its KS
    p-value, alpha_K, alpha + D; P(K = -1 | x_top); the avalanches of K_l + K_r.
    ``column=NAME`` picks the top-location column [x_top].

    Example: ``sandpile.analyze("runs/T2-H20-s7")["spectrum"]["x_top"]["alpha"]``.
    """
    runs = [(prefix, kind) for path, kind in ((top, "top"), (energy, "energy"))
            if path is None and prefix is not None]
    return _calling(_core.analyze, prefix, top, energy, options, files=[top, energy], runs=runs)
