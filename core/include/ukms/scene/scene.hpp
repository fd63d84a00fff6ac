#pragma once
// The scene graph (thesis 4.3.3): a tree of named nodes, each owning one object.
// Attachment: a child moves with its parent (or with one link of a parent robot);
// a group is a node of type "group". World transforms are cached and recomputed
// when an object on the way to the root changed (object revisions act as dirty
// flags). The invariants (a tree, unique names) are kept by the methods.
// Not thread-safe: one thread edits and reads a scene.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "ukms/base/expected.hpp"
#include "ukms/scene/object.hpp"

namespace ukms {

using NodeId = std::uint32_t;
inline constexpr NodeId kRootNode = 0;
/// parent_link value for "attached to the parent object's own frame".
inline constexpr int kObjectFrame = -1;

class Scene {
 public:
  Scene();  ///< a scene with just the root group, named "world"
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;

  /// Adds an object under `parent`. `name` must be unique and non-empty;
  /// `parent_link` is kObjectFrame or, for a robot parent, a link 0..dof+1
  /// (dof + 1 = the tool). The object's origin is parent_T_object.
  Expected<NodeId> add(ObjectPtr object, std::string name, NodeId parent = kRootNode,
                       int parent_link = kObjectFrame);
  /// Removes the node and its whole subtree. The root cannot be removed.
  Status remove(NodeId node);
  /// Moves `node` under `new_parent` (attach; kRootNode detaches). Refuses cycles.
  /// With keep_world_pose the origin is changed so the object does not move.
  Status attach(NodeId node, NodeId new_parent, int parent_link = kObjectFrame,
                bool keep_world_pose = true);
  Status rename(NodeId node, std::string name);
  /// Puts `node` at `index` among its siblings (file order, tree view order).
  Status reorder(NodeId node, std::size_t index);
  /// Takes the object out of the node and puts another in (undo, type change).
  ObjectPtr replace_object(NodeId node, ObjectPtr object);

  bool contains(NodeId node) const;
  std::optional<NodeId> find(std::string_view name) const;
  const std::string& name(NodeId node) const;
  Object3D& object(NodeId node);
  const Object3D& object(NodeId node) const;
  NodeId parent(NodeId node) const;
  int parent_link(NodeId node) const;
  std::span<const NodeId> children(NodeId node) const;
  /// Every node but the root, parents before children, siblings in order.
  std::vector<NodeId> preorder() const;
  /// Number of nodes, root excluded.
  std::size_t size() const { return live_count_; }
  /// Changes with every change of the tree (add, remove, attach, rename, reorder,
  /// replace_object, a move into this scene) and differs between scenes. Equal to a
  /// value seen before, with Object3D::change_count() equal too: nothing changed.
  std::uint64_t revision() const { return revision_; }

  /// world_T_object of a node (mm). Cached; recomputed along the path to the root
  /// only where an object's revision changed.
  const Pose& world_T_node(NodeId node) const;
  /// The frame children with this parent_link hang from: world_T_object for
  /// kObjectFrame, else world_T_link for a robot.
  Pose world_T_attachment(NodeId node, int link) const;

  /// Pose of `node` in the base frame (DH frame 0) of `robot`: what targets,
  /// solvers and exporters work in.
  Pose base_T_node(NodeId robot, NodeId node) const;

  /// `base` if unused, else "base 1", "base 2", ...
  std::string unique_name(std::string_view base) const;

 private:
  struct Node;
  Node& node(NodeId id);
  const Node& node(NodeId id) const;
  bool is_ancestor(NodeId maybe_ancestor, NodeId node) const;
  void remove_subtree(NodeId id);

  std::vector<std::unique_ptr<Node>> nodes_;  // index = NodeId; null = removed
  std::unordered_map<std::string, NodeId> by_name_;
  std::size_t live_count_ = 0;
  mutable std::uint64_t stamp_counter_ = 0;
  std::uint64_t revision_ = 0;
  void changed();  ///< a new revision
};

/// The robot that a node is, or nullptr.
class Robot;
const Robot* as_robot(const Object3D& object);
Robot* as_robot(Object3D& object);

}  // namespace ukms
