#include "ukms/io/opaque_object.hpp"

namespace ukms {

OpaqueObject::OpaqueObject(std::string type_id, std::string yaml)
    : type_id_(std::move(type_id)), yaml_(std::move(yaml)) {}

OpaqueObject::OpaqueObject(std::string type_id, std::string yaml, SourceText source)
    : type_id_(std::move(type_id)), yaml_(std::move(yaml)), source_(std::move(source)) {}

Status OpaqueObject::do_set(std::string_view key, const PropertyValue&) {
  return Error{"'" + std::string(key) + "' cannot be set: the plugin for object type '" + type_id_ +
               "' is not loaded"};
}

const OpaqueObject* as_opaque(const Object3D& object) {
  return dynamic_cast<const OpaqueObject*>(&object);
}

}  // namespace ukms
