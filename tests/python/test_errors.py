"""Bad input raises a ValueError (SeriesError, DumpError) carrying the message
sandpile-analyze prints for the same file (file, line, problem); a bad option value raises
ValueError with the command line's message for it; unknown options, options the function does
not use and values of the wrong type raise TypeError; a file that does not exist raises
FileNotFoundError, as open() does."""

import errno

import numpy as np
import pytest

import sandpile
from conftest import cli_error, cli_usage_error, write_text_series


def raised(call, *args, **kwargs):
    with pytest.raises(ValueError) as info:
        call(*args, **kwargs)
    return info.value


def test_ragged_row_names_file_and_line(tmp_path, analyze_cli):
    path = tmp_path / "ragged.top.txt"
    path.write_text("# T: 2\n# time x_top\n0 1\n1 2\n2\n3 4\n")
    error = raised(sandpile.read_series, path)
    assert isinstance(error, sandpile.SeriesError)
    assert str(error).startswith(f"{path}:5:")
    assert str(error) == cli_error(analyze_cli, "spectrum", path)
    assert str(raised(sandpile.spectrum, path)) == str(error)


@pytest.mark.parametrize("content", [
    "",                                             # empty file
    "# T: 2\n# time x_top\n0 1\n1 nan\n",            # not finite
    "# T: 2\n# time x_top\n0 1\n1 1O\n",             # not a number
    "# T: 2\n# time x_top x_top\n0 1 2\n",           # duplicate column
    "# T: 2\n# time x_top\n",                        # no data rows
    "# T: 2\n# time x_top\n0 1\n1 2\n3 3\n4 4\n",    # non-uniform sampling
    "# T: -2\n# time x_top\n0 1\n1 2\n2 3\n",        # feed interval
    "# T: 2\n# time y_top\n0 1\n1 2\n2 3\n",         # no x_top column
])
def test_bad_series_gives_the_command_line_message(tmp_path, analyze_cli, content):
    path = tmp_path / "bad.top.txt"
    path.write_text(content)
    error = raised(sandpile.spectrum, path)
    assert str(path) in str(error)
    assert str(error) == cli_error(analyze_cli, "spectrum", path)


def not_found(call, *args, **kwargs):
    """The FileNotFoundError of a call, as open() raises it: errno ENOENT, the file's name."""
    with pytest.raises(FileNotFoundError) as info:
        call(*args, **kwargs)
    error = info.value
    assert isinstance(error, OSError) and not isinstance(error, ValueError)
    assert error.errno == errno.ENOENT
    return error


def test_missing_files_raise_file_not_found_error(tmp_path, analyze_cli):
    missing = tmp_path / "nothing.top.txt"
    for call in (sandpile.read_series, sandpile.spectrum, sandpile.switching,
                 sandpile.avalanches, sandpile.DumpReader):
        error = not_found(call, missing)
        assert error.filename == str(missing), call
        with pytest.raises(FileNotFoundError) as opened:
            open(missing)
        assert str(error) == str(opened.value), call
    assert not_found(sandpile.read_series, str(tmp_path / "nothing.h5")).filename == \
        str(tmp_path / "nothing.h5")
    # the command line fails on the same file (its message names it)
    assert str(missing) in cli_error(analyze_cli, "spectrum", missing)
    # a run: neither PREFIX.top.txt nor its .h5 / .hdf5
    prefix = tmp_path / "no-run"
    error = not_found(sandpile.analyze, prefix)
    assert error.filename == f"{prefix}.top.txt" and ".top.h5" in str(error)
    write_text_series(f"{prefix}.top.txt", {"T": 2}, ["time", "x_top"],
                      [np.arange(10.0), np.arange(10.0)])
    assert not_found(sandpile.analyze, prefix).filename == f"{prefix}.energy.txt"
    assert not_found(sandpile.analyze, top=f"{prefix}.top.txt",
                     energy=missing).filename == str(missing)
    assert not_found(sandpile.switching, f"{prefix}.top.txt", top=missing).filename == str(missing)
    # writing into a directory that does not exist
    into = tmp_path / "no-dir" / "a.txt"
    assert not_found(sandpile.write_series, into, {"time": [0.0, 1.0]}).filename == str(into)
    # a file that is there is read, or refused for what it holds
    assert len(sandpile.read_series(f"{prefix}.top.txt")) == 10
    with pytest.raises(sandpile.DumpError, match="expected 'ITEM: TIMESTEP'"):
        next(sandpile.DumpReader(f"{prefix}.top.txt"))


