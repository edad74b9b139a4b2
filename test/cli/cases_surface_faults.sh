# Cases of run_cli_tests.sh: the surface commands on clouds that used to hang them or make them
# answer without a word. A far outlier must change nothing near the cloud; where no plane fits the
# cloud (a collinear cloud, coincident points) the answer is nan with a warning that names the
# query's line; open clouds and meshes beyond --max-vertices are refused before meshing; normals
# and ray directions of any nonzero finite length are taken. Runs that hung have a time limit, so
# that a regression fails instead of hanging; the limit is far above what a correct build needs
# and is not itself what the cases check.

# sfault_run ARGS...: `run` under a time limit of 60 s; fails the case when it is reached.
sfault_run() {
  timeout 60 "$PG" "$@" >out 2>err
  rc=$?
  [ "$rc" -ne 124 ] || fail "no result within 60 s: $*"
}

# sfault_sphere FILE N [NORMAL_LENGTH]: N points of a Fibonacci spiral on the unit sphere,
# optionally followed by the outward normal times NORMAL_LENGTH (a number in awk's notation).
sfault_sphere() {
  awk -v n="$2" -v len="${3:-}" 'BEGIN { for(i = 0; i < n; ++i) { z = 1 - 2 * (i + 0.5) / n; r = sqrt(1 - z * z);
    a = 2.399963229728653 * i; x = r * cos(a); y = r * sin(a);
    if(len != "") printf "%.12f %.12f %.12f %.6e %.6e %.6e\n", x, y, z, x * len, y * len, z * len;
    else printf "%.12f %.12f %.12f\n", x, y, z } }' >"$1"
}

# Queries near the sphere of radius 1, inside and outside.
sfault_sphere_queries() {
  printf '0 0 1.05\n0.3 0.2 0.9\n-0.5 0.5 -0.6\n0.01 -0.98 0.02\n0.6 0.6 0.6\n' >"$1"
}

# ---------------------------------------------------------------------------------------------
# A far outlier

case_surface_outlier_evaluate() {
  # 10 000 points (spacing about 0.035) and one point at distance 100, then 1e3 and 1e12 times the
  # spacing: the outlier's sphere of influence reached a cap of the sphere and its edges made every
  # evaluation there cover the whole cloud. Now it is a component of its own: every value near the
  # sphere is the same, to the last digit, as without it.
  sfault_sphere sphere.xyz 10000
  sfault_sphere_queries queries.xyz
  sfault_run evaluate sphere.xyz queries.xyz
  expect_rc 0 || return
  cp out alone.txt
  [ "$(wc -l <alone.txt)" -eq 5 ] || { fail "expected 5 values"; return; }
  sfault_run project sphere.xyz queries.xyz
  expect_rc 0 || return
  cp out alone_projected.txt
  local far
  for far in "101 0 0" "36.4 0 0" "0 0 3.5e10" "-3.5e10 2e10 1"; do
    { cat sphere.xyz; echo "$far"; } >with_outlier.xyz
    sfault_run evaluate with_outlier.xyz queries.xyz
    expect_rc 0 || return
    cmp -s out alone.txt || { fail "outlier at $far changed the values: $(tr '\n' ' ' <out)"; return; }
    expect_empty_stderr || return
    sfault_run project with_outlier.xyz queries.xyz
    expect_rc 0 || return
    cmp -s out alone_projected.txt || { fail "outlier at $far changed the projections"; return; }
  done
  # The Euclidean weights likewise, up to the order in which the kd-tree, which holds the outlier
  # too, hands out the same points (rounding in the last digits).
  sfault_run evaluate --distance euclidean sphere.xyz queries.xyz
  cp out alone.txt
  sfault_run evaluate --distance euclidean with_outlier.xyz queries.xyz
  expect_rc 0 || return
  paste alone.txt out | awk 'function abs(v) { return v < 0 ? -v : v }
    abs($1 - $2) > 1e-12 * abs($1) { exit 1 } END { if(NR != 5) exit 1 }' || fail "the outlier changed the Euclidean values"
}

