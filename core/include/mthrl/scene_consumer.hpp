#pragma once
// SceneConsumer: a policy that acts on the driving scene and the current guidance instead of its
// observation vector. Rule-based controllers (plugins/policies/rule) need exact positions, lane
// geometry and the path points, which a normalised observation does not carry; rather than
// decoding them back out of it, the runner hands the controller read-only views of both:
//
//   if (auto* c = dynamic_cast<SceneConsumer*>(policy)) c->bind_scene(&env.scene(), &guidance);
//   ...
//   policy->act(z, mode, out);   // reads env.scene() and `guidance` as they are now
//
// The pointers are bound once and must stay valid while act() is called: the runner keeps one
// MotionGuidance slot and rebuilds / update()s it in place, so every act() sees the guidance of
// the current high-level step, up to date with the ego. `guidance` may be null for a flat method
// (no high level); each consumer documents what it does then.

#include "mthrl/export.hpp"
#include "mthrl/guidance.hpp"
#include "mthrl/scene.hpp"

namespace mthrl {

class MTHRL_API SceneConsumer {
 public:
  virtual ~SceneConsumer();
  virtual void bind_scene(const DrivingScene* scene, const MotionGuidance* guidance) = 0;
};

}  // namespace mthrl
