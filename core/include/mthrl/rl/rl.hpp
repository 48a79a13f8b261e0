#pragma once
// The shared RL utilities in one include: seeded RNG streams, schedules, noise, epsilon-greedy,
// replay buffer and the Experience that feeds it, n-step returns, running normalisation,
// target-network sync, training cadence, network/optimiser keys and the binary state of
// save_state/load_state.

#include "mthrl/rl/epsilon_greedy.hpp"
#include "mthrl/rl/experience.hpp"
#include "mthrl/rl/n_step.hpp"
#include "mthrl/rl/net_keys.hpp"
#include "mthrl/rl/noise.hpp"
#include "mthrl/rl/replay_buffer.hpp"
#include "mthrl/rl/rng.hpp"
#include "mthrl/rl/running_stats.hpp"
#include "mthrl/rl/schedule.hpp"
#include "mthrl/rl/state_io.hpp"
#include "mthrl/rl/target_sync.hpp"
#include "mthrl/rl/train_cadence.hpp"
