#pragma once
// The parameterised solids of the thesis' geometry menu (4.2.4): cube, cylinder,
// cone, sphere, and a coordinate frame. Every solid is centred on its origin (the
// centre of its bounding box; thesis 5.3.2 places the cube by its centre), its
// axis along its own z. Sizes in mm.

#include <string_view>

#include "ukms/scene/object.hpp"

namespace ukms::primitives {

/// A box: width along x, depth along y, height along z (legacy C3dObjectCube).
class Cube final : public Object3D {
 public:
  static constexpr std::string_view kTypeId = "cube";
  Cube();

 private:
  std::string_view do_type_id() const override { return kTypeId; }
  std::vector<PropertyInfo> do_properties() const override;
  PropertyValue do_get(std::string_view key) const override;
  Status do_set(std::string_view key, const PropertyValue& value) override;
  Mesh do_tessellate() const override;

  double width_ = 200, depth_ = 200, height_ = 200;
};

/// A frustum along z, centred: base radius at z = -height/2, top radius at +height/2.
/// The cylinder (equal radii) and the cone (top radius 0 by default) share it.
class Frustum : public Object3D {
 protected:
  Frustum(double base_radius, double top_radius, double height)
      : base_radius_(base_radius), top_radius_(top_radius), height_(height) {}
  double base_radius_, top_radius_, height_;
  long long segments_ = 0;  ///< 0: chosen from the radius

  Mesh frustum_mesh() const;
};

class Cylinder final : public Frustum {
 public:
  static constexpr std::string_view kTypeId = "cylinder";
  Cylinder();

 private:
  std::string_view do_type_id() const override { return kTypeId; }
  std::vector<PropertyInfo> do_properties() const override;
  PropertyValue do_get(std::string_view key) const override;
  Status do_set(std::string_view key, const PropertyValue& value) override;
  Mesh do_tessellate() const override { return frustum_mesh(); }
};

class Cone final : public Frustum {
 public:
  static constexpr std::string_view kTypeId = "cone";
  Cone();

 private:
  std::string_view do_type_id() const override { return kTypeId; }
  std::vector<PropertyInfo> do_properties() const override;
  PropertyValue do_get(std::string_view key) const override;
  Status do_set(std::string_view key, const PropertyValue& value) override;
  Mesh do_tessellate() const override { return frustum_mesh(); }
};

class Sphere final : public Object3D {
 public:
  static constexpr std::string_view kTypeId = "sphere";
  Sphere();

 private:
  std::string_view do_type_id() const override { return kTypeId; }
  std::vector<PropertyInfo> do_properties() const override;
  PropertyValue do_get(std::string_view key) const override;
  Status do_set(std::string_view key, const PropertyValue& value) override;
  Mesh do_tessellate() const override;

  double radius_ = 100;
  long long segments_ = 0;
};

/// Three axis lines (x, y, z) from the origin: a user frame, a fixture datum.
class CoordinateFrame final : public Object3D {
 public:
  static constexpr std::string_view kTypeId = "frame";
  CoordinateFrame();

 private:
  std::string_view do_type_id() const override { return kTypeId; }
  std::vector<PropertyInfo> do_properties() const override;
  PropertyValue do_get(std::string_view key) const override;
  Status do_set(std::string_view key, const PropertyValue& value) override;
  Mesh do_tessellate() const override;

  double axis_length_ = 200;
};

}  // namespace ukms::primitives
