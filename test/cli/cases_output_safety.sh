# Cases of run_cli_tests.sh: what `-o FILE` (and --output-csv) does to what it replaces, and how
# the program behaves when writing fails or a signal ends it. The manual's "Output files" section
# states the guarantees these cases check: non-regular targets are written directly, regular ones
# replaced atomically with their mode and owner, symlinks followed, hard-linked and read-only
# targets refused, no temporary left behind by any signal but SIGKILL.

# other_files DIR: the names in DIR other than the ones given after it, one line.
other_files() {
  local dir=$1
  shift
  ls -A "$dir" | grep -vxF "$(printf '%s\n' "$@")" | tr '\n' ' '
}

# expect_only DIR NAME...: DIR holds exactly the names given (no temporary left behind).
expect_only() {
  local left
  left=$(other_files "$@")
  [ -z "$left" ] || fail "files left in $1: $left"
}

# square_edges: the Gabriel graph of square_centre.txt, as written on standard output.
square_edges() {
  make_square_centre
  "$PG" gabriel square_centre.txt >square_edges.txt 2>/dev/null
}

# Device nodes are written to, never replaced: made with mknod in the work folder (root only).
case_output_device_nodes() {
  square_edges
  mkdir -p dev
  if ! mknod dev/null c 1 3 2>/dev/null || ! mknod dev/full c 1 7 2>/dev/null; then
    skip "mknod is not permitted here"
    return
  fi
  run gabriel -o dev/null square_centre.txt
  expect_rc 0 || return
  [ -c dev/null ] || { fail "-o onto a character device replaced it"; return; }
  run gabriel -o dev/full square_centre.txt
  expect_error "proximity_graph: " "No space left on device" || return
  [ -c dev/full ] || { fail "-o onto a full device replaced it"; return; }
  expect_only dev null full
}

# A FIFO receives the output; it stays a FIFO.
case_output_fifo() {
  square_edges
  mkfifo pipe || { fail "mkfifo failed"; return; }
  cat pipe >from_pipe &
  local reader=$!
  run gabriel -o pipe square_centre.txt
  wait "$reader"
  expect_rc 0 || return
  [ -p pipe ] || { fail "-o onto a FIFO replaced it"; return; }
  cmp -s from_pipe square_edges.txt || fail "the FIFO's reader did not get the output"
}

# Names of open descriptors: the output goes to the descriptor itself.
case_output_descriptors() {
  square_edges
  "$PG" gabriel -o /dev/stdout square_centre.txt >via_stdout 2>err
  rc=$?
  expect_rc 0 || return
  cmp -s via_stdout square_edges.txt || { fail "-o /dev/stdout"; return; }
  "$PG" gabriel -o /proc/self/fd/1 square_centre.txt >via_proc 2>err
  rc=$?
  expect_rc 0 || return
  cmp -s via_proc square_edges.txt || { fail "-o /proc/self/fd/1"; return; }
  "$PG" gabriel -o /dev/fd/3 square_centre.txt 3>via_fd3 >out 2>err
  rc=$?
  expect_rc 0 || return
  cmp -s via_fd3 square_edges.txt || { fail "-o /dev/fd/3"; return; }
  [ ! -s out ] || fail "output on standard output besides descriptor 3"
  # A descriptor that is not open.
  run gabriel -o /dev/fd/9 square_centre.txt
  expect_error "proximity_graph: " "/dev/fd/9"
}

# A symlink keeps pointing at its target, which gets the output; a dangling one creates it.
case_output_symlink() {
  square_edges
  mkdir -p real links
  printf 'previous\n' >real/target.txt
  ln -s ../real/target.txt links/link.txt
  ln -s link.txt links/link_to_link.txt
  run gabriel -o links/link_to_link.txt square_centre.txt
  expect_rc 0 || return
  [ -L links/link.txt ] && [ -L links/link_to_link.txt ] || { fail "a symlink was replaced by a file"; return; }
  cmp -s real/target.txt square_edges.txt || { fail "the symlink's target did not get the output"; return; }
  expect_only real target.txt
  expect_only links link.txt link_to_link.txt
  ln -s ../real/new.txt links/dangling.txt
  run gabriel -o links/dangling.txt square_centre.txt
  expect_rc 0 || return
  [ -L links/dangling.txt ] || { fail "a dangling symlink was replaced by a file"; return; }
  cmp -s real/new.txt square_edges.txt || fail "the dangling symlink's target was not created"
  # A symlink loop is an error, not a hang.
  ln -s loop_b links/loop_a
  ln -s loop_a links/loop_b
  run gabriel -o links/loop_a square_centre.txt
  expect_error "proximity_graph: " "links/loop_a"
}

