#pragma once
// The 2-D space-partitioning tree of Barnes-Hut t-SNE (van der Maaten 2014, Sec. 4.2):
// every cell holds the number of points below it and their centre of mass, so the
// repulsion of a far cell on a point is one term, count * w^2 (y_i - y_cell).
// Nodes live in one vector (no per-node allocation); points are inserted in index order,
// so the tree and every sum over it are the same on every run.
#include <array>
#include <vector>

#include <Eigen/Core>

namespace tf::tsne {

using Embedding = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

class QuadTree {
 public:
  /// Builds the tree over the rows of y (N x 2, finite).
  explicit QuadTree(const Embedding& y);

  /// Repulsive force sum_j w_ij^2 (y_i - y_j) and normaliser part sum_j w_ij,
  /// w_ij = 1 / (1 + |y_i - y_j|^2), over every j != i, with cells of side s at distance
  /// d taken as one body when s / d < theta (theta = 0: the exact sums).
  void repulsion(const Eigen::Vector2d& y_i, double theta, Eigen::Vector2d& force, double& z_part) const;

  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    Eigen::Vector2d centre;  ///< of the cell
    double half_side = 0.0;
    Eigen::Vector2d centre_of_mass = Eigen::Vector2d::Zero();
    int count = 0;
    int first_child = -1;  ///< children first_child .. first_child + 3, or -1 for a leaf
    Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< leaf: the (possibly repeated) point
  };
  void insert(const Eigen::Vector2d& y);
  void subdivide(int node);
  int child_for(const Node& node, const Eigen::Vector2d& y) const;

  std::vector<Node> nodes_;
};

}  // namespace tf::tsne
