#pragma once
// A registry holding every plugin built in this tree, for tests that load cells.

#include <doctest/doctest.h>

#include "ukms/plugin/registry.hpp"

namespace ukms::test {

/// Mutable for the callers that need it (the headless shell takes a Registry&).
inline Registry& built_plugins() {
  static Registry* registry = [] {
    auto* r = new Registry();  // never destroyed: lives as long as the test process
    PluginSearch search;
    search.directories = {UKMS_PLUGIN_DIR};
    search.default_locations = false;
    r->discover(search);
    return r;
  }();
  return *registry;
}

inline std::string example_path(const char* name) {
  return std::string(UKMS_SOURCE_DIR) + "/examples/" + name;
}

}  // namespace ukms::test
