"""pip installs the module from the source tree without the network (pyproject.toml, setup.py):
`pip install --no-build-isolation --no-index .` into a virtual environment that sees Debian's
packages (numpy, setuptools), then a fresh interpreter of that environment, with nothing of the
build tree on its paths, imports sandpile from the environment, reads a series file and finds
the peak of a sinusoid's spectrum, and pip knows the distribution sandpile-top (its version the
CMake project's, its files those pip uninstalls).

The wheel is built as a user's is, by setup.py's CMake-driven build_ext run by pip: a CMake
tree of its own (configured for the module alone: no LAMMPS, no tests) compiles the libraries
the module links and the module, two jobs (about two minutes on two busy cores)."""

import glob
import json
import os
import re
import subprocess
import sys

import numpy as np
from conftest import write_text_series

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def run(args, **kwargs):
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True, **kwargs)
    assert p.returncode == 0, f"{args}: exit {p.returncode}\n{p.stdout}\n{p.stderr}"
    return p.stdout


def project_version():
    with open(os.path.join(SOURCE, "CMakeLists.txt"), encoding="utf-8") as f:
        return re.search(r"project\(sandpile VERSION ([0-9.]+)", f.read()).group(1)


def test_pip_install_offline_gives_an_importable_module_with_metadata(tmp_path):
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    env.update(PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_CACHE_DIR="1",
               SANDPILE_BUILD_BASE=str(tmp_path / "setuptools"), CMAKE_BUILD_PARALLEL_LEVEL="2")
    env.pop("SANDPILE_CMAKE_BUILD_DIR", None)
    venv = tmp_path / "venv"
    run([sys.executable, "-m", "venv", "--system-site-packages", venv], env=env)
    python = venv / "bin" / "python"
    run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", SOURCE],
        env=env, cwd=tmp_path)

    # the module came from a CMake tree of the build's own, configured for the module alone
    caches = glob.glob(str(tmp_path / "setuptools" / "temp*" / "cmake" / "CMakeCache.txt"))
    assert len(caches) == 1, caches
    with open(caches[0], encoding="utf-8") as f:
        cache = f.read()
    assert re.search(r"^SANDPILE_WITH_LAMMPS:BOOL=OFF$", cache, re.M)
    assert re.search(r"^SANDPILE_BUILD_TESTS:BOOL=OFF$", cache, re.M)

    show = run([python, "-m", "pip", "show", "--files", "sandpile-top"], env=env, cwd=tmp_path)
    assert re.search(r"^Name: sandpile-top$", show, re.M), show
    assert re.search(rf"^Version: {re.escape(project_version())}$", show, re.M), show
    assert re.search(r"^Requires: numpy$", show, re.M), show
    assert re.search(r"^License: none granted", show, re.M), show
    assert re.search(r"^\s+sandpile/_core\.\S+\.so$", show, re.M), show
    assert re.search(r"^\s+sandpile/__init__\.pyi$", show, re.M), show

    # a series file written without the module: a sinusoid of 16 periods in 1024 samples, 4 in
    # each of the spectrum's 4 segments
    n, dt, periods = 1024, 0.5, 16
    t = np.arange(n) * dt
    x = np.sin(2 * np.pi * periods * np.arange(n) / n)
    series = tmp_path / "wave.top.txt"
    write_text_series(series, {"engine": "synthetic"}, ["time", "x_top"], [t, x])
    code = f"""
import importlib.metadata, json, sys
import numpy as np
import sandpile
s = sandpile.read_series({str(series)!r})
r = sandpile.spectrum(s["x_top"], dt={dt}, segments=4)
print(json.dumps({{"file": sandpile.__file__, "path": sys.path,
                   "version": importlib.metadata.version("sandpile-top"),
                   "module_version": sandpile.__version__, "rows": len(s),
                   "x": s["x_top"].tolist(), "f_peak": float(r["frequency"][np.argmax(r["power"])])}}))
"""
    result = json.loads(run([python, "-s", "-c", code], env=env, cwd=tmp_path))
    site = run([python, "-c", "import sysconfig; print(sysconfig.get_path('platlib'))"],
               env=env).strip()
    assert result["file"] == os.path.join(site, "sandpile", "__init__.py"), result["file"]
    assert os.path.join(os.environ["SANDPILE_BUILD_DIR"], "python") not in result["path"]
    assert result["version"] == project_version() == result["module_version"]
    assert result["rows"] == n
    np.testing.assert_array_equal(result["x"], x)
    assert result["f_peak"] == periods / (n * dt)

    run([python, "-m", "pip", "uninstall", "-y", "sandpile-top"], env=env, cwd=tmp_path)
    gone = subprocess.run([python, "-s", "-c", "import sandpile"], env=env, cwd=tmp_path,
                          capture_output=True, text=True)
    assert gone.returncode != 0 and "No module named 'sandpile'" in gone.stderr, gone.stderr
