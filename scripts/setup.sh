#!/usr/bin/env bash
# Installs the Debian packages the project needs (only those missing), then configures and builds
# it in build/ with two parallel jobs. Sourced by demo.sh and test.sh; can also be run alone.
# Environment: BUILD_DIR (default: build), BUILD_TYPE (default: Release), CMAKE_ARGS (extra flags).
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root_dir/build}
packages=(build-essential cmake libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev
          catch2 libtbb-dev python3 clang-14 libfuzzer-14-dev libclang-rt-14-dev doxygen
          pybind11-dev python3-dev python3-numpy python3-pytest python3-scipy ${EXTRA_PACKAGES:-})

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$root_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" ${CMAKE_ARGS:-} > /dev/null
cmake --build "$build_dir" -j2 ${BUILD_TARGETS:+--target $BUILD_TARGETS}
