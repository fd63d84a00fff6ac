# `ukms export` on the case-study cells, every file through the lint.
if(NOT TARGET ukms-export-lint)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/lint ${CMAKE_BINARY_DIR}/tests/lint)
endif()
ukms_add_test_suite(export SOURCES export_cli_test.cpp export_settings_cli_test.cpp LIBRARIES ukms-export-lint)
