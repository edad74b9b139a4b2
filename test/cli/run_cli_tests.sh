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

WORK=$(mktemp -d "${TMPDIR:-/tmp}/pg_cli_test.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 2

CURRENT=""
FAILED=0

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
  run mst bad.txt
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
  for word in delaunay delaunay-triangulation gabriel rng beta mst \
              --beta --closed --exact-input --duplicates --format -o --quiet --help \
              edges ply svg json INPUT; do
    grep -qF -- "$word" out || fail "--help does not mention $word"
  done
  run gabriel -h
  expect_rc 0 && grep -q '^Usage: proximity_graph GRAPH' out || fail "-h"
  run --version
  expect_rc 0 && grep -q '^proximity_graph [0-9]' out || fail "--version"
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
echo "passed: $*"
