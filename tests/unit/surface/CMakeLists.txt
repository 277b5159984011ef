tetfront_add_test(surface weld.cpp orient.cpp check.cpp shapes.cpp corpus.cpp defects.cpp prepare.cpp
  remesh_sphere.cpp remesh_box.cpp remesh_options.cpp
  shapes_sized.cpp)
# Reading the corpus files is lib/io's job; the tests use it only to load their inputs.
if(TARGET tetfront_io)
  target_link_libraries(test_surface PRIVATE tetfront_io)
  target_compile_definitions(test_surface PRIVATE TETFRONT_HAVE_IO=1)
endif()
