#!/usr/bin/env bash
# issue13.sh TETFRONT CASE: the repros of issue 13 (bad input and output faults), one case a
# ctest. Each case builds its inputs in a fresh folder, runs tetfront and checks the exit code,
# the message (file, line, element named) and that nothing is left in the output folder.
set -u
T=$1; case_name=$2
R=$(mktemp -d); trap 'chmod -R u+w "$R" 2>/dev/null; rm -rf "$R"' EXIT
cd "$R"

fail() { echo "FAIL: $*"; exit 1; }
# expect CODE PATTERN COMMAND...: runs COMMAND; its exit code must be CODE and its output match.
expect() {
  local code=$1 pattern=$2; shift 2
  local output status
  output=$("$@" 2>&1); status=$?
  echo "$ $*"; echo "$output"
  [[ $status -eq $code ]] || fail "exit code $status, expected $code"
  grep -qE -- "$pattern" <<<"$output" || fail "output does not match /$pattern/"
}
# nothing_in DIR: DIR is missing or holds no file at all (no output, no temporary).
nothing_in() {
  [[ ! -e $1 ]] && return 0
  local left; left=$(find "$1" -mindepth 1 | head -n 5)
  [[ -z $left ]] || fail "left in $1: $left"
}
sphere_deck() {  # sphere_deck FILE SPACING [more YAML lines]
  local file=$1 spacing=$2; shift 2
  printf 'tetfront: 1\ndomain:\n  shapes:\n    - {sphere: {center: [0,0,0], radius: 1}, tag: wall}\nsizing: {default: %s}\n' \
    "$spacing" > "$file"
  for line in "$@"; do printf '%s\n' "$line" >> "$file"; done
}
surface_deck() {  # surface_deck FILE SURFACE
  printf 'tetfront: 1\ndomain:\n  surfaces:\n    - {file: %s, tag: wall}\nsizing: {default: 0.1}\n' "$2" > "$1"
}
# A surface with no facets: run and validate refuse it, naming the file; nothing is written.
no_facets() {  # no_facets FILE
  surface_deck d.yaml "$1"
  expect 2 "$1.*(no facets|empty)" "$T" run d.yaml -o out
  nothing_in out
  expect 2 "$1.*(no facets|empty)" "$T" run d.yaml -o out --until order
  expect 2 "$1.*(no facets|empty)" "$T" validate d.yaml
}

# A closed tetrahedron as ASCII STL, its corners shifted by $2 in x.
tet_stl() {  # tet_stl FILE [DX]
  local dx=${2:-0}
  python3 - "$1" "$dx" <<'PY'
import sys
dx = float(sys.argv[2])
p = [(0 + dx, 0, 0), (1 + dx, 0, 0), (0 + dx, 1, 0), (0 + dx, 0, 1)]
faces = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
with open(sys.argv[1], 'w') as out:
    out.write('solid t\n')
    for f in faces:
        out.write(' facet normal 0 0 0\n  outer loop\n')
        for i in f:
            out.write('   vertex %r %r %r\n' % p[i])
        out.write('  endloop\n endfacet\n')
    out.write('endsolid t\n')
PY
}

