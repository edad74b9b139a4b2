#!/usr/bin/env bash
# Byte-for-byte comparison of two proximity_graph programs.
#
#   test/cli/compare_outputs.sh BINARY_A BINARY_B [WORKDIR]
#
# Runs a fixed list of commands with both programs and compares, case by case, the exit status,
# standard output, standard error and every file the command wrote (e.g. with -o). Meant for
# changes that must not change behaviour (restructured headers, refactored tools): build the
# program before and after the change and compare, e.g.
#
#   test/cli/compare_outputs.sh /path/to/old/bin/proximity_graph build/bin/proximity_graph
#
# It is not a CTest test, since it needs a second program. The commands cover every graph with
# its options and output formats, the training-set commands (edit, clean, classify) and the
# point-cloud surface commands (evaluate, project, intersect, mesh) on the bundled data (data/)
# and on inputs generated in WORKDIR/inputs (degenerate, duplicate, CRLF, 4D to 6D points, ...),
# and the error cases, whose messages must stay the same too. The help texts may change, so
# `--help` / `-h` output is not compared, only that every help exits with status 0 and writes
# nothing on stderr with both programs; `--version` is not run.
#
# Every command runs in the same directory (WORKDIR/run, holding the links `data` and `in` to
# the bundled and the generated inputs), so the file names in messages are the same for both
# programs; the path of the program itself is replaced by PROXIMITY_GRAPH wherever it appears.
# Nothing is left out or normalised for nondeterminism: with the same program as A and B (so
# every command run twice) all cases were identical, in several runs, the meshes and the
# surface values included (progress lines, the only timed output, appear only when stderr is a
# terminal, which it never is here). Should a case ever vary between two runs of the same
# program, normalise or drop it in run_side below and say so here.
#
# Prints one line per case, `same NAME` or `DIFFERENT NAME` followed by the start of a diff,
# then `compared=N identical=M different=K`. Exit status 0 iff every case is identical, 1 when
# some differ, 2 on a usage error. WORKDIR (default: a new temporary directory, removed at the
# end) keeps, for each case that differs, the two records in WORKDIR/different/; its folders
# inputs/, run/, results/ and different/ are replaced at the start. About 1300 cases, two to
# three minutes on a shared two-core machine (the programs run one at a time).

set -euo pipefail

usage() {
  echo "usage: $0 BINARY_A BINARY_B [WORKDIR]" >&2
  exit 2
}

