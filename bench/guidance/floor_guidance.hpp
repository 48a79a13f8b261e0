#pragma once
// A lower bound for the share benchmark: the least per-step work that ANY guidance of g = 21
// path points with this encoding (3 option values, 3 target values, x/y/heading per point) must
// do in the acting loop. Hand-written, not a plugin. Its points stay fixed in the build frame as
// floats laid out exactly like the encoding, so an update is one Frenet query of the ego and the
// encoding is a single contiguous, vectorised shift-and-scale pass over 66 floats. It samples no
// path (the points are a straight line), checks nothing, drops no passed point and relabels
// nothing: a real guidance does all of that and more. Whatever share of the control step this
// floor costs, no implementation can go below it.

#include <algorithm>
#include <array>

#include "mthrl/guidance.hpp"

namespace mthrl_bench {

class FloorGuidance : public mthrl::Guidance {
 public:
  static constexpr int kPoints = 21;
  static constexpr int kOptions = 3;
  static constexpr int kValues = 3 + 3 * kPoints;  // target, then the points

  void action_space_into(const mthrl::DrivingScene& scene,
                         mthrl::HighActionSpace& out) const override {
    const double speed = scene.ego().speed;
    out.options.resize(kOptions);
    for (auto& option : out.options) {
      option.params.low.assign(1, speed);
      option.params.high.assign(1, 4 * speed);
    }
  }

  void build_into(const mthrl::HighAction& action, const mthrl::DrivingScene& scene,
                  mthrl::MotionGuidance& out) const override {
    const mthrl::VehicleState& ego = scene.ego();
    const mthrl::Frenet f = scene.to_frenet(ego.lane, ego.x, ego.y);
    out.frame = {ego.lane, f.s, f.r, scene.time()};
    out.observed.option = action.option;
    const auto distance = static_cast<float>(action.params[0]);
    values_ = {distance, 0, 0};  // the target (x, y, speed)
    for (int j = 0; j < kPoints; ++j) {
      values_[3 + 3 * j] = distance * static_cast<float>(j) / (kPoints - 1);
    }
  }

  void inverse_into(const mthrl::MotionGuidance& g, const mthrl::DrivingScene&,
                    mthrl::HighAction& out) const override {
    out = g.observed;
  }
  void update(mthrl::MotionGuidance&, const mthrl::DrivingScene&) const override {}
  std::size_t encoding_size() const override { return kOptions + kValues; }
  void encode(const mthrl::MotionGuidance& g, std::span<float> out) const override {
    write(g, 0, 0, out);
  }

  void update_and_encode(mthrl::MotionGuidance& g, const mthrl::DrivingScene& scene,
                         std::span<float> out) const override {
    const mthrl::VehicleState& ego = scene.ego();
    const mthrl::Frenet f = scene.to_frenet(g.frame.lane, ego.x, ego.y);
    write(g, static_cast<float>(f.s - g.frame.s), static_cast<float>(f.r - g.frame.r), out);
  }

 private:
  // Per encoded value: how much of the ego's longitudinal and lateral shift it loses, and its
  // scale (x 1/100 m, y 1/8 m, heading 4/pi, speed 1/40).
  struct Pattern {
    std::array<float, kValues> x{}, y{}, scale{};
    Pattern() {
      for (int i = 0; i < kValues; ++i) {
        x[i] = i % 3 == 0 ? 1.0f : 0.0f;
        y[i] = i % 3 == 1 ? 1.0f : 0.0f;
        scale[i] = i % 3 == 0 ? 0.01f : (i % 3 == 1 ? 0.125f : (i < 3 ? 0.025f : 1.27f));
      }
    }
  };

  void write(const mthrl::MotionGuidance& g, float ds, float dr, std::span<float> out) const {
    static const Pattern pattern;
    std::fill(out.begin(), out.begin() + kOptions, 0.0f);
    out[g.observed.option] = 1;
    float* o = out.data() + kOptions;
    for (int i = 0; i < kValues; ++i) {
      const float v = (values_[i] - ds * pattern.x[i] - dr * pattern.y[i]) * pattern.scale[i];
      o[i] = std::clamp(v, -1.0f, 1.0f);
    }
  }

  // The target and the points in the build frame, laid out as the encoding. Mutable: the
  // interface's objects are the plugins' values; this bound keeps its own (one per loop).
  alignas(64) mutable std::array<float, kValues> values_{};
};

}  // namespace mthrl_bench
