// The SDK's IK conformance suite against the ACME SCARA solver, for the family's
// default dimensions, a long-arm variant and a chain with theta offsets and a tool.
// Exit 0 when every check passes; each failure is printed.
#include <cstdio>

#include "scara_robot.hpp"
#include "scara_solver.hpp"
#include "ukms/sdk/ik_conformance.hpp"

int main() {
  const acme::ScaraSolver solver;
  std::vector<ukms::Chain> chains;
  chains.push_back(*acme::make_scara_chain({}));
  chains.push_back(*acme::make_scara_chain({.column_height_mm = 900, .link1_mm = 600, .link2_mm = 550,
                                            .stroke_mm = 400, .flange_length_mm = 120}));
  ukms::ChainSpec offsets = chains.front().spec();
  offsets.rows[0].theta = 0.25;
  offsets.rows[3].theta = -0.5;
  offsets.flange_T_tool = ukms::make_pose({25, 0, 140}, ukms::rot_z(0.7));
  chains.push_back(*ukms::Chain::create(offsets));
  int failed = 0;
  for (const ukms::Chain& chain : chains) {
    for (const std::string& failure : ukms::sdk::check_ik_solver(solver, chain)) {
      std::printf("FAIL %s\n", failure.c_str());
      ++failed;
    }
  }
  std::printf("%s: %d failure(s) on %zu chains\n", failed ? "conformance FAILED" : "conformance passed", failed,
              chains.size());
  return failed ? 1 : 0;
}
