ukms_add_plugin(ukms-exporter-fanuc-ls SOURCES fanuc_ls_plugin.cpp fanuc_ls_writer.cpp)
