# Cases of run_cli_tests.sh: --threads N. The output of every command is the same bytes whatever
# the number of threads (the surface commands answer their queries in parallel and write them in
# order); bad values are command-line errors of each command family. The inputs have thousands of
# points or queries, so that the parallel loops split into many chunks.

# same_for_thread_counts COMMAND ARGS...: runs the command with --threads 1, --threads 2 and
# without --threads; each run succeeds, and stdout and stderr are the same bytes in all three.
# The output of the first is left in out_1, its stderr in err_1.
same_for_thread_counts() {
  local command=$1 t
  shift
  for t in 1 2 default; do
    if [ "$t" = default ]; then run "$command" "$@"; else run "$command" --threads "$t" "$@"; fi
    expect_rc 0 || { fail "$command $* (--threads $t)"; return 1; }
    mv out "out_$t"
    mv err "err_$t"
  done
  [ -s out_1 ] || { fail "$command $*: no output"; return 1; }
  for t in 2 default; do
    cmp -s out_1 "out_$t" || { fail "$command $*: stdout differs between --threads 1 and $t"; return 1; }
    cmp -s err_1 "err_$t" || { fail "$command $*: stderr differs between --threads 1 and $t"; return 1; }
  done
}

# make_threads_cloud: sphere.xyz, the sphere of make_sphere_cloud, and line_cloud.xyz: the same with
# a row of 40 points far off, which fit no plane and have no oriented normal (f is not defined
# beside them: the queries there are warnings).
make_threads_cloud() {
  make_sphere_cloud
  cp sphere.xyz line_cloud.xyz
  awk 'BEGIN { for(i = 0; i < 40; ++i) printf "%.12f 0 0\n", 3 + 0.03 * i }' >>line_cloud.xyz
}

# queries.xyz: 6000 points of the box [-1.5, 1.5]^3 about the sphere, every 50th instead beside the
# row of make_threads_cloud; rays.txt: 3000 rays from the box [-2, 2]^3, in random directions.
make_threads_queries() {
  awk 'BEGIN { srand(11); for(i = 0; i < 6000; ++i) {
      if(i % 50 == 7) printf "%.12f %.12f %.12f\n", 3.1 + 0.9 * rand(), 0.02 * (rand() - 0.5), 0.02 * (rand() - 0.5)
      else printf "%.12f %.12f %.12f\n", 3 * rand() - 1.5, 3 * rand() - 1.5, 3 * rand() - 1.5 } }' >queries.xyz
  awk 'BEGIN { srand(13); for(i = 0; i < 3000; ++i)
      printf "%.12f %.12f %.12f %.12f %.12f %.12f\n", 4 * rand() - 2, 4 * rand() - 2, 4 * rand() - 2,
             rand() - 0.5, rand() - 0.5, rand() - 0.5 }' >rays.txt
}

case_threads_surface_queries() {
  make_threads_cloud
  make_threads_queries
  same_for_thread_counts evaluate sphere.xyz queries.xyz || return
  [ "$(wc -l <out_1)" -eq 6000 ] || fail "evaluate: expected one line per query" || return
  same_for_thread_counts evaluate --distance euclidean line_cloud.xyz queries.xyz || return
  # The queries beside the row have no value: the first 20 named in query order, then a count.
  grep -c '^nan$' out_1 | grep -qx 120 || fail "evaluate: expected 120 nan, got $(grep -c '^nan$' out_1)" || return
  grep -q '^queries.xyz:8: warning: no plane' err_1 && grep -q 'warning: 100 more queries have no value' err_1 ||
    fail "evaluate: unexpected warnings" || return
  awk -F: '/^queries.xyz:/ { if($2 <= last) exit 1; last = $2 }' err_1 || fail "evaluate: warnings out of order" || return
  same_for_thread_counts project --status sphere.xyz queries.xyz || return
  [ "$(wc -l <out_1)" -eq 6000 ] && grep -q ' converged$' out_1 && grep -q ' outside-domain$' out_1 ||
    fail "project: unexpected output" || return
  same_for_thread_counts project --status line_cloud.xyz queries.xyz || return
  grep -q '^queries.xyz:8: warning: no plane fits the cloud on the way' err_1 || fail "project: no warning" || return
  # -o FILE: the same bytes as on standard output.
  run project --status --threads 2 -o projected.xyz line_cloud.xyz queries.xyz
  expect_rc 0 || return
  cmp -s projected.xyz out_1 || fail "project -o: not the bytes of standard output" || return
  same_for_thread_counts intersect --distance euclidean sphere.xyz rays.txt || return
  [ "$(wc -l <out_1)" -eq 3000 ] && grep -qv nan out_1 || fail "intersect: unexpected output"
}

case_threads_graphs() {
  local points="$DATA/linked_rings_3d.txt"
  [ -f "$points" ] || { fail "missing $points"; return; }
  same_for_thread_counts gabriel "$points" || return
  same_for_thread_counts rsig --r 3 --format json "$points" || return
  same_for_thread_counts knn --k 5 "$points" || return
  same_for_thread_counts knn --k 5 --mutual --exact-input "$points" || return
  # verify: a damaged copy of the program's own edges differs the same way with 1 and 2 threads.
  run gabriel "$points"
  sed -e '1d' -e '5s/.*/0 2999/' out >edges.txt
  run verify --threads 2 gabriel "$points" edges.txt
  expect_rc 1 || return
  mv out verify_2
  run verify --threads 1 gabriel "$points" edges.txt
  expect_rc 1 || return
  cmp -s out verify_2 && [ -s out ] || fail "verify: the differences depend on --threads"
}

