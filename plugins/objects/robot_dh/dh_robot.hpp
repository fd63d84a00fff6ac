#pragma once
// "robot.dh": a serial robot of any number of joints (1..kMaxJoints) given by its
// classic DH table (DESIGN.md section 6): A_i = Rz(theta + q) Tz(d) Tx(a) Rx(alpha),
// d + q for a prismatic joint. Link geometry comes from the DH parameters
// (dh_link_mesh). Values are in file units: mm and deg.

#include <string_view>
#include <vector>

#include "ukms/scene/robot.hpp"

namespace ukms::robot_dh {

class DhRobot final : public Robot {
 public:
  static constexpr std::string_view kTypeId = "robot.dh";
  /// A six-axis arm of typical proportions, so a new robot shows something useful.
  DhRobot();

 private:
  std::string_view do_type_id() const override { return kTypeId; }
  std::vector<PropertyInfo> do_family_properties() const override;
  PropertyValue do_family_get(std::string_view key) const override;
  Status do_family_set(std::string_view key, const PropertyValue& value) override;
  Mesh do_tessellate_link(int link) const override;

  /// Builds the chain from the stored values; nothing changes on error.
  Status rebuild(const std::vector<std::vector<double>>& dh, const PoseValue& base,
                 const PoseValue& tool, const std::vector<std::vector<double>>& joint_map);

  // As the file holds them: rows (type index, theta, d, a, alpha, min, max) in
  // deg/mm; joint map rows (sign, offset deg|mm); poses in mm/deg.
  std::vector<std::vector<double>> dh_;
  PoseValue base_, tool_;
  std::vector<std::vector<double>> joint_map_;
  double link_radius_ = 0.0;  ///< mm; 0 = automatic
};

}  // namespace ukms::robot_dh
