"""The highway-env 1.12.1 reference fixtures (tests/fixtures/highway-env/) replayed through the
Python module, held to the C++ tests' tolerance (replay_test.cpp, dynamics_reference_test.cpp:
1e-9).

- The env rollouts (env_*): through the Gymnasium API the module shows the state after each
  policy step, so this checks every policy-step row of *_policy.csv (reward, its terms, flags,
  the 5 x 5 observation) and the *_sim.csv rows of every vehicle at the frames that end a policy
  step (and the reset state); the frames in between are checked by the C++ test.
- The kinematics (kin_*) whose command is set every step: the ego alone on the road, one frame
  per policy step. Not kin_max_speed_clip_persist (its command is set once for 75 frames, and a
  policy step sets it again), nor the idm_* road scenarios (IDM vehicles without lane changes,
  which an *_init.csv cannot express): the C++ tests cover those."""

import math
import os
import tempfile
import unittest

import numpy as np

from mthrl_highway import HIGHWAY_FAST_V0, VEHICLE_COLUMNS, HighwayEnv
from support import fixture, read_csv

TOLERANCE = 1e-9
FRAMES_PER_STEP = 5  # highway-fast-v0: 5 Hz simulation, 1 Hz policy

REWARD_TERMS = {"r_collision": "collision_reward", "r_right_lane": "right_lane_reward",
                "r_high_speed": "high_speed_reward", "r_on_road": "on_road_reward"}
OBS_FIELDS = ("presence", "x", "y", "vx", "vy")


def lmap(v, x0, x1, y0, y1):
    return y0 + (v - x0) * (y1 - y0) / (x1 - x0)


def continuous_action(a_acc, a_steer):
    """highway-env's ContinuousAction on a float32 action -> [steering, acceleration]."""
    acc = min(max(float(np.float32(a_acc)), -1.0), 1.0)
    steer = min(max(float(np.float32(a_steer)), -1.0), 1.0)
    return [lmap(steer, -1, 1, -math.pi / 4, math.pi / 4), lmap(acc, -1, 1, -5, 5)]


class Replay(unittest.TestCase):
    def check_sim_rows(self, rows, vehicles, where):
        self.assertEqual(len(rows), len(vehicles), where)
        worst = 0.0
        for row, actual in zip(rows, vehicles):
            for c, name in enumerate(VEHICLE_COLUMNS):
                if row[name] == "":
                    # target_lane_id of the ego (NaN here), or the command of the reset row
                    if name == "target_lane_id":
                        self.assertTrue(math.isnan(actual[c]), f"{where} {name}")
                    continue
                d = abs(float(row[name]) - actual[c])
                worst = max(worst, d)
                self.assertLessEqual(d, TOLERANCE, f"{where} vehicle {row['vehicle']} {name}")
        return worst

    def replay(self, name):
        policy = read_csv(fixture(name + "_policy.csv"))
        sim = read_csv(fixture(name + "_sim.csv"))
        by_step = {}
        for row in sim:
            by_step.setdefault(int(row["step"]), []).append(row)

        env = HighwayEnv(HIGHWAY_FAST_V0)
        obs, _ = env.reset(options={"init_csv": fixture(name + "_init.csv")})
        worst = self.check_sim_rows(by_step[0], env.vehicles(), "reset")
        for row in policy:
            k = int(row["policy_step"])
            obs, reward, terminated, truncated, info = env.step(
                continuous_action(float(row["a_acc"]), float(row["a_steer"])))
            where = f"{name} policy step {k}"
            expected = {"time": info["time"], "reward": reward, "terminated": float(terminated),
                        "truncated": float(truncated)}
            for column, term in REWARD_TERMS.items():
                expected[column] = info["rewards"][term]
            for r in range(5):
                for f, field in enumerate(OBS_FIELDS):
                    expected[f"obs_{r}_{field}"] = float(obs[r, f])
            for column, actual in expected.items():
                d = abs(float(row[column]) - actual)
                worst = max(worst, d)
                self.assertLessEqual(d, TOLERANCE, f"{where} {column}")
            worst = max(worst, self.check_sim_rows(by_step[k * FRAMES_PER_STEP], env.vehicles(),
                                                   where))
        print(f"\n{name}: {len(policy)} policy steps, max |error| {worst:.3g}", end=" ")
        return policy, terminated

    def test_highway_fast_v0_seed0(self):
        policy, terminated = self.replay("env_highway_fast_v0_seed0")
        self.assertEqual(len(policy), 12)
        self.assertFalse(terminated)

    def test_highway_fast_v0_seed0_crash(self):
        policy, terminated = self.replay("env_highway_fast_v0_seed0_crash")
        self.assertEqual(len(policy), 5)  # the ego hits the vehicle ahead at policy step 5
        self.assertTrue(terminated)


KINEMATIC_CASES = [  # file, v0, steering, acceleration, frequency [Hz]
    ("kin_const_steer_acc_dt15.csv", 10.0, 0.1, 1.0, 15),
    ("kin_const_steer_acc_dt5.csv", 10.0, 0.1, 1.0, 5),
    ("kin_max_speed_clip_dt15.csv", 39.9, 0.05, 5.0, 15),
]


class Kinematics(unittest.TestCase):
    def test_ego_alone_follows_the_bicycle_fixtures(self):
        for name, v0, steering, acceleration, hz in KINEMATIC_CASES:
            with self.subTest(fixture=name), tempfile.TemporaryDirectory() as tmp:
                init = os.path.join(tmp, "ego_init.csv")
                with open(init, "w") as f:
                    f.write("vehicle,class,x,y,heading,speed,target_speed,DELTA,timer,lane_id,"
                            f"check_collisions\n0,Vehicle,0,0,0,{v0!r},,,,0,1\n")
                env = HighwayEnv({**HIGHWAY_FAST_V0, "simulation_frequency": hz,
                                  "policy_frequency": hz, "duration": 10})
                env.reset(options={"init_csv": init})
                rows = read_csv(fixture(name))
                columns = [VEHICLE_COLUMNS.index(c) for c in ("x", "y", "heading", "speed")]
                applied = [VEHICLE_COLUMNS.index(c) for c in ("acc_cmd", "steer_cmd")]
                worst = 0.0
                for k, row in enumerate(rows):
                    if k > 0:
                        _, _, terminated, _, _ = env.step([steering, acceleration])
                        self.assertFalse(terminated)
                        ego = env.vehicles()[0]
                        # row k - 1 holds the command integrated over the frame just run
                        for c, column in zip(applied, ("acc_applied", "steer_applied")):
                            d = abs(float(rows[k - 1][column]) - ego[c])
                            worst = max(worst, d)
                            self.assertLessEqual(d, TOLERANCE, f"{name} step {k - 1} {column}")
                    ego = env.vehicles()[0]
                    for c, column in zip(columns, ("x", "y", "heading", "speed")):
                        d = abs(float(row[column]) - ego[c])
                        worst = max(worst, d)
                        self.assertLessEqual(d, TOLERANCE, f"{name} step {k} {column}")
                print(f"\n{name}: {len(rows) - 1} steps, max |error| {worst:.3g}", end=" ")


if __name__ == "__main__":
    unittest.main()
