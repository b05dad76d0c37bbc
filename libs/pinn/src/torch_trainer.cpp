// The only translation unit that includes libtorch (see trainer.hpp for the method).
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>

#include "tf/params/checks.hpp"
#include "tf/pinn/metrics.hpp"
#include "tf/pinn/trainer.hpp"

namespace tf::pinn {

const char* model_kind_name(ModelKind kind) { return kind == ModelKind::kDnn ? "dnn" : "pinn"; }

void NetworkOptions::validate() const {
  params::require_int("NetworkOptions.hidden_layers", hidden_layers, 1, 100);
  params::require_int("NetworkOptions.width", width, 1, 4096);
}

void TrainOptions::validate() const {
  network.validate();
  params::require_int("TrainOptions.epochs", epochs, 1, 1000000);
  params::require_int("TrainOptions.batch_size", batch_size, 2, 1000000);
  params::require_open_closed("TrainOptions.learning_rate", learning_rate, 0.0, 10.0);
  params::require_closed("TrainOptions.weight_decay", weight_decay, 0.0, 10.0);
  params::require_open_closed("TrainOptions.lm_sharpness", lm_sharpness, 0.0, 1e9);
  params::require_int("TrainOptions.monitor_every", monitor_every, 0, 1000000);
  lambda.validate();
}

Standardizer Standardizer::fit(const dataset::FeatureTable& t) {
  if (t.rows() < 2) throw std::invalid_argument("Standardizer::fit: need at least 2 rows");
  Standardizer s;
  auto stats = [&](std::size_t cols, auto value, std::vector<double>& mean, std::vector<double>& sd) {
    mean.assign(cols, 0.0);
    sd.assign(cols, 0.0);
    const double n = static_cast<double>(t.rows());
    for (std::size_t r = 0; r < t.rows(); ++r)
      for (std::size_t c = 0; c < cols; ++c) mean[c] += value(r, c) / n;
    for (std::size_t r = 0; r < t.rows(); ++r)
      for (std::size_t c = 0; c < cols; ++c) sd[c] += (value(r, c) - mean[c]) * (value(r, c) - mean[c]) / (n - 1.0);
    for (double& v : sd) v = v > 0.0 ? std::sqrt(v) : 1.0;  // a constant column stays as is
  };
  stats(t.feature_count(), [&](std::size_t r, std::size_t c) { return t.feature(r, c); }, s.feature_mean, s.feature_sd);
  stats(t.label_count(), [&](std::size_t r, std::size_t c) { return t.label(r, c); }, s.label_mean, s.label_sd);
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> tau;
    for (std::size_t r = 0; r < t.rows(); ++r)
      tau.push_back(torque_combination(std::span(t.labels).subspan(r * 4, 4), axis));
    const double mean = std::accumulate(tau.begin(), tau.end(), 0.0) / static_cast<double>(tau.size());
    double var = 0.0;
    for (double v : tau) var += (v - mean) * (v - mean) / static_cast<double>(tau.size() - 1);
    s.torque_sd[static_cast<std::size_t>(axis)] = var > 0.0 ? std::sqrt(var) : 1.0;
  }
  return s;
}

