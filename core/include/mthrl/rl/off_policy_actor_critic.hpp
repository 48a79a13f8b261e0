#pragma once
// OffPolicyActorCritic: what the off-policy actor-critic learners for continuous actions (td3,
// sac) have in common, as a base class. It owns the actor and its Adam, the critic ensemble, the
// tagged replay, the unit action box, the explore and replay RNG streams and the counters, and
// runs the parts that are the same in every such learner:
//
//   act       uniform unit actions for the first replay.train.start explored transitions (warm-up),
//             then the learner's act_unit(); scaled to the setup's bounds
//   observe   the transition into the replay, its action mapped to the unit box
//   update    replay.train.due() times: sample a batch, compute_targets(), train_critics(), then
//             the learner's improve_policy()
//   targets   y = r + gamma^n (1 - d) V with V = min_i Q_i'(z', a') (the learner's a' and
//             correction), and the two BootstrapHook seams around it (mthrl/bootstrap_target.hpp)
//   state     the shared fields below, then the learner's own (visit_more)
//
// Writing a learner: derive its options from ActorCriticOptions (actor_critic_options.hpp, which
// also has the shared config keys), derive the learner from this class, pass the options, a
// name and the number of critics to its constructor, and supply
//
//   actor_spec(obs, actions)     the actor's whole MlpSpec: options.actor holds the hidden part;
//                                add sizes and the output activation (rl::sized_network)
//   setup_more(setup)            its own members; called at the end of setup(), when actor()
//                                and critics() exist
//   act_unit(tape, z, mode, u)   after warm-up: the unit action for observation z (1 x obs, on
//                                `tape`) into u, in [-1, 1]; explore noise from explore_rng()
//   next_actions(tape, z', a')   the target policy's unit actions at z' (B x obs) into a'
//   target_actions(tape, z, a)   the same without any noise (TargetPolicy::target_decide)
//   improve_policy(batch)        after each critic step: its actor step (actor_step() does the
//                                frozen-critic Adam step) and target syncs; returns the actor
//                                loss, or nothing when it skipped the actor (TD3's delay)
//   visit_more(v)                its own state fields (rl/state_io.hpp), listed once
//
// and optionally correct_next_value(V) (SAC: V -= alpha log pi(a'|z')) and add_stats(values).
// td3 and sac (plugins/policies/) are the worked examples.
//
// Determinism: the base draws from its streams in a fixed order (the "init" stream: actor, then
// critics; "explore": warm-up actions and whatever act_unit() takes from explore_rng();
// "replay": batches). A learner's other draws go to streams of its own, listed in visit_more(),
// so that a run and its resume stay bit-identical.
//
// State fields: "actor", "actor_adam", "critics", "replay", "rng/explore", "rng/replay",
// "observed", "critic_updates", then the learner's. A failed load_state changes nothing.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mthrl/action_value.hpp"
#include "mthrl/bootstrap_target.hpp"
#include "mthrl/export.hpp"
#include "mthrl/nn/nn.hpp"
#include "mthrl/policy.hpp"
#include "mthrl/rl/action_scaling.hpp"
#include "mthrl/rl/actor_critic_options.hpp"
#include "mthrl/rl/critic_ensemble.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/rl/state_io.hpp"
#include "mthrl/rl/tagged_replay.hpp"
#include "mthrl/target_policy.hpp"

