#!/usr/bin/env bash
# Tests of the proximity_graph command-line program.
#
#   run_cli_tests.sh PROGRAM DATA_DIR [CASE...]
#
# Runs the named test cases (all of them when none is given). Each case is a function case_NAME
# below; CTest runs one case per test (see CMakeLists.txt). Exit status 0 when every case passed.

set -u

if [ $# -lt 2 ]; then
  echo "usage: $0 PROGRAM DATA_DIR [CASE...]" >&2
  exit 2
fi
PG=$1
DATA=$2
shift 2

if [ ! -x "$PG" ]; then
  echo "not an executable program: $PG" >&2
  exit 2
fi
case "$PG" in /*) ;; *) PG=$(pwd)/$PG ;; esac
case "$DATA" in /*) ;; *) DATA=$(pwd)/$DATA ;; esac

# A Python interpreter checks the JSON and SVG output more thoroughly when there is one; it is
# looked for only by the cases that use it (starting it is slow on some systems).
PYTHON=""
PYTHON_CHECKED=0
find_python() {
  if [ "$PYTHON_CHECKED" -eq 0 ]; then
    PYTHON_CHECKED=1
    local p
    for p in python3 python; do
      if command -v "$p" >/dev/null 2>&1 && "$p" -c 'import json, xml.etree.ElementTree' >/dev/null 2>&1; then
        PYTHON=$p
        break
      fi
    done
  fi
  [ -n "$PYTHON" ]
}

CASES_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
WORK=$(mktemp -d "${TMPDIR:-/tmp}/pg_cli_test.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 2

CURRENT=""
FAILED=0
SKIPPED=0

# skip REASON: the case cannot run here (e.g. it needs root); reported as skipped unless a check
# of the same case failed.
skip() {
  echo "SKIP [$CURRENT]: $*" >&2
  SKIPPED=1
}

fail() {
  echo "FAIL [$CURRENT]: $*" >&2
  if [ -f out ]; then echo "--- stdout (first lines):" >&2; head -n 20 out >&2; fi
  if [ -f err ]; then echo "--- stderr:" >&2; head -n 20 err >&2; fi
  FAILED=1
  return 1
}

# run ARGS...: runs the program, stdout in ./out, stderr in ./err, exit status in $rc.
run() {
  "$PG" "$@" >out 2>err
  rc=$?
}

# run_stdin FILE ARGS...: the same with FILE on standard input.
run_stdin() {
  local input=$1
  shift
  "$PG" "$@" <"$input" >out 2>err
  rc=$?
}

expect_rc() {
  [ "$rc" -eq "$1" ] || fail "exit status $rc, expected $1"
}

# expect_out TEXT: stdout is exactly TEXT (printf format, no trailing newline added).
expect_out() {
  printf "$1" >expected
  cmp -s out expected || { fail "unexpected output, expected: $(tr '\n' ',' <expected)"; return 1; }
}

# expect_error PREFIX [SUBSTRING]: exit status 2, nothing on stdout, one message on stderr that
# starts with PREFIX (and contains SUBSTRING).
expect_error() {
  expect_rc 2 || return 1
  [ ! -s out ] || { fail "output on stdout after an error"; return 1; }
  local first
  first=$(head -n 1 err)
  case "$first" in
    "$1"*) ;;
    *) fail "stderr does not start with '$1'"; return 1 ;;
  esac
  if [ $# -ge 2 ]; then
    grep -qF -- "$2" err || { fail "stderr does not mention '$2'"; return 1; }
  fi
  [ "$(wc -l <err)" -eq 1 ] || { fail "more than one line on stderr"; return 1; }
}

expect_empty_stderr() {
  [ ! -s err ] || fail "unexpected output on stderr"
}

# The unit square with its centre: 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1), 4 (0.5,0.5).
# The centre lies on the circle with diameter each side of the square and inside its RNG lune.
make_square_centre() {
  printf '0 0\n1 0\n1 1\n0 1\n0.5 0.5\n' >square_centre.txt
}
SQUARE_ALL='0 1\n0 3\n0 4\n1 2\n1 4\n2 3\n2 4\n3 4\n'
SQUARE_SPOKES='0 4\n1 4\n2 4\n3 4\n'

# ---------------------------------------------------------------------------------------------
# Output formats

case_format_edges() {
  make_square_centre
  run gabriel square_centre.txt
  expect_rc 0 && expect_out "$SQUARE_ALL" && expect_empty_stderr
  run gabriel --format edges square_centre.txt
  expect_rc 0 && expect_out "$SQUARE_ALL"
}

case_format_json() {
  make_square_centre
  run beta --beta 1.5 --closed --format json square_centre.txt
  expect_rc 0 || return
  if find_python; then
    "$PYTHON" - out <<'PYEOF' || fail "JSON content"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["graph"] == "beta", d
assert d["dimension"] == 2, d
assert d["number_of_points"] == 5, d
assert d["number_of_edges"] == 4, d
assert d["edges"] == [[0, 4], [1, 4], [2, 4], [3, 4]], d
assert d["duplicate_groups"] == [], d
p = d["parameters"]
assert p["beta"] == 1.5 and p["neighborhood"] == "closed", p
assert p["duplicates"] == "merge" and p["exact_input"] is False, p
PYEOF
  else
    grep -q '"number_of_points": 5' out && grep -q '"number_of_edges": 4' out \
      && grep -q '\[3, 4\]' out || fail "JSON content"
  fi
  # Duplicates are listed in the JSON output.
  printf '0 0\n1 0\n0 0\n0 1\n1 0\n0 0\n' >dups.txt
  run mst --format json --quiet dups.txt
  expect_rc 0 || return
  if find_python; then
    "$PYTHON" - out <<'PYEOF' || fail "JSON duplicate groups"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["number_of_points"] == 6, d
assert d["duplicate_groups"] == [[0, 2, 5], [1, 4]], d
assert d["edges"] == [[0, 1], [0, 3]], d
PYEOF
  else
    grep -q '\[0, 2, 5\]' out || fail "JSON duplicate groups"
  fi
}

case_format_ply() {
  make_square_centre
  run rng --format ply square_centre.txt
  expect_rc 0 || return
  [ "$(head -n 2 out)" = "$(printf 'ply\nformat ascii 1.0')" ] || fail "PLY magic"
  grep -qx 'element vertex 5' out || fail "vertex count"
  grep -qx 'element edge 4' out || fail "edge count"
  grep -qx 'property int vertex1' out || fail "edge properties"
  local body
  body=$(sed -n '/^end_header$/,$p' out | tail -n +2)
  [ "$(printf '%s\n' "$body" | wc -l)" -eq 9 ] || fail "body has not 5 + 4 lines"
  [ "$(printf '%s\n' "$body" | sed -n 5p)" = "0.5 0.5 0" ] || fail "vertex 4 coordinates"
  [ "$(printf '%s\n' "$body" | tail -n 4 | tr '\n' ',')" = "0 4,1 4,2 4,3 4," ] || fail "edges"
  # 3D points keep their z.
  printf '0 0 0\n1 0 0\n0 1 0\n0 0 1.25\n' >tetra.txt
  run delaunay --format ply tetra.txt
  expect_rc 0 || return
  grep -qx 'element vertex 4' out && grep -qx 'element edge 6' out && grep -qx '0 0 1.25' out \
    || fail "3D PLY"
}

case_format_svg() {
  make_square_centre
  run gabriel --format svg square_centre.txt
  expect_rc 0 || return
  grep -q '<svg' out || fail "no <svg element"
  grep -q '</svg>' out || fail "no </svg>"
  [ "$(grep -c '<line ' out)" -eq 8 ] || fail "not 8 <line> elements"
  [ "$(grep -c '<circle ' out)" -eq 5 ] || fail "not 5 <circle> elements"
  if find_python; then
    "$PYTHON" - out <<'PYEOF' || fail "SVG is not well-formed XML or y is not up"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
ns = "{http://www.w3.org/2000/svg}"
circles = root.findall(".//" + ns + "circle")
ys = [float(c.get("cy")) for c in circles]
# point 0 is (0,0), point 3 is (0,1): with y up, point 3 is drawn above point 0
assert ys[3] < ys[0], ys
w = float(root.get("width")); h = float(root.get("height"))
for c in circles:
    assert 0 < float(c.get("cx")) < w and 0 < float(c.get("cy")) < h
PYEOF
  fi
  # The format follows the extension of the -o file.
  run rng -o drawing.svg square_centre.txt
  expect_rc 0 || return
  [ "$(grep -c '<line ' drawing.svg)" -eq 4 ] || fail "-o drawing.svg"
}

case_format_svg_needs_2d() {
  printf '0 0 0\n1 0 0\n0 1 0\n0 0 1\n' >tetra.txt
  run gabriel --format svg tetra.txt
  expect_error "proximity_graph: " "2D"
}

case_output_file() {
  make_square_centre
  run mst -o edges.txt square_centre.txt
  expect_rc 0 && expect_empty_stderr
  [ ! -s out ] || fail "output on stdout with -o"
  printf "$SQUARE_SPOKES" >expected
  cmp -s edges.txt expected || fail "content of the -o file"
  run mst --output=edges2.txt square_centre.txt
  cmp -s edges2.txt expected || fail "content of the --output= file"
  [ -z "$(ls -A | grep '\.tmp\.')" ] || fail "temporary file left behind"
}

# ---------------------------------------------------------------------------------------------
# Graphs and options

case_graphs_square_centre() {
  make_square_centre
  run delaunay square_centre.txt;                expect_rc 0 && expect_out "$SQUARE_ALL"
  run delaunay-triangulation square_centre.txt;  expect_rc 0 && expect_out "$SQUARE_ALL"
  run gabriel square_centre.txt;                 expect_rc 0 && expect_out "$SQUARE_ALL"
  run gabriel --closed square_centre.txt;        expect_rc 0 && expect_out "$SQUARE_SPOKES"
  run rng square_centre.txt;                     expect_rc 0 && expect_out "$SQUARE_SPOKES"
  run rng --closed square_centre.txt;            expect_rc 0 && expect_out "$SQUARE_SPOKES"
  run beta --beta 1 square_centre.txt;           expect_rc 0 && expect_out "$SQUARE_ALL"
  run beta --beta 1 --closed square_centre.txt;  expect_rc 0 && expect_out "$SQUARE_SPOKES"
  run beta --beta 1.5 square_centre.txt;         expect_rc 0 && expect_out "$SQUARE_SPOKES"
  run beta --beta=2 square_centre.txt;           expect_rc 0 && expect_out "$SQUARE_SPOKES"
  run mst square_centre.txt;                     expect_rc 0 && expect_out "$SQUARE_SPOKES"
}

case_delaunay_cocircular() {
  # Four co-circular points: the Delaunay graph has both diagonals, a triangulation one.
  printf '0 0\n1 0\n1 1\n0 1\n' >square.txt
  run delaunay square.txt
  expect_rc 0 && expect_out '0 1\n0 2\n0 3\n1 2\n1 3\n2 3\n'
  run delaunay-triangulation square.txt
  expect_rc 0 || return
  [ "$(wc -l <out)" -eq 5 ] || fail "a triangulation of a square has 5 edges"
  grep -qx '0 1' out && grep -qx '1 2' out && grep -qx '2 3' out && grep -qx '0 3' out \
    || fail "the sides of the square"
  # Both diagonals are open-Gabriel edges (each is a diameter of the empty circle).
  run gabriel square.txt
  expect_rc 0 && expect_out '0 1\n0 2\n0 3\n1 2\n1 3\n2 3\n'
  run gabriel --closed square.txt
  expect_rc 0 && expect_out '0 1\n0 3\n1 2\n2 3\n'
}

case_input_3d() {
  # A tetrahedron and a far point: the MST joins the far point to its nearest vertex.
  printf '0 0 0\n2 0 0\n0 2 0\n0 0 2\n10 0 0.5\n' >points3.txt
  run mst points3.txt
  expect_rc 0 && expect_out '0 1\n0 2\n0 3\n1 4\n'
  run delaunay-triangulation points3.txt
  expect_rc 0 || return
  grep -qx '1 4' out || fail "edge 1 4 of the 3D triangulation"
}

case_few_points() {
  printf '1 2\n' >one.txt
  run gabriel one.txt
  expect_rc 0 && expect_out ''
  printf '1 2\n3 4\n' >two.txt
  run rng two.txt
  expect_rc 0 && expect_out '0 1\n'
  # Collinear points: a path.
  printf '0 0\n3 3\n1 1\n2 2\n' >line.txt
  run gabriel line.txt
  expect_rc 0 && expect_out '0 2\n1 3\n2 3\n'
}

case_exact_input() {
  # (1/5, 2/5) lies exactly on the circle with diameter (0,0)-(1,0), so --closed removes the edge
  # 0-1. Read as doubles, 0.2 and 0.4 put the point just outside the circle: the edge stays.
  printf '0 0\n1 0\n1/5 2/5\n' >fraction.txt
  printf '0 0\n1 0\n0.2 0.4\n' >decimal.txt
  run gabriel --closed --exact-input fraction.txt
  expect_rc 0 && expect_out '0 2\n1 2\n'
  run gabriel --closed --exact-input decimal.txt
  expect_rc 0 && expect_out '0 2\n1 2\n'
  run gabriel --exact-input fraction.txt
  expect_rc 0 && expect_out '0 1\n0 2\n1 2\n'
  run gabriel --closed decimal.txt
  expect_rc 0 && expect_out '0 1\n0 2\n1 2\n'
  # Fractions need --exact-input.
  run gabriel fraction.txt
  expect_error "fraction.txt:3: " "--exact-input"
  # An exact beta: the point (1/2, 1/2) is on the boundary of the lune of 0-1 for beta = 1, and the
  # lune grows with beta.
  printf '0 0\n1 0\n1/2 1/2\n' >half.txt
  run beta --beta 1 --exact-input half.txt
  expect_rc 0 && expect_out '0 1\n0 2\n1 2\n'
  run beta --beta 4/3 --exact-input --format json half.txt
  expect_rc 0 || return
  grep -q '"beta_exact": "4/3"' out || fail "exact beta in the JSON parameters"
  grep -q '\[0, 1\]' out && fail "edge 0-1 survives beta = 4/3"
  run beta --beta 4/3 half.txt
  expect_error "proximity_graph: " "--exact-input"
}

case_stdin() {
  make_square_centre
  run_stdin square_centre.txt rng -
  expect_rc 0 && expect_out "$SQUARE_SPOKES"
  printf '0 0\n1 x\n' >bad.txt
  run_stdin bad.txt rng -
  expect_error "<stdin>:2: "
}

case_comments_and_blank_lines() {
  printf '# a comment\n\n   \n0 0   # the origin\n\t1 0\r\n# another\n1 1\n\n0 1 #\n0.5 0.5' >commented.txt
  run gabriel --closed commented.txt
  expect_rc 0 && expect_out "$SQUARE_SPOKES"
  # Line numbers in errors count comments and blank lines.
  printf '# header\n\n0 0\n# more\n1 bad\n' >bad.txt
  run gabriel bad.txt
  expect_error "bad.txt:5: " "'bad'"
  # Numbers in other notations.
  printf '+0 0e0\n1.0 -0\n1E0 1.\n.0 1\n5e-1 0.5\n' >notation.txt
  run gabriel --closed notation.txt
  expect_rc 0 && expect_out "$SQUARE_SPOKES"
  run gabriel --closed --exact-input notation.txt
  expect_rc 0 && expect_out "$SQUARE_SPOKES"
  # A UTF-8 byte order mark, and an input whose name starts with '-'.
  printf '\357\273\2770 0\n1 0\n1 1\n0 1\n0.5 0.5\n' >-bom.txt
  run rng -- -bom.txt
  expect_rc 0 && expect_out "$SQUARE_SPOKES"
}

case_mesh_input() {
  cat >square.off <<'OFFEOF'
OFF
5 0 0
0 0 0
1 0 0
1 1 0
0 1 0
0.5 0.5 0
OFFEOF
  run rng square.off
  expect_rc 0 && expect_out "$SQUARE_SPOKES"
  cat >square.ply <<'PLYEOF'
ply
format ascii 1.0
element vertex 5
property float x
property float y
property float z
end_header
0 0 0
1 0 0
1 1 0
0 1 0
0.5 0.5 0
PLYEOF
  run rng --format json square.ply
  expect_rc 0 || return
  grep -q '"dimension": 3' out && grep -q '"number_of_edges": 4' out || fail "PLY input"
  printf 'not a mesh\n' >broken.ply
  run rng broken.ply
  expect_error "proximity_graph: broken.ply: "
  printf 'OFF\n3 0 0\n0 0 0\n1 1 1\n' >truncated.off
  run rng truncated.off
  expect_error "proximity_graph: truncated.off: " "3 vertices"
  run rng missing.ply
  expect_error "proximity_graph: " "missing.ply"
}

case_duplicates_merge() {
  printf '0 0\n1 0\n1 1\n0 1\n0.5 0.5\n1 0\n1.0 0.0\n' >dups.txt
  run rng dups.txt
  expect_rc 0 && expect_out "$SQUARE_SPOKES" || return
  grep -q 'merged 1 group of duplicate points' err || fail "merge note on stderr"
  grep -q 'line 6 repeats line 2' err || fail "merge note names the lines"
  run rng --duplicates merge --quiet dups.txt
  expect_rc 0 && expect_out "$SQUARE_SPOKES" && expect_empty_stderr
}

case_duplicates_error() {
  printf '# points\n0 0\n1 0\n1 1\n0 1\n1 0\n' >dups.txt
  run gabriel --duplicates error dups.txt
  expect_error "dups.txt:6: " "line 3"
  run gabriel --duplicates error --exact-input --quiet dups.txt
  expect_error "dups.txt:6: " "line 3"
  # Exactly: 1/10 equals 0.1, and 0.1 differs from 0.10000000000000001 only as a double.
  printf '0.1 0\n1/10 0\n' >tenth.txt
  run gabriel --duplicates error --exact-input tenth.txt
  expect_error "tenth.txt:2: " "line 1"
  printf '0.1 0\n0.10000000000000001 0\n' >tenth.txt
  run gabriel --duplicates error tenth.txt
  expect_error "tenth.txt:2: " "line 1"
  run gabriel --duplicates error --exact-input tenth.txt
  expect_rc 0 && expect_out '0 1\n'
  run gabriel --duplicates=maybe tenth.txt
  expect_error "proximity_graph: " "--duplicates"
}

# ---------------------------------------------------------------------------------------------
# Sphere-of-influence, unit disk and k-nearest-neighbour graphs

# Five points on the x axis at 0, 1, 3, 6 and 10 (gaps 1, 2, 3, 4), indices 0 to 4.
#   distances   0-1: 1  0-2: 3  0-3: 6  0-4: 10  1-2: 2  1-3: 5  1-4: 9  2-3: 3  2-4: 7  3-4: 4
#   r = 1 radii (nearest other point):        1, 1, 2, 3, 4
#   r = 2 radii (second nearest, ties count): 3, 2, 3, 4, 7   (point 2: 2, then 3 twice)
make_line5() {
  printf '0 0\n1 0\n3 0\n6 0\n10 0\n' >line5.txt
}
# SIG, d <= r_p + r_q: 0-1 1<=2, 0-2 3<=3 (equal), 1-2 2<=3, 2-3 3<=5, 3-4 4<=7; not 0-3 6>4,
# 0-4 10>5, 1-3 5>4, 1-4 9>5, 2-4 7>6. --strict drops 0-2.
LINE5_SIG='0 1\n0 2\n1 2\n2 3\n3 4\n'
LINE5_SIG_STRICT='0 1\n1 2\n2 3\n3 4\n'

case_sig_line() {
  make_line5
  run sig line5.txt;                 expect_rc 0 && expect_out "$LINE5_SIG" && expect_empty_stderr
  run sig --strict line5.txt;        expect_rc 0 && expect_out "$LINE5_SIG_STRICT"
  run sig --r 1 line5.txt;           expect_rc 0 && expect_out "$LINE5_SIG"
  run rsig line5.txt;                expect_rc 0 && expect_out "$LINE5_SIG"
  run sig --exact-input line5.txt;   expect_rc 0 && expect_out "$LINE5_SIG"
  # The same points in 3D, on the line t * (2, 1, 2), whose length is 3: every distance is 3
  # times the one above, so the graph is the same.
  printf '0 0 0\n2 1 2\n6 3 6\n12 6 12\n20 10 20\n' >line5_3d.txt
  run sig line5_3d.txt;              expect_rc 0 && expect_out "$LINE5_SIG"
  run sig --strict line5_3d.txt;     expect_rc 0 && expect_out "$LINE5_SIG_STRICT"
}

case_rsig_line() {
  make_line5
  # r = 2: every pair is an edge; 0-4 (10 <= 3 + 7) and 1-4 (9 <= 2 + 7) only with equality.
  run rsig --r 2 line5.txt
  expect_rc 0 && expect_out '0 1\n0 2\n0 3\n0 4\n1 2\n1 3\n1 4\n2 3\n2 4\n3 4\n'
  run rsig --r=2 --strict line5.txt
  expect_rc 0 && expect_out '0 1\n0 2\n0 3\n1 2\n1 3\n2 3\n2 4\n3 4\n'
  # Pruning the 10 edges with F = 0: sorted lengths 1 2 3 3 4 5 6 7 9 10, Q1 = 3,
  # Q3 = x[6] + 0.75 (x[7] - x[6]) = 6.75: the edges 2-4 (7), 1-4 (9) and 0-4 (10) are virtual.
  run rsig --r 2 --prune 0 --quiet line5.txt
  expect_rc 0 && expect_out '0 1\n0 2\n0 3\n1 2\n1 3\n2 3\n3 4\n' && expect_empty_stderr
  run rsig --r 2 --prune 0 line5.txt
  expect_rc 0 || return
  grep -q 'note: --prune 0: 3 edges of 10 are at least 6.75 long and virtual' err || fail "prune note on stderr"
  run rsig --r 4 line5.txt
  expect_rc 0 || return
  [ "$(wc -l <out)" -eq 10 ] || fail "r = 4 on five points: the complete graph"
}

# Two rows of 30 points, spaced 1 along x and 2.5 apart, jittered by a fixed pattern.
make_two_rows() {
  awk 'BEGIN { for(i = 0; i < 60; i++) printf "%.6f %.6f\n", int(i / 2) + ((i * 7) % 5 - 2) * 0.02, (i % 2) * 2.5 + ((i * 13) % 7 - 3) * 0.02 }' >rows.txt
}

case_esig() {
  make_two_rows
  # Axis ratio 1: every ellipsoid is the sphere of influence, the graph the r-SIG's, edge for edge.
  run rsig --r 3 rows.txt;                       expect_rc 0 && cp out rsig3.txt
  run esig --axis-ratio 1 rows.txt;              expect_rc 0 && cmp -s out rsig3.txt || fail "esig --axis-ratio 1 differs from rsig --r 3"
  run esig --r 3 --axis-ratio 1 --k-pca 2 rows.txt; expect_rc 0 && cmp -s out rsig3.txt || fail "esig --r 3 --axis-ratio 1 differs"
  # Oriented by their own row (4 PCA neighbours), the flat ellipsoids join the rows by far fewer
  # edges than the spheres of the r-SIG (16 against 187).
  run esig --k-pca 4 rows.txt
  expect_rc 0 || return
  local cross_e cross_s
  cross_e=$(awk '($1 % 2) != ($2 % 2)' out | wc -l)
  cross_s=$(awk '($1 % 2) != ($2 % 2)' rsig3.txt | wc -l)
  [ "$((10 * cross_e))" -lt "$cross_s" ] || fail "esig joins the rows by $cross_e edges, rsig --r 3 by $cross_s"
  run esig rows.txt
  expect_rc 0 || return
  # Strict never adds an edge; pruning marks some virtual.
  cp out esig.txt
  run esig --strict rows.txt
  expect_rc 0 && [ -z "$(comm -23 <(sort out) <(sort esig.txt))" ] || fail "esig --strict has an edge esig has not"
  run esig --prune 0 --virtual rows.txt
  expect_rc 0 && grep -q ' virtual$' out || fail "esig --prune 0 --virtual lists no virtual edge"
  # json: the parameters and, per point, two semi-axes (ascending) and two unit directions.
  run esig --format json rows.txt
  expect_rc 0 || return
  grep -q '"parameters": {"r": 3, "prune": null, "k_pca": 8, "axis_ratio": 0.25, "strict": false' out ||
    fail "esig json parameters"
  [ "$(sed -n '/"semi_axes": \[/,/^  \]/p' out | grep -c '^    \[')" -eq 60 ] || fail "esig json: 60 semi-axis pairs"
  awk '/"semi_axes": \[/ { on = 1; next } on && /^  \]/ { on = 0 } on { gsub(/[][,]/, " "); if(!($1 > 0 && $1 <= $2)) bad = 1 } END { exit bad }' out ||
    fail "esig json: semi-axes not positive and ascending"
  # ply: the vertex properties of the ellipses; svg: one ellipse per point.
  run esig --format ply rows.txt
  expect_rc 0 && grep -q '^property double semi_axis_1$' out && grep -q '^property double axis_1_1$' out ||
    fail "esig ply properties"
  run esig --format svg rows.txt
  expect_rc 0 && [ "$(grep -c '<ellipse ' out)" -eq 60 ] || fail "esig svg: 60 ellipses"
  # Errors: the options' values, and too few points for the PCA neighbours.
  check_error "proximity_graph: " "--axis-ratio must be in (0, 1]" esig --axis-ratio 0 rows.txt
  check_error "proximity_graph: " "--axis-ratio must be in (0, 1]" esig --axis-ratio 1.5 rows.txt
  check_error "proximity_graph: " "not a number"                   esig --axis-ratio abc rows.txt
  check_error "proximity_graph: " "--k-pca"                        esig --k-pca 0 rows.txt
  check_error "proximity_graph: rows.txt: " "needs at least 61 distinct points" esig --k-pca 60 rows.txt
  check_error "proximity_graph: option '--k-pca' does not apply to the rsig graph" "esig" rsig --k-pca 4 rows.txt
}

case_sig_prune() {
  make_line5
  # The SIG edge lengths 1 3 2 3 4, sorted 1 2 3 3 4: Q1 = 2, Q3 = 3, IQR = 1.
  # F = 1: threshold 4, edge 3-4 is virtual. F = 0: threshold 3, edges 0-2, 2-3 and 3-4.
  run sig --prune 1 line5.txt
  expect_rc 0 && expect_out '0 1\n0 2\n1 2\n2 3\n' || return
  grep -q 'note: --prune 1: 1 edge of 5 is at least 4 long and virtual (left out; --virtual lists them)' err \
    || fail "prune note on stderr"
  run sig --prune 1 --virtual --quiet line5.txt
  expect_rc 0 && expect_out '0 1\n0 2\n1 2\n2 3\n3 4 virtual\n' && expect_empty_stderr
  run sig --prune=0 --quiet line5.txt
  expect_rc 0 && expect_out '0 1\n1 2\n'
  run sig --prune 0 --virtual --quiet line5.txt
  expect_rc 0 && expect_out '0 1\n0 2 virtual\n1 2\n2 3 virtual\n3 4 virtual\n'
  # A large factor prunes nothing.
  run sig --prune 100 --virtual --quiet line5.txt
  expect_rc 0 && expect_out "$LINE5_SIG"
}

case_sig_prune_formats() {
  make_line5
  run sig --prune 1 --format json --quiet line5.txt
  expect_rc 0 || return
  if find_python; then
    "$PYTHON" - out <<'PYEOF' || fail "JSON of the pruned SIG"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["graph"] == "sig" and d["dimension"] == 2 and d["number_of_points"] == 5, d
assert d["edges"] == [[0, 1], [0, 2], [1, 2], [2, 3], [3, 4]], d
assert d["number_of_edges"] == 5 and d["number_of_virtual_edges"] == 1, d
assert d["virtual"] == [4], d
assert d["prune_threshold"] == 4, d
assert d["radius"] == [1, 1, 2, 3, 4], d
p = d["parameters"]
assert p["r"] == 1 and p["prune"] == 1 and p["strict"] is False, p
PYEOF
  else
    grep -q '"virtual": \[4\]' out && grep -q '"prune_threshold": 4' out || fail "JSON of the pruned SIG"
  fi
  # Without --prune: no virtual edges, no threshold; the radii are there.
  run rsig --r 2 --format json line5.txt
  expect_rc 0 || return
  grep -q '"virtual": \[\]' out && grep -q '"prune_threshold": null' out && grep -q '"prune": null' out \
    || fail "JSON of the unpruned r-SIG"
  if find_python; then
    "$PYTHON" - out <<'PYEOF' || fail "JSON radii of the r-SIG"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["radius"] == [3, 2, 3, 4, 7], d
assert d["parameters"]["r"] == 2, d
PYEOF
  fi

  run sig --prune 1 --format ply --quiet line5.txt
  expect_rc 0 || return
  grep -qx 'property double radius' out || fail "PLY vertex property radius"
  grep -qx 'property uchar virtual' out || fail "PLY edge property virtual"
  grep -qx 'element edge 5' out || fail "PLY edge count"
  local body
  body=$(sed -n '/^end_header$/,$p' out | tail -n +2)
  [ "$(printf '%s\n' "$body" | head -n 5 | tail -n 1)" = "10 0 0 4" ] || fail "PLY vertex 4 with its radius"
  [ "$(printf '%s\n' "$body" | tail -n 5 | tr '\n' ',')" = "0 1 0,0 2 0,1 2 0,2 3 0,3 4 1," ] \
    || fail "PLY edges with the virtual flag"

  run sig --prune 0 --format svg --quiet line5.txt
  expect_rc 0 || return
  [ "$(grep -c '<line ' out)" -eq 5 ] || fail "SVG: not 5 <line> elements"
  grep -q 'stroke-dasharray' out || fail "SVG: virtual edges not dashed"
  if find_python; then
    "$PYTHON" - out <<'PYEOF' || fail "SVG of the pruned SIG"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
ns = "{http://www.w3.org/2000/svg}"
dashed = [g for g in root.iter(ns + "g") if g.get("stroke-dasharray")]
assert len(dashed) == 1 and dashed[0].get("class") == "virtual", dashed
assert len(dashed[0].findall(ns + "line")) == 3
assert len(root.findall(".//" + ns + "line")) == 5
PYEOF
  fi
  # Without virtual edges the drawing has no dashed group.
  run sig --format svg line5.txt
  expect_rc 0 || return
  grep -q 'stroke-dasharray' out && fail "SVG: dashed group without virtual edges"
  return 0
}

case_sig_duplicates() {
  # line5 with point 2 repeated as point 5 and point 0 as point 6: the same graph on the
  # lowest indices, and the repeated points share the radius of their site.
  printf '0 0\n1 0\n3 0\n6 0\n10 0\n3.0 0\n0.0 0\n' >dups.txt
  run sig dups.txt
  expect_rc 0 && expect_out "$LINE5_SIG" || return
  grep -q 'merged 2 groups of duplicate points' err || fail "merge note on stderr"
  run sig --format json --quiet dups.txt
  expect_rc 0 || return
  if find_python; then
    "$PYTHON" - out <<'PYEOF' || fail "JSON of the SIG with duplicates"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["number_of_points"] == 7, d
assert d["duplicate_groups"] == [[0, 6], [2, 5]], d
assert d["radius"] == [1, 1, 2, 3, 4, 2, 1], d
PYEOF
  fi
  run sig --duplicates error dups.txt
  expect_error "dups.txt:6: " "line 3"
}

case_udg_line() {
  make_line5
  # R = 3: the pairs at distance <= 3 are 0-1 (1), 0-2 (3), 1-2 (2), 2-3 (3); 0-2 and 2-3 are at
  # distance exactly R and go with --strict.
  run udg --radius 3 line5.txt;             expect_rc 0 && expect_out '0 1\n0 2\n1 2\n2 3\n' && expect_empty_stderr
  run udg --radius 3 --strict line5.txt;    expect_rc 0 && expect_out '0 1\n1 2\n'
  run udg --radius=3.0 line5.txt;           expect_rc 0 && expect_out '0 1\n0 2\n1 2\n2 3\n'
  run udg --radius 3 --exact-input line5.txt;  expect_rc 0 && expect_out '0 1\n0 2\n1 2\n2 3\n'
  run udg --radius 0.5 line5.txt;           expect_rc 0 && expect_out ''
  run udg --radius 100 line5.txt
  expect_rc 0 && [ "$(wc -l <out)" -eq 10 ] || fail "R = 100: the complete graph"
  run udg --radius 3 --format json line5.txt
  expect_rc 0 || return
  grep -q '"radius": 3' out && grep -q '"strict": false' out && grep -q '"number_of_edges": 4' out \
    || fail "JSON of the unit disk graph"
  grep -q '"virtual"' out && fail "JSON of the unit disk graph mentions virtual edges"
  return 0
}

case_udg_exact() {
  # (0.3, 0.4) is at distance exactly 1/2 from the origin, but the doubles nearest to 0.3 and 0.4
  # put it 1.1e-17 (in squared distance) farther than 0.5^2.
  printf '0 0\n0.3 0.4\n' >pair.txt
  run udg --radius 0.5 pair.txt;                          expect_rc 0 && expect_out ''
  run udg --radius 0.5 --exact-input pair.txt;            expect_rc 0 && expect_out '0 1\n'
  run udg --radius 1/2 --exact-input pair.txt;            expect_rc 0 && expect_out '0 1\n'
  run udg --radius 0.5 --exact-input --strict pair.txt;   expect_rc 0 && expect_out ''
  # An exact fraction as radius: 1/3 is exactly the distance; the double below 1/3 is too short.
  printf '0 0\n1/3 0\n' >third.txt
  run udg --radius 1/3 --exact-input third.txt;           expect_rc 0 && expect_out '0 1\n'
  run udg --radius 1/3 --exact-input --strict third.txt;  expect_rc 0 && expect_out ''
  run udg --radius 0.3333333333333333 --exact-input third.txt;  expect_rc 0 && expect_out ''
  run udg --radius 1/3 --exact-input --format json third.txt
  expect_rc 0 || return
  grep -q '"radius_exact": "1/3"' out || fail "exact radius in the JSON parameters"
  run udg --radius 0.5 third.txt
  expect_error "third.txt:2: " "--exact-input"
  run udg --radius 1/3 pair.txt
  expect_error "proximity_graph: --radius '1/3'" "--exact-input"
}

# k = 2 on line5, nearest first, equal distances by index (point 2 has 0 and 3 at distance 3):
#   0: 1 2   1: 0 2   2: 1 0   3: 2 4   4: 3 2
case_knn_line() {
  make_line5
  run knn --k 2 line5.txt
  expect_rc 0 && expect_out '0 1\n0 2\n1 0\n1 2\n2 1\n2 0\n3 2\n3 4\n4 3\n4 2\n' && expect_empty_stderr
  # symmetric: either list; mutual: both lists (not 2-3 nor 2-4, which only 3 and 4 list).
  run knn --k 2 --symmetric line5.txt;  expect_rc 0 && expect_out '0 1\n0 2\n1 2\n2 3\n2 4\n3 4\n'
  run knn --k 2 --mutual line5.txt;     expect_rc 0 && expect_out '0 1\n0 2\n1 2\n3 4\n'
  run knn --k=1 line5.txt;              expect_rc 0 && expect_out '0 1\n1 0\n2 1\n3 2\n4 3\n'
  run knn --k 1 --mutual line5.txt;     expect_rc 0 && expect_out '0 1\n'
  run knn --k 4 --exact-input line5.txt
  expect_rc 0 || return
  # Point 2 (at 3): 1 at distance 2, then 0 and 3 at distance 3, then 4 at 7.
  [ "$(wc -l <out)" -eq 20 ] && [ "$(sed -n 9,12p out | tr '\n' ',')" = "2 1,2 0,2 3,2 4," ] \
    || fail "k = 4: the row of point 2"
  # A repeated point is one site: no row of its own, and never a neighbour.
  printf '0 0\n1 0\n3 0\n6 0\n10 0\n3 0\n' >dups.txt
  run knn --k 2 dups.txt
  expect_rc 0 && expect_out '0 1\n0 2\n1 0\n1 2\n2 1\n2 0\n3 2\n3 4\n4 3\n4 2\n' || return
  grep -q 'merged 1 group of duplicate points' err || fail "merge note on stderr"
}

# The nearest centroid neighbours, k = 2: point 2 (at 3) has 1 (at 1) nearest, then r = 2*3 - 1 = 5
# makes 3 (at 6) the second, where the k-NN has 0 (at 0); the other rows are those of knn.
case_ncn_line() {
  make_line5
  run ncn --k 2 line5.txt
  expect_rc 0 && expect_out '0 1\n0 2\n1 0\n1 2\n2 1\n2 3\n3 2\n3 4\n4 3\n4 2\n' && expect_empty_stderr || return
  run ncn --k 2 --mutual line5.txt;  expect_rc 0 && expect_out '0 1\n1 2\n2 3\n3 4\n' || return
  run ncn --k 2 --exact-input line5.txt
  expect_rc 0 && expect_out '0 1\n0 2\n1 0\n1 2\n2 1\n2 3\n3 2\n3 4\n4 3\n4 2\n' || return
  run ncn line5.txt
  expect_error "proximity_graph: " "--k" || return
  run ncn --k 5 line5.txt
  expect_error "proximity_graph: " "distinct points"
}

case_knn_ties() {
  # The square with its centre: the centre is nearest to every corner, then the two adjacent
  # corners tie at distance 1 and the lower index comes first; the centre's four corners all
  # tie and give 0 and 1.
  make_square_centre
  run knn --k 2 square_centre.txt
  expect_rc 0 && expect_out '0 4\n0 1\n1 4\n1 0\n2 4\n2 1\n3 4\n3 0\n4 0\n4 1\n'
  run knn --k 2 --symmetric square_centre.txt;  expect_rc 0 && expect_out '0 1\n0 3\n0 4\n1 2\n1 4\n2 4\n3 4\n'
  run knn --k 2 --mutual square_centre.txt;     expect_rc 0 && expect_out '0 1\n0 4\n1 4\n'
}

case_knn_formats() {
  make_line5
  run knn --k 2 --format json line5.txt
  expect_rc 0 || return
  if find_python; then
    "$PYTHON" - out <<'PYEOF' || fail "JSON of the directed k-NN graph"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["graph"] == "knn" and d["directed"] is True, d
assert d["parameters"]["k"] == 2 and d["parameters"]["kind"] == "directed", d
assert d["number_of_edges"] == 10, d
assert d["edges"][4:6] == [[2, 1], [2, 0]], d
assert "virtual" not in d and "radius" not in d, d
PYEOF
  else
    grep -q '"directed": true' out || fail "JSON of the directed k-NN graph"
  fi
  run knn --k 2 --mutual --format json line5.txt
  expect_rc 0 || return
  grep -q '"directed": false' out && grep -q '"kind": "mutual"' out && grep -q '"number_of_edges": 4' out \
    || fail "JSON of the mutual k-NN graph"
  run knn --k 2 --format svg line5.txt
  expect_rc 0 || return
  [ "$(grep -c '<line ' out)" -eq 10 ] || fail "SVG: not 10 <line> elements"
  grep -q 'marker-end="url(#arrow)"' out || fail "SVG: directed edges without arrows"
  if find_python; then
    "$PYTHON" - out <<'PYEOF' || fail "SVG of the k-NN graph is not well-formed"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
ns = "{http://www.w3.org/2000/svg}"
assert root.find(".//" + ns + "marker") is not None
PYEOF
  fi
  run knn --k 2 --format ply line5.txt
  expect_rc 0 || return
  grep -qx 'element edge 10' out && grep -q '^comment directed edges' out || fail "PLY of the k-NN graph"
}

# The line5 points in 5D, on the line t * (1, 1, -1, 1, 0) + (0, 0, 0, 0, 5), whose direction has
# length 2: every distance is twice that of line5, so the graphs are those of line5 (with R doubled).
make_line5_5d() {
  printf '0 0 0 0 5\n1 1 -1 1 5\n3 3 -3 3 5\n6 6 -6 6 5\n10 10 -10 10 5\n' >line5_5d.txt
}

case_any_dimension() {
  make_line5_5d
  run sig line5_5d.txt;                    expect_rc 0 && expect_out "$LINE5_SIG" && expect_empty_stderr
  run sig --strict line5_5d.txt;           expect_rc 0 && expect_out "$LINE5_SIG_STRICT"
  run sig --exact-input line5_5d.txt;      expect_rc 0 && expect_out "$LINE5_SIG"
  run rsig --r 2 --prune 0 --quiet line5_5d.txt
  expect_rc 0 && expect_out '0 1\n0 2\n0 3\n1 2\n1 3\n2 3\n3 4\n'
  run udg --radius 6 line5_5d.txt;         expect_rc 0 && expect_out '0 1\n0 2\n1 2\n2 3\n'
  run udg --radius 6 --strict line5_5d.txt;  expect_rc 0 && expect_out '0 1\n1 2\n'
  run udg --radius 6 --exact-input line5_5d.txt;  expect_rc 0 && expect_out '0 1\n0 2\n1 2\n2 3\n'
  run knn --k 2 line5_5d.txt
  expect_rc 0 && expect_out '0 1\n0 2\n1 0\n1 2\n2 1\n2 0\n3 2\n3 4\n4 3\n4 2\n'
  run knn --k 2 --mutual --exact-input line5_5d.txt;  expect_rc 0 && expect_out '0 1\n0 2\n1 2\n3 4\n'
  run sig --format json line5_5d.txt
  expect_rc 0 || return
  grep -q '"dimension": 5' out && grep -q '"number_of_edges": 5' out || fail "JSON of 5D points"
  # Exactly: (0.3, 0.4, 0, 0, 0) is at distance 1/2 from the origin (see udg_exact).
  printf '0 0 0 0 0\n0.3 0.4 0 0 0\n' >pair5.txt
  run udg --radius 0.5 pair5.txt;                expect_rc 0 && expect_out ''
  run udg --radius 0.5 --exact-input pair5.txt;  expect_rc 0 && expect_out '0 1\n'
  # 4D and 7D; a 7D point that repeats another is merged.
  printf '0 0 0 0\n1 0 0 0\n0 2 0 0\n0 0 0 4\n' >p4.txt
  run knn --k 1 p4.txt;                    expect_rc 0 && expect_out '0 1\n1 0\n2 0\n3 0\n'
  printf '1 2 3 4 5 6 7\n1 2 3 4 5 6 8\n1 2 3 4 5 6 7\n' >p7.txt
  run udg --radius 1 --quiet p7.txt;       expect_rc 0 && expect_out '0 1\n'
  # The lune graphs and the spanning tree work in any dimension (collinear: consecutive pairs);
  # the Delaunay graphs stay 2D / 3D.
  run gabriel line5_5d.txt;                expect_rc 0 && expect_out '0 1\n1 2\n2 3\n3 4\n'
  run rng --closed line5_5d.txt;           expect_rc 0 && expect_out '0 1\n1 2\n2 3\n3 4\n'
  run beta --beta 1.5 line5_5d.txt;        expect_rc 0 && expect_out '0 1\n1 2\n2 3\n3 4\n'
  run mst line5_5d.txt;                    expect_rc 0 && expect_out '0 1\n1 2\n2 3\n3 4\n'
  run delaunay line5_5d.txt
  expect_error "line5_5d.txt:1: " "2D or 3D"
}

case_any_dimension_formats() {
  make_line5_5d
  run sig --format ply line5_5d.txt
  expect_error "proximity_graph: " "2D or 3D"
  run knn --k 1 --format svg line5_5d.txt
  expect_error "proximity_graph: " "2D"
  run udg --radius 1 -o drawing.svg line5_5d.txt
  expect_error "proximity_graph: " "2D"
  [ ! -e drawing.svg ] || fail "output file after an error"
}

# check_error PREFIX SUBSTRING ARGS...: the program, run with ARGS and -o FILE, fails as
# expect_error checks and leaves no file behind.
check_error() {
  local prefix=$1 substring=$2
  shift 2
  rm -rf errdir
  mkdir errdir
  run "$@" -o errdir/result.json
  expect_error "$prefix" "$substring" || return 1
  [ -z "$(ls -A errdir)" ] || { fail "files left after an error: $(ls -A errdir)"; return 1; }
}

case_bad_r() {
  make_line5
  check_error "proximity_graph: " "rsig --r 2"     sig --r 2 line5.txt
  check_error "proximity_graph: " "--r"            rsig --r 0 line5.txt
  check_error "proximity_graph: " "integer"        rsig --r 1.5 line5.txt
  check_error "proximity_graph: " "integer"        rsig --r -1 line5.txt
  check_error "proximity_graph: " "not a number"   rsig --r abc line5.txt
  check_error "proximity_graph: " "too large"      rsig --r 99999999999999999999999 line5.txt
  run rsig line5.txt --r
  expect_error "proximity_graph: option '--r' requires an argument"
  # r must be smaller than the number of distinct points.
  check_error "proximity_graph: line5.txt: " "distinct points"    rsig --r 5 line5.txt
  printf '1 2\n' >one.txt
  check_error "proximity_graph: one.txt: " "distinct points"      sig one.txt
  printf '0 0\n1 1\n0 0\n1 1\n' >two_sites.txt
  check_error "proximity_graph: two_sites.txt: " "distinct points"  rsig --r 2 --quiet two_sites.txt
}

case_bad_prune() {
  make_line5
  check_error "proximity_graph: " "at least 0"          sig --prune -1 line5.txt
  check_error "proximity_graph: " "not a finite number" sig --prune nan line5.txt
  check_error "proximity_graph: " "not a finite number" rsig --prune inf line5.txt
  check_error "proximity_graph: " "not a number"        sig --prune abc line5.txt
  check_error "proximity_graph: " "--prune"             sig --virtual line5.txt
}

case_bad_radius() {
  make_line5
  check_error "proximity_graph: " "--radius"            udg line5.txt
  check_error "proximity_graph: " "positive"            udg --radius 0 line5.txt
  check_error "proximity_graph: " "positive"            udg --radius -1 line5.txt
  check_error "proximity_graph: " "positive"            udg --radius 0/5 --exact-input line5.txt
  check_error "proximity_graph: " "not a number"        udg --radius abc line5.txt
  check_error "proximity_graph: " "not a finite number" udg --radius nan line5.txt
  check_error "proximity_graph: " "not a finite number" udg --radius inf --exact-input line5.txt
  check_error "proximity_graph: " "--exact-input"       udg --radius 1/2 line5.txt
  check_error "proximity_graph: " "zero denominator"    udg --radius 1/0 --exact-input line5.txt
}

case_bad_k() {
  make_line5
  check_error "proximity_graph: " "--k"                 knn line5.txt
  check_error "proximity_graph: " "integer >= 1"        knn --k 0 line5.txt
  check_error "proximity_graph: " "integer >= 1"        knn --k 2.5 line5.txt
  check_error "proximity_graph: " "not a number"        knn --k two line5.txt
  check_error "proximity_graph: " "exclude each other"  knn --k 2 --symmetric --mutual line5.txt
  # k must be smaller than the number of distinct points.
  check_error "proximity_graph: line5.txt: " "distinct points"         knn --k 5 line5.txt
  check_error "proximity_graph: line5.txt: " "distinct points"         knn --k 7 --mutual line5.txt
  printf '0 0\n1 1\n0 0\n' >dups.txt
  check_error "proximity_graph: dups.txt: " "distinct points"          knn --k 2 --quiet dups.txt
}

case_bad_graph_options() {
  make_line5
  # Options of one graph are errors with the others, and the message names those that take them.
  check_error "proximity_graph: option '--strict' does not apply to the gabriel graph" "sig, rsig, esig, udg" \
              gabriel --strict line5.txt
  check_error "proximity_graph: option '--strict' does not apply to the knn graph" "" knn --k 1 --strict line5.txt
  check_error "proximity_graph: option '--k' does not apply to the udg graph" "knn" udg --radius 1 --k 2 line5.txt
  check_error "proximity_graph: option '--radius' does not apply to the sig graph" "udg" sig --radius 1 line5.txt
  check_error "proximity_graph: option '--prune' does not apply to the mst graph" "sig, rsig" mst --prune 1 line5.txt
  check_error "proximity_graph: option '--prune' does not apply to the udg graph" "" udg --radius 1 --prune 1 line5.txt
  check_error "proximity_graph: option '--virtual' does not apply to the knn graph" "" knn --k 1 --virtual line5.txt
  check_error "proximity_graph: option '--r' does not apply to the knn graph" "rsig" knn --k 1 --r 1 line5.txt
  check_error "proximity_graph: option '--symmetric' does not apply to the rng graph" "knn" rng --symmetric line5.txt
  check_error "proximity_graph: option '--mutual' does not apply to the sig graph" "knn" sig --mutual line5.txt
  check_error "proximity_graph: option '--closed' does not apply to the sig graph" "gabriel" sig --closed line5.txt
  check_error "proximity_graph: option '--beta' does not apply to the knn graph" "beta" knn --k 1 --beta 2 line5.txt
  check_error "proximity_graph: option '--strict' takes no argument" "" udg --radius 1 --strict=yes line5.txt
  check_error "proximity_graph: option '--radius' requires an argument" "" udg --radius --strict line5.txt
}

# ---------------------------------------------------------------------------------------------
# Bad input

case_bad_nan() {
  printf '0 0\n1 1\nnan 2\n' >bad.txt
  run gabriel bad.txt
  expect_error "bad.txt:3: " "not a finite number"
  printf '0 0\n1 -NaN\n' >bad.txt
  run gabriel --exact-input bad.txt
  expect_error "bad.txt:2: " "not a finite number"
}

case_bad_inf() {
  printf '0 0\n1 inf\n' >bad.txt
  run rng bad.txt
  expect_error "bad.txt:2: " "not a finite number"
  printf '0 0\n-Infinity 1\n' >bad.txt
  run rng bad.txt
  expect_error "bad.txt:2: " "not a finite number"
  printf '0 0\n1e400 1\n' >bad.txt
  run rng bad.txt
  expect_error "bad.txt:2: " "out of the range"
}

case_bad_token() {
  for token in abc 1.2.3 1e 0x10 1,5 -- 3/0 '1/'; do
    printf '0 0\n1 %s\n' "$token" >bad.txt
    run mst bad.txt
    expect_error "bad.txt:2: " "'$token'" || return
  done
  printf '0 0\n1 3/0\n' >bad.txt
  run mst --exact-input bad.txt
  expect_error "bad.txt:2: " "zero denominator"
}

case_bad_mixed_dimensions() {
  printf '0 0\n1 0\n1 1 1\n' >bad.txt
  run gabriel bad.txt
  expect_error "bad.txt:3: " "expected 2 coordinates, found 3"
  printf '# 3D\n0 0 0\n\n1 0\n' >bad.txt
  run gabriel bad.txt
  expect_error "bad.txt:4: " "expected 3 coordinates, found 2"
}

case_bad_dimension() {
  printf '1\n2\n3\n' >bad.txt
  run delaunay bad.txt
  expect_error "bad.txt:1: " "2D or 3D"
  printf '# 4D\n1 2 3 4\n' >bad.txt
  run delaunay-triangulation bad.txt
  expect_error "bad.txt:2: " "2D or 3D"
}

case_bad_empty() {
  : >empty.txt
  run gabriel empty.txt
  expect_error "proximity_graph: " "no points"
  printf '# only a comment\n\n  \n' >empty.txt
  run gabriel empty.txt
  expect_error "proximity_graph: " "no points"
  run_stdin empty.txt gabriel -
  expect_error "proximity_graph: " "no points"
}

case_bad_missing_file() {
  run gabriel does-not-exist.txt
  expect_error "proximity_graph: " "does-not-exist.txt"
  mkdir -p a_directory
  run gabriel a_directory
  expect_error "proximity_graph: " "a_directory"
}

case_bad_command_line() {
  make_square_centre
  run
  expect_error "proximity_graph: " "usage"
  run gabriel
  expect_error "proximity_graph: " "INPUT"
  run voronoi square_centre.txt
  expect_error "proximity_graph: unknown graph 'voronoi'"
  run gabrial square_centre.txt
  expect_error "proximity_graph: unknown graph 'gabrial'" "gabriel"
  run gabriel square_centre.txt square_centre.txt
  expect_error "proximity_graph: " "unexpected argument"
}

case_bad_unknown_option() {
  make_square_centre
  run gabriel --open square_centre.txt
  expect_error "proximity_graph: unknown option '--open'"
  run gabriel -x square_centre.txt
  expect_error "proximity_graph: unknown option '-x'"
  run gabriel --closed=yes square_centre.txt
  expect_error "proximity_graph: " "takes no argument"
  run gabriel --format xml square_centre.txt
  expect_error "proximity_graph: " "'xml'"
  run mst --closed square_centre.txt
  expect_error "proximity_graph: " "does not apply"
  run rng --beta 2 square_centre.txt
  expect_error "proximity_graph: " "does not apply"
}

case_bad_missing_argument() {
  make_square_centre
  run gabriel square_centre.txt -o
  expect_error "proximity_graph: option '-o' requires an argument"
  run beta square_centre.txt --beta
  expect_error "proximity_graph: option '--beta' requires an argument"
  run beta --beta --closed square_centre.txt
  expect_error "proximity_graph: option '--beta' requires an argument"
  run gabriel --format square_centre.txt
  expect_error "proximity_graph: " "--format"
  run gabriel square_centre.txt --duplicates
  expect_error "proximity_graph: option '--duplicates' requires an argument"
}

case_bad_beta() {
  make_square_centre
  run beta square_centre.txt
  expect_error "proximity_graph: " "--beta"
  run beta --beta 0.5 square_centre.txt
  expect_error "proximity_graph: " "at least 1"
  run beta --beta 0.99999 --exact-input square_centre.txt
  expect_error "proximity_graph: " "at least 1"
  run beta --beta -3 square_centre.txt
  expect_error "proximity_graph: " "at least 1"
  run beta --beta abc square_centre.txt
  expect_error "proximity_graph: " "not a number"
  run beta --beta nan square_centre.txt
  expect_error "proximity_graph: " "not a finite number"
  run beta --beta inf square_centre.txt
  expect_error "proximity_graph: " "not a finite number"
}

# ---------------------------------------------------------------------------------------------
# No partial output

case_failed_run_leaves_no_file() {
  mkdir -p outdir
  printf '0 0\n1 0\n1 oops\n' >bad.txt
  run gabriel -o outdir/result.txt bad.txt
  expect_error "bad.txt:3: "
  [ -z "$(ls -A outdir)" ] || fail "files left in the output directory: $(ls -A outdir)"
  # A previous file of the same name stays as it was.
  printf 'previous\n' >outdir/result.txt
  run gabriel -o outdir/result.txt bad.txt
  expect_error "bad.txt:3: "
  [ "$(cat outdir/result.txt)" = "previous" ] || fail "previous output file was changed"
  [ "$(ls -A outdir)" = "result.txt" ] || fail "files left in the output directory: $(ls -A outdir)"
  # ... and is replaced by a successful run.
  make_square_centre
  run mst -o outdir/result.txt square_centre.txt
  expect_rc 0 || return
  printf "$SQUARE_SPOKES" >expected
  cmp -s outdir/result.txt expected || fail "output file not replaced"
  [ "$(ls -A outdir)" = "result.txt" ] || fail "files left in the output directory: $(ls -A outdir)"
  # An output directory that does not exist.
  run mst -o no/such/dir/result.txt square_centre.txt
  expect_error "proximity_graph: " "no/such/dir/result.txt"
}

# ---------------------------------------------------------------------------------------------
# Help and the bundled data

case_help() {
  run --help
  expect_rc 0 && expect_empty_stderr || return
  for word in delaunay delaunay-triangulation gabriel rng beta mst sig rsig esig udg knn \
              --beta --closed --r --k-pca --axis-ratio --prune --virtual --radius --strict --k --symmetric --mutual \
              --exact-input --duplicates --format -o --quiet --help \
              edges ply svg json INPUT; do
    grep -qF -- "$word" out || fail "--help does not mention $word"
  done
  run gabriel -h
  expect_rc 0 && grep -q '^Usage: proximity_graph GRAPH' out || fail "-h"
  run --version
  expect_rc 0 && grep -q '^proximity_graph [0-9]' out || fail "--version"
  # The overview lists every command; each command's help names its own options only.
  run --help
  for word in edit clean classify evaluate project intersect mesh ncn; do
    grep -qF -- "$word" out || fail "--help does not mention $word"
  done
  run edit --help
  expect_rc 0 && grep -q '^Usage: proximity_graph edit' out || fail "edit --help"
  grep -qF -- --output-csv out && ! grep -qF -- --beta out || fail "edit --help shows other options"
  run knn -h --k 3
  expect_rc 0 && grep -qF -- --mutual out && ! grep -qF -- --closed out || fail "knn -h shows other options"
  run mesh --help
  expect_rc 0 && grep -qF -- --facet-size out || fail "mesh --help"
  run evaluate --help
  expect_rc 0 && ! grep -qF -- --facet-size out || fail "evaluate --help shows the options of mesh"
  # Every option a help names is one the command takes.
  local command option
  for command in delaunay delaunay-triangulation gabriel rng beta mst sig rsig esig udg knn ncn \
                 edit clean classify evaluate project intersect mesh; do
    run "$command" --help
    for option in $(sed -n 's/^  \(-[a-z], \)\{0,1\}\(--[a-z-]*\).*/\2/p' out); do
      [ "$option" = --help ] && continue
      run "$command" "$option"
      if grep -q "unknown option\|does not apply" err; then fail "$command --help names $option, which it does not take"; fi
    done
  done
}