if [ $# -lt 2 ] || [ $# -gt 3 ]; then usage; fi

absolute() {
  case "$1" in
    /*) printf '%s\n' "$1" ;;
    *) printf '%s/%s\n' "$(pwd)" "$1" ;;
  esac
}

BIN_A=$(absolute "$1")
BIN_B=$(absolute "$2")
for b in "$BIN_A" "$BIN_B"; do
  if [ ! -f "$b" ] || [ ! -x "$b" ]; then
    echo "$0: not an executable program: $b" >&2
    exit 2
  fi
done

REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
DATA=$REPO/data
if [ ! -d "$DATA/classification" ] || [ ! -d "$DATA/scans" ]; then
  echo "$0: the bundled data are missing: $DATA" >&2
  exit 2
fi

if [ $# -eq 3 ]; then
  WORK=$(absolute "$3")
  mkdir -p "$WORK"
else
  WORK=$(mktemp -d "${TMPDIR:-/tmp}/pg_compare.XXXXXX")
  trap 'rm -rf "$WORK"' EXIT
fi
IN=$WORK/inputs
RUN=$WORK/run
RES=$WORK/results
rm -rf "$IN" "$RUN" "$RES" "$WORK/different"
mkdir -p "$IN" "$RES" "$WORK/different"

export LC_ALL=C

TIMEOUT=()
if command -v timeout >/dev/null 2>&1; then
  TIMEOUT=(timeout 120)
fi

# ---------------------------------------------------------------------------------------------
# Generated inputs (in $IN, reached as in/NAME from the run directory)

# lcg_points FILE N DIM SEED [SCALE] [OFFSET]: N points with DIM coordinates, uniform in
# [OFFSET, OFFSET + SCALE), from the Park-Miller generator (exact in the doubles of awk, so the
# file is the same everywhere).
lcg_points() {
  awk -v n="$2" -v d="$3" -v seed="$4" -v scale="${5:-1}" -v offset="${6:-0}" 'BEGIN {
    x = seed
    for(i = 0; i < n; ++i) {
      line = ""
      for(j = 0; j < d; ++j) {
        x = (16807 * x) % 2147483647
        line = line (j ? " " : "") sprintf("%.17g", offset + scale * (x / 2147483647))
      }
      print line
    }
  }' >"$IN/$1"
}

make_inputs() {
  cd "$IN"
  # Small hand-made sets (those of run_cli_tests.sh and more).
  printf '0 0\n1 0\n1 1\n0 1\n0.5 0.5\n' >square_centre.txt
  printf '0 0\n1 0\n1 1\n0 1\n' >square.txt
  printf '0 0\n1 0\n3 0\n6 0\n10 0\n' >line5.txt
  printf '0 0 0\n2 1 2\n6 3 6\n12 6 12\n20 10 20\n' >line5_3d.txt
  printf '0 0 0 0 5\n1 1 -1 1 5\n3 3 -3 3 5\n6 6 -6 6 5\n10 10 -10 10 5\n' >line5_5d.txt
  printf '0 0 0\n1 0 0\n0 1 0\n0 0 1.25\n' >tetra.txt
  printf '0 0 0\n2 0 0\n0 2 0\n0 0 2\n10 0 0.5\n' >points3.txt
  printf '1 2\n' >one.txt
  printf '1 2\n3 4\n' >two.txt
  printf '0 0\n3 3\n1 1\n2 2\n' >line.txt
  printf '0 0\n1 0\n1/5 2/5\n' >fraction.txt
  printf '0 0\n1 0\n0.2 0.4\n' >decimal.txt
  printf '0 0\n1 0\n1/2 1/2\n' >half.txt
  printf '0 0\n0.3 0.4\n' >pair.txt
  printf '0 0\n1/3 0\n' >third.txt
  printf '0 0 0 0 0\n0.3 0.4 0 0 0\n' >pair5.txt
  printf '0 0 0 0\n1 0 0 0\n0 2 0 0\n0 0 0 4\n' >p4.txt
  printf '1 2 3 4 5 6 7\n1 2 3 4 5 6 8\n1 2 3 4 5 6 7\n' >p7.txt
  printf '# a comment\n\n   \n0 0   # the origin\n\t1 0\r\n# another\n1 1\n\n0 1 #\n0.5 0.5' >commented.txt
  printf '+0 0e0\n1.0 -0\n1E0 1.\n.0 1\n5e-1 0.5\n' >notation.txt
  printf '\357\273\2770 0\n1 0\n1 1\n0 1\n0.5 0.5\n' >-bom.txt
  # CRLF line ends, also with a final line without one.
  printf '0 0\r\n1 0\r\n1 1\r\n0 1\r\n0.5 0.5\r\n0.25 0.75\r\n0.75 0.1' >crlf.txt
  printf '0 0 0\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\n1 1 1\r\n' >crlf3.txt
  # Duplicates (also written differently), in 2D, 3D and 5D.
  printf '0 0\n1 0\n1 1\n0 1\n0.5 0.5\n1 0\n1.0 0.0\n' >dups.txt
  printf '# points\n0 0\n1 0\n1 1\n0 1\n1 0\n' >dups_late.txt
  printf '0 0\n1 0\n0 0\n0 1\n1 0\n0 0\n' >dups_json.txt
  printf '0 0\n1 0\n3 0\n6 0\n10 0\n3.0 0\n0.0 0\n' >dups_line5.txt
  printf '0 0\n1 1\n0 0\n1 1\n' >two_sites.txt
  printf '0.1 0\n1/10 0\n' >tenth_fraction.txt
  printf '0.1 0\n0.10000000000000001 0\n' >tenth.txt
  awk 'BEGIN { for(r = 0; r < 3; ++r) for(i = 0; i < 4; ++i) for(j = 0; j < 4; ++j) for(k = 0; k < 2; ++k) print i, j, k }' >dups3.txt
  awk 'BEGIN { for(r = 0; r < 2; ++r) for(i = 0; i < 12; ++i) print i % 3, int(i / 3) % 2, i % 2, 1, -i }' >dups5.txt
  # Co-circular and co-spherical sets: integer grids, the integer points on the circle of
  # radius 65 (with its centre), the cube's corners and a 4D hypercube with its centre.
  awk 'BEGIN { for(i = 0; i < 7; ++i) for(j = 0; j < 7; ++j) print i, j }' >grid2.txt
  awk 'BEGIN { for(i = 0; i < 4; ++i) for(j = 0; j < 4; ++j) for(k = 0; k < 4; ++k) print i, j, k }' >grid3.txt
  awk 'BEGIN { for(x = -65; x <= 65; ++x) for(y = -65; y <= 65; ++y) if(x * x + y * y == 4225) print x, y; print 0, 0 }' >cocircular.txt
  awk 'BEGIN { for(i = 0; i < 8; ++i) print i % 2, int(i / 2) % 2, int(i / 4); print 0.5, 0.5, 0.5 }' >cube.txt
  awk 'BEGIN { for(i = 0; i < 16; ++i) print i % 2, int(i / 2) % 2, int(i / 4) % 2, int(i / 8); print 0.5, 0.5, 0.5, 0.5 }' >hypercube4.txt
  # Collinear and coplanar 3D sets, 1-ulp perturbations, huge, tiny and subnormal coordinates.
  awk 'BEGIN { for(i = 0; i < 12; ++i) print (i * 7) % 12, ((i * 7) % 12) * 2, ((i * 7) % 12) * -3 }' >collinear3.txt
  awk 'BEGIN { for(i = 0; i < 5; ++i) for(j = 0; j < 5; ++j) print i, j, 2 * i - j }' >coplanar3.txt
  printf '0 0\n1 0\n1 1\n0 1\n0.5 0.5\n1.0000000000000002 0.5\n0.5 0.99999999999999989\n0.49999999999999994 0\n' >ulp.txt
  lcg_points random2.txt 300 2 11
  lcg_points random3.txt 250 3 12
  lcg_points random4.txt 120 4 13
  lcg_points random5.txt 80 5 14
  lcg_points random6.txt 40 6 15
  lcg_points huge2.txt 60 2 16 1e300 -5e299
  lcg_points tiny3.txt 60 3 17 1e-300
  lcg_points subnormal2.txt 40 2 18 1e-310
  lcg_points offset2.txt 80 2 19 1e-3 1e6
  # Random points on a 10 x 10 integer grid in 2D and 5D, so with many exact ties.
  awk 'BEGIN { x = 21; for(i = 0; i < 90; ++i) { line = ""; for(j = 0; j < 2; ++j) { x = (16807 * x) % 2147483647; line = line (j ? " " : "") (x % 10) } print line } }' >ties2.txt
  awk 'BEGIN { x = 22; for(i = 0; i < 60; ++i) { line = ""; for(j = 0; j < 5; ++j) { x = (16807 * x) % 2147483647; line = line (j ? " " : "") (x % 4) } print line } }' >ties5.txt
  # Mesh files.
  printf 'OFF\n5 0 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 0\n' >square.off
  printf 'ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 0\n' >square.ply
  printf 'not a mesh\n' >broken.ply
  printf 'OFF\n3 0 0\n0 0 0\n1 1 1\n' >truncated.off
  # Bad point files.
  printf '0 0\n1 0\n1 oops\n' >bad_token.txt
  printf '0 0\n1 1\nnan 2\n' >bad_nan.txt
  printf '0 0\n1 -NaN\n' >bad_nan2.txt
  printf '0 0\n1 inf\n' >bad_inf.txt
  printf '0 0\n-Infinity 1\n' >bad_inf2.txt
  printf '0 0\n1e400 1\n' >bad_range.txt
  printf '0 0\n1 0\n1 1 1\n' >bad_mixed.txt
  printf '# 3D\n0 0 0\n\n1 0\n' >bad_mixed2.txt
  printf '1\n2\n3\n' >bad_1d.txt
  printf '# 4D\n1 2 3 4\n' >bad_4d.txt
  : >empty.txt
  printf '# only a comment\n\n  \n' >comment_only.txt
  printf '0 0\n1 x\n' >bad_stdin.txt
  local token i=0
  for token in abc 1.2.3 1e 0x10 1,5 -- 3/0 '1/'; do
    printf '0 0\n1 %s\n' "$token" >"bad_token_$i.txt"
    i=$((i + 1))
  done
  mkdir -p a_directory

  # Training sets (CSV and ARFF).
  printf 'x,y,label\n0,0,a\n1,0,a\n2,0,a\n3,0,b\n4,0,b\n5,0,b\n' >line_train.csv
  printf '0,0,a\n1,0,a\n2,0,b\n3,0,a\n4,0,a\n5,0,b\n6,0,b\n7,0,b\n8,0,b\n' >noisy_train.csv
  printf '0,a,0\n1,a,0\n2,b,0\n3,b,0\n' >label_first.csv
  printf 'x,y,label\r\n0,0,a\r\n1,0,a\r\n2,0,a\r\n3,0,b\r\n4,0,b\r\n5,0,b\r\n' >crlf_train.csv
  printf 'x,y,label\n0,0,a\n1,0,a\n' >one_class.csv
  : >empty.csv
  printf 'x,y,label\n0,0,a\n1,zero,b\n' >bad_number.csv
  printf '1,2,3,4\n' >wide_query.csv
  printf '2.4,0\n2.5,0\n2.6,0\n' >queries.csv
  printf 'x,y,label\n2.6,0,b\n0,0,b\n' >labelled.csv
  printf '@relation tiny\n%% a comment\n@attribute x numeric\n@attribute y numeric\n@attribute class {p,q}\n@data\n0,0,p\n1,0,p\n0,1,p\n3,3,q\n4,3,q\n3,4,q\n1.5,1.5,q\n2,2,p\n' >tiny.arff
  # Labelled random sets with many ties: grid points, labels from a second generator stream.
  awk 'BEGIN { x = 31; for(i = 0; i < 120; ++i) { x = (16807 * x) % 2147483647; a = x % 12; x = (16807 * x) % 2147483647; b = x % 12; x = (16807 * x) % 2147483647;
               l = (a + b > 11) ? "hi" : "lo"; if(x % 7 == 0) l = (l == "hi") ? "lo" : "hi"; printf "%d,%d,%s\n", a, b, l } }' >grid_train.csv
  awk 'BEGIN { x = 32; print "f1,f2,f3,f4,f5,name"; for(i = 0; i < 90; ++i) { s = 0; line = ""; for(j = 0; j < 5; ++j) { x = (16807 * x) % 2147483647; v = (x % 1000) / 100; s += v; line = line v "," }
               print line (s > 25 ? "up" : (s > 20 ? "mid" : "down")) } }' >train5.csv
  awk 'BEGIN { x = 33; for(i = 0; i < 25; ++i) { line = ""; for(j = 0; j < 5; ++j) { x = (16807 * x) % 2147483647; line = line (j ? "," : "") (x % 1000) / 100 } print line } }' >query5.csv

  # Point clouds: a unit sphere of 800 points (Fibonacci spiral), with and without normals.
  local normals
  for normals in 0 1; do
    awk -v normals="$normals" 'BEGIN { n = 800; for(i = 0; i < n; ++i) { z = 1 - 2 * (i + 0.5) / n; r = sqrt(1 - z * z);
      a = 2.399963229728653 * i; x = r * cos(a); y = r * sin(a);
      if(normals) printf "%.12f %.12f %.12f %.12f %.12f %.12f\n", x, y, z, x, y, z; else printf "%.12f %.12f %.12f\n", x, y, z } }' \
      >"sphere$([ "$normals" = 1 ] && echo _normals).xyz"
  done
  # An open hemisphere-like cap (a boundary), 400 points.
  awk 'BEGIN { n = 800; for(i = 0; i < n / 2; ++i) { z = 1 - 2 * (i + 0.5) / n; r = sqrt(1 - z * z); a = 2.399963229728653 * i; printf "%.12f %.12f %.12f\n", r * cos(a), r * sin(a), z } }' >cap.xyz
  printf '0 0 0.9\n0 0 1.1\n0.5 0.5 0\n3 0 0\n0 0 -0.5\n0.7 0 0.7\n' >queries.xyz
  printf '0 0 0\n0.1 0.2 0.3\n0.4 -0.2 0.1\n' >kitten_queries.xyz
  printf '0 0 3 0 0 -1\n0 0 0 1 0 0\n2 2 0 0 1 0\n0.2 0.1 -4 0 0 1\n' >rays.txt
  printf '0 0 0 1 0 0\n0 0 0 0 1 0\n1 1 1 -1 -1 -1\n' >kitten_rays.txt
  printf '0 0 2\n' >far.xyz
  printf '0 0 3 0 0 0\n' >zero_ray.txt
  printf '0 0 0\n' >query.xyz
  printf '0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n' >four.xyz
  printf '0 0 0 0 0 1\n1 0 0 0 0 0\n0 1 0 0 0 1\n0 0 1 0 0 1\n' >zero_normal.xyz
  printf '0 0 0\nnan 1 0\n' >nan.xyz
  printf '0 0\n' >flat_query.xyz
  printf '0 0 0\n1 0 0\n' >two.xyz
  printf '0 0 0.9\r\n0 0 1.1\r\n' >crlf_queries.xyz
  cd - >/dev/null
}

make_inputs

# ---------------------------------------------------------------------------------------------
# Running and comparing

# normalise BINARY FILE: the program's own path replaced by PROXIMITY_GRAPH (literally) in the
# text FILE, which stays byte for byte as it was otherwise (final line break or not).
normalise() {
  local content=""
  IFS= read -r -d '' content <"$2" || true
  printf '%s' "${content//"$1"/PROXIMITY_GRAPH}" >"$2"
}

# The run directory, the same for both programs: links to the inputs and an empty outdir/.
mkdir -p "$RUN/outdir"
ln -s "$DATA" "$RUN/data"
ln -s "$IN" "$RUN/in"
mkdir -p "$RES/A" "$RES/B"
shopt -s dotglob nullglob
cd "$RUN"

# run_side SIDE BINARY STDIN ARGS...: runs the program in $RUN (the current directory) and keeps
# the record of the run in $RES/SIDE: its exit status (rc), stdout, stderr and, under files/,
# every file it left in $RUN (which is then as before). Few processes per run: the machine may
# be shared.
run_side() {
  local side=$1 bin=$2 input=$3
  shift 3
  local dir=$RES/$side
  [ ! -d "$dir/files" ] || rm -rf "$dir/files"
  local rc=0
  "${TIMEOUT[@]}" "$bin" "$@" <"$input" >"$dir/stdout" 2>"$dir/stderr" || rc=$?
  printf '%s\n' "$rc" >"$dir/rc"
  local -a top=() sub=()
  local e
  for e in "$RUN"/*; do
    case "${e##*/}" in data | in | outdir) ;; *) top+=("$e") ;; esac
  done
  if [ -d "$RUN/outdir" ]; then sub=("$RUN"/outdir/*); fi
  if [ ${#top[@]} -gt 0 ] || [ ${#sub[@]} -gt 0 ]; then
    mkdir -p "$dir/files/outdir"
    [ ${#top[@]} -eq 0 ] || mv -- "${top[@]}" "$dir/files/"
    [ ${#sub[@]} -eq 0 ] || mv -- "${sub[@]}" "$dir/files/outdir/"
    mkdir -p "$RUN/outdir"
  fi
}

# normalise_records: the program paths replaced in the stdout and stderr of both records.
normalise_records() {
  local f
  while IFS= read -r f; do
    case "$f" in
      "$RES/A/"*) normalise "$BIN_A" "$f" ;;
      *) normalise "$BIN_B" "$f" ;;
    esac
  done < <(grep -lF -e "$BIN_A" -e "$BIN_B" -- "$RES/A/stdout" "$RES/A/stderr" "$RES/B/stdout" "$RES/B/stderr" || true)
}

COMPARED=0
IDENTICAL=0
DIFFERENT=0
declare -A SEEN=()

check_name() {
  if [ -n "${SEEN[$1]+x}" ]; then
    echo "$0: internal error: case $1 defined twice" >&2
    exit 2
  fi
  SEEN[$1]=1
}

# compare_stdin NAME STDIN ARGS...: one case, the two programs run with ARGS and STDIN (a path
# relative to $IN, or /dev/null); prints same NAME, or DIFFERENT NAME and the start of the diff.
compare_stdin() {
  local name=$1 input=$2
  shift 2
  check_name "$name"
  case "$input" in /*) ;; *) input=$IN/$input ;; esac
  run_side A "$BIN_A" "$input" "$@"
  run_side B "$BIN_B" "$input" "$@"
  COMPARED=$((COMPARED + 1))
  local d=0
  # The paths of the programs are normalised only when the records differ (records that are
  # the same without it are the same with it), which saves processes.
  diff -r -a "$RES/A" "$RES/B" >"$RES/diff" 2>&1 || d=$?
  if [ "$d" -ne 0 ]; then
    normalise_records
    d=0
    diff -r -a "$RES/A" "$RES/B" >"$RES/diff" 2>&1 || d=$?
  fi
  if [ "$d" -eq 0 ]; then
    IDENTICAL=$((IDENTICAL + 1))
    echo "same $name"
  else
    DIFFERENT=$((DIFFERENT + 1))
    echo "DIFFERENT $name"
    sed -e "s|$RES/||g" -e 's/^/    /' "$RES/diff" | head -n 12
    rm -rf "$WORK/different/$name"
    mkdir -p "$WORK/different/$name"
    cp -r "$RES/A" "$RES/B" "$WORK/different/$name/"
  fi
}

# t NAME ARGS...: one case with nothing on standard input.
t() {
  local name=$1
  shift
  compare_stdin "$name" /dev/null "$@"
}

# help_case NAME ARGS...: a help text, not compared; both programs must exit with status 0,
# write something on stdout and nothing on stderr.
help_case() {
  local name=$1
  shift
  check_name "$name"
  run_side A "$BIN_A" /dev/null "$@"
  run_side B "$BIN_B" /dev/null "$@"
  COMPARED=$((COMPARED + 1))
  local ok=1 side
  for side in A B; do
    if [ "$(<"$RES/$side/rc")" != 0 ] || [ ! -s "$RES/$side/stdout" ] || [ -s "$RES/$side/stderr" ] || [ -d "$RES/$side/files" ]; then
      ok=0
    fi
  done
  if [ "$ok" = 1 ]; then
    IDENTICAL=$((IDENTICAL + 1))
    echo "same $name"
  else
    DIFFERENT=$((DIFFERENT + 1))
    echo "DIFFERENT $name (a help must exit with status 0 and write to stdout only)"
    for side in A B; do
      echo "    $side: exit status $(<"$RES/$side/rc"), stderr: $(head -c 200 "$RES/$side/stderr" | tr '\n' ' ')"
    done
  fi
}

# slug TEXT: sets SLUG to a case-name fragment of TEXT ("--beta 1.5 --closed" -> "beta1.5_closed",
# "-1" -> "m1", "1/2" -> "1:2"); in bash alone, as it runs for every case.
slug() {
  local w prev="" out=""
  local -a words=()
  read -r -a words <<<"$1"
  for w in "${words[@]}"; do
    w=${w#--}
    case "$w" in -[0-9.]*) w=m${w#-} ;; -*) w=${w#-} ;; esac
    w=${w//\//:}
    if [ -z "$out" ]; then
      out=$w
    elif [[ $prev == *[a-z] && $w == [0-9m]* && $w != m[a-z]* ]]; then
      out+=$w
    else
      out+=_$w
    fi
    prev=$w
  done
  SLUG=$out
}

# ---------------------------------------------------------------------------------------------
# Help texts (not compared; exit status 0 only)

help_case help.main --help
help_case help.main_short -h
for g in delaunay delaunay-triangulation gabriel rng beta sig rsig udg mst knn ncn; do
  help_case "help.$g" "$g" --help
done
help_case help.gabriel_short gabriel -h
help_case help.wins_over_errors gabriel --closed=yes --nonsense --help missing.txt
for c in edit clean classify evaluate project intersect mesh; do
  help_case "help.$c" "$c" --help
  help_case "help.${c}_short" "$c" -h
done

# ---------------------------------------------------------------------------------------------
# Graphs: every graph with its options on small generated inputs

# The graphs of 2D and 3D points (the lune graphs and the MST also in any dimension).
LUNE_VARIANTS=(
  "delaunay" "delaunay-triangulation"
  "gabriel" "gabriel --closed" "rng" "rng --closed"
  "beta --beta 1" "beta --beta 1.5" "beta --beta 1.5 --closed" "beta --beta 2" "beta --beta 3 --closed"
  "mst")
# The graphs of any dimension; R_ is replaced by the radius of the input's unit disk graph.
INFLUENCE_VARIANTS=(
  "sig" "sig --strict" "rsig --r 2" "rsig --r 3 --strict"
  "sig --prune 1" "sig --prune 0 --virtual" "rsig --r 2 --prune 1.5" "rsig --r 2 --prune 0.5 --virtual"
  "udg --radius R_" "udg --radius R_ --strict"
  "knn --k 1" "knn --k 3" "knn --k 3 --symmetric" "knn --k 3 --mutual"
  "ncn --k 1" "ncn --k 3" "ncn --k 3 --symmetric" "ncn --k 3 --mutual")

# A shorter list: each graph once or twice, for the inputs that need no more.
SHORT_VARIANTS=(
  "delaunay" "delaunay-triangulation" "gabriel" "gabriel --closed" "rng" "rng --closed" "beta --beta 1.5" "mst"
  "sig" "rsig --r 2 --prune 1 --virtual" "udg --radius R_" "knn --k 3" "knn --k 2 --mutual" "ncn --k 3")

# graph_cases INPUT RADIUS KIND [EXTRA...]: the variants on in/INPUT, KIND being full or short
# (2D / 3D input), full-nd or short-nd (no Delaunay graphs: other dimensions); EXTRA options
# are added to every command.
graph_cases() {
  local input=$1 radius=$2 kind=$3
  shift 3
  local base v
  base=${input##*/}
  base=${base%.txt}
  local -a variants=()
  case "$kind" in
    full*) variants=("${LUNE_VARIANTS[@]}" "${INFLUENCE_VARIANTS[@]}") ;;
    short*) variants=("${SHORT_VARIANTS[@]}") ;;
  esac
  local suffix=""
  if [ $# -gt 0 ]; then slug "$*"; suffix=.$SLUG; fi
  local -a opts
  for v in "${variants[@]}"; do
    case "$kind:$v" in *-nd:delaunay*) continue ;; esac
    v=${v//R_/$radius}
    read -r -a opts <<<"$v"
    slug "$v"
    t "graph.$base.$SLUG$suffix" "${opts[@]}" "$@" "in/$input"
  done
}

