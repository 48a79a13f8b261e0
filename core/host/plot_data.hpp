#pragma once
// The data of `mthrl plot`'s figures, from a run directory or a sweep's: the training curves of
// Fig. 3 (progress.csv), the joint distributions of Figs. 4-5 and the TTC distributions of Fig. 6
// (the test episodes' distributions.csv, which `mthrl eval` bins from its steps). Each figure's
// data goes to a whitespace-separated .dat file that its gnuplot script reads.

#include <filesystem>
#include <string>
#include <vector>

#include "mthrl/metrics/step_distributions.hpp"

namespace mthrl::host::plot {

// The runs of one method (a sweep's rows; one run for a run directory).
struct MethodRuns {
  std::string method;
  std::vector<std::filesystem::path> runs;
};

// `dir` is a run directory (run.yaml) or a sweep directory (runs/*/run.yaml but not the runs
// under way, runs/*.partial; grouped by method in the order of their names). Throws
// std::invalid_argument when it is neither.
std::vector<MethodRuns> find_runs(const std::filesystem::path& dir);

// Fig. 3: per training episode, the TR of each run averaged over the last `window` episodes,
// then the mean over the method's runs and the band mean +- std (the population std over the
// runs, as the seed spread of the tables), as rows "episode mean mean-std mean+std" (episodes
// that every run reached). False when no run has a progress.csv with a row.
bool write_training_curve(const MethodRuns& m, int window, const std::filesystem::path& out);

// The binned test steps of a method's runs (their test/distributions.csv, pooled) for
// Figs. 4-6. False when no run has one with a step.
bool read_test_distributions(const MethodRuns& m, metrics::StepDistributions& out);

// Fig. 4 or 5: rows "x y percent" at the bins' centres, a blank line after each x (gnuplot's
// scans).
void write_joint_histogram(const metrics::StepDistributions& d,
                           metrics::StepDistributions::Joint joint,
                           const std::filesystem::path& out);

// Which test steps a TTC box holds: all of them (Fig. 6), or those below the 10 s cap, where a
// neighbour closes in (Fig. 6 below the cap).
enum class TtcSteps { kAll, kBelowCap };

// Fig. 6: the boxes of TTC-C and TTC-T, rows "k whisker_low q1 median q3 whisker_high" with k 0
// (TTC-C) and 1 (TTC-T); below the cap, a TTC without such steps has no row.
void write_ttc_boxes(const metrics::StepDistributions& d, TtcSteps steps,
                     const std::filesystem::path& out);

}  // namespace mthrl::host::plot
