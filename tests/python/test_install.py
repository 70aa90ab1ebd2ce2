"""`cmake --install` puts the package where README says, and it imports from there alone."""

import os
import subprocess
import sys

import pytest

from conftest import PAPER_CONFIG


def test_installed_package_imports_and_runs(tmp_path):
    build = os.environ.get("AUVPLAN_BUILD_DIR")
    where = os.environ.get("AUVPLAN_PYTHON_INSTALL_DIR")
    if not build or not where:
        pytest.skip("run by ctest, which names the build and the install folder")
    prefix = tmp_path / "prefix"
    subprocess.run([os.environ.get("CMAKE_COMMAND", "cmake"), "--install", build, "--prefix",
                    str(prefix)], check=True, capture_output=True)
    site = prefix / where
    assert (site / "auvplan" / "__init__.py").is_file()
    script = ("import auvplan; env = auvplan.AuvEnv(%r); obs, _ = env.reset(seed=1); "
              "print(auvplan.__file__, obs.shape)" % str(PAPER_CONFIG))
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env,
                          cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith(str(site / "auvplan" / "__init__.py"))
    assert "(13,)" in done.stdout
