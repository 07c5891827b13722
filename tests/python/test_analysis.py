"""The module's analysis equals sandpile-analyze's on the same files: every number of
summary.json (alpha, D, the fits, the switching and avalanche statistics) to 1e-12, with the
default options and with options changed, for text and HDF5 series of a synthetic run and of a
reference-DEM run; the spectrum's arrays equal analysis.h5's, and S(f) equals numpy's FFT."""

import os
import re

import h5py
import numpy as np
import pytest
import scipy.signal

import sandpile
from conftest import assert_same, cli_summary, count_numbers, run_cli

# Options away from every default, as the command line and as keyword arguments.
CHANGED_CLI = ["--segments", "4", "--hann", "--remove-mean", "--log-bins", "5", "--skip", "100",
               "--median-width", "30", "--density-bins", "4", "--bootstrap", "40",
               "--bootstrap-seed", "9", "--x-bins", "7", "--avalanche-threshold", "0.1",
               "--avalanche-end-fraction", "0.3", "--avalanche-merge-gap", "2",
               "--fmin", "0.01", "--fmax", "0.2"]
CHANGED = dict(segments=4, hann=True, remove_mean=True, log_bins=5, skip=100, median_width=30,
               density_bins=4, bootstrap=40, bootstrap_seed=9, x_bins=7,
               avalanche_threshold=0.1, avalanche_end_fraction=0.3, avalanche_merge_gap=2,
               fmin=0.01, fmax=0.2)


def test_analyze_equals_all_with_default_options(run_prefix, analyze_cli, tmp_path):
    cli = cli_summary(analyze_cli, "all", run_prefix, out=tmp_path)
    module = sandpile.analyze(run_prefix)
    assert count_numbers(cli) > 150  # the comparison covers the whole summary
    for key in ("spectrum", "switching", "avalanches", "conditional"):
        assert cli[key] is not None, key
    assert cli["switching"]["D_mle"] is not None and cli["switching"]["D_mle_ks_p_value"]
    assert_same(module, cli)
    assert set(module) == set(cli)
    print("alpha", module["spectrum"]["x_top"]["alpha"], "D_mle", module["switching"]["D_mle"])


def test_analyze_equals_all_with_options_changed(run_prefix, analyze_cli, tmp_path):
    cli = cli_summary(analyze_cli, "all", run_prefix, *CHANGED_CLI, out=tmp_path)
    module = sandpile.analyze(run_prefix, **CHANGED)
    assert_same(module, cli)
    # the options did change the result (so the comparison above checks their mapping)
    default = sandpile.analyze(run_prefix)
    assert module["spectrum"]["x_top"]["alpha"] != default["spectrum"]["x_top"]["alpha"]
    assert module["inputs"]["skipped_samples"]["top"] == 100


def test_analyze_of_hdf5_series_equals_all(run_prefix, analyze_cli, tmp_path):
    prefix = str(tmp_path / "run_h5")
    for kind in ("top", "energy"):
        sandpile.write_series(f"{prefix}.{kind}.h5", sandpile.read_series(f"{run_prefix}.{kind}.txt"))
    cli = cli_summary(analyze_cli, "all", prefix, out=tmp_path / "out")
    assert cli["inputs"]["top"].endswith(".top.h5")
    assert_same(sandpile.analyze(prefix), cli)
    # the same doubles as the text files: the same analysis apart from the file names
    text = sandpile.analyze(run_prefix)
    assert_same(cli["spectrum"], text["spectrum"])
    assert_same(cli["switching"], text["switching"])


def test_analyze_of_a_reference_dem_run_equals_all(dem_run, analyze_cli, tmp_path):
    options = ["--segments", "4", "--median-width", "5", "--bootstrap", "50"]
    cli = cli_summary(analyze_cli, "all", dem_run, *options, out=tmp_path)
    assert cli["parameters"]["engine"] == "sandpile-dem"
    assert_same(sandpile.analyze(dem_run, segments=4, median_width=5, bootstrap=50), cli)
    # explicit files (HDF5, which the DEM writes too) instead of the prefix
    cli = cli_summary(analyze_cli, "all", "--top", dem_run + ".top.h5", "--energy",
                      dem_run + ".energy.h5", *options, out=tmp_path / "h5")
    assert_same(sandpile.analyze(top=dem_run + ".top.h5", energy=dem_run + ".energy.h5",
                                 segments=4, median_width=5, bootstrap=50), cli)


