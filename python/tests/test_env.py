"""HighwayEnv: the Gymnasium API, seeding, the observation buffer, bad actions."""

import os
import re
import tempfile
import unittest

import numpy as np

import mthrl_highway
from mthrl_highway import HIGHWAY_FAST_V0, HighwayEnv


def rollout(env, seed, steps, actions_seed=7):
    """Observations (copied) and rewards of `steps` steps of random actions."""
    rng = np.random.default_rng(actions_seed)
    obs, _ = env.reset(seed=seed)
    observations, rewards = [obs.copy()], []
    for _ in range(steps):
        action = rng.uniform(env.action_space.low, env.action_space.high)
        obs, reward, terminated, truncated, _ = env.step(action)
        observations.append(obs.copy())
        rewards.append(reward)
        if terminated or truncated:
            break
    return np.array(observations), np.array(rewards)


class SpacesAndShapes(unittest.TestCase):
    def test_kinematics_observation_is_5x5_float32_in_the_space(self):
        env = HighwayEnv(HIGHWAY_FAST_V0)
        obs, info = env.reset(seed=0)
        self.assertEqual(obs.shape, (5, 5))
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(env.observation_space.shape, (5, 5))
        self.assertTrue(env.observation_space.contains(obs))
        self.assertEqual(obs[0, 0], 1.0)  # the ego is present
        self.assertEqual(info["speed"], 25.0)  # highway-env's ego starts at 25 m/s
        self.assertFalse(info["crashed"])

    def test_paper_observation_has_42_values(self):
        env = HighwayEnv()
        obs, _ = env.reset(seed=0)
        self.assertEqual(obs.shape, (42,))
        self.assertTrue(np.all(np.abs(obs) <= 1))

    def test_action_space_is_the_config_action_box(self):
        env = HighwayEnv(HIGHWAY_FAST_V0)
        np.testing.assert_allclose(env.action_space.high, [np.pi / 4, 5])
        np.testing.assert_allclose(env.action_space.low, [-np.pi / 4, -5])
        self.assertEqual(env.action_space.shape, (2,))
        default = HighwayEnv()
        np.testing.assert_allclose(default.action_space.high, [np.pi / 6, 3])

    def test_step_returns_the_five_gymnasium_values(self):
        env = HighwayEnv(HIGHWAY_FAST_V0)
        env.reset(seed=1)
        obs, reward, terminated, truncated, info = env.step([0.0, 1.0])
        self.assertIsInstance(reward, float)
        self.assertIsInstance(terminated, bool)
        self.assertIsInstance(truncated, bool)
        self.assertEqual(info["elapsed_steps"], 1)
        self.assertEqual(info["time"], 1.0)  # 1 Hz policy
        self.assertEqual(set(info["rewards"]), {"collision_reward", "right_lane_reward",
                                                "high_speed_reward", "on_road_reward"})
        self.assertGreater(info["speed"], 25.0)  # accelerated at 1 m/s^2


class Seeding(unittest.TestCase):
    def test_same_seed_same_episode(self):
        a, ra = rollout(HighwayEnv(HIGHWAY_FAST_V0), seed=3, steps=10)
        b, rb = rollout(HighwayEnv(HIGHWAY_FAST_V0), seed=3, steps=10)
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(ra, rb)

    def test_other_seed_other_episode(self):
        a, _ = rollout(HighwayEnv(HIGHWAY_FAST_V0), seed=3, steps=2)
        b, _ = rollout(HighwayEnv(HIGHWAY_FAST_V0), seed=4, steps=2)
        self.assertFalse(np.array_equal(a[0], b[0]))

    def test_unseeded_resets_continue_deterministically_from_the_last_seed(self):
        first, second = HighwayEnv(HIGHWAY_FAST_V0), HighwayEnv(HIGHWAY_FAST_V0)
        first.reset(seed=5)
        second.reset(seed=5)
        for _ in range(3):
            a, _ = first.reset()
            b, _ = second.reset()
            np.testing.assert_array_equal(a, b)
        again, _ = HighwayEnv(HIGHWAY_FAST_V0).reset(seed=5)
        self.assertFalse(np.array_equal(a, again))

    def test_numpy_integer_seeds_are_seeds(self):
        a, _ = HighwayEnv(HIGHWAY_FAST_V0).reset(seed=np.uint64(9))
        b, _ = HighwayEnv(HIGHWAY_FAST_V0).reset(seed=9)
        np.testing.assert_array_equal(a, b)

    def test_bad_seeds_are_value_errors(self):
        env = HighwayEnv(HIGHWAY_FAST_V0)
        for seed in (-1, 2**64, 1.5, "0", True, np.float64(1)):
            with self.assertRaises(ValueError):
                env.reset(seed=seed)

    def test_unknown_reset_option_is_a_value_error(self):
        with self.assertRaisesRegex(ValueError, "unknown reset option"):
            HighwayEnv(HIGHWAY_FAST_V0).reset(seed=0, options={"init": "x"})


