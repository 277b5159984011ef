find_package(Catch2 REQUIRED)
include(Catch)

# tetfront_add_test(MODULE SOURCES...): tests/unit/MODULE as executable test_MODULE, one ctest
# per Catch2 test case, labelled with the module name.
function(tetfront_add_test module)
  add_executable(test_${module} ${ARGN})
  target_link_libraries(test_${module} PRIVATE tetfront_${module} Catch2::Catch2WithMain tetfront_warnings)
  target_compile_definitions(test_${module} PRIVATE
    TETFRONT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    TETFRONT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(test_${module} PROPERTIES LABELS ${module})
endfunction()

foreach(module IN LISTS TETFRONT_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${module}/CMakeLists.txt)
    add_subdirectory(unit/${module})
  endif()
endforeach()
add_subdirectory(fuzz)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# docs/messages.md has an entry for every message the CLI can print, and no stale one.
add_test(NAME docs.messages_documented
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/docs/messages_documented.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.messages_documented PROPERTIES LABELS docs)
# A library that logs must link spdlog, or its lines bypass the app's logger (--quiet, pattern).
add_test(NAME docs.spdlog_linked
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/docs/spdlog_linked.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.spdlog_linked PROPERTIES LABELS docs)
