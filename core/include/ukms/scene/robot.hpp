#pragma once
// A robot is an object type that also has a kinematic chain, joint values, link
// geometry, a home configuration and a preferred solver list (DESIGN.md section 2).
// A robot family plugin derives from Robot and sets the chain from its own
// properties (DH rows, the GPF wizard's selections, ...).

#include <optional>
#include <string>
#include <vector>

#include "ukms/kinematics/chain.hpp"
#include "ukms/scene/object.hpp"

namespace ukms {

class Robot : public Object3D {
 public:
  ~Robot() override;

  const Chain& chain() const;
  int dof() const { return chain().dof(); }

  /// Current joint values (rad or mm). Always chain().dof() entries.
  const JointVector& joints() const { return joints_; }
  /// Sets the joints: the size must match, every value finite. Values outside the
  /// limits are accepted (the pendant shows them); solvers and paths flag them.
  Status set_joints(const JointVector& q);

  const JointVector& home() const { return home_; }
  Status set_home(const JointVector& q);

  /// Per joint maximum speed (rad/s or mm/s) and acceleration (rad/s^2 or mm/s^2).
  const JointVector& max_speed() const { return max_speed_; }
  const JointVector& max_acceleration() const { return max_acceleration_; }

  /// Solver ids to try first, in order.
  const std::vector<std::string>& preferred_solvers() const { return preferred_solvers_; }

  /// Geometry of link i in frame i (i = 0: the base, in frame 0; i = dof: the flange).
  /// Plugin errors give an empty mesh.
  Mesh tessellate_link(int link) const;

  /// Defaults for joints that nobody configured: 180 deg/s and 720 deg/s^2 for a
  /// revolute joint, 1000 mm/s and 4000 mm/s^2 for a prismatic one.
  static double default_max_speed(JointType t);
  static double default_max_acceleration(JointType t);

 protected:
  Robot() = default;
  /// Installs a new chain (from the family's properties). When the dof changes the
  /// joints and home are reset to zero and speeds to the defaults.
  void set_chain(Chain chain);

 private:
  // Object3D: the common robot properties ("joints", "home", "max_speed",
  // "max_acceleration", "solvers") followed by the family's.
  std::vector<PropertyInfo> do_properties() const final;
  PropertyValue do_get(std::string_view key) const final;
  Status do_set(std::string_view key, const PropertyValue& value) final;
  Mesh do_tessellate() const final;  // every link, posed at the current joints, in the mount frame

  virtual std::vector<PropertyInfo> do_family_properties() const = 0;
  virtual PropertyValue do_family_get(std::string_view key) const = 0;
  virtual Status do_family_set(std::string_view key, const PropertyValue& value) = 0;
  virtual Mesh do_tessellate_link(int link) const = 0;

  std::optional<Chain> chain_;
  JointVector joints_, home_, max_speed_, max_acceleration_;
  std::vector<std::string> preferred_solvers_;
};

}  // namespace ukms
