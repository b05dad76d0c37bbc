// The cascade network against an independent, loop-by-loop forward pass that builds the
// connections explicitly (input -> every layer, every layer -> every later layer and the
// output), and its backprop Jacobian against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tf/fnn/cascade_network.hpp"
#include "tf/fnn/lm_training.hpp"

namespace tf::fnn {
namespace {

CascadeTopology small() { return CascadeTopology{3, 3, 4, 2}; }

std::vector<double> random_params(const CascadeTopology& t, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> p(t.parameter_count());
  for (double& v : p) v = u(rng);
  return p;
}

// Reference: layer l takes [x, h_0, ..., h_{l-1}] in that order; weights read in the
// documented layout (W_l row-major over that concatenation, then b_l).
std::vector<double> reference_forward(const CascadeTopology& t, const std::vector<double>& p,
                                      const std::vector<double>& x) {
  std::vector<std::vector<double>> h;
  std::size_t k = 0;
  auto sources = [&](int layer) {
    std::vector<double> s = x;
    for (int j = 0; j < layer; ++j) s.insert(s.end(), h[static_cast<std::size_t>(j)].begin(), h[static_cast<std::size_t>(j)].end());
    return s;
  };
  for (int l = 0; l < t.hidden_layer_count; ++l) {
    const auto s = sources(l);
    std::vector<double> pre(static_cast<std::size_t>(t.units_per_layer), 0.0);
    for (auto& v : pre)
      for (double si : s) v += p[k++] * si;
    std::vector<double> out;
    for (double v : pre) out.push_back(std::tanh(v + p[k++]));
    h.push_back(out);
  }
  const auto s = sources(t.hidden_layer_count);
  std::vector<double> y(static_cast<std::size_t>(t.output_count), 0.0);
  for (auto& v : y)
    for (double si : s) v += p[k++] * si;
  for (auto& v : y) v += p[k++];
  EXPECT_EQ(k, p.size());
  return y;
}

TEST(CascadeTopology, ParameterCountOfTheThesisNetwork) {
  // 5 x 20 tanh, 10 inputs, 6 outputs: sum_l 20 (10 + 20 l + 1) + 6 (10 + 100 + 1).
  const CascadeTopology t;
  std::size_t expected = 0;
  for (int l = 0; l < 5; ++l) expected += 20u * static_cast<std::size_t>(10 + 20 * l + 1);
  expected += 6u * 111u;
  EXPECT_EQ(t.parameter_count(), expected);
  EXPECT_EQ(t.parameter_count(), 5766u);
}

TEST(CascadeTopology, ValidateNamesTheField) {
  CascadeTopology t;
  t.units_per_layer = 0;
  try {
    t.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("topology.units_per_layer"), std::string::npos) << e.what();
  }
}

TEST(CascadeEvaluator, MatchesAnIndependentForwardPass) {
  const auto t = small();
  CascadeEvaluator net(t);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto p = random_params(t, seed);
    const std::vector<double> x{0.3 * static_cast<double>(seed) - 1.0, 0.7, -0.2};
    Eigen::VectorXd y(2);
    net.forward(p, Eigen::Map<const Eigen::VectorXd>(x.data(), 3), y);
    const auto ref = reference_forward(t, p, x);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(y[i], ref[static_cast<std::size_t>(i)], 1e-14);
  }
}

TEST(CascadeEvaluator, JacobianMatchesCentralDifferences) {
  for (const CascadeTopology t : {small(), CascadeTopology{10, 5, 20, 6}}) {
    CascadeEvaluator net(t);
    auto p = initial_parameters(t, 7);
    // Perturb away from the initial weights so no block is special.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    for (double& v : p) v += u(rng);
    Eigen::VectorXd x(t.input_count);
    for (int i = 0; i < t.input_count; ++i) x[i] = std::sin(1.3 * i + 0.4);
    const std::size_t P = p.size();
    std::vector<double> J(static_cast<std::size_t>(t.output_count) * P);
    Eigen::VectorXd y(t.output_count), yp(t.output_count), ym(t.output_count);
    net.forward_with_jacobian(p, x, y, J.data());
    const double h = 1e-6;
    double worst = 0.0;
    for (std::size_t j = 0; j < P; ++j) {
      const double keep = p[j];
      p[j] = keep + h;
      net.forward(p, x, yp);
      p[j] = keep - h;
      net.forward(p, x, ym);
      p[j] = keep;
      for (int i = 0; i < t.output_count; ++i) {
        const double fd = (yp[i] - ym[i]) / (2 * h);
        worst = std::max(worst, std::abs(fd - J[static_cast<std::size_t>(i) * P + j]));
      }
    }
    EXPECT_LT(worst, 1e-7) << "parameters " << P;
  }
}

}  // namespace
}  // namespace tf::fnn
