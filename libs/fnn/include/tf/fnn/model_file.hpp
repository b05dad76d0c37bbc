#pragma once
// The trained model as a versioned file the controller loads. Little-endian binary:
//
//   offset  field
//   0       magic "TFFNNMDL" (8 bytes)
//   8       u32 format version (kModelFormatVersion)
//   12      u32 input_count, u32 hidden_layer_count, u32 units_per_layer, u32 output_count
//   28      u32 activation (1 = tanh hidden / linear output)
//           input names, output names: per name u32 length + UTF-8 bytes (<= 255)
//           f64 input_min[n_x], input_max[n_x], output_min[n_y], output_max[n_y]
//           u64 parameter_count, f64 parameters[parameter_count]
//           u32 length + bytes: provenance (free text: log, span, seed, report)
//           u64 FNV-1a 64 checksum of every byte before it
//
// Reading checks everything (magic, version, sizes, name lengths, counts against the
// topology, finite values, checksum, no trailing bytes) and throws ModelFileError naming
// the file, the field and its byte offset.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "tf/fnn/cascade_network.hpp"
#include "tf/fnn/min_max_scaler.hpp"

namespace tf::fnn {

inline constexpr char kModelMagic[8] = {'T', 'F', 'F', 'N', 'N', 'M', 'D', 'L'};
inline constexpr std::uint32_t kModelFormatVersion = 1;
inline constexpr std::uint32_t kActivationTanhLinear = 1;

class ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FnnModel {
  CascadeTopology topology;
  std::vector<std::string> input_names;   ///< n_x, in input order (unit-suffixed)
  std::vector<std::string> output_names;  ///< n_y
  MinMaxScaler input_scaler;
  MinMaxScaler output_scaler;
  std::vector<double> parameters;
  std::string provenance;

  /// Sizes agree with the topology, names non-empty (<= 255 bytes), values finite.
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

std::vector<std::byte> encode_model(const FnnModel& model);
/// `source` names the bytes in errors (a path).
FnnModel decode_model(const std::vector<std::byte>& bytes, const std::string& source);

void write_model_file(const std::filesystem::path& path, const FnnModel& model);
FnnModel read_model_file(const std::filesystem::path& path);

/// Refuses a model whose inputs or outputs are not exactly `input_names` /
/// `output_names` (count and order): ModelFileError "<source>: input_names[4]: expected
/// 'roll_rad', got 'pitch_rad'" (or the count).
void require_signature(const FnnModel& model, const std::vector<std::string>& input_names,
                       const std::vector<std::string>& output_names, const std::string& source);

}  // namespace tf::fnn
