#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in build-sanitize/.
set -euo pipefail
root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export BUILD_DIR=$root_dir/build-sanitize BUILD_TYPE=RelWithDebInfo
export CMAKE_ARGS="-DPROXIMITY_GRAPHS_SANITIZE=ON -DPROXIMITY_GRAPHS_BUILD_BENCHMARKS=OFF ${CMAKE_ARGS:-}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
source "$root_dir/scripts/setup.sh"
cd "$build_dir"
ctest --output-on-failure -j2 -LE install "$@"