# Checks MST <= RNG <= closed Gabriel <= Delaunay triangulation <= Delaunay graph (as edge
# sets), beta = 1 equals Gabriel and beta = 2 equals RNG, and the MST has n - 1 edges.
check_inclusions() {
  local file=$1 n=$2
  local g
  for g in mst rng delaunay-triangulation delaunay; do
    run "$g" "$file"; expect_rc 0 || return; cp out "$g.edges"
  done
  run gabriel --closed "$file"; expect_rc 0 || return; cp out gabriel-closed.edges
  run gabriel "$file"; expect_rc 0 || return; cp out gabriel.edges
  run beta --beta 1 "$file"; cmp -s out gabriel.edges || fail "$file: beta 1 differs from gabriel"
  run beta --beta 2 "$file"; cmp -s out rng.edges || fail "$file: beta 2 differs from rng"
  run beta --beta 1.5 "$file"; expect_rc 0 || return; cp out beta.edges
  [ "$(wc -l <mst.edges)" -eq $((n - 1)) ] || fail "$file: the MST has not n - 1 edges"
  subset() {
    [ -z "$(LC_ALL=C comm -23 <(LC_ALL=C sort "$1") <(LC_ALL=C sort "$2"))" ] || fail "$file: $1 is not a subset of $2"
  }
  subset mst.edges rng.edges
  subset rng.edges beta.edges
  subset beta.edges gabriel-closed.edges
  subset gabriel-closed.edges delaunay-triangulation.edges
  subset delaunay-triangulation.edges delaunay.edges
  subset gabriel.edges delaunay.edges
  LC_ALL=C sort -c -k1,1n -k2,2n mst.edges 2>/dev/null || fail "$file: edges not sorted"
}