graph_cases square_centre.txt 1 full
graph_cases line5.txt 3 full
graph_cases grid2.txt 1 full
graph_cases grid3.txt 1 full
graph_cases cocircular.txt 40 full
graph_cases random3.txt 0.15 full
graph_cases square.txt 1 short
graph_cases random2.txt 0.08 short
graph_cases line5_3d.txt 9 short
graph_cases points3.txt 3 short
graph_cases tetra.txt 1.2 short
graph_cases cube.txt 1 short
graph_cases collinear3.txt 5 short
graph_cases coplanar3.txt 1.5 short
graph_cases ulp.txt 0.5 short
graph_cases ties2.txt 1.5 short
graph_cases huge2.txt 2e299 short
graph_cases tiny3.txt 3e-301 short
graph_cases subnormal2.txt 2e-311 short
graph_cases offset2.txt 2e-4 short
graph_cases crlf.txt 0.6 short
graph_cases crlf3.txt 1 short
graph_cases dups.txt 1 short
graph_cases dups3.txt 1 short --quiet
graph_cases random4.txt 0.3 full-nd
graph_cases line5_5d.txt 6 short-nd
graph_cases random5.txt 0.5 short-nd
graph_cases hypercube4.txt 1 short-nd
graph_cases random6.txt 0.7 short-nd
graph_cases ties5.txt 2 short-nd
graph_cases dups5.txt 1.5 short-nd

