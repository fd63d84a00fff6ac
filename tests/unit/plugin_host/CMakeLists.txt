# The plugin host: bad candidates, the good fixture's objects across the boundary,
# discovery order, run-time loading, lifetime, and `ukms plugins` (through UKMS_CLI).
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ukms_add_test_suite(plugin_host SOURCES ${_srcs} DEPENDS ukms-test-plugin-fixtures)
target_compile_definitions(test-plugin_host PRIVATE
  UKMS_FIXTURE_DIR="${CMAKE_BINARY_DIR}/tests/plugin_fixtures")
