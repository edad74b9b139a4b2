# Cases of run_cli_tests.sh: the PLY and OFF reader (tools/mesh_file_reader.h). A file whose body
# does not hold what its header announces, or whose header is malformed, is an error naming the
# line, for graph and surface commands alike; no vertex is ever dropped or renumbered. The graphs
# are compared with those of the same points as text.

# The square with its centre (make_square_centre) in the plane z = -3: rng gives SQUARE_SPOKES,
# gabriel SQUARE_ALL, and any vertex dropped or misread changes the indices of the edges.
MESH_SQUARE='0 0 -3\n1 0 -3\n1 1 -3\n0 1 -3\n0.5 0.5 -3\n'

# ply_header FORMAT COUNT: a PLY header of COUNT vertices with float x, y, z, LF line ends.
ply_header() {
  printf 'ply\nformat %s 1.0\nelement vertex %s\nproperty float x\nproperty float y\nproperty float z\nend_header\n' "$1" "$2"
}

# expect_square_rng FILE: rng and gabriel of FILE are those of the square with its centre, and
# its vertices are read in order with their coordinates.
expect_square_rng() {
  run rng "$1"
  expect_rc 0 && expect_out "$SQUARE_SPOKES" && expect_empty_stderr || { fail "rng of $1"; return 1; }
  run gabriel "$1"
  expect_rc 0 && expect_out "$SQUARE_ALL" || { fail "gabriel of $1"; return 1; }
  run rng --format ply "$1"
  expect_rc 0 || return 1
  [ "$(sed -n '/^end_header$/,$p' out | sed -n 2,6p | tr '\n' ',')" = "0 0 -3,1 0 -3,1 1 -3,0 1 -3,0.5 0.5 -3," ] ||
    { fail "vertex coordinates of $1"; return 1; }
}

# ---------------------------------------------------------------------------------------------
# OFF

case_mesh_off_square() {
  # Counts on their own line or on the keyword's, comments, blank lines and faces.
  printf "OFF\n5 0 0\n$MESH_SQUARE" >square.off
  expect_square_rng square.off || return
  printf "# a comment\n\nOFF 5 2 0 # counts on the keyword line\n$MESH_SQUARE\n3 0 1 4\n4 0 1 2 3 255 0 0\n# end\n" >faces.off
  expect_square_rng faces.off
}

case_mesh_off_count_too_large() {
  # The header announces more vertices than the body holds: before, the missing ones were ignored.
  printf "OFF\n6 0 0\n$MESH_SQUARE" >six.off
  run rng six.off
  expect_error "proximity_graph: six.off: " "after 5 of the 6 vertices that the header (line 2) announces" || return
  # With faces, the first face line is read as the missing vertex: the error names its line.
  printf "OFF\n6 1 0\n$MESH_SQUARE""3 0 1 4\n" >six_faces.off
  run gabriel six_faces.off
  expect_error "six_faces.off:8: " "vertex 6 of 6"
}

case_mesh_off_count_too_small() {
  # The header announces fewer vertices than the body holds: before, the extra ones were dropped.
  printf "OFF\n4 0 0\n$MESH_SQUARE" >four.off
  run rng four.off
  expect_error "four.off:7: " "announces 4 vertices and 0 faces, but line 7 holds more data" || return
  printf "OFF\n4 1 0\n$MESH_SQUARE""3 0 1 3\n" >four_faces.off
  run rng four_faces.off
  expect_error "four_faces.off:7: " "face 1 of 1"
}

