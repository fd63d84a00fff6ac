#pragma once
// The placeholder for an object whose type no loaded plugin provides (DESIGN.md
// section 6): it keeps the file's entry, children included, and saving writes that
// entry back unchanged. It has no geometry and no editable properties; the shell
// shows it by name and type so the user knows which plugin is missing.

#include <string>
#include <string_view>

#include "ukms/scene/object.hpp"

namespace ukms {

class OpaqueObject final : public Object3D {
 public:
  /// `type_id`: the type the file names; `yaml`: the whole entry as a YAML flow map.
  OpaqueObject(std::string type_id, std::string yaml);

  /// The entry as loaded (flow map text), children included.
  const std::string& yaml() const { return yaml_; }

 private:
  std::string_view do_type_id() const override { return type_id_; }
  std::vector<PropertyInfo> do_properties() const override { return {}; }
  PropertyValue do_get(std::string_view) const override { return 0.0; }
  Status do_set(std::string_view key, const PropertyValue&) override;
  Mesh do_tessellate() const override { return {}; }

  std::string type_id_;
  std::string yaml_;
};

/// The placeholder a node holds, or nullptr.
const OpaqueObject* as_opaque(const Object3D& object);

}  // namespace ukms
