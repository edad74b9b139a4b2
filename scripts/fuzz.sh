#!/usr/bin/env bash
# Copyright (c) 2026 The Proximity_graphs project.
# This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
# the GNU General Public License as published by the Free Software Foundation, either version 3 of the
# License, or (at your option) any later version.
#
# SPDX-License-Identifier: GPL-3.0-or-later

# Fuzzes the input readers of the proximity_graph program (test/fuzz/) longer than the smoke tests
# of CTest do: builds the libFuzzer targets with clang++-14, AddressSanitizer and
# UndefinedBehaviorSanitizer in build-fuzz/ (test/fuzz/build_targets.cmake, one compile job), then
# runs each target for a number of executions, one target after the other, and prints for each
#   fuzz target=NAME executions=N crashes=0|1
# and the inputs it kept for a finding (a crash, a broken property of a reader's result, a sanitizer
# report, a leak or a hang), with the path of its log. A target goes on from the corpus its last run
# left in build-fuzz/runs/NAME/corpus, plus the seeds; --fresh starts from the seeds alone.
# Exit status 1 when a target found something.
#
# Usage: scripts/fuzz.sh [--runs N] [--fresh] [TARGET...]
#   --runs N   executions per target (default 1000000, or FUZZ_RUNS)
#   TARGET     numbers, point_text, table, mesh (default: all that are built)
# Environment: FUZZ_BUILD_DIR (default: build-fuzz), FUZZ_RUNS.
# Needs clang-14, libfuzzer-14-dev and libclang-rt-14-dev (scripts/setup.sh installs them).
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${FUZZ_BUILD_DIR:-$root_dir/build-fuzz}
runs=${FUZZ_RUNS:-1000000}
keep_corpus=ON
targets=()
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=${2:?--runs needs a number}; shift 2 ;;
    --runs=*) runs=${1#--runs=}; shift ;;
    --fresh) keep_corpus=OFF; shift ;;
    -h|--help) sed -n '9,23p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
if ! [[ $runs =~ ^[1-9][0-9]*$ ]]; then
  echo "fuzz.sh: --runs needs a positive number, got '$runs'" >&2
  exit 2
fi

cxx=$(command -v clang++-14 || true)
if [ -z "$cxx" ]; then
  echo "fuzz.sh: clang++-14 not found; install clang-14 libfuzzer-14-dev libclang-rt-14-dev" >&2
  exit 2
fi

echo "Building the fuzz targets in $build_dir"
mkdir -p "$build_dir"
cmake -DBINARY_DIR="$build_dir" -DCXX="$cxx" "-DGENERATOR=Unix Makefiles" \
      -P "$root_dir/test/fuzz/build_targets.cmake" > "$build_dir/build.log" 2>&1 || {
  cat "$build_dir/build.log" >&2
  exit 2
}

if [ ${#targets[@]} -eq 0 ]; then
  for t in numbers point_text table mesh; do
    if [ -x "$build_dir/fuzz_$t" ]; then targets+=("$t"); fi
  done
fi

export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
status=0
summary=()
for t in "${targets[@]}"; do
  if [ ! -x "$build_dir/fuzz_$t" ]; then
    echo "fuzz.sh: no fuzz target '$t' (numbers, point_text, table, mesh)" >&2
    exit 2
  fi
  echo "Fuzzing $t for $runs executions (follow it: tail -f $build_dir/runs/$t/log.txt)"
  start=$SECONDS
  line=$(cmake -DFUZZER="$build_dir/fuzz_$t" -DCORPUS="$build_dir/corpus/$t" -DWORK_DIR="$build_dir/runs/$t" \
               -DRUNS="$runs" -DKEEP_CORPUS=$keep_corpus -P "$root_dir/test/fuzz/run_fuzzer.cmake" 2>&1 |
         grep -a '^fuzz target=' || true)
  [ -n "$line" ] || line="fuzz target=$t executions=0 crashes=1"
  line="$line seconds=$((SECONDS - start))"
  echo "$line"
  summary+=("$line")
  if [[ $line != *crashes=0* ]]; then
    status=1
    for f in "$build_dir/runs/$t/artifacts/"*; do
      if [ -e "$f" ]; then echo "  finding: $f"; fi
    done
    grep -a -m1 -E 'property violated|runtime error|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)' \
      "$build_dir/runs/$t/log.txt" | sed 's/^/  /' || true
    echo "  log: $build_dir/runs/$t/log.txt"
  fi
done

echo "Summary:"
printf '  %s\n' "${summary[@]}"
exit $status