case_sample_data_2d() {
  check_inclusions "$DATA/clusters_2d.txt" 1200
  run gabriel --format svg "$DATA/clusters_2d.txt"
  expect_rc 0 || return
  [ "$(grep -c '<line ' out)" -eq "$(wc -l <gabriel.edges)" ] || fail "SVG line count"
}

case_sample_data_3d() {
  check_inclusions "$DATA/linked_rings_3d.txt" 3000
}

# ---------------------------------------------------------------------------------------------
# Training sets: edit, clean, classify

# Six samples on a line: 0..2 labelled a, 3..5 labelled b. Every graph links consecutive samples,
# so editing keeps the two samples at the class boundary.
make_line_train() {
  printf 'x,y,label\n0,0,a\n1,0,a\n2,0,a\n3,0,b\n4,0,b\n5,0,b\n' >line_train.csv
}
# Nine samples on a line, sample 2 mislabelled: a a b a a b b b b.
make_noisy_train() {
  printf '0,0,a\n1,0,a\n2,0,b\n3,0,a\n4,0,a\n5,0,b\n6,0,b\n7,0,b\n8,0,b\n' >noisy_train.csv
}

case_edit_line() {
  make_line_train
  for g in delaunay gabriel rng; do
    run edit --graph $g line_train.csv
    expect_rc 0 || return
    expect_out '2\n3\n' || return
  done
  run edit --graph gabriel --quiet line_train.csv
  expect_out '2\n3\n' && expect_empty_stderr
  # Wilson, k = 3: sample 3's nearest others are 2 and 4 (distance 1), then 1 and 5 (distance 2,
  # the lower index first), so a wins 2 to 1 and sample 3 goes; sample 2 keeps a the same way.
  run edit --graph wilson line_train.csv
  expect_rc 0 && expect_out '0\n1\n2\n4\n5\n'
}

