#pragma once
// Chains, targets and the loaded numeric solver for the numeric solver's tests.

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "robot_chains.hpp"
#include "ukms/kinematics/forward.hpp"
#include "ukms/plugin/registry.hpp"

namespace ukms::test {

/// The numeric solver plugin, loaded from the build tree like any third-party plugin.
struct NumericPlugin {
  Registry registry;
  const IkSolver* solver = nullptr;
  NumericPlugin() {
    const PluginRecord& r =
        registry.load(std::filesystem::path(UKMS_PLUGIN_DIR) / "ukms-solver-numeric.so");
    REQUIRE_MESSAGE(r.state == PluginState::loaded, r.reason);
    solver = registry.solver("numeric");
    REQUIRE(solver != nullptr);
  }
};

/// FK of q matches the target within the tolerances of the options.
inline bool reaches(const Chain& chain, const JointVector& q, const Pose& target,
                    double position_mm = 1e-3, double orientation_rad = 1e-6) {
  const PoseDistance d = pose_distance(forward_kinematics(chain, q), target);
  return d.position_mm <= position_mm && d.orientation_rad <= orientation_rad;
}

}  // namespace ukms::test
