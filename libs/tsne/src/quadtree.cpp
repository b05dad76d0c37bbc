#include "tf/tsne/quadtree.hpp"

#include <algorithm>
#include <cmath>

namespace tf::tsne {
namespace {
// Below this cell size two distinct points are stored in one leaf as if equal (guards
// against unbounded depth for points a few ulps apart).
constexpr double kMinHalfSide = 1e-12;
}  // namespace

QuadTree::QuadTree(const Embedding& y) {
  nodes_.reserve(static_cast<std::size_t>(2 * y.rows() + 4));
  Eigen::Vector2d lo = y.colwise().minCoeff().transpose();
  Eigen::Vector2d hi = y.colwise().maxCoeff().transpose();
  Node root;
  root.centre = 0.5 * (lo + hi);
  root.half_side = 0.5 * std::max((hi - lo).maxCoeff(), 1e-9) * (1.0 + 1e-9) + 1e-12;
  nodes_.push_back(root);
  for (Eigen::Index i = 0; i < y.rows(); ++i) insert(y.row(i).transpose());
}

int QuadTree::child_for(const Node& node, const Eigen::Vector2d& y) const {
  return node.first_child + (y.x() >= node.centre.x() ? 1 : 0) + (y.y() >= node.centre.y() ? 2 : 0);
}

void QuadTree::subdivide(int index) {
  const int first = static_cast<int>(nodes_.size());
  const double h = 0.5 * nodes_[static_cast<std::size_t>(index)].half_side;
  const Eigen::Vector2d c = nodes_[static_cast<std::size_t>(index)].centre;
  for (int q = 0; q < 4; ++q) {
    Node child;
    child.half_side = h;
    child.centre = c + Eigen::Vector2d((q & 1) ? h : -h, (q & 2) ? h : -h);
    nodes_.push_back(child);
  }
  Node& node = nodes_[static_cast<std::size_t>(index)];
  node.first_child = first;
  // Move the leaf's point (with its multiplicity) one level down.
  Node& moved = nodes_[static_cast<std::size_t>(child_for(node, node.point))];
  moved.point = node.point;
  moved.centre_of_mass = node.point;
  moved.count = node.count;
}

void QuadTree::insert(const Eigen::Vector2d& y) {
  int index = 0;
  while (true) {
    Node& node = nodes_[static_cast<std::size_t>(index)];
    const double n = static_cast<double>(node.count);
    if (node.first_child < 0) {
      if (node.count == 0) {
        node.point = y;
        node.centre_of_mass = y;
        node.count = 1;
        return;
      }
      if (node.point == y || node.half_side < kMinHalfSide) {
        node.centre_of_mass = (node.centre_of_mass * n + y) / (n + 1.0);
        ++node.count;
        return;
      }
      subdivide(index);
    }
    Node& parent = nodes_[static_cast<std::size_t>(index)];  // subdivide() may reallocate
    parent.centre_of_mass = (parent.centre_of_mass * n + y) / (n + 1.0);
    ++parent.count;
    index = child_for(parent, y);
  }
}

void QuadTree::repulsion(const Eigen::Vector2d& y_i, double theta, Eigen::Vector2d& force, double& z_part) const {
  force.setZero();
  z_part = 0.0;
  // Explicit stack, children pushed in reverse so they are visited in quadrant order.
  int stack[512];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (node.count == 0) continue;
    const Eigen::Vector2d diff = y_i - node.centre_of_mass;
    const double d2 = diff.squaredNorm();
    const bool leaf = node.first_child < 0;
    if (leaf && d2 == 0.0) {
      // The leaf holding y_i itself: its copies sit at distance 0 (w = 1, no force).
      z_part += static_cast<double>(node.count - 1);
      continue;
    }
    if (leaf || 2.0 * node.half_side < theta * std::sqrt(d2)) {
      const double w = 1.0 / (1.0 + d2);
      const double mass = static_cast<double>(node.count);
      z_part += mass * w;
      force += (mass * w * w) * diff;
      continue;
    }
    if (top + 4 > static_cast<int>(sizeof(stack) / sizeof(stack[0]))) {  // pathological depth: one body
      const double w = 1.0 / (1.0 + d2);
      z_part += static_cast<double>(node.count) * w;
      force += (static_cast<double>(node.count) * w * w) * diff;
      continue;
    }
    for (int q = 3; q >= 0; --q) stack[top++] = node.first_child + q;
  }
}

}  // namespace tf::tsne
