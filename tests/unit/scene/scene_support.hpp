#pragma once
// A robot object type for scene tests (in-process; plugins are tested elsewhere),
// and an uncached world transform to compare the scene's cache with.
#include "test_chains.hpp"
#include "ukms/kinematics/forward.hpp"
#include "ukms/scene/robot.hpp"
#include "ukms/scene/scene.hpp"

namespace ukms::test {

class TestRobot final : public Robot {
 public:
  explicit TestRobot(Chain chain = irb6400()) { set_chain(std::move(chain)); }

 private:
  std::string_view do_type_id() const override { return "test.robot"; }
  std::vector<PropertyInfo> do_family_properties() const override { return {}; }
  PropertyValue do_family_get(std::string_view) const override { return 0.0; }
  Status do_family_set(std::string_view, const PropertyValue&) override { return Error{"none"}; }
  Mesh do_tessellate_link(int) const override { return {}; }
};

inline ObjectPtr group_at(const Pose& origin = Pose::Identity()) {
  auto g = std::make_unique<Group>();
  g->set_origin(origin);
  return g;
}

inline std::unique_ptr<TestRobot> robot_at(const Pose& origin = Pose::Identity()) {
  auto r = std::make_unique<TestRobot>();
  r->set_origin(origin);
  return r;
}

/// world_T_node computed from scratch: the definition the cache must agree with.
inline Pose uncached_world(const Scene& scene, NodeId id) {
  if (id == kRootNode) return scene.object(id).origin();
  const NodeId parent = scene.parent(id);
  Pose attachment = uncached_world(scene, parent);
  if (const int link = scene.parent_link(id); link != kObjectFrame) {
    const Robot& r = *as_robot(scene.object(parent));
    std::vector<Pose> frames;
    link_frames(r.chain(), r.joints(), frames);
    attachment = attachment * r.chain().mount_T_base() * frames[static_cast<std::size_t>(link)];
  }
  return attachment * scene.object(id).origin();
}

inline bool same_pose(const Pose& a, const Pose& b, double tol = 1e-9) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() <= tol;
}

}  // namespace ukms::test