namespace mthrl::rl {

class MTHRL_API OffPolicyActorCritic : public Policy,
                                       public BootstrapTarget,
                                       public TargetPolicy,
                                       public ActionValueQuery {
 public:
  // Throws std::invalid_argument without observations or a continuous action, or with options.
  void setup(const PolicySetup& setup) final;
  void act(std::span<const float> observation, ActMode mode, PolicyOutput& out) final;
  void observe(const Transition& transition) final;
  UpdateStats update() final;
  bool learns() const final { return true; }
  void save_state(std::ostream& out) const final;
  void load_state(std::istream& in) final;
  void visit_state(StateVisitor& v);
  void set_bootstrap_hook(BootstrapHook hook) final { hook_ = std::move(hook); }
  std::int64_t replay_capacity() const final { return options_.replay.buffer_size; }
  // The target policy's action (target_actions()), scaled to the setup's bounds, and
  // min_i Q_i' of it; option -1.
  void target_decide(const nn::Matrix& observations, TargetDecisions& out) final;
  // min_i Q_i(z, a) of the online critics for each given action.
  void action_values(std::span<const float> observation, std::span<const double> actions,
                     std::span<double> values) final;

  // ---- The shared pieces of a gradient step, public for tests ----
  const TaggedBatch& sample_batch();
  // y for `batch` (B x 1).
  void compute_targets(const TaggedBatch& batch, nn::Matrix& y);
  // One Adam step of the critics towards y; returns their loss before it.
  double train_critics(const TaggedBatch& batch, const nn::Matrix& y);

  nn::Mlp& actor() { return *actor_; }
  CriticEnsemble& critics() { return *critics_; }
  const CriticEnsemble& critics() const { return *critics_; }
  std::int64_t observed() const { return observed_; }

 protected:
  // `name` prefixes error messages ("td3: act() before setup()").
  OffPolicyActorCritic(const ActorCriticOptions& options, std::string name, int critics);

  virtual nn::MlpSpec actor_spec(int observation_size, int action_size) const = 0;
  virtual void setup_more(const PolicySetup& setup) = 0;
  virtual void act_unit(nn::Tape& tape, nn::Var observation, ActMode mode,
                        std::span<float> unit) = 0;
  virtual void next_actions(nn::Tape& tape, const nn::Matrix& next_observation,
                            nn::Matrix& next_action) = 0;
  // The deterministic target policy's unit actions at `observation` (B x obs): no exploration
  // and no target smoothing; it must not draw from any random stream.
  virtual void target_actions(nn::Tape& tape, const nn::Matrix& observation,
                              nn::Matrix& action) = 0;
  // compute_targets() runs it on V = min_i Q_i'(z', a') before the hook's rewrite_next_value.
  // The target tape has been cleared since next_actions(): keep what it needs as matrices.
  virtual void correct_next_value(nn::Matrix& next_value);
  virtual std::optional<double> improve_policy(const TaggedBatch& batch) = 0;
  // Appended to UpdateStats::values after critic_loss and actor_loss.
  virtual void add_stats(std::vector<std::pair<std::string, double>>& values) const;
  virtual void visit_more(StateVisitor& v) = 0;

  // One Adam step of the actor (clipped by actor_grad_clip) on loss(tape, z), z the batch's
  // observations on `tape`, with the critics frozen; returns the loss before the step. The
  // tape keeps its values until the next actor_step().
  double actor_step(const TaggedBatch& batch,
                    const std::function<nn::Var(nn::Tape& tape, nn::Var z)>& loss);

  int action_size() const { return action_size_; }
  Rng& explore_rng() { return explore_rng_; }
  std::int64_t critic_updates() const { return critic_updates_; }
  const nn::Adam& actor_optimizer() const { return *actor_adam_; }

 private:
  void require_setup(const char* call) const;

  ActorCriticOptions options_;
  std::string name_;
  int critic_count_;
  ActionScaling scaling_;
  int action_size_ = 0;
  std::optional<nn::Mlp> actor_;
  std::unique_ptr<nn::Adam> actor_adam_;
  std::unique_ptr<CriticEnsemble> critics_;
  std::unique_ptr<TaggedReplay> replay_;
  Rng explore_rng_, replay_rng_;
  BootstrapHook hook_;
  std::int64_t observed_ = 0;
  std::int64_t critic_updates_ = 0;

  // Scratch kept across steps (no allocation in the steady state).
  nn::Tape act_tape_, target_tape_, critic_tape_, actor_tape_, decide_tape_, value_tape_;
  TaggedBatch batch_;
  nn::Matrix next_obs_, next_action_, next_value_, discount_, y_, act_in_, decide_action_;
  std::vector<double> decide_physical_;
  nn::Matrix value_observation_, value_action_;
  std::vector<float> unit_;
};

}  // namespace mthrl::rl
