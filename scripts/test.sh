#!/usr/bin/env bash
# Sets up and builds the project (see setup.sh), then runs the whole test suite with CTest.
set -euo pipefail
root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$root_dir/scripts/setup.sh"
cd "$build_dir"
ctest --output-on-failure -j2 "$@"
