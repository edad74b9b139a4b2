# Cases of run_cli_tests.sh: `proximity_graph verify GRAPH [options] POINTS EDGES`. The program's
# own output of every graph is verified as equal; hand-worked differences on a 4 x 4 grid give the
# lines and certificates below; bad candidates are errors with their line.

make_grid4() {
  for x in 0 1 2 3; do for y in 0 1 2 3; do echo "$x $y"; done; done >grid4.txt
}

# Every graph, with options, verifies its own output as equal (exit 0, nothing on stdout, the
# summary on stderr), with the edges shuffled and flipped.
case_verify_equal() {
  local points="$DATA/clusters_2d.txt"
  [ -f "$points" ] || { fail "missing $points"; return; }
  local spec
  while IFS= read -r spec; do
    # shellcheck disable=SC2086
    run $spec "$points"
    expect_rc 0 || return
    awk '{ if (NR % 2) print $2, $1; else print $1, $2 }' out | sort -R --random-source=<(yes) >edges.txt
    case "$spec" in knn\ --k\ 3|ncn*) cp out edges.txt ;; esac   # directed lists keep their order
    # shellcheck disable=SC2086
    run verify $spec "$points" edges.txt
    expect_rc 0 || { fail "verify $spec"; return; }
    [ ! -s out ] || { fail "verify $spec: differences for the program's own edges"; return; }
    grep -q ': equal$' err || { fail "verify $spec: no summary"; return; }
  done <<'EOF'
delaunay
delaunay-triangulation
gabriel
gabriel --closed
rng
beta --beta 1.5
mst
sig
rsig --r 2 --prune 1
esig --r 3 --k-pca 4
udg --radius 0.2 --strict
knn --k 3
knn --k 3 --mutual
ncn --k 2
EOF
}

case_verify_differences() {
  make_grid4
  # The Gabriel edges of one triangulation lose one diagonal of every unit square.
  run delaunay-triangulation grid4.txt
  cp out dt.txt
  run verify gabriel grid4.txt dt.txt
  expect_rc 1 || return
  [ "$(grep -c '^missing [0-9]* [0-9]* an edge: no site in its open ball$' out)" -eq 9 ] || fail "gabriel: 9 missing diagonals"
  [ "$(wc -l <out)" -eq 9 ] || fail "gabriel: only the missing diagonals"
  grep -q '^proximity_graph: verify gabriel: candidate 33 edges, true graph 42: 9 missing, 0 extra, 0 repeated: differs$' err ||
    fail "gabriel: summary"
  # ... and they are a Delaunay triangulation, though not the Delaunay graph.
  run verify delaunay-triangulation grid4.txt dt.txt
  expect_rc 0 && [ ! -s out ] || fail "delaunay-triangulation: its own edges"
  run verify delaunay grid4.txt dt.txt
  expect_rc 1 && [ "$(grep -c '^missing .* an edge$' out)" -eq 9 ] || fail "delaunay: 9 missing"
  # Without a grid edge, the triangulation misses an edge every triangulation has.
  grep -v '^0 1$' dt.txt >dt_cut.txt
  run verify delaunay-triangulation grid4.txt dt_cut.txt
  expect_rc 1 && expect_out 'missing 0 1 in every Delaunay triangulation\n' || return
  # An edge across the grid, twice, and an edge of a duplicate.
  printf '0 1\n0 4\n1 4\n15 0\n' >cand.txt
  run verify rng grid4.txt cand.txt
  expect_rc 1 || return
  grep -qx 'extra 0 15 site 1 inside its open lune' out || fail "rng: the lowest witness"
  grep -qx 'extra 1 4 site 0 inside its open lune' out || fail "rng: the diagonal's witness"
  run verify rng --exact-values grid4.txt cand.txt
  grep -qx 'extra 1 4 site 0 inside its open lune (beta (v-i).(j-i) - |v-i|^2 = 1, beta (v-j).(i-j) - |v-j|^2 = 1)' out ||
    fail "rng: exact values"
  printf '0 5\n' >diag.txt
  run verify gabriel --closed grid4.txt diag.txt
  grep -qx 'extra 0 5 site 1 on the boundary of its closed ball' out || fail "closed gabriel: boundary witness"
  run verify delaunay grid4.txt cand.txt
  grep -qx 'extra 0 15 no empty sphere: sites 5 weights 1 lift below the segment at t = 1/3' out ||
    fail "delaunay: certificate"
  run verify delaunay --format json grid4.txt cand.txt
  expect_rc 1 || return
  if find_python; then
    "$PYTHON" - out <<'PY' || fail "delaunay json"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["graph"] == "delaunay" and d["equal"] is False and d["extra"] == 1 and d["candidate_edges"] == 4
x = [r for r in d["differences"] if r["verdict"] == "extra"][0]
assert (x["i"], x["j"], x["reason"], x["witnesses"], x["weights"], x["t"]) == (0, 15, "not_delaunay", [5], ["1"], "1/3")
assert abs(x["length"] - 18 ** 0.5) < 1e-15
PY
  fi
  printf '0 1\n1 0\n' >twice.txt
  run verify gabriel grid4.txt twice.txt
  grep -qx 'repeated 0 1 listed again' out || fail "repeated"
  # Radius graphs: the length against the radii.
  printf '0 10\n' >far.txt
  run verify sig grid4.txt far.txt
  grep -qx 'extra 0 10 length 2.8284271247461903 > 1 + 1 (radii of influence)' out || fail "sig: radii"
  run verify udg --radius 1.4 grid4.txt diag.txt
  grep -qx 'extra 0 5 length 1.4142135623730951 > 1.4 (R)' out || fail "udg: radius"
  # The k-NN lists: order matters.
  printf '1 0\n' >knn.txt
  run verify knn --k 2 grid4.txt knn.txt
  grep -qx 'misranked 1 0 rank 1, true rank 1' out && fail "knn: a correct entry is misranked"
  grep -qx 'missing 1 2 true rank 2' out || fail "knn: missing entry"
  printf '0 4\n0 1\n' >knn_swapped.txt
  run verify knn --k 2 grid4.txt knn_swapped.txt
  grep -qx 'misranked 0 1 rank 2, true rank 1' out && grep -qx 'misranked 0 4 rank 1, true rank 2' out ||
    fail "knn: swapped entries"
  printf '0 15\n' >knn_far.txt
  run verify knn --k 2 grid4.txt knn_far.txt
  grep -qx 'extra 0 15 rank 1, true rank 15 (nearer: 1 4)' out || fail "knn: true rank"
  # The spanning tree: a long edge is in no minimum tree; a disconnected tree misses edges.
  run mst grid4.txt
  sed 's/^0 1$/0 15/' out >mst_bad.txt
  run verify mst grid4.txt mst_bad.txt
  expect_rc 1 || return
  grep -q '^extra 0 15 length 4.242640687119285 > 1 of .*: in no minimum tree$' out || fail "mst: edge in no minimum tree"
  grep -qx 'missing 0 1 an edge' out || fail "mst: missing connection"
  grep -q '; 2 components: differs$' err || fail "mst: components in the summary"
}

