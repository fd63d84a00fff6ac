ukms_add_plugin(ukms-exporter-kuka-krl SOURCES kuka_krl_plugin.cpp kuka_krl_writer.cpp)