case_mesh_off_corrupt_vertex() {
  # A corrupt vertex line is an error on its line: before, it was dropped and the vertices after
  # it renumbered.
  printf 'OFF\n5 0 0\n0 0 -3\n1 0 -3\nabc 1 0\n0 1 -3\n0.5 0.5 -3\n' >word.off
  run rng word.off
  expect_error "word.off:5: " "vertex 3 of 5: coordinate 'abc' is not a number" || return
  printf 'OFF\n5 0 0\n# comment\n0 0 -3\n1 0 -3\n1 1 -3\nnan nan nan\n0.5 0.5 -3\n' >nan.off
  run rng nan.off
  expect_error "nan.off:7: " "vertex 4 of 5: coordinate 'nan' is not a finite number" || return
  printf 'OFF\n5 0 0\n0 0 -3\n1 0 -3\n1 1 -3\n0 1 -3\n0.5 0.5\n' >short.off
  run rng short.off
  expect_error "short.off:7: " "vertex 5 of 5 (header on line 2): 2 numbers, expected 3" || return
  printf 'OFF\n5 0 0\n0 0 -3\n1 0 -3 inf\n1 1 -3\n0 1 -3\n0.5 0.5 -3\n' >long.off
  run rng long.off
  expect_error "long.off:4: " "4 numbers, expected 3"
}

case_mesh_off_variants() {
  # NOFF: a normal after x y z; COFF: a colour of 3 or 4 numbers; CNOFF both; nOFF: a dimension.
  # Read as coordinates, the extra numbers would change the graph.
  printf 'NOFF\n5 0 0\n0 0 -3 0 0 1\n1 0 -3 0 0 1\n1 1 -3 0 0 1\n0 1 -3 0 0 1\n0.5 0.5 -3 0 0 1\n' >square_n.off
  expect_square_rng square_n.off || return
  printf 'COFF\n5 0 0\n0 0 -3 255 0 0\n1 0 -3 0 255 0 128\n1 1 -3 0 0 255\n0 1 -3 1 1 1 1\n0.5 0.5 -3 9 9 9\n' >square_c.off
  expect_square_rng square_c.off || return
  printf 'CNOFF 5 0 0\n0 0 -3 0 0 1 9 9 9\n1 0 -3 0 0 1 9 9 9 9\n1 1 -3 0 0 1 9 9 9\n0 1 -3 0 0 1 9 9 9\n0.5 0.5 -3 0 0 1 9 9 9\n' >square_cn.off
  expect_square_rng square_cn.off || return
  printf "nOFF\n3\n5 0 0\n$MESH_SQUARE" >square_dim.off
  expect_square_rng square_dim.off || return
  # A vertex without the normal NOFF announces, one with a fifth colour number, another dimension.
  printf 'NOFF\n2 0 0\n0 0 0 0 0 1\n1 0 0\n' >bad_n.off
  run rng bad_n.off
  expect_error "bad_n.off:4: " "3 numbers, expected 6" || return
  printf 'COFF\n2 0 0\n0 0 0 1 1 1\n1 0 0 1 1 1 1 1\n' >bad_c.off
  run rng bad_c.off
  expect_error "bad_c.off:4: " "8 numbers, expected 6 or 7" || return
  printf 'nOFF\n2\n2 0 0\n0 0\n1 0\n' >bad_dim.off
  run rng bad_dim.off
  expect_error "bad_dim.off:2: " "dimension 2" || return
  printf 'OFFX\n2 0 0\n0 0 0\n1 0 0\n' >bad_keyword.off
  run rng bad_keyword.off
  expect_error "proximity_graph: bad_keyword.off: " "not an OFF file"
}

case_mesh_off_bad_faces() {
  # Faces are checked, not read as vertices: an index out of range, a short face, a bad count.
  printf "OFF\n5 1 0\n$MESH_SQUARE""3 0 1 5\n" >range.off
  run rng range.off
  expect_error "range.off:8: " "vertex index 5 is out of range" || return
  printf "OFF\n5 1 0\n$MESH_SQUARE""4 0 1 2\n" >short_face.off
  run rng short_face.off
  expect_error "short_face.off:8: " "announces 4 vertices, but the line holds 3 more numbers" || return
  printf "OFF\n5 2 0\n$MESH_SQUARE""3 0 1 2\n" >missing_face.off
  run rng missing_face.off
  expect_error "proximity_graph: missing_face.off: " "after 1 of the 2 faces"
}