case_surface_outlier_query() {
  # A query at the outlier itself: its point alone has a weight, there is no plane: nan, named.
  sfault_sphere sphere.xyz 2000
  { cat sphere.xyz; echo "3.5e10 0 0"; } >with_outlier.xyz
  printf '0 0 1.05\n3.5e10 0 0\n' >queries.xyz
  sfault_run evaluate with_outlier.xyz queries.xyz
  expect_rc 0 || return
  sed -n 2p out | grep -qx nan || { fail "no nan at the outlier"; return; }
  printf 'queries.xyz:2: warning: no plane fits the cloud near this query (the cloud points weighted there are all at one place) and no oriented normal is known there: f is not defined (nan)\n' >expected_err
  cmp -s err expected_err || fail "unexpected warning: $(cat err)"
  # Rays along the sphere and past the outlier end, and hit the sphere where they did.
  printf '0 0 3 0 0 -1\n-3 0.4 1.1 1 0 0\n' >rays.txt
  sfault_run intersect sphere.xyz rays.txt
  expect_rc 0 || return
  cp out alone.txt
  sfault_run intersect with_outlier.xyz rays.txt
  expect_rc 0 || return
  cmp -s out alone.txt || fail "the outlier changed the rays' hits: $(tr '\n' ' ' <out)"
}

# ---------------------------------------------------------------------------------------------
# No plane

# 50 points on a line through the origin, and queries beside it after a comment and a blank line.
sfault_line() {
  awk 'BEGIN { for(i = 0; i < 50; ++i) printf "%.12f %.12f %.12f\n", 0.1 * i, 0.05 * i, -0.02 * i }' >line.xyz
  printf '# beside the line\n1 0.5 0\n\n0.3 0.2 0.5\n2.5 1.25 -0.5\n' >queries.xyz
}

# expect_line_warnings W2 W4 W5: stderr is exactly the warnings W2, W4 and W5 for the query lines
# 2, 4 and 5 of queries.xyz (those of sfault_line), in that order.
expect_line_warnings() {
  printf 'queries.xyz:2: warning: %s\nqueries.xyz:4: warning: %s\nqueries.xyz:5: warning: %s\n' "$1" "$2" "$3" >expected_err
  cmp -s err expected_err || { fail "unexpected warnings: $(cat err)"; return 1; }
}

case_surface_collinear_evaluate() {
  sfault_line
  sfault_run evaluate line.xyz queries.xyz
  expect_rc 0 || return
  expect_out 'nan\nnan\nnan\n' || return
  local why='no plane fits the cloud near this query (the cloud points weighted there lie on one line) and no oriented normal is known there: f is not defined (nan)'
  expect_line_warnings "$why" "$why" "$why" || return
  # --quiet keeps the warnings: they are about the answers, not progress. With Euclidean weights
  # the query 0.5 away from the line has only its nearest point within reach.
  sfault_run evaluate --quiet --distance euclidean line.xyz queries.xyz
  expect_rc 0 && expect_out 'nan\nnan\nnan\n' || return
  local alone='no plane fits the cloud near this query (the cloud points weighted there are all at one place) and no oriented normal is known there: f is not defined (nan)'
  expect_line_warnings "$why" "$alone" "$why"
}

case_surface_collinear_project() {
  sfault_line
  sfault_run project line.xyz queries.xyz
  expect_rc 0 || return
  expect_out 'nan nan nan\nnan nan nan\nnan nan nan\n' || return
  local why='no plane fits the cloud on the way from this query to the surface (the cloud points weighted there lie on one line): not projected (nan nan nan)'
  expect_line_warnings "$why" "$why" "$why" || return
  # Written with six digits the row is off its line by rounding: still no plane.
  awk 'BEGIN { for(i = 0; i < 50; ++i) printf "%g %g %g\n", 0.12345678 * i, 0.061728 * i, -0.024691 * i }' >line6.xyz
  sfault_run project line6.xyz queries.xyz
  expect_rc 0 && expect_out 'nan nan nan\nnan nan nan\nnan nan nan\n' || return
  [ "$(grep -c ': warning: no plane fits' err)" -eq 3 ] || fail "expected 3 warnings for the rounded line"
}

