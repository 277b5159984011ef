# Command-line tests: exit codes, messages and files, as a user or a batch script sees them.
if(NOT TARGET tetfront)
  return()
endif()
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(decks ${CMAKE_CURRENT_SOURCE_DIR}/decks)
set(exe $<TARGET_FILE:tetfront>)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)

function(cli_test name)
  add_test(NAME cli.${name} COMMAND ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

cli_test(version ${expect} 0 "^tetfront [0-9]+\\.[0-9]+" -- ${exe} --version)
cli_test(help_lists_exit_codes ${expect} 0 "Exit codes: 0 success, 2 bad input" -- ${exe} --help)
cli_test(no_subcommand ${expect} 2 "subcommand" -- ${exe})
cli_test(validate_misspelt_key ${expect} 2 "misspelt.yaml:6:1: unknown key 'sizng'.*did you mean 'sizing'"
         -- ${exe} validate ${decks}/misspelt.yaml)
cli_test(validate_nested_typo ${expect} 2 "nested_typo.yaml:7:3: unknown key 'mni' in sizing.*did you mean 'min'"
         -- ${exe} validate ${decks}/nested_typo.yaml)
cli_test(validate_missing_file ${expect} 2 "missing_file.yaml:4:[0-9]+: file 'no_such_surface.stl' not found"
         -- ${exe} validate ${decks}/missing_file.yaml)
cli_test(validate_bad_range ${expect} 2 "bad_range.yaml:4:[0-9]+: .*radius must be > 0"
         -- ${exe} validate ${decks}/bad_range.yaml)
cli_test(validate_missing_deck ${expect} 2 "no_such_deck.yaml" -- ${exe} validate ${decks}/no_such_deck.yaml)
cli_test(run_misspelt_writes_nothing ${expect} 2 "did you mean 'sizing'" --no-file ${work}/misspelt
         -- ${exe} run ${decks}/misspelt.yaml -o ${work}/misspelt)
cli_test(run_coastal_harbour_valid_and_deterministic
         ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${exe} ${decks}/coastal_harbour.yaml ${work}/coastal_harbour)
cli_test(run_coastal_broken_grid ${expect} 2 "broken.asc:14:16: 'deep' is not a number"
         --no-file ${work}/coastal_broken/harbour.msh
         -- ${exe} run ${decks}/coastal_broken_grid.yaml -o ${work}/coastal_broken)
cli_test(run_coastal_outline_crossing_itself ${expect} 2 "bowtie.csv.*crosses or touches.*at \\(200, 150\\)"
         --no-file ${work}/coastal_bowtie/harbour.msh
         -- ${exe} run ${decks}/coastal_bowtie.yaml -o ${work}/coastal_bowtie)
# Issue 12: coordinates. A lon/lat input needs domain.coastal.crs; the key must name a projected
# CRS; an outline that misses the grid names both; a projected run names its CRS in log and report.
cli_test(run_coast_lonlat_without_crs ${expect} 2 "coast_lonlat_no_crs.yaml:6:5: the bathymetry zadar-coarse.tif is in longitude/latitude \\(EPSG:4326.*set domain.coastal.crs"
         --no-file ${work}/coast_lonlat/lonlat.msh
         -- ${exe} run ${decks}/coast_lonlat_no_crs.yaml -o ${work}/coast_lonlat)
cli_test(validate_coast_crs_geographic ${expect} 2 "coast_crs_geographic.yaml:9:10: domain.coastal.crs EPSG:4326.*is geographic"
         -- ${exe} validate ${decks}/coast_crs_geographic.yaml)
cli_test(validate_coast_crs_bad_form ${expect} 2 "coast_crs_bad_form.yaml:9:10: domain.coastal.crs must be `utm` or an authority code.*'UTM zone 33'"
         -- ${exe} validate ${decks}/coast_crs_bad_form.yaml)
cli_test(run_coast_outline_elsewhere ${expect} 2 "the outline outline.csv .*no CRS, taken as in EPSG:32633.* does not overlap the bathymetry zadar-coarse.tif .*EPSG:4326 \\(WGS 84\\), projected to EPSG:32633"
         --no-file ${work}/coast_elsewhere/elsewhere.msh
         -- ${exe} run ${decks}/coast_outline_elsewhere.yaml -o ${work}/coast_elsewhere)
cli_test(run_coast_fjord_projected ${CMAKE_CURRENT_SOURCE_DIR}/coast_crs.sh ${exe} ${decks}/coast_fjord_coarse.yaml
         ${work}/coast_fjord EPSG:32632)
# The bed is continuous over the data's edge (Bathymetry::elevation_near): on the fjord at z x 8
# the nearest-cell rule it replaced made steps at the shore, three regions of the remesh were
# worse than the lifted plan there (0.7-11.3 deg) and kept it (19.3 deg); now every region is
# remeshed, at 30.0 deg.
cli_test(run_coast_fjord_bed_remeshed_everywhere
         ${expect} 0 "seabed remeshed in the meshing space \\(z x 8\\): [0-9]+ facets -> [0-9]+, min angle 24.1 -> 30.0 deg, nodes on the bed. 0 of 58 region"
         -- ${exe} run ${PROJECT_SOURCE_DIR}/decks/coast-oslofjord.yaml --until surface -o ${work}/fjord_bed)
# Issue 12 point 5: at z x 128 the fjord's bed is a cliff in the meshing space (it falls ~10 km
# within 200-400 m of the shore); the remesh is worse than the lifted plan in most regions (under
# 1 deg in some), and the log names each with both minima, so the failure that follows is
# diagnosed at the surface.
cli_test(run_coast_fjord_cliff_bed_named
         ${expect} 0 "seabed region [0-9]+ \\(water body 1, [0-9]+ facets, centre \\([0-9]+, [0-9]+\\)\\): lifted plan kept, min angle [0-9.]+ deg lifted, 0[.][0-9] deg remeshed"
         -- ${exe} run ${PROJECT_SOURCE_DIR}/decks/coast-oslofjord.yaml --until surface -o ${work}/fjord_cliff
         --set domain.vertical_scale=128 --set sizing.min=1920 --set sizing.default=2400)
cli_test(run_coast_fjord_cliff_bed_regions
         ${expect} 0 "seabed region 2 \\(water body 1, 131 facets, centre \\(585745, 6635440\\)\\): lifted plan kept, min angle [0-9.]+ deg lifted, [0-9.]+ deg remeshed"
         -- ${exe} run ${PROJECT_SOURCE_DIR}/decks/coast-oslofjord.yaml --until surface -o ${work}/fjord_cliff_regions
         --set domain.vertical_scale=128 --set sizing.min=1920 --set sizing.default=2400)
# A remeshed seabed region that folds the bed sharper than its lifted facets and 20 deg is kept as
# lifted: on the Cyclades at z x 32 two near-vertical facets back to back, 0.02 deg apart, left a
# 0.015 deg sliver the improvers could not open and OpenFOAM's checkMesh failed. With the bed
# continuous over the data's edge that deck no longer folds; at z x 64 one region does (13.1 deg),
# kept although its remeshed triangles (34.5 deg) are better than its lifted ones (9.4 deg).
cli_test(run_coast_seabed_fold_kept_lifted
         ${expect} 0 "seabed region [0-9]+ \\(water body 0, [0-9]+ facets, centre \\(261[0-9]+, 4156[0-9]+\\)\\): lifted plan kept, min angle 9.4 deg lifted, 3[0-9][.][0-9] deg remeshed. the remesh folded it to 1[0-9][.][0-9]+ deg at an edge"
         -- ${exe} run ${PROJECT_SOURCE_DIR}/decks/coast-cyclades.yaml --until surface -o ${work}/cyclades_fold
         --set domain.vertical_scale=64 --set sizing.min=960)
# The Cyclades at the real sea's scale (200 -> 256): the bed slopes 16.9 in the meshing space,
# the front checks over 30 candidates per tet and stops at its own budget with exit 3 in well
# under a minute (it ran 230 s, then closure 140 s, before the budget). No mesh is written.
cli_test(run_coast_front_budget_stops
         ${expect} 3 "front: stopped after giving [0-9]+ candidates the exact checks .* past its budget of 1000000"
         --no-file ${work}/cyclades_256/coast-cyclades.msh
         -- ${exe} run ${PROJECT_SOURCE_DIR}/decks/coast-cyclades.yaml -o ${work}/cyclades_256
         --set domain.vertical_scale=200 --set sizing.min=3000)
set_tests_properties(cli.run_coast_front_budget_stops PROPERTIES LABELS "cli;slow")
# A plan triangle under 25 deg on a boundary edge (the reservoir's inlet tip, where the spacing
# falls fast inward: 21.5 deg) gets a second plan with the spacing finer around that edge:
# every triangle away from the outline's sharp corners is then at least 25 deg.
cli_test(run_plan_thin_boundary_triangles_refined
         ${expect} 0 "min angle away from sharp corners deg=2[5-9][.].*plan_boundary_edges_of_thin_triangles_refined=[1-9]"
         -- ${exe} run ${PROJECT_SOURCE_DIR}/decks/reservoir.yaml --until surface -o ${work}/reservoir_plan)
# A wall strip under 25 deg (the reservoir's 26.4 m plan edge under a one-layer 12 m wall:
# 24.5 deg) gets a second plan with the spacing finer around that edge: the walls reach 25 deg.
cli_test(run_coast_wall_strip_refined
         ${expect} 0 "wall min angle deg=(2[5-9]|3[0-9])[.].*wall_strips_refined=1"
         -- ${exe} run ${PROJECT_SOURCE_DIR}/decks/reservoir.yaml --until surface -o ${work}/reservoir_walls)
# Batches (issue 15): a broken deck does not stop the others with --keep-going; the summary
# lists every deck; a summary file must be .json or .csv.
cli_test(run_batch_keep_going ${CMAKE_CURRENT_SOURCE_DIR}/batch.sh ${exe} ${decks} ${work}/batch)
cli_test(run_sweep_one_key ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh ${exe} ${PROJECT_SOURCE_DIR}/scripts/sweep
         ${decks}/small_sphere.yaml ${work}/sweep)
cli_test(run_set_names_the_override ${expect} 2 "--set smooth.iterations=-3: smooth.iterations must be"
         --no-file ${work}/set_bad/small_sphere.msh
         -- ${exe} run ${decks}/small_sphere.yaml --set smooth.iterations=-3 -o ${work}/set_bad)
# Golden meshes (issue 15): compare finds a one-node move and a one-byte change and passes a
# re-run; the golden files are signed, and a hand edit fails.
cli_test(compare_rerun_node_move_and_byte ${CMAKE_CURRENT_SOURCE_DIR}/compare.sh ${exe} ${decks}/small_sphere.yaml
         ${work}/compare)
file(GLOB golden_files ${PROJECT_SOURCE_DIR}/tests/regress/*.json)
cli_test(run_regress_block_same ${expect} 0 "^same within the tolerances"
         -- ${exe} run ${decks}/regress_same.yaml -o ${work}/regress_same)
cli_test(run_regress_block_different ${expect} 7 "regression: .*regress_different.msh differs from its golden mesh"
         -- ${exe} run ${decks}/regress_different.yaml -o ${work}/regress_different)
cli_test(regress_golden_files_signed /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/regress/golden.py verify ${golden_files})
cli_test(regress_golden_hand_edit_fails ${CMAKE_CURRENT_SOURCE_DIR}/golden_hand_edit.sh
         ${PROJECT_SOURCE_DIR}/tests/regress ${work}/golden_edit)
# Pictures (issue 15): a cut through a mesh as SVG; a plane that misses the mesh is bad input.
cli_test(section_of_a_mesh ${expect} 0 "cut at z=0.1: [0-9]+ tets, [0-9]+ boundary face traces, area 3\\.0[0-9]+"
         -- ${exe} section ${PROJECT_SOURCE_DIR}/tests/data/cli/small_sphere_mesh.msh --plane z=0.1 --svg ${work}/section.svg)
cli_test(plan_of_a_mesh ${expect} 0 "plan view of 320 boundary faces"
         -- ${exe} plan ${PROJECT_SOURCE_DIR}/tests/data/cli/small_sphere_mesh.msh --svg ${work}/plan.svg)
cli_test(section_plane_misses ${expect} 2 "--plane z=7: the plane misses the mesh" --no-file ${work}/missed.svg
         -- ${exe} section ${PROJECT_SOURCE_DIR}/tests/data/cli/small_sphere_mesh.msh --plane z=7 --svg ${work}/missed.svg)
# Real solvers (issue 15): FreeFem++ (installed by scripts/setup) solves a Poisson problem on the
# Medit output with its labels.
cli_test(freefem_solves_poisson_on_the_medit_output ${CMAKE_CURRENT_SOURCE_DIR}/freefem_poisson.sh ${exe}
         ${decks}/small_sphere.yaml ${work}/freefem)
set_tests_properties(cli.freefem_solves_poisson_on_the_medit_output PROPERTIES LABELS "cli;interop")
cli_test(guide_coastal_tutorial ${CMAKE_CURRENT_SOURCE_DIR}/guide_deck.sh ${exe}
         ${PROJECT_SOURCE_DIR}/docs/guide.md ${PROJECT_SOURCE_DIR}/decks ${work}/guide ${PROJECT_SOURCE_DIR}/scripts/foam-check)
cli_test(run_batch_summary_extension ${expect} 2 "summary.txt: a summary file must end in .json or .csv"
         --no-file ${work}/batch_ext/small_sphere.msh
         -- ${exe} run ${decks}/small_sphere.yaml --summary ${work}/summary.txt -o ${work}/batch_ext)
cli_test(check_missing_mesh ${expect} 2 "no_such.msh" -- ${exe} check ${work}/no_such.msh)
cli_test(convert_unknown_format ${expect} 2 "unknown mesh file extension '.xyz'"
         -- ${exe} convert ${PROJECT_SOURCE_DIR}/tests/data/cli/two_tets.msh ${work}/out.xyz)
cli_test(check_inverted_tet ${expect} 6 "inverted tet" -- ${exe} check ${PROJECT_SOURCE_DIR}/tests/data/cli/inverted.msh)
cli_test(check_good_mesh ${expect} 0 "valid" -- ${exe} check ${PROJECT_SOURCE_DIR}/tests/data/cli/two_tets.msh)
cli_test(run_small_sphere_valid_and_deterministic
         ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${exe} ${decks}/small_sphere.yaml ${work}/small_sphere)
cli_test(check_passes_gmsh_and_tetgen_meshes
         ${CMAKE_CURRENT_SOURCE_DIR}/anchors_validate.sh ${exe} ${PROJECT_SOURCE_DIR}/tests/data/corpus/sphere.stl
         ${work}/anchors)
set_tests_properties(cli.check_passes_gmsh_and_tetgen_meshes PROPERTIES LABELS "cli;interop")

# Every program a test calls is installed by the plain scripts/setup (scripts/test restricts PATH).
cli_test(fresh_machine ${CMAKE_CURRENT_SOURCE_DIR}/fresh_machine.sh ${PROJECT_SOURCE_DIR}/tests)
set_tests_properties(cli.fresh_machine PROPERTIES SKIP_RETURN_CODE 77)

# Every example deck runs in CI: meshed twice, byte-identical, valid in every format it writes.
file(GLOB example_decks ${PROJECT_SOURCE_DIR}/decks/*.yaml)
foreach(deck IN LISTS example_decks)
  get_filename_component(name ${deck} NAME_WE)
  cli_test(deck_${name} ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${exe} ${deck} ${work}/deck_${name}
           ${PROJECT_SOURCE_DIR}/tests/regress/${name}.json)
  set_tests_properties(cli.deck_${name} PROPERTIES LABELS "cli;slow" TIMEOUT 600)
endforeach()

# A defective surface stops the run at the order stage, names the elements, writes nothing.
cli_test(run_surface_with_hole ${expect} 2 "hole.off.*(open|boundary) edge" --no-file ${work}/hole/hole.msh
         -- ${exe} run ${decks}/hole.yaml -o ${work}/hole)
cli_test(run_self_intersecting_surface ${expect} 2 "self_intersection.off.*(intersect|cross)"
         --no-file ${work}/self_intersection/self_intersection.msh
         -- ${exe} run ${decks}/self_intersection.yaml -o ${work}/self_intersection)
cli_test(run_surface_hole_repaired ${expect} 0 "repair: .*closed" -- ${exe} run ${decks}/hole_repaired.yaml -o ${work}/hole_repaired --check)

# Issue 13: bad input and output faults (tests/cli/issue13.sh holds each case's inputs).
foreach(case IN ITEMS d1_empty_ascii_stl d1_empty_binary_stl d1_empty_obj d1_obj_vertices_only d1_off_no_faces
                      d1_ply_face_0 d1_stl_all_degenerate
                      d2_report_is_output d2_report_is_default_output d2_report_is_tetgen_face d2_report_absolute_is_output d6_output_folder_is_a_file
                      d5_zero_byte_mesh d5_msh_no_elements d5_tetgen_no_tets
                      d6_missing_output_folder d6_missing_report_folder d6_previous_files_kept d6_file_size_limit
                      d7_signal_removes_temporaries
                      d9_unknown_surface_format d9_output_subfolder_missing d9_unwritable_folder d9_long_name d9_second_deck_checked_first
                      d10_deep_yaml d10_control_bytes_escaped d10_binary_stl_named_solid d10_proc_sys_exists
                      d10_far_sphere d10_huge_sphere d10_unknown_command d8_spacing_cannot_resolve_shape
                      d8_default_on_unremeshed_surface d8_duplicate_facets_two_tags d3_beyond_memory d4_far_clustering_node)
  cli_test(issue13_${case} ${CMAKE_CURRENT_SOURCE_DIR}/issue13.sh ${exe} ${case})
endforeach()
# Issue 14: tetfront refine of a written mesh (valid, deterministic, report, errors with exit 2
# and no output), and tetfront run refusing refine.elements before any meshing.
cli_test(refine_mesh_file ${CMAKE_CURRENT_SOURCE_DIR}/refine.sh ${exe} ${PROJECT_SOURCE_DIR}/tests/data/cli/small_sphere_mesh.msh
         ${work}/refine)
cli_test(run_refine_elements_refused ${expect} 2 "refine_elements.yaml:8:20: refine.elements names tets of an existing mesh.*tetfront refine MESH"
         --no-file ${work}/refine_elements
         -- ${exe} run ${decks}/refine_elements.yaml -o ${work}/refine_elements)
# Issue 15: OpenFOAM (installed by the plain scripts/setup) takes the MSH 2.2 output: gmshToFoam
# makes one patch per tag, named after it, and checkMesh passes, on a shape and on a coastal sea.
cli_test(openfoam_sphere ${CMAKE_CURRENT_SOURCE_DIR}/openfoam.sh ${exe} ${PROJECT_SOURCE_DIR}/scripts/foam-check
         ${decks}/small_sphere.yaml ${work}/openfoam_sphere wall)
cli_test(openfoam_harbour ${CMAKE_CURRENT_SOURCE_DIR}/openfoam.sh ${exe} ${PROJECT_SOURCE_DIR}/scripts/foam-check
         ${decks}/coastal_harbour.yaml ${work}/openfoam_harbour free_surface seabed open_sea land)
# A vertical scale that turns the reservoir's bed into a cliff is warned about, with the scale to use.
cli_test(run_vertical_scale_too_steep ${expect} 0 "z x 128\\): the seabed of .*reservoir.asc slopes by up to 0.108.*13.8 in the meshing space.*a scale of at most 27.8"
         -- ${exe} run ${PROJECT_SOURCE_DIR}/decks/reservoir.yaml -o ${work}/steep --until surface
         --set domain.vertical_scale=100 --set sizing.min=225 --set sizing.default=450)
# The drowned terrain (issue 12's reservoir kind): checkMesh accepts it, skewness included.
cli_test(openfoam_reservoir ${CMAKE_CURRENT_SOURCE_DIR}/openfoam.sh ${exe} ${PROJECT_SOURCE_DIR}/scripts/foam-check
         ${PROJECT_SOURCE_DIR}/decks/reservoir.yaml ${work}/openfoam_reservoir free_surface seabed land)
# Issue 12's real coast: the Cyclades at z x 32 left 3 seabed faces OpenFOAM calls highly skew
# (5.43 > 4) in true coordinates, tets good in the stretched space beside thin faces; the skew
# pass (repair/skew_pass.cpp) gives them other fourth vertices and checkMesh passes.
cli_test(openfoam_cyclades ${CMAKE_CURRENT_SOURCE_DIR}/openfoam.sh ${exe} ${PROJECT_SOURCE_DIR}/scripts/foam-check
         ${PROJECT_SOURCE_DIR}/decks/coast-cyclades.yaml ${work}/openfoam_cyclades free_surface seabed open_sea land)
# Issue 12 judges every real-coast deck by checkMesh too: the estuary, the fjord, the archipelago,
# the many islands, the southern hemisphere's, the deep estuary and the shallow island sea.
foreach(coast chesapeake oslofjord zadar stockholm hauraki puget hongkong)
  cli_test(openfoam_coast_${coast} ${CMAKE_CURRENT_SOURCE_DIR}/openfoam.sh ${exe} ${PROJECT_SOURCE_DIR}/scripts/foam-check
           ${PROJECT_SOURCE_DIR}/decks/coast-${coast}.yaml ${work}/openfoam_coast_${coast} free_surface seabed open_sea land)
  set_tests_properties(cli.openfoam_coast_${coast} PROPERTIES LABELS "cli;slow")
endforeach()
set_tests_properties(cli.openfoam_cyclades PROPERTIES LABELS "cli;slow")
# The log gives checkMesh's skewness without OpenFOAM: the reservoir's is 1.99 (checkMesh: 1.99027).
cli_test(run_reports_foam_skewness
         ${expect} 0 "OpenFOAM face skewness, in true coordinates: boundary max 1.99 \\(0 over 4\\), interior max 0.5[0-9]+ \\(0 over 4\\)"
         -- ${exe} run ${PROJECT_SOURCE_DIR}/decks/reservoir.yaml -o ${work}/foam_skewness)
