#include "mthrl/driving/controller_keys.hpp"

namespace mthrl::driving {

const KeyTable<IdmParams>& idm_keys() {
  using P = IdmParams;
  static const KeyTable<P> table = {
      KeySpec::real("comfort_acc_max", &P::comfort_acc_max).above(0).doc("a_max [m/s^2]"),
      KeySpec::real("comfort_acc_min", &P::comfort_acc_min).below(0).doc("-b [m/s^2]"),
      KeySpec::real("distance_wanted", &P::distance_wanted)
          .at_least(0)
          .doc("d0, centre to centre [m]"),
      KeySpec::real("time_wanted", &P::time_wanted).at_least(0).doc("T [s]"),
      KeySpec::real("delta", &P::delta).above(0).doc("acceleration exponent"),
      KeySpec::real("acc_max", &P::acc_max).above(0).doc("|a| clip of IDM [m/s^2]"),
  };
  return table;
}

const KeyTable<StanleyOptions>& stanley_keys() {
  using O = StanleyOptions;
  static const KeyTable<O> table = {
      KeySpec::real("gain", &O::gain).at_least(0).doc("k [1/s]"),
      KeySpec::real("max_steering", &O::max_steering).above(0).doc("Stanley's steering clip [rad]"),
  };
  return table;
}

}  // namespace mthrl::driving
