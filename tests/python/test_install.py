"""cmake --install puts the package where an interpreter given only the prefix imports it: the
installed module, run in a fresh interpreter with nothing of the build tree on its paths,
gives the build tree's numbers, and it refers to no library of the build tree."""

import json
import os
import shutil
import subprocess
import sys

import sandpile
from conftest import assert_same, program, run_cli, synthetic_run


def test_installed_module_runs_from_the_prefix_alone(tmp_path):
    build = os.environ["SANDPILE_BUILD_DIR"]
    prefix = tmp_path / "prefix"
    status, out, err = run_cli(program("SANDPILE_CMAKE"), "--install", build, "--prefix", prefix,
                               "--component", "python")
    assert status == 0, out + err
    site = prefix / os.environ["SANDPILE_PYTHON_INSTALL_DIR"]
    installed = sorted(p.name for p in (site / "sandpile").iterdir())
    assert "__init__.py" in installed and any(n.startswith("_core.") for n in installed)
    assert {"__init__.pyi", "py.typed"} <= set(installed)  # the type stubs (PEP 561)

    run = synthetic_run(str(tmp_path / "run"), seed=5, top_rows=3000)
    code = ("import json, sys, sandpile; "
            "print(json.dumps({'file': sandpile.__file__, 'path': sys.path, "
            f"'summary': sandpile.analyze({run!r}, bootstrap=30)}}))")
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    env["PYTHONPATH"] = str(site)
    p = subprocess.run([sys.executable, "-s", "-c", code], cwd=tmp_path, env=env,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    result = json.loads(p.stdout)
    assert result["file"] == str(site / "sandpile" / "__init__.py")
    build_tree_package = os.path.join(build, "python")
    assert build_tree_package not in result["path"], result["path"]
    assert_same(result["summary"], sandpile.analyze(run, bootstrap=30))

    readelf = shutil.which("readelf")
    if readelf:
        core = next((site / "sandpile").glob("_core.*"))
        _, dynamic, _ = run_cli(readelf, "-d", core)
        assert build not in dynamic and "PATH" not in dynamic, dynamic
