#pragma once
// What a plugin's register function receives. Registrations are staged: the host
// commits them only when the whole entry function succeeded.

#include <memory>
#include <string>
#include <vector>

#include "ukms/export/exporter.hpp"
#include "ukms/scene/object.hpp"
#include "ukms/solve/ik_solver.hpp"

namespace ukms {

using ObjectFactoryFn = ObjectPtr (*)();

struct ObjectTypeInfo {
  std::string type_id;   ///< e.g. "cube", "robot.scara4"
  std::string label;     ///< menu text, e.g. "Cube"
  std::string category;  ///< menu path, e.g. "Geometry", "Robots"
  std::string description;
};

class PluginRegistrar {
 public:
  PluginRegistrar() = default;
  PluginRegistrar(const PluginRegistrar&) = delete;
  PluginRegistrar& operator=(const PluginRegistrar&) = delete;

  void add_object_type(ObjectTypeInfo info, ObjectFactoryFn create);
  void add_solver(std::unique_ptr<IkSolver> solver);
  void add_exporter(std::unique_ptr<Exporter> exporter);

  struct ObjectTypeEntry {
    ObjectTypeInfo info;
    ObjectFactoryFn create = nullptr;
  };
  std::vector<ObjectTypeEntry>& object_types() { return object_types_; }
  std::vector<std::unique_ptr<IkSolver>>& solvers() { return solvers_; }
  std::vector<std::unique_ptr<Exporter>>& exporters() { return exporters_; }

 private:
  std::vector<ObjectTypeEntry> object_types_;
  std::vector<std::unique_ptr<IkSolver>> solvers_;
  std::vector<std::unique_ptr<Exporter>> exporters_;
};

}  // namespace ukms