# ---------------------------------------------------------------------------------------------
# ASCII PLY

case_mesh_ply_ascii_square() {
  # comment and obj_info lines, blank lines; faces and edges after the vertices and an element
  # before them are checked and skipped.
  { printf 'ply\nformat ascii 1.0\ncomment made by hand\nobj_info nothing\n\nelement material 1\nproperty uchar red\n'
    printf 'element vertex 5\nproperty float x\nproperty float y\nproperty float z\n'
    printf 'element face 2\nproperty list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n'
    printf 'end_header\n7\n'"$MESH_SQUARE"'3 0 1 4\n4 0 1 2 3\n0 4\n'; } >square.ply
  expect_square_rng square.ply || return
  # Properties in another order, other properties among them and a list in the vertex element:
  # the coordinates are found by their names.
  { printf 'ply\nformat ascii 1.0\nelement vertex 5\nproperty uchar flags\nproperty float z\nproperty list uchar int ids\n'
    printf 'property double y\nproperty float nx\nproperty double x\nend_header\n'
    printf '1 -3 0 0 0.25 0\n2 -3 2 10 11 0 0.25 1\n3 -3 1 7 1 0.25 1\n4 -3 3 1 2 3 1 nan 0\n5 -3 0 0.5 0.25 0.5\n'; } >reordered.ply
  expect_square_rng reordered.ply || return
  # Values are read by their types: an int coordinate is an integer.
  { printf 'ply\nformat ascii 1.0\nelement vertex 2\nproperty int x\nproperty int y\nproperty int z\nend_header\n'
    printf '0 0 0\n0.5 1 1\n'; } >int.ply
  run rng int.ply
  expect_error "int.ply:9: " "vertex 2 of 2: '0.5' (property x, int) is not an integer"
}

case_mesh_ply_count_too_large() {
  { ply_header ascii 6; printf "$MESH_SQUARE"; } >six.ply
  run rng six.ply
  expect_error "proximity_graph: six.ply: " "after 5 of the 6 vertices that the header (line 3) announces" || return
  # With faces, the first face line is read as the missing vertex: the error names its line.
  { printf 'ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n'
    printf 'element face 1\nproperty list uchar int vertex_indices\nend_header\n'"$MESH_SQUARE"'3 0 1 4\n'; } >six_faces.ply
  run gabriel six_faces.ply
  expect_error "six_faces.ply:15: " "vertex 6 of 6: 1 value more than the properties of element 'vertex' (line 3)"
}

case_mesh_ply_count_too_small() {
  { ply_header ascii 4; printf "$MESH_SQUARE"; } >four.ply
  run rng four.ply
  expect_error "four.ply:12: " "more data than the header announces (element vertex 4 on line 3)" || return
  { printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n'
    printf 'element face 1\nproperty list uchar int vertex_indices\nend_header\n'"$MESH_SQUARE"'3 0 1 3\n'; } >four_faces.ply
  run rng four_faces.ply
  expect_error "four_faces.ply:14: " "face 1 of 1: the length of list 'vertex_indices', '0.5'"
}

case_mesh_ply_corrupt_vertex() {
  # A corrupt vertex line is an error on its line: before, it was dropped and the vertices after
  # it renumbered.
  { ply_header ascii 5; printf '0 0 -3\n1 0 -3\nabc 1 0\n0 1 -3\n0.5 0.5 -3\n'; } >word.ply
  run rng word.ply
  expect_error "word.ply:10: " "vertex 3 of 5: coordinate 'abc' (property x, float) is not a number" || return
  { ply_header ascii 5; printf '0 0 -3\n1 0 -3\n1 1 -3\nnan nan nan\n0.5 0.5 -3\n'; } >nan.ply
  run rng nan.ply
  expect_error "nan.ply:11: " "vertex 4 of 5: coordinate 'nan' (property x, float) is not a finite number" || return
  { ply_header ascii 5; printf '0 0 -3\n1 0 -3\n1 1 -3\n0 1 -3\n0.5 0.5\n'; } >short.ply
  run rng short.ply
  expect_error "short.ply:12: " "vertex 5 of 5: the line ends before property 'z'" || return
  { ply_header ascii 5; printf '0 0 -3\n1 0 -3 7\n1 1 -3\n0 1 -3\n0.5 0.5 -3\n'; } >long.ply
  run rng long.ply
  expect_error "long.ply:9: " "vertex 2 of 5: 1 value more than the properties"
}

