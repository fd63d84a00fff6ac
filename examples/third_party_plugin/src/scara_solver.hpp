#pragma once
// acme.scara_ik: the closed-form inverse kinematics of any RRPR SCARA chain
// (the acme.scara4 family, or a robot.dh with the same structure):
// rows R, R, P, R with alpha = 0, 180, 0, 0 deg, a1 > 0, a2 > 0, a3 = a4 = 0,
// any theta offsets and d values. Up to two solutions (right and left hand);
// the tool axis must be vertical, pointing down.
#include "ukms/solve/ik_solver.hpp"

namespace acme {

class ScaraSolver final : public ukms::IkSolver {
 public:
  static constexpr std::string_view kId = "acme.scara_ik";

 private:
  std::string_view do_id() const override { return kId; }
  std::string_view do_label() const override { return "ACME SCARA analytic (RRPR)"; }
  ukms::SolverKind do_kind() const override { return ukms::SolverKind::analytic; }
  ukms::Support do_supports(const ukms::Chain& chain) const override;
  ukms::IkResult do_solve(const ukms::Chain& chain, const ukms::Pose& base_T_tool,
                          const ukms::IkOptions& options) const override;
};

}  // namespace acme
