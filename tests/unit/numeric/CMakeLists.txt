# The numeric solver through its plugin: success rates, nearest-to-seed tracking,
# modes and contracts, the registry fallback, the cross-check against the GPF
# solver and the SDK conformance suite (sdk/include/ukms/sdk/ik_conformance.hpp).
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ukms_add_test_suite(numeric SOURCES ${_srcs} DEPENDS ukms-solver-numeric ukms-solver-gpf)
target_include_directories(test-numeric PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include)