case_edit_output_csv() {
  make_line_train
  run edit --graph delaunay --output-csv kept.csv line_train.csv
  expect_rc 0 || return
  [ ! -s out ] || fail "output on stdout with --output-csv"
  printf 'x,y,label\n2,0,a\n3,0,b\n' >expected
  cmp -s kept.csv expected || fail "unexpected CSV: $(tr '\n' ',' <kept.csv)"
  # Without a header, none is written; the label stays in its column.
  printf '0,a,0\n1,a,0\n2,b,0\n3,b,0\n' >label_first.csv
  run edit --graph gabriel --label-column 1 --output-csv kept.csv label_first.csv
  expect_rc 0 || return
  printf '1,a,0\n2,b,0\n' >expected
  cmp -s kept.csv expected || fail "unexpected CSV with --label-column: $(tr '\n' ',' <kept.csv)"
}

case_clean_line() {
  make_noisy_train
  # Sample 2 is outvoted by its two a neighbours; the others have a tie that includes their label.
  run clean --graph gabriel noisy_train.csv
  expect_rc 0 || return
  expect_out '0\n1\n3\n4\n5\n6\n7\n8\n' || return
  grep -q 'kept 8 of 9 rows' err || fail "no summary on stderr"
  run clean --graph rng --fraction 2/3 --rounds all noisy_train.csv
  expect_out '0\n1\n3\n4\n5\n6\n7\n8\n' || return
  grep -q '2 rounds' err || fail "expected 2 rounds"
  # With its 2 nearest as neighbours, sample 2 has 2 of 2 votes against it: even fraction 1 marks it.
  run clean --graph knn --k 2 --fraction 1 noisy_train.csv
  expect_out '0\n1\n3\n4\n5\n6\n7\n8\n' || return
  # Nearest centroid neighbours, k = 3: sample 2 has 1, 3, 0 (all a). Sample 4 has 3, then 5
  # (r = 2*4 - 3), then 2 before 6 (r = 4, a tie by index): b wins 2 to 1, so with fraction 1/2
  # it goes, and sample 5 (4, 6, 3) too; with fraction 1 only sample 2 goes.
  run clean --graph ncn --k 3 --fraction 1 noisy_train.csv
  expect_out '0\n1\n3\n4\n5\n6\n7\n8\n' || return
  run clean --graph ncn --k 3 --fraction 1/2 noisy_train.csv
  expect_out '0\n1\n3\n6\n7\n8\n' || return
  run clean --graph sig --r 1 noisy_train.csv
  expect_rc 0
}

