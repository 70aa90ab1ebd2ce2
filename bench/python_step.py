#!/usr/bin/env python3
"""The Python module's costs (issue 16, point 7 and point 3), measured side by side in one
run: the C++ step loop (AuvEnv.rollout, no Python per step) against AuvEnv.step from a
Python loop on the same episodes, and VecAuvEnv's steps/s against one AuvEnv's.

    PYTHONPATH=build/python python3 bench/python_step.py [--config configs/paper.yaml]

Every variant steps zero wrenches through whole 800-step episodes (step_limit), so each
step does the same work. Best of --repeats timings.
"""

import argparse
import time

import numpy as np

import auvplan


def best(f, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        n = f()
        times.append((time.perf_counter() - t) / n)
    return min(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--config", default="configs/paper.yaml")
    parser.add_argument("--episodes", type=int, default=4, help="episodes per timing")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--vec", type=int, default=8, help="environments of VecAuvEnv")
    args = parser.parse_args()

    env = auvplan.AuvEnv(args.config)
    steps = env.max_steps
    zeros = np.zeros((steps, 4), np.float32)
    action = np.zeros(4, np.float32)

    def cpp_loop():
        n = 0
        for e in range(args.episodes):
            n += env.rollout(zeros, e)[2]
        return n

    def python_loop():
        n = 0
        for e in range(args.episodes):
            env.reset(options={"episode_seed": e})
            for _ in range(steps):
                n += 1
                if any(env.step(action)[2:4]):
                    break
        return n

    cpp = best(cpp_loop, args.repeats)
    py = best(python_loop, args.repeats)
    print(f"C++ step loop (AuvEnv.rollout)   {cpp * 1e6:8.2f} us/step")
    print(f"Python AuvEnv.step loop          {py * 1e6:8.2f} us/step")
    print(f"Python overhead per step         {(py - cpp) * 1e6:8.2f} us")

    for threads in (1, 2):
        vec = auvplan.VecAuvEnv(args.vec, args.config, threads=threads)
        actions = np.zeros((args.vec, 4), np.float32)
        vec.reset(seed=1)

        def vec_loop():
            for _ in range(args.episodes * steps // args.vec):
                vec.step(actions)
            return (args.episodes * steps // args.vec) * args.vec

        t = best(vec_loop, args.repeats)
        print(f"VecAuvEnv({args.vec}, threads={threads})        {t * 1e6:8.2f} us/step  "
              f"{1 / t:9.0f} steps/s  {py / t:5.2f} x one AuvEnv from Python")


if __name__ == "__main__":
    main()
