#pragma once
// The robot model: immutable once built. Joint values live apart, in a JointVector,
// and the algorithms are free functions over (const Chain&, const JointVector&).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ukms/base/expected.hpp"
#include "ukms/kinematics/dh_row.hpp"
#include "ukms/kinematics/joint_vector.hpp"
#include "ukms/math/types.hpp"

namespace ukms {

/// How a controller numbers a joint: controller_value = sign * q + offset, where q is
/// the joint value of the DH model (rad or mm). sign is +1 or -1.
struct JointMapEntry {
  double sign = 1.0;
  double offset = 0.0;
};

/// Everything a Chain is made from. Frames: `mount` is the robot object's own frame
/// (its origin in the scene), `base` is DH frame 0 (the frame of target poses),
/// `flange` is DH frame n, `tool` the tool centre point.
struct ChainSpec {
  std::vector<DhRow> rows;
  Pose mount_T_base = Pose::Identity();
  Pose flange_T_tool = Pose::Identity();
  std::vector<JointMapEntry> joint_map;  ///< empty: identity for every joint
};

class Chain {
 public:
  /// Checks the spec: 1 to kMaxJoints rows, finite numbers, min <= max, joint map
  /// of the right size with signs +-1. The error names the row and field.
  static Expected<Chain> create(ChainSpec spec);

  int dof() const { return static_cast<int>(rows_.size()); }
  std::span<const DhRow> rows() const { return rows_; }
  const DhRow& row(int i) const { return rows_[static_cast<std::size_t>(i)]; }
  const Pose& mount_T_base() const { return mount_T_base_; }
  const Pose& flange_T_tool() const { return flange_T_tool_; }
  std::span<const JointMapEntry> joint_map() const { return joint_map_; }

  /// cos and sin of row i's alpha, computed once.
  double cos_alpha(int i) const { return cos_alpha_[static_cast<std::size_t>(i)]; }
  double sin_alpha(int i) const { return sin_alpha_[static_cast<std::size_t>(i)]; }

  /// Joint values (q) to controller values and back, through the joint map.
  JointVector to_controller(const JointVector& q) const;
  JointVector from_controller(const JointVector& controller) const;

  /// Index of the first joint outside [min - tol, max + tol], or -1 if none.
  int first_joint_outside_limits(const JointVector& q, double tolerance = 1e-9) const;

  /// The same chain with another tool (flange_T_tool).
  Chain with_tool(const Pose& flange_T_tool) const;

  const ChainSpec& spec() const { return spec_; }

  /// Equal for two chains only when one is a copy of the other (so they are equal in
  /// every respect: a chain never changes). Lets solvers cache what they derive from
  /// a chain (a model, whether they serve it) without comparing DH tables. Never 0.
  std::uint64_t model_id() const { return model_id_; }

 private:
  Chain() = default;
  std::uint64_t model_id_ = 0;
  ChainSpec spec_;
  std::vector<DhRow> rows_;
  std::vector<double> cos_alpha_, sin_alpha_;
  std::vector<JointMapEntry> joint_map_;
  Pose mount_T_base_ = Pose::Identity();
  Pose flange_T_tool_ = Pose::Identity();
};

}  // namespace ukms
