// highD replay on one core, on a synthetic 17-minute recording of the highway simulator
// (export-highd: 17 one-minute episodes, 3+3 lanes, V/C 0.4), written once to a temporary
// directory:
//   (a) load time: read_recording (read, parse, validate) against reading the files' bytes only;
//   (b) control steps/s of the highd env (10 Hz, resets included, replayed and reactive) against
//       the highway env's paper scenario at 10 Hz.
// `vs_baseline` is the ratio to the baseline of the same run: load time / the time of its file
// reads for (a), steps/s / the highway env's steps/s for (b).
// The targets: load in under 1 s, step at 100k steps/s or more.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "environment.hpp"
#include "export_highd.hpp"
#include "highd_environment.hpp"
#include "mthrl/highd/io.hpp"

namespace {

const std::filesystem::path& recording_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / "mthrl_highd_bench";
    highway::HighdExportOptions o;
    o.episodes = 17;
    o.duration = 60;
    o.vc_ratio = 0.4;
    mthrl::highd::write_recording(highway::export_highd(o), d);
    return d;
  }();
  return dir;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary | std::ios::ate);
  std::string text(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  return text;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_ReadBytes(benchmark::State& state) {
  const mthrl::highd::RecordingFiles f = mthrl::highd::recording_files(recording_dir(), 1);
  double bytes = 0;
  for (auto _ : state) {
    const std::string t = slurp(f.tracks), m = slurp(f.tracks_meta), r = slurp(f.recording_meta);
    bytes = static_cast<double>(t.size() + m.size() + r.size());
    benchmark::DoNotOptimize(t.data());
  }
  state.counters["MB"] = bytes / 1e6;
  state.counters["rows"] = 0;
  state.counters["steps_per_s"] = 0;
  state.counters["vs_baseline"] = 1;
}
BENCHMARK(BM_ReadBytes)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_LoadRecording(benchmark::State& state) {
  const mthrl::highd::RecordingFiles f = mthrl::highd::recording_files(recording_dir(), 1);
  double rows = 0, reading = 0, loading = 0;
  for (auto _ : state) {
    // read_recording is these two parts; the first is the baseline.
    const auto start = std::chrono::steady_clock::now();
    const std::string t = slurp(f.tracks), m = slurp(f.tracks_meta), rm = slurp(f.recording_meta);
    reading += seconds_since(start);
    const mthrl::highd::Recording r = mthrl::highd::parse_recording(t, m, rm, f);
    loading += seconds_since(start);
    rows = static_cast<double>(r.rows.size());
    benchmark::DoNotOptimize(r.rows.data());
  }
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(f.tracks)) / 1e6;
  state.counters["rows"] = rows;
  state.counters["steps_per_s"] = 0;
  state.counters["vs_baseline"] = loading / reading;
}
BENCHMARK(BM_LoadRecording)->Unit(benchmark::kMillisecond)->Iterations(5);

// Steps with an idle action and an observation each, resetting (next seed) when an episode ends.
template <class Env>
void step(Env& env, std::vector<float>& obs, std::uint64_t& seed) {
  const double action[2] = {0.0, 0.0};
  if (env.step(action).done()) env.reset(++seed);
  env.observe_normalised(obs);
  benchmark::DoNotOptimize(obs.data());
}

double highway_steps_per_s() {
  static const double rate = [] {
    highway::HighwayEnvironment env{highway::HighwayConfig{}};
    std::vector<float> obs(env.spec().observation_size);
    std::uint64_t seed = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 200000; ++i) step(env, obs, seed);
    return 200000 / seconds_since(start);
  }();
  return rate;
}

template <class Env>
void run(benchmark::State& state, Env& env, double baseline) {
  std::vector<float> obs(env.spec().observation_size);
  std::uint64_t seed = 0;
  double steps = 0, seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    step(env, obs, seed);
    seconds += seconds_since(start);
    ++steps;
  }
  state.counters["MB"] = 0;
  state.counters["rows"] = 0;
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["vs_baseline"] = baseline > 0 ? steps / seconds / baseline : 1;
}

void BM_HighdStep(benchmark::State& state) {
  highd::HighdConfig c;
  c.path = recording_dir().string();
  c.reactive = state.range(0) != 0;
  highd::HighdEnvironment env(c);
  env.reset(0);
  run(state, env, highway_steps_per_s());
}
BENCHMARK(BM_HighdStep)->ArgName("reactive")->Arg(0)->Arg(1);

void BM_HighwayPaperStep(benchmark::State& state) {
  highway::HighwayEnvironment env{highway::HighwayConfig{}};
  run(state, env, 0);
}
BENCHMARK(BM_HighwayPaperStep);

}  // namespace

BENCHMARK_MAIN();