# A noisy training set of 4000 3D rows, two labels by the side of a plane, 10% flipped.
case_threads_training() {
  awk 'BEGIN { srand(17); print "x,y,z,label"; for(i = 0; i < 4000; ++i) {
      x = rand(); y = rand(); z = rand(); c = (x + y - z > 0.5) ? "a" : "b"
      if(rand() < 0.1) c = (c == "a") ? "b" : "a"
      printf "%.6f,%.6f,%.6f,%s\n", x, y, z, c } }' >noisy3d.csv
  same_for_thread_counts clean --graph gabriel --rounds all noisy3d.csv || return
  same_for_thread_counts clean --graph knn --k 5 --fraction 2/3 noisy3d.csv || return
  same_for_thread_counts edit --graph rng noisy3d.csv || return
  same_for_thread_counts classify --k 3 noisy3d.csv noisy3d.csv || return
}

# Every command takes --threads, mesh included, up to the largest count of the options (more
# threads than cores are as many as the cores).
case_threads_every_command() {
  make_sphere_cloud
  run mesh --threads 1 --facet-size 0.3 --facet-distance 0.05 -o sphere.off sphere.xyz
  expect_rc 0 || return
  head -n 1 sphere.off | grep -qx OFF || fail "mesh --threads 1: no OFF file" || return
  printf '0 0 0.9\n' >query.xyz
  run evaluate --threads 1073741822 sphere.xyz query.xyz
  expect_rc 0 || return
  make_line5
  local command
  for command in delaunay delaunay-triangulation gabriel rng "beta --beta 1.5" mst sig "rsig --r 2" "esig --r 2 --k-pca 3" \
                 "udg --radius 1" "knn --k 2" "ncn --k 2"; do
    # shellcheck disable=SC2086
    run $command --threads 2 line5.txt
    expect_rc 0 || { fail "$command --threads 2"; return; }
    # shellcheck disable=SC2086
    run $command --threads=0 line5.txt
    expect_rc 0 || { fail "$command --threads=0"; return; }
  done
  run knn --k 2 --threads 1073741822 line5.txt
  expect_rc 0 || return
  run verify --threads 1 gabriel line5.txt /dev/null
  [ "$rc" -le 1 ] || fail "verify --threads 1: exit status $rc" || return
  make_line_train
  run edit --graph gabriel --threads 1 line_train.csv
  expect_rc 0 || return
  run classify --threads 2 line_train.csv line_train.csv
  expect_rc 0
}

# Bad values of --threads are errors of each command family, in its words, before any input is read.
case_threads_bad_values() {
  make_line5
  make_sphere_cloud
  printf '0 0 0\n' >query.xyz
  make_line_train
  local command value
  for command in "knn --k 2 line5.txt" "verify gabriel line5.txt line5.txt" "clean --graph gabriel line_train.csv" \
                 "evaluate sphere.xyz query.xyz"; do
    for value in -1 1.5 two 99999999999999999999 1073741823 "" "+-1"; do
      # shellcheck disable=SC2086
      run $command --threads "$value"
      case "$command:$value" in
        knn*: | verify*:) expect_error "proximity_graph: " "--threads" || { fail "$command --threads '$value'"; return; } ;;
        *) expect_error "proximity_graph: --threads " || { fail "$command --threads '$value'"; return; } ;;
      esac
    done
    # shellcheck disable=SC2086
    run $command --threads
    expect_error "proximity_graph: " "--threads" || { fail "$command --threads (no value)"; return; }
  done
  run knn --k 2 --threads -1 line5.txt
  expect_error "proximity_graph: --threads must be an integer >= 0, got '-1'" || return
  run knn --k 2 --threads two line5.txt
  expect_error "proximity_graph: --threads 'two' is not a number" "(it must be an integer >= 0)" || return
  run knn --k 2 --threads=99999999999999999999 line5.txt
  expect_error "proximity_graph: --threads '99999999999999999999' is too large (at most 1073741822)" || return
  run knn --k 2 line5.txt --threads
  expect_error "proximity_graph: option '--threads' requires an argument" || return
  run clean --graph gabriel --threads 2.5 line_train.csv
  expect_error "proximity_graph: --threads must be an integer >= 0, got '2.5'" || return
  run evaluate --threads -1 sphere.xyz query.xyz
  expect_error "proximity_graph: --threads must be an integer >= 0, got '-1'" || return
  run project sphere.xyz query.xyz --threads
  expect_error "proximity_graph: --threads needs a value" || return
  run mesh --threads 99999999999999999999 -o sphere.off sphere.xyz
  expect_error "proximity_graph: --threads '99999999999999999999' is too large" || return
  [ ! -e sphere.off ] || fail "mesh: a file after a bad --threads"
}
