"""VectorEnv: the same numbers as N separate envs, autoreset included; the buffers."""

import threading
import unittest

import numpy as np

from mthrl_highway import HIGHWAY_FAST_V0, HighwayEnv, VectorEnv

# Short episodes, so that autoreset happens several times within the test.
SHORT = {**HIGHWAY_FAST_V0, "duration": 4}
N = 3


def actions_for(rng, steps):
    high = np.array([np.pi / 4, 5.0])
    return rng.uniform(-high, high, size=(steps, N, 2))


def run_vector(config, seed, actions):
    env = VectorEnv(config, num_envs=N)
    obs, _ = env.reset(seed=seed)
    out = [(obs.copy(), np.zeros(N), np.zeros(N, bool), np.zeros(N, bool))]
    for a in actions:
        obs, rewards, terminated, truncated, _ = env.step(a)
        out.append((obs.copy(), rewards.copy(), terminated.copy(), truncated.copy()))
    return out


def run_separate(config, seed, actions):
    """N HighwayEnvs doing by hand what VectorEnv documents: env i's k-th episode has seed
    seed + i + k N, and the step after an episode ends resets (reward 0, flags false)."""
    envs = [HighwayEnv(config) for _ in range(N)]
    episode = [0] * N
    obs = [envs[i].reset(seed=seed + i)[0].copy() for i in range(N)]
    done = [False] * N
    out = [(np.array(obs), np.zeros(N), np.zeros(N, bool), np.zeros(N, bool))]
    for a in actions:
        rewards, terms, truncs = np.zeros(N), np.zeros(N, bool), np.zeros(N, bool)
        for i, env in enumerate(envs):
            if done[i]:
                episode[i] += 1
                obs[i] = env.reset(seed=seed + i + episode[i] * N)[0].copy()
                done[i] = False
                continue
            o, rewards[i], terms[i], truncs[i], _ = env.step(a[i])
            obs[i] = o.copy()
            done[i] = terms[i] or truncs[i]
        out.append((np.array(obs), rewards, terms, truncs))
    return out


class SameAsSeparateEnvs(unittest.TestCase):
    def test_identical_over_several_autoresets(self):
        actions = actions_for(np.random.default_rng(0), 14)
        vector, separate = run_vector(SHORT, 100, actions), run_separate(SHORT, 100, actions)
        self.assertEqual(len(vector), len(separate))
        resets = 0
        for k, (v, s) in enumerate(zip(vector, separate)):
            for name, a, b in zip(("obs", "reward", "terminated", "truncated"), v, s):
                np.testing.assert_array_equal(a, b, err_msg=f"{name} at step {k}")
            resets += int(np.sum(v[2] | v[3]))
        self.assertGreaterEqual(resets, 2 * N)  # every env ended at least twice

    def test_paper_scenario_too(self):
        actions = actions_for(np.random.default_rng(1), 6) * 0.3
        for v, s in zip(run_vector({"duration": 0.3}, 7, actions),
                        run_separate({"duration": 0.3}, 7, actions)):
            for a, b in zip(v, s):
                np.testing.assert_array_equal(a, b)


class Buffers(unittest.TestCase):
    def test_shapes_dtypes_and_spaces(self):
        env = VectorEnv(HIGHWAY_FAST_V0, num_envs=4)
        obs, info = env.reset(seed=0)
        self.assertEqual(obs.shape, (4, 5, 5))
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(env.observation_space.shape, (4, 5, 5))
        self.assertEqual(env.single_observation_space.shape, (5, 5))
        self.assertEqual(env.action_space.shape, (4, 2))
        _, rewards, terminated, truncated, info = env.step(np.zeros((4, 2)))
        self.assertEqual(rewards.dtype, np.float64)
        self.assertEqual(terminated.dtype, np.bool_)
        self.assertEqual(truncated.dtype, np.bool_)
        np.testing.assert_array_equal(info["elapsed_steps"], [1, 1, 1, 1])

    def test_results_are_views_overwritten_by_the_next_step(self):
        env = VectorEnv(HIGHWAY_FAST_V0, num_envs=2)
        obs0, _ = env.reset(seed=0)
        kept = obs0.copy()
        obs1, *_ = env.step(np.full((2, 2), 1.0))
        self.assertIs(obs0, obs1)
        self.assertFalse(np.array_equal(kept, obs1))

    def test_bad_actions_change_nothing(self):
        env = VectorEnv(HIGHWAY_FAST_V0, num_envs=2)
        obs, _ = env.reset(seed=0)
        kept = obs.copy()
        with self.assertRaisesRegex(ValueError, r"shape \(2, 2\)"):
            env.step(np.zeros((3, 2)))
        with self.assertRaisesRegex(ValueError, "env 1 is not finite"):
            env.step([[0.0, 0.0], [np.nan, 0.0]])
        np.testing.assert_array_equal(obs, kept)
        _, _, _, _, info = env.step(np.zeros((2, 2)))
        np.testing.assert_array_equal(info["elapsed_steps"], [1, 1])  # no env moved before

    def test_num_envs_must_be_positive(self):
        with self.assertRaises(ValueError):
            VectorEnv(HIGHWAY_FAST_V0, num_envs=0)

    def test_bad_config_is_a_value_error(self):
        with self.assertRaisesRegex(ValueError, "env.lanes: must be >= 1"):
            VectorEnv({"lanes": 0}, num_envs=2)


class Threads(unittest.TestCase):
    def test_two_vector_envs_stepped_from_two_threads_match_one_thread(self):
        """Stepping releases the GIL; envs stepped concurrently give the sequential numbers."""
        actions = actions_for(np.random.default_rng(3), 12)
        expected = run_vector(SHORT, 40, actions)
        results = [None, None]

        def work(slot):
            results[slot] = run_vector(SHORT, 40, actions)

        threads = [threading.Thread(target=work, args=(slot,)) for slot in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for result in results:
            for v, s in zip(result, expected):
                for a, b in zip(v, s):
                    np.testing.assert_array_equal(a, b)


if __name__ == "__main__":
    unittest.main()
