#pragma once
// An object type: a type id, declared properties, and a tessellation in the
// object's own frame (mm). The core's non-virtual wrappers validate every value
// against the declarations before do_set() sees it, and catch your exceptions.
#include "ukms/scene/object.hpp"

namespace my_plugin {

class MyObject final : public ukms::Object3D {
 public:
  static constexpr std::string_view kTypeId = "com.example.my_object";

 private:
  std::string_view do_type_id() const override { return kTypeId; }
  std::vector<ukms::PropertyInfo> do_properties() const override;
  ukms::PropertyValue do_get(std::string_view key) const override;
  ukms::Status do_set(std::string_view key, const ukms::PropertyValue& value) override;
  ukms::Mesh do_tessellate() const override;

  double size_mm_ = 100.0;
};

}  // namespace my_plugin