case_classify_line() {
  make_line_train
  printf '2.4,0\n2.5,0\n2.6,0\n' >queries.csv
  run classify line_train.csv queries.csv
  expect_rc 0 || return
  # 2.5 is as near to sample 2 (a) as to sample 3 (b): the lower index decides.
  expect_out 'a\na\nb\n' || return
  run classify --k 3 line_train.csv queries.csv
  expect_out 'a\na\nb\n' || return
  # A query with the training columns: its labels are compared on stderr.
  printf 'x,y,label\n2.6,0,b\n0,0,b\n' >labelled.csv
  run classify line_train.csv labelled.csv
  expect_out 'b\na\n' || return
  grep -q '1 of 2 query labels agree' err || fail "no agreement summary"
}

case_training_sets_bundled() {
  run edit --graph gabriel "$DATA/classification/iris.arff"
  expect_rc 0 || return
  [ "$(wc -l <out)" -gt 0 ] && [ "$(wc -l <out)" -lt 150 ] || fail "unexpected number of kept rows"
  sort -n -c out 2>/dev/null || fail "kept rows not ascending"
  run classify --k 3 "$DATA/classification/iris.csv" "$DATA/classification/iris.csv"
  expect_rc 0 || return
  [ "$(wc -l <out)" -eq 150 ] || fail "expected 150 labels"
  run clean --graph knn --k 5 --fraction 0.5 "$DATA/classification/wine.csv"
  expect_rc 0 || return
  [ "$(wc -l <out)" -gt 100 ] || fail "cleaning removed too much"
}

