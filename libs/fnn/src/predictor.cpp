#include "tf/fnn/predictor.hpp"

#include <utility>

namespace tf::fnn {

namespace {
FnnModel checked(FnnModel m) {
  m.validate();
  return m;
}
}  // namespace

Predictor::Predictor(FnnModel model)
    : model_(checked(std::move(model))),
      net_(model_.topology),
      x_norm_(model_.topology.input_count),
      y_norm_(model_.topology.output_count) {}

void Predictor::predict(const Eigen::Ref<const Eigen::VectorXd>& input, Eigen::Ref<Eigen::VectorXd> output) {
  model_.input_scaler.apply(input, x_norm_);
  net_.forward(model_.parameters, x_norm_, y_norm_);
  model_.output_scaler.invert(y_norm_, output);
}

}  // namespace tf::fnn