# Exact input: rational coordinates and parameters.
for v in "delaunay" "gabriel" "gabriel --closed" "rng --closed" "beta --beta 4/3" "beta --beta 1.5 --closed" "mst" \
         "sig" "rsig --r 2 --strict" "sig --prune 1 --virtual" "udg --radius 1/2" "udg --radius 1/3 --strict" "knn --k 2" "ncn --k 2 --mutual"; do
  read -r -a opts <<<"$v"
  for input in fraction.txt half.txt third.txt square_centre.txt; do
    slug "$v"
    t "exact.${input%.txt}.$SLUG" "${opts[@]}" --exact-input "in/$input"
  done
done
t exact.notation.gabriel_closed gabriel --closed --exact-input in/notation.txt
t exact.line5_5d.sig sig --exact-input in/line5_5d.txt
t exact.line5_5d.udg6 udg --radius 6 --exact-input in/line5_5d.txt
t exact.pair5.udg0.5 udg --radius 0.5 --exact-input in/pair5.txt
t exact.random5.knn3 knn --k 3 --mutual --exact-input in/random5.txt
t exact.random4.gabriel gabriel --exact-input in/random4.txt
t exact.third.udg_double_radius udg --radius 0.3333333333333333 --exact-input in/third.txt
t exact.dups.rng rng --exact-input in/dups.txt
t inexact.pair.udg0.5 udg --radius 0.5 in/pair.txt
t inexact.pair5.udg0.5 udg --radius 0.5 in/pair5.txt
t inexact.decimal.gabriel_closed gabriel --closed in/decimal.txt

