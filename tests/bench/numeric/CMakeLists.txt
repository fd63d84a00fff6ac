# The numeric IK solver against Orocos KDL (issue 4): the same targets, seeds and
# tolerance through UKMS "numeric", KDL ChainIkSolverPos_NR_JL and
# ChainIkSolverPos_LMA (alone, and wrapped in random restarts and 2 pi wrapping).
# KDL is a benchmark-only dependency (Debian liborocos-kdl-dev).
find_package(orocos_kdl QUIET)
if(NOT orocos_kdl_FOUND)
  message(STATUS "Orocos KDL not found: bench-numeric-vs-kdl is not built")
  return()
endif()
add_executable(bench-numeric-vs-kdl bench_numeric_vs_kdl.cpp)
target_include_directories(bench-numeric-vs-kdl PRIVATE ${orocos_kdl_INCLUDE_DIRS}
                           ${PROJECT_SOURCE_DIR}/tests/unit/numeric)
target_link_libraries(bench-numeric-vs-kdl PRIVATE ukms::core benchmark::benchmark ${orocos_kdl_LIBRARIES})
target_include_directories(bench-numeric-vs-kdl PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(bench-numeric-vs-kdl PRIVATE UKMS_PLUGIN_DIR="${UKMS_PLUGIN_OUTPUT_DIR}")
add_dependencies(bench-numeric-vs-kdl ukms-plugins)
