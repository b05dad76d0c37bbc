#pragma once
// Inference with a loaded model in raw units: y = denormalise(net(normalise(x))).
// predict() allocates nothing (the control step calls it every period).
#include <Eigen/Core>

#include "tf/fnn/cascade_network.hpp"
#include "tf/fnn/model_file.hpp"

namespace tf::fnn {

class Predictor {
 public:
  /// Validates the model (std::invalid_argument naming the field).
  explicit Predictor(FnnModel model);

  /// `input` n_x raw values, `output` n_y raw values.
  void predict(const Eigen::Ref<const Eigen::VectorXd>& input, Eigen::Ref<Eigen::VectorXd> output);

  const FnnModel& model() const { return model_; }

 private:
  FnnModel model_;
  CascadeEvaluator net_;
  Eigen::VectorXd x_norm_, y_norm_;
};

}  // namespace tf::fnn
