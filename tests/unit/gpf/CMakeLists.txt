# The GPF solver through its plugin: the thesis' tables, round trips, constructed edge
# cases, the nearest mode and the SDK conformance suite (sdk/include/ukms/sdk/ik_conformance.hpp).
# The kernel's own sources are compiled in as well, for the checks of the raw nearest
# search (the plugin is a MODULE and cannot be linked), as bench-gpf does.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ukms_add_test_suite(gpf SOURCES ${_srcs} ${PROJECT_SOURCE_DIR}/plugins/solvers/gpf/gpf_ik.cpp
                                ${PROJECT_SOURCE_DIR}/plugins/solvers/gpf/gpf_model.cpp
                    DEPENDS ukms-solver-gpf)
target_include_directories(test-gpf PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include ${PROJECT_SOURCE_DIR}/plugins/solvers/gpf)
