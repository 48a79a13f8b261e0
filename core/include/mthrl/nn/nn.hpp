#pragma once
// The whole nn library in one include: the tape and ops, the MLP, optimisers, schedules,
// clipping, target updates, initialisers and checkpoints. docs/nn.md is the guide.

#include "mthrl/nn/activation.hpp"
#include "mthrl/nn/adam.hpp"
#include "mthrl/nn/archive.hpp"
#include "mthrl/nn/grad_clip.hpp"
#include "mthrl/nn/init.hpp"
#include "mthrl/nn/lr_schedule.hpp"
#include "mthrl/nn/matrix.hpp"
#include "mthrl/nn/mlp.hpp"
#include "mthrl/nn/ops.hpp"
#include "mthrl/nn/optimizer.hpp"
#include "mthrl/nn/parameter.hpp"
#include "mthrl/nn/sgd.hpp"
#include "mthrl/nn/tape.hpp"
#include "mthrl/nn/target_update.hpp"
