# Cases of run_cli_tests.sh: intersect-clouds A B, the intersection of two point-cloud surfaces.
# The clouds: the Fibonacci sphere of make_sphere_cloud (800 points with outward normals) and the
# same moved by 1 along x; their surfaces meet in the circle x = 0.5 of radius sqrt(3) / 2.

# make_two_spheres: sphere.xyz and moved.xyz (sphere.xyz shifted by 1 along x).
make_two_spheres() {
  make_sphere_cloud 1
  awk '{ printf "%.12f %s %s %s %s %s\n", $1 + 1, $2, $3, $4, $5, $6 }' sphere.xyz >moved.xyz
}

# expect_on_circle: every line of out starts with x y z within 0.15 of that circle (about one
# spacing of the cloud: the approximate points are cloud points), and there are at least $1 lines.
expect_on_circle() {
  [ "$(wc -l <out)" -ge "$1" ] || { fail "expected at least $1 points, got $(wc -l <out)"; return 1; }
  awk '{ r = sqrt($2 * $2 + $3 * $3) - sqrt(0.75); d = sqrt(($1 - 0.5) * ($1 - 0.5) + r * r); if(d > 0.15) bad = 1 }
       END { exit bad }' out || fail "a point is not on the circle"
}

case_intersect_clouds_points() {
  make_two_spheres
  run intersect-clouds -q sphere.xyz moved.xyz
  expect_rc 0 || return
  expect_empty_stderr || return
  expect_on_circle 10 || return
  awk 'NF != 6 || $4 != "approximate" { exit 1 }' out || fail "expected x y z approximate f_a f_b per line" || return
  # B placed by a pose instead of moved: the same circle
  run intersect-clouds -q --pose "2 0 0 0 1 0 0" sphere.xyz sphere.xyz
  expect_rc 0 || return
  expect_on_circle 10 || return
  # the same seed, the same bytes; another seed, other samples
  run intersect-clouds -q --seed 3 sphere.xyz moved.xyz
  mv out seed_3
  run intersect-clouds -q --seed 3 sphere.xyz moved.xyz
  cmp -s out seed_3 || fail "two runs with one seed differ" || return
  run intersect-clouds -q --seed 4 sphere.xyz moved.xyz
  ! cmp -s out seed_3 || fail "seeds 3 and 4 gave the same points"
}

case_intersect_clouds_precise() {
  make_two_spheres
  run intersect-clouds -q --precision 0.005 --refine newton sphere.xyz moved.xyz
  expect_rc 0 || return
  expect_on_circle 10 || return
  awk '$4 != "precise" || $5 > 0.005 || $5 < -0.005 || $6 > 0.005 || $6 < -0.005 { exit 1 }' out ||
    fail "expected precise points with |f_a|, |f_b| <= 0.005" || return
  run intersect-clouds -q --precision 0.05 --refine covering sphere.xyz moved.xyz
  expect_rc 0 || return
  awk '$4 != "precise" || $5 > 0.05 || $5 < -0.05 { exit 1 }' out || fail "covering: expected precise points" || return
  # a precision the sampling cannot reach within the evaluations allowed: an error, no output
  run intersect-clouds -q --precision 0.00001 sphere.xyz moved.xyz
  expect_error "proximity_graph: refining an intersection point" "s = " || return
}

case_intersect_clouds_test() {
  make_two_spheres
  run intersect-clouds -q --test sphere.xyz moved.xyz
  expect_rc 0 || return
  expect_out 'intersect\n' || return
  run intersect-clouds -q --test --pose "1 0 0 0 3 0 0" sphere.xyz sphere.xyz
  expect_rc 1 || return
  expect_out 'disjoint\n' || return
  # three poses, one line each; the surfaces are built once
  printf '1 0 0 0 1 0 0\n# a comment\n1 0 0 0 3 0 0\n0.7 0 0.7 0 0 1 0\n' >poses.txt
  run intersect-clouds -q --test --poses poses.txt sphere.xyz sphere.xyz
  expect_rc 0 || return
  expect_out '0 intersect\n1 disjoint\n2 intersect\n' || return
  run intersect-clouds -q --poses poses.txt sphere.xyz sphere.xyz
  expect_rc 0 || return
  awk '$1 == 1 { exit 1 } $1 != 0 && $1 != 2 { exit 1 }' out || fail "expected points of poses 0 and 2 only" || return
  grep -q '^0 ' out && grep -q '^2 ' out || fail "expected points of poses 0 and 2"
}

