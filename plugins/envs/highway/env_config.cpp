#include "env_config.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

namespace highway {
namespace {

using mthrl::BoundKey;
using mthrl::KeySpec;
using mthrl::KeyTable;

// A [low, high] list bound to two fields of T.
template <class T>
BoundKey<T> range_key(const std::string& name, double T::*low, double T::*high) {
  return KeySpec::real_list<T>(
             name,
             [low, high](const T& o) {
               return std::vector<double>{o.*low, o.*high};
             },
             [low, high](T& o, std::vector<double> r) {
               o.*low = r[0];
               o.*high = r[1];
             })
      .length(2);
}

// The rule of a range_key: low <= high.
template <class T>
typename KeyTable<T>::Rule ordered(double T::*low, double T::*high) {
  return [low, high](const T& o) {
    if (o.*low <= o.*high) return std::string();
    return fmt::format("must be [low, high] with low <= high, got [{}, {}]", o.*low, o.*high);
  };
}

KeyTable<HighwayEnvRewardParams> highway_env_reward_keys() {
  using O = HighwayEnvRewardParams;
  KeyTable<O> t = {
      KeySpec::real("collision", &O::collision).doc("highway_env: collision_reward"),
      KeySpec::real("right_lane", &O::right_lane).doc("highway_env: right_lane_reward"),
      KeySpec::real("high_speed", &O::high_speed).doc("highway_env: high_speed_reward"),
      range_key("speed_range", &O::speed_low, &O::speed_high)
          .doc("highway_env: reward_speed_range [m/s]"),
  };
  t.check("speed_range", ordered(&O::speed_low, &O::speed_high));
  t.check("speed_range", [](const O& o) {
    return o.speed_low < o.speed_high ? std::string() : std::string("low must be < high");
  });
  return t;
}

KeyTable<PaperTraffic> paper_traffic_keys() {
  using O = PaperTraffic;
  KeyTable<O> t = {
      KeySpec::real("vc_ratio", &O::vc_ratio).above(0).doc("traffic density as a V/C ratio"),
      KeySpec::real("capacity", &O::capacity).above(0).doc("lane capacity C [vehicles/h/lane]"),
      range_key("speed_range", &O::speed_min, &O::speed_max)
          .at_least(0)
          .doc("initial speeds U(low, high) of every vehicle [m/s]"),
      KeySpec::real("spawn_behind", &O::spawn_behind)
          .at_least(0)
          .doc("spawn window behind the ego [m]"),
      KeySpec::real("spawn_ahead", &O::spawn_ahead)
          .above(0)
          .doc("spawn window ahead of the ego [m]"),
      KeySpec::real("min_gap", &O::min_gap)
          .at_least(0)
          .doc("minimum bumper-to-bumper gap at spawn [m]"),
  };
  t.check("speed_range", ordered(&O::speed_min, &O::speed_max));
  t.check("speed_range", [](const O& o) {
    return o.speed_max > 0 ? std::string() : std::string("the mean speed must be > 0");
  });
  return t;
}

KeyTable<HighwayEnvTraffic> highway_env_traffic_keys() {
  using O = HighwayEnvTraffic;
  return {
      KeySpec::integer("vehicles_count", &O::vehicles_count)
          .at_least(0)
          .doc("other vehicles (highway-v0: 50, highway-fast-v0: 20)"),
      KeySpec::real("vehicles_density", &O::vehicles_density).above(0).doc("vehicles_density"),
      KeySpec::real("ego_spacing", &O::ego_spacing).above(0).doc("ego_spacing"),
      KeySpec::integer("initial_lane", &O::initial_lane)
          .at_least(-1)
          .doc("initial_lane_id of the ego; -1 = random"),
      KeySpec::boolean("others_check_collisions", &O::others_check_collisions)
          .doc("other vehicles collide among themselves (highway-fast-v0: false)"),
  };
}

// The combinations of keys that cannot work, each reported at the key named first.
void add_combination_rules(KeyTable<HighwayConfig>& t) {
  using C = HighwayConfig;
  t.check("reward.collision", [](const C& c) {
    const HighwayEnvRewardParams& r = c.highway_env_reward;
    if (c.reward != RewardModel::kHighwayEnv || r.collision < r.high_speed + r.right_lane) {
      return std::string();
    }
    return std::string("must be below high_speed + right_lane (the normalisation range)");
  });
  t.check("paper.spawn_ahead", [](const C& c) {
    const PaperTraffic& p = c.paper_traffic;
    if (c.scenario != Scenario::kPaper ||
        kLength + p.spawn_behind + p.spawn_ahead < c.road_length) {
      return std::string();
    }
    return fmt::format("the spawn window ({} m) does not fit on the road ({} m)",
                       p.spawn_behind + p.spawn_ahead, c.road_length);
  });
  t.check("paper.vc_ratio", [](const C& c) {
    const PaperTraffic& p = c.paper_traffic;
    const int wanted = p.vehicle_count(c.lanes), room = p.max_vehicle_count(c.lanes);
    if (c.scenario != Scenario::kPaper || wanted <= room) return std::string();
    return fmt::format(
        "V/C {} needs {} vehicles but {} lanes x {} m hold at most {} with min_gap {} m",
        p.vc_ratio, wanted, c.lanes, p.spawn_behind + p.spawn_ahead, room, p.min_gap);
  });
  t.check("highway_env.initial_lane", [](const C& c) {
    const int lane = c.highway_env_traffic.initial_lane;
    if (lane < c.lanes) return std::string();
    return fmt::format("must be < lanes ({}), got {}", c.lanes, lane);
  });
}

KeyTable<HighwayConfig> make_highway_keys() {
  using C = HighwayConfig;
  KeyTable<C> t = {
      KeySpec::choice("scenario", &C::scenario,
                      {{"paper", Scenario::kPaper}, {"highway_env", Scenario::kHighwayEnv}})
          .doc("initial traffic: the paper's (ahead and behind, V/C density) or highway-env's "
               "create_random"),
      KeySpec::choice("parity", &C::parity,
                      {{"auto", Parity::kAuto}, {"on", Parity::kOn}, {"off", Parity::kOff}})
          .doc("highway-env quirks (ego without target speed, persisting speed clip); auto = on "
               "for scenario highway_env, off for paper"),
      KeySpec::integer("lanes", &C::lanes).at_least(1).doc("number of lanes"),
      KeySpec::real("lane_width", &C::lane_width).above(0).doc("lane width [m]"),
      KeySpec::real("road_length", &C::road_length).above(0).doc("road length [m]"),
      KeySpec::real("speed_limit", &C::speed_limit).above(0).doc("speed limit of every lane [m/s]"),
      KeySpec::integer("simulation_frequency", &C::simulation_frequency)
          .at_least(1)
          .doc("simulation frames per second"),
      KeySpec::integer("policy_frequency", &C::policy_frequency)
          .at_least(1)
          .doc("control steps per second (step() advances 1/policy_frequency s)"),
      KeySpec::real("duration", &C::duration).above(0).doc("episode time limit (truncation) [s]"),
      KeySpec::boolean("terminate_off_road", &C::terminate_off_road)
          .doc("leaving the road ends the episode (highway-env: false)"),
  };
  t.check("simulation_frequency", [](const C& c) {
    if (c.simulation_frequency % c.policy_frequency == 0) return std::string();
    return fmt::format("must be a multiple of policy_frequency ({}), got {}", c.policy_frequency,
                       c.simulation_frequency);
  });
  t.include(&C::ego, KeyTable<EgoModel>{
                         KeySpec::real("ego_target_speed", &EgoModel::target_speed)
                             .above(0)
                             .doc("the ego's target speed other vehicles' MOBIL assumes when "
                                  "parity is off [m/s]"),
                     });
  t.include("action", &C::action, mthrl::driving::action_box_keys());
  t.add(KeySpec::choice(
            "observation", &C::observation,
            {{"paper", ObservationModel::kPaper}, {"kinematics", ObservationModel::kKinematics}})
            .doc("paper: Eq. 19 state (42 values); kinematics: highway-env's 5x5 Kinematics"));
  t.include(&C::paper_observation, mthrl::driving::paper_observation_keys());
  t.add(KeySpec::choice("reward.model", &C::reward,
                        {{"paper", RewardModel::kPaper}, {"highway_env", RewardModel::kHighwayEnv}})
            .doc("paper: Eq. 20 without the safety terms; highway_env: highway-v0's reward"));
  t.include("reward", &C::paper_reward, mthrl::driving::paper_reward_keys());
  t.include("reward", &C::highway_env_reward, highway_env_reward_keys());
  t.include("paper", &C::paper_traffic, paper_traffic_keys());
  t.include("highway_env", &C::highway_env_traffic, highway_env_traffic_keys());
  add_combination_rules(t);
  return t;
}

}  // namespace

const KeyTable<HighwayConfig>& highway_keys() {
  static const KeyTable<HighwayConfig> table = make_highway_keys();
  return table;
}

HighwayConfig read_highway_config(const mthrl::Settings& settings) {
  HighwayConfig c = highway_keys().read(settings);
  c.ego.has_target_speed = !c.parity_on();
  c.ego.clip_persists = c.parity_on();
  return c;
}

}  // namespace highway
