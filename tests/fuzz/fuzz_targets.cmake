# The fuzz targets' sources, shared by the libFuzzer build (tests/fuzz/CMakeLists.txt,
# clang, -DUKMS_BUILD_FUZZ=ON) and the replay driver of the normal test suite
# (tests/unit/io/CMakeLists.txt).
set(UKMS_FUZZ_DIR ${PROJECT_SOURCE_DIR}/tests/fuzz)
set(UKMS_FUZZ_OBJECT_SOURCES
  ${PROJECT_SOURCE_DIR}/plugins/objects/primitives/solids.cpp
  ${PROJECT_SOURCE_DIR}/plugins/objects/primitives/target_point_object.cpp
  ${PROJECT_SOURCE_DIR}/plugins/objects/robot_dh/dh_robot.cpp
  ${PROJECT_SOURCE_DIR}/plugins/objects/robot_gpf/gpf_catalogue.cpp
  ${PROJECT_SOURCE_DIR}/plugins/objects/robot_gpf/gpf_robot.cpp)
set(UKMS_FUZZ_INCLUDES
  ${UKMS_FUZZ_DIR}
  ${PROJECT_SOURCE_DIR}/plugins/objects/primitives
  ${PROJECT_SOURCE_DIR}/plugins/objects/robot_dh
  ${PROJECT_SOURCE_DIR}/plugins/objects/robot_gpf)
# name -> target source and corpus folder
set(UKMS_FUZZ_TARGETS cell_yaml wld)

# ukms_add_fuzz_executable(<target> <name> [LIBFUZZER])
function(ukms_add_fuzz_executable target name)
  cmake_parse_arguments(ARG "LIBFUZZER" "" "" ${ARGN})
  set(_sources ${UKMS_FUZZ_DIR}/fuzz_${name}.cpp ${UKMS_FUZZ_OBJECT_SOURCES})
  if(NOT ARG_LIBFUZZER)
    list(APPEND _sources ${UKMS_FUZZ_DIR}/replay_main.cpp)
  endif()
  add_executable(${target} ${_sources})
  target_include_directories(${target} PRIVATE ${UKMS_FUZZ_INCLUDES})
  target_link_libraries(${target} PRIVATE ukms::core)
  if(ARG_LIBFUZZER)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()
