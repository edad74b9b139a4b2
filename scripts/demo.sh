#!/usr/bin/env bash
# Sets up and builds the project (see setup.sh), then computes every graph on the bundled 2D and
# 3D point sets with the proximity_graph program: a summary table on the terminal, SVG pictures of
# the 2D graphs and PLY files of the 3D graphs in demo-output/.
set -euo pipefail
root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_TARGETS=proximity_graph source "$root_dir/scripts/setup.sh"
pg="$build_dir/bin/proximity_graph"
out="$root_dir/demo-output"
mkdir -p "$out"

graphs=("delaunay" "delaunay-triangulation" "gabriel" "gabriel --closed" "rng" "beta --beta 1.5" "beta --beta 3" "mst")
printf '\n%-18s %-26s %8s %8s %9s  %s\n' "input" "graph" "points" "edges" "seconds" "file"
for input in "$root_dir/data/clusters_2d.txt" "$root_dir/data/linked_rings_3d.txt"; do
  name=$(basename "$input" .txt)
  points=$(grep -cvE '^\s*(#|$)' "$input")
  case "$name" in *_2d) format=svg ;; *) format=ply ;; esac
  for g in "${graphs[@]}"; do
    read -r -a args <<< "$g"
    tag=$(echo "$g" | sed -e 's/ --/_/g' -e 's/ /_/g' -e 's/--//g')
    file="$out/${name}_${tag}.${format}"
    start=$(date +%s.%N)
    "$pg" "${args[@]}" --quiet "$input" > "$out/${name}_${tag}.edges"
    "$pg" "${args[@]}" --quiet --format "$format" -o "$file" "$input"
    end=$(date +%s.%N)
    edges=$(wc -l < "$out/${name}_${tag}.edges")
    printf '%-18s %-26s %8s %8s %9.3f  %s\n' "$name" "$g" "$points" "$edges" \
      "$(awk -v a="$start" -v b="$end" 'BEGIN { print (b - a) / 2 }')" "${file#$root_dir/}"
  done
done
echo
echo "Pictures and meshes are in ${out#$root_dir/}/ (open the .svg files in a browser, the .ply files in MeshLab)."