@pytest.mark.parametrize("column", ["x_top", "y_top"])
def test_spectrum_equals_the_spectrum_command(run_prefix, analyze_cli, tmp_path, column):
    top = run_prefix + ".top.txt"
    cli = cli_summary(analyze_cli, "spectrum", top, "--column", column, "--lorentzian",
                      "--segments", "6", out=tmp_path)
    module = sandpile.spectrum(top, column, lorentzian=True, segments=6)
    assert_same(module, cli["spectrum"][column])
    assert module["lorentzian"] is not None and module["T"] == 2
    # the arrays are analysis.h5's
    with h5py.File(tmp_path / "analysis.h5", "r") as h5:
        g = h5["spectrum"][column]
        # every array of the dict is analysis.h5's dataset of the same name, parts too
        arrays = [key for key, value in module.items() if isinstance(value, np.ndarray)]
        assert {"frequency", "power", "segment_power", "segment_alpha", "fit_frequency",
                "fit_power"} <= set(arrays)
        for key in arrays:
            np.testing.assert_array_equal(module[key], g[key][()], err_msg=key)
        parts = [p for p in ("log_binned", "long_times", "short_times", "lorentzian")
                 if module[p] is not None]
        assert "log_binned" in parts and "lorentzian" in parts and len(parts) >= 3
        for part in parts:
            assert set(g[part].attrs) == {k for k, v in module[part].items()
                                          if not isinstance(v, np.ndarray)}, part
            for key, value in module[part].items():
                if isinstance(value, np.ndarray):
                    np.testing.assert_array_equal(value, g[part][key][()], err_msg=key)
        np.testing.assert_array_equal(module["log_binned"]["fit_power"],
                                      g["log_binned"]["fit_power"][()])


