# The GPF solver through its plugin: the thesis' tables, round trips, constructed edge
# cases and the SDK conformance suite (sdk/include/ukms/sdk/ik_conformance.hpp).
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ukms_add_test_suite(gpf SOURCES ${_srcs} DEPENDS ukms-solver-gpf)
target_include_directories(test-gpf PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include)
