find_package(benchmark REQUIRED)
# Benchmarks: each bench_<name>.cpp is an executable bench-<name>; a folder with its
# own CMakeLists.txt (extra dependencies, e.g. a peer library) is added as well.
# Run them from a Release build; they report figures, they assert nothing.
add_library(ukms-bench-support INTERFACE)
target_link_libraries(ukms-bench-support INTERFACE ukms::core benchmark::benchmark benchmark::benchmark_main)
target_include_directories(ukms-bench-support INTERFACE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(ukms-bench-support INTERFACE
  UKMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" UKMS_PLUGIN_DIR="${UKMS_PLUGIN_OUTPUT_DIR}")

file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(_src ${_benches})
  get_filename_component(_name ${_src} NAME_WE)
  string(REPLACE "bench_" "bench-" _target ${_name})
  add_executable(${_target} ${_src})
  target_link_libraries(${_target} PRIVATE ukms-bench-support)
  add_dependencies(${_target} ukms-plugins)
endforeach()
file(GLOB _dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir ${_dirs})
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
