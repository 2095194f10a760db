// The exp written over lanes (core/common/LaneMath.h) against libm, in the scalar lane (the AVX2
// lane's equality with it is tested through the classifier, MixtureClassifier.ManyAtOnce...).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/Lane1.h"
#include "core/common/LaneMath.h"

namespace lidarscope::core::lanes {
namespace {

TEST(LaneMath, ExpIsWithinTwoUlpOfLibmOverItsDomain) {
  double worst = 0.0;
  double worstAt = 0.0;
  for (int i = 0; i <= 700000; ++i) {
    const double d = -0.001 * i - 1e-7 * (i % 7);  // not only multiples of the step
    const double ours = expNonPositive(Lane1(d)).v;
    const double exact = std::exp(d);
    const double ulps = std::fabs(ours - exact) / (exact * std::numeric_limits<double>::epsilon());
    if (ulps > worst) {
      worst = ulps;
      worstAt = d;
    }
  }
  EXPECT_LE(worst, 2.0) << "at d = " << worstAt;
  EXPECT_EQ(expNonPositive(Lane1(0.0)).v, 1.0);
  EXPECT_EQ(expNonPositive(Lane1(-std::log(2.0) * 10)).v, std::ldexp(1.0, -10)) << "2^-10 exactly";
}

TEST(LaneMath, PowerOfTwoAndRoundingTiesToEven) {
  EXPECT_EQ(powerOfTwo(Lane1(-1022.0)).v, std::numeric_limits<double>::min());
  EXPECT_EQ(powerOfTwo(Lane1(0.0)).v, 1.0);
  EXPECT_EQ(powerOfTwo(Lane1(5.0)).v, 32.0);
  EXPECT_EQ(roundOf(Lane1(2.5)).v, 2.0);
  EXPECT_EQ(roundOf(Lane1(-3.5)).v, -4.0);
  EXPECT_EQ(roundOf(Lane1(-0.4)).v, 0.0);
}

}  // namespace
}  // namespace lidarscope::core::lanes