# The replaced file keeps its mode and owner.
case_output_mode_and_owner() {
  square_edges
  printf 'previous\n' >private.txt
  chmod 600 private.txt
  run gabriel -o private.txt square_centre.txt
  expect_rc 0 || return
  [ "$(stat -c %a private.txt)" = 600 ] || { fail "mode 600 became $(stat -c %a private.txt)"; return; }
  printf 'previous\n' >shared.txt
  chmod 664 shared.txt
  run gabriel -o shared.txt square_centre.txt
  expect_rc 0 || return
  [ "$(stat -c %a shared.txt)" = 664 ] || { fail "mode 664 became $(stat -c %a shared.txt)"; return; }
  cmp -s shared.txt square_edges.txt || { fail "output not written"; return; }
  if [ "$(id -u)" -eq 0 ] && chown 65534:65534 shared.txt 2>/dev/null; then
    run gabriel -o shared.txt square_centre.txt
    expect_rc 0 || return
    [ "$(stat -c %u:%g shared.txt)" = 65534:65534 ] || fail "owner 65534:65534 became $(stat -c %u:%g shared.txt)"
  fi
}

# Replacing a file with a second hard link would break the link; replacing a read-only file would
# ignore its protection: both are refused, the file untouched.
case_output_refused_targets() {
  make_square_centre
  printf 'previous\n' >linked.txt
  ln linked.txt second_link.txt
  run gabriel -o linked.txt square_centre.txt
  expect_error "proximity_graph: cannot write to 'linked.txt': " "hard links" || return
  [ "$(cat second_link.txt)" = previous ] && [ "$(stat -c %h linked.txt)" = 2 ] || { fail "hard link changed"; return; }
  printf 'previous\n' >read_only.txt
  chmod 444 read_only.txt
  run gabriel -o read_only.txt square_centre.txt
  expect_error "proximity_graph: cannot write to 'read_only.txt': " "read-only" || return
  [ "$(cat read_only.txt)" = previous ] || { fail "read-only file changed"; return; }
  run gabriel -o /proc/version square_centre.txt
  expect_error "proximity_graph: cannot write to '/proc/version': " "read-only" || return
  mkdir -p folder
  run gabriel -o folder square_centre.txt
  expect_error "proximity_graph: cannot write to 'folder': " "directory" || return
  expect_only folder
  expect_only . square_centre.txt linked.txt second_link.txt read_only.txt folder out err
}

# The longest valid file names work (the temporary name is shorter then).
case_output_long_names() {
  square_edges
  mkdir -p long
  local n244 n255
  n244=$(printf 'n%.0s' $(seq 244))
  n255=$(printf 'm%.0s' $(seq 255))
  run gabriel -o "long/$n244" square_centre.txt
  expect_rc 0 || return
  cmp -s "long/$n244" square_edges.txt || { fail "244-character name"; return; }
  run gabriel -o "long/$n255" square_centre.txt
  expect_rc 0 || return
  cmp -s "long/$n255" square_edges.txt || { fail "255-character name"; return; }
  # ... and again, replacing them.
  run gabriel -o "long/$n255" square_centre.txt
  expect_rc 0 || return
  expect_only long "$n244" "$n255"
}

# big_points FILE N: N pseudo-random points of the unit square (a large output with knn).
big_points() {
  awk -v n="$2" 'BEGIN { srand(3); for (i = 0; i < n; ++i) printf "%.17g %.17g\n", rand(), rand() }' >"$1"
}

