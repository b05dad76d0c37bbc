// hat / vee: the isomorphism between R^3 and so(3) (skew-symmetric matrices).
#include "tf/math/so3.hpp"

namespace tf::math {

Mat3 hat(const Vec3& a) {
  Mat3 A;
  A << 0.0, -a.z(), a.y(),
       a.z(), 0.0, -a.x(),
       -a.y(), a.x(), 0.0;
  return A;
}

Vec3 vee(const Mat3& M) {
  // Vector of the skew-symmetric part (M - M^T) / 2, so a nearly skew matrix (for
  // example one built from rounded products) maps to the closest vector.
  return 0.5 * Vec3(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
}

}  // namespace tf::math
