"""The gymnasium path, tested only where gymnasium is importable (not in CI)."""

import importlib.util
import unittest

import numpy as np

import mthrl_highway

HAVE_GYMNASIUM = importlib.util.find_spec("gymnasium") is not None


@unittest.skipUnless(HAVE_GYMNASIUM, "gymnasium is not installed")
class WithGymnasium(unittest.TestCase):
    def test_registered_ids_make_a_gymnasium_env(self):
        import gymnasium
        for env_id in mthrl_highway.GYMNASIUM_IDS:
            env = gymnasium.make(env_id)
            self.assertIsInstance(env.unwrapped, gymnasium.Env)
            self.assertIsInstance(env.observation_space, gymnasium.spaces.Box)
            obs, _ = env.reset(seed=0)
            self.assertTrue(env.observation_space.contains(obs))
            obs, *_ = env.step(env.action_space.sample())

    def test_env_checker_passes(self):
        from gymnasium.utils.env_checker import check_env
        check_env(mthrl_highway.HighwayEnv(mthrl_highway.HIGHWAY_FAST_V0, copy_observations=True),
                  skip_render_check=True)


@unittest.skipIf(HAVE_GYMNASIUM, "gymnasium is installed")
class WithoutGymnasium(unittest.TestCase):
    def test_plain_boxes_and_no_registration(self):
        self.assertFalse(mthrl_highway.register_with_gymnasium())
        env = mthrl_highway.HighwayEnv(mthrl_highway.HIGHWAY_FAST_V0)
        self.assertIsInstance(env.action_space, mthrl_highway.Box)
        env.action_space.seed(0)
        a = env.action_space.sample()
        self.assertTrue(env.action_space.contains(a))
        self.assertEqual(a.dtype, np.float64)
        self.assertFalse(env.action_space.contains(np.array([10.0, 0.0])))


if __name__ == "__main__":
    unittest.main()
