#include "ukms/export/point_table.hpp"

namespace ukms {
namespace {

bool same(const ProgramPoint& p, bool joint_form, const Pose& pose, const JointVector& q) {
  if (p.joint_form != joint_form || p.q.size() != q.size()) return false;
  if ((p.q - q).cwiseAbs().maxCoeff() > 1e-9) return false;
  return (p.pose.matrix() - pose.matrix()).cwiseAbs().maxCoeff() <= 1e-9;
}

}  // namespace

std::size_t PointTable::intern(std::string_view text, bool joint_form, const Pose& pose,
                               const JointVector& q) {
  std::string key(text);
  key.push_back(joint_form ? 'J' : 'C');
  auto& candidates = by_text_[key];
  for (std::size_t i : candidates)
    if (same(points_[i], joint_form, pose, q)) return i;
  ProgramPoint p;
  p.name = names_.make(text);
  p.joint_form = joint_form;
  p.pose = pose;
  p.q = q;
  points_.push_back(std::move(p));
  candidates.push_back(points_.size() - 1);
  return points_.size() - 1;
}

}  // namespace ukms
