# A UKMS plugin project: copy this folder, rename `my_plugin` and the ids, build
# against an installed UKMS:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<ukms install prefix>
#   cmake --build build
#   ukms plugins --plugin-path build/plugins      # listed as "loaded"?
#   cmake --install build                         # into <prefix>/lib/ukms/plugins
cmake_minimum_required(VERSION 3.22)
project(my_plugin VERSION 0.1.0 LANGUAGES CXX)

find_package(ukms 0.1 REQUIRED)

ukms_add_plugin(my_plugin
  SOURCES src/plugin.cpp src/my_object.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins
  INSTALL_DESTINATION ${UKMS_PLUGIN_INSTALL_DIR})
