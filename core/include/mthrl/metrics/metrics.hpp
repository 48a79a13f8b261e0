#pragma once
// The metrics of the paper's Table II: per-episode accumulation, statistics over episodes and
// seeds, and the episodes.csv, steps.csv and table.{md,csv,tex} writers. docs/metrics.md gives
// the definitions.

#include "mthrl/metrics/episode_log.hpp"
#include "mthrl/metrics/episode_metrics.hpp"
#include "mthrl/metrics/episode_summary.hpp"
#include "mthrl/metrics/result_table.hpp"
#include "mthrl/metrics/statistics.hpp"
#include "mthrl/metrics/step_distributions.hpp"
#include "mthrl/metrics/step_log.hpp"
