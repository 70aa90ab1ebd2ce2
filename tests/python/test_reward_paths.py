"""scripts/reward_paths.py: the detour prices that configs/experiments/reward_terms_pool.yaml
rests on (issue 11, point 2), recomputed so that a change to the reward, the pilot or the
scenario that moves them shows up."""

import csv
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


def test_the_avoidance_term_is_not_paid_in_contact_and_falls_before_it(tmp_path):
    # Why (18) cannot keep the vehicle clear on its own (docs/results/reward_terms_pool_unshaped):
    # the stereo pairs see an obstacle only while it is ahead in both cameras' view, so a pass
    # that grazes the column is charged most at 0.2-0.3 m of clearance, much less from 0.16 m
    # and nothing from 0.05 m on or in contact; on the line through the column the charge is 0
    # once the rig is inside it.
    profile = tmp_path / "profile.csv"
    rows("--scenario", "configs/scenarios/pool_single.yaml", "--via", "4.8,2.0,-1.2",
         "--offsets", "0.45", "--profile", str(profile))
    steps = {}
    with open(profile, newline="") as f:
        for r in csv.DictReader(f):
            steps.setdefault(r["path"], []).append(
                (float(r["clearance_m"]), float(r["avoid_deg"]), int(r["contact"])))
    for side in ("left", "right"):
        graze = steps[f"{side} of it, 0.45 m off"]
        assert sum(contact for _, _, contact in graze) > 10
        peak = max(a for c, a, _ in graze if 0.18 < c < 0.35)
        assert peak > 40
        assert max(a for c, a, _ in graze if 0.06 < c < 0.16) < 0.5 * peak
        assert all(a == 0.0 for c, a, contact in graze if contact or c < 0.05)
    through = steps["through the obstacle"]
    inside = [a for c, a, contact in through if contact and c < -0.34]
    assert inside and max(inside) == 0.0


def test_holding_the_avoidance_term_does_not_separate_passes_near_the_axis():
    # A hold, max((18) now, e^(-dt/h) x the last held value), charges the contact steps too, but
    # the passes within 0.3 m of the column's axis still cost the same within 10% under every
    # hold tried, and the straight line never the most: no gradient leads off it.
    done = subprocess.run([sys.executable, str(SOURCE / "scripts" / "reward_paths.py"),
                           "--scenario", "configs/scenarios/pool_single.yaml", "--via",
                           "4.8,2.0,-1.2", "--offsets", "0.1,0.2,0.3,0.6", "--hold", "1,2,4"],
                          capture_output=True, text=True, cwd=SOURCE, env=os.environ, timeout=600)
    assert done.returncode == 0, done.stderr
    held = {}
    for line in done.stdout.split("\n\n", 1)[1].splitlines()[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        held[cells[0]] = [float(v) for v in cells[1:]]
    near = [held["through the obstacle"]] + [held[f"{side} of it, {off} m off"]
                                             for side in ("left", "right") for off in (0.1, 0.2, 0.3)]
    for column in range(1, 4):
        values = [row[column] for row in near]
        assert max(values) < 1.1 * min(values)
        assert held["through the obstacle"][column] < max(values)
        # A clear pass (0.6 m off) is still cheaper: the hold keeps the approach's price.
        assert held["left of it, 0.6 m off"][column] < 0.8 * min(values)
