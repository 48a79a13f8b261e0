#!/usr/bin/python3
"""Steps per second of mthrl_highway from Python: HighwayEnv and VectorEnv on highway-fast-v0
(and highway-v0, the paper scenario), and, when highway_env is importable, highway-env 1.12.1's
highway-fast-v0 on the same machine with the ratio of the two. See docs/python.md, "Bench".

    PYTHONPATH=build/python/python /usr/bin/python3 bench/python/bench_steps.py [--seconds 2] [--csv F]
"""

import argparse
import csv
import sys
import time

import numpy as np

import mthrl_highway

SCENARIOS = {"highway-fast-v0": mthrl_highway.HIGHWAY_FAST_V0,
             "highway-v0": mthrl_highway.HIGHWAY_V0,
             "paper": mthrl_highway.PAPER}


def timed(step, seconds):
    """Calls step() until `seconds` have passed; returns (calls, elapsed)."""
    calls, start = 0, time.perf_counter()
    while True:
        for _ in range(50):
            step()
        calls += 50
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return calls, elapsed


def single_env_rate(env, actions, seconds):
    """Steps per second of one Gymnasium-style env cycling through `actions` (1024 rows),
    starting the next seed's episode whenever one ends."""
    env.reset(seed=0)
    state = {"k": 0, "seed": 0}

    def step():
        _, _, terminated, truncated, _ = env.step(actions[state["k"] & 1023])
        state["k"] += 1
        if terminated or truncated:
            state["seed"] += 1
            env.reset(seed=state["seed"])

    calls, elapsed = timed(step, seconds)
    return calls / elapsed


def bench_single(config, seconds):
    env = mthrl_highway.HighwayEnv(config)
    actions = np.random.default_rng(0).uniform(
        env.action_space.low, env.action_space.high, size=(1024, 2)) * 0.2
    return single_env_rate(env, actions, seconds)


def bench_vector(config, num_envs, seconds):
    env = mthrl_highway.VectorEnv(config, num_envs=num_envs)
    env.reset(seed=0)
    high = env.single_action_space.high
    actions = np.random.default_rng(0).uniform(-high, high, size=(64, num_envs, 2)) * 0.2
    state = {"k": 0}

    def step():
        env.step(actions[state["k"] & 63])  # autoreset: no reset calls needed
        state["k"] += 1

    calls, elapsed = timed(step, seconds)
    return calls * num_envs / elapsed


def bench_highway_env(seconds):
    """highway-env's highway-fast-v0 with the parity fixtures' ContinuousAction + Kinematics."""
    import gymnasium
    import highway_env  # noqa: F401  (registers highway-fast-v0)
    env = gymnasium.make("highway-fast-v0", config={"action": {"type": "ContinuousAction"},
                                                    "observation": {"type": "Kinematics"}})
    actions = np.random.default_rng(0).uniform(-1, 1, size=(1024, 2)).astype(np.float32) * 0.2
    return single_env_rate(env, actions, seconds)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=2.0, help="per measurement")
    parser.add_argument("--num-envs", type=int, nargs="+", default=[1, 8, 64])
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    parser.add_argument("--csv", help="also write the rows to this file")
    parser.add_argument("--no-highway-env", action="store_true",
                        help="skip highway-env even when it is importable")
    args = parser.parse_args()

    rows = []
    for name in args.scenarios:
        rows.append((name, "HighwayEnv", 1, bench_single(SCENARIOS[name], args.seconds)))
        for n in args.num_envs:
            rows.append((name, "VectorEnv", n, bench_vector(SCENARIOS[name], n, args.seconds)))
    reference = None
    if not args.no_highway_env:
        try:
            reference = bench_highway_env(args.seconds * 5)
            rows.append(("highway-fast-v0", "highway-env 1.12.1", 1, reference))
        except ImportError as e:
            print(f"highway-env not importable ({e}); its side of the bench is skipped",
                  file=sys.stderr)

    print(f"{'scenario':<16} {'env':<20} {'num_envs':>8} {'env steps/s':>12}")
    for name, kind, n, rate in rows:
        ratio = ""
        if reference and name == "highway-fast-v0" and kind != "highway-env 1.12.1":
            ratio = f"  {rate / reference:7.0f} x highway-env"
        print(f"{name:<16} {kind:<20} {n:>8} {rate:>12.0f}{ratio}")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["scenario", "env", "num_envs", "env_steps_per_s"])
            writer.writerows((name, kind, n, f"{rate:.1f}") for name, kind, n, rate in rows)


if __name__ == "__main__":
    main()