# check_bad_edges CONTENT MESSAGE: an edges file with CONTENT is the error MESSAGE.
check_bad_edges() {
  printf -- "$1" >bad_edges.txt
  run verify gabriel grid4.txt bad_edges.txt
  expect_error "$2"
}

# check_bad_call MESSAGE ARGS...: `verify ARGS...` is the error MESSAGE.
check_bad_call() {
  local message=$1
  shift
  run verify "$@" </dev/null
  expect_error "$message"
}

case_verify_bad_input() {
  make_grid4
  printf '0 1\n0 x\n' >bad.txt
  check_bad_edges '0 1\n0 x\n' "bad_edges.txt:2: 'x' is not a point index" || return
  check_bad_edges '# comment\n\n0 1\n0 16\n' "bad_edges.txt:4: point index 16 out of range (the points are 0 to 15)" || return
  check_bad_edges '3 3\n' "bad_edges.txt:1: a self-loop 3 3" || return
  check_bad_edges '1 2 3\n' "bad_edges.txt:1: expected an edge 'i j' (two point indices), got 3 values" || return
  check_bad_edges '-1 2\n' "bad_edges.txt:1: '-1' is not a point index" || return
  check_bad_call "proximity_graph: missing EDGES" gabriel grid4.txt || return
  check_bad_call "proximity_graph: POINTS and EDGES cannot both be standard input" gabriel - - || return
  check_bad_call "proximity_graph: invalid argument 'ply' for --format (use text or json)" gabriel --format ply grid4.txt bad.txt || return
  check_bad_call "proximity_graph: unknown option '--virtual'" rsig --prune 1 --virtual grid4.txt bad.txt || return
  check_bad_call "proximity_graph: the knn graph needs --k K" knn grid4.txt bad.txt || return
  check_bad_call "proximity_graph: unknown graph 'nosuch'" nosuch grid4.txt bad.txt || return
  check_bad_call "proximity_graph: cannot open 'missing_file.txt'" sig grid4.txt missing_file.txt || return
  printf '0 1\n' >one.txt
  printf '0 0\n' >single.txt
  run verify gabriel single.txt one.txt
  expect_rc 2 || return
  # Standard input for the edges.
  run_stdin one.txt verify gabriel grid4.txt -
  expect_rc 1 && grep -q '^missing' out || fail "edges from standard input"
  # -o writes the file only when complete; json by extension.
  run verify gabriel -o result.json grid4.txt one.txt
  expect_rc 1 && [ ! -s out ] && grep -q '"equal": false' result.json || fail "-o result.json"
  run verify gabriel -o result2.json grid4.txt bad.txt
  expect_rc 2 && [ ! -e result2.json ] || fail "-o after an error"
}

case_verify_help() {
  run verify --help
  expect_rc 0 && expect_empty_stderr || return
  for word in 'Usage: proximity_graph verify GRAPH' 'missing i j' 'extra i j REASON' 'repeated i j' 'misranked i j' \
              delaunay-triangulation --format text json --closed --k --exact-input 'Exit status: 0'; do
    grep -qF -- "$word" out || fail "verify --help does not mention $word"
  done
  run --help
  grep -qF 'proximity_graph verify GRAPH' out || fail "--help does not mention verify"
}
