"""Series through numpy: text and HDF5 files written by the module read back bit for bit
(awkward doubles, parameters, column order), files written without the module read by it and
the module's HDF5 read by h5py, and the columns of a Series are views of its storage."""

import h5py
import numpy as np
import pytest

import sandpile
from conftest import write_text_series

# Doubles whose text form is easy to get wrong: rounding (0.1 + 0.2), the extremes, subnormals,
# negative zero, integers beyond 2^53.
AWKWARD = np.array([0.1 + 0.2, 1e-300, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                    -0.0, 2.0**53 + 2, -123456.789e-7, 1 / 3, np.pi])


def columns(rows=50, seed=1):
    rng = np.random.default_rng(seed)
    t = np.arange(rows) * 0.1
    x = rng.standard_normal(rows) * 10.0 ** rng.integers(-200, 200, rows)
    x[:AWKWARD.size] = AWKWARD
    return {"time": t, "x_top": x, "y_top": rng.random(rows), "n_pile": np.arange(rows) % 7}


def same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))


@pytest.mark.parametrize("extension", [".txt", ".h5", ".hdf5"])
def test_round_trip_is_bit_for_bit(tmp_path, extension):
    path = tmp_path / ("run.top" + extension)
    data = columns()
    parameters = {"engine": "test", "T": 2, "H": 20.5, "dt": 0.001, "note": "a b: c"}
    sandpile.write_series(path, data, parameters)
    s = sandpile.read_series(path)
    assert s.names == list(data)
    assert len(s) == s.rows == 50
    assert s.source == str(path)
    for name, values in data.items():
        assert same_bits(s[name], values), name
        assert s[name].dtype == np.float64
    assert s.parameters == {"engine": "test", "T": "2", "H": "20.5", "dt": "0.001",
                            "note": "a b: c"}
    assert list(s.parameters) == list(parameters)
    # and again through the Series object itself
    again = tmp_path / ("again" + extension)
    sandpile.write_series(again, s)
    t = sandpile.read_series(again)
    assert t.names == s.names and t.parameters == s.parameters
    assert all(same_bits(t[n], s[n]) for n in s.names)


def test_text_written_without_the_module_is_read(tmp_path):
    path = tmp_path / "plain.energy.txt"
    rng = np.random.default_rng(3)
    t, kl, kr = np.arange(20) * 0.1, rng.random(20), rng.random(20)
    write_text_series(path, {"T": 5, "engine": "by hand"}, ["time", "K_l", "K_r"], [t, kl, kr])
    s = sandpile.read_series(str(path))
    assert s.parameters == {"T": "5", "engine": "by hand"}
    assert "K_l" in s and "x_top" not in s
    assert same_bits(s["time"], t) and same_bits(s["K_l"], kl) and same_bits(s["K_r"], kr)


def test_hdf5_written_by_the_module_is_read_by_h5py(tmp_path):
    path = tmp_path / "run.top.h5"
    data = columns(rows=30)
    sandpile.write_series(path, data, {"T": 2, "engine": "test"})
    with h5py.File(path, "r") as h5:
        assert list(h5.attrs["columns"]) == list(data) or \
            h5.attrs["columns"].split() == list(data)
        for name, values in data.items():
            assert same_bits(h5[name][()], values), name
        assert h5.attrs["T"] in ("2", b"2")


def test_columns_are_views_of_the_series(tmp_path):
    path = tmp_path / "run.top.txt"
    sandpile.write_series(path, columns())
    s = sandpile.read_series(path)
    x = s["x_top"]
    assert np.shares_memory(x, s.columns["x_top"]) and np.shares_memory(x, s["x_top"])
    x[3] = 42.0
    assert s["x_top"][3] == 42.0
    del s  # the array keeps the series' storage alive
    assert x[3] == 42.0 and x.size == 50


def test_series_from_python_values(tmp_path):
    s = sandpile.Series({"time": [0, 1, 2], "x_top": np.array([1, 2, 3], dtype=np.int32)},
                        {"T": 2})
    assert s["x_top"].dtype == np.float64 and list(s["x_top"]) == [1.0, 2.0, 3.0]
    assert s.source == ""
    s.parameters = {"T": 3.5, "H": "20"}
    path = tmp_path / "made.txt"
    sandpile.write_series(path, s, {"T": 0.1})  # parameters given replace the Series' own
    assert sandpile.read_series(path).parameters == {"T": "0.1"}
    assert s.parameters == {"T": "3.5", "H": "20"}
    with pytest.raises(ValueError, match="column 'x_top' has 2 values, column 'time' 3"):
        sandpile.Series({"time": [0, 1, 2], "x_top": [1, 2]})
    with pytest.raises(ValueError, match="2 dimensions"):
        sandpile.Series({"time": np.zeros((2, 2))})
    with pytest.raises(TypeError):
        sandpile.Series({"time": [0, 1]}, {"flag": True})


def test_series_is_a_table_of_rows_by_columns(tmp_path):
    """As pandas' DataFrame: len() counts rows, iteration gives the column names, and numpy
    makes a rows x columns array of it."""
    path = tmp_path / "run.top.txt"
    data = columns()
    sandpile.write_series(path, data)
    s = sandpile.read_series(path)
    assert len(s) == 50 and list(s) == list(data) == s.names
    assert "x_top" in s and "nothing" not in s
    table = np.asarray(s)
    assert table.shape == (50, len(data)) and table.dtype == np.float64
    for k, name in enumerate(s):
        np.testing.assert_array_equal(table[:, k], data[name], err_msg=name)
    assert not np.shares_memory(table, s["x_top"])  # a copy: the columns are apart in memory
    assert np.asarray(s, dtype=np.float32).dtype == np.float32
    assert dict(zip(s, np.array(s).T))["time"].tolist() == list(data["time"])
    empty = sandpile.Series({})
    assert len(empty) == 0 and list(empty) == [] and np.asarray(empty).shape == (0, 0)