# A full file system: a message, the old file kept as it was, no partial file, for the graph
# commands and --output-csv alike. Needs a small tmpfs (root).
case_output_full_disk() {
  mkdir -p small
  if ! mount -t tmpfs -o size=64k tmpfs small 2>/dev/null; then
    skip "mounting a tmpfs is not permitted here"
    return
  fi
  big_points many.txt 5000
  printf 'previous\n' >small/graph.txt
  run knn --k 8 -o small/graph.txt many.txt
  expect_error "proximity_graph: " "No space left on device"
  [ "$(cat small/graph.txt)" = previous ] || fail "the old file was changed"
  run knn --k 8 -o small/new.txt many.txt
  expect_error "proximity_graph: " "No space left on device"
  local listing
  listing=$(ls -A small)
  awk 'BEGIN { srand(5); print "x,y,label"; for (i = 0; i < 5000; ++i) printf "%.17g,%.17g,%s\n", rand(), rand(), (rand() < 0.5 ? "a" : "b") }' >table.csv
  printf 'previous\n' >small/kept.csv
  run edit --graph gabriel --output-csv small/kept.csv table.csv
  local rc_edit=$rc
  umount small
  [ "$listing" = graph.txt ] || fail "files left after a full disk: $listing"
  rc=$rc_edit
  expect_error "proximity_graph" "No space left on device"
}

# pid_of_writer FILE TEMPLATE: waits until the temporary TEMPLATE* of a background run exists,
# then stops the run (so that the signal arrives during the write) and succeeds; fails when the
# run ended first.
stop_during_write() {
  local pid=$1 pattern=$2 i
  for i in $(seq 3000); do
    if compgen -G "$pattern" >/dev/null; then
      kill -STOP "$pid" 2>/dev/null || return 1
      compgen -G "$pattern" >/dev/null && return 0
      kill -CONT "$pid"
      return 1
    fi
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.01
  done
  return 1
}

# Every signal that ends the program by default removes its temporary; the old file stays.
case_output_signals() {
  ulimit -c 0
  big_points many.txt 200000
  mkdir -p sig
  local s number
  for s in HUP INT QUIT TERM USR1 USR2 ALRM PIPE; do
    number=$(kill -l "$s")
    printf 'previous\n' >sig/graph.txt
    # (a shell starts background jobs with SIGINT and SIGQUIT ignored; the program keeps what
    # it inherits, so they are reset here)
    env --default-signal "$PG" knn --k 32 -q -o sig/graph.txt many.txt >out 2>err &
    local pid=$!
    if ! stop_during_write "$pid" "sig/.graph.txt.tmp.*"; then
      wait "$pid"
      fail "SIG$s: the run ended before it could be interrupted during the write"
      return
    fi
    kill -s "$s" "$pid"
    kill -CONT "$pid"
    wait "$pid"
    rc=$?
    [ "$rc" -eq $((128 + number)) ] || { fail "SIG$s: exit status $rc, expected $((128 + number))"; return; }
    [ "$(cat sig/graph.txt)" = previous ] || { fail "SIG$s: the old file was changed"; return; }
    expect_only sig graph.txt || return
  done
  # SIGXFSZ, from a file size limit.
  printf 'previous\n' >sig/graph.txt
  (ulimit -f 1024; exec "$PG" knn --k 32 -q -o sig/graph.txt many.txt) >out 2>err
  rc=$?
  [ "$rc" -eq $((128 + $(kill -l XFSZ))) ] || { fail "SIGXFSZ: exit status $rc"; return; }
  [ "$(cat sig/graph.txt)" = previous ] || { fail "SIGXFSZ: the old file was changed"; return; }
  expect_only sig graph.txt || return
  # SIGKILL cannot be caught: the old file stays, the temporary may remain (see the manual).
  "$PG" knn --k 32 -q -o sig/graph.txt many.txt >out 2>err &
  pid=$!
  stop_during_write "$pid" "sig/.graph.txt.tmp.*" || { wait "$pid"; fail "SIGKILL: not interrupted"; return; }
  kill -KILL "$pid"
  wait "$pid"
  [ "$(cat sig/graph.txt)" = previous ] || fail "SIGKILL: the old file was changed"
}

# A failed write on standard output is an error too, also for --help and --version.
case_output_write_errors() {
  [ -w /dev/full ] || { skip "no /dev/full"; return; }
  local what
  for what in --version --help "gabriel --help" "edit --help"; do
    $PG $what >/dev/full 2>err
    rc=$?
    [ "$rc" -eq 2 ] || { fail "'$what' onto a full device: exit status $rc"; return; }
    grep -q "No space left on device" err || { fail "'$what' onto a full device: no message"; return; }
  done
  make_square_centre
  "$PG" gabriel square_centre.txt >/dev/full 2>err
  rc=$?
  [ "$rc" -eq 2 ] && grep -q "No space left on device" err || fail "graph output onto a full device"
}
