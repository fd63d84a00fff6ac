ukms_add_plugin(ukms-exporter-abb-rapid SOURCES abb_rapid_plugin.cpp abb_rapid_writer.cpp)
