#pragma once
// Cascade-forward network, as MATLAB's cascadeforwardnet (the thesis's offline baseline,
// 5.6.4: "a cascaded feedforward network with 5 layers, each containing 20 hidden
// neurons"): hidden layer l sees the network input and the outputs of every earlier
// hidden layer; the output layer sees the input and every hidden layer. Hidden layers
// are tanh (MATLAB's default tansig), the output layer is linear (purelin), every layer
// has a bias.
//
// With z = [x; h_1; ...; h_L] (x the normalised input, h_l the hidden outputs), each
// layer reads a prefix of z:
//
//   h_l = tanh(W_l z[0 : n_x + (l-1) n_h] + b_l),   l = 1..L
//   y   = W_o z + b_o
//
// Parameter layout (one flat vector, the LM unknowns): per hidden layer W_l row-major
// (n_h x fan_in_l) then b_l; then W_o row-major (n_y x (n_x + L n_h)) then b_o.
#include <cstddef>
#include <span>

#include <Eigen/Core>

namespace tf::fnn {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct CascadeTopology {
  int input_count = 10;         ///< n_x; thesis: the ESN's inputs (5.12b)
  int hidden_layer_count = 5;   ///< L; thesis 5.6.4: 5 layers
  int units_per_layer = 20;     ///< n_h; thesis 5.6.4: 20 neurons each
  int output_count = 6;         ///< n_y; [f_a (NED); tau_a (body)]

  /// Throws std::invalid_argument naming the field: counts in [1, 4096], L in [1, 64].
  void validate() const;

  /// Inputs of hidden layer l (0-based): n_x + l n_h.
  int fan_in(int layer) const { return input_count + layer * units_per_layer; }
  /// Inputs of the output layer: n_x + L n_h (= size of z).
  int output_fan_in() const { return input_count + hidden_layer_count * units_per_layer; }
  /// Offset of W_l in the parameter vector (b_l follows it).
  std::size_t layer_offset(int layer) const;
  /// Offset of W_o.
  std::size_t output_offset() const { return layer_offset(hidden_layer_count); }
  std::size_t parameter_count() const;

  bool operator==(const CascadeTopology&) const = default;
};

/// Forward pass and its Jacobian with respect to the parameters, with workspace owned
/// here: forward() and forward_with_jacobian() allocate nothing.
class CascadeEvaluator {
 public:
  /// Validates the topology.
  explicit CascadeEvaluator(const CascadeTopology& topology);

  /// y = net(x; params). Sizes: params parameter_count(), x n_x, y n_y (checked only by
  /// Eigen assertions in debug builds: this runs in the control step).
  void forward(std::span<const double> params, const Eigen::Ref<const Eigen::VectorXd>& x,
               Eigen::Ref<Eigen::VectorXd> y);

  /// Same, plus dy/dparams (n_y x parameter_count, row-major: jacobian[i * P + j] =
  /// dy_i / dparams_j) by backpropagation through the cascade.
  void forward_with_jacobian(std::span<const double> params, const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::Ref<Eigen::VectorXd> y, double* jacobian_rowmajor);

  const CascadeTopology& topology() const { return topology_; }
  /// z = [x; h_1; ...; h_L] of the last forward pass.
  const Eigen::VectorXd& activations() const { return z_; }

 private:
  CascadeTopology topology_;
  std::size_t parameter_count_;
  Eigen::VectorXd z_;
  /// Backpropagated dy_i/dz for every output i (n_y x |z|, row-major rows per output).
  RowMajorMatrix dz_;
};

}  // namespace tf::fnn
