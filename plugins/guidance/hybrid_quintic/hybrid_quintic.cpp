// hybrid_quintic: the paper's hybrid motion guidance (o in {-w, 0, +w}, a_h) as quintic path
// points from a Ceres boundary-value problem. See README.md.

#include <memory>

#include "hybrid_quintic_guidance.hpp"
#include "mthrl/guidance/guidance_keys.hpp"

namespace mthrl::hybrid_quintic {

namespace {

const KeyTable<Options>& keys() {
  static const KeyTable<Options> table = [] {
    KeyTable<Options> t;
    t.include("bvp", &Options::bvp,
              KeyTable<BvpOptions>{
                  KeySpec::real("curvature_weight", &BvpOptions::curvature_weight)
                      .at_least(0)
                      .doc("weight of the soft curvature bound |kappa| <= 1/R0; 0 turns it off"),
                  KeySpec::real("boundary_weight", &BvpOptions::boundary_weight)
                      .above(0)
                      .doc("weight of the six boundary conditions"),
                  KeySpec::real("length_weight", &BvpOptions::length_weight)
                      .above(0)
                      .doc("weight pulling the path length to the requested a_h"),
                  KeySpec::integer("curvature_samples", &BvpOptions::curvature_samples)
                      .in_range(1, 1000)
                      .doc("curvature residuals per path, evenly spaced in x"),
                  KeySpec::integer("max_iterations", &BvpOptions::max_iterations)
                      .in_range(1, 10000)
                      .doc("Ceres iterations at most"),
                  KeySpec::boolean("skip_feasible_start", &BvpOptions::skip_feasible_start)
                      .doc("return the closed-form start without Ceres when no soft residual is "
                           "active"),
              });
    t.include(guidance::bounded_path_keys<Options>());
    t.include(KeyTable<Options>{
        KeySpec::boolean("acceleration_parameter", &Options::acceleration_parameter)
            .doc("RL-PTA: each option also carries an acceleration the low level executes"),
        KeySpec::real("max_acceleration", &Options::max_acceleration)
            .above(0)
            .doc("bound of that acceleration [m/s^2]"),
    });
    return t;
  }();
  return table;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  Options o = keys().read(s);
  // The BVP's curvature bound and shortest path are the distance bounds'.
  o.bvp.min_turning_radius = o.bounds.min_turning_radius;
  o.bvp.min_length = o.bounds.floor;
  return std::make_unique<HybridQuinticGuidance>(o);
}

}  // namespace

const PluginDescriptor& describe() {
  static const PluginDescriptor d{PluginKind::kGuidance,
                                  "hybrid_quintic",
                                  "1.0.0",
                                  "hybrid (lane option, distance) guidance: Ceres quintic path",
                                  keys().specs(),
                                  create,
                                  {}};
  return d;
}

}  // namespace mthrl::hybrid_quintic

MTHRL_PLUGIN(mthrl::hybrid_quintic::describe)
