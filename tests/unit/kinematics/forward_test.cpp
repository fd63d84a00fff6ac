#include <doctest/doctest.h>

#include "test_chains.hpp"
#include "ukms/kinematics/forward.hpp"
#include "ukms/math/convention.hpp"

using namespace ukms;
using namespace ukms::test;

namespace {

// Compares to the digits the thesis prints: each entry within `tol`.
void check_matrix(const Pose& T, const double (&expected)[3][4], double rot_tol, double pos_tol) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) CHECK(T.matrix()(r, c) == doctest::Approx(expected[r][c]).epsilon(0).scale(1).epsilon(rot_tol));
    CHECK(std::abs(T.matrix()(r, 3) - expected[r][3]) <= pos_tol);
  }
}

}  // namespace

TEST_CASE("eq. 5.1: IRB6400 home matrix") {
  const Pose T = forward_kinematics(irb6400(), joints_deg({0, 90, 0, 0, 0, 0}));
  const double expected[3][4] = {{0, 0, 1, 1688}, {0, 1, 0, 0}, {-1, 0, 0, 2075}};
  check_matrix(T, expected, 1e-12, 1e-9);
}

TEST_CASE("eq. 5.2: IRB6400 point 1, solution 8 reaches the point") {
  const Pose T = forward_kinematics(irb6400(), joints_deg({-29.496, 111.411, 23.982, 39.583, 74.994, -140.743}));
  // Printed to 4 decimals (rotation) and to 0.1 mm (position, from 3-decimal joints).
  const double expected[3][4] = {
      {0, -1, 0, 1399.5}, {-0.7071, 0, 0.7071, -650.25}, {-0.7071, 0, -0.7071, 875.5}};
  check_matrix(T, expected, 1e-4, 0.1);
}

TEST_CASE("eq. 5.3: ARC Mate 120iL home matrix") {
  const Pose T = forward_kinematics(arcmate120il(), joints_deg({0, -90, 180, 0, 0, 0}));
  const double expected[3][4] = {{0, 0, -1, 1113}, {0, -1, 0, 0}, {-1, 0, 0, 1575}};
  check_matrix(T, expected, 1e-12, 1e-9);
}

TEST_CASE("eq. 5.4: ARC Mate 120iL point 2, solution 7") {
  const Pose T = forward_kinematics(arcmate120il(), joints_deg({11.169, -88.598, -178.581, 90.086, -11.168, -45.081}));
  const double expected[3][4] = {
      {0, 0, -1, 1113}, {-0.7071, -0.7071, 0, 200}, {-0.7071, 0.7071, 0, 1575.06}};
  check_matrix(T, expected, 2e-3, 0.1);
}

TEST_CASE("point 1 of case study one is Rx(yaw) Ry(pitch) Rz(roll) in the thesis convention") {
  const double v[6] = {1399.5, -650.25, 875.5, -135, 0, 90};
  const Pose target = *pose_from_values(Convention::thesis, v);
  const Pose T = forward_kinematics(irb6400(), joints_deg({-29.496044, 111.410835, 23.982050, 39.582520, 74.993484, -140.742645}));
  CHECK(pose_distance(T, target).position_mm < 0.01);
  CHECK(pose_distance(T, target).orientation_rad < 1e-5);
}

TEST_CASE("link frames end with the flange and the tool") {
  ChainSpec s = irb6400().spec();
  s.flange_T_tool = make_pose(Vector3(0, 0, 150));
  const Chain chain = *Chain::create(s);
  const JointVector q = joints_deg({10, 80, -5, 20, 30, 40});
  std::vector<Pose> frames;
  link_frames(chain, q, frames);
  REQUIRE(frames.size() == 8);
  CHECK(frames[0].isApprox(Pose::Identity()));
  CHECK(frames[6].isApprox(forward_kinematics_flange(chain, q)));
  CHECK(frames[7].isApprox(forward_kinematics(chain, q)));
  CHECK((frames[7].translation() - frames[6].translation()).norm() == doctest::Approx(150));
}

TEST_CASE("prismatic joints add their value to d") {
  ChainSpec s;
  s.rows = {{JointType::prismatic, 0, 100, 0, 0, 0, 500}};
  const Chain chain = *Chain::create(s);
  JointVector q(1);
  q << 42;
  CHECK(forward_kinematics(chain, q).translation().z() == doctest::Approx(142));
}
