#pragma once
// The offline ESN: the online learner's deep reservoir (5.2a) with a readout fitted ONCE
// by ridge regression (5.3) over a whole recorded span (e.g. 0-28 s of a flight, the
// training span of thesis 5.6.4) and frozen - the purest "offline" counterpart of
// Algorithm 2, which refits the same readout every step over the last N_b samples.
//
// Fitting reuses the online path unchanged: a Learner whose window holds exactly the
// span's labelled samples and which trains only once the window is full, i.e. after the
// last one (same labels (5.5), same washout, same SlidingRidge). Flying reuses the
// Compensator (same reservoir rebuilt from the stored configuration, driven by the
// controller's state stream, the stored weights loaded once).
//
// The model file, little-endian binary:
//
//   offset  field
//   0       magic "TFESNRO1" (8 bytes)
//   8       u32 format version (kFrozenReadoutFormatVersion)
//   12      reservoir: u32 input_count, u32 units_per_layer, u32 layer_count,
//           f64 input_scaling, f64 inter_layer_scaling, f64 spectral_radius,
//           f64 leak_rate, u32 washout_steps, u64 seed,
//           u32 normalisation count (0 or input_count), f64 input_offset[count],
//           f64 input_scale[count]
//           u64 reservoir fingerprint (DeepReservoir::fingerprint of that configuration)
//           u32 output_count, u32 feature_count, f64 weights[output_count x feature_count]
//           (row-major), u64 trained samples, u64 trained_through_step
//           u32 length + bytes: provenance (free text: log, span, lambda, residuals)
//           u64 FNV-1a 64 checksum of every byte before it
//
// Reading checks every field (magic, version, ranges, finite values, checksum, no
// trailing bytes), rebuilds the reservoir and refuses the file when its fingerprint
// differs from the stored one (the weights belong to another reservoir, e.g. a file
// edited by hand or written by a build that draws weights differently). Errors are
// FrozenReadoutError naming the file, the field and its byte offset.
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "tf/esn/learner.hpp"
#include "tf/esn/quadrotor_io.hpp"
#include "tf/esn/reservoir_config.hpp"
#include "tf/esn/types.hpp"

namespace tf::esn {

inline constexpr char kFrozenReadoutMagic[8] = {'T', 'F', 'E', 'S', 'N', 'R', 'O', '1'};
inline constexpr std::uint32_t kFrozenReadoutFormatVersion = 1;

class FrozenReadoutError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FrozenReadout {
  ReservoirConfig reservoir;
  std::uint64_t reservoir_fingerprint = 0;
  ReadoutMatrix weights;  ///< kQuadrotorOutputCount x reservoir.feature_count()
  std::uint64_t trained_samples = 0;
  std::uint64_t trained_through_step = 0;
  std::string provenance;

  /// Reservoir valid with the quadrotor input count, weights sized output x feature and
  /// finite, fingerprint equal to the rebuilt reservoir's. Throws std::invalid_argument
  /// naming the field.
  void validate() const;
};

/// One recorded step for fitting: the measured state and the wrench held over the
/// interval before it (the Learner's inputs).
struct RecordedStep {
  StateSample state;
  AppliedWrench applied_over_previous_interval;
};

struct FrozenReadoutFit {
  FrozenReadout model;
  /// RMS of (prediction - label) over the fitted samples, per output (N, N m).
  Wrench6 residual_rms_per_output = Wrench6::Zero();
};

/// Drives a Learner (config.reservoir, config.model; config.readout's ridge_lambda and
/// form, its window replaced by the span's sample count) over `steps` in order from a
/// zero reservoir, and fits the readout once over every label they yield. Throws
/// std::invalid_argument when the steps yield fewer labelled samples than
/// `min_samples` (at least 1) or the fit fails. Deterministic: same steps and config,
/// same bits.
FrozenReadoutFit fit_frozen_readout(const LearnerConfig& config, std::span<const RecordedStep> steps,
                                    int min_samples = 1);

/// The same over several recordings (a mix of flights): each sequence drives the
/// reservoir from zero, as in flight, with its own washout and no label across a
/// boundary; the one ridge solve is over the labelled samples of all of them.
FrozenReadoutFit fit_frozen_readout(const LearnerConfig& config,
                                    std::span<const std::vector<RecordedStep>> sequences, int min_samples = 1);

std::vector<std::byte> encode_frozen_readout(const FrozenReadout& model);
/// `source` names the bytes in errors (a path).
FrozenReadout decode_frozen_readout(const std::vector<std::byte>& bytes, const std::string& source);

void write_frozen_readout_file(const std::filesystem::path& path, const FrozenReadout& model);
FrozenReadout read_frozen_readout_file(const std::filesystem::path& path);

}  // namespace tf::esn
