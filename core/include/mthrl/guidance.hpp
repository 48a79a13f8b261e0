#pragma once
// Guidance: the interface of motion-guidance plugins (plugins/guidance/*). The high-level policy
// picks a HighAction (a discrete option plus continuous parameters); the guidance plugin turns it
// into MotionGuidance (path points in the ego's Frenet frame) that the low level tracks, keeps it
// up to date as the ego moves, and encodes it into the low level's extended state.

#include <span>
#include <vector>

#include "mthrl/plugin.hpp"
#include "mthrl/scene.hpp"

namespace mthrl {

// A hybrid high-level action: option k and the parameters of option k.
struct HighAction {
  int option = 0;
  std::vector<double> params;
};

// The high-level action space at the current state: per option, the bounds of its parameters.
struct HighActionSpace {
  struct Option {
    std::vector<double> low;
    std::vector<double> high;
  };
  std::vector<Option> options;
};

struct PathPoint {
  double x = 0, y = 0;  // ego Frenet frame at the time of the last update
  double heading = 0;
  double speed = 0;  // intended speed, where the representation has one
  double time = 0;   // intended arrival time from the last update, where it has one
};

struct MotionGuidance {
  HighAction action;   // what was asked (after any correction)
  int observed_option = 0;  // relabelled after the ego reaches the target lane
  int target_lane = 0;
  PathPoint target;
  std::vector<PathPoint> points;
};

class MTHRL_API Guidance : public PluginObject {
 public:
  ~Guidance() override;

  virtual HighActionSpace action_space(const DrivingScene& scene) const = 0;
  virtual MotionGuidance build(const HighAction& action, const DrivingScene& scene) const = 0;
  // Re-expresses the remaining points in the ego's current frame.
  virtual void update(MotionGuidance& guidance, const DrivingScene& scene) const = 0;
  virtual std::size_t encoding_size() const = 0;
  virtual void encode(const MotionGuidance& guidance, std::span<float> out) const = 0;
};

}  // namespace mthrl
