#!/usr/bin/env bash
# Installs mthrl's build and test dependencies from Debian 12 packages. Idempotent: packages
# already present are left alone, and the package lists are only refreshed when something is
# missing.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config git clang-format
  libboost-dev libeigen3-dev libyaml-cpp-dev libfmt-dev libceres-dev
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  openmpi-bin libopenmpi-dev
  chromium  # the headless test of `mthrl view`'s replay page
  gnuplot-nox  # `mthrl plot`
  clang libclang-rt-14-dev  # the opt-in fuzz targets (MTHRL_FUZZ, tools/run-fuzz.sh): libFuzzer
  pybind11-dev python3-dev python3-numpy  # the Python module (MTHRL_PYTHON, docs/python.md)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