# check_bad_header FILE LINE SUBSTRING: FILE is refused at LINE by a graph command and by a
# surface command, as the cloud and as the queries. CGAL's reader crashed on some of these.
check_bad_header() {
  run gabriel "$1"
  expect_error "$1:$2: " "$3" || return 1
  run evaluate "$1" mesh_queries.xyz
  expect_error "$1:$2: " "$3" || return 1
  run project mesh_cloud.xyz "$1"
  expect_error "$1:$2: " "$3" || return 1
}

case_mesh_ply_bad_header() {
  printf '0 0 0\n' >mesh_queries.xyz
  printf '0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n' >mesh_cloud.xyz
  local v='element vertex 1\nproperty float x\nproperty float y\nproperty float z\n'
  printf 'ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nproperty float y\nproperty float z\nend_header\n0 0 0\n' >prop_first.ply
  check_bad_header prop_first.ply 3 "a property line before any element line" || return
  printf 'ply\nformat ascii 1.0\nelemnt vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n' >misspelt.ply
  check_bad_header misspelt.ply 3 "unknown PLY header keyword 'elemnt'" || return
  printf 'ply\nformat ascii 1.0\nelement vertex\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n' >no_count.ply
  check_bad_header no_count.ply 3 "an element line is 'element NAME COUNT'" || return
  printf 'ply\nformat ascii 1.0\nelement vertex five\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n' >bad_count.ply
  check_bad_header bad_count.ply 3 "'five', is not a non-negative integer" || return
  printf "ply\nformat ascii 1.0\n$v" >no_end.ply
  check_bad_header no_end.ply 6 "no end_header line" || return
  printf "ply\nformat ascii 1.0\n$v""0 0 0\n" >no_end_body.ply
  check_bad_header no_end_body.ply 7 "unknown PLY header keyword '0'" || return
  printf "ply\nformat binary_middle_endian 1.0\n$v""end_header\n0 0 0\n" >format.ply
  check_bad_header format.ply 2 "unknown PLY format 'binary_middle_endian'" || return
  printf "ply\nformat ascii 2.0\n$v""end_header\n0 0 0\n" >version.ply
  check_bad_header version.ply 2 "unsupported PLY version '2.0'" || return
  printf "ply\n$v""end_header\n0 0 0\n" >no_format.ply
  check_bad_header no_format.ply 2 "'element' before the format line" || return
  printf 'ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n' >no_z.ply
  check_bad_header no_z.ply 3 "the vertex element has no property 'z'" || return
  printf 'ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty real y\nproperty float z\nend_header\n0 0 0\n' >type.ply
  check_bad_header type.ply 5 "unknown PLY type 'real'" || return
  printf 'ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty list uchar float y\nproperty float z\nend_header\n0 1 0 0\n' >list_y.ply
  check_bad_header list_y.ply 5 "vertex property 'y' is a list" || return
  printf 'ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n3 0 1 2\n' >no_vertex.ply
  check_bad_header no_vertex.ply 5 "the header declares no vertex element" || return
  printf "ply\nformat ascii 1.0\n$v$v""end_header\n0 0 0\n0 0 0\n" >twice.ply
  check_bad_header twice.ply 7 "element 'vertex' is declared twice (first on line 3)" || return
  # Not a PLY file at all: an error about the file.
  printf 'not a mesh\n' >broken.ply
  run evaluate broken.ply mesh_queries.xyz
  expect_error "proximity_graph: broken.ply: " "not a PLY file"
}

# ---------------------------------------------------------------------------------------------
# Binary PLY