case_surface_collinear_many() {
  # Beyond 20 such queries, the rest are counted on one line.
  sfault_line
  awk 'BEGIN { for(i = 0; i < 25; ++i) printf "%g 1 0\n", 0.1 * i }' >many.xyz
  sfault_run evaluate line.xyz many.xyz
  expect_rc 0 || return
  [ "$(grep -cx nan out)" -eq 25 ] || { fail "expected 25 nan lines"; return; }
  [ "$(wc -l <err)" -eq 21 ] || { fail "expected 20 warnings and a count"; return; }
  head -n 1 err | grep -q '^many.xyz:1: warning: ' || { fail "first warning"; return; }
  sed -n 20p err | grep -q '^many.xyz:20: warning: ' || { fail "20th warning"; return; }
  [ "$(tail -n 1 err)" = "proximity_graph: many.xyz: warning: 5 more queries have no value (the first 20 are named above)" ] ||
    fail "unexpected count line: $(tail -n 1 err)"
}

case_surface_degenerate_neighborhoods() {
  # Twelve coincident points and four others on a line through them; with a bandwidth that reaches
  # none of the others, the twelve count as one place: no plane (and the line gives no oriented
  # normal either).
  { for i in 1 2 3 4 5 6 7 8 9 10 11 12; do echo "0 0 0"; done; printf '0 1 0\n0 2 0\n0 3 0\n0 4 0\n'; } >heap.xyz
  printf '0.001 0 0\n' >query.xyz
  sfault_run evaluate --bandwidth 0.01 heap.xyz query.xyz
  expect_rc 0 && expect_out 'nan\n' || return
  grep -qF 'query.xyz:1: warning: no plane fits the cloud near this query (the cloud points weighted there are all at one place)' err ||
    { fail "no warning for the coincident points: $(cat err)"; return; }
  # A coplanar cloud 1e-200 in size: the squares of its offsets underflow unless scaled. f is
  # the distance to the plane x = 0, and the projections land on it.
  awk 'BEGIN { for(i = 0; i < 20; ++i) for(j = 0; j < 20; ++j) printf "0 %.17g %.17g\n", (i + 0.3 * ((i * 7 + j * 3) % 5) / 5) * 5e-202, (j + 0.3 * ((i * 3 + j * 7) % 5) / 5) * 5e-202 }' >tiny.xyz
  printf '1e-203 4e-201 5e-201\n-2e-203 3e-201 6e-201\n' >tiny_queries.xyz
  sfault_run evaluate tiny.xyz tiny_queries.xyz
  expect_rc 0 || return
  expect_empty_stderr || return
  awk 'function abs(v) { return v < 0 ? -v : v }
       NR == 1 && abs(abs($1) / 1e-203 - 1) > 1e-9 { exit 1 } NR == 2 && abs(abs($1) / 2e-203 - 1) > 1e-9 { exit 1 }
       END { if(NR != 2) exit 1 }' out || { fail "f is not the distance to the tiny plane: $(tr '\n' ' ' <out)"; return; }
  sfault_run project tiny.xyz tiny_queries.xyz
  expect_rc 0 || return
  awk 'function abs(v) { return v < 0 ? -v : v } abs($1) > 1e-212 { exit 1 } END { if(NR != 2) exit 1 }' out ||
    fail "the projections are not on the tiny plane: $(tr '\n' ' ' <out)"
}

# ---------------------------------------------------------------------------------------------
# Meshing open clouds, and the bound on the vertices

