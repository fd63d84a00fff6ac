// ukms::fast_atan2 against std::atan2: the IK kernels rely on it for every joint angle,
// in both builds they are compiled for (ukms/base/cpu_dispatch.hpp), so it must agree to
// a few ulp everywhere, keep std::atan2's quadrants and signed zeros, and never give NaN
// for finite input.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "ukms/math/fast_atan2.hpp"
#include "ukms/math/types.hpp"

using namespace ukms;

namespace {

// Distance in representable doubles (ulp) between two finite doubles.
std::int64_t ulp_distance(double a, double b) {
  auto ordered = [](double v) {
    std::int64_t i;
    std::memcpy(&i, &v, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

using Atan2 = double (*)(double, double);

// The largest ulp distance to std::atan2 over `count` points drawn by `draw(rng, y, x)`.
template <class Draw>
std::int64_t worst_ulp(Atan2 atan2_under_test, std::uint64_t seed, int count, Draw draw) {
  std::mt19937_64 rng(seed);
  std::int64_t worst = 0;
  for (int i = 0; i < count; ++i) {
    double y = 0, x = 0;
    draw(rng, y, x);
    const double f = atan2_under_test(y, x);
    REQUIRE_MESSAGE(std::isfinite(f), "y = " << y << ", x = " << x);
    const std::int64_t d = ulp_distance(f, std::atan2(y, x));
    if (d > worst) worst = d;
  }
  return worst;
}

constexpr std::uint64_t kSeed = 20261212;
// 2 ulp: the reduction's division and the base addition each round once; std::atan2 is
// within 1 ulp of the true value itself. At angles near pi one ulp is 4.4e-16 rad.
constexpr std::int64_t kMaxUlp = 2;

// fast_atan2 as each build of a UKMS_CPU_DISPATCH kernel compiles it: the x86-64-v3 one
// contracts its products into FMAs, which round differently.
double baseline_atan2(double y, double x) {
  return fast_atan2(y, x);
}
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
__attribute__((target("arch=x86-64-v3"))) double fma_atan2(double y, double x) {
  return fast_atan2(y, x);
}
#endif

struct Build {
  const char* name;
  Atan2 atan2;
};

// The builds this machine can run.
std::vector<Build> builds() {
  std::vector<Build> out{{"baseline", &baseline_atan2}};
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    out.push_back({"x86-64-v3", &fma_atan2});
#endif
  return out;
}

}  // namespace

TEST_CASE("fast_atan2: within 2 ulp of std::atan2 on random directions and magnitudes") {
  for (const Build& build : builds()) {
    CAPTURE(build.name);
    const Atan2 atan2_under_test = build.atan2;
    std::printf("fast_atan2 accuracy: seed %llu\n", static_cast<unsigned long long>(kSeed));
    std::uniform_real_distribution<double> angle(-kPi, kPi), exponent(-300, 300), unit(-1, 1);
    // Directions uniform in angle, lengths from 1e-300 to 1e300.
    CHECK(worst_ulp(atan2_under_test, kSeed, 1'000'000,
                    [&](std::mt19937_64& rng, double& y, double& x) {
                      const double a = angle(rng), r = std::pow(10.0, exponent(rng));
                      y = r * std::sin(a);
                      x = r * std::cos(a);
                    }) <= kMaxUlp);
    // Uniform in the square, as IK components are.
    CHECK(worst_ulp(atan2_under_test, kSeed + 1, 1'000'000,
                    [&](std::mt19937_64& rng, double& y, double& x) {
                      y = unit(rng);
                      x = unit(rng);
                    }) <= kMaxUlp);
    // Independent magnitudes: ratios from 1e-40 to 1e40 (near the axes).
    CHECK(worst_ulp(atan2_under_test, kSeed + 2, 500'000,
                    [&](std::mt19937_64& rng, double& y, double& x) {
                      y = unit(rng) * std::pow(10.0, 20 * unit(rng));
                      x = unit(rng) * std::pow(10.0, 20 * unit(rng));
                    }) <= kMaxUlp);
  }
}

TEST_CASE("fast_atan2: within 2 ulp at the sector boundaries pi/8 and 3pi/8 of every quadrant") {
  for (const Build& build : builds()) {
    CAPTURE(build.name);
    const Atan2 atan2_under_test = build.atan2;
    const double boundaries[] = {kPi / 8, 3 * kPi / 8};
    std::uniform_real_distribution<double> jitter(-1e-6, 1e-6);
    for (int quadrant = 0; quadrant < 4; ++quadrant)
      for (double b : boundaries) {
        const double centre = b + quadrant * kPi / 2 - kPi;
        CHECK(worst_ulp(atan2_under_test, kSeed + 3, 20'000,
                        [&](std::mt19937_64& rng, double& y, double& x) {
                          const double a = centre + jitter(rng);
                          y = std::sin(a);
                          x = std::cos(a);
                        }) <= kMaxUlp);
        // The exact ratio: y = tan(b) x.
        const double x = 0.75, y = std::tan(b) * x;
        CHECK(ulp_distance(atan2_under_test(y, x), std::atan2(y, x)) <= kMaxUlp);
      }
  }
}

TEST_CASE("fast_atan2: exact at the axes, with std::atan2's signed zeros and quadrants") {
  for (const Build& build : builds()) {
    CAPTURE(build.name);
    const Atan2 atan2_under_test = build.atan2;
    const double zeros[] = {0.0, -0.0};
    const double values[] = {1.0, -1.0, 1e-310, -1e-310, 123.25, -7e200, 5e-324};
    for (double z : zeros) {
      for (double v : values) {
        CHECK(same_bits(atan2_under_test(z, v), std::atan2(z, v)));  // 0, -0, pi, -pi
        CHECK(same_bits(atan2_under_test(v, z), std::atan2(v, z)));  // +-pi/2
      }
      for (double z2 : zeros) CHECK(same_bits(atan2_under_test(z, z2), std::atan2(z, z2)));
    }
    CHECK(atan2_under_test(1.0, 0.0) == kPi / 2);
    CHECK(atan2_under_test(-1.0, -0.0) == -kPi / 2);
    CHECK(atan2_under_test(0.0, -1.0) == kPi);
    CHECK(atan2_under_test(-0.0, -1.0) == -kPi);
    // The diagonals.
    CHECK(ulp_distance(atan2_under_test(1.0, 1.0), kPi / 4) == 0);
    CHECK(ulp_distance(atan2_under_test(-2.0, -2.0), -3 * kPi / 4) <= 1);
  }
}

TEST_CASE("fast_atan2: stays in [-pi, pi] for subnormal, huge and non-finite input") {
  for (const Build& build : builds()) {
    CAPTURE(build.name);
    const Atan2 atan2_under_test = build.atan2;
    std::mt19937_64 rng(kSeed + 4);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (int i = 0; i < 100'000; ++i) {
      const double y = unit(rng) * 1e-12, x = -1.0 + unit(rng) * 1e-300;  // near +-pi
      const double f = atan2_under_test(y, x);
      CHECK_MESSAGE((f >= -kPi && f <= kPi), "y = " << y << ", x = " << x);
    }
    // Subnormal and huge operands (|x| + |y| overflows: handed to std::atan2).
    const double odd[][2] = {{4e-320, 3e-320},
                             {-1e-310, 2e-310},
                             {1.7e308, 1.7e308},
                             {-1e308, 1.5e308},
                             {1e308, -1e-308}};
    for (const auto& p : odd)
      CHECK(ulp_distance(atan2_under_test(p[0], p[1]), std::atan2(p[0], p[1])) <= kMaxUlp);
    // Infinite input follows std::atan2; NaN stays NaN.
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(same_bits(atan2_under_test(inf, 1.0), std::atan2(inf, 1.0)));
    CHECK(same_bits(atan2_under_test(-inf, -inf), std::atan2(-inf, -inf)));
    CHECK(same_bits(atan2_under_test(2.0, -inf), std::atan2(2.0, -inf)));
    CHECK(std::isnan(atan2_under_test(std::nan(""), 1.0)));
    CHECK(std::isnan(atan2_under_test(1.0, std::nan(""))));
  }
}
