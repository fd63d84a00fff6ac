#pragma once
// The numbers of a chain that the GPF solution needs (thesis Table 3.3), taken
// from a Chain once, with the structure checked: the "K" signs of eq. 3.1 as exact
// +-1, the link lengths, the theta offsets, and the fixed transform from the
// wrist frame to the tool.

#include <string>

#include "ukms/base/expected.hpp"
#include "ukms/kinematics/chain.hpp"

namespace ukms::gpf {

/// A chain with the GPF structure. Lengths mm, angles rad.
struct GpfModel {
  // K1 = sin a1, K2 = cos a2, K3 = sin a3, K4 = sin a4, K5 = sin a5, K6 = cos a6.
  double k1 = -1, k2 = 1, k3 = 1, k4 = -1, k5 = 1, k6 = 1;
  double a1 = 0, a2 = 0, a3 = 0, d1 = 0, d4 = 0;
  /// Shoulder offset along z1: d2 + K2 d3.
  double shoulder_offset = 0;
  /// a3^2 + d4^2: squared length of the forearm, from the elbow (joint 3's axis)
  /// to the wrist centre, in the arm plane.
  double forearm_sq = 0;
  double forearm = 0;  ///< sqrt(forearm_sq)
  /// atan2(K3 d4, a3): the forearm's direction in frame 3 (half the sum of the
  /// two elbow solutions of theta3).
  double forearm_angle = 0;
  /// Characteristic length (mm) for relative tolerances: a1 + a2 + forearm + offsets.
  double scale = 1;
  /// theta offsets of the six rows, wrapped into (-pi, pi].
  double theta_offset[6] = {0, 0, 0, 0, 0, 0};
  /// The inverse of wrist_T_tool = Tz(d6) Tx(a6) Rx(alpha6) * flange_T_tool, where
  /// the wrist frame is frame 5 turned by theta6 (its origin is the wrist centre):
  /// base_T_wrist = base_T_tool * tool_T_wrist.
  Pose tool_T_wrist = Pose::Identity();
};

/// The model of a chain, or the reason it is not a GPF chain (naming the row and
/// the parameter), e.g. "DH row 4: a = 12 mm, the GPF model needs a4 = 0 (a spherical wrist)".
Expected<GpfModel> make_gpf_model(const Chain& chain);

}  // namespace ukms::gpf