class ObservationBuffer(unittest.TestCase):
    def test_the_same_array_is_returned_and_overwritten(self):
        env = HighwayEnv(HIGHWAY_FAST_V0)
        obs0, _ = env.reset(seed=0)
        kept = obs0.copy()
        obs1, *_ = env.step([0.0, 2.0])
        self.assertIs(obs0, obs1)
        self.assertFalse(obs0.flags.owndata)
        self.assertFalse(np.array_equal(kept, obs1))  # the ego moved

    def test_copy_observations_gives_fresh_arrays_with_the_same_values(self):
        shared, copying = HighwayEnv(HIGHWAY_FAST_V0), HighwayEnv(HIGHWAY_FAST_V0,
                                                                   copy_observations=True)
        a0, _ = shared.reset(seed=0)
        b0, _ = copying.reset(seed=0)
        b1, *_ = copying.step([0.0, 2.0])
        a1, *_ = shared.step([0.0, 2.0])
        self.assertIsNot(b0, b1)
        np.testing.assert_array_equal(a1, b1)
        self.assertFalse(np.array_equal(b0, b1))

    def test_the_array_outlives_the_env_object(self):
        obs, _ = HighwayEnv(HIGHWAY_FAST_V0).reset(seed=0)  # the env is only referenced by obs
        self.assertEqual(obs[0, 0], 1.0)


class Actions(unittest.TestCase):
    def test_nan_or_wrong_size_is_a_value_error_and_changes_nothing(self):
        env = HighwayEnv(HIGHWAY_FAST_V0)
        env.reset(seed=0)
        before = env.vehicles()
        for bad in ([np.nan, 0.0], [0.0, np.inf], [0.0], [0.0, 1.0, 2.0]):
            with self.assertRaises(ValueError):
                env.step(bad)
        np.testing.assert_array_equal(env.vehicles(), before)

    def test_actions_are_clipped_to_the_box(self):
        clipped, at_bound = HighwayEnv(HIGHWAY_FAST_V0), HighwayEnv(HIGHWAY_FAST_V0)
        clipped.reset(seed=0)
        at_bound.reset(seed=0)
        a, *_ = clipped.step([10.0, -100.0])
        b, *_ = at_bound.step([np.pi / 4, -5.0])
        np.testing.assert_array_equal(a, b)

    def test_episode_truncates_at_duration(self):
        env = HighwayEnv({**HIGHWAY_FAST_V0, "duration": 4})
        env.reset(seed=2)
        flags = [env.step([0.0, 0.0])[3] for _ in range(4)]
        self.assertEqual(flags, [False, False, False, True])


class InitCsv(unittest.TestCase):
    def test_a_bad_init_csv_is_a_value_error_naming_file_line_and_column(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "bad_init.csv")
            with open(path, "w") as f:
                f.write("vehicle,class,x,y,heading,speed,target_speed,DELTA,timer,lane_id,"
                        "check_collisions\n0,Vehicle,150,8,0,fast,,,,2,1\n")
            env = HighwayEnv(HIGHWAY_FAST_V0)
            with self.assertRaisesRegex(ValueError, re.escape(path) + ":2: column 'speed'"):
                env.reset(options={"init_csv": path})
            with self.assertRaisesRegex(ValueError, "missing.csv"):
                env.reset(options={"init_csv": os.path.join(tmp, "missing.csv")})


class Vehicles(unittest.TestCase):
    def test_vehicles_has_the_ego_and_the_traffic(self):
        env = HighwayEnv(HIGHWAY_FAST_V0)
        env.reset(seed=0)
        v = env.vehicles()
        self.assertEqual(v.shape, (21, len(mthrl_highway.VEHICLE_COLUMNS)))
        speed = mthrl_highway.VEHICLE_COLUMNS.index("speed")
        self.assertEqual(v[0, speed], 25.0)
        self.assertTrue(np.isnan(v[0, mthrl_highway.VEHICLE_COLUMNS.index("target_lane_id")]))


if __name__ == "__main__":
    unittest.main()