namespace {

/// (3.1): hidden blocks Linear [-> BatchNorm] -> ReLU, then a linear output layer.
struct Network : torch::nn::Module {
  Network(std::size_t inputs, const NetworkOptions& o) {
    std::int64_t in = static_cast<std::int64_t>(inputs);
    for (std::uint32_t i = 0; i < o.hidden_layers; ++i) {
      hidden.push_back(register_module("fc" + std::to_string(i), torch::nn::Linear(in, o.width)));
      if (o.batch_norm)
        norms.push_back(register_module("bn" + std::to_string(i), torch::nn::BatchNorm1d(o.width)));
      in = o.width;
    }
    output = register_module("out", torch::nn::Linear(in, 4));
  }
  torch::Tensor forward(torch::Tensor x) {
    for (std::size_t i = 0; i < hidden.size(); ++i) {
      x = hidden[i]->forward(x);
      if (!norms.empty()) x = norms[i]->forward(x);
      x = torch::relu(x);
    }
    return output->forward(x);
  }
  std::vector<torch::nn::Linear> hidden;
  std::vector<torch::nn::BatchNorm1d> norms;
  torch::nn::Linear output{nullptr};
};

/// Xavier (Glorot) uniform weights, U(-a, a) with a = sqrt(6 / (fan_in + fan_out)), and
/// zero biases, from our own seeded stream.
void xavier_init(torch::nn::Linear& layer, std::mt19937_64& rng) {
  const auto w = layer->weight;
  const double a = std::sqrt(6.0 / static_cast<double>(w.size(0) + w.size(1)));
  std::uniform_real_distribution<double> u(-a, a);
  std::vector<float> values(static_cast<std::size_t>(w.numel()));
  for (float& v : values) v = static_cast<float>(u(rng));
  torch::NoGradGuard no_grad;
  w.copy_(torch::from_blob(values.data(), w.sizes(), torch::kFloat32));
  layer->bias.zero_();
}

/// Algorithm 1, LocalMonotonicityLoss(m, n) on 1-D tensors of one batch.
torch::Tensor lm_loss(const torch::Tensor& m, const torch::Tensor& n, double sharpness) {
  const auto b = m.size(0);
  const auto dm = m.slice(0, 1, b) - m.slice(0, 0, b - 1);
  const auto dn = n.slice(0, 1, b) - n.slice(0, 0, b - 1);
  return (1.0 - torch::tanh(sharpness * dm) * torch::tanh(sharpness * dn)).mean();
}

torch::Tensor standardized_features(const dataset::FeatureTable& t, const Standardizer& s) {
  std::vector<float> v(t.features.size());
  const std::size_t f = t.feature_count();
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = static_cast<float>((t.features[i] - s.feature_mean[i % f]) / s.feature_sd[i % f]);
  return torch::from_blob(v.data(), {static_cast<std::int64_t>(t.rows()), static_cast<std::int64_t>(f)},
                          torch::kFloat32)
      .clone();
}

torch::Tensor standardized_labels(const dataset::FeatureTable& t, const Standardizer& s) {
  std::vector<float> v(t.labels.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = static_cast<float>((t.labels[i] - s.label_mean[i % 4]) / s.label_sd[i % 4]);
  return torch::from_blob(v.data(), {static_cast<std::int64_t>(t.rows()), 4}, torch::kFloat32).clone();
}

double mean_abs_error(const dataset::FeatureTable& t, const std::vector<double>& predictions) {
  double sum = 0.0;
  for (std::size_t i = 0; i < predictions.size(); ++i) sum += std::abs(predictions[i] - t.labels[i]);
  return sum / static_cast<double>(predictions.size());
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void configure_torch_once() {
  static const bool done = [] {
    torch::set_num_threads(1);  // deterministic reductions (a thread pool reorders them)
    at::globalContext().setDeterministicAlgorithms(true, false);
    return true;
  }();
  (void)done;
}

}  // namespace

struct TrainedModel::Impl {
  Impl(std::size_t input_count, const NetworkOptions& o)
      : net(std::make_shared<Network>(input_count, o)), inputs(input_count) {}
  std::shared_ptr<Network> net;
  std::size_t inputs = 0;
  Standardizer standardizer;
  std::vector<EpochLog> log;
};

TrainedModel::TrainedModel() = default;
TrainedModel::~TrainedModel() = default;
TrainedModel::TrainedModel(TrainedModel&&) noexcept = default;
TrainedModel& TrainedModel::operator=(TrainedModel&&) noexcept = default;
const std::vector<EpochLog>& TrainedModel::log() const { return impl_->log; }
const Standardizer& TrainedModel::standardizer() const { return impl_->standardizer; }

TrainedModel train_model(const dataset::FeatureTable& train, const TrainOptions& options) {
  options.validate();
  train.validate();
  if (train.label_count() != 4) throw std::invalid_argument("train_model: expected 4 labels (u1..u4)");
  if (train.feature_count() < dataset::column::kBaseFeatures)
    throw std::invalid_argument("train_model: expected at least the 16 features of (3.1)");
  if (train.rows() < options.batch_size)
    throw std::invalid_argument("train_model: " + std::to_string(train.rows()) + " training rows, fewer than one batch of " +
                                std::to_string(options.batch_size));
  configure_torch_once();

  TrainedModel model;
  model.impl_ = std::make_unique<TrainedModel::Impl>(train.feature_count(), options.network);
  auto& impl = *model.impl_;
  impl.standardizer = Standardizer::fit(train);
  std::mt19937_64 rng(options.seed);
  for (auto& layer : impl.net->hidden) xavier_init(layer, rng);
  xavier_init(impl.net->output, rng);

  const auto X = standardized_features(train, impl.standardizer);
  const auto Y = standardized_labels(train, impl.standardizer);
  // tau_i(y) = y_raw . s_i with y_raw = y_std * sd + mean; divided by the training sd.
  std::vector<float> signs(12);
  const auto& st = impl.standardizer;
  for (int axis = 0; axis < 3; ++axis)
    for (std::size_t j = 0; j < 4; ++j) {
      std::array<double, 4> unit{};
      unit[j] = 1.0;
      signs[j * 3 + static_cast<std::size_t>(axis)] =
          static_cast<float>(torque_combination(unit, axis) / st.torque_sd[static_cast<std::size_t>(axis)]);
    }
  const auto S = torch::from_blob(signs.data(), {4, 3}, torch::kFloat32).clone();
  std::vector<float> sd_v(st.label_sd.begin(), st.label_sd.end()), mean_v(st.label_mean.begin(), st.label_mean.end());
  const auto label_sd = torch::from_blob(sd_v.data(), {1, 4}, torch::kFloat32).clone();
  const auto label_mean = torch::from_blob(mean_v.data(), {1, 4}, torch::kFloat32).clone();

  torch::optim::Adam optimizer(impl.net->parameters(),
                               torch::optim::AdamOptions(options.learning_rate).weight_decay(options.weight_decay));
  const bool physics = options.kind == ModelKind::kPinn;
  if (options.monitor && options.monitor->feature_count() != train.feature_count())
    throw std::invalid_argument("train_model: the monitor table has " + std::to_string(options.monitor->feature_count()) +
                                " features, the training table " + std::to_string(train.feature_count()));
  std::vector<std::int64_t> order(train.rows());
  std::iota(order.begin(), order.end(), 0);
  impl.net->train();
  for (std::uint32_t epoch = 0; epoch < options.epochs; ++epoch) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_seconds();
    std::shuffle(order.begin(), order.end(), rng);
    EpochLog log;
    log.epoch = epoch;
    log.lambda = physics ? options.lambda.at(epoch) : 0.0;
    log.learning_rate = options.learning_rate_schedule == LearningRateSchedule::kCosine
                            ? 0.5 * options.learning_rate *
                                  (1.0 + std::cos(std::numbers::pi * static_cast<double>(epoch) / static_cast<double>(options.epochs)))
                            : options.learning_rate;
    for (auto& group : optimizer.param_groups())
      static_cast<torch::optim::AdamOptions&>(group.options()).lr(log.learning_rate);
    std::size_t batches = 0;
    for (std::size_t b = 0; b + 2 <= order.size(); b += options.batch_size) {
      const std::size_t size = std::min<std::size_t>(options.batch_size, order.size() - b);
      if (size < 2) break;  // batch normalisation needs two samples
      const auto idx = torch::from_blob(order.data() + b, {static_cast<std::int64_t>(size)}, torch::kInt64);
      const auto xb = X.index_select(0, idx);
      const auto yb = Y.index_select(0, idx);
      const auto y_hat = impl.net->forward(xb);
      auto loss = torch::mse_loss(y_hat, yb);
      log.mse += loss.item<double>();
      if (physics) {
        const auto tau = (y_hat * label_sd + label_mean).matmul(S);  // batch x 3
        for (std::int64_t axis = 0; axis < 3; ++axis) {
          const auto lm = lm_loss(tau.select(1, axis),
                                  xb.select(1, static_cast<std::int64_t>(dataset::column::kAngularAccelBody) + axis),
                                  options.lm_sharpness);
          log.lm[static_cast<std::size_t>(axis)] += lm.item<double>();
          loss = loss + log.lambda * lm;
        }
      }
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      ++batches;
    }
    log.mse /= static_cast<double>(batches);
    for (double& v : log.lm) v /= static_cast<double>(batches);
    log.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    log.cpu_seconds = thread_cpu_seconds() - cpu_start;
    if (options.monitor_every > 0 && ((epoch + 1) % options.monitor_every == 0 || epoch + 1 == options.epochs)) {
      log.train_mean_abs_error = mean_abs_error(train, model.predict(train));
      if (options.monitor) log.monitor_mean_abs_error = mean_abs_error(*options.monitor, model.predict(*options.monitor));
      impl.net->train();  // predict() leaves eval mode on
    }
    impl.log.push_back(log);
  }
  impl.net->eval();
  return model;
}

std::vector<double> TrainedModel::predict(const dataset::FeatureTable& table) const {
  if (table.feature_count() != impl_->inputs)
    throw std::invalid_argument("TrainedModel::predict: the table has " + std::to_string(table.feature_count()) +
                                " features, the model was trained on " + std::to_string(impl_->inputs));
  torch::NoGradGuard no_grad;
  impl_->net->eval();
  const auto y = impl_->net->forward(standardized_features(table, impl_->standardizer)).contiguous();
  const float* p = y.data_ptr<float>();
  std::vector<double> out(table.rows() * 4);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<double>(p[i]) * impl_->standardizer.label_sd[i % 4] + impl_->standardizer.label_mean[i % 4];
  return out;
}

std::vector<float> TrainedModel::flat_parameters() const {
  std::vector<float> out;
  auto append = [&](const torch::Tensor& t) {
    const auto c = t.to(torch::kFloat32).contiguous();
    out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  };
  for (const auto& p : impl_->net->parameters()) append(p);
  for (const auto& b : impl_->net->buffers())
    if (b.is_floating_point()) append(b);
  return out;
}

double local_monotonicity_loss(std::span<const double> m, std::span<const double> n, double sharpness) {
  if (m.size() != n.size() || m.size() < 2)
    throw std::invalid_argument("local_monotonicity_loss: expected two series of equal length >= 2");
  auto tensor = [](std::span<const double> v) {
    return torch::from_blob(const_cast<double*>(v.data()), {static_cast<std::int64_t>(v.size())}, torch::kFloat64)
        .clone();
  };
  return lm_loss(tensor(m), tensor(n), sharpness).item<double>();
}

}  // namespace tf::pinn
