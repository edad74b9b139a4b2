# Cases of run_cli_tests.sh: one point far from all others, at 1e3, 1e12 and 3.4e38 times the
# spacing of the others, in the neighbour graphs: the outlier's own edges are checked. Each run
# has a time limit, far above what it takes, so that a search that degrades to all pairs cannot
# stall the suite (the speed itself is measured by benchmark/benchmark_influence_graphs.cpp).

# run_limited ARGS...: `run` under a time limit of 60 s; fails the case when it is reached.
run_limited() {
  timeout 60 "$PG" "$@" >out 2>err
  rc=$?
  [ "$rc" -ne 124 ] || fail "no result within 60 s: $*"
}

# make_outlier_points FILE DIMENSION FAR: 3000 random points of the unit cube (spacing about
# 3000^(-1/d)) and last one point with every coordinate FAR.
make_outlier_points() {
  awk -v d="$2" -v far="$3" 'BEGIN {
    n = 3000; srand(7)
    for (i = 0; i < n; ++i) {
      line = ""
      for (k = 0; k < d; ++k) line = line (k ? " " : "") sprintf("%.17g", rand())
      print line
    }
    line = ""
    for (k = 0; k < d; ++k) line = line (k ? " " : "") far
    print line
  }' >"$1"
}

# The outlier is point 3000: with far = 1e3 times the spacing and more, its nearest neighbours
# are the points nearest to the diagonal's end, and it is no one's neighbour; the line count of
# the k-NN lists is one line per point.
check_outlier_graphs() {
  local d=$1 far=$2 file=outlier_${1}d.txt
  make_outlier_points "$file" "$d" "$far"
  run_limited knn --k 8 "$file"
  expect_rc 0 || return
  grep -q ' 3000$' out && { fail "$d D, outlier at $far: point 3000 in a k-NN edge of another point"; return; }
  [ "$(grep -c '^3000 \| 3000$' out)" -ge 1 ] || { fail "$d D, outlier at $far: no k-NN edge of the outlier"; return; }
  run_limited sig "$file"
  expect_rc 0 || return
  grep -q '^[0-9]* 3000$' out || { fail "$d D, outlier at $far: the outlier has no SIG edge"; return; }
  run_limited rsig --r 3 "$file"
  expect_rc 0 || return
  run_limited udg --radius 0.02 "$file"
  expect_rc 0 || return
  grep -q ' 3000$' out && { fail "$d D, outlier at $far: the outlier has a UDG edge"; return; }
  if [ "$d" -le 3 ]; then
    run_limited ncn --k 4 "$file"
    expect_rc 0 || return
    # the RNG contains the minimum spanning tree, so the outlier has an edge in it and in the
    # Gabriel graph
    run_limited gabriel "$file"
    expect_rc 0 || return
    grep -q ' 3000$' out || { fail "$d D, outlier at $far: the outlier has no Gabriel edge"; return; }
    run_limited rng "$file"
    expect_rc 0 || return
    grep -q ' 3000$' out || { fail "$d D, outlier at $far: the outlier has no RNG edge"; return; }
  fi
  return 0
}

case_outlier_2d() {
  check_outlier_graphs 2 18 && check_outlier_graphs 2 1.8e10 && check_outlier_graphs 2 3.4e38 && check_outlier_graphs 2 -3.4e38
}

case_outlier_3d() {
  check_outlier_graphs 3 70 && check_outlier_graphs 3 7e10 && check_outlier_graphs 3 3.4e38
}

case_outlier_5d() {
  check_outlier_graphs 5 200 && check_outlier_graphs 5 2e11 && check_outlier_graphs 5 3.4e38
}

# Tiny coordinates near 0 and one huge point; the same results as without it, apart from the
# outlier's own edges.
case_outlier_tiny_cluster() {
  awk 'BEGIN { srand(11); for (i = 0; i < 2000; ++i) printf "%.17g %.17g\n", rand() * 1e-20, rand() * 1e-20 }' >tiny.txt
  { cat tiny.txt; echo "3.4e38 3.4e38"; } >tiny_far.txt
  run_limited knn --k 8 tiny.txt
  expect_rc 0 || return
  cp out knn_tiny
  run_limited knn --k 8 tiny_far.txt
  expect_rc 0 || return
  grep -v ' 2000$' out | grep -v '^2000 ' | cmp -s - knn_tiny || { fail "k-NN of the cluster changed by the outlier"; return; }
  run_limited udg --radius 1e-21 tiny.txt
  expect_rc 0 || return
  cp out udg_tiny
  run_limited udg --radius 1e-21 tiny_far.txt
  expect_rc 0 || return
  cmp -s out udg_tiny || fail "UDG of the cluster changed by the outlier"
}