case $case_name in
  # D1: surfaces with no facets (the crash was in the size stage).
  d1_empty_ascii_stl) printf 'solid x\nendsolid x\n' > empty.stl; no_facets empty.stl ;;
  d1_empty_binary_stl) { head -c 80 /dev/zero; printf '\0\0\0\0'; } > empty.stl; no_facets empty.stl ;;
  d1_empty_obj) : > empty.obj; no_facets empty.obj ;;
  d1_obj_vertices_only) printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' > points.obj; no_facets points.obj ;;
  d1_off_no_faces) printf 'OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n' > points.off; no_facets points.off ;;
  d1_ply_face_0)
    printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n' > points.ply
    no_facets points.ply ;;
  d1_stl_all_degenerate)
    printf 'solid d\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 0\n   vertex 1 0 0\n  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 1 1 1\n   vertex 1 1 1\n   vertex 1 1 1\n  endloop\n endfacet\nendsolid d\n' > flat.stl
    surface_deck d.yaml flat.stl
    expect 2 "flat.stl.*degenerate" "$T" run d.yaml -o out
    nothing_in out ;;

  # D2: the report must not overwrite a mesh output.
  d2_report_is_output)
    sphere_deck d.yaml 0.2 'output: [m.msh]' 'report: m.msh'
    expect 2 "d.yaml:7:[0-9]+: report 'm.msh' would overwrite the mesh output" "$T" run d.yaml -o out
    nothing_in out
    expect 2 "would overwrite" "$T" validate d.yaml ;;
  d2_report_is_default_output)
    sphere_deck d.yaml 0.2 'report: d.vtu'
    expect 2 "report 'd.vtu' would overwrite.*default outputs" "$T" run d.yaml -o out
    nothing_in out ;;
  d2_report_is_tetgen_face)
    sphere_deck d.yaml 0.2 'output: [a.node]' 'report: a.face'
    expect 2 "report 'a.face' would overwrite the mesh output 'a.face'" "$T" run d.yaml -o out
    nothing_in out ;;

  d2_report_absolute_is_output)
    sphere_deck d.yaml 0.2 'output: [m.msh]' "report: $R/out/m.msh"
    expect 2 "d.yaml:7:[0-9]+: .*out/m.msh' would be written twice" "$T" run d.yaml -o out
    nothing_in out
    expect 2 "would be written twice" "$T" validate d.yaml -o out ;;
  d6_output_folder_is_a_file)
    sphere_deck d.yaml 0.3; touch afile
    expect 2 "afile: the output folder is a file" "$T" run d.yaml -o afile
    expect 2 "is not a folder" "$T" run d.yaml -o afile/sub ;;

  # D5: an empty mesh is no valid mesh; an empty file is a read error.
  d5_zero_byte_mesh)
    : > e.mesh
    for cmd in check quality; do expect 2 "e.mesh: the file is empty" "$T" $cmd e.mesh; done
    expect 2 "e.mesh: the file is empty" "$T" convert e.mesh out.msh
    [[ ! -e out.msh ]] || fail "convert wrote out.msh" ;;
  d5_msh_no_elements)
    printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n0\n$EndNodes\n$Elements\n0\n$EndElements\n' > e.msh
    expect 6 "no tets" "$T" check e.msh
    expect 2 "no tets" "$T" quality e.msh
    expect 2 "no tets" "$T" convert e.msh out.vtu
    [[ ! -e out.vtu ]] || fail "convert wrote out.vtu" ;;
  d5_tetgen_no_tets)
    printf '0 3 0 0\n' > e.node; printf '0 4 0\n' > e.ele
    expect 6 "no tets" "$T" check e.ele ;;

  # D6: a failed run publishes nothing and keeps the last run's files.
  d6_missing_output_folder)
    sphere_deck d.yaml 0.3 'output: [a.msh, nodir/b.vtu]'
    expect 2 "d.yaml:6:[0-9]+: cannot write 'out/nodir/b.vtu': folder 'out/nodir' does not exist" "$T" run d.yaml -o out
    nothing_in out ;;
  d6_missing_report_folder)
    sphere_deck d.yaml 0.3 'output: [a.msh]' 'report: nodir/r.json'
    expect 2 "d.yaml:7:[0-9]+: cannot write .*folder 'out/nodir' does not exist" "$T" run d.yaml -o out
    nothing_in out ;;
  d6_previous_files_kept)
    sphere_deck d.yaml 0.3 'output: [a.msh, b.vtu]'
    expect 0 "wrote" "$T" run d.yaml -o out
    before=$(cd out && sha256sum a.msh b.vtu d.quality.json)
    # b.vtu cannot be written (a folder of that name); the run before meshing and a.msh stays.
    rm out/b.vtu; mkdir out/b.vtu
    sphere_deck d.yaml 0.25 'output: [a.msh, b.vtu]'
    expect 2 "b.vtu.*a folder of that name exists" "$T" run d.yaml -o out
    after=$(cd out && sha256sum a.msh d.quality.json)
    [[ "$(grep -v b.vtu <<<"$before")" == "$after" ]] || fail "a.msh or the report changed"
    [[ -z $(find out -name '.*tmp*') ]] || fail "temporary left" ;;
  d6_file_size_limit)
    # The second file hits the size limit (as a full disk would): nothing is published, the
    # previous run's files stay, no temporary is left (SIGXFSZ becomes a write error).
    sphere_deck d.yaml 0.3 'output: [a.mesh, b.msh]'
    expect 0 "wrote" "$T" run d.yaml -o out
    before=$(cd out && sha256sum a.mesh b.msh d.quality.json)
    small=$(stat -c %s out/a.mesh); large=$(stat -c %s out/b.msh)
    sphere_deck d.yaml 0.3 'output: [a.mesh, b.msh]' 'seed: 2'
    expect 2 "b.msh: cannot write.*(File too large|file too large)" \
      bash -c "ulimit -f $(( (small + large) / 2048 )); exec '$T' run d.yaml -o out"
    [[ "$before" == "$(cd out && sha256sum a.mesh b.msh d.quality.json)" ]] || fail "the previous files changed"
    [[ -z $(find out -name '.*tmp*') ]] || fail "temporary left" ;;

  # D7: SIGTERM / SIGINT while a file is written remove its temporary.
  d7_signal_removes_temporaries)
    sphere_deck d.yaml 0.03
    for sig in TERM INT; do
      rm -rf out
      "$T" -q run d.yaml -o out & pid=$!
      for _ in $(seq 1 3000); do
        [[ -n $(find out -name '.*tmp*' 2>/dev/null) ]] && break
        kill -0 $pid 2>/dev/null || break
        sleep 0.02
      done
      [[ -n $(find out -name '.*tmp*' 2>/dev/null) ]] || fail "no temporary file seen while writing"
      kill -$sig $pid; wait $pid; status=$?
      echo "SIG$sig: exit $status"
      [[ $status -gt 128 ]] || fail "exit $status after SIG$sig"
      [[ -z $(find out -name '.*tmp*') ]] || fail "temporary left after SIG$sig: $(ls -a out)"
    done ;;

  # D9: validate checks what run would refuse, before any meshing.
  d9_unknown_surface_format)
    touch surf.xyz; surface_deck d.yaml surf.xyz
    expect 2 "d.yaml:4:[0-9]+: unknown surface format '.xyz'" "$T" validate d.yaml
    expect 2 "d.yaml:4:[0-9]+: unknown surface format '.xyz'" "$T" run d.yaml -o out
    nothing_in out ;;
  d9_output_subfolder_missing)
    sphere_deck d.yaml 0.3 'output: [sub/a.msh]'
    expect 2 "d.yaml:6:[0-9]+: cannot write .*sub/a.msh': folder .*sub' does not exist" "$T" validate d.yaml -o out
    expect 2 "d.yaml:6:[0-9]+: cannot write .*sub/a.msh': folder .*sub' does not exist" "$T" run d.yaml -o out
    nothing_in out ;;
  d9_unwritable_folder)
    sphere_deck d.yaml 0.3
    # /proc/sys takes no new file, even for root (a chmod'ed folder would not stop root).
    expect 2 "no file can be created in folder '/proc/sys'" "$T" validate d.yaml -o /proc/sys
    expect 2 "no file can be created in folder '/proc/sys'" "$T" run d.yaml -o /proc/sys
    expect 2 "cannot create the output folder in '/proc/sys'" "$T" run d.yaml -o /proc/sys/new
    if [[ $(id -u) -ne 0 ]]; then
      mkdir locked; chmod a-w locked
      expect 2 "no file can be created in folder 'locked'.*(Permission denied)" "$T" run d.yaml -o locked
      nothing_in locked
    fi ;;
  d9_second_deck_checked_first)
    sphere_deck a.yaml 0.3
    sphere_deck b.yaml 0.3 'output: [sub/b.msh]'
    expect 2 "b.yaml:6:[0-9]+: cannot write .*sub/b.msh" "$T" run a.yaml b.yaml -o out
    nothing_in out ;;
  d9_long_name)
    name=$(printf 'x%.0s' $(seq 300))
    sphere_deck d.yaml 0.3 "output: [$name.msh]"
    expect 2 "d.yaml:6:[0-9]+: the output file name is 304 bytes long" "$T" validate d.yaml
    expect 2 "the output file name is 304 bytes long" "$T" run d.yaml -o out
    nothing_in out ;;

  # D10: clear messages.
  d10_deep_yaml)
    python3 -c "print('tetfront: 1\ndomain: ' + '[' * 600 + ']' * 600)" > d.yaml
    expect 2 "d.yaml:2:[0-9]+: the YAML nests more than 500 levels" "$T" validate d.yaml ;;
  d10_control_bytes_escaped)
    printf 'tetfront: 1\nna\001m\033e: 1\ndomain: {}\n' > d.yaml
    expect 2 "unknown key 'na.x01m.x1be'" "$T" validate d.yaml
    output=$("$T" validate d.yaml 2>&1)
    [[ $output != *$'\001'* && $output != *$'\033'* ]] || fail "raw control bytes in the message" ;;
  d10_binary_stl_named_solid)
    python3 - <<'PY'
