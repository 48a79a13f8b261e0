#pragma once
// The data of `mthrl plot`'s figures, from a run directory or a sweep's: the training curves of
// Fig. 3 (progress.csv), the joint distributions of Figs. 4-5 and the TTC distributions of Fig. 6
// (the test episodes' steps.csv). Each figure's data goes to a whitespace-separated .dat file
// that its gnuplot script reads.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mthrl::host::plot {

// The runs of one method (a sweep's rows; one run for a run directory).
struct MethodRuns {
  std::string method;
  std::vector<std::filesystem::path> runs;
};

// `dir` is a run directory (run.yaml) or a sweep directory (runs/*/run.yaml, grouped by method
// in the order of their names). Throws std::invalid_argument when it is neither.
std::vector<MethodRuns> find_runs(const std::filesystem::path& dir);

// Fig. 3: per training episode, the TR of each run averaged over the last `window` episodes,
// then the mean, minimum and maximum over the method's runs (the seed band), as rows
// "episode mean min max" (episodes that every run reached). False when no run has a
// progress.csv with a row.
bool write_training_curve(const MethodRuns& m, int window, const std::filesystem::path& out);

// The test steps of a method's runs (their test/steps.csv, concatenated), read once for
// Figs. 4-6: the columns those figures use (speed, acceleration, CDD, steering, TTC_C, TTC_T).
struct TestSteps {
  std::map<std::string, std::vector<double>> columns;
  const std::vector<double>& at(const std::string& name) const { return columns.at(name); }
};
// False when no run has a test/steps.csv with a row.
bool read_test_steps(const MethodRuns& m, TestSteps& out);

// A 2-D histogram of two columns of the test steps: rows "x y percent" at the bins' centres,
// over [lo, hi) x [lo, hi) in `bins` x `bins` cells; values outside go to the edge cells.
struct Axis {
  const char* column;
  double lo, hi;
};
void write_joint_histogram(const TestSteps& steps, Axis x, Axis y, int bins,
                           const std::filesystem::path& out);

// Fig. 6: the steps' TTC_C and TTC_T, one row "ttc_c ttc_t" per test step.
void write_ttc(const TestSteps& steps, const std::filesystem::path& out);

}  // namespace mthrl::host::plot
