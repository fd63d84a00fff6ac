#include "gpf_ik.hpp"

#include <algorithm>
#include <cmath>

#include "ukms/math/fast_atan2.hpp"
#include "ukms/solve/ik_result.hpp"

namespace ukms::gpf {
namespace {

// Derivation (classic DH, A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i), K_i of eq. 3.1):
//
// Wrist centre. a4 = a5 = d5 = 0, so frames 4 and 5 share their origin Wc = o3 + d4 z3,
// and base_T_wrist = 0T5 Rz(theta6) = base_T_tool (Tz(d6) Tx(a6) Rx(alpha6) flange_T_tool)^-1.
//
// Arm. In frame 1, Wc = (X, Y, D) with D = d2 + K2 d3 and
//   (X, Y) = Rot(theta2) (a2 + u, K2 v),  u = a3 c3 + K3 d4 s3,  v = a3 s3 - K3 d4 c3,
// where (u, v) is Wc in frame 2 (v = y2(Wc)); u^2 + v^2 = a3^2 + d4^2 = L^2.
// Frame 1 in the base: x1 = (c1, s1, 0), y1 = (0, 0, K1), z1 = (K1 s1, -K1 c1, 0), so
//   Wc_xy = Rz(theta1) (a1 + X, -K1 D),   Wc_z = d1 + K1 Y.
// Joint 1: a1 + X = +-r with r^2 = |Wc_xy|^2 - D^2. Indicator A = sign((z1 x (Wc - o1)) . z0)
// = sign(K1 X), so the arm branch A takes a1 + X = A K1 r.
// Joint 3: rho^2 = X^2 + Y^2 = a2^2 + L^2 + 2 a2 u gives u = kappa; v = +-sqrt(L^2 - kappa^2).
// E = -A sign(K2 y2(Wc)) = -A sign(K2 v), so the elbow branch E takes v = -A E K2 w, w >= 0.
// With phi = atan2(K3 d4, a3): u = L cos(theta3 - phi), v = L sin(theta3 - phi), hence
// theta3 = phi + atan2(v, kappa): one atan2 serves both elbows (v = +-w).
// Joint 2: theta2 = atan2(Y, X) - atan2(K2 v, a2 + u); again one atan2 per sign of v.
// Every cos/sin the wrist needs comes from these products, never from cos()/sin().
//
// Wrist. Frame 3 in the base, theta23 = theta2 + K2 theta3:
//   x3 = (c1 c23, s1 c23, K1 s23), y3 = K1 K2 K3 (s1, -c1, 0), z3 = K2 K3 (c1 s23, s1 s23, -K1 c23).
// M = 3R0 base_R_wrist = Rz(theta4) Rx(alpha4) Rz(theta5) Rx(alpha5) Rz(theta6) has
//   m13 = K5 s5 c4, m23 = K5 s5 s4, m33 = -K4 K5 c5, m31 = K4 s5 c6, m32 = -K4 s5 s6.
// Indicator W = sign(s . y5) = sign(K6 c6) (sign(n . y5) = sign(s6) when c6 ~ 0), so the
// sign of s5 that gives W = +1 follows from m31 (or m32); W = -1 is the flip
// (theta4 + pi, -theta5, theta6 + pi), which costs no trigonometry.

constexpr double kTwoPi = 2.0 * kPi;
// |sin theta5| below which theta4 is numerically undetermined: theta4 = the seed's.
// The pose error of that choice is below 4e-10 rad.
constexpr double kWristFree = 1e-10;
// |sin theta5| below which theta6 is computed from theta4 (not independently), so their
// rounding errors cancel in the pose.
constexpr double kWristCoupled = 1e-5;
// Wrist centre this near the joint-1 axis (times the arm's size): theta1 = the seed's.
constexpr double kShoulderFree = 1e-10;
// The sign threshold of ukms::configuration() (unit-vector products).
constexpr double kSignEpsilon = 1e-9;

double square(double v) { return v * v; }

// DH theta (rad, within +-3 pi) to a joint value in (-pi, pi].
double to_joint(double theta, double offset) {
  double q = theta - offset;
  if (q > kPi) q -= kTwoPi;
  if (q > kPi) q -= kTwoPi;
  if (q <= -kPi) q += kTwoPi;
  if (q <= -kPi) q += kTwoPi;
  return q;
}

// theta + pi, kept in [-pi, pi].
double flip(double theta) { return theta > 0.0 ? theta - kPi : theta + kPi; }

Matrix3 rx_quarter(double k) {
  Matrix3 m;
  m << 1, 0, 0, 0, 0, -k, 0, k, 0;  // Rx(k * 90 deg), exactly
  return m;
}

struct WristAngles {
  double t4, t5, t6;
};

// theta6 that completes theta4 and theta5 to the wrist rotation M (slow path, near
// and at the wrist singularity).
double completing_theta6(const GpfModel& m, const Matrix3& M, double t4, double t5) {
  const Matrix3 r3_5 = rot_z(t4) * rx_quarter(m.k4) * rot_z(t5) * rx_quarter(m.k5);
  const Matrix3 n = r3_5.transpose() * M;
  return fast_atan2(n(1, 0), n(0, 0));
}

// The two wrist solutions of one arm solution: out[0] has W = +1, out[1] W = -1.
// Returns the singularity flags.
std::uint32_t solve_wrist(const GpfModel& m, const Matrix3& base_R_wrist, double c1, double s1,
                          double c23, double s23, const GpfSeed& seed, WristAngles out[2]) {
  const Vector3 x3(c1 * c23, s1 * c23, m.k1 * s23);
  const double k123 = m.k1 * m.k2 * m.k3, k23 = m.k2 * m.k3;
  const Vector3 y3(k123 * s1, -k123 * c1, 0.0);
  const Vector3 z3(k23 * c1 * s23, k23 * s1 * s23, -k23 * m.k1 * c23);
  const auto nw = base_R_wrist.col(0), sw = base_R_wrist.col(1), aw = base_R_wrist.col(2);
  const double m13 = x3.dot(aw), m23 = y3.dot(aw), m33 = z3.dot(aw);
  const double m31 = z3.dot(nw), m32 = z3.dot(sw);
  const double c5 = -m.k4 * m.k5 * m33;
  const double s5_abs = std::sqrt(m13 * m13 + m23 * m23);
  const std::uint32_t flags = s5_abs < kSingularFlag ? kWristSingular : 0u;

  auto full_m = [&] {
    Matrix3 M;
    M.row(0) = x3.transpose() * base_R_wrist;
    M.row(1) = y3.transpose() * base_R_wrist;
    M.row(2) = z3.transpose() * base_R_wrist;
    return M;
  };

  if (s5_abs >= kWristFree) {
    // sign(s5) of the W = +1 member.
    const double sigma = std::abs(m31) > kSignEpsilon * s5_abs ? (m.k4 * m.k6 * (m31 > 0 ? 1 : -1))
                                                               : -m.k4 * (m32 > 0 ? 1 : -1);
    const double t5 = fast_atan2(sigma * s5_abs, c5);
    const double t4 = fast_atan2(sigma * m.k5 * m23, sigma * m.k5 * m13);
    const double t6 = s5_abs >= kWristCoupled ? fast_atan2(-sigma * m.k4 * m32, sigma * m.k4 * m31)
                                              : completing_theta6(m, full_m(), t4, t5);
    out[0] = {t4, t5, t6};
    out[1] = {flip(t4), -t5, flip(t6)};
    return flags;
  }
  // Singular: only theta4 + theta6 (or their difference) is determined. theta4 stays at the
  // seed's value, theta5 is exactly 0 or 180 deg, theta6 takes the rest.
  const double t4 = wrap_angle(m.theta_offset[3] + seed.q4);
  const double t5 = c5 >= 0.0 ? 0.0 : kPi;
  const double t6 = completing_theta6(m, full_m(), t4, t5);
  const double s_y5 = m.k6 * std::cos(t6);
  const bool wrist_up = std::abs(s_y5) > kSignEpsilon ? s_y5 > 0 : std::sin(t6) > 0;
  const WristAngles member{t4, t5, t6}, twin{flip(t4), -t5, flip(t6)};
  out[0] = wrist_up ? member : twin;
  out[1] = wrist_up ? twin : member;
  return flags;
}

int thesis_index(int a, int e, int w) { return (w < 0 ? 4 : 0) + (a < 0 ? 2 : 0) + (e < 0 ? 1 : 0); }

}  // namespace

void solve(const GpfModel& m, const Pose& base_T_tool, const GpfSeed& seed, double reach_tolerance_mm,
           GpfSolutions& out) {
  out = GpfSolutions{};
  if (!std::isfinite(base_T_tool.matrix().topRows<3>().sum())) return;
  const double tol = std::max(0.0, reach_tolerance_mm);
  const Pose base_T_wrist = base_T_tool * m.tool_T_wrist;
  const Matrix3 R = base_T_wrist.linear();
  const Vector3 wc = base_T_wrist.translation();

  // Joint 1.
  const double D = m.shoulder_offset;
  const double rxy2 = wc.x() * wc.x() + wc.y() * wc.y();
  double r2 = rxy2 - D * D;
  if (r2 < 0.0) {
    const double gap = std::abs(D) - std::sqrt(rxy2);
    if (gap > tol) {
      for (int a = 0; a < 2; ++a) {
        out.limit[a] = ReachLimit::inside_shoulder;
        out.out_of_reach_mm[a] = gap;
      }
      return;
    }
    r2 = 0.0;
  }
  const double r = std::sqrt(r2);
  const std::uint32_t shoulder_flag = r < kSingularFlag * m.scale ? kShoulderSingular : 0u;
  double t1[2], c1[2], s1[2];
  if (rxy2 <= square(kShoulderFree * m.scale)) {
    // Wrist centre on the joint-1 axis (so D ~ 0): theta1 is free; keep the seed's.
    t1[0] = wrap_angle(m.theta_offset[0] + seed.q1);
    c1[0] = std::cos(t1[0]);
    s1[0] = std::sin(t1[0]);
    t1[1] = flip(t1[0]);
    c1[1] = -c1[0];
    s1[1] = -s1[0];
  } else {
    const double inv = 1.0 / rxy2;
    const int branches = D == 0.0 ? 1 : 2;  // without an offset, branch A = -1 is theta1 + pi
    for (int a = 0; a < branches; ++a) {
      const double mm = (a == 0 ? 1.0 : -1.0) * m.k1 * r, nn = -m.k1 * D;
      c1[a] = (wc.x() * mm + wc.y() * nn) * inv;
      s1[a] = (wc.y() * mm - wc.x() * nn) * inv;
      t1[a] = fast_atan2(s1[a], c1[a]);
    }
    if (branches == 1) {
      t1[1] = flip(t1[0]);
      c1[1] = -c1[0];
      s1[1] = -s1[0];
    }
  }

  // Joints 2 and 3 in the arm plane.
  const double Y = m.k1 * (wc.z() - m.d1);
  const double L = m.forearm, L2 = m.forearm_sq;
  const double reach_max = std::abs(m.a2) + L, reach_min = std::abs(std::abs(m.a2) - L);
  for (int a = 0; a < 2; ++a) {
    const int A = a == 0 ? 1 : -1;
    const double X = A * m.k1 * r - m.a1;
    const double rho2 = X * X + Y * Y;
    if (rho2 > square(reach_max + tol)) {
      out.limit[a] = ReachLimit::too_far;
      out.out_of_reach_mm[a] = std::sqrt(rho2) - reach_max;
      continue;
    }
    if (reach_min > tol && rho2 < square(reach_min - tol)) {
      out.limit[a] = ReachLimit::too_near;
      out.out_of_reach_mm[a] = reach_min - std::sqrt(rho2);
      continue;
    }
    const double kappa = std::clamp((rho2 - m.a2 * m.a2 - L2) / (2.0 * m.a2), -L, L);
    const double w = std::sqrt(std::max(0.0, L2 - kappa * kappa));
    const double P = m.a2 + kappa;
    const double gamma = fast_atan2(w, kappa);  // theta3 = phi +- gamma
    const double psi = fast_atan2(Y, X);
    const double beta = fast_atan2(w, P);       // atan2(K2 v, P) = +-beta
    std::uint32_t arm_flags = shoulder_flag | (w < kSingularFlag * L ? kElbowSingular : 0u);

    for (int e = 0; e < 2; ++e) {
      const int E = e == 0 ? 1 : -1;
      const double sigma = -A * E * m.k2;  // sign of v
      const double v = sigma * w;
      const double t3 = m.forearm_angle + sigma * gamma;
      double t2 = psi - m.k2 * sigma * beta;
      const double c3 = (m.a3 * kappa - m.k3 * m.d4 * v) / L2;
      const double s3 = (m.k3 * m.d4 * kappa + m.a3 * v) / L2;
      const double Q = m.k2 * v;
      const double nc = X * P + Y * Q, ns = Y * P - X * Q;
      const double norm2 = nc * nc + ns * ns;
      double c2 = 1.0, s2 = 0.0;
      std::uint32_t flags = arm_flags;
      if (norm2 > 0.0) {
        const double inv = 1.0 / std::sqrt(norm2);
        c2 = nc * inv;
        s2 = ns * inv;
      } else {
        // Wrist centre on joint 2's axis (|a2| = L, folded): theta2 is free; take 0.
        t2 = 0.0;
        flags |= kElbowSingular;
      }
      const double c23 = c2 * c3 - m.k2 * s2 * s3, s23 = s2 * c3 + m.k2 * c2 * s3;

      WristAngles wrist[2];
      flags |= solve_wrist(m, R, c1[a], s1[a], c23, s23, seed, wrist);
      for (int wi = 0; wi < 2; ++wi) {
        GpfSolution& s = out.solution[thesis_index(A, E, wi == 0 ? 1 : -1)];
        s.q[0] = to_joint(t1[a], m.theta_offset[0]);
        s.q[1] = to_joint(t2, m.theta_offset[1]);
        s.q[2] = to_joint(t3, m.theta_offset[2]);
        s.q[3] = to_joint(wrist[wi].t4, m.theta_offset[3]);
        s.q[4] = to_joint(wrist[wi].t5, m.theta_offset[4]);
        s.q[5] = to_joint(wrist[wi].t6, m.theta_offset[5]);
        s.flags = flags;
        s.valid = true;
        ++out.count;
      }
    }
  }
}

}  // namespace ukms::gpf
