# Fuzzing of every reader (fuzz_readers.hpp).
#
# Every build: fuzz_replay runs each reader over its seed corpus (the test data of its format
# and tests/fuzz/corpus/<reader>/, where every finding is kept) as an ordinary test, label
# "fuzz". With -DTETFRONT_FUZZ=ON (clang, libclang-rt-14-dev; scripts/fuzz sets it up) also one
# libFuzzer target fuzz_<reader> per reader, with AddressSanitizer and UBSan; they are run by
# scripts/fuzz, never by ctest.
set(fuzz_readers deck stl obj off ply medit msh vtu tetgen esri xyz csv geojson)
set(ext_deck yaml)
set(ext_stl stl)
set(ext_obj obj)
set(ext_off off)
set(ext_ply ply)
set(ext_medit mesh)
set(ext_msh msh)
set(ext_vtu vtu)
set(ext_tetgen none)
set(ext_esri asc)
set(ext_xyz xyz)
set(ext_csv csv)
set(ext_geojson geojson)

add_executable(fuzz_replay replay_main.cpp fuzz_readers.cpp)
target_link_libraries(fuzz_replay PRIVATE tetfront_io tetfront_deck tetfront_coastal tetfront_warnings)

foreach(reader IN LISTS fuzz_readers)
  file(GLOB_RECURSE seeds ${PROJECT_SOURCE_DIR}/tests/data/*.${ext_${reader}} ${PROJECT_SOURCE_DIR}/decks/*.${ext_${reader}})
  add_test(NAME fuzz.replay_${reader}
           COMMAND fuzz_replay ${reader} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${reader} ${seeds})
  # GDAL keeps expat parser state for the process when it probes XML-like inputs: suppress
  # those leaks (only GDAL's and expat's) as scripts/fuzz does, so the sanitizer build passes.
  set_tests_properties(fuzz.replay_${reader} PROPERTIES LABELS fuzz TIMEOUT 300
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
  if(TETFRONT_FUZZ)
    add_executable(fuzz_${reader} fuzz_main.cpp fuzz_readers.cpp)
    target_compile_definitions(fuzz_${reader} PRIVATE TETFRONT_FUZZ_READER="${reader}")
    target_link_libraries(fuzz_${reader} PRIVATE tetfront_io tetfront_deck tetfront_coastal tetfront_warnings)
    target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
    # The seed corpus scripts/fuzz starts from, one file list per reader.
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds_${reader}.txt "")
    foreach(seed IN LISTS seeds)
      file(APPEND ${CMAKE_CURRENT_BINARY_DIR}/seeds_${reader}.txt "${seed}\n")
    endforeach()
  endif()
endforeach()