# write_binary_square FILE ORDER [EXTRA]: the square with its centre as a binary PLY file in byte
# order ORDER ('<' little endian, '>' big endian): an element before the vertices, vertices of
# mixed types (float x, a list, double y, int z) among other properties, faces, edges, an empty
# element without properties; EXTRA bytes appended.
write_binary_square() {
  "$PYTHON" - "$1" "$2" "${3:-}" <<'PYEOF'
import struct, sys
path, o, extra = sys.argv[1], sys.argv[2], sys.argv[3]
fmt = "binary_little_endian" if o == "<" else "binary_big_endian"
header = ("ply\nformat %s 1.0\ncomment binary test\nobj_info none\n"
          "element material 2\nproperty uchar red\nproperty float shininess\n"
          "element vertex 5\nproperty float x\nproperty uchar flags\nproperty list uchar int neighbours\n"
          "property double y\nproperty int z\n"
          "element face 2\nproperty list uchar int vertex_indices\n"
          "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
          "element empty 0\n"
          "end_header\n" % fmt).encode()
body = struct.pack(o + "Bf", 10, 0.5) + struct.pack(o + "Bf", 13, 2.0)
square = [(0, 0, -3), (1, 0, -3), (1, 1, -3), (0, 1, -3), (0.5, 0.5, -3)]
for i, (x, y, z) in enumerate(square):
    neighbours = list(range(i))   # lists of 0 to 4 items
    body += struct.pack(o + "fBB", x, 10 + i, len(neighbours))
    body += struct.pack(o + "%di" % len(neighbours), *neighbours)
    body += struct.pack(o + "di", y, z)
body += struct.pack(o + "B3i", 3, 0, 1, 4) + struct.pack(o + "B4i", 4, 0, 1, 2, 3)
body += struct.pack(o + "2i", 0, 4)
open(path, "wb").write(header + body + extra.encode())
PYEOF
}

case_mesh_ply_binary() {
  find_python || { echo "note: no Python, binary PLY files not written" >&2; return 0; }
  # Both byte orders give the graph and the coordinates of the ASCII file.
  write_binary_square little.ply '<' && write_binary_square big.ply '>' || { fail "writing binary PLY"; return; }
  expect_square_rng little.ply || return
  expect_square_rng big.ply || return
  { ply_header ascii 5; printf "$MESH_SQUARE"; } >ascii.ply
  run gabriel --format ply ascii.ply
  cp out ascii_out.ply
  local f
  for f in little.ply big.ply; do
    run gabriel --format ply "$f"
    cmp -s out ascii_out.ply || { fail "gabriel --format ply of $f differs from that of ascii.ply"; return; }
  done
}

case_mesh_ply_binary_truncated() {
  find_python || { echo "note: no Python, binary PLY files not written" >&2; return 0; }
  write_binary_square whole.ply '<' || { fail "writing binary PLY"; return; }
  local size header
  size=$(wc -c <whole.ply)
  header=$(grep -abo 'end_header' whole.ply | cut -d: -f1)
  header=$((header + 11))
  # Cut in the vertices (10 bytes of materials, 18 of vertex 1, 3 into vertex 2), in the last
  # face, in the last edge, after the header; then a byte too many.
  head -c $((header + 10 + 18 + 3)) whole.ply >cut_vertex.ply
  run rng cut_vertex.ply
  expect_error "proximity_graph: cut_vertex.ply: " "in vertex 2 (counting from 1) of the 5 that the header (line 8) announces" || return
  head -c $((size - 8 - 10)) whole.ply >cut_face.ply
  run rng cut_face.ply
  expect_error "proximity_graph: cut_face.ply: " "in face 2 (counting from 1) of the 2" || return
  head -c $((size - 1)) whole.ply >cut_edge.ply
  run rng cut_edge.ply
  expect_error "proximity_graph: cut_edge.ply: " "in edge 1 (counting from 1) of the 1" || return
  head -c "$header" whole.ply >no_body.ply
  run evaluate no_body.ply whole.ply
  expect_error "proximity_graph: no_body.ply: " "in material 1 (counting from 1)" || return
  write_binary_square longer.ply '<' x || { fail "writing binary PLY"; return; }
  run rng longer.ply
  expect_error "proximity_graph: longer.ply: " "1 byte after the data the header announces" || return
  # A non-finite binary coordinate is refused too.
  printf 'ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n\177\300\0\0\0\0\0\0\0\0\0\0' >nan.ply
  run rng nan.ply
  expect_error "proximity_graph: nan.ply: " "vertex 1 (counting from 1) has a coordinate that is not a finite number (property x)"
}

