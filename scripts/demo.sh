#!/usr/bin/env bash
# Sets up and builds the project (see setup.sh), then computes every graph on the bundled 2D and
# 3D point sets with the proximity_graph program (a summary table on the terminal, SVG pictures of
# the 2D graphs and PLY files of the 3D graphs in demo-output/), verifies one of them, cleans a
# training set with its 1-NN accuracy before and after, and meshes the bundled kitten scan.
set -euo pipefail
root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_TARGETS=proximity_graph source "$root_dir/scripts/setup.sh"
pg="$build_dir/bin/proximity_graph"
out="$root_dir/demo-output"
mkdir -p "$out"

graphs=("delaunay" "delaunay-triangulation" "gabriel" "gabriel --closed" "rng" "beta --beta 1.5" "beta --beta 3" "mst"
        "rsig --r 2 --prune 1" "esig" "knn --k 5 --mutual")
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

# Checking an edge list: the Gabriel edges written above, verified against the true graph.
"$pg" verify gabriel --quiet "$root_dir/data/clusters_2d.txt" "$out/clusters_2d_gabriel.edges" > /dev/null &&
  verdict="equal" || verdict="differs"
printf '%-18s %-26s %8s %8s %9s  %s\n' "clusters_2d" "verify gabriel" "" "" "" "$verdict"

# Cleaning a training set: the two moons split into two thirds for training and every third row
# for testing (the file alternates the classes, so the split takes both from each); the 1-NN
# accuracy on the test rows before and after Gabriel cleaning of the training rows.
moons="$root_dir/data/classification/two_moons_2d.csv"
awk 'NR == 1 || (NR - 1) % 3 != 0' "$moons" > "$out/moons_train.csv"
awk 'NR == 1 || (NR - 1) % 3 == 0' "$moons" > "$out/moons_test.csv"
accuracy() { # TRAIN: the share of test rows whose 1-NN label is their own, in percent
  "$pg" classify --quiet "$1" "$out/moons_test.csv" |
    paste -d, - <(tail -n +2 "$out/moons_test.csv" | awk -F, '{ print $NF }') |
    awk -F, '{ sub(/\r$/, ""); n++; ok += ($1 == $2) } END { printf "%.1f", 100 * ok / n }'
}
"$pg" clean --graph gabriel --quiet --output-csv "$out/moons_cleaned.csv" "$out/moons_train.csv"
train_rows=$(($(wc -l < "$out/moons_train.csv") - 1))
kept_rows=$(($(wc -l < "$out/moons_cleaned.csv") - 1))
printf '\n%-18s %-26s %8s %8s  %s\n' "training set" "cleaning" "rows" "kept" "1-NN test accuracy"
printf '%-18s %-26s %8s %8s  %s%% -> %s%%\n' "two_moons_2d" "clean --graph gabriel" "$train_rows" "$kept_rows" \
  "$(accuracy "$out/moons_train.csv")" "$(accuracy "$out/moons_cleaned.csv")"

# The surface of a scan: the bundled kitten, meshed.
start=$(date +%s.%N)
"$pg" mesh --quiet "$root_dir/data/scans/kitten.xyz" -o "$out/kitten.off"
end=$(date +%s.%N)
printf '\n%-18s %-26s %9s  %s\n' "scan" "surface" "seconds" "file"
printf '%-18s %-26s %9.3f  %s\n' "kitten" "mesh" "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" \
  "${out#$root_dir/}/kitten.off"
echo
echo "Pictures and meshes are in ${out#$root_dir/}/ (open the .svg files in a browser, the .ply and .off files in MeshLab)."
