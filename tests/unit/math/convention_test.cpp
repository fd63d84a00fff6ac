#include <doctest/doctest.h>

#include <array>

#include "ukms/math/convention.hpp"

using namespace ukms;

namespace {

Matrix3 M(std::initializer_list<double> rows) {
  Matrix3 m;
  auto it = rows.begin();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = *it++;
  return m;
}

void check_round_trip(Convention c, const Pose& p) {
  const auto v = pose_to_values(c, p);
  const auto back = pose_from_values(c, v);
  REQUIRE(back);
  CHECK(pose_distance(*back, p).position_mm < 1e-9);
  CHECK(pose_distance(*back, p).orientation_rad < 1e-9);
}

}  // namespace

TEST_CASE("thesis convention: yaw 90 alone is a rotation about x (hand-computed)") {
  const double v[6] = {1, 2, 3, 90, 0, 0};
  const Pose p = *pose_from_values(Convention::thesis, v);
  CHECK(p.linear().isApprox(M({1, 0, 0, 0, 0, -1, 0, 1, 0}), 1e-12));
  CHECK(p.translation().isApprox(Vector3(1, 2, 3)));
}

TEST_CASE("thesis convention: R = Rx(yaw) Ry(pitch) Rz(roll), point 1 of case one") {
  // yaw -135, pitch 0, roll 90: eq. 5.2's rotation.
  const double v[6] = {0, 0, 0, -135, 0, 90};
  const Pose p = *pose_from_values(Convention::thesis, v);
  const double s = std::sqrt(0.5);
  CHECK(p.linear().isApprox(M({0, -1, 0, -s, 0, s, -s, 0, -s}), 1e-12));
}

TEST_CASE("fanuc-wpr: R = Rz(R) Ry(P) Rx(W) (hand-computed)") {
  // W = 90, P = 0, R = 90: Rz(90) Rx(90) = [[0,0,1],[1,0,0],[0,1,0]].
  const double v[6] = {0, 0, 0, 90, 0, 90};
  CHECK(pose_from_values(Convention::fanuc_wpr, v)->linear().isApprox(M({0, 0, 1, 1, 0, 0, 0, 1, 0}), 1e-12));
  const auto back = pose_to_values(Convention::fanuc_wpr, *pose_from_values(Convention::fanuc_wpr, v));
  CHECK(back[3] == doctest::Approx(90));
  CHECK(back[4] == doctest::Approx(0));
  CHECK(back[5] == doctest::Approx(90));
}

TEST_CASE("kuka-abc: A is about z first (hand-computed)") {
  // A = 0, B = 90, C = 0: flange x axis points down (-z).
  const double v[6] = {0, 0, 0, 0, 90, 0};
  const Pose p = *pose_from_values(Convention::kuka_abc, v);
  CHECK(p.linear().col(0).isApprox(Vector3(0, 0, -1), 1e-12));
}

TEST_CASE("abb-quat: w x y z, normalised, q1 >= 0") {
  const double v[7] = {0, 0, 0, 0, 0, 2, 0};  // 180 deg about y, not normalised
  const Pose p = *pose_from_values(Convention::abb_quat, v);
  CHECK(p.linear().isApprox(M({-1, 0, 0, 0, 1, 0, 0, 0, -1}), 1e-12));
  const auto q = pose_to_values(Convention::abb_quat, p);
  CHECK(q[4] == doctest::Approx(0));
  CHECK(q[5] == doctest::Approx(1));
  const double zero[7] = {0, 0, 0, 0, 0, 0, 0};
  CHECK_FALSE(pose_from_values(Convention::abb_quat, zero));
}

TEST_CASE("ur-rotvec: metres, radians, and right at 180 degrees") {
  const Pose p = make_pose(Vector3(400, 200, 300), M({1, 0, 0, 0, -1, 0, 0, 0, -1}));  // 180 about x
  const auto v = pose_to_values(Convention::ur_rotvec, p);
  CHECK(v[0] == doctest::Approx(0.4));
  CHECK(std::abs(v[3]) == doctest::Approx(kPi));
  CHECK(v[4] == doctest::Approx(0).epsilon(1e-12));
  CHECK(v[5] == doctest::Approx(0).epsilon(1e-12));
  check_round_trip(Convention::ur_rotvec, p);
  // 180 deg about (1, 1, 0)/sqrt2: the skew part of R vanishes, the axis must not.
  const Pose q = make_pose(Vector3::Zero(), Eigen::AngleAxisd(kPi, Vector3(1, 1, 0).normalized()).toRotationMatrix());
  check_round_trip(Convention::ur_rotvec, q);
}

TEST_CASE("gimbal lock: the rightmost rotation of the product is 0 and the pose is kept") {
  // Value index of the rightmost factor: roll (Rz) for thesis and staubli, W (Rx)
  // for fanuc-wpr, C (Rx) for kuka-abc.
  const std::pair<Convention, int> cases[] = {{Convention::thesis, 5}, {Convention::staubli, 5},
                                              {Convention::fanuc_wpr, 3}, {Convention::kuka_abc, 5}};
  for (auto [c, rightmost] : cases) {
    CAPTURE(to_string(c));
    // Middle angle exactly +-90 with both outer angles non-zero.
    for (double middle : {90.0, -90.0}) {
      const double v[6] = {10, 20, 30, 30, middle, 40};
      const Pose p = *pose_from_values(c, v);
      const auto out = pose_to_values(c, p);
      CHECK(out[4] == doctest::Approx(middle));
      CHECK(out[static_cast<std::size_t>(rightmost)] == doctest::Approx(0).epsilon(1e-9));
      check_round_trip(c, p);
    }
  }
}

TEST_CASE("every convention round-trips random poses") {
  std::srand(12345);  // fixed seed
  for (Convention c : all_conventions()) {
    CAPTURE(to_string(c));
    for (int i = 0; i < 200; ++i) {
      Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
      check_round_trip(c, make_pose(Vector3::Random() * 1000, q.toRotationMatrix()));
    }
  }
}

TEST_CASE("bad values are named") {
  const double v[5] = {0, 0, 0, 0, 0};
  auto r = pose_from_values(Convention::thesis, v);
  REQUIRE_FALSE(r);
  CHECK(r.error().message == "a thesis pose has 6 values, got 5");
  const double n[6] = {0, 0, 0, 0, std::nan(""), 0};
  auto r2 = pose_from_values(Convention::fanuc_wpr, n);
  REQUIRE_FALSE(r2);
  CHECK(r2.error().message == "pose value 'P' is not a finite number");
}