case_bad_training_sets() {
  make_line_train
  printf 'x,y,label\n0,0,a\n1,0,a\n' >one_class.csv
  run edit --graph gabriel one_class.csv
  expect_error "proximity_graph: one_class.csv" "at least two classes" || return
  : >empty.csv
  run clean --graph gabriel empty.csv
  expect_error "proximity_graph: empty.csv" "no data rows" || return
  printf 'x,y,label\n0,0,a\n1,zero,b\n' >bad_number.csv
  run edit --graph gabriel bad_number.csv
  expect_error "bad_number.csv:3:" || return
  run edit --graph gabriel --label-column 7 line_train.csv
  expect_error "line_train.csv:" "out of range" || return
  printf '1,2,3,4\n' >wide_query.csv
  run classify line_train.csv wide_query.csv
  expect_error "wide_query.csv:1:" || return
  run classify line_train.csv
  expect_error "proximity_graph:" "TRAIN and QUERY" || return
  run classify --k 0 line_train.csv line_train.csv
  expect_error "proximity_graph:" "--k" || return
  run classify --k 7 line_train.csv line_train.csv
  expect_error "proximity_graph: line_train.csv" "exceeds" || return
  run edit line_train.csv
  expect_error "proximity_graph:" "--graph" || return
  run edit --graph sig line_train.csv
  expect_error "proximity_graph:" "unknown graph" || return
  run clean --graph gabriel --fraction 1.5 line_train.csv
  expect_error "proximity_graph:" "between 0 and 1" || return
  run clean --graph gabriel --fraction half line_train.csv
  expect_error "proximity_graph:" "--fraction" || return
  run clean --graph gabriel --rounds 0 line_train.csv
  expect_error "proximity_graph:" "--rounds" || return
  run clean --graph sig --r 6 line_train.csv
  expect_error "proximity_graph: line_train.csv" "6" || return
  run edit --graph gabriel --unknown line_train.csv
  expect_error "proximity_graph:" "unknown option" || return
  run edit --graph gabriel missing.csv
  expect_error "proximity_graph:" "missing.csv"
}

