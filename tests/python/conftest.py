"""Shared fixtures of the Python module's tests: the command-line programs of the same build
(SANDPILE_ANALYZE, SANDPILE_DEM, set by ctest), synthetic runs written as plain text, a short
run of the reference DEM with a dump, and the comparison of nested summaries to 1e-12."""

import json
import math
import os
import subprocess

import numpy as np
import pytest

TOLERANCE = 1e-12


def program(variable):
    path = os.environ.get(variable)
    if not path or not os.path.exists(path):
        pytest.fail(f"{variable} is not set to a built program (the tests run through ctest)")
    return path


@pytest.fixture(scope="session")
def analyze_cli():
    return program("SANDPILE_ANALYZE")


@pytest.fixture(scope="session")
def dem_cli():
    return program("SANDPILE_DEM")


def run_cli(*args):
    """Runs a program; returns (exit status, stdout, stderr)."""
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def cli_error(analyze, command, *args):
    """The message sandpile-analyze prints for bad input: what follows
    'sandpile-analyze COMMAND: error: ' (exit status 1)."""
    status, _, err = run_cli(analyze, command, *args)
    assert status == 1, f"sandpile-analyze {command} exited {status}: {err}"
    head = f"sandpile-analyze {command}: error: "
    assert err.startswith(head), err
    return err[len(head):].rstrip("\n")


def cli_usage_error(analyze, command, *args):
    """The message sandpile-analyze prints for a bad option: what follows
    'sandpile-analyze COMMAND: ' on the first line (exit status 2)."""
    status, _, err = run_cli(analyze, command, *args)
    assert status == 2, f"sandpile-analyze {command} exited {status}: {err}"
    head = f"sandpile-analyze {command}: "
    assert err.startswith(head), err
    return err[len(head):].splitlines()[0]


def cli_summary(analyze, command, *args, out, name="summary.json"):
    status, _, err = run_cli(analyze, command, *args, "--out", out, "--no-plots")
    assert status == 0, f"sandpile-analyze {command} failed: {err}"
    with open(os.path.join(out, name)) as f:
        return json.load(f)


def assert_same(module, cli, where="summary"):
    """Every key of the command line's dict is in the module's with the same value: numbers to
    1e-12 (relative, absolute below 1), everything else exactly."""
    if isinstance(cli, dict):
        assert isinstance(module, dict), f"{where}: {module!r} is not a dict"
        missing = set(cli) - set(module)
        assert not missing, f"{where}: the module has no {sorted(missing)}"
        for key, value in cli.items():
            assert_same(module[key], value, f"{where}[{key!r}]")
    elif isinstance(cli, list):
        assert isinstance(module, list) and len(module) == len(cli), f"{where}: {module!r}"
        for i, (a, b) in enumerate(zip(module, cli)):
            assert_same(a, b, f"{where}[{i}]")
    elif isinstance(cli, bool) or cli is None or isinstance(cli, str):
        assert module == cli and type(module) is type(cli), f"{where}: {module!r} != {cli!r}"
    else:
        assert isinstance(module, (int, float)) and not isinstance(module, bool), where
        assert math.isfinite(module), f"{where}: {module!r}"
        assert abs(module - cli) <= TOLERANCE * max(1.0, abs(cli)), \
            f"{where}: module {module!r}, sandpile-analyze {cli!r}"


def count_numbers(d):
    if isinstance(d, dict):
        return sum(count_numbers(v) for v in d.values())
    if isinstance(d, list):
        return sum(count_numbers(v) for v in d)
    return int(isinstance(d, (int, float)) and not isinstance(d, bool))


def write_text_series(path, parameters, names, columns):
    """A series file written without the module: '# key: value' lines, the column line, rows."""
    with open(path, "w") as f:
        for k, v in parameters.items():
            f.write(f"# {k}: {v}\n")
        f.write("# " + " ".join(names) + "\n")
        for row in zip(*columns):
            f.write(" ".join(repr(float(v)) for v in row) + "\n")


def synthetic_run(prefix, seed, top_rows=6000, T=2, H=20):
    """A run's two series with every statistic defined: x_top a random walk plus noise (every
    time unit); K_l, K_r (every 0.1) a kinetic energy of bursts shared between two slopes by a
    telegraph process with heavy-tailed dwell times (well above the 60-unit median filter)."""
    rng = np.random.default_rng(seed)
    t = np.arange(top_rows, dtype=float)
    x_top = np.cumsum(rng.standard_normal(top_rows)) * 0.2 + 0.5 * rng.standard_normal(top_rows)
    y_top = 30 + 0.1 * rng.standard_normal(top_rows)
    n_pile = np.round(900 + 5 * rng.standard_normal(top_rows))
    write_text_series(f"{prefix}.top.txt", {"engine": "synthetic", "T": T, "H": H},
                      ["time", "x_top", "y_top", "n_pile"], [t, x_top, y_top, n_pile])
    n = top_rows * 10
    te = np.arange(n) * 0.1
    state = np.empty(n)
    i, s = 0, 1.0
    while i < n:
        dwell = int(10 * 70 * (1 + rng.pareto(1.3)))
        state[i:i + dwell] = s
        i, s = i + dwell, -s
    energy = 0.002 * (1 + rng.random(n))
    start = 0
    while True:
        start += int(10 * rng.uniform(5, 40))
        if start >= n:
            break
        k = np.arange(start, min(n, start + 200))
        energy[k] += rng.uniform(0.1, 0.5) * np.exp(-(k - start) / 30.0)
    share = 0.5 + 0.3 * state + 0.1 * rng.standard_normal(n)
    K_l, K_r = energy * (1 - share), energy * share
    write_text_series(f"{prefix}.energy.txt", {"engine": "synthetic", "T": T, "H": H},
                      ["time", "K_l", "K_r"], [te, np.abs(K_l), np.abs(K_r)])
    return prefix


@pytest.fixture(scope="session")
def run_prefix(tmp_path_factory):
    return synthetic_run(str(tmp_path_factory.mktemp("synthetic") / "run"), seed=11)


@pytest.fixture(scope="session")
def dem_run(tmp_path_factory, dem_cli):
    """A short run of the reference DEM from the empty floor: series (text and HDF5) and a
    dump every 5 time units."""
    prefix = str(tmp_path_factory.mktemp("dem") / "dem")
    status, _, err = run_cli(dem_cli, "--quiet", "--floor-discs", 40, "-T", 2, "-H", 10,
                             "--duration", 400, "--seed", 3, "--dump", prefix + ".dump",
                             "--dump-interval", 5, "-o", prefix)
    assert status == 0, err
    return prefix
