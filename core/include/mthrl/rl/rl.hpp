#pragma once
// The shared RL utilities in one include: seeded RNG streams, schedules, noise, epsilon-greedy,
// replay buffer and the Experience that feeds it, n-step returns, on-policy rollouts with GAE,
// running normalisation, target-network sync, training cadence, network/optimiser keys, the
// binary state of save_state/load_state, and the pieces the continuous learners share (action
// scaling, critic ensembles, tagged replay, their OffPolicyActorCritic base). The capability
// interfaces a runner finds by dynamic_cast live beside policy.hpp (scene_consumer.hpp,
// bootstrap_target.hpp).

#include "mthrl/rl/action_scaling.hpp"
#include "mthrl/rl/actor_critic_options.hpp"
#include "mthrl/rl/critic_ensemble.hpp"
#include "mthrl/rl/epsilon_greedy.hpp"
#include "mthrl/rl/experience.hpp"
#include "mthrl/rl/n_step.hpp"
#include "mthrl/rl/net_keys.hpp"
#include "mthrl/rl/noise.hpp"
#include "mthrl/rl/off_policy_actor_critic.hpp"
#include "mthrl/rl/replay_buffer.hpp"
#include "mthrl/rl/replay_options.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/rl/rollout_buffer.hpp"
#include "mthrl/rl/running_stats.hpp"
#include "mthrl/rl/schedule.hpp"
#include "mthrl/rl/state_io.hpp"
#include "mthrl/rl/tagged_replay.hpp"
#include "mthrl/rl/target_sync.hpp"
#include "mthrl/rl/train_cadence.hpp"
#include "mthrl/scene_consumer.hpp"
