# `ukms fk` and `ukms ik` as scripts run them: JSON shapes, exit codes, messages.
find_package(nlohmann_json 3 REQUIRED)
ukms_add_test_suite(cli_kinematics SOURCES cli_kinematics_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