# Output formats and output files.
for v in "delaunay" "gabriel" "rng --closed" "mst" "sig --prune 1" "rsig --r 2 --prune 0" "udg --radius 0.3" "knn --k 2" \
         "ncn --k 2 --symmetric"; do
  read -r -a opts <<<"$v"
  for input in square_centre.txt dups_json.txt random3.txt; do
    for f in json ply svg; do
      [ "$f:$input" != svg:random3.txt ] || continue
      slug "$v"
      t "format.${input%.txt}.$SLUG.$f" "${opts[@]}" --format "$f" "in/$input"
    done
  done
done
for v in "gabriel" "sig --prune 0 --virtual" "knn --k 1" "udg --radius 2"; do
  read -r -a opts <<<"$v"
  for f in json ply; do
    slug "$v"
    t "format.line5_5d.$SLUG.$f" "${opts[@]}" --format "$f" in/line5_5d.txt
  done
  slug "$v"
  t "format.line5_5d.$SLUG.svg" "${opts[@]}" --format svg in/line5_5d.txt
done
t format.line5_5d.sig_ply_3d sig --format ply in/line5_3d.txt
t format.dups_json.mst_json_quiet mst --format json --quiet in/dups_json.txt
t format.exact.beta_json beta --beta 4/3 --exact-input --format json in/half.txt
t format.exact.udg_json udg --radius 1/3 --exact-input --format json in/third.txt
for ext in txt json svg ply; do
  t "output.mst.$ext" mst -o "result.$ext" in/square_centre.txt
  t "output.rsig_prune.$ext" rsig --r 2 --prune 0 -o "outdir/result.$ext" in/line5.txt
done
t output.long_form mst --output=edges2.txt in/square_centre.txt
t option.equals_beta beta --beta=2 in/square_centre.txt
t option.equals_r rsig --r=2 --strict in/line5.txt
t option.equals_radius udg --radius=3.0 in/line5.txt
t option.equals_k knn --k=1 in/line5.txt
t option.equals_prune sig --prune=0 --quiet in/line5.txt
t option.equals_format gabriel --format=json in/square_centre.txt
t option.options_after_input gabriel in/square_centre.txt --closed
t option.quiet_short rng -q in/dups.txt
t option.equals_graph edit --graph=gabriel in/line_train.csv
t option.equals_eta project --eta=4 in/sphere.xyz in/queries.xyz
t output.long_form_separate mst --output edges3.txt in/square_centre.txt
t output.attached mst -oedges4.txt in/square_centre.txt
t output.dash_is_stdout gabriel -o - in/square_centre.txt
t output.format_overrides_extension gabriel --format json -o result.svg in/square_centre.txt
t output.svg_3d_error gabriel -o drawing.svg in/tetra.txt
t output.svg_5d_error udg --radius 1 -o drawing.svg in/line5_5d.txt
t output.ply_5d_error sig -o drawing.ply in/line5_5d.txt
t output.failed_run_no_file gabriel -o outdir/result.txt in/bad_token.txt
t output.no_such_directory mst -o no/such/dir/result.txt in/square_centre.txt
t output.directory_as_file mst -o outdir in/square_centre.txt

# Standard input, comments, notations, mesh files, names starting with '-'.
compare_stdin stdin.rng square_centre.txt rng -
compare_stdin stdin.knn_json random5.txt knn --k 2 --format json -
compare_stdin stdin.crlf crlf.txt gabriel --closed -
compare_stdin stdin.bad bad_stdin.txt rng -
compare_stdin stdin.empty comment_only.txt gabriel -
compare_stdin stdin.mst_json square_centre.txt mst --format json -o result.json -
for v in "gabriel --closed" "rng" "delaunay" "sig" "knn --k 2"; do
  read -r -a opts <<<"$v"
  for input in commented.txt notation.txt square.off square.ply; do
    slug "$v"
    t "input.${input//./_}.$SLUG" "${opts[@]}" "in/$input"
  done
done
t input.bom_dash_name rng -- in/-bom.txt
t input.double_dash_then_option rng -- --closed
t input.mesh_json rng --format json in/square.ply
t input.mesh_off_svg rng --format svg in/square.off
t input.broken_ply rng in/broken.ply
t input.truncated_off rng in/truncated.off
t input.missing_ply rng missing.ply
t input.elephant_off_sig sig --quiet data/scans/elephant-with-holes.off
t input.elephant_off_knn knn --k 4 --mutual data/scans/elephant-with-holes.off

# Duplicates.
for input in dups.txt dups_late.txt dups_line5.txt dups3.txt dups5.txt tenth.txt two_sites.txt; do
  for v in "gabriel" "mst" "sig" "knn --k 1"; do
    read -r -a opts <<<"$v"
    slug "$v"
    t "duplicates.${input%.txt}.$SLUG.merge" "${opts[@]}" --duplicates merge "in/$input"
    t "duplicates.${input%.txt}.$SLUG.error" "${opts[@]}" --duplicates error "in/$input"
  done
  t "duplicates.${input%.txt}.rng_closed.quiet" rng --closed -q "in/$input"
  t "duplicates.${input%.txt}.udg.quiet" udg --radius 1 --quiet "in/$input"
done
t duplicates.exact_error gabriel --duplicates error --exact-input --quiet in/dups_late.txt
t duplicates.exact_tenth gabriel --duplicates error --exact-input in/tenth_fraction.txt
t duplicates.exact_tenth_distinct gabriel --duplicates error --exact-input in/tenth.txt
t duplicates.sig_json sig --format json --quiet in/dups_line5.txt
t duplicates.bad_value gabriel --duplicates=maybe in/tenth.txt

