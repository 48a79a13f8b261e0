#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine, as CI runs it (.ci/run): the dependencies,
# then every suite in the release build (warnings as errors; with the Python module mthrl_highway
# and its unittest suite, python/tests), the determinism hash in a portable
# build, the unit tests under ASan + UBSan, and each libFuzzer target for FUZZ_SECONDS (default
# 30) over its corpus. Stops at the first part that fails; prints each part's wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds="${FUZZ_SECONDS:-30}"
report=()

part() {
  local name="$1"
  shift
  local start=$SECONDS
  echo "== test.sh: $name"
  "$@"
  report+=("$(printf '%-12s %5d s' "$name" $((SECONDS - start)))")
}

part deps tools/install-deps.sh
part ci cmake --workflow --preset ci
part determinism cmake --workflow --preset determinism
part sanitize cmake --workflow --preset sanitize
part fuzz tools/run-fuzz.sh "$fuzz_seconds"

echo "== test.sh: all parts passed"
printf '%s\n' "${report[@]}"
