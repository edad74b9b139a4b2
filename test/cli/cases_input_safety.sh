# Cases of run_cli_tests.sh: input that must be read as the file says or refused with its line,
# options whose values would overflow, and output that stays well formed for any input.

# Old Mac (CR), Windows (CRLF) and Unix (LF) line ends, also mixed in one file, are all line ends.
case_line_endings() {
  make_square_centre
  "$PG" gabriel square_centre.txt >lf_edges 2>/dev/null
  printf '0 0\r1 0\r1 1\r0 1\r0.5 0.5\r' >cr.txt
  run gabriel cr.txt
  expect_rc 0 || return
  cmp -s out lf_edges || { fail "CR-only line ends"; return; }
  printf '0 0\r\n1 0\r\n1 1\r\n0 1\r\n0.5 0.5' >crlf.txt
  run gabriel crlf.txt
  expect_rc 0 || return
  cmp -s out lf_edges || { fail "CRLF line ends, no final line end"; return; }
  printf '\xef\xbb\xbf0 0\r1 0\r\n1 1\n# comment\r0 1\r\r\n0.5 0.5\n' >mixed.txt
  run gabriel mixed.txt
  expect_rc 0 || return
  cmp -s out lf_edges || { fail "mixed line ends with a byte order mark"; return; }
  # Line numbers in messages count every kind of line end.
  printf '0 0\r1 0\r\n1 1\n0 1\r\r\n0.5 x\r' >bad_mixed.txt
  run gabriel bad_mixed.txt
  expect_error "bad_mixed.txt:6: " "'x'" || return
  # A last line ended by a lone CR is the last line (the cursor once stepped past the end of
  # the text there, and took what followed in memory for more data).
  # With a count too large for memory, memory is reserved only for what the rest of the file can
  # hold, which that step made unbounded.
  printf 'OFF\r100000000000 0 0\r0 0 0\r1 0 0\r1 1 0\r0 1 0\r' >short_cr.off
  run gabriel short_cr.off
  expect_error "proximity_graph: short_cr.off: the file ends after 4 of the 100000000000 vertices" || return
  # The tables of the training commands too.
  printf 'x,y,label\r0,0,a\r1,0,a\r0,1,b\r1,1,b\r' >cr.csv
  printf 'x,y,label\n0,0,a\n1,0,a\n0,1,b\n1,1,b\n' >lf.csv
  "$PG" edit --graph gabriel -q lf.csv >lf_rows 2>/dev/null
  run edit --graph gabriel -q cr.csv
  expect_rc 0 || return
  cmp -s out lf_rows || fail "CR-only table"
}

# Counts beyond what any input can have are refused before any arithmetic on them.
case_count_limits() {
  make_square_centre
  local max=18446744073709551615
  run rsig --r $max square_centre.txt
  expect_error "proximity_graph: --r '$max' is too large" || return
  run knn --k $max square_centre.txt
  expect_error "proximity_graph: --k '$max' is too large" || return
  run knn --k 1073741823 square_centre.txt
  expect_error "proximity_graph: --k '1073741823' is too large (at most 1073741822)" || return
  run knn --k 1073741822 square_centre.txt
  expect_error "proximity_graph: square_centre.txt: " "need at least 1073741823 distinct points" || return
  run ncn --k 99999999999999999999999999 square_centre.txt
  expect_error "proximity_graph: --k '99999999999999999999999999' is too large" || return
  printf 'x,y,label\n0,0,a\n1,0,a\n0,1,b\n1,1,b\n' >t.csv
  run clean --graph sig --r $max t.csv
  expect_error "proximity_graph: --r '$max' is too large" || return
  run edit --graph wilson --k $max t.csv
  expect_error "proximity_graph: --k '$max' is too large" || return
  # The largest size_t was once taken as "no column given", i.e. the last one.
  run edit --graph gabriel --label-column $max t.csv
  expect_error "proximity_graph: --label-column '$max' is too large" || return
  run edit --graph gabriel --label-column 3 t.csv
  expect_error "t.csv:1: the label column index 3 (0-based) is out of range"
}

