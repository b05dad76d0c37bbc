// The model file: exact round trip, and every kind of bad file refused with the field
// and the byte offset.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "tf/fnn/lm_training.hpp"
#include "tf/fnn/model_file.hpp"
#include "tf/fnn/quadrotor_signature.hpp"

namespace tf::fnn {
namespace {

FnnModel sample_model() {
  FnnModel m;
  m.topology = CascadeTopology{};  // the thesis's 10 -> 5 x 20 -> 6
  m.input_names = quadrotor_input_names();
  m.output_names = quadrotor_output_names();
  Eigen::VectorXd lo(10), hi(10);
  for (int i = 0; i < 10; ++i) {
    lo[i] = -1.0 - 0.1 * i;
    hi[i] = 2.0 + 1.0 / 3.0 * i;
  }
  m.input_scaler = MinMaxScaler(lo, hi);
  m.output_scaler = MinMaxScaler(Eigen::VectorXd::Constant(6, -50.0), Eigen::VectorXd::Constant(6, 0.1));
  m.parameters = initial_parameters(m.topology, 99);
  m.provenance = "test model";
  return m;
}

std::string error_of(const std::vector<std::byte>& bytes) {
  try {
    decode_model(bytes, "m.fnn");
  } catch (const ModelFileError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, RoundTripIsExact) {
  const FnnModel m = sample_model();
  const auto path = std::filesystem::temp_directory_path() / ("tf-fnn-" + std::to_string(::getpid()) + ".fnn");
  write_model_file(path, m);
  const FnnModel r = read_model_file(path);
  std::filesystem::remove(path);
  EXPECT_EQ(r.topology, m.topology);
  EXPECT_EQ(r.input_names, m.input_names);
  EXPECT_EQ(r.output_names, m.output_names);
  EXPECT_EQ(r.provenance, m.provenance);
  ASSERT_EQ(r.parameters.size(), m.parameters.size());
  EXPECT_EQ(std::memcmp(r.parameters.data(), m.parameters.data(), m.parameters.size() * sizeof(double)), 0);
  EXPECT_EQ(r.input_scaler.min(), m.input_scaler.min());
  EXPECT_EQ(r.input_scaler.max(), m.input_scaler.max());
  EXPECT_EQ(r.output_scaler.max(), m.output_scaler.max());
  EXPECT_EQ(encode_model(r), encode_model(m));
}

TEST(ModelFile, RefusesWrongMagicVersionTruncationDamageAndTrailingBytes) {
  const auto good = encode_model(sample_model());
  auto bad = good;
  bad[0] = std::byte{'X'};
  EXPECT_NE(error_of(bad).find("offset 0: magic"), std::string::npos) << error_of(bad);

  bad = good;
  bad[8] = std::byte{2};
  EXPECT_NE(error_of(bad).find("offset 8: format version: expected 1, got 2"), std::string::npos) << error_of(bad);

  bad = good;
  bad[12] = std::byte{0};  // input_count 0
  EXPECT_NE(error_of(bad).find("offset 12: input_count"), std::string::npos) << error_of(bad);

  bad.assign(good.begin(), good.begin() + 5000);
  EXPECT_NE(error_of(bad).find("file ends"), std::string::npos) << error_of(bad);

  bad = good;
  bad[bad.size() - 200] ^= std::byte{1};  // one bit of a weight
  EXPECT_NE(error_of(bad).find("checksum"), std::string::npos) << error_of(bad);

  bad = good;
  bad.push_back(std::byte{0});
  EXPECT_NE(error_of(bad).find("trailing"), std::string::npos) << error_of(bad);
}

TEST(ModelFile, SignatureMismatchNamesTheField) {
  FnnModel m = sample_model();
  EXPECT_NO_THROW(require_signature(m, quadrotor_input_names(), quadrotor_output_names(), "m.fnn"));
  std::swap(m.input_names[4], m.input_names[5]);
  try {
    require_signature(m, quadrotor_input_names(), quadrotor_output_names(), "m.fnn");
    FAIL();
  } catch (const ModelFileError& e) {
    EXPECT_STREQ(e.what(), "m.fnn: input_names[4]: expected 'roll_rad', got 'pitch_rad'");
  }
  auto outputs = quadrotor_output_names();
  outputs.pop_back();
  try {
    require_signature(sample_model(), quadrotor_input_names(), outputs, "m.fnn");
    FAIL();
  } catch (const ModelFileError& e) {
    EXPECT_STREQ(e.what(), "m.fnn: output_names: expected 5 entries, got 6");
  }
}

TEST(ModelFile, EncodeRefusesAnInconsistentModel) {
  FnnModel m = sample_model();
  m.parameters.pop_back();
  EXPECT_THROW(encode_model(m), std::invalid_argument);
}

}  // namespace
}  // namespace tf::fnn
