// hat / vee properties.
#include <gtest/gtest.h>

#include "so3_samples.hpp"
#include "tf/math/so3.hpp"

namespace tf::math {
namespace {

TEST(So3HatVee, HatIsCrossProductAndSkew) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int k = 0; k < 10000; ++k) {
    const Vec3 a(u(rng), u(rng), u(rng));
    const Vec3 b(u(rng), u(rng), u(rng));
    const Mat3 A = hat(a);
    EXPECT_LT((A * b - a.cross(b)).norm(), 1e-12);
    EXPECT_EQ((A + A.transpose()).norm(), 0.0);
    EXPECT_EQ((vee(A) - a).norm(), 0.0);
  }
}

TEST(So3HatVee, VeeTakesSkewPartOfGeneralMatrix) {
  // vee(M) == vee((M - M^T)/2): the symmetric part is ignored.
  Mat3 M;
  M << 1.0, 2.0, 3.0,
       4.0, 5.0, 6.0,
       7.0, 8.0, 9.0;
  const Vec3 expected(0.5 * (8.0 - 6.0), 0.5 * (3.0 - 7.0), 0.5 * (4.0 - 2.0));
  EXPECT_EQ((vee(M) - expected).norm(), 0.0);
}

}  // namespace
}  // namespace tf::math
