ukms_add_plugin(ukms-exporter-urscript SOURCES urscript_plugin.cpp urscript_writer.cpp)
