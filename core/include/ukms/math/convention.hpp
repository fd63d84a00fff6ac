#pragma once
// Poses as the numbers that pendants and robot languages show: x, y, z and three
// angles (or a quaternion, or a rotation vector), in every vendor's convention.
// The one place where angle conventions are defined (DESIGN.md section 2).

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "ukms/base/expected.hpp"
#include "ukms/math/types.hpp"

namespace ukms {

enum class Convention {
  thesis,     ///< x y z yaw pitch roll (mm, deg): R = Rx(yaw) Ry(pitch) Rz(roll)
  fanuc_wpr,  ///< x y z W P R (mm, deg): R = Rz(R) Ry(P) Rx(W)
  yaskawa,    ///< x y z Rx Ry Rz (mm, deg): R = Rz(Rz) Ry(Ry) Rx(Rx)
  kuka_abc,   ///< x y z A B C (mm, deg): R = Rz(A) Ry(B) Rx(C)
  abb_quat,   ///< x y z q1 q2 q3 q4 (mm; q = w x y z, normalised, q1 >= 0)
  ur_rotvec,  ///< x y z rx ry rz (m, rad): rotation vector, axis * angle, angle in [0, pi]
  staubli,    ///< x y z rx ry rz (mm, deg): R = Rx(rx) Ry(ry) Rz(rz)
};

/// The id used on the command line and in files: "thesis", "fanuc-wpr", "yaskawa",
/// "kuka-abc", "abb-quat", "ur-rotvec", "staubli".
std::string_view to_string(Convention c);
std::optional<Convention> parse_convention(std::string_view id);
std::span<const Convention> all_conventions();

/// Number of values a pose has in this convention: 7 for abb-quat, else 6.
int value_count(Convention c);
/// Names of the values, e.g. {"x", "y", "z", "W", "P", "R"}.
std::span<const std::string_view> value_names(Convention c);

/// The pose that the values describe. Fails (naming the value) on a wrong count,
/// a non-finite value, or a quaternion of zero length.
Expected<Pose> pose_from_values(Convention c, std::span<const double> values);

/// The values of a pose. Angles in (-180, 180] deg (ur-rotvec: rotation angle in
/// [0, pi] rad). In gimbal lock (middle angle at +-90 deg) the rightmost rotation of
/// the product (thesis: roll, fanuc-wpr: W, yaskawa: Rx, kuka-abc: C, staubli: rz) is
/// set to 0 and the leftmost takes the whole rotation about that axis.
std::vector<double> pose_to_values(Convention c, const Pose& pose);

/// A rotation matrix from three angles (rad) in the product order of the convention;
/// for the three-angle conventions only.
Matrix3 rotation_from_angles(Convention c, double first, double second, double third);

}  // namespace ukms
