# UKMS side by side with Orocos KDL (a benchmark-only dependency, Debian
# liborocos-kdl-dev), on the same chains, joints, targets, seeds and tolerance:
#   bench-fk-vs-kdl       forward kinematics (issue 2), against ChainFkSolverPos_recursive;
#   bench-numeric-vs-kdl  the numeric IK solver (issue 4), against ChainIkSolverPos_NR_JL and
#                         ChainIkSolverPos_LMA (alone, and wrapped in random restarts and 2 pi wrapping).
find_package(orocos_kdl QUIET)
if(NOT orocos_kdl_FOUND)
  message(STATUS "Orocos KDL not found: bench-fk-vs-kdl and bench-numeric-vs-kdl are not built")
  return()
endif()

add_executable(bench-fk-vs-kdl bench_fk_vs_kdl.cpp)
target_include_directories(bench-fk-vs-kdl PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/tests/bench
                           ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(bench-fk-vs-kdl PRIVATE ukms::core benchmark::benchmark ${orocos_kdl_LIBRARIES})

add_executable(bench-numeric-vs-kdl bench_numeric_vs_kdl.cpp)
target_include_directories(bench-numeric-vs-kdl PRIVATE ${orocos_kdl_INCLUDE_DIRS}
                           ${PROJECT_SOURCE_DIR}/tests/unit/numeric ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(bench-numeric-vs-kdl PRIVATE ukms::core benchmark::benchmark ${orocos_kdl_LIBRARIES})
target_compile_definitions(bench-numeric-vs-kdl PRIVATE UKMS_PLUGIN_DIR="${UKMS_PLUGIN_OUTPUT_DIR}")
add_dependencies(bench-numeric-vs-kdl ukms-plugins)
