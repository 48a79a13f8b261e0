#pragma once
// Guidance: the interface of motion-guidance plugins (plugins/guidance/*). The high-level policy
// picks a HighAction (a discrete option plus continuous parameters); the guidance plugin turns it
// into MotionGuidance (path points in the ego's Frenet frame) that the low level tracks, keeps it
// up to date as the ego moves, and encodes it into the low level's extended state.
//
// The cycle, once per high-level step (the paper's Algorithm 1 and Eq. 5):
//
//   HighActionSpace space = guidance.action_space(scene);     // bounds at the current state
//   MotionGuidance g = guidance.build(action, scene);         // Psi(o, a_h)
//   for each low-level step:
//     guidance.encode(g, z_tail);                             // z = (s, G_u)
//     ... env.step(a_l) ...
//     guidance.update(g, scene);                              // G_u; g.observed = Psi^-1(G_u)
//
// A loop that runs for long (the runner) keeps one HighActionSpace and one MotionGuidance and
// uses the forms that write into them, which allocate nothing once their vectors have grown, and
// fuses each later step's update() with its encode():
//
//   guidance.action_space_into(scene, space);
//   guidance.build_into(action, scene, g);
//   guidance.encode(g, z_tail);                               // the first low-level step
//   for each later low-level step:
//     guidance.update_and_encode(g, scene, z_tail);           // update(), then encode()
//
// Frames. Points are Frenet coordinates relative to the ego: x along the reference lane
// (g.frame.lane, the ego's lane at build time), y lateral (positive towards higher lane ids, as
// in scene.hpp), heading relative to the lane's direction. They are fixed in the world: update()
// only re-expresses them about the ego's new position.

#include <span>
#include <string>
#include <vector>

#include "mthrl/bounds.hpp"
#include "mthrl/plugin.hpp"
#include "mthrl/scene.hpp"

namespace mthrl {

// A hybrid high-level action: option k and the parameters of option k only (its block of a
// policy's parameter vector, ParamLayout::slice).
struct HighAction {
  int option = 0;
  std::vector<double> params;
};

// The high-level action space at the current state (Eq. 17): per option, its name and the bounds
// of its parameters (equal bounds mean the parameter is fixed there). The number of options and
// of parameters per option never depends on the state, only the bounds do, so a network's output
// layout is fixed (ParamLayout, param_layout.hpp) and a runner maps a policy's normalised
// parameters onto these bounds per state (Bounds::from_unit).
struct HighActionSpace {
  struct Option {
    std::string name;
    Bounds params;
  };
  std::vector<Option> options;
};

struct PathPoint {
  double x = 0, y = 0;  // ego Frenet frame at the time of the last update
  double heading = 0;   // relative to the reference lane's direction [rad]
  double speed = 0;     // intended speed [m/s], where the representation has one
  double time = 0;      // intended arrival time from the last update [s], where it has one
};

// Where the points of a guidance are expressed: the ego's Frenet coordinates on `lane` at
// simulated time `time` (of the last build or update).
struct FrenetOrigin {
  int lane = 0;
  double s = 0, r = 0;
  double time = 0;
};

struct MotionGuidance {
  HighAction action;    // what was asked (after any clamping or correction)
  HighAction observed;  // the action that the guidance represents now (Eq. 5: Psi^-1(G_u)); its
                        // option becomes "keep" once the ego is in the target lane
  int target_lane = 0;
  PathPoint target;  // the target point, in the same frame as `points`
  std::vector<PathPoint> points;
  FrenetOrigin frame;
};

class MTHRL_API Guidance : public PluginObject {
 public:
  ~Guidance() override;

  // The action space at `scene`, written over `out` (whatever it held), reusing its storage.
  virtual void action_space_into(const DrivingScene& scene, HighActionSpace& out) const = 0;
  // Psi: action -> guidance, written over `out` (whatever it held), reusing its storage; `action`
  // must not be a part of `out`. Each plugin's README documents how it treats an action outside
  // action_space(scene); a NaN or infinite parameter or an unknown option throws
  // std::invalid_argument (`out` is then unspecified), and no built path ever holds a NaN.
  virtual void build_into(const HighAction& action, const DrivingScene& scene,
                          MotionGuidance& out) const = 0;
  // action_space_into() and build_into() into fresh objects.
  HighActionSpace action_space(const DrivingScene& scene) const;
  MotionGuidance build(const HighAction& action, const DrivingScene& scene) const;
  // Psi^-1: the action that `guidance` represents from the ego's current position (for safety
  // correction and relabelling), written over `out`, reusing its storage. `guidance` must be up to
  // date (update()d to this scene). `out` may be guidance.observed itself, so an implementation
  // must not read guidance.observed.
  virtual void inverse_into(const MotionGuidance& guidance, const DrivingScene& scene,
                            HighAction& out) const = 0;
  // inverse_into() into a fresh HighAction.
  HighAction inverse(const MotionGuidance& guidance, const DrivingScene& scene) const;
  // Re-expresses the remaining points in the ego's current frame and relabels
  // `guidance.observed` (Eq. 5).
  virtual void update(MotionGuidance& guidance, const DrivingScene& scene) const = 0;
  // The low level's view of a guidance: a fixed-size vector with every entry in [-1, 1].
  virtual std::size_t encoding_size() const = 0;
  virtual void encode(const MotionGuidance& guidance, std::span<float> out) const = 0;
  // update(guidance, scene), then encode(guidance, out), with the same results and checks; a
  // plugin overrides it to do both in one pass. The default calls the two.
  virtual void update_and_encode(MotionGuidance& guidance, const DrivingScene& scene,
                                 std::span<float> out) const;
};

}  // namespace mthrl