case_surface_mesh_open_cloud() {
  # The upper half of an 800-point spiral (400 points), and a 20 x 20 patch of the plane z = 0.
  awk 'BEGIN { n = 800; for(i = 0; i < n; ++i) { z = 1 - 2 * (i + 0.5) / n; if(z < 0) continue; r = sqrt(1 - z * z);
    a = 2.399963229728653 * i; printf "%.12f %.12f %.12f\n", r * cos(a), r * sin(a), z } }' >hemisphere.xyz
  [ "$(wc -l <hemisphere.xyz)" -eq 400 ] || { fail "the hemisphere has not 400 points"; return; }
  awk 'BEGIN { for(i = 0; i < 20; ++i) for(j = 0; j < 20; ++j) printf "%.4f %.4f 0\n", i / 20 + 0.01 * ((i * 7 + j) % 3), j / 20 }' >patch.xyz
  local cloud
  for cloud in hemisphere.xyz patch.xyz; do
    sfault_run mesh "$cloud" -o open.off
    expect_error "proximity_graph: $cloud: the cloud is not closed (or its normals point inwards): the inside of its surface reaches the bounding sphere of the mesh domain (at " \
      "only a closed cloud with outward normals bounds a volume to mesh" || return
    [ ! -e open.off ] || { fail "a mesh file was left for $cloud"; return; }
    sfault_run mesh --no-boundary "$cloud" -o open.off
    expect_error "proximity_graph: $cloud: the cloud is not closed " || return
  done
  # A closed cloud whose given normals point inwards has its inside outside: refused as well.
  sfault_sphere inwards.xyz 800 -1
  sfault_run mesh --no-boundary inwards.xyz -o inwards.off
  expect_error "proximity_graph: inwards.xyz: the cloud is not closed (or its normals point inwards): " || return
  sfault_sphere outwards.xyz 800 1
  sfault_run mesh --no-boundary outwards.xyz -o outwards.off
  expect_rc 0
}

case_surface_mesh_max_vertices() {
  make_sphere_cloud
  # Facets of radius 1e-6 on the unit sphere need some 10^12 vertices: refused before meshing.
  sfault_run mesh --no-boundary --facet-size 1e-6 sphere.xyz -o tiny_facets.off
  expect_error "proximity_graph: sphere.xyz: the mesh would have about " \
    "more than the largest number of vertices allowed, 10000000; raise --max-vertices or the facet size" || return
  grep -q 'facet size 1e-06 over an area of about 1[2-6]\.' err || { fail "the estimate names the facet size and the area"; return; }
  [ ! -e tiny_facets.off ] || { fail "a mesh file was left"; return; }
  # A bound below the size the criteria need, though above the estimate: the mesher stops at it.
  sfault_run mesh --no-boundary --max-vertices 200 sphere.xyz -o small.off
  expect_error "proximity_graph: sphere.xyz: the mesher reached the largest number of vertices allowed, 200, before the facets met the criteria" \
    "raise --max-vertices or the facet size" || return
  [ ! -e small.off ] || { fail "a mesh file was left"; return; }
  sfault_run mesh --no-boundary --max-vertices 1e5 sphere.xyz -o sphere.off
  expect_rc 0 || return
  read -r nv nf _ < <(sed -n 2p sphere.off)
  [ "$nv" -gt 200 ] && [ "$nf" -eq $((2 * nv - 4)) ] || { fail "expected a closed mesh of more than 200 vertices, got $nv and $nf faces"; return; }
  local bad
  for bad in 0 3 2.5 -10 ten; do
    sfault_run mesh --max-vertices "$bad" sphere.xyz -o x.off
    expect_error "proximity_graph: --max-vertices must be " "'$bad'" || return
  done
  run mesh --help
  expect_rc 0 || return
  grep -q -- '--max-vertices N' out || fail "mesh --help does not show --max-vertices"
}

case_surface_mesh_outlier() {
  # The outlier is isolated: the domain is that of the sphere alone, and so is the mesh.
  make_sphere_cloud
  sfault_run mesh --no-boundary sphere.xyz -o alone.off
  expect_rc 0 || return
  { cat sphere.xyz; echo "3e10 0 0"; } >with_outlier.xyz
  sfault_run mesh --no-boundary with_outlier.xyz -o with_outlier.off
  expect_rc 0 || return
  cmp -s alone.off with_outlier.off || fail "the outlier changed the mesh"
}

# ---------------------------------------------------------------------------------------------
# Normals and ray directions of any length