# A value that looks like an option is a forgotten value, in every command.
case_option_as_value() {
  make_square_centre
  printf '0 0 0\n1 0 0\n0 1 0\n0 0 1\n' >cloud.xyz
  printf '0 0 0\n' >queries.xyz
  run evaluate -o --quiet cloud.xyz queries.xyz
  expect_error "proximity_graph: -o needs a value (found the option '--quiet')" || return
  [ ! -e ./--quiet ] || { fail "a file named --quiet was written"; return; }
  run edit --graph gabriel --output-csv --quiet square_centre.txt
  expect_error "proximity_graph: --output-csv needs a value" || return
  run gabriel -o --quiet square_centre.txt
  expect_error "proximity_graph: option '-o' requires an argument" || return
  [ ! -e ./--quiet ] || fail "a file named --quiet was written"
}

# SVG coordinates stay finite for points near the limits of double, and JSON names stay valid
# UTF-8 whatever bytes the file name has.
case_extreme_output() {
  printf '1e308 -1e308\n-1.7976931348623157e308 1e308\n1e308 1.7976931348623157e308\n-1e308 -1e308\n0 0\n' >huge.txt
  printf '1e-320 0\n0 1e-320\n0 0\n2e-320 3e-320\n' >tiny.txt
  local f
  for f in huge.txt tiny.txt; do
    run gabriel --format svg $f
    expect_rc 0 || return
    grep -qi 'inf\|nan' out && { fail "$f: SVG with a non-finite number"; return; }
    if find_python; then
      "$PYTHON" - out <<'EOF' || { fail "$f: SVG not well formed or coordinates outside the picture"; return; }
import math, sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
w, h = float(root.get("width")), float(root.get("height"))
assert math.isfinite(w) and math.isfinite(h) and w > 0 and h > 0
seen = 0
for e in root.iter():
    for a in ("x1", "y1", "x2", "y2", "cx", "cy"):
        if e.get(a) is not None:
            v = float(e.get(a))
            assert math.isfinite(v) and -1 <= v <= max(w, h) + 1, (a, v)
            seen += 1
assert seen > 0
EOF
    fi
  done
  local name
  name=$(printf 'odd\xff\xfe\x01name.txt')
  make_square_centre
  cp square_centre.txt "$name"
  run gabriel --format json "$name"
  expect_rc 0 || return
  if find_python; then
    "$PYTHON" -c 'import json, sys; d = json.loads(open(sys.argv[1], "rb").read().decode("utf-8")); sys.exit(0 if d["input"] == "odd\udcff\udcfe\x01name.txt" else 1)' out ||
      fail "JSON with a non-UTF-8 file name is not valid or does not name the file"
  else
    grep -qF '"odd\udcff\udcfe\u0001name.txt"' out || fail "JSON with a non-UTF-8 file name"
  fi
}

# A directory is not an empty input.
case_input_directory() {
  mkdir -p points.txt
  run gabriel points.txt
  expect_error "proximity_graph: cannot read 'points.txt': Is a directory" || return
  mkdir -p table.csv
  run edit --graph gabriel table.csv
  expect_error "proximity_graph: cannot read 'table.csv': Is a directory"
}

# A file cut short while it is read is reported (or read whole before the cut), never a crash.
# The cut is made as soon as the program has the file open, which it reads for tens of
# milliseconds (48 MB).
case_input_truncated_while_read() {
  awk 'BEGIN { srand(11); for (i = 0; i < 1200000; ++i) printf "%.17g %.17g\n", rand(), rand() }' >master.txt
  local size attempt shrank=0
  size=$(stat -c %s master.txt)
  for attempt in 1 2 3 4 5; do
    cp master.txt shrinking.txt
    "$PG" mst -q shrinking.txt >out 2>err &
    local pid=$! i
    for i in $(seq 5000); do
      ls -l /proc/$pid/fd 2>/dev/null | grep -q shrinking.txt && break
      kill -0 "$pid" 2>/dev/null || break
    done
    : >shrinking.txt
    wait "$pid"
    rc=$?
    case $rc in
      0) ;;
      2) grep -q "shrank\|no points" err || { fail "attempt $attempt: unexpected message"; return; } ;;
      *) fail "attempt $attempt: exit status $rc (killed by a signal?)"; return ;;
    esac
    grep -q "shrank from $size to [0-9]* bytes while it was read" err && shrank=1
  done
  [ "$shrank" -eq 1 ] || fail "no run reported the file that shrank"
}