case_mesh_ply_binary_empty_element() {
  # An element of no records and no properties: its record size is 0 (this crashed with SIGFPE).
  printf 'ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty uchar x\nproperty uchar y\nproperty uchar z\nelement face 0\nend_header\n\001\002\003\004\005\006' >empty_face.ply
  run rng --format ply empty_face.ply
  expect_rc 0 || return
  [ "$(sed -n '/^end_header$/,$p' out | tail -n +2 | tr '\n' ',')" = "1 2 3,4 5 6,0 1," ] || fail "vertices of empty_face.ply"
}

# ---------------------------------------------------------------------------------------------
# Line ends, byte order marks, directories

case_mesh_line_ends() {
  # CR alone and CRLF end lines of OFF and ASCII PLY files; the line numbers of errors count them.
  printf "OFF\n5 0 0\n$MESH_SQUARE" >lf.off
  { ply_header ascii 5; printf "$MESH_SQUARE"; } >lf.ply
  local f
  for f in lf.off lf.ply; do
    tr '\n' '\r' <"$f" >"cr_${f#lf.}.${f#*.}"
    awk '{ printf "%s\r\n", $0 }' "$f" >"crlf_${f#lf.}.${f#*.}"
  done
  for f in cr_off.off crlf_off.off cr_ply.ply crlf_ply.ply; do
    expect_square_rng "$f" || return
  done
  printf 'OFF\r5 0 0\r0 0 -3\r1 0 -3\r1 1 -3\rabc 1 0\r0.5 0.5 -3\r' >cr_bad.off
  run rng cr_bad.off
  expect_error "cr_bad.off:6: " "'abc'" || return
  printf 'ply\r\nformat ascii 1.0\r\nelement vertex 2\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\nend_header\r\n0 0 0\r\n1 0\r\n' >crlf_bad.ply
  run rng crlf_bad.ply
  expect_error "crlf_bad.ply:9: " "vertex 2 of 2: the line ends before property 'z'" || return
  printf 'ply\rformat ascii 1.0\relement vertex 2\rproperty float x\rproperty float y\rproperty float z\rend_header\r0 0 0\r1 1 1\r2 2 2\r' >cr_long.ply
  run rng cr_long.ply
  expect_error "cr_long.ply:10: " "more data than the header announces" || return
  printf 'ply\rformat ascii 1.0\rproperty float x\relement vertex 1\rend_header\r0 0 0\r' >cr_header.ply
  run rng cr_header.ply
  expect_error "cr_header.ply:3: " "a property line before any element line" || return
  # A UTF-8 byte order mark before the keyword.
  { printf '\357\273\277'; cat lf.ply; } >bom.ply
  expect_square_rng bom.ply
}

