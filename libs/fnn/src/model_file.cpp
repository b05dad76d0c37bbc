#include "tf/fnn/model_file.hpp"

#include <cmath>

#include "tf/params/byte_codec.hpp"
#include "tf/params/checks.hpp"

namespace tf::fnn {

void FnnModel::validate() const {
  topology.validate();
  const auto check_names = [](const std::vector<std::string>& names, int expected, const char* field) {
    if (static_cast<int>(names.size()) != expected) {
      params::fail_range(field, std::to_string(expected) + " names", names.size());
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i].empty() || names[i].size() > 255) {
        params::fail_range(std::string(field) + "[" + std::to_string(i) + "] length", "1..255 bytes",
                           names[i].size());
      }
    }
  };
  check_names(input_names, topology.input_count, "input_names");
  check_names(output_names, topology.output_count, "output_names");
  if (input_scaler.channel_count() != topology.input_count)
    params::fail_range("input_scaler channels", std::to_string(topology.input_count), input_scaler.channel_count());
  if (output_scaler.channel_count() != topology.output_count)
    params::fail_range("output_scaler channels", std::to_string(topology.output_count),
                       output_scaler.channel_count());
  if (parameters.size() != topology.parameter_count())
    params::fail_range("parameters", std::to_string(topology.parameter_count()) + " values for the topology",
                       parameters.size());
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (!std::isfinite(parameters[i])) params::fail_range("parameters[" + std::to_string(i) + "]", "finite", parameters[i]);
  }
}

namespace {
using Out = params::ByteWriter;
using In = params::ByteReader<ModelFileError>;
}  // namespace

std::vector<std::byte> encode_model(const FnnModel& model) {
  model.validate();
  Out o;
  for (const char c : kModelMagic) o.put(c);
  o.put(kModelFormatVersion);
  o.put(static_cast<std::uint32_t>(model.topology.input_count));
  o.put(static_cast<std::uint32_t>(model.topology.hidden_layer_count));
  o.put(static_cast<std::uint32_t>(model.topology.units_per_layer));
  o.put(static_cast<std::uint32_t>(model.topology.output_count));
  o.put(kActivationTanhLinear);
  for (const auto& n : model.input_names) o.put_string(n);
  for (const auto& n : model.output_names) o.put_string(n);
  for (const double v : model.input_scaler.min()) o.put(v);
  for (const double v : model.input_scaler.max()) o.put(v);
  for (const double v : model.output_scaler.min()) o.put(v);
  for (const double v : model.output_scaler.max()) o.put(v);
  o.put(static_cast<std::uint64_t>(model.parameters.size()));
  for (const double v : model.parameters) o.put(v);
  o.put_string(model.provenance);
  o.put_checksum();
  return o.bytes;
}

FnnModel decode_model(const std::vector<std::byte>& bytes, const std::string& source) {
  In in(bytes, source);
  in.expect_magic(kModelMagic, "a trustfly FNN model");
  const std::size_t version_at = in.pos();
  const auto version = in.get<std::uint32_t>("format version");
  if (version != kModelFormatVersion) {
    in.fail("format version", "expected " + std::to_string(kModelFormatVersion) + ", got " + std::to_string(version),
            version_at);
  }
  FnnModel m;
  m.topology.input_count = static_cast<int>(in.get_count("input_count", 1, 4096));
  m.topology.hidden_layer_count = static_cast<int>(in.get_count("hidden_layer_count", 1, 64));
  m.topology.units_per_layer = static_cast<int>(in.get_count("units_per_layer", 1, 4096));
  m.topology.output_count = static_cast<int>(in.get_count("output_count", 1, 4096));
  in.get_count("activation", kActivationTanhLinear, kActivationTanhLinear);
  for (int i = 0; i < m.topology.input_count; ++i)
    m.input_names.push_back(in.get_string("input_names[" + std::to_string(i) + "]", 255));
  for (int i = 0; i < m.topology.output_count; ++i)
    m.output_names.push_back(in.get_string("output_names[" + std::to_string(i) + "]", 255));
  const auto ranges = [&](int n, const std::string& field) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = in.get_finite(field + "[" + std::to_string(i) + "]");
    return v;
  };
  const Eigen::VectorXd in_min = ranges(m.topology.input_count, "input_min");
  const Eigen::VectorXd in_max = ranges(m.topology.input_count, "input_max");
  const Eigen::VectorXd out_min = ranges(m.topology.output_count, "output_min");
  const Eigen::VectorXd out_max = ranges(m.topology.output_count, "output_max");
  try {
    m.input_scaler = MinMaxScaler(in_min, in_max);
    m.output_scaler = MinMaxScaler(out_min, out_max);
  } catch (const std::invalid_argument& e) {
    in.fail("normalisation", e.what(), in.pos());
  }
  const std::size_t count_at = in.pos();
  const auto count = in.get<std::uint64_t>("parameter_count");
  if (count != m.topology.parameter_count()) {
    in.fail("parameter_count",
            "expected " + std::to_string(m.topology.parameter_count()) + " for the topology, got " +
                std::to_string(count),
            count_at);
  }
  m.parameters.resize(count);
  for (std::size_t i = 0; i < count; ++i) m.parameters[i] = in.get_finite("parameters[" + std::to_string(i) + "]");
  m.provenance = in.get_string("provenance", 1u << 20);
  in.expect_checksum_and_end();
  return m;
}

void write_model_file(const std::filesystem::path& path, const FnnModel& model) {
  params::write_file_bytes<ModelFileError>(path.string(), encode_model(model), "the model file");
}

FnnModel read_model_file(const std::filesystem::path& path) {
  return decode_model(params::read_file_bytes<ModelFileError>(path.string(), "the model file"), path.string());
}

void require_signature(const FnnModel& model, const std::vector<std::string>& input_names,
                       const std::vector<std::string>& output_names, const std::string& source) {
  const auto check = [&](const std::vector<std::string>& got, const std::vector<std::string>& want,
                         const char* field) {
    if (got.size() != want.size()) {
      throw ModelFileError(source + ": " + field + ": expected " + std::to_string(want.size()) + " entries, got " +
                           std::to_string(got.size()));
    }
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (got[i] != want[i]) {
        throw ModelFileError(source + ": " + field + "[" + std::to_string(i) + "]: expected '" + want[i] +
                             "', got '" + got[i] + "'");
      }
    }
  };
  check(model.input_names, input_names, "input_names");
  check(model.output_names, output_names, "output_names");
}

}  // namespace tf::fnn