case_intersect_clouds_formats() {
  make_two_spheres
  run intersect-clouds -q --format brackets sphere.xyz moved.xyz
  expect_rc 0 || return
  # i j f(i) f(j): indices of sphere.xyz, on either side of B
  awk 'NF != 4 || $1 !~ /^[0-9]+$/ || $2 !~ /^[0-9]+$/ || $1 >= 800 || $2 >= 800 || $3 * $4 > 0 { exit 1 }' out ||
    fail "expected i j f(i) f(j) with opposite signs" || return
  run intersect-clouds -q --format polylines sphere.xyz moved.xyz
  expect_rc 0 || return
  awk 'NF != 1 + 3 * $1 || $1 < 1 { exit 1 }' out || fail "expected CGAL polylines: n x1 y1 z1 ... per line" || return
  run intersect-clouds -q --format json --stats sphere.xyz moved.xyz
  expect_rc 0 || return
  grep -q '^{"status": "intersecting", "points": \[{"x": ' out || fail "unexpected json" || return
  if find_python; then
    "$PYTHON" -c 'import json, sys; d = json.load(open("out")); assert d["status"] == "intersecting" and len(d["points"]) > 5' ||
      fail "the json does not parse" || return
  fi
  grep -q '^status=intersecting samples=[0-9]* a=29.1' err && grep -q 'time_query_s=' err || fail "expected the statistics on stderr"
}

case_intersect_clouds_methods() {
  make_two_spheres
  run intersect-clouds -q --method brute-force sphere.xyz moved.xyz
  expect_rc 0 || return
  expect_on_circle 20 || return
  run intersect-clouds -q --paths precomputed --stats sphere.xyz moved.xyz
  expect_rc 0 || return
  expect_on_circle 10 || return
  grep -q 'table_misses=0 ' err && grep -q 'table_bytes=[1-9]' err || fail "expected the tables to serve every sample" || return
  run intersect-clouds -q --symmetric --format brackets sphere.xyz moved.xyz
  expect_rc 0 || return
  grep -q '^A ' out && grep -q '^B ' out || fail "expected brackets of both clouds" || return
  run intersect-clouds -q --no-virtual --all-brackets --samples 50 sphere.xyz moved.xyz
  expect_rc 0 || return
  expect_on_circle 5 || return
  same_for_thread_counts intersect-clouds -q --precision 0.01 --refine newton sphere.xyz moved.xyz
}

case_intersect_rays_alias() {
  make_sphere_cloud
  printf '0 0 0 1 0 0\n3 0 0 -1 0 0\n' >rays.txt
  run intersect -q sphere.xyz rays.txt
  expect_rc 0 || return
  mv out by_intersect
  run intersect-rays -q sphere.xyz rays.txt
  expect_rc 0 || return
  cmp -s out by_intersect || fail "intersect-rays differs from intersect"
}

case_intersect_clouds_bad_input() {
  make_two_spheres
  run intersect-clouds --samples 0 sphere.xyz moved.xyz
  expect_error "proximity_graph: " "--samples must be an integer >= 1" || return
  run intersect-clouds --probability 1 sphere.xyz moved.xyz
  expect_error "proximity_graph: " "--probability must lie strictly between 0 and 1" || return
  run intersect-clouds --precision -1 sphere.xyz moved.xyz
  expect_error "proximity_graph: " "--precision must be a non-negative number" || return
  run intersect-clouds --pose "1 0 0 0 1 0" sphere.xyz moved.xyz
  expect_error "proximity_graph: " "--pose needs seven numbers" || return
  run intersect-clouds --pose "0 0 0 0 1 0 0" sphere.xyz moved.xyz
  expect_error "proximity_graph: " "the quaternion is zero" || return
  run intersect-clouds --pose "1 0 0 0 nan 0 0" sphere.xyz moved.xyz
  expect_error "proximity_graph: " "'nan' is not a number" || return
  run intersect-clouds --refine bisection sphere.xyz moved.xyz
  expect_error "proximity_graph: " "--refine must be sampling, covering or newton" || return
  run intersect-clouds sphere.xyz
  expect_error "proximity_graph: " "two inputs" || return
  run intersect-clouds --test --precision 0.1 sphere.xyz moved.xyz
  expect_error "proximity_graph: " "--test" || return
  printf '1 0 0 0 1 0 0\n0 0 0 0 1 0 0\n' >poses.txt
  run intersect-clouds --poses poses.txt sphere.xyz moved.xyz
  expect_error "poses.txt:2: " "the quaternion is zero" || return
  printf '1 0 0 0 1 0 0\n1 0 0 0 1 0\n' >poses.txt
  run intersect-clouds --poses poses.txt sphere.xyz moved.xyz
  expect_error "poses.txt:2: " || return
  printf '0 0 0\n1 0 0\n' >tiny.xyz
  run intersect-clouds tiny.xyz moved.xyz
  expect_error "proximity_graph: " || return
  printf '0 0 0\n1 nan 0\n' >nan.xyz
  run intersect-clouds sphere.xyz nan.xyz
  expect_error "nan.xyz:2: " || return
}
