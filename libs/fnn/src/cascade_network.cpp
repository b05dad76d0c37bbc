#include "tf/fnn/cascade_network.hpp"

#include <algorithm>

#include "tf/params/checks.hpp"

namespace tf::fnn {

void CascadeTopology::validate() const {
  params::require_int("topology.input_count", input_count, 1, 4096);
  params::require_int("topology.hidden_layer_count", hidden_layer_count, 1, 64);
  params::require_int("topology.units_per_layer", units_per_layer, 1, 4096);
  params::require_int("topology.output_count", output_count, 1, 4096);
}

std::size_t CascadeTopology::layer_offset(int layer) const {
  std::size_t offset = 0;
  for (int l = 0; l < layer; ++l) {
    offset += static_cast<std::size_t>(units_per_layer) * static_cast<std::size_t>(fan_in(l) + 1);
  }
  return offset;
}

std::size_t CascadeTopology::parameter_count() const {
  return output_offset() + static_cast<std::size_t>(output_count) * static_cast<std::size_t>(output_fan_in() + 1);
}

namespace {
const CascadeTopology& checked(const CascadeTopology& t) {
  t.validate();
  return t;
}

using ConstMatrixMap = Eigen::Map<const RowMajorMatrix>;
using ConstVectorMap = Eigen::Map<const Eigen::VectorXd>;
}  // namespace

CascadeEvaluator::CascadeEvaluator(const CascadeTopology& topology)
    : topology_(checked(topology)),
      parameter_count_(topology.parameter_count()),
      z_(Eigen::VectorXd::Zero(topology.output_fan_in())),
      dz_(RowMajorMatrix::Zero(topology.output_count, topology.output_fan_in())) {}

void CascadeEvaluator::forward(std::span<const double> params, const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> y) {
  const int nx = topology_.input_count;
  const int nh = topology_.units_per_layer;
  z_.head(nx) = x;
  for (int l = 0; l < topology_.hidden_layer_count; ++l) {
    const int fan_in = topology_.fan_in(l);
    const double* p = params.data() + topology_.layer_offset(l);
    const ConstMatrixMap W(p, nh, fan_in);
    const ConstVectorMap b(p + static_cast<std::size_t>(nh) * static_cast<std::size_t>(fan_in), nh);
    // The next hidden block of z is exactly the slot after this layer's inputs.
    auto h = z_.segment(fan_in, nh);
    h.noalias() = W * z_.head(fan_in);
    // tanh(a) = 1 - 2 / (e^{2a} + 1): Eigen vectorises exp for doubles but not tanh;
    // within 4e-16 of std::tanh over the whole line, and faster for these 20 units.
    h = (1.0 - 2.0 / ((2.0 * (h + b).array()).exp() + 1.0)).matrix();
  }
  const int fan_in = topology_.output_fan_in();
  const double* p = params.data() + topology_.output_offset();
  const ConstMatrixMap Wo(p, topology_.output_count, fan_in);
  const ConstVectorMap bo(p + static_cast<std::size_t>(topology_.output_count) * static_cast<std::size_t>(fan_in),
                          topology_.output_count);
  y.noalias() = Wo * z_;
  y += bo;
}

void CascadeEvaluator::forward_with_jacobian(std::span<const double> params,
                                             const Eigen::Ref<const Eigen::VectorXd>& x,
                                             Eigen::Ref<Eigen::VectorXd> y, double* jacobian_rowmajor) {
  forward(params, x, y);
  const int nh = topology_.units_per_layer;
  const int ny = topology_.output_count;
  const std::size_t P = parameter_count_;
  const int nz = topology_.output_fan_in();

  // Output layer: dy_i/dW_o[i, j] = z_j, dy_i/db_o[i] = 1, zero for the other rows.
  const std::size_t out = topology_.output_offset();
  const std::size_t bias_out = out + static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz);
  for (int i = 0; i < ny; ++i) {
    double* row = jacobian_rowmajor + static_cast<std::size_t>(i) * P;
    std::fill(row + out, row + P, 0.0);
    Eigen::Map<Eigen::VectorXd>(row + out + static_cast<std::size_t>(i) * static_cast<std::size_t>(nz), nz) = z_;
    row[bias_out + static_cast<std::size_t>(i)] = 1.0;
  }
  // dy/dz starts as W_o; layers are visited from the last to the first, so the block of
  // h_l has received every contribution (from W_o and from the layers after l) before
  // it is pushed through tanh' and W_l.
  dz_ = ConstMatrixMap(params.data() + out, ny, nz);
  for (int l = topology_.hidden_layer_count - 1; l >= 0; --l) {
    const int fan_in = topology_.fan_in(l);
    const std::size_t off = topology_.layer_offset(l);
    const ConstMatrixMap W(params.data() + off, nh, fan_in);
    const auto h = z_.segment(fan_in, nh).array();
    for (int i = 0; i < ny; ++i) {
      // delta_u = dy_i/dh_u * (1 - h_u^2): the gradient at layer l's pre-activation.
      auto delta = dz_.row(i).segment(fan_in, nh);
      delta.array() *= (1.0 - h.square()).transpose();
      double* row = jacobian_rowmajor + static_cast<std::size_t>(i) * P + off;
      Eigen::Map<RowMajorMatrix>(row, nh, fan_in).noalias() = delta.transpose() * z_.head(fan_in).transpose();
      Eigen::Map<Eigen::RowVectorXd>(row + static_cast<std::size_t>(nh) * static_cast<std::size_t>(fan_in), nh) =
          delta;
      dz_.row(i).head(fan_in).noalias() += delta * W;
    }
  }
}

}  // namespace tf::fnn