# A unit sphere of 800 points (a Fibonacci spiral), optionally with outward normals.
make_sphere_cloud() {
  awk -v normals="${1:-0}" 'BEGIN { n = 800; for(i = 0; i < n; ++i) { z = 1 - 2 * (i + 0.5) / n; r = sqrt(1 - z * z);
    a = 2.399963229728653 * i; x = r * cos(a); y = r * sin(a);
    if(normals) printf "%.12f %.12f %.12f %.12f %.12f %.12f\n", x, y, z, x, y, z; else printf "%.12f %.12f %.12f\n", x, y, z } }' >sphere.xyz
}

case_surface_evaluate_project() {
  make_sphere_cloud
  printf '0 0 0.9\n0 0 1.1\n0.5 0.5 0\n3 0 0\n' >queries.xyz
  run evaluate sphere.xyz queries.xyz
  expect_rc 0 || return
  [ "$(wc -l <out)" -eq 4 ] || fail "expected one value per query" || return
  # Oriented outwards: f > 0 inside, < 0 outside, about the signed distance near the sphere.
  awk 'NR == 1 && !($1 > 0.05 && $1 < 0.15) { exit 1 } NR == 2 && !($1 < -0.05 && $1 > -0.15) { exit 1 }
       NR == 3 && !($1 > 0.2) { exit 1 }' out || fail "f has the wrong sign or size" || return
  run project sphere.xyz queries.xyz
  expect_rc 0 || return
  awk 'NR <= 3 { d = sqrt($1 * $1 + $2 * $2 + $3 * $3); if(d < 0.99 || d > 1.01) exit 1 }' out || fail "projection is not on the sphere" || return
  run project --distance euclidean --kernel wendland --eta 4 --r 2 --no-boundary -o projected.xyz sphere.xyz queries.xyz
  expect_rc 0 || return
  [ ! -s out ] && [ "$(wc -l <projected.xyz)" -eq 4 ] || fail "-o did not receive the projections" || return
  # A fixed bandwidth too small for the spacing leaves no points in the support far off: nan.
  printf '0 0 2\n' >far.xyz
  run project --bandwidth 0.001 sphere.xyz far.xyz
  expect_rc 0 || return
  expect_out 'nan nan nan\n'
}

