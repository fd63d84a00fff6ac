# Basic solids, the coordinate frame and the target point (thesis 4.2.4, Table 4.1).
ukms_add_plugin(ukms-primitives SOURCES
  primitives_plugin.cpp
  solids.cpp
  target_point_object.cpp)
