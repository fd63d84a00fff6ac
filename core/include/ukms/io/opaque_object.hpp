#pragma once
// The placeholder for an object whose type no loaded plugin provides (DESIGN.md
// section 6): it keeps the file's entry, children included, and saving writes that
// entry back unchanged. It has no geometry and no editable properties; the shell
// shows it by name and type so the user knows which plugin is missing.

#include <optional>
#include <string>
#include <string_view>

#include "ukms/scene/object.hpp"

namespace ukms {

class OpaqueObject final : public Object3D {
 public:
  /// The entry exactly as the file wrote it, comments and layout included: `text`
  /// runs from the entry's '-' through its last line (no final newline), `column` is
  /// the column of that '-', `name` the entry's name. Saving writes it back
  /// unchanged (moved sideways if the entry's depth changed) while the placeholder
  /// keeps that name and has no children added in the scene; else from yaml().
  struct SourceText {
    std::string text;
    int column = 0;
    std::string name;
  };

  /// `type_id`: the type the file names; `yaml`: the whole entry as a YAML flow map.
  OpaqueObject(std::string type_id, std::string yaml);
  OpaqueObject(std::string type_id, std::string yaml, SourceText source);

  /// The entry as loaded (flow map text), children included.
  const std::string& yaml() const { return yaml_; }
  /// The entry's text in the file, when it could be isolated (see SourceText).
  const std::optional<SourceText>& source_text() const { return source_; }

 private:
  std::string_view do_type_id() const override { return type_id_; }
  std::vector<PropertyInfo> do_properties() const override { return {}; }
  PropertyValue do_get(std::string_view) const override { return 0.0; }
  Status do_set(std::string_view key, const PropertyValue&) override;
  Mesh do_tessellate() const override { return {}; }

  std::string type_id_;
  std::string yaml_;
  std::optional<SourceText> source_;
};

/// The placeholder a node holds, or nullptr.
const OpaqueObject* as_opaque(const Object3D& object);

}  // namespace ukms
