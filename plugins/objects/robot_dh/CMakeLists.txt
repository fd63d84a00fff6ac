# The generic serial robot from a DH table (DESIGN.md section 6).
ukms_add_plugin(ukms-robot-dh SOURCES robot_dh_plugin.cpp dh_robot.cpp)