def test_spectrum_of_a_series_and_of_an_array_is_that_of_the_file(run_prefix):
    top = run_prefix + ".top.txt"
    from_file = sandpile.spectrum(top, segments=5)
    series = sandpile.read_series(top)
    from_series = sandpile.spectrum(series, segments=5)
    from_array = sandpile.spectrum(series["x_top"], dt=1.0, T=2, segments=5)
    for other in (from_series, from_array):
        for key in ("alpha", "alpha_stderr", "alpha_segment_sd", "fit_fmin", "fit_fmax"):
            assert other[key] == from_file[key], key
        np.testing.assert_array_equal(other["power"], from_file["power"])
    # S(f_j) = (1/M) sum_m (1/N) |FFT of segment m|^2 (eqs. Sm and S), by numpy
    M, N = 5, len(series) // 5
    segments = np.asarray(series["x_top"][:M * N]).reshape(M, N)
    reference = np.mean(np.abs(np.fft.rfft(segments, axis=1)) ** 2, axis=0) / N
    np.testing.assert_allclose(from_file["power"], reference, rtol=1e-9,
                               atol=1e-12 * reference.max())
    np.testing.assert_allclose(from_file["frequency"], np.arange(N // 2 + 1) / N, rtol=1e-15)
    # what help(spectrum) states: S = scipy.signal.welch (boxcar, no overlap) / (2 dt), / dt at
    # f = 0 and at the Nyquist frequency; also with hann=True and remove_mean=True
    dt = 0.25
    x = np.asarray(series["x_top"])
    for options, window, detrend in (({}, "boxcar", False), ({"hann": True}, "hann", False),
                                     ({"remove_mean": True}, "boxcar", "constant")):
        ours = sandpile.spectrum(x, dt=dt, segments=M, **options)["power"]
        f, welch = scipy.signal.welch(x[:M * N], fs=1 / dt, window=window, nperseg=N,
                                      noverlap=0, detrend=detrend)
        factor = np.full(welch.size, 2 * dt)
        factor[0] = dt
        if N % 2 == 0:
            factor[-1] = dt
        np.testing.assert_allclose(ours, welch / factor, rtol=1e-9, atol=1e-12 * ours.max(),
                                   err_msg=str(options))
    assert "scipy.signal.welch" in sandpile.spectrum.__doc__
    assert from_file["segment_power"].shape == (M, N // 2 + 1)


def test_switching_equals_the_switching_command(run_prefix, analyze_cli, tmp_path):
    energy, top = run_prefix + ".energy.txt", run_prefix + ".top.txt"
    cli = cli_summary(analyze_cli, "switching", energy, "--top", top, "--median-width", "40",
                      out=tmp_path)
    module = sandpile.switching(energy, top=top, median_width=40)
    assert_same(module, cli["switching"])
    assert_same(module["conditional"], cli["conditional"])
    assert module["D_lsq"] is not None and module["D_mle"] is not None
    with h5py.File(tmp_path / "analysis.h5", "r") as h5:
        g = h5["switching"]
        for key in ("time", "K", "K_filtered", "waiting_times", "waiting_times_unfiltered"):
            np.testing.assert_array_equal(module[key], g[key][()], err_msg=key)
        for key in ("bin_lower", "bin_centre", "density", "count"):
            np.testing.assert_array_equal(module["density"][key], g["density"][key][()])
    # the same statistics from Series objects read in Python
    from_series = sandpile.switching(sandpile.read_series(energy), top=sandpile.read_series(top),
                                     median_width=40)
    assert_same(from_series, cli["switching"])
    # K(t) is the paper's: +1 where K_l < K_r
    e = sandpile.read_series(energy)
    np.testing.assert_array_equal(module["K"], np.where(e["K_l"] < e["K_r"], 1, -1))


def test_avalanches_equal_the_avalanches_command(run_prefix, analyze_cli, tmp_path):
    energy = run_prefix + ".energy.txt"
    cli = cli_summary(analyze_cli, "avalanches", energy, "--avalanche-threshold", "0.08",
                      out=tmp_path, name="avalanches.json")
    module = sandpile.avalanches(energy, avalanche_threshold=0.08)
    assert cli["n_avalanches"] > 50
    assert_same(module, cli)
    table = np.loadtxt(tmp_path / "avalanches.txt", ndmin=2)
    np.testing.assert_array_equal(module["events"]["start"], table[:, 0])
    np.testing.assert_array_equal(module["events"]["end"], table[:, 1])
    np.testing.assert_array_equal(module["events"]["peak"], table[:, 3])
    np.testing.assert_array_equal(module["lifetimes"], table[:, 2])


def test_summary_is_the_same_whatever_the_working_directory(run_prefix, tmp_path, monkeypatch):
    here = sandpile.analyze(run_prefix)
    monkeypatch.chdir(os.path.dirname(run_prefix))
    there = sandpile.analyze(os.path.basename(run_prefix))
    assert there["inputs"]["top"] == os.path.basename(run_prefix) + ".top.txt"
    assert_same(there["spectrum"], here["spectrum"])


def test_the_options_are_the_command_lines(analyze_cli):
    """Every analysis option of `sandpile-analyze all --help` is a keyword of the module (with _
    for -), listed in its help, and no other."""
    _, text, _ = run_cli(analyze_cli, "all", "--help")
    cli = {name[2:] for name in re.findall(r"--[A-Za-z][A-Za-z-]*", text)}
    cli -= {"top", "energy", "column", "out", "no-plots"}  # files, outputs: arguments of their own
    # listed in Python's spelling: segment_samples=N, hann=True
    listed = re.findall(r"^ +([A-Za-z][A-Za-z_]*)=", sandpile.ANALYSIS_OPTIONS, flags=re.M)
    assert {name.replace("-", "_") for name in cli} == set(listed)
    assert "--" not in sandpile.ANALYSIS_OPTIONS.split("\nInput:", 1)[1]  # (the intro says both)
    assert "segments=M " in sandpile.analyze.__doc__ and "hann=True " in sandpile.spectrum.__doc__
    for name in sorted(cli):
        keyword = name.replace("-", "_")
        # accepted (a value of the wrong type is refused by name, not as unknown)
        with pytest.raises(TypeError, match=f"^{keyword} wants"):
            sandpile.analyze("no-such-run", **{keyword: object()})
    with pytest.raises(TypeError, match="unknown option 'no_such_option'"):
        sandpile.analyze("no-such-run", no_such_option=1)