# The bundled point sets (1,200 points in 2D, 3,000 in 3D).
for v in "${LUNE_VARIANTS[@]}" "sig" "rsig --r 3 --prune 1" "rsig --r 2 --prune 1 --virtual" "udg --radius 0.05" "knn --k 5" "knn --k 5 --mutual" "ncn --k 4 --symmetric"; do
  read -r -a opts <<<"$v"
  slug "$v"
  t "bundled.clusters_2d.$SLUG" "${opts[@]}" data/clusters_2d.txt
  t "bundled.linked_rings_3d.$SLUG" "${opts[@]}" data/linked_rings_3d.txt
done
t bundled.clusters_2d.gabriel_svg gabriel --format svg data/clusters_2d.txt
t bundled.clusters_2d.rsig_svg_file rsig --r 2 --prune 1 -o rsig.svg data/clusters_2d.txt
t bundled.clusters_2d.knn_json knn --k 3 --format json data/clusters_2d.txt
t bundled.linked_rings_3d.gabriel_ply gabriel --format ply -o rings.ply data/linked_rings_3d.txt
t bundled.linked_rings_3d.sig_json sig --prune 1 --format json data/linked_rings_3d.txt
t bundled.clusters_2d.exact_rng rng --exact-input data/clusters_2d.txt
t bundled.linked_rings_3d.exact_gabriel_closed gabriel --closed --exact-input data/linked_rings_3d.txt
t bundled.iris_as_points_error gabriel data/classification/iris.csv

# ---------------------------------------------------------------------------------------------
# Graph errors: bad input files and bad command lines (the cases of run_cli_tests.sh and more)

t err.bad_token gabriel in/bad_token.txt
t err.bad_nan gabriel in/bad_nan.txt
t err.bad_nan_exact gabriel --exact-input in/bad_nan2.txt
t err.bad_inf rng in/bad_inf.txt
t err.bad_inf2 rng in/bad_inf2.txt
t err.bad_range rng in/bad_range.txt
t err.bad_range_exact rng --exact-input in/bad_range.txt
for i in 0 1 2 3 4 5 6 7; do
  t "err.bad_token_$i" mst "in/bad_token_$i.txt"
  t "err.bad_token_${i}_exact" mst --exact-input "in/bad_token_$i.txt"
done
t err.fraction_needs_exact gabriel in/fraction.txt
t err.fraction_needs_exact_udg udg --radius 0.5 in/third.txt
t err.mixed gabriel in/bad_mixed.txt
t err.mixed2 gabriel in/bad_mixed2.txt
t err.mixed_sig sig in/bad_mixed.txt
t err.1d delaunay in/bad_1d.txt
t err.1d_sig sig in/bad_1d.txt
t err.4d_triangulation delaunay-triangulation in/bad_4d.txt
t err.5d_delaunay delaunay in/line5_5d.txt
t err.empty gabriel in/empty.txt
t err.empty_knn knn --k 1 in/empty.txt
t err.comment_only gabriel in/comment_only.txt
t err.missing_file gabriel does-not-exist.txt
t err.directory gabriel in/a_directory
t err.no_arguments
t err.no_input gabriel
t err.unknown_graph voronoi in/square_centre.txt
t err.misspelt_graph gabrial in/square_centre.txt
t err.two_inputs gabriel in/square_centre.txt in/square_centre.txt
t err.unknown_option gabriel --open in/square_centre.txt
t err.unknown_short_option gabriel -x in/square_centre.txt
t err.flag_with_value gabriel --closed=yes in/square_centre.txt
t err.bad_format gabriel --format xml in/square_centre.txt
t err.closed_mst mst --closed in/square_centre.txt
t err.beta_rng rng --beta 2 in/square_centre.txt
t err.missing_o gabriel in/square_centre.txt -o
t err.missing_beta beta in/square_centre.txt --beta
t err.beta_then_flag beta --beta --closed in/square_centre.txt
t err.format_without_value gabriel --format in/square_centre.txt
t err.duplicates_without_value gabriel in/square_centre.txt --duplicates
t err.beta_required beta in/square_centre.txt
for b in 0.5 -3 abc nan inf 1e400 '' 1/2; do
  slug "${b:-empty}"
  t "err.beta_$SLUG" beta --beta "$b" in/square_centre.txt
done
t err.beta_below_one_exact beta --beta 0.99999 --exact-input in/square_centre.txt
t err.beta_fraction_inexact beta --beta 4/3 in/half.txt
t err.beta_zero_denominator beta --beta 1/0 --exact-input in/half.txt
t err.r_with_sig sig --r 2 -o outdir/result.json in/line5.txt
for r in 0 1.5 -1 abc 99999999999999999999999 5; do
  slug "$r"
  t "err.r_$SLUG" rsig --r "$r" -o outdir/result.json in/line5.txt
done
t err.r_missing_value rsig in/line5.txt --r
t err.sig_one_point sig -o outdir/result.json in/one.txt
t err.rsig_two_sites rsig --r 2 --quiet -o outdir/result.json in/two_sites.txt
for p in -1 nan inf abc; do
  slug "$p"
  t "err.prune_$SLUG" sig --prune "$p" -o outdir/result.json in/line5.txt
done
t err.virtual_without_prune sig --virtual in/line5.txt
t err.radius_required udg in/line5.txt
for r in 0 -1 abc nan 1/2; do
  slug "$r"
  t "err.radius_$SLUG" udg --radius "$r" in/line5.txt
done
t err.radius_zero_fraction udg --radius 0/5 --exact-input in/line5.txt
t err.radius_inf_exact udg --radius inf --exact-input in/line5.txt
t err.radius_zero_denominator udg --radius 1/0 --exact-input in/line5.txt
t err.radius_fraction_inexact udg --radius 1/3 in/pair.txt
t err.k_required knn in/line5.txt
t err.k_required_ncn ncn in/line5.txt
for k in 0 2.5 two 5 99999999999999999999999; do
  slug "$k"
  t "err.k_$SLUG" knn --k "$k" -o outdir/result.json in/line5.txt
  t "err.ncn_k_$SLUG" ncn --k "$k" in/line5.txt
done
t err.k_mutual_too_large knn --k 7 --mutual in/line5.txt
t err.k_symmetric_and_mutual knn --k 2 --symmetric --mutual in/line5.txt
t err.k_duplicates knn --k 2 --quiet in/two_sites.txt
t err.strict_gabriel gabriel --strict in/line5.txt
t err.strict_knn knn --k 1 --strict in/line5.txt
t err.k_udg udg --radius 1 --k 2 in/line5.txt
t err.radius_sig sig --radius 1 in/line5.txt
t err.prune_mst mst --prune 1 in/line5.txt
t err.prune_udg udg --radius 1 --prune 1 in/line5.txt
t err.virtual_knn knn --k 1 --virtual in/line5.txt
t err.r_knn knn --k 1 --r 1 in/line5.txt
t err.symmetric_rng rng --symmetric in/line5.txt
t err.mutual_sig sig --mutual in/line5.txt
t err.closed_sig sig --closed in/line5.txt
t err.beta_knn knn --k 1 --beta 2 in/line5.txt
t err.strict_with_value udg --radius 1 --strict=yes in/line5.txt
t err.radius_then_flag udg --radius --strict in/line5.txt
t err.exact_delaunay_5d delaunay --exact-input in/random5.txt
t err.svg_knn_5d knn --k 1 --format svg in/line5_5d.txt
t err.ply_sig_5d sig --format ply in/line5_5d.txt

