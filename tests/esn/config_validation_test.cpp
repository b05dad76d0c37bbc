// Every validate() names the offending field and its expected range.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

#include "tf/esn/compensator.hpp"
#include "tf/esn/esp_index.hpp"
#include "tf/esn/learner.hpp"
#include "tf/esn/reservoir_config.hpp"

namespace tf::esn {
namespace {

void expect_rejects(const std::function<void()>& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no exception for " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
  }
}

TEST(ConfigValidation, DefaultsAreValid) {
  EXPECT_NO_THROW(ReservoirConfig{}.validate());
  EXPECT_NO_THROW(ReadoutConfig{}.validate());
  EXPECT_NO_THROW(NominalModel{}.validate());
  EXPECT_NO_THROW(LearnerConfig{}.validate());
  EXPECT_NO_THROW(EspOptions{}.validate());
}

TEST(ConfigValidation, Reservoir) {
  const auto check = [](const std::function<void(ReservoirConfig&)>& edit, const std::string& field) {
    ReservoirConfig c;
    edit(c);
    expect_rejects([&c] { c.validate(); }, field);
    expect_rejects([&c] { DeepReservoir r(c); }, field);
  };
  check([](ReservoirConfig& c) { c.units_per_layer = 0; }, "reservoir.units_per_layer");
  check([](ReservoirConfig& c) { c.layer_count = 0; }, "reservoir.layer_count");
  check([](ReservoirConfig& c) { c.input_count = 0; }, "reservoir.input_count");
  check([](ReservoirConfig& c) { c.input_scaling = 0.0; }, "reservoir.input_scaling");
  check([](ReservoirConfig& c) { c.inter_layer_scaling = -1.0; }, "reservoir.inter_layer_scaling");
  check([](ReservoirConfig& c) { c.spectral_radius = std::numeric_limits<double>::quiet_NaN(); },
        "reservoir.spectral_radius");
  check([](ReservoirConfig& c) { c.leak_rate = 0.0; }, "reservoir.leak_rate");
  check([](ReservoirConfig& c) { c.leak_rate = 1.5; }, "reservoir.leak_rate");
  check([](ReservoirConfig& c) { c.washout_steps = -1; }, "reservoir.washout_steps");
  check([](ReservoirConfig& c) { c.input_scale = Eigen::VectorXd::Ones(3); }, "reservoir.input_scale.size()");
  check([](ReservoirConfig& c) { c.input_scale = Eigen::VectorXd::Zero(10); }, "reservoir.input_scale[0]");
  check(
      [](ReservoirConfig& c) {
        c.input_offset = Eigen::VectorXd::Zero(10);
        c.input_offset(4) = std::numeric_limits<double>::infinity();
      },
      "reservoir.input_offset[4]");
}

TEST(ConfigValidation, Readout) {
  const auto check = [](const std::function<void(ReadoutConfig&)>& edit, const std::string& field) {
    ReadoutConfig c;
    edit(c);
    expect_rejects([&c] { c.validate(); }, field);
    expect_rejects([&c] { SlidingRidge r(101, 6, c); }, field);
  };
  check([](ReadoutConfig& c) { c.window_samples = 0; }, "readout.window_samples");
  check([](ReadoutConfig& c) { c.min_train_samples = 21; }, "readout.min_train_samples");
  check([](ReadoutConfig& c) { c.ridge_lambda = 0.0; }, "readout.ridge_lambda");
  check([](ReadoutConfig& c) { c.forgetting_factor = 0.0; }, "readout.forgetting_factor");
  check([](ReadoutConfig& c) { c.forgetting_factor = 1.01; }, "readout.forgetting_factor");
  check([](ReadoutConfig& c) { c.primal_refresh_period = 0; }, "readout.primal_refresh_period");
  check([](ReadoutConfig& c) { c.condition_iterations = -1; }, "readout.condition_iterations");
  check([](ReadoutConfig& c) { c.form = static_cast<RidgeFormChoice>(7); }, "readout.form");
}

TEST(ConfigValidation, ModelAndLearner) {
  const auto check = [](const std::function<void(NominalModel&)>& edit, const std::string& field) {
    NominalModel m;
    edit(m);
    expect_rejects([&m] { m.validate(); }, field);
    LearnerConfig c;
    c.model = m;
    expect_rejects([&c] { Learner l(c); }, field);
  };
  check([](NominalModel& m) { m.mass_kg = 0.0; }, "model.mass_kg");
  check([](NominalModel& m) { m.sample_time_s = -0.01; }, "model.sample_time_s");
  check([](NominalModel& m) { m.gravity_mps2 = -9.81; }, "model.gravity_mps2");
  check([](NominalModel& m) { m.inertia_kgm2(0, 1) = 0.3; }, "model.inertia_kgm2");
  check([](NominalModel& m) { m.inertia_kgm2(2, 2) = -1.0; }, "model.inertia_kgm2");
  LearnerConfig c;
  c.reservoir.input_count = 9;
  expect_rejects([&c] { c.validate(); }, "reservoir.input_count");
  expect_rejects([&c] { Compensator comp(c.reservoir); }, "reservoir.input_count");
}

}  // namespace
}  // namespace tf::esn
