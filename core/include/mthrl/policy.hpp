#pragma once
// Policy: the interface of policy plugins (plugins/policies/*), learned or rule-based, usable at
// either level of the hierarchy. The policies issue refines the learning side (transitions,
// bootstrap targets, state save/load); this is the acting contract the runner relies on.

#include <cstdint>
#include <span>
#include <vector>

#include "mthrl/plugin.hpp"

namespace mthrl {

enum class ActMode { kExplore, kGreedy };

// What a policy outputs: a discrete option (or -1), continuous values, and, for value-based and
// parameterized policies, Q for every option (the safety correction compares them).
struct PolicyOutput {
  int option = -1;
  std::vector<double> continuous;
  std::vector<double> q_values;
};

class MTHRL_API Policy : public PluginObject {
 public:
  ~Policy() override;

  virtual void act(std::span<const float> observation, ActMode mode, PolicyOutput& out) = 0;
};

}  // namespace mthrl