def test_missing_and_broken_files(tmp_path, analyze_cli):

    broken = tmp_path / "broken.top.h5"
    broken.write_bytes(b"\x89HDF\r\n\x1a\n" + b"\0" * 40)
    error = raised(sandpile.read_series, broken)
    assert isinstance(error, sandpile.SeriesError) and str(broken) in str(error)
    assert str(error) == cli_error(analyze_cli, "spectrum", broken)



def test_bad_energy_series_in_a_run(tmp_path, analyze_cli):
    prefix = str(tmp_path / "run")
    t = np.arange(100.0)
    write_text_series(prefix + ".top.txt", {"T": 2}, ["time", "x_top"], [t, np.sin(t)])
    with open(prefix + ".energy.txt", "w") as f:
        f.write("# T: 2\n# time K_l\n0 1\n0.1 2\n")
    error = raised(sandpile.analyze, prefix)
    assert "missing column 'K_r'" in str(error) and prefix + ".energy.txt" in str(error)
    assert str(error) == cli_error(analyze_cli, "all", prefix, "--no-plots")
    assert str(raised(sandpile.switching, prefix + ".energy.txt")) == \
        cli_error(analyze_cli, "switching", prefix + ".energy.txt", "--no-plots")


def test_bad_dump_names_file_and_line(tmp_path, analyze_cli):
    path = tmp_path / "bad.dump"
    path.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n"
                    "-1 1\n-1 1\n-1 1\nITEM: ATOMS id type x y vx vy omegaz radius\n"
                    "1 1 0 0 0 0 0 0.5\n2 2 0 1 0 0 0 -0.5\n")
    with pytest.raises(ValueError) as info:
        list(sandpile.DumpReader(path))
    error = info.value
    assert isinstance(error, sandpile.DumpError) and str(error).startswith(f"{path}:11:")
    assert str(error) == cli_error(analyze_cli, "recompute", path, "--prefix", tmp_path / "x")


@pytest.mark.parametrize("keywords, arguments", [
    ({"segments": 0}, ["--segments", "0"]),
    ({"segments": 2.5}, ["--segments", "2.5"]),
    ({"bootstrap": -1}, ["--bootstrap", "-1"]),
    ({"T": -1}, ["--T", "-1"]),
    ({"skip": -3}, ["--skip", "-3"]),
    ({"median_width": -1.5}, ["--median-width", "-1.5"]),
    ({"avalanche_end_fraction": 2}, ["--avalanche-end-fraction", "2"]),
    ({"fmin": float("nan")}, ["--fmin", "nan"]),
])
def test_bad_option_values_give_the_command_line_message(tmp_path, analyze_cli, keywords,
                                                         arguments):
    path = tmp_path / "ok.top.txt"
    t = np.arange(200.0)
    write_text_series(path, {"T": 2}, ["time", "x_top"], [t, np.cos(t / 7)])
    # analyze() takes every option (spectrum() refuses the ones it does not use)
    error = raised(sandpile.analyze, top=path, energy=path, **keywords)
    assert str(error) == cli_usage_error(analyze_cli, "spectrum", path, *arguments)


def test_options_a_function_does_not_use_are_refused(tmp_path):
    """Each would be ignored: a TypeError names it and its group."""
    path = tmp_path / "ok.top.txt"
    t = np.arange(200.0)
    write_text_series(path, {"T": 2}, ["time", "x_top"], [t, np.cos(t / 7)])
    energy = tmp_path / "ok.energy.txt"
    write_text_series(energy, {"T": 2}, ["time", "K_l", "K_r"],
                      [t, 1 + np.cos(t / 7), 1 + np.sin(t / 5)])
    for call, data, keywords, group in (
            (sandpile.spectrum, path, {"median_width": 60}, "switching"),
            (sandpile.spectrum, path, {"bootstrap": 10}, "switching"),
            (sandpile.spectrum, path, {"avalanche_threshold": 0.1}, "avalanche"),
            (sandpile.avalanches, energy, {"hann": True}, "spectrum"),
            (sandpile.avalanches, energy, {"tau_min": 3}, "switching"),
            (sandpile.switching, energy, {"avalanche_merge_gap": 1}, "avalanche")):
        keyword = next(iter(keywords))
        with pytest.raises(TypeError, match=f"{call.__name__}\\(\\) does not use {keyword} "
                                            f"\\(one of the {group} options\\)"):
            call(data, **keywords)
    # the ones they use are taken, and None is an absent option
    assert sandpile.spectrum(path, lorentzian=True, lorentz_fmin=0.01, median_width=None,
                             segments=4)["lorentzian"] is not None
    assert sandpile.avalanches(energy, segments=4, skip=1.0)["inputs"] is not None
    assert sandpile.switching(energy, median_width=3, hann=True, fmin=0.02) is not None


