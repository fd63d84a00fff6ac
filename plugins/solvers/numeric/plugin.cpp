#include <memory>

#include "numeric_solver.hpp"
#include "ukms/plugin/abi.hpp"
#include "ukms/plugin/registrar.hpp"

namespace {

void register_numeric(ukms::PluginRegistrar& registrar) {
  registrar.add_solver(std::make_unique<ukms::numeric::NumericSolver>());
}

}  // namespace

UKMS_PLUGIN("ukms.solver.numeric", "1.0.0",
            "Numeric IK for any serial chain: damped least squares with limits and restarts",
            register_numeric)
