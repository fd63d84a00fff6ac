// The entry point. UKMS_PLUGIN generates the two exported C symbols (the info the
// host checks before anything runs, and the entry that calls register_plugin).
// No work in static constructors: everything happens in register_plugin.
#include "my_object.hpp"
#include "ukms/plugin/abi.hpp"
#include "ukms/plugin/registrar.hpp"

namespace {

void register_plugin(ukms::PluginRegistrar& r) {
  r.add_object_type({std::string(my_plugin::MyObject::kTypeId), "My object", "Geometry/Example",
                     "A cube with one size property"},
                    [] { return ukms::ObjectPtr(std::make_unique<my_plugin::MyObject>()); });
  // r.add_solver(std::make_unique<MySolver>());      // an ukms::IkSolver
  // r.add_exporter(std::make_unique<MyExporter>());  // an ukms::Exporter
}

}  // namespace

UKMS_PLUGIN("com.example.my_plugin", "0.1.0", "Template plugin: one object type", register_plugin)
