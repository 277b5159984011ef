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

  *) fail "unknown case $case_name" ;;
esac
echo "ok"
