#include "env_config.hpp"

#include <fmt/format.h>

#include "mthrl/config/error.hpp"

namespace highway {
namespace {

using mthrl::KeySpec;

[[noreturn]] void fail(const mthrl::Settings& s, const std::string& key, const std::string& what) {
  throw mthrl::ConfigError(s.where(key), s.path(key), what);
}

// A [low, high] pair with low <= high.
void read_range(const mthrl::Settings& s, const std::string& key, double* low, double* high) {
  const std::vector<double>& r = s.reals(key);
  if (!(r[0] <= r[1]))
    fail(s, key, fmt::format("must be [low, high] with low <= high, got [{}, {}]", r[0], r[1]));
  *low = r[0];
  *high = r[1];
}

}  // namespace

std::vector<KeySpec> highway_keys() {
  return {
      KeySpec::choice("scenario", "paper", {"paper", "highway_env"})
          .doc("initial traffic: the paper's (ahead and behind, V/C density) or highway-env's "
               "create_random"),
      KeySpec::choice("parity", "auto", {"auto", "on", "off"})
          .doc("highway-env quirks (ego without target speed, persisting speed clip); auto = on "
               "for scenario highway_env, off for paper"),
      KeySpec::integer("lanes", 3).at_least(1).doc("number of lanes"),
      KeySpec::real("lane_width", 4.0).above(0).doc("lane width [m]"),
      KeySpec::real("road_length", 10000.0).above(0).doc("road length [m]"),
      KeySpec::real("speed_limit", 30.0).above(0).doc("speed limit of every lane [m/s]"),
      KeySpec::integer("simulation_frequency", 10).at_least(1).doc("simulation frames per second"),
      KeySpec::integer("policy_frequency", 10)
          .at_least(1)
          .doc("control steps per second (step() advances 1/policy_frequency s)"),
      KeySpec::real("duration", 100.0).above(0).doc("episode time limit (truncation) [s]"),
      KeySpec::boolean("terminate_off_road", true)
          .doc("leaving the road ends the episode (highway-env: false)"),
      KeySpec::real("ego_target_speed", 18.0)
          .above(0)
          .doc("the ego's target speed other vehicles' MOBIL assumes when parity is off [m/s]"),
      KeySpec::real("action.max_steering", 0.52359877559829882)
          .above(0)
          .doc("steering bound of the action [rad] (paper: pi/6)"),
      KeySpec::real("action.max_acceleration", 3.0)
          .above(0)
          .doc("acceleration bound of the action [m/s^2] (paper: 3)"),
      KeySpec::choice("observation", "paper", {"paper", "kinematics"})
          .doc("paper: Eq. 17 state (42 values); kinematics: highway-env's 5x5 Kinematics"),
      KeySpec::real("observation_behind", 80.0).at_least(0).doc("paper state range behind [m]"),
      KeySpec::real("observation_ahead", 160.0).above(0).doc("paper state range ahead [m]"),
      KeySpec::choice("reward.model", "paper", {"paper", "highway_env"})
          .doc("paper: Eq. 19 without the safety terms; highway_env: highway-v0's reward"),
      KeySpec::real("reward.violation", -10.0).doc("paper: weight of the violation flag"),
      KeySpec::real("reward.target_speed", 18.0).above(0).doc("paper: v* [m/s]"),
      KeySpec::real("reward.min_speed", 5.0).above(0).doc("paper: v_p [m/s]"),
      KeySpec::real("reward.efficiency", 1.0).doc("paper: weight of R_e"),
      KeySpec::real("reward.steering", 0.5).doc("paper: weight of |steering|"),
      KeySpec::real("reward.steering_change", 0.2).doc("paper: weight of |steering change|"),
      KeySpec::real("reward.acceleration", 0.5).doc("paper: weight of |acceleration|"),
      KeySpec::real("reward.acceleration_change", 0.2)
          .doc("paper: weight of |acceleration change|"),
      KeySpec::real("reward.collision", -1.0).doc("highway_env: collision_reward"),
      KeySpec::real("reward.right_lane", 0.1).doc("highway_env: right_lane_reward"),
      KeySpec::real("reward.high_speed", 0.4).doc("highway_env: high_speed_reward"),
      KeySpec::real_list("reward.speed_range", {20.0, 30.0})
          .length(2)
          .doc("highway_env: reward_speed_range [m/s]"),
      KeySpec::real("paper.vc_ratio", 0.3).above(0).doc("traffic density as a V/C ratio"),
      KeySpec::real("paper.capacity", 2000.0).above(0).doc("lane capacity C [vehicles/h/lane]"),
      KeySpec::real_list("paper.speed_range", {15.0, 25.0})
          .length(2)
          .at_least(0)
          .doc("initial speeds U(low, high) of every vehicle [m/s]"),
      KeySpec::real("paper.spawn_behind", 200.0).at_least(0).doc("spawn window behind the ego [m]"),
      KeySpec::real("paper.spawn_ahead", 600.0).above(0).doc("spawn window ahead of the ego [m]"),
      KeySpec::real("paper.min_gap", 10.0)
          .at_least(0)
          .doc("minimum bumper-to-bumper gap at spawn [m]"),
      KeySpec::integer("highway_env.vehicles_count", 20)
          .at_least(0)
          .doc("other vehicles (highway-v0: 50, highway-fast-v0: 20)"),
      KeySpec::real("highway_env.vehicles_density", 1.0).above(0).doc("vehicles_density"),
      KeySpec::real("highway_env.ego_spacing", 1.5).above(0).doc("ego_spacing"),
      KeySpec::integer("highway_env.initial_lane", -1)
          .at_least(-1)
          .doc("initial_lane_id of the ego; -1 = random"),
      KeySpec::boolean("highway_env.others_check_collisions", true)
          .doc("other vehicles collide among themselves (highway-fast-v0: false)"),
  };
}

HighwayConfig read_highway_config(const mthrl::Settings& s) {
  HighwayConfig c;
  c.scenario = s.string("scenario") == "paper" ? Scenario::kPaper : Scenario::kHighwayEnv;
  const std::string& parity = s.string("parity");
  c.parity = parity == "on" || (parity == "auto" && c.scenario == Scenario::kHighwayEnv);
  c.lanes = static_cast<int>(s.integer("lanes"));
  c.lane_width = s.real("lane_width");
  c.road_length = s.real("road_length");
  c.speed_limit = s.real("speed_limit");
  c.simulation_frequency = static_cast<int>(s.integer("simulation_frequency"));
  c.policy_frequency = static_cast<int>(s.integer("policy_frequency"));
  if (c.simulation_frequency % c.policy_frequency != 0) {
    fail(s, "simulation_frequency",
         fmt::format("must be a multiple of policy_frequency ({}), got {}", c.policy_frequency,
                     c.simulation_frequency));
  }
  c.duration = s.real("duration");
  c.terminate_off_road = s.boolean("terminate_off_road");
  c.ego.has_target_speed = !c.parity;
  c.ego.target_speed = s.real("ego_target_speed");
  c.ego.clip_persists = c.parity;
  c.max_steering = s.real("action.max_steering");
  c.max_acceleration = s.real("action.max_acceleration");

  c.observation =
      s.string("observation") == "paper" ? ObservationModel::kPaper : ObservationModel::kKinematics;
  c.paper_observation.behind = s.real("observation_behind");
  c.paper_observation.ahead = s.real("observation_ahead");

  c.reward = s.string("reward.model") == "paper" ? RewardModel::kPaper : RewardModel::kHighwayEnv;
  PaperRewardParams& pr = c.paper_reward;
  pr.violation = s.real("reward.violation");
  pr.target_speed = s.real("reward.target_speed");
  pr.min_speed = s.real("reward.min_speed");
  pr.efficiency = s.real("reward.efficiency");
  pr.steering = s.real("reward.steering");
  pr.steering_change = s.real("reward.steering_change");
  pr.acceleration = s.real("reward.acceleration");
  pr.acceleration_change = s.real("reward.acceleration_change");
  HighwayEnvRewardParams& hr = c.highway_env_reward;
  hr.collision = s.real("reward.collision");
  hr.right_lane = s.real("reward.right_lane");
  hr.high_speed = s.real("reward.high_speed");
  read_range(s, "reward.speed_range", &hr.speed_low, &hr.speed_high);
  if (!(hr.speed_low < hr.speed_high)) fail(s, "reward.speed_range", "low must be < high");
  if (c.reward == RewardModel::kHighwayEnv && !(hr.collision < hr.high_speed + hr.right_lane)) {
    fail(s, "reward.collision", "must be below high_speed + right_lane (the normalisation range)");
  }

  PaperTraffic& pt = c.paper_traffic;
  pt.vc_ratio = s.real("paper.vc_ratio");
  pt.capacity = s.real("paper.capacity");
  read_range(s, "paper.speed_range", &pt.speed_min, &pt.speed_max);
  if (!(pt.speed_max > 0)) fail(s, "paper.speed_range", "the mean speed must be > 0");
  pt.spawn_behind = s.real("paper.spawn_behind");
  pt.spawn_ahead = s.real("paper.spawn_ahead");
  pt.min_gap = s.real("paper.min_gap");
  if (c.scenario == Scenario::kPaper) {
    if (kLength + pt.spawn_behind + pt.spawn_ahead >= c.road_length) {
      fail(s, "paper.spawn_ahead",
           fmt::format("the spawn window ({} m) does not fit on the road ({} m)",
                       pt.spawn_behind + pt.spawn_ahead, c.road_length));
    }
    const int wanted = pt.vehicle_count(c.lanes), room = pt.max_vehicle_count(c.lanes);
    if (wanted > room) {
      fail(s, "paper.vc_ratio",
           fmt::format("V/C {} needs {} vehicles but {} lanes x {} m hold at most {} with "
                       "min_gap {} m",
                       pt.vc_ratio, wanted, c.lanes, pt.spawn_behind + pt.spawn_ahead, room,
                       pt.min_gap));
    }
  }

  HighwayEnvTraffic& ht = c.highway_env_traffic;
  ht.vehicles_count = static_cast<int>(s.integer("highway_env.vehicles_count"));
  ht.vehicles_density = s.real("highway_env.vehicles_density");
  ht.ego_spacing = s.real("highway_env.ego_spacing");
  ht.initial_lane = static_cast<int>(s.integer("highway_env.initial_lane"));
  if (ht.initial_lane >= c.lanes) {
    fail(s, "highway_env.initial_lane",
         fmt::format("must be < lanes ({}), got {}", c.lanes, ht.initial_lane));
  }
  ht.others_check_collisions = s.boolean("highway_env.others_check_collisions");
  return c;
}

}  // namespace highway
