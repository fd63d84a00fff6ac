# Random runnable programs through `ukms path`, `export` (every file through the
# lint), `ik` and `render`.
if(NOT TARGET ukms-export-lint)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/lint ${CMAKE_BINARY_DIR}/tests/lint)
endif()
ukms_add_test_suite(random_programs SOURCES random_programs_test.cpp LIBRARIES ukms-export-lint)
