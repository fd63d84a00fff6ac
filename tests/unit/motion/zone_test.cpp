// Zones between joint moves: the next move starts inside the zone, the motions add up,
// the cycle time drops by the overlap, and no joint exceeds its speed limit.
#include <doctest/doctest.h>

#include "fixture.hpp"
#include "test_chains.hpp"
#include "ukms/kinematics/forward.hpp"

using namespace ukms;
using namespace ukms::test;

namespace {

struct ThreeTargets {
  PlanarCell c;
  JointVector qa = joints_deg({30, 60, -40}), qb = joints_deg({70, 20, -10}), qc = joints_deg({100, 10, 30});
  ThreeTargets() {
    c.set_joints_deg(0, 90, 0);
    REQUIRE(c.arm().set("max_speed", std::vector<double>{180, 90, 360}));
    REQUIRE(c.arm().set("max_acceleration", std::vector<double>{720, 180, 1440}));
    const Chain& chain = c.arm().chain();
    c.target("A", forward_kinematics(chain, qa));
    c.target("B", forward_kinematics(chain, qb));
    c.target("C", forward_kinematics(chain, qc));
  }
};

}  // namespace

TEST_CASE("zones: a joint move blends into the next joint move while the tool is inside the zone") {
  ThreeTargets t;
  Path& path = t.c.path({{"A", MoveType::joint}, {"B", MoveType::joint}, {"C", MoveType::joint}});
  const PathSolution fine = t.c.solve(path);
  REQUIRE(fine.complete());
  path.moves[1].zone_mm = 200.0;
  const PathSolution zoned = t.c.solve(path);
  REQUIRE(zoned.complete());

  const double blend = zoned.segments[1].blend_s;
  CHECK(blend > 0.0);
  CHECK(zoned.segments[0].blend_s == 0.0);  // no zone on A
  CHECK(blend <= std::min(zoned.segments[1].profile.ramp_time, zoned.segments[2].profile.ramp_time) + 1e-12);
  CHECK(zoned.cycle_time_s == doctest::Approx(fine.cycle_time_s - blend).epsilon(1e-12));
  CHECK(zoned.segments[2].start_time_s == doctest::Approx(zoned.segments[1].start_time_s +
                                                          zoned.segments[1].duration_s - blend));
  CHECK(zoned.targets[1].explanation.find("zone 200 mm") != std::string::npos);
  // Same targets, same solutions; the path still ends exactly at C.
  for (int k = 0; k < 3; ++k) CHECK(zoned.targets[k].joints == fine.targets[k].joints);
  CHECK(joints_at(zoned, zoned.cycle_time_s).isApprox(fine.targets[2].joints, 1e-12));

  // Sampled every 0.5 ms: continuous, no joint above its speed limit, and the tool
  // rounds B inside the zone without stopping there.
  const Chain& chain = t.c.arm().chain();
  const Vector3 b = forward_kinematics(chain, t.qb).translation();
  const JointVector limit = t.c.arm().max_speed();
  const double dt = 5e-4;
  JointVector previous = joints_at(zoned, 0.0);
  double nearest_b = 1e9, slowest_near_b = 1e9;
  for (double time = dt; time <= zoned.cycle_time_s; time += dt) {
    const JointVector q = joints_at(zoned, time);
    const JointVector speed = (q - previous) / dt;
    for (int j = 0; j < 3; ++j) CHECK(std::abs(speed[j]) <= limit[j] * (1 + 1e-6));
    const double to_b = (forward_kinematics(chain, q).translation() - b).norm();
    nearest_b = std::min(nearest_b, to_b);
    if (to_b < 200.0) slowest_near_b = std::min(slowest_near_b, speed.norm());
    previous = q;
  }
  CHECK(nearest_b > 1.0);    // never reaches B itself: the corner is cut
  CHECK(nearest_b < 200.0);  // but passes inside its zone
  CHECK(slowest_near_b > 0.05);  // and keeps moving there (rad/s)
}

TEST_CASE("zones: no blending into or out of a linear move; zone 0 stops") {
  ThreeTargets t;
  Path& path = t.c.path({{"A", MoveType::joint}, {"B", MoveType::linear}, {"C", MoveType::joint}});
  path.moves[0].zone_mm = 200.0;
  path.moves[1].zone_mm = 200.0;
  const PathSolution s = t.c.solve(path);
  REQUIRE(s.complete());
  for (const SegmentMotion& m : s.segments) CHECK(m.blend_s == 0.0);
  double sum = 0.0;
  for (const SegmentMotion& m : s.segments) sum += m.duration_s;
  CHECK(s.cycle_time_s == doctest::Approx(sum).epsilon(1e-12));
}