import struct
pts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
faces = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
header = b'solid facet written by an exporter'.ljust(80, b' ')
body = b''.join(struct.pack('<3f', 0, 0, 0) + b''.join(struct.pack('<3f', *pts[i]) for i in f) + b'\0\0' for f in faces)
open('tet.stl', 'wb').write(header + struct.pack('<I', 4) + body)
open('short.stl', 'wb').write(header + struct.pack('<I', 5) + body)
PY
    surface_deck d.yaml tet.stl
    expect 0 "wrote" "$T" run d.yaml -o out
    surface_deck d.yaml short.stl
    expect 2 "short.stl: byte 80: binary STL declares 5 facets, which need 334 bytes, but the file has 284" \
      "$T" run d.yaml -o out2
    nothing_in out2 ;;
  d10_proc_sys_exists)
    sphere_deck d.yaml 0.3
    expect 2 "/proc/sys" "$T" run d.yaml -o /proc/sys
    output=$("$T" run d.yaml -o /proc/sys 2>&1)
    [[ $output != *"does not exist"* ]] || fail "says an existing folder does not exist" ;;
  d10_far_sphere)
    printf 'tetfront: 1\ndomain:\n  shapes:\n    - {sphere: {center: [1e16,0,0], radius: 1}, tag: wall}\nsizing: {default: 0.2}\n' > d.yaml
    expect 2 "d.yaml:4:[0-9]+: spacing 0.2 is too fine for the coordinates of shape 'wall': near 1e\+16 doubles are 2 apart" \
      "$T" run d.yaml -o out
    nothing_in out ;;
  d10_huge_sphere)
    printf 'tetfront: 1\ndomain:\n  shapes:\n    - {sphere: {center: [0,0,0], radius: 1e300}, tag: wall}\nsizing: {default: 0.2}\n' > d.yaml
    expect 2 "d.yaml:4:[0-9]+: shape 'wall' reaches coordinate 1e\+300" "$T" validate d.yaml
    output=$("$T" run d.yaml -o out 2>&1)
    [[ $output != *nan* ]] || fail "nan in the message"
    nothing_in out ;;
  d10_unknown_command)
    expect 2 "unknown command 'frobnicate'" "$T" frobnicate
    expect 2 "unknown command 'frobnicate'" "$T" -q frobnicate ;;

  # D8 b: a spacing that cannot resolve a shape is an error naming the shape and the spacing.
  d8_spacing_cannot_resolve_shape)
    sphere_deck d.yaml 1e308
    expect 2 "d.yaml:4:[0-9]+: spacing 1e\+308 cannot resolve shape 'wall': its smallest size is 2" "$T" run d.yaml -o out
    nothing_in out ;;

  # D8 a: sizing.default on unremeshed surfaces is said not to apply (validate and run).
  d8_default_on_unremeshed_surface)
    tet_stl t.stl; surface_deck d.yaml t.stl
    expect 0 "warning: sizing.default 0.1 does not set the spacing here.*domain.remesh" "$T" validate d.yaml
    expect 0 "sizing.default 0.1 does not set the spacing here" "$T" run d.yaml -o out ;;
  # D8 c: one facet in two files with two tags is an error naming both files.
  d8_duplicate_facets_two_tags)
    tet_stl a.stl; tet_stl b.stl
    printf 'tetfront: 1\ndomain:\n  surfaces:\n    - {file: a.stl, tag: wall}\n    - {file: b.stl, tag: inner}\n' > d.yaml
    expect 2 "b.stl: element 0: facet 0 .* is also facet 0 of .*a.stl, tagged 'wall' there and 'inner' here" \
      "$T" run d.yaml -o out
    nothing_in out ;;

  # D3: a deck far beyond the memory is refused at once, naming the estimate, the limit, the key.
  d3_beyond_memory)
    sphere_deck d.yaml 1e-4
    start=$(date +%s)
    expect 2 "d.yaml: the deck asks for about 1.7[0-9]*e\+13 tets .* GiB, more than the memory limit of .*sizing.default 0.0001.*--max-memory" \
      "$T" run d.yaml -o out
    (( $(date +%s) - start < 10 )) || fail "took more than 10 s"
    nothing_in out
    # From the sizing field (a surface deck): a refine region far finer than the facets.
    tet_stl t.stl
    printf 'tetfront: 1\ndomain:\n  surfaces:\n    - {file: t.stl, tag: wall}\nsizing:\n  refine:\n    - {box: [[0,0,0], [1,1,1]], spacing: 1e-4}\n' > f.yaml
    expect 2 "estimated from the sizing field.*more than the memory limit of 1 GiB" "$T" run f.yaml -o out --max-memory 1
    nothing_in out
    # A small deck under a small limit runs.
    sphere_deck s.yaml 0.3
    expect 0 "wrote" "$T" run s.yaml -o out --max-memory 0.5 ;;

  # D4: the issue's repro, a clustering node far outside a small sphere (too few surface nodes for
  # it to be dropped): its own lattice holds 1e-6, which must not become the field's smallest
  # spacing (the seed stage's interval came from it: minutes and gigabytes, then nothing).
  d4_far_clustering_node)
    sphere_deck d.yaml 0.2 "  growth: 1.3" "  clustering:" "    - {at: [50, 0, 0], spacing: 1.0e-6}"
    sed -i 's/^sizing: {default: 0.2}$/sizing:\n  default: 0.2/' d.yaml
    start=$(date +%s)
    expect 0 "seed .*interval=0\.0[0-9]+" timeout 60 "$T" run d.yaml -o out
    (( $(date +%s) - start < 30 )) || fail "took more than 30 s"
    "$T" -q check out/*.msh > /dev/null || fail "the mesh is invalid" ;;

  *) fail "unknown case $case_name" ;;
esac
echo "ok"