case_mesh_binary_line_ends() {
  # The header of a binary PLY file ends with LF, CRLF or CR alone. The vertices (10, 0, 0),
  # (11, 0, 0) start with byte 10, an LF, which is data, not the end of the header's last line.
  local h='ply@format binary_little_endian 1.0@element vertex 2@property uchar x@property uchar y@property uchar z@end_header@'
  local body='\n\000\000\v\000\000' e
  for e in lf crlf cr; do
    case $e in
      lf) printf "$(printf '%s' "$h" | sed 's/@/\\n/g')$body" >"bin_$e.ply" ;;
      crlf) printf "$(printf '%s' "$h" | sed 's/@/\\r\\n/g')$body" >"bin_$e.ply" ;;
      cr) printf "$(printf '%s' "$h" | sed 's/@/\\r/g')$body" >"bin_$e.ply" ;;
    esac
    run rng --format ply "bin_$e.ply"
    expect_rc 0 || { fail "line ends $e"; return; }
    [ "$(sed -n '/^end_header$/,$p' out | tail -n +2 | tr '\n' ',')" = "10 0 0,11 0 0,0 1," ] ||
      { fail "vertices of bin_$e.ply"; return; }
  done
  # After an LF header, a CR is data too: the vertex (13, 0, 0).
  printf "$(printf '%s' "$h" | sed 's/@/\\n/g')"'\r\000\000\v\000\000' >bin_lf_cr.ply
  run rng --format ply bin_lf_cr.ply
  expect_rc 0 || return
  [ "$(sed -n '/^end_header$/,$p' out | tail -n +2 | tr '\n' ',')" = "13 0 0,11 0 0,0 1," ] || fail "vertices of bin_lf_cr.ply"
}

case_mesh_directory() {
  # A directory named like a mesh file: a clear error, not "no points in the input".
  mkdir x.off x.ply
  printf '0 0 0\n' >query.xyz
  local f
  for f in x.off x.ply; do
    run gabriel "$f"
    expect_error "proximity_graph: " "cannot read '$f': Is a directory" || return
    run evaluate "$f" query.xyz
    expect_error "proximity_graph: " "cannot read '$f': Is a directory" || return
  done
}

# ---------------------------------------------------------------------------------------------
# Surface commands

case_mesh_surface_input() {
  # evaluate reads a PLY (ASCII or binary) or OFF cloud and a PLY query file as the same points
  # as text: the same values.
  make_sphere_cloud
  printf '0 0 0.9\n0 0 1.1\n0.5 0.5 0\n3 0 0\n' >queries.xyz
  run evaluate sphere.xyz queries.xyz
  expect_rc 0 || return
  cp out expected
  { printf 'OFF\n800 0 0\n'; cat sphere.xyz; } >sphere.off
  { printf 'ply\nformat ascii 1.0\nelement vertex 800\nproperty double x\nproperty double y\nproperty double z\nend_header\n'
    cat sphere.xyz; } >sphere.ply
  { printf 'ply\r\nformat ascii 1.0\r\nelement vertex 4\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\nend_header\r\n'
    awk '{ printf "%s\r\n", $0 }' queries.xyz; } >queries.ply
  local f
  for f in sphere.off sphere.ply; do
    run evaluate "$f" queries.ply
    expect_rc 0 || return
    cmp -s out expected || { fail "evaluate $f queries.ply differs from evaluate sphere.xyz queries.xyz"; return; }
  done
  if find_python; then
    "$PYTHON" - <<'PYEOF' || { fail "writing sphere_be.ply"; return; }
import struct
pts = [tuple(float(t) for t in line.split()) for line in open("sphere.xyz")]
head = ("ply\nformat binary_big_endian 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
        "property double z\nend_header\n" % len(pts)).encode()
open("sphere_be.ply", "wb").write(head + b"".join(struct.pack(">3d", *p) for p in pts))
PYEOF
    run evaluate sphere_be.ply queries.xyz
    expect_rc 0 || return
    cmp -s out expected || { fail "evaluate sphere_be.ply differs from evaluate sphere.xyz"; return; }
  fi
  # A corrupt vertex of the cloud or of the queries: an error on its line.
  sed '103s/.*/0.1 oops 0.2/' sphere.off >corrupt.off
  run evaluate corrupt.off queries.xyz
  expect_error "corrupt.off:103: " "vertex 101 of 800: coordinate 'oops' is not a number" || return
  { ply_header ascii 2; printf '0 0 0.9\nnan 0 0\n'; } >bad_queries.ply
  run project sphere.xyz bad_queries.ply
  expect_error "bad_queries.ply:9: " "'nan'"
}
