# One interface target carries the project's warning and sanitizer flags; every target links it.
add_library(tetfront_warnings INTERFACE)
target_compile_options(tetfront_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(TETFRONT_WERROR)
  target_compile_options(tetfront_warnings INTERFACE -Werror)
endif()
if(TETFRONT_FUZZ)
  # Coverage for libFuzzer in every library; the fuzz targets add -fsanitize=fuzzer at link.
  target_compile_options(tetfront_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=all)
  target_link_options(tetfront_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(TETFRONT_SANITIZE)
  target_compile_options(tetfront_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(tetfront_warnings INTERFACE -fsanitize=address,undefined)
endif()

# tetfront_add_library(NAME SOURCES... DEPS ...): lib/NAME as target tetfront_NAME.
function(tetfront_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(tetfront_${name} STATIC ${ARG_SOURCES})
  target_include_directories(tetfront_${name} PUBLIC ${PROJECT_SOURCE_DIR}/lib)
  target_link_libraries(tetfront_${name} PUBLIC ${ARG_DEPS} PRIVATE tetfront_warnings ${ARG_PRIVATE_DEPS})
endfunction()
