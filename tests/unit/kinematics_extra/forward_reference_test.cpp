// The fast forward kinematics (own sin/cos, column updates, tool folded in) equals
// the textbook product of 4x4 DH matrices with std::sin / std::cos to 1e-12, for
// every quadrant, large angles, prismatic joints, tools and every link frame.
#include <doctest/doctest.h>

#include <iostream>
#include <random>

#include "test_chains.hpp"
#include "ukms/kinematics/forward.hpp"

using namespace ukms;
using namespace ukms::test;

namespace {

Eigen::Matrix4d reference_dh(const DhRow& r, double q) {
  const double theta = r.type == JointType::revolute ? r.theta + q : r.theta;
  const double d = r.type == JointType::revolute ? r.d : r.d + q;
  Eigen::Matrix4d A;
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(r.alpha), sa = std::sin(r.alpha);
  A << ct, -st * ca, st * sa, r.a * ct,  //
      st, ct * ca, -ct * sa, r.a * st,   //
      0, sa, ca, d,                      //
      0, 0, 0, 1;
  return A;
}

std::vector<Eigen::Matrix4d> reference_frames(const Chain& chain, const JointVector& q) {
  std::vector<Eigen::Matrix4d> out{Eigen::Matrix4d::Identity()};
  for (int i = 0; i < chain.dof(); ++i) out.push_back(out.back() * reference_dh(chain.row(i), q[i]));
  out.push_back(out.back() * chain.flange_T_tool().matrix());
  return out;
}

// Rotation entries within 1e-12; positions within 1e-12 relative to the chain's size.
void check_close(const Pose& fast, const Eigen::Matrix4d& ref, double size) {
  CHECK((fast.linear() - ref.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((fast.translation() - ref.topRightCorner<3, 1>()).cwiseAbs().maxCoeff() < 1e-12 * size);
  CHECK(fast.matrix().row(3) == Eigen::RowVector4d(0, 0, 0, 1));
}

}  // namespace

TEST_CASE("forward kinematics equals the 4x4 DH product to 1e-12 (seed printed)") {
  constexpr std::uint32_t kSeed = 1212;
  std::cout << "FK vs reference: seed " << kSeed << "\n";
  std::mt19937 rng(kSeed);
  ChainSpec tooled = irb6400().spec();
  tooled.flange_T_tool = make_pose({10, -20, 150}, rot_x(0.3) * rot_z(-2.0));
  ChainSpec mixed = arcmate120il().spec();
  mixed.rows[2].type = JointType::prismatic;
  mixed.rows[2].min = -500;
  mixed.rows[2].max = 500;
  const Chain chains[] = {irb6400(), arcmate120il(), *Chain::create(tooled), *Chain::create(mixed)};
  for (const Chain& chain : chains) {
    for (int k = 0; k < 2000; ++k) {
      JointVector q(6);
      // Mostly joint-sized angles, sometimes many turns, sometimes huge (libm fallback).
      const double span = k % 10 == 0 ? 5000.0 : k % 97 == 0 ? 1e6 : 2 * kPi;
      for (int i = 0; i < 6; ++i)
        q[i] = chain.row(i).type == JointType::prismatic ? std::uniform_real_distribution<double>(-500, 500)(rng)
                                                         : std::uniform_real_distribution<double>(-span, span)(rng);
      const auto ref = reference_frames(chain, q);
      check_close(forward_kinematics(chain, q), ref.back(), 2000);
      check_close(forward_kinematics_flange(chain, q), ref[6], 2000);
      std::vector<Pose> frames;
      link_frames(chain, q, frames);
      REQUIRE(frames.size() == 8);
      for (std::size_t i = 0; i < frames.size(); ++i) check_close(frames[i], ref[i], 2000);
    }
  }
}

TEST_CASE("single DH transforms at the quadrant boundaries") {
  const Chain chain = irb6400();
  for (double deg = -720; deg <= 720; deg += 45) {
    CAPTURE(deg);
    const double q = deg_to_rad(deg);
    check_close(dh_transform(chain, 1, q), reference_dh(chain.row(1), q), 1000);
  }
  // Exactly on the axes: the same values libm gives (cos 90 deg = 6.1e-17, not 0).
  const Pose T = dh_transform(chain, 1, kPi / 2);
  CHECK(T.linear()(0, 0) == std::cos(kPi / 2));
  CHECK(T.linear()(1, 0) == std::sin(kPi / 2));
}
