"""Config dicts of highway-env's scenarios and the paper's, as configs/envs/*.yaml writes them
(tests/test_presets.py checks that they give the same envs as those files)."""

import math

# highway-env 1.12.1's highway-fast-v0 with ContinuousAction and the Kinematics observation
# (configs/envs/highway_fast_v0.yaml).
HIGHWAY_FAST_V0 = {
    "scenario": "highway_env",
    "parity": "on",
    "lanes": 3,
    "simulation_frequency": 5,
    "policy_frequency": 1,
    "duration": 30,
    "terminate_off_road": False,
    "action": {"max_steering": math.pi / 4, "max_acceleration": 5},
    "observation": "kinematics",
    "reward": {"model": "highway_env"},
    "highway_env": {"vehicles_count": 20, "others_check_collisions": False},
}

# highway-v0: 4 lanes, 50 vehicles, 15 Hz, 40 s, collisions among all vehicles, HighwayEnv's
# ego_spacing of 2 (configs/envs/highway_v0.yaml).
HIGHWAY_V0 = {
    **HIGHWAY_FAST_V0,
    "lanes": 4,
    "simulation_frequency": 15,
    "duration": 40,
    "highway_env": {"vehicles_count": 50, "ego_spacing": 2, "others_check_collisions": True},
}

# The paper's scenario (configs/envs/highway_paper.yaml): every key at the plugin's default.
PAPER = {}
