#include "tf/esn/frozen_readout.hpp"

#include <cmath>
#include <sstream>

#include "tf/esn/deep_reservoir.hpp"
#include "tf/params/byte_codec.hpp"
#include "tf/params/checks.hpp"

namespace tf::esn {

namespace {

std::string hex(std::uint64_t v) {
  std::ostringstream s;
  s << "0x" << std::hex << v;
  return s.str();
}

// The fingerprint of the reservoir this configuration draws.
std::uint64_t rebuilt_fingerprint(const ReservoirConfig& config) { return DeepReservoir(config).fingerprint(); }

}  // namespace

void FrozenReadout::validate() const {
  reservoir.validate();
  if (reservoir.input_count != kQuadrotorInputCount) {
    params::fail_range("reservoir.input_count", std::to_string(kQuadrotorInputCount) + " (u = [p_z, v, eta, w])",
                       reservoir.input_count);
  }
  if (weights.rows() != kQuadrotorOutputCount || weights.cols() != reservoir.feature_count()) {
    params::fail_range("weights", std::to_string(kQuadrotorOutputCount) + " x " +
                                      std::to_string(reservoir.feature_count()) + " (outputs x features)",
                       std::to_string(weights.rows()) + " x " + std::to_string(weights.cols()));
  }
  if (!weights.allFinite()) params::fail_range("weights", "finite values", "a non-finite value");
  const std::uint64_t rebuilt = rebuilt_fingerprint(reservoir);
  if (rebuilt != reservoir_fingerprint) {
    params::fail_range("reservoir_fingerprint", hex(rebuilt) + " (the reservoir this configuration draws)",
                       hex(reservoir_fingerprint));
  }
}

FrozenReadoutFit fit_frozen_readout(const LearnerConfig& config, std::span<const RecordedStep> steps,
                                    int min_samples) {
  const std::vector<std::vector<RecordedStep>> one{std::vector<RecordedStep>(steps.begin(), steps.end())};
  return fit_frozen_readout(config, std::span<const std::vector<RecordedStep>>(one), min_samples);
}

FrozenReadoutFit fit_frozen_readout(const LearnerConfig& config,
                                    std::span<const std::vector<RecordedStep>> sequences, int min_samples) {
  std::size_t total_steps = 0;
  for (const auto& steps : sequences) total_steps += steps.size();
  // Pass 1: how many labelled samples the sequences yield (washout and gaps excluded),
  // with a window that can hold them all and never trains.
  const int upper = std::max<int>(1, static_cast<int>(total_steps));
  LearnerConfig counting = config;
  counting.readout.window_samples = upper;
  counting.readout.min_train_samples = upper;
  counting.readout.condition_iterations = 0;
  int count = 0;
  {
    Learner learner(counting);
    for (const auto& steps : sequences) {
      learner.restart_sequence();
      for (const RecordedStep& s : steps) {
        if (learner.step(s.state, s.applied_over_previous_interval).sample_stored) ++count;
      }
    }
  }
  if (count < std::max(1, min_samples)) {
    throw std::invalid_argument("fit_frozen_readout: " + std::to_string(count) + " labelled samples in " +
                                std::to_string(total_steps) + " steps; need at least " +
                                std::to_string(std::max(1, min_samples)));
  }
  // Pass 2: the window holds exactly those samples, so the one solve happens after the
  // last of them, over all of them (5.3).
  LearnerConfig fitting = config;
  fitting.readout.window_samples = count;
  fitting.readout.min_train_samples = count;
  Learner learner(fitting);
  bool trained = false;
  for (const auto& steps : sequences) {
    learner.restart_sequence();
    for (const RecordedStep& s : steps) {
      trained = learner.step(s.state, s.applied_over_previous_interval).trained || trained;
    }
  }
  if (!trained || learner.version() != 1) {
    throw std::invalid_argument("fit_frozen_readout: the ridge solve over " + std::to_string(count) +
                                " samples failed (non-finite data?)");
  }
  FrozenReadoutFit fit;
  fit.model.reservoir = config.reservoir;
  fit.model.reservoir_fingerprint = learner.fingerprint();
  fit.model.weights = learner.weights();
  fit.model.trained_samples = static_cast<std::uint64_t>(count);
  fit.model.trained_through_step = learner.trained_through_step();
  const TrainReport& report = learner.last_train_report();
  fit.residual_rms_per_output = report.residual_rms_per_output.head<kQuadrotorOutputCount>();
  return fit;
}

std::vector<std::byte> encode_frozen_readout(const FrozenReadout& model) {
  try {
    model.validate();
  } catch (const std::invalid_argument& e) {
    throw FrozenReadoutError(std::string("frozen readout: ") + e.what());
  }
  const ReservoirConfig& r = model.reservoir;
  params::ByteWriter o;
  for (const char c : kFrozenReadoutMagic) o.put(c);
  o.put(kFrozenReadoutFormatVersion);
  o.put(static_cast<std::uint32_t>(r.input_count));
  o.put(static_cast<std::uint32_t>(r.units_per_layer));
  o.put(static_cast<std::uint32_t>(r.layer_count));
  o.put(r.input_scaling);
  o.put(r.inter_layer_scaling);
  o.put(r.spectral_radius);
  o.put(r.leak_rate);
  o.put(static_cast<std::uint32_t>(r.washout_steps));
  o.put(r.seed);
  const bool normalised = r.input_offset.size() > 0 || r.input_scale.size() > 0;
  o.put(static_cast<std::uint32_t>(normalised ? r.input_count : 0));
  if (normalised) {
    for (int i = 0; i < r.input_count; ++i) o.put(r.input_offset.size() > 0 ? r.input_offset[i] : 0.0);
    for (int i = 0; i < r.input_count; ++i) o.put(r.input_scale.size() > 0 ? r.input_scale[i] : 1.0);
  }
  o.put(model.reservoir_fingerprint);
  o.put(static_cast<std::uint32_t>(model.weights.rows()));
  o.put(static_cast<std::uint32_t>(model.weights.cols()));
  for (Eigen::Index i = 0; i < model.weights.size(); ++i) o.put(model.weights.data()[i]);
  o.put(model.trained_samples);
  o.put(model.trained_through_step);
  o.put_string(model.provenance);
  o.put_checksum();
  return o.bytes;
}

FrozenReadout decode_frozen_readout(const std::vector<std::byte>& bytes, const std::string& source) {
  params::ByteReader<FrozenReadoutError> in(bytes, source);
  in.expect_magic(kFrozenReadoutMagic, "a trustfly frozen ESN readout");
  const std::size_t version_at = in.pos();
  const auto version = in.get<std::uint32_t>("format version");
  if (version != kFrozenReadoutFormatVersion) {
    in.fail("format version",
            "expected " + std::to_string(kFrozenReadoutFormatVersion) + ", got " + std::to_string(version), version_at);
  }
  FrozenReadout m;
  ReservoirConfig& r = m.reservoir;
  const std::size_t reservoir_at = in.pos();
  r.input_count = static_cast<int>(in.get_count("reservoir.input_count", kQuadrotorInputCount, kQuadrotorInputCount));
  r.units_per_layer = static_cast<int>(in.get_count("reservoir.units_per_layer", 1, 4096));
  r.layer_count = static_cast<int>(in.get_count("reservoir.layer_count", 1, 64));
  r.input_scaling = in.get_finite("reservoir.input_scaling");
  r.inter_layer_scaling = in.get_finite("reservoir.inter_layer_scaling");
  r.spectral_radius = in.get_finite("reservoir.spectral_radius");
  r.leak_rate = in.get_finite("reservoir.leak_rate");
  r.washout_steps = static_cast<int>(in.get_count("reservoir.washout_steps", 0, 1000000));
  r.seed = in.get<std::uint64_t>("reservoir.seed");
  const auto normalisation =
      in.get_count("reservoir normalisation count (0 or input_count)", 0, static_cast<std::uint32_t>(r.input_count));
  if (normalisation != 0 && static_cast<int>(normalisation) != r.input_count) {
    in.fail("reservoir normalisation count", "expected 0 or " + std::to_string(r.input_count), in.pos() - 4);
  }
  if (normalisation > 0) {
    r.input_offset.resize(r.input_count);
    r.input_scale.resize(r.input_count);
    for (int i = 0; i < r.input_count; ++i) r.input_offset[i] = in.get_finite("reservoir.input_offset[" + std::to_string(i) + "]");
    for (int i = 0; i < r.input_count; ++i) r.input_scale[i] = in.get_finite("reservoir.input_scale[" + std::to_string(i) + "]");
  }
  try {
    r.validate();
  } catch (const std::invalid_argument& e) {
    in.fail("reservoir", e.what(), reservoir_at);
  }
  const std::size_t fingerprint_at = in.pos();
  m.reservoir_fingerprint = in.get<std::uint64_t>("reservoir fingerprint");
  const std::uint64_t rebuilt = rebuilt_fingerprint(r);
  if (rebuilt != m.reservoir_fingerprint) {
    in.fail("reservoir fingerprint",
            "the stored " + hex(m.reservoir_fingerprint) + " is not the " + hex(rebuilt) +
                " of the reservoir its configuration draws: these weights belong to another reservoir",
            fingerprint_at);
  }
  const std::size_t outputs_at = in.pos();
  const auto outputs = in.get<std::uint32_t>("output_count");
  if (outputs != static_cast<std::uint32_t>(kQuadrotorOutputCount)) {
    in.fail("output_count",
            "expected " + std::to_string(kQuadrotorOutputCount) + " ([f_a_hat; tau_a_hat]), got " +
                std::to_string(outputs),
            outputs_at);
  }
  const std::size_t features_at = in.pos();
  const auto features = in.get<std::uint32_t>("feature_count");
  if (features != static_cast<std::uint32_t>(r.feature_count())) {
    in.fail("feature_count",
            "expected " + std::to_string(r.feature_count()) + " (layers x units + 1), got " + std::to_string(features),
            features_at);
  }
  m.weights.resize(outputs, features);
  for (Eigen::Index i = 0; i < m.weights.size(); ++i) {
    m.weights.data()[i] = in.get_finite("weights[" + std::to_string(i) + "]");
  }
  m.trained_samples = in.get<std::uint64_t>("trained samples");
  m.trained_through_step = in.get<std::uint64_t>("trained_through_step");
  m.provenance = in.get_string("provenance", 1u << 20);
  in.expect_checksum_and_end();
  return m;
}

void write_frozen_readout_file(const std::filesystem::path& path, const FrozenReadout& model) {
  params::write_file_bytes<FrozenReadoutError>(path.string(), encode_frozen_readout(model), "the readout file");
}

FrozenReadout read_frozen_readout_file(const std::filesystem::path& path) {
  return decode_frozen_readout(params::read_file_bytes<FrozenReadoutError>(path.string(), "the readout file"),
                               path.string());
}

}  // namespace tf::esn
