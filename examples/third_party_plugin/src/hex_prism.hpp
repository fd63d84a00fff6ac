#pragma once
// acme.hex_prism: a hexagonal prism standing on its base, the example of an object
// type with two declared properties (across_flats and height, mm).
#include "ukms/scene/object.hpp"

namespace acme {

class HexPrism final : public ukms::Object3D {
 public:
  static constexpr std::string_view kTypeId = "acme.hex_prism";

 private:
  std::string_view do_type_id() const override { return kTypeId; }
  std::vector<ukms::PropertyInfo> do_properties() const override;
  ukms::PropertyValue do_get(std::string_view key) const override;
  ukms::Status do_set(std::string_view key, const ukms::PropertyValue& value) override;
  ukms::Mesh do_tessellate() const override;

  double across_flats_mm_ = 200.0;
  double height_mm_ = 100.0;
};

}  // namespace acme
