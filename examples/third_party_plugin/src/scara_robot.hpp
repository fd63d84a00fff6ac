#pragma once
// acme.scara4: a 4-axis SCARA robot family (RRPR). The user enters the column
// height, the two arm lengths, the quill stroke and the flange length; the DH
// table is generated from them:
//
//   joint  type       theta  d              a      alpha   limits
//   1      revolute   0      column_height  link1  0       +-132 deg
//   2      revolute   0      0              link2  180     +-145 deg
//   3      prismatic  0      0 (+ q3)       0      0       0 .. stroke mm (down)
//   4      revolute   0      flange_length  0      0       +-360 deg
//
// Frame 0 is on the floor under joint 1, z up; from joint 2 on, z points down, so
// q3 lowers the quill and the flange faces the floor.
#include "ukms/scene/robot.hpp"

namespace acme {

struct ScaraDimensions {
  double column_height_mm = 400.0;
  double link1_mm = 325.0;
  double link2_mm = 275.0;
  double stroke_mm = 200.0;
  double flange_length_mm = 50.0;
};

/// The chain of a SCARA with these dimensions, or an error naming the dimension.
ukms::Expected<ukms::Chain> make_scara_chain(const ScaraDimensions& d);

class ScaraRobot final : public ukms::Robot {
 public:
  static constexpr std::string_view kTypeId = "acme.scara4";
  ScaraRobot();

 private:
  std::string_view do_type_id() const override { return kTypeId; }
  std::vector<ukms::PropertyInfo> do_family_properties() const override;
  ukms::PropertyValue do_family_get(std::string_view key) const override;
  ukms::Status do_family_set(std::string_view key, const ukms::PropertyValue& value) override;
  ukms::Mesh do_tessellate_link(int link) const override;

  ScaraDimensions dims_;
};

}  // namespace acme
