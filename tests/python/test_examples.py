"""The examples in examples/python run and say what they should."""

import os
import re
import subprocess
import sys

from conftest import PAPER_SCENARIO, SOURCE

EXAMPLES = SOURCE / "examples" / "python"


def run(script, *args):
    done = subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)],
                          capture_output=True, text=True, cwd=SOURCE, env=os.environ, timeout=600)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_evaluate_policy_agrees_with_evaluate():
    out = run("evaluate_policy.py", "--episodes", 3, "--scenario", PAPER_SCENARIO)
    # The shipped policy reaches the target on all 20 of evaluate's episodes
    # (data/paper_policy_metrics.json), so on these 3 as well.
    assert "success 1.00 over 3 episodes; auvplan.evaluate: 1.00" in out
    assert out.count("reached_target") == 3


def test_td3_trains_a_short_run():
    out = run("train_td3_torch.py", "--max-steps", 1500, "--warmup", 500, "--eval-episodes", 1)
    assert re.search(r"^episode +0 ", out, re.M)
    m = re.search(r"evaluation: success [01]\.\d\d .* (\d+) env steps, (\d+) gradient steps", out)
    assert m, out
    assert int(m.group(1)) == 1500 and int(m.group(2)) == 1001
