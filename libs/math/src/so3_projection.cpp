// Projection onto SO(3) and the geodesic distance.
#include <Eigen/SVD>

#include "tf/math/so3.hpp"

namespace tf::math {

Mat3 project_to_so3(const Mat3& M) {
  // Orthogonal polar factor via the SVD M = U S V^T: the nearest rotation in the
  // Frobenius norm is U diag(1, 1, det(U V^T)) V^T (the sign fix keeps det = +1 if
  // M is a reflection).
  const Eigen::JacobiSVD<Mat3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3& U = svd.matrixU();
  const Mat3& V = svd.matrixV();
  Vec3 d = Vec3::Ones();
  d.z() = (U * V.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return U * d.asDiagonal() * V.transpose();
}

double rotation_angle_between(const Mat3& R_a, const Mat3& R_b) {
  return so3_log(R_a.transpose() * R_b).norm();
}

}  // namespace tf::math
