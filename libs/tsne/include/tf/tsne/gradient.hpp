#pragma once
// Gradient of the t-SNE cost C = KL(P || Q) with the Student-t (one degree of freedom)
// output kernel w_ij = 1 / (1 + |y_i - y_j|^2), q_ij = w_ij / Z, Z = sum_{k != l} w_kl
// (van der Maaten & Hinton 2008, eq. 5):
//
//   dC/dy_i = 4 sum_j (p_ij - q_ij) w_ij (y_i - y_j)
//           = 4 [ sum_j p_ij w_ij (y_i - y_j)  -  (1/Z) sum_j w_ij^2 (y_i - y_j) ]
//
// The exact form is O(N^2); Barnes-Hut (van der Maaten 2014) takes the attraction over
// the sparse P and the repulsion and Z from a quadtree.
#include "tf/tsne/affinities.hpp"
#include "tf/tsne/quadtree.hpp"

namespace tf::tsne {

/// grad (resized to N x 2) for P scaled by `exaggeration`. Dense P as from dense_affinities().
void exact_gradient(const Eigen::MatrixXd& p, const Embedding& y, double exaggeration, Embedding& grad);

/// Barnes-Hut approximation of the same gradient (theta = 0: exact repulsion).
void barnes_hut_gradient(const SparseAffinities& p, const Embedding& y, double theta, double exaggeration,
                         Embedding& grad);

/// KL(P || Q) = sum_{ij} p_ij ln(p_ij / q_ij) with the exact Z (O(N^2); 0 ln 0 = 0).
double kl_divergence(const Eigen::MatrixXd& p, const Embedding& y);
double kl_divergence(const SparseAffinities& p, const Embedding& y);

}  // namespace tf::tsne
