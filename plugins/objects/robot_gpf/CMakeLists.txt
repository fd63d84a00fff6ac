# The thesis' 6R GPF robot family: frames chosen from a catalogue (Selection code),
# then lengths and offsets (thesis 3.1, 4.2.5, 5.3.1; docs/gpf-catalogue.md).
ukms_add_plugin(ukms-robot-gpf SOURCES robot_gpf_plugin.cpp gpf_catalogue.cpp gpf_robot.cpp)
