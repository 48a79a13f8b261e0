#include "highd_config.hpp"

#include <fmt/format.h>

namespace highd {
namespace {

using mthrl::KeySpec;
using mthrl::KeyTable;

KeyTable<HighdConfig> make_highd_keys() {
  using C = HighdConfig;
  KeyTable<C> t = {
      KeySpec::string("path", &C::path)
          .doc("directory of highD recordings (XX_tracks.csv, XX_tracksMeta.csv, "
               "XX_recordingMeta.csv)"),
      KeySpec::integer("recording", &C::recording)
          .at_least(0)
          .doc("recording id; 0 = sample among every recording of the directory"),
      KeySpec::integer("ego", &C::ego)
          .at_least(-1)
          .doc("ego track id (needs a recording id); -1 = sample a full traversal with the seed"),
      KeySpec::choice(
          "ego_class", &C::ego_class,
          {{"car", EgoClass::kCar}, {"truck", EgoClass::kTruck}, {"any", EgoClass::kAny}})
          .doc("vehicle class of a sampled ego"),
      KeySpec::real("min_traversal", &C::min_traversal)
          .at_least(0)
          .doc("a sampled ego's traveledDistance at least (a full traversal) [m]"),
      KeySpec::boolean("reactive", &C::reactive)
          .doc("a logged vehicle switches to IDM once the ego is closer than its desired gap"),
      KeySpec::integer("simulation_frequency", &C::simulation_frequency)
          .at_least(1)
          .doc("ego integration steps per second"),
      KeySpec::integer("policy_frequency", &C::policy_frequency)
          .at_least(1)
          .doc("control steps per second (step() advances 1/policy_frequency s)"),
      KeySpec::real("speed_limit", &C::speed_limit)
          .above(0)
          .doc("speed limit of every lane when the recording has none (speedLimit -1) [m/s]"),
      KeySpec::real("duration", &C::duration).above(0).doc("episode time limit [s]"),
      KeySpec::boolean("terminate_off_road", &C::terminate_off_road)
          .doc("leaving the road ends the episode"),
      KeySpec::integer("cached_recordings", &C::cached_recordings)
          .at_least(1)
          .doc("recordings kept loaded at once (about 60 MB each for 17 minutes)"),
  };
  using Idm = mthrl::driving::IdmParams;
  t.include("idm", &C::idm,
            KeyTable<Idm>{
                KeySpec::real("time_wanted", &Idm::time_wanted)
                    .above(0)
                    .doc("reactive: IDM time headway T [s]"),
                KeySpec::real("distance_wanted", &Idm::distance_wanted)
                    .at_least(0)
                    .doc("reactive: IDM jam distance d0, centre to centre [m]"),
            });
  t.include("action", &C::action, mthrl::driving::action_box_keys());
  t.include(&C::observation, mthrl::driving::paper_observation_keys());
  t.add(KeySpec::real("observation_road_length", &C::observation_road_length)
            .above(0)
            .doc("x extent of the normalised observation (the highway env's road_length) [m]"));
  t.include("reward", &C::reward, mthrl::driving::paper_reward_keys());
  t.check("simulation_frequency", [](const C& c) {
    if (c.simulation_frequency % c.policy_frequency == 0) return std::string();
    return fmt::format("must be a multiple of policy_frequency ({}), got {}", c.policy_frequency,
                       c.simulation_frequency);
  });
  t.check("path", [](const C& c) {
    return c.path.empty() ? std::string("must name a directory of highD recordings")
                          : std::string();
  });
  t.check("ego", [](const C& c) {
    if (c.ego < 0 || c.recording > 0) return std::string();
    return std::string("an ego track id needs a recording id (recording: N)");
  });
  return t;
}

}  // namespace

const KeyTable<HighdConfig>& highd_keys() {
  static const KeyTable<HighdConfig> table = make_highd_keys();
  return table;
}

HighdConfig read_highd_config(const mthrl::Settings& settings) {
  return highd_keys().read(settings);
}

}  // namespace highd
