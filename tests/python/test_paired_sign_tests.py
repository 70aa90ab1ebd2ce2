"""scripts/paired_sign_tests.py: the sign tests of docs/perception/in_the_loop, with p-values
computed by hand and the committed table recomputed from the committed evaluations."""

import importlib.util
import subprocess
import sys

from conftest import SOURCE

SCRIPT = SOURCE / "scripts" / "paired_sign_tests.py"


def load():
    spec = importlib.util.spec_from_file_location("paired_sign_tests", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_sign_test_p_values_by_hand():
    p = load().sign_test_p
    assert p(0, 20) == 2 / 2 ** 20  # 1.9e-6: every difference one way
    # 6 of 20: 2 (C(20,0) + ... + C(20,6)) / 2^20 = 2 x 60460 / 1048576
    assert abs(p(6, 20) - 2 * 60460 / 1048576) < 1e-15
    assert p(10, 20) == 1.0  # capped: the two tails overlap
    assert p(14, 20) == p(6, 20)  # symmetric


def test_the_committed_table_follows_from_the_committed_evaluations():
    folder = SOURCE / "docs" / "perception" / "in_the_loop"
    args = []
    for name in ("paper", "general"):
        args += [name, str(folder / f"{name}_geometric.json"), str(folder / f"{name}_rendered.json")]
    done = subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout == (folder / "signtests.md").read_text()
