#pragma once
// The object types of this tree's object plugins, registered in-process: a fuzz
// binary is one instrumented executable (sanitizers and coverage see the plugin
// code too), with no plugin files to load.

#include <memory>

#include "dh_robot.hpp"
#include "gpf_robot.hpp"
#include "solids.hpp"
#include "target_point_object.hpp"
#include "ukms/plugin/registry.hpp"

namespace ukms::fuzz {

template <class T>
ObjectPtr make() {
  return std::make_unique<T>();
}

inline void register_object_types(PluginRegistrar& r) {
  using namespace primitives;
  r.add_object_type({"cube", "Cube", "Geometry", ""}, &make<Cube>);
  r.add_object_type({"cylinder", "Cylinder", "Geometry", ""}, &make<Cylinder>);
  r.add_object_type({"cone", "Cone", "Geometry", ""}, &make<Cone>);
  r.add_object_type({"sphere", "Sphere", "Geometry", ""}, &make<Sphere>);
  r.add_object_type({"frame", "Frame", "Geometry", ""}, &make<CoordinateFrame>);
  r.add_object_type({"target", "Target point", "Robot", ""}, &make<TargetPointObject>);
  r.add_object_type({"robot.dh", "Robot (DH)", "Robots", ""}, &make<robot_dh::DhRobot>);
  r.add_object_type({"robot.gpf", "Robot (GPF)", "Robots", ""}, &make<gpf_family::GpfRobot>);
}

inline const Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry();  // lives as long as the process
    reg->add_builtin("fuzz.objects", &register_object_types);
    return reg;
  }();
  return *r;
}

}  // namespace ukms::fuzz
