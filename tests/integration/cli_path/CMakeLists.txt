find_package(nlohmann_json 3 REQUIRED)
ukms_add_test_suite(cli_path SOURCES gpf_path_test.cpp cli_path_test.cpp blended_corner_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
