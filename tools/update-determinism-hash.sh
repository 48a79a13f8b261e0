#!/usr/bin/env bash
# Recomputes tests/determinism/expected_hash.txt in the portable build (the `determinism`
# preset: no -march=native, no floating-point contraction), for a change that is meant to alter
# the numbers of a run. Commit the new hash with the change and say why in the message.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset determinism >/dev/null
cmake --build --preset determinism
MTHRL_WRITE_DETERMINISM_HASH="$PWD/tests/determinism/expected_hash.txt" \
  build/determinism/tests/determinism_test --gtest_brief=1 || true
echo "tests/determinism/expected_hash.txt: $(cat tests/determinism/expected_hash.txt)"
