#include <doctest/doctest.h>

#include "fixture.hpp"
#include "ukms/kinematics/forward.hpp"
#include "ukms/motion/trapezoid.hpp"

using namespace ukms;
using namespace ukms::test;

TEST_CASE("trapezoid: cruise phase when the distance allows the speed limit") {
  const TrapezoidProfile p = make_trapezoid(2.0, 1.0, 4.0);  // ramps of 0.25 s and 0.125 each
  CHECK(p.duration == doctest::Approx(2.0 / 1.0 + 1.0 / 4.0));
  CHECK(p.ramp_time == doctest::Approx(0.25));
  CHECK(p.position(p.ramp_time) == doctest::Approx(0.125));
  CHECK(p.position(p.duration) == doctest::Approx(2.0));
  CHECK(p.speed(1.0) == doctest::Approx(1.0));
}

TEST_CASE("trapezoid: triangle when the distance is short") {
  const TrapezoidProfile p = make_trapezoid(0.1, 1.0, 4.0);  // v^2/a = 0.25 > 0.1
  CHECK(p.duration == doctest::Approx(2.0 * std::sqrt(0.1 / 4.0)));
  CHECK(p.peak_speed < 1.0);
  CHECK(p.position(0.5 * p.duration) == doctest::Approx(0.05));
  CHECK(make_trapezoid(0.0, 1.0, 1.0).duration == 0.0);
}

TEST_CASE("joint move: the cycle time equals the analytic trapezoid time") {
  PlanarCell c;
  c.set_joints_deg(0, 90, 0);
  // Limits per joint: 180, 90, 360 deg/s and 720, 180, 1440 deg/s^2.
  JointVector v(3), a(3);
  v << deg_to_rad(180), deg_to_rad(90), deg_to_rad(360);
  a << deg_to_rad(720), deg_to_rad(180), deg_to_rad(1440);
  REQUIRE(c.arm().set("max_speed", std::vector<double>{180, 90, 360}));
  REQUIRE(c.arm().set("max_acceleration", std::vector<double>{720, 180, 1440}));
  CHECK(c.arm().max_speed().isApprox(v));

  // Target: q = (30, 60, -40) deg from (0, 90, 0): moves of 30, 30 and 40 deg.
  JointVector goal(3);
  goal << deg_to_rad(30), deg_to_rad(60), deg_to_rad(-40);
  c.target("P", forward_kinematics(c.arm().chain(), goal));
  SUBCASE("full speed") {
    const PathSolution s = c.solve(c.path({{"P", MoveType::joint}}, 100.0));
    REQUIRE(s.complete());
    CHECK(s.targets[0].joints.isApprox(goal, 1e-9));
    // Normalised limits: speed min(180/30, 90/30, 360/40) = 3 /s, accel min(720/30,
    // 180/30, 1440/40) = 6 /s^2; 1 < 3^2/6, so a triangle: T = 2 sqrt(1/6).
    const double expected = 2.0 * std::sqrt(1.0 / 6.0);
    CHECK(s.cycle_time_s == doctest::Approx(expected).epsilon(1e-12));
    // Every joint arrives at once, on the straight joint-space line.
    const JointVector mid = joints_at(s, 0.5 * expected);
    const JointVector start = s.start_joints;
    CHECK((mid - start).normalized().isApprox((goal - start).normalized(), 1e-9));
  }
  SUBCASE("25 percent speed scales the speed limits") {
    const PathSolution s = c.solve(c.path({{"P", MoveType::joint}}, 25.0));
    // Speed 0.75 /s, accel 6 /s^2: T = 1/0.75 + 0.75/6.
    CHECK(s.cycle_time_s == doctest::Approx(1.0 / 0.75 + 0.75 / 6.0).epsilon(1e-12));
  }
  SUBCASE("a short move is a triangle") {
    JointVector near = c.arm().joints();
    near[1] += deg_to_rad(2.0);  // 2 deg of joint 2: 2/90 < 90^2/180 deg
    c.target("Q", forward_kinematics(c.arm().chain(), near));
    const PathSolution s = c.solve(c.path({{"Q", MoveType::joint}}));
    CHECK(s.cycle_time_s == doctest::Approx(2.0 * std::sqrt(2.0 / 180.0)).epsilon(1e-9));
  }
}
