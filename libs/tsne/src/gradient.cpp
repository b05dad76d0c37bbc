#include "tf/tsne/gradient.hpp"

#include <cmath>

namespace tf::tsne {
namespace {

double kernel(const Embedding& y, Eigen::Index i, Eigen::Index j) {
  const double dx = y(i, 0) - y(j, 0);
  const double dy = y(i, 1) - y(j, 1);
  return 1.0 / (1.0 + dx * dx + dy * dy);
}

/// Z = sum_{k != l} w_kl, summed in a fixed order.
double normaliser(const Embedding& y) {
  double z = 0.0;
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    for (Eigen::Index j = i + 1; j < y.rows(); ++j) z += kernel(y, i, j);
  }
  return 2.0 * z;
}

}  // namespace

void exact_gradient(const Eigen::MatrixXd& p, const Embedding& y, double exaggeration, Embedding& grad) {
  const Eigen::Index n = y.rows();
  grad.setZero(n, 2);
  const double inv_z = 1.0 / normaliser(y);
  for (Eigen::Index i = 0; i < n; ++i) {
    double gx = 0.0;
    double gy = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j == i) continue;
      const double w = kernel(y, i, j);
      const double m = (exaggeration * p(i, j) - w * inv_z) * w;
      gx += m * (y(i, 0) - y(j, 0));
      gy += m * (y(i, 1) - y(j, 1));
    }
    grad(i, 0) = 4.0 * gx;
    grad(i, 1) = 4.0 * gy;
  }
}

void barnes_hut_gradient(const SparseAffinities& p, const Embedding& y, double theta, double exaggeration,
                         Embedding& grad) {
  const Eigen::Index n = y.rows();
  grad.setZero(n, 2);
  const QuadTree tree(y);
  Embedding repulsive(n, 2);
  double z = 0.0;
  Eigen::Vector2d force;
  double z_part = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    tree.repulsion(y.row(i).transpose(), theta, force, z_part);
    repulsive.row(i) = force.transpose();
    z += z_part;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    double ax = 0.0;
    double ay = 0.0;
    for (int e = p.row_start[static_cast<std::size_t>(i)]; e < p.row_start[static_cast<std::size_t>(i) + 1]; ++e) {
      const Eigen::Index j = p.column[static_cast<std::size_t>(e)];
      const double m = exaggeration * p.value[static_cast<std::size_t>(e)] * kernel(y, i, j);
      ax += m * (y(i, 0) - y(j, 0));
      ay += m * (y(i, 1) - y(j, 1));
    }
    grad(i, 0) = 4.0 * (ax - repulsive(i, 0) / z);
    grad(i, 1) = 4.0 * (ay - repulsive(i, 1) / z);
  }
}

double kl_divergence(const Eigen::MatrixXd& p, const Embedding& y) {
  const double z = normaliser(y);
  double kl = 0.0;
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    for (Eigen::Index j = 0; j < y.rows(); ++j) {
      if (i == j || p(i, j) <= 0.0) continue;
      kl += p(i, j) * std::log(p(i, j) * z / kernel(y, i, j));
    }
  }
  return kl;
}

double kl_divergence(const SparseAffinities& p, const Embedding& y) {
  const double z = normaliser(y);
  double kl = 0.0;
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    for (int e = p.row_start[static_cast<std::size_t>(i)]; e < p.row_start[static_cast<std::size_t>(i) + 1]; ++e) {
      const double v = p.value[static_cast<std::size_t>(e)];
      if (v <= 0.0) continue;
      kl += v * std::log(v * z / kernel(y, i, p.column[static_cast<std::size_t>(e)]));
    }
  }
  return kl;
}

}  // namespace tf::tsne
