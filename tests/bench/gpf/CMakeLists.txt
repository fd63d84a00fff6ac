# bench-gpf (from ../bench_gpf.cpp) also times the raw solver call: compile the
# solver's own sources into it (the plugin is a MODULE and cannot be linked).
target_sources(bench-gpf PRIVATE ${PROJECT_SOURCE_DIR}/plugins/solvers/gpf/gpf_ik.cpp
                                 ${PROJECT_SOURCE_DIR}/plugins/solvers/gpf/gpf_model.cpp)
target_include_directories(bench-gpf PRIVATE ${PROJECT_SOURCE_DIR}/plugins/solvers/gpf)
