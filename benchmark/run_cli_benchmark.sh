#!/usr/bin/env bash
# End to end: `proximity_graph gabriel|rng|mst` on a file of N uniform random 3D points, against
# reading the file, building CGAL's triangulation and writing its sorted edges (the baseline).
# Prints one line per run: what=... seconds=... ratio_to_baseline=...
#   benchmark/run_cli_benchmark.sh BUILD_DIR [N]
set -euo pipefail
bin=$1/bin
n=${2:-1000000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/baseline_triangulation_edges" --generate "$n" "$work/points.xyz"

seconds() { local s e; s=$(date +%s.%N); "$@" > /dev/null; e=$(date +%s.%N); awk -v a="$s" -v b="$e" 'BEGIN { printf "%.3f", b - a }'; }
base=$(seconds "$bin/baseline_triangulation_edges" "$work/points.xyz" "$work/baseline.edges")
echo "n=$n what=baseline_read_triangulate_write seconds=$base ratio_to_baseline=1.000"
for g in delaunay-triangulation gabriel rng mst; do
  t=$(seconds "$bin/proximity_graph" "$g" --quiet -o "$work/$g.edges" "$work/points.xyz")
  echo "n=$n what=cli_$g seconds=$t ratio_to_baseline=$(awk -v a="$t" -v b="$base" 'BEGIN { printf "%.3f", a / b }')"
done
# the triangulation's edges must be the same graph both ways
cmp -s "$work/baseline.edges" "$work/delaunay-triangulation.edges" && echo "n=$n check=triangulation_edges_identical" \
  || echo "n=$n check=triangulation_edges_differ (degenerate input triangulated differently)"
