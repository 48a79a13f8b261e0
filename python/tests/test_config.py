"""Config dicts go through the YAML schema: the same checks, the same messages, as ValueError."""

import math
import os
import re
import tempfile
import unittest

import numpy as np

import mthrl_highway
from mthrl_highway import HIGHWAY_FAST_V0, HighwayEnv
from support import CONFIGS

# file:line:column: at the start of a message from a YAML file.
POSITION = re.compile(r"^[^:]+\.yaml:\d+:\d+: ")


def dict_error(config):
    with self_raises() as caught:
        HighwayEnv(config)
    return str(caught.exception)


class self_raises:
    """assertRaises(ValueError) outside a TestCase."""

    def __enter__(self):
        return self

    def __exit__(self, kind, value, _):
        if kind is None or not issubclass(kind, ValueError):
            raise AssertionError(f"expected ValueError, got {kind}")
        self.exception = value
        return True


def yaml_error(env_section_text):
    """The message of the same mistake written in a YAML file's env: section, position cut."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "bad.yaml")
        with open(path, "w") as f:
            f.write("env:\n  plugin: highway\n" + env_section_text)
        with self_raises() as caught:
            HighwayEnv.from_yaml(path)
        message = str(caught.exception)
    if not POSITION.match(message):
        raise AssertionError(f"no file position in {message!r}")
    return POSITION.sub("", message)


class SameMessagesAsYaml(unittest.TestCase):
    CASES = [
        ({"lanes": 0}, "  lanes: 0\n"),
        ({"lanes": 3.0}, "  lanes: 3.0\n"),
        ({"lanes": "3"}, "  lanes: \"3\"\n"),
        ({"lane": 3}, "  lane: 3\n"),
        ({"reward": {"model": "fast"}}, "  reward: {model: fast}\n"),
        ({"reward": {"modle": "paper"}}, "  reward: {modle: paper}\n"),
        ({"paper": {"speed_range": [25]}}, "  paper: {speed_range: [25]}\n"),
        ({"duration": float("nan")}, "  duration: nan\n"),
        ({"terminate_off_road": 1}, "  terminate_off_road: 1\n"),
        ({"simulation_frequency": 7, "policy_frequency": 2},
         "  simulation_frequency: 7\n  policy_frequency: 2\n"),
        ({"paper": {"vc_ratio": 50.0}}, "  paper: {vc_ratio: 50.0}\n"),
    ]

    def test_every_case_gives_the_yaml_message(self):
        for config, text in self.CASES:
            with self.subTest(config=config):
                message = dict_error(config)
                self.assertEqual(message, yaml_error(text))
                self.assertTrue(message.startswith("env."), message)

    def test_messages_name_the_key_and_suggest(self):
        self.assertEqual(dict_error({"lanes": 0}), "env.lanes: must be >= 1, got 0")
        self.assertIn("did you mean 'lanes'", dict_error({"lane": 3}))
        self.assertIn("did you mean 'model'", dict_error({"reward": {"modle": "paper"}}))

    def test_config_error_is_a_value_error(self):
        self.assertTrue(issubclass(mthrl_highway.ConfigError, ValueError))
        with self.assertRaises(mthrl_highway.ConfigError):
            HighwayEnv({"lanes": -1})


class PythonValues(unittest.TestCase):
    def test_non_dict_config_and_non_string_keys(self):
        with self.assertRaisesRegex(ValueError, "expected a dict"):
            HighwayEnv([("lanes", 3)])
        with self.assertRaisesRegex(ValueError, "keys must be strings"):
            HighwayEnv({1: 3})
        with self.assertRaisesRegex(ValueError, r"env\.lanes: expected a bool, int, float, str, "
                                                r"list or dict, got object"):
            HighwayEnv({"lanes": object()})

    def test_a_dict_that_contains_itself_is_an_error(self):
        loop = {}
        loop["paper"] = loop
        with self.assertRaisesRegex(ValueError, "nested deeper than 64 levels"):
            HighwayEnv(loop)

    def test_plugin_key_must_name_highway(self):
        HighwayEnv({"plugin": "highway"})
        with self.assertRaisesRegex(ValueError, r"env\.plugin: .*'highway'"):
            HighwayEnv({"plugin": "highd"})

    def test_floats_round_trip_exactly(self):
        # One ulp above pi/6 has no short decimal form: it must reach the env bit for bit.
        x = math.nextafter(math.pi / 6, 1.0)
        spec = mthrl_highway._core.check_config({"action": {"max_steering": x}})
        self.assertEqual(spec["max_steering"], x)
        self.assertEqual(HighwayEnv({"action": {"max_steering": x}}).action_space.high[0], x)

    def test_tuples_and_numpy_scalars_are_accepted(self):
        a = HighwayEnv({"paper": {"speed_range": (15, np.float64(20.5))}, "lanes": np.int64(4),
                        "terminate_off_road": np.bool_(False)})
        b = HighwayEnv({"paper": {"speed_range": [15, 20.5]}, "lanes": 4,
                        "terminate_off_road": False})
        a.reset(seed=0)
        b.reset(seed=0)
        np.testing.assert_array_equal(a.vehicles(), b.vehicles())
        self.assertEqual(dict_error({"lanes": np.int64(0)}), "env.lanes: must be >= 1, got 0")

    def test_infinity_is_written_as_yaml_inf(self):
        spec = mthrl_highway._core.check_config({"duration": float("inf")})  # allowed, as .inf
        self.assertEqual(spec["duration"], float("inf"))
        self.assertEqual(dict_error({"paper": {"spawn_ahead": float("inf")}}),
                         yaml_error("  paper: {spawn_ahead: .inf}\n"))


class Presets(unittest.TestCase):
    """The preset dicts give the envs of configs/envs/*.yaml."""

    def check(self, preset, yaml_name):
        from_dict = HighwayEnv(preset)
        from_yaml = HighwayEnv.from_yaml(os.path.join(CONFIGS, "envs", yaml_name))
        for env in (from_dict, from_yaml):
            env.reset(seed=11)
            for _ in range(3):
                env.step([0.01, 0.5])
        np.testing.assert_array_equal(from_dict.vehicles(), from_yaml.vehicles())
        self.assertEqual(from_dict.observation_space.shape, from_yaml.observation_space.shape)
        np.testing.assert_array_equal(from_dict.action_space.high, from_yaml.action_space.high)

    def test_highway_fast_v0(self):
        self.check(HIGHWAY_FAST_V0, "highway_fast_v0.yaml")

    def test_highway_v0(self):
        self.check(mthrl_highway.HIGHWAY_V0, "highway_v0.yaml")

    def test_paper(self):
        self.check(mthrl_highway.PAPER, "highway_paper.yaml")


if __name__ == "__main__":
    unittest.main()
