#include "vector_sincos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace frictune::internal {
namespace {

// Units in the last place between a and the reference b (b's ulp).
double UlpsBetween(double a, double b) {
  const double magnitude = std::abs(b);
  const double ulp =
      std::nextafter(magnitude, std::numeric_limits<double>::infinity()) - magnitude;
  return std::abs(a - b) / ulp;
}

// Every count from none to several vectors of the widest width (8), so that whole vectors
// and every remainder run: within 2 ulp of the C library's sine and cosine (SLEEF's bound
// is 1 ulp, glibc's about as much), on angles of a ripple's range and beyond, and no
// value written past the n-th.
TEST(VectorSinCos, MatchesTheScalarSineAndCosineForEveryCount) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-2000.0, 2000.0);
  constexpr double kUntouched = -7.0;
  double worst = 0.0;
  for (int n = 0; n <= 27; ++n) {
    SCOPED_TRACE(n);
    std::vector<double> phase(n);
    for (double& x : phase) x = angle(rng);
    if (n > 2) {
      phase[0] = 0.0;
      phase[1] = M_PI / 2;
      phase[2] = -1e-300;
    }
    std::vector<double> sine(n + 8, kUntouched), cosine(n + 8, kUntouched);
    SinCos(phase.data(), n, sine.data(), cosine.data());
    for (int i = 0; i < n; ++i) {
      const double s = UlpsBetween(sine[i], std::sin(phase[i]));
      const double c = UlpsBetween(cosine[i], std::cos(phase[i]));
      EXPECT_LE(s, 2.0) << "sin(" << phase[i] << ")";
      EXPECT_LE(c, 2.0) << "cos(" << phase[i] << ")";
      worst = std::max({worst, s, c});
    }
    for (int i = n; i < n + 8; ++i) {
      EXPECT_EQ(sine[i], kUntouched);
      EXPECT_EQ(cosine[i], kUntouched);
    }
  }
  RecordProperty("worst_ulps", std::to_string(worst));
}

}  // namespace
}  // namespace frictune::internal
