"""Shared paths and helpers of the Python module's tests (run by ctest, label python)."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("AUVPLAN_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
PAPER_CONFIG = SOURCE / "configs" / "paper.yaml"
PAPER_SCENARIO = SOURCE / "configs" / "scenarios" / "paper_sim.yaml"
GENERAL_CONFIG = SOURCE / "configs" / "general.yaml"
PAPER_POLICY = SOURCE / "data" / "paper_policy.auvpol"


def config_with(tmp_path, base, old, new, name="config.yaml"):
    """A copy of config `base` (resolved by the env) with one line changed, e.g. the step
    limit, written to tmp_path. The scenario must then be given explicitly."""
    import auvplan

    text = auvplan.AuvEnv(base)._env.config_text
    assert old in text, f"{old!r} not in the resolved config"
    path = tmp_path / name
    path.write_text(text.replace(old, new, 1).replace("scenario: ", "# scenario: ", 1))
    return path


@pytest.fixture
def cli():
    """Runs the auvplan CLI (skipped when the build has none)."""
    exe = os.environ.get("AUVPLAN_CLI")
    if not exe:
        pytest.skip("AUVPLAN_CLI is not set (the build has no CLI)")

    def run(*args):
        done = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        return done.stdout

    return run
