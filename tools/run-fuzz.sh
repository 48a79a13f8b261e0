#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build/fuzz and runs each for a bounded time over its
# corpus (fuzz/corpus/<target>/, copied into the build tree): tools/run-fuzz.sh [SECONDS, default
# 60]. A crash leaves its input in build/fuzz (crash-*) and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DMTHRL_FUZZ=ON -DMTHRL_FUZZ_SECONDS="$seconds" -DMTHRL_BUILD_TESTS=OFF -DMTHRL_BUILD_BENCH=OFF \
  -DMTHRL_ONLY_PLUGINS=none >/dev/null
nice -n 10 cmake --build build/fuzz --target highd_reader_fuzz trace_reader_fuzz config_loader_fuzz \
  checkpoint_reader_fuzz init_csv_reader_fuzz
cd build/fuzz && ctest -R '^fuzz\.' --output-on-failure