case_surface_graph() {
  make_sphere_cloud
  printf '0 0 0.9\n0 0 1.1\n0.5 0.5 0\n' >queries.xyz
  # The ellipsoidal graph: the projections stay on the sphere, and f changes (its longer edges
  # widen r(x) and the bandwidth), so the option is taken.
  run project --graph esig sphere.xyz queries.xyz
  expect_rc 0 || return
  awk '{ d = sqrt($1 * $1 + $2 * $2 + $3 * $3); if(d < 0.99 || d > 1.01) exit 1 }' out || fail "esig projection is not on the sphere" || return
  run evaluate --graph rsig sphere.xyz queries.xyz
  expect_rc 0 && cp out rsig_values.txt || return
  run evaluate sphere.xyz queries.xyz
  expect_rc 0 && cmp -s out rsig_values.txt || fail "--graph rsig is not the default" || return
  run evaluate --graph esig sphere.xyz queries.xyz
  expect_rc 0 && ! cmp -s out rsig_values.txt || fail "--graph esig gives the values of the r-SIG" || return
  check_error "proximity_graph: " "--graph must be rsig or esig" evaluate --graph gabriel sphere.xyz queries.xyz
  head -n 6 sphere.xyz >six.xyz
  run evaluate --graph esig six.xyz queries.xyz
  expect_error "proximity_graph:" "distinct points"
}

case_surface_intersect() {
  make_sphere_cloud 1
  # Towards the centre from outside, outwards from the centre, and beside the sphere.
  printf '0 0 3 0 0 -1\n0 0 0 1 0 0\n2 2 0 0 1 0\n' >rays.txt
  run intersect sphere.xyz rays.txt
  expect_rc 0 || return
  awk 'NR == 1 && !($3 > 0.99 && $3 < 1.01) { exit 1 } NR == 2 && !($1 > 0.99 && $1 < 1.01) { exit 1 }
       NR == 3 && $1 != "nan" { exit 1 }' out || fail "unexpected intersections" || return
  printf '0 0 3 0 0 0\n' >zero_ray.txt
  run intersect sphere.xyz zero_ray.txt
  expect_error "zero_ray.txt:1:" "direction is zero"
}

case_surface_mesh() {
  make_sphere_cloud
  run mesh --no-boundary sphere.xyz -o sphere.off
  expect_rc 0 || return
  [ "$(head -n 1 sphere.off)" = "OFF" ] || fail "not an OFF file" || return
  read -r nv nf _ < <(sed -n 2p sphere.off)
  [ "$nv" -gt 100 ] && [ "$nf" -eq $((2 * nv - 4)) ] || fail "expected a closed genus-0 mesh, got $nv vertices and $nf faces" || return
  awk -v nv="$nv" 'NR > 2 && NR <= 2 + nv { d = sqrt($1 * $1 + $2 * $2 + $3 * $3); if(d < 0.98 || d > 1.02) exit 1 }' sphere.off ||
    fail "mesh vertices are off the sphere" || return
  run mesh --facet-size 0.3 --facet-distance 0.05 sphere.xyz -o sphere.ply
  expect_rc 0 || return
  grep -q '^element face' sphere.ply || fail "not a PLY mesh"
}

case_bad_surface_input() {
  make_sphere_cloud
  printf '0 0 0\n' >query.xyz
  printf '0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n' >four.xyz
  run evaluate four.xyz query.xyz
  expect_error "four.xyz:1:" "3 or 6" || return
  printf '0 0 0 0 0 1\n1 0 0 0 0 0\n0 1 0 0 0 1\n0 0 1 0 0 1\n' >zero_normal.xyz
  run evaluate zero_normal.xyz query.xyz
  expect_error "zero_normal.xyz:2:" "normal is zero" || return
  printf '0 0 0\nnan 1 0\n' >nan.xyz
  run evaluate nan.xyz query.xyz
  expect_error "nan.xyz:2:" || return
  printf '0 0\n' >flat_query.xyz
  run project sphere.xyz flat_query.xyz
  expect_error "flat_query.xyz:1:" "3" || return
  printf '0 0 0\n1 0 0\n' >two.xyz
  run evaluate two.xyz query.xyz
  expect_error "proximity_graph:" "points" || return
  run evaluate --kernel box sphere.xyz query.xyz
  expect_error "proximity_graph:" "--kernel" || return
  run evaluate --eta -1 sphere.xyz query.xyz
  expect_error "proximity_graph:" "--eta" || return
  run evaluate --r 1.5 sphere.xyz query.xyz
  expect_error "proximity_graph:" "--r" || return
  run evaluate --distance manhattan sphere.xyz query.xyz
  expect_error "proximity_graph:" "--distance" || return
  run evaluate sphere.xyz
  expect_error "proximity_graph:" "CLOUD and QUERIES" || return
  run mesh sphere.xyz
  expect_error "proximity_graph:" "-o" || return
  run mesh sphere.xyz -o sphere.stl
  expect_error "proximity_graph:" ".off or .ply" || return
  run project sphere.xyz missing.xyz
  expect_error "proximity_graph:" "missing.xyz"
}

# ---------------------------------------------------------------------------------------------
# More cases, grouped by subject, in the files cases_*.sh beside this one; they use the helpers
# above.

for cases_file in "$CASES_DIR"/cases_*.sh; do
  [ -f "$cases_file" ] && source "$cases_file"
done

# ---------------------------------------------------------------------------------------------

ALL_CASES=$(declare -F | awk '{print $3}' | sed -n 's/^case_//p')
if [ $# -eq 0 ]; then
  set -- $ALL_CASES
fi
for c in "$@"; do
  if ! declare -F "case_$c" >/dev/null; then
    echo "unknown test case: $c (known: $(echo $ALL_CASES))" >&2
    exit 2
  fi
  CURRENT=$c
  rm -f out err
  "case_$c"
done
if [ "$FAILED" -ne 0 ]; then
  exit 1
fi
if [ "$SKIPPED" -ne 0 ]; then
  exit 77
fi
echo "passed: $*"