def test_bad_values_and_unknown_options(tmp_path):
    path = tmp_path / "ok.top.txt"
    t = np.arange(200.0)
    write_text_series(path, {"T": 2}, ["time", "x_top"], [t, np.cos(t / 7)])
    with pytest.raises(ValueError, match="200 samples, but 150 segments of 2 samples need 300"):
        sandpile.spectrum(path, segments=150)
    with pytest.raises(TypeError, match="unknown option 'segmnets'"):
        sandpile.spectrum(path, segmnets=4)
    with pytest.raises(TypeError, match="segments wants a number"):
        sandpile.spectrum(path, segments="4")
    with pytest.raises(TypeError, match="hann wants True or False"):
        sandpile.spectrum(path, hann=1)
    with pytest.raises(TypeError, match="dt"):
        sandpile.spectrum(np.zeros(100))
    with pytest.raises(ValueError, match="y has 2 values, x 3"):
        sandpile.measure_pile([0, 1, 2], [0, 1], [0] * 3, [0] * 3, [0] * 3, [0.5] * 3, [1] * 3)
    with pytest.raises(ValueError, match="radius"):
        sandpile.measure_pile([0.0], [0.0], [0.0], [0.0], [0.0], [0.0], [1.0])


def test_classes_and_exceptions_say_what_they_are():
    for thing in (sandpile.Series, sandpile.DumpReader, sandpile.Snapshot,
                  sandpile.PileObservables, sandpile.SeriesError, sandpile.DumpError,
                  sandpile.Hdf5Error):
        doc = thing.__doc__ or ""
        assert len(doc) > 60 and "pybind11" not in doc, thing
    assert "ValueError" in sandpile.SeriesError.__doc__
    assert issubclass(sandpile.SeriesError, ValueError)


def test_a_nan_is_named_as_a_nan():
    t = np.arange(1000) * 0.1
    x = np.sin(t)
    for value, name in ((np.nan, "NaN"), (np.inf, "inf"), (-np.inf, "-inf")):
        bad = x.copy()
        bad[10] = value
        with pytest.raises(ValueError, match=rf"spectrum: the array \[10\] is {name} "):
            sandpile.spectrum(bad, dt=0.1)
        with pytest.raises(ValueError, match=rf"column 'x_top' \[10\] is {name} "):
            sandpile.Series({"time": t, "x_top": bad})
        with pytest.raises(ValueError, match=rf"column 'time' \[10\] is {name} "):
            sandpile.Series({"time": np.where(np.arange(1000) == 10, value, t), "x_top": x})
    assert sandpile.spectrum(x, dt=0.1, segments=4)["alpha"] < 0  # the finite array is taken


@pytest.mark.parametrize("extension", [".txt", ".h5"])
def test_write_series_refuses_what_read_series_refuses(tmp_path, extension):
    """What write_series writes reads back (the same names, values and parameters); what would
    not read back is refused, naming the file and nothing written."""
    t = [0.0, 1.0]
    refused = [
        ({"time": t, "x y": [1.0, 2.0]}, None, "column name 'x y'"),
        ({"time": t, "": [1.0, 2.0]}, None, "column name ''"),
        ({"time": t, "a\nb": [1.0, 2.0]}, None, "column name 'a\nb'"),
        ({"time": t, "a/b": [1.0, 2.0]}, None, "column name 'a/b'"),
        ({"time": [], "x_top": []}, None, "no rows"),
        ({}, None, "no columns"),
    ]
    for k, (data, parameters, message) in enumerate(refused):
        path = tmp_path / f"refused{k}{extension}"
        with pytest.raises(ValueError, match=message):
            sandpile.write_series(path, data, parameters)
        assert not path.exists(), message
    with pytest.raises(ValueError, match="is NaN"):
        sandpile.write_series(tmp_path / f"nan{extension}", {"time": t, "x": [np.nan, 1.0]})
    written = [
        ({"time": t, "#x": [1.0, 2.0]}, {"T": "2"}),
        ({"time": t}, {"note": "a value with spaces"}),
        ({"time": t, "x_top": [-0.0, 5e-324]}, {"T": 2.5}),
    ]
    for k, (data, parameters) in enumerate(written):
        path = tmp_path / f"written{k}{extension}"
        sandpile.write_series(path, data, parameters)
        back = sandpile.read_series(path)
        assert back.names == list(data)
        for name in data:
            np.testing.assert_array_equal(back[name], data[name])
        assert back.parameters == {key: str(v) for key, v in parameters.items()}
