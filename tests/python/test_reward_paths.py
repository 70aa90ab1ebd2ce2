"""scripts/reward_paths.py: the detour prices that configs/experiments/reward_terms_pool.yaml
rests on (issue 11, point 2), recomputed so that a change to the reward, the pilot or the
scenario that moves them shows up."""

import os
import re
import subprocess
import sys

from conftest import SOURCE


def rows(*args):
    done = subprocess.run([sys.executable, str(SOURCE / "scripts" / "reward_paths.py"), *args],
                          capture_output=True, text=True, cwd=SOURCE, env=os.environ, timeout=600)
    assert done.returncode == 0, done.stderr
    table = {}
    for line in done.stdout.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) == 14 and re.match(r"[-\d.]", cells[1]):
            table[cells[0]] = cells
    return table


def test_the_paper_k2_on_degrees_pays_for_a_detour_in_the_pool_and_radians_cannot():
    t = rows("--scenario", "configs/scenarios/pool_single.yaml", "--via", "4.8,2.0,-1.2",
             "--offsets", "0.6,1.2")
    through = t["through the obstacle"]
    assert int(through[3]) > 0  # the straight line does drive through the column
    for side in ("left", "right"):
        detour = t[f"{side} of it, 1.2 m off"]
        assert int(detour[3]) == 0 and float(detour[4]) > 0.4
        # Break-even K2 on degrees, undiscounted and discounted: about the paper's 0.01, so
        # the paper's weight on degrees can pay for a 0.5 m pass and on radians (57 times
        # less) cannot.
        for k2 in (float(detour[9]), float(detour[10])):
            assert 0.005 < k2 < 0.03, detour
    # The side towards the buoys keeps the link: (19) can choose between the two detours.
    left, right = t["left of it, 1.2 m off"], t["right of it, 1.2 m off"]
    assert float(left[13]) > float(right[13]) + 0.3
