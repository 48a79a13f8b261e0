// hybrid_quintic: the paper's hybrid motion guidance (o in {-w, 0, +w}, a_h) as quintic path
// points from a Ceres boundary-value problem. See README.md.

#include <memory>

#include "hybrid_quintic_guidance.hpp"
#include "mthrl/guidance/guidance_keys.hpp"

namespace mthrl::hybrid_quintic {

namespace {

std::vector<KeySpec> keys() {
  const BvpOptions d;
  std::vector<KeySpec> k = {
      KeySpec::real("bvp.curvature_weight", d.curvature_weight)
          .at_least(0)
          .doc("weight of the soft curvature bound |kappa| <= 1/R0; 0 turns it off"),
      KeySpec::real("bvp.boundary_weight", d.boundary_weight)
          .above(0)
          .doc("weight of the six boundary conditions"),
      KeySpec::real("bvp.length_weight", d.length_weight)
          .above(0)
          .doc("weight pulling the path length to the requested a_h"),
      KeySpec::integer("bvp.curvature_samples", d.curvature_samples)
          .in_range(1, 1000)
          .doc("curvature residuals per path, evenly spaced in x"),
      KeySpec::integer("bvp.max_iterations", d.max_iterations)
          .in_range(1, 10000)
          .doc("Ceres iterations at most"),
      KeySpec::boolean("bvp.skip_feasible_start", d.skip_feasible_start)
          .doc("return the closed-form start without Ceres when no soft residual is active"),
  };
  guidance::append_keys(k, guidance::path_keys());
  guidance::append_keys(k, guidance::distance_bound_keys());
  return k;
}

std::unique_ptr<PluginObject> create(const Settings& s) {
  Options o;
  o.sampling = guidance::read_sampling(s);
  o.encoding = guidance::read_encoding(s);
  o.bounds = guidance::read_distance_bounds(s);
  o.bvp.curvature_weight = s.real("bvp.curvature_weight");
  o.bvp.boundary_weight = s.real("bvp.boundary_weight");
  o.bvp.length_weight = s.real("bvp.length_weight");
  o.bvp.curvature_samples = static_cast<int>(s.integer("bvp.curvature_samples"));
  o.bvp.max_iterations = static_cast<int>(s.integer("bvp.max_iterations"));
  o.bvp.skip_feasible_start = s.boolean("bvp.skip_feasible_start");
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
                                  keys(),
                                  create,
                                  {}};
  return d;
}

}  // namespace mthrl::hybrid_quintic

MTHRL_PLUGIN(mthrl::hybrid_quintic::describe)
