#!/usr/bin/python3
"""Paired two-sided sign tests between two evaluations of the same episodes.

Two `auvplan evaluate` runs of one policy with the same --seed and --episodes see the same
episodes (channels, surveys), so their per-episode metrics pair up. For each metric this prints
the mean of (second - first) and the two-sided sign test over the nonzero differences:
p = min(1, 2 P(X <= min(k, n - k))), X ~ Binomial(n, 1/2). Used for docs/perception/in_the_loop
(rendered against geometric cameras):

  /usr/bin/python3 scripts/paired_sign_tests.py paper GEO/metrics.json REN/metrics.json \\
      [general GEO2/metrics.json REN2/metrics.json ...]
"""

import json
import math
import sys

METRICS = ("path_length_m", "min_clearance_m", "steps")


def sign_test_p(positive, n):
    k = min(positive, n - positive)
    return min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n)


def episodes(path):
    return json.load(open(path))["episodes"]


def main(argv):
    if len(argv) % 3 != 0 or not argv:
        sys.exit("usage: paired_sign_tests.py NAME FIRST.json SECOND.json [NAME FIRST SECOND ...]")
    for name, first, second in zip(argv[0::3], argv[1::3], argv[2::3]):
        a, b = episodes(first), episodes(second)
        if len(a) != len(b):
            sys.exit(f"{name}: {len(a)} episodes against {len(b)}; expected the same episodes")
        for key in METRICS:
            d = [y[key] - x[key] for x, y in zip(a, b)]
            nonzero = [v for v in d if v != 0]
            positive = sum(v > 0 for v in nonzero)
            print(f"{name} {key}: rendered - geometric mean {sum(d) / len(d):+.3f}, {positive} of"
                  f" {len(nonzero)} nonzero differences positive, two-sided sign test"
                  f" p = {sign_test_p(positive, len(nonzero)):.2g}")


if __name__ == "__main__":
    main(sys.argv[1:])