case_surface_normal_lengths() {
  sfault_sphere unit.xyz 800 1
  sfault_sphere huge.xyz 800 1e307
  sfault_sphere tiny.xyz 800 1e-318
  sfault_sphere_queries queries.xyz
  sfault_run evaluate unit.xyz queries.xyz
  expect_rc 0 || return
  cp out unit.txt
  local cloud
  for cloud in huge.xyz tiny.xyz; do
    sfault_run evaluate "$cloud" queries.xyz
    expect_rc 0 || return
    expect_empty_stderr || return
    cmp -s out unit.txt || { fail "$cloud: values differ from those with unit normals: $(tr '\n' ' ' <out)"; return; }
  done
  # A zero normal or one that is not a number is named by its line (the first line is 1).
  { echo "# a comment"; sed -n 1,4p unit.xyz; echo "0 0.1 0.99 0 0 0"; sed -n '5,$p' unit.xyz; } >zero.xyz
  sfault_run evaluate zero.xyz queries.xyz
  expect_error "zero.xyz:6: " "the normal is zero" || return
  { sed -n 1,2p unit.xyz; echo "0 0.1 0.99 0 inf 1"; sed -n '3,$p' unit.xyz; } >infinite.xyz
  sfault_run evaluate infinite.xyz queries.xyz
  expect_error "infinite.xyz:3: " || return
}

case_surface_ray_lengths() {
  sfault_sphere sphere.xyz 800 1
  printf '0 0 3 0 0 -1\n0 0 0 1 0 0\n2 2 0 0 1 0\n0.1 0.2 -3 0 0 1\n' >unit_rays.txt
  sfault_run intersect sphere.xyz unit_rays.txt
  expect_rc 0 || return
  cp out unit.txt
  awk 'NR == 1 && !($3 > 0.99 && $3 < 1.01) { exit 1 } NR == 3 && $1 != "nan" { exit 1 }' unit.txt || { fail "unit rays"; return; }
  local scale
  for scale in 1e308 1e-320 4.9e-324; do
    printf '0 0 3 0 0 -%s\n0 0 0 %s 0 0\n2 2 0 0 %s 0\n0.1 0.2 -3 0 0 %s\n' "$scale" "$scale" "$scale" "$scale" >rays.txt
    sfault_run intersect sphere.xyz rays.txt
    expect_rc 0 || return
    cmp -s out unit.txt || { fail "rays of length $scale hit elsewhere: $(tr '\n' ' ' <out) (rays: $(tr '\n' ',' <rays.txt))"; return; }
  done
  printf '0 0 3 1e308 1e308 -1e308\n' >diagonal.txt
  sfault_run intersect sphere.xyz diagonal.txt
  expect_rc 0 || return
  awk '{ d = sqrt($1 * $1 + $2 * $2 + $3 * $3); if(d < 0.99 || d > 1.01) exit 1 }' out || { fail "the diagonal ray misses"; return; }
  printf '0 0 3 0 0 -1\n\n0 0 3 0 0 0\n' >zero_ray.txt
  sfault_run intersect sphere.xyz zero_ray.txt
  expect_error "zero_ray.txt:3: " "the ray's direction is zero"
}

# ---------------------------------------------------------------------------------------------
# How each projection ended

case_surface_project_status() {
  # A query near the sphere converges; the centre and a point far outside are outside the domain
  # (more than 5 local spacings from the cloud): nan nan nan, and with --status the word says why.
  sfault_sphere sphere.xyz 3000
  printf '1.03 0 0\n0 0 0\n0 4 0\n0 0.98 0.1\n' >queries.xyz
  sfault_run project --no-boundary --status sphere.xyz queries.xyz
  expect_rc 0 || return
  awk 'NR == 1 && !($4 == "converged" && $1 > 0.99 && $1 < 1.01) { exit 1 }
       (NR == 2 || NR == 3) && $0 != "nan nan nan outside-domain" { exit 1 }
       NR == 4 && $4 != "converged" { exit 1 } END { if(NR != 4) exit 1 }' out ||
    { fail "unexpected projections: $(tr '\n' ',' <out)"; return; }
  # Without --status the same points, three numbers per line.
  sfault_run project --no-boundary sphere.xyz queries.xyz
  expect_rc 0 || return
  awk 'NF != 3 { exit 1 } (NR == 2 || NR == 3) && $0 != "nan nan nan" { exit 1 }' out ||
    fail "unexpected output without --status: $(tr '\n' ',' <out)"
}