# ---------------------------------------------------------------------------------------------
# Training sets: edit, clean, classify

CLASS=data/classification
for g in delaunay gabriel rng wilson; do
  for input in in/line_train.csv in/noisy_train.csv in/crlf_train.csv in/grid_train.csv in/train5.csv in/tiny.arff \
               "$CLASS/iris.csv" "$CLASS/iris.arff" "$CLASS/two_moons_2d.csv" "$CLASS/wine.csv" "$CLASS/breast_cancer_wisconsin.csv"; do
    base=${input##*/}
    t "edit.$g.${base//./_}" edit --graph "$g" "$input"
  done
  t "edit.$g.closed" edit --graph "$g" --closed in/grid_train.csv
  t "edit.$g.quiet" edit --graph "$g" --quiet "$CLASS/two_moons_2d.csv"
  t "edit.$g.output_csv" edit --graph "$g" --output-csv kept.csv in/grid_train.csv
  t "edit.$g.output_csv_header" edit --graph "$g" --output-csv outdir/kept.csv "$CLASS/iris.csv"
done
t edit.wilson.k1 edit --graph wilson --k 1 in/grid_train.csv
t edit.wilson.k5 edit --graph wilson --k 5 "$CLASS/wine.csv"
t edit.wilson.k4_ties edit --graph wilson --k 4 in/grid_train.csv
t edit.gabriel.closed_moons edit --graph gabriel --closed "$CLASS/two_moons_2d.csv"
t edit.rng.closed_iris edit --graph rng --closed "$CLASS/iris.csv"
t edit.label_column edit --graph gabriel --label-column 1 --output-csv kept.csv in/label_first.csv
t edit.label_column0 edit --graph rng --label-column 0 in/label_first.csv
t edit.label_name edit --graph gabriel --label-name name in/train5.csv
t edit.label_name_missing edit --graph gabriel --label-name species "$CLASS/iris.csv"
t edit.input_format_csv edit --graph gabriel --input-format csv "$CLASS/iris.csv"
t edit.input_format_arff edit --graph gabriel --input-format arff "$CLASS/iris.arff"
t edit.input_format_wrong edit --graph gabriel --input-format arff "$CLASS/iris.csv"
t edit.input_format_bad edit --graph gabriel --input-format xls "$CLASS/iris.csv"
t edit.arff_output_csv edit --graph delaunay --output-csv kept.csv in/tiny.arff
t edit.delaunay_wine_13d edit --graph delaunay "$CLASS/wine.csv"
t clean.knn.digits clean --graph knn --k 5 "$CLASS/digits_8x8.csv"
compare_stdin edit.stdin line_train.csv edit --graph gabriel -

for g in delaunay gabriel rng sig knn ncn; do
  for input in in/noisy_train.csv in/crlf_train.csv in/grid_train.csv in/train5.csv in/tiny.arff "$CLASS/iris.csv" "$CLASS/wine.csv"; do
    base=${input##*/}
    t "clean.$g.${base//./_}" clean --graph "$g" "$input"
  done
  for opt in "--fraction 2/3" "--fraction 0.5 --rounds all" "--fraction 0 --rounds 2 --quiet"; do
    read -r -a opts <<<"$opt"
    slug "$opt"
    t "clean.$g.grid_train.$SLUG" clean --graph "$g" "${opts[@]}" in/grid_train.csv
  done
  t "clean.$g.output_csv" clean --graph "$g" --rounds all --output-csv kept.csv "$CLASS/iris.csv"
done
t clean.gabriel.closed clean --graph gabriel --closed --rounds all in/grid_train.csv
t clean.rng.closed clean --graph rng --closed "$CLASS/two_moons_2d.csv"
t clean.sig.r1 clean --graph sig --r 1 in/noisy_train.csv
t clean.sig.r3 clean --graph sig --r 3 --rounds all in/grid_train.csv
t clean.knn.k2_fraction1 clean --graph knn --k 2 --fraction 1 in/noisy_train.csv
t clean.knn.k5_wine clean --graph knn --k 5 --fraction 0.5 "$CLASS/wine.csv"
t clean.ncn.k3_fraction1 clean --graph ncn --k 3 --fraction 1 in/noisy_train.csv
t clean.ncn.k3_fraction_half clean --graph ncn --k 3 --fraction 1/2 in/noisy_train.csv
t clean.ncn.k5_stable clean --graph ncn --k 5 --fraction 1/2 --rounds all "$CLASS/breast_cancer_wisconsin.csv"
t clean.ncn.digits clean --graph ncn --k 3 --rounds all "$CLASS/digits_8x8.csv"
t clean.rng.wine_fraction clean --graph rng --fraction 2/3 --rounds all "$CLASS/wine.csv"
t clean.label_name clean --graph knn --label-name name in/train5.csv

for k in 1 2 3 4 7; do
  t "classify.k$k.line" classify --k "$k" in/line_train.csv in/queries.csv
  t "classify.k$k.grid" classify --k "$k" in/grid_train.csv in/grid_train.csv
  t "classify.k$k.train5" classify --k "$k" in/train5.csv in/query5.csv
done
t classify.labelled classify in/line_train.csv in/labelled.csv
t classify.default_k classify in/grid_train.csv in/queries.csv
t classify.iris_self classify --k 3 "$CLASS/iris.csv" "$CLASS/iris.csv"
t classify.iris_arff_csv classify "$CLASS/iris.arff" "$CLASS/iris.csv"
t classify.moons classify --k 5 "$CLASS/two_moons_2d.csv" "$CLASS/two_moons_2d.csv"
t classify.wine_quiet classify --k 3 --quiet "$CLASS/wine.csv" "$CLASS/wine.csv"
t classify.crlf classify in/crlf_train.csv in/queries.csv
t classify.tiny_arff classify --k 3 in/tiny.arff in/queries.csv
t classify.label_column classify --label-column 1 in/label_first.csv in/label_first.csv

t err.train.one_class edit --graph gabriel in/one_class.csv
t err.train.empty clean --graph gabriel in/empty.csv
t err.train.bad_number edit --graph gabriel in/bad_number.csv
t err.train.label_column_range edit --graph gabriel --label-column 7 in/line_train.csv
t err.train.label_column_bad edit --graph gabriel --label-column x in/line_train.csv
t err.train.wide_query classify in/line_train.csv in/wide_query.csv
t err.train.classify_one_input classify in/line_train.csv
t err.train.classify_three_inputs classify in/line_train.csv in/queries.csv in/queries.csv
t err.train.classify_k0 classify --k 0 in/line_train.csv in/line_train.csv
t err.train.classify_k_exceeds classify --k 7 in/line_train.csv in/line_train.csv
t err.train.classify_graph classify --graph gabriel in/line_train.csv in/queries.csv
t err.train.edit_no_graph edit in/line_train.csv
t err.train.clean_no_graph clean in/line_train.csv
t err.train.edit_unknown_graph edit --graph sig in/line_train.csv
t err.train.clean_unknown_graph clean --graph wilson in/line_train.csv
t err.train.fraction_range clean --graph gabriel --fraction 1.5 in/line_train.csv
t err.train.fraction_word clean --graph gabriel --fraction half in/line_train.csv
t err.train.fraction_edit edit --graph gabriel --fraction 1/2 in/line_train.csv
t err.train.rounds0 clean --graph gabriel --rounds 0 in/line_train.csv
t err.train.rounds_word clean --graph gabriel --rounds many in/line_train.csv
t err.train.sig_r_too_large clean --graph sig --r 6 in/line_train.csv
t err.train.knn_k_too_large clean --graph knn --k 6 in/line_train.csv
t err.train.ncn_k_too_large clean --graph ncn --k 9 in/line_train.csv
t err.train.wilson_k_too_large edit --graph wilson --k 6 in/line_train.csv
t err.train.r_edit edit --graph gabriel --r 2 in/line_train.csv
t err.train.unknown_option edit --graph gabriel --unknown in/line_train.csv
t err.train.missing_value edit --graph
t err.train.missing_file edit --graph gabriel missing.csv
t err.train.directory edit --graph gabriel in/a_directory
t err.train.no_input edit --graph gabriel
t err.train.points_file edit --graph gabriel in/square_centre.txt
t err.train.output_dir edit --graph gabriel --output-csv no/such/dir/kept.csv in/line_train.csv

# ---------------------------------------------------------------------------------------------
# Point-cloud surface: evaluate, project, intersect, mesh

for c in evaluate project; do
  t "surface.$c.sphere" "$c" in/sphere.xyz in/queries.xyz
  t "surface.$c.sphere_normals" "$c" in/sphere_normals.xyz in/queries.xyz
  t "surface.$c.cap" "$c" in/cap.xyz in/queries.xyz
  t "surface.$c.cap_no_boundary" "$c" --no-boundary in/cap.xyz in/queries.xyz
  t "surface.$c.crlf" "$c" in/sphere.xyz in/crlf_queries.xyz
  t "surface.$c.kitten" "$c" data/scans/kitten.xyz in/kitten_queries.xyz
  t "surface.$c.elephant" "$c" data/scans/elephant-with-holes.off in/kitten_queries.xyz
  for k in gaussian cubic tricube wendland; do
    t "surface.$c.kernel_$k" "$c" --kernel "$k" in/sphere.xyz in/queries.xyz
    t "surface.$c.euclidean_$k" "$c" --distance euclidean --kernel "$k" in/sphere_normals.xyz in/queries.xyz
  done
  t "surface.$c.geodesic" "$c" --distance geodesic in/sphere.xyz in/queries.xyz
  t "surface.$c.r1" "$c" --r 1 in/sphere.xyz in/queries.xyz
  t "surface.$c.r5_eta2" "$c" --r 5 --eta 2 in/sphere.xyz in/queries.xyz
  t "surface.$c.eta4" "$c" --eta 4 in/sphere.xyz in/queries.xyz
  t "surface.$c.bandwidth" "$c" --bandwidth 0.2 in/sphere.xyz in/queries.xyz
  t "surface.$c.bandwidth_tiny" "$c" --bandwidth 0.001 in/sphere.xyz in/far.xyz
  t "surface.$c.output" "$c" --distance euclidean --kernel wendland --eta 4 --r 2 --no-boundary -o projected.xyz in/sphere.xyz in/queries.xyz
  t "surface.$c.quiet" "$c" -q in/sphere.xyz in/queries.xyz
done
t surface.intersect.sphere intersect in/sphere_normals.xyz in/rays.txt
t surface.intersect.sphere_unoriented intersect in/sphere.xyz in/rays.txt
t surface.intersect.euclidean intersect --distance euclidean --kernel cubic in/sphere_normals.xyz in/rays.txt
t surface.intersect.cap intersect in/cap.xyz in/rays.txt
t surface.intersect.kitten intersect data/scans/kitten.xyz in/kitten_rays.txt
t surface.intersect.output intersect -o hits.txt in/sphere_normals.xyz in/rays.txt
t surface.mesh.sphere_off mesh --no-boundary in/sphere.xyz -o sphere.off
t surface.mesh.sphere_ply mesh --facet-size 0.3 --facet-distance 0.05 in/sphere.xyz -o sphere.ply
t surface.mesh.sphere_normals_euclidean mesh --no-boundary --distance euclidean --facet-size 0.4 --facet-distance 0.1 in/sphere_normals.xyz -o outdir/mesh.off

t err.surface.four_columns evaluate in/four.xyz in/query.xyz
t err.surface.zero_normal evaluate in/zero_normal.xyz in/query.xyz
t err.surface.nan evaluate in/nan.xyz in/query.xyz
t err.surface.flat_query project in/sphere.xyz in/flat_query.xyz
t err.surface.two_points evaluate in/two.xyz in/query.xyz
t err.surface.empty_cloud evaluate in/empty.txt in/query.xyz
t err.surface.empty_queries evaluate in/sphere.xyz in/empty.txt
t err.surface.kernel evaluate --kernel box in/sphere.xyz in/query.xyz
t err.surface.eta evaluate --eta -1 in/sphere.xyz in/query.xyz
t err.surface.eta_zero evaluate --eta 0 in/sphere.xyz in/query.xyz
t err.surface.bandwidth evaluate --bandwidth abc in/sphere.xyz in/query.xyz
t err.surface.r_fraction evaluate --r 1.5 in/sphere.xyz in/query.xyz
t err.surface.r_zero evaluate --r 0 in/sphere.xyz in/query.xyz
t err.surface.distance evaluate --distance manhattan in/sphere.xyz in/query.xyz
t err.surface.one_input evaluate in/sphere.xyz
t err.surface.intersect_one_input intersect in/sphere.xyz
t err.surface.zero_ray intersect in/sphere_normals.xyz in/zero_ray.txt
t err.surface.ray_columns intersect in/sphere_normals.xyz in/queries.xyz
t err.surface.mesh_no_output mesh in/sphere.xyz
t err.surface.mesh_stl mesh in/sphere.xyz -o sphere.stl
t err.surface.mesh_two_inputs mesh in/sphere.xyz in/queries.xyz -o sphere.off
t err.surface.facet_size_project project --facet-size 0.3 in/sphere.xyz in/queries.xyz
t err.surface.facet_size_bad mesh --facet-size -1 in/sphere.xyz -o sphere.off
t err.surface.missing_queries project in/sphere.xyz missing.xyz
t err.surface.missing_cloud project missing.xyz in/queries.xyz
t err.surface.unknown_option project --closed in/sphere.xyz in/queries.xyz
t err.surface.missing_value project in/sphere.xyz in/queries.xyz --eta
t err.surface.mesh_queries_file evaluate in/sphere.xyz in/square.off

# ---------------------------------------------------------------------------------------------

echo "compared=$COMPARED identical=$IDENTICAL different=$DIFFERENT"
[ "$DIFFERENT" -eq 0 ]
