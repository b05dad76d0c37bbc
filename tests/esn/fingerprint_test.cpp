// FNV-1a against published test vectors, and the reservoir fingerprint: stable for the
// same configuration and seed, different when either changes.
#include <gtest/gtest.h>

#include <set>

#include "tf/esn/deep_reservoir.hpp"
#include "tf/esn/fingerprint.hpp"

namespace tf::esn {
namespace {

std::uint64_t fnv(std::string_view s) {
  Fnv1a64 h;
  h.add_bytes(s);
  return h.value();
}

TEST(Fnv1a64, PublishedTestVectors) {
  EXPECT_EQ(fnv(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv("foobar"), 0x85944171f73967e8ULL);
}

TEST(Fnv1a64, IntegersAndDoublesAreLittleEndianBytes) {
  Fnv1a64 a;
  a.add_u64(0x0102030405060708ULL);
  EXPECT_EQ(a.value(), fnv(std::string_view("\x08\x07\x06\x05\x04\x03\x02\x01", 8)));
  Fnv1a64 b;
  b.add_f64(1.0);  // 0x3ff0000000000000
  EXPECT_EQ(b.value(), fnv(std::string_view("\x00\x00\x00\x00\x00\x00\xf0\x3f", 8)));
  Fnv1a64 pz;
  pz.add_f64(0.0);
  Fnv1a64 nz;
  nz.add_f64(-0.0);
  EXPECT_NE(pz.value(), nz.value());
}

TEST(ReservoirFingerprint, StableForTheSameConfigurationAndSeed) {
  const ReservoirConfig config;
  EXPECT_EQ(DeepReservoir(config).fingerprint(), DeepReservoir(config).fingerprint());
  // Driving or resetting the reservoir does not change what it is.
  DeepReservoir r(config);
  const std::uint64_t before = r.fingerprint();
  r.update(Eigen::VectorXd::Ones(10));
  EXPECT_EQ(r.fingerprint(), before);
}

TEST(ReservoirFingerprint, ChangesWithSeedAndEveryConfigurationField) {
  std::set<std::uint64_t> seen;
  const auto add = [&seen](const ReservoirConfig& c) { return seen.insert(DeepReservoir(c).fingerprint()).second; };
  ReservoirConfig base;
  EXPECT_TRUE(add(base));
  ReservoirConfig c = base;
  c.seed = 2;
  EXPECT_TRUE(add(c));
  c = base;
  c.units_per_layer = 21;
  EXPECT_TRUE(add(c));
  c = base;
  c.layer_count = 4;
  EXPECT_TRUE(add(c));
  c = base;
  c.input_scaling = 0.5;
  EXPECT_TRUE(add(c));
  c = base;
  c.inter_layer_scaling = 0.5;
  EXPECT_TRUE(add(c));
  c = base;
  c.spectral_radius = 0.8;
  EXPECT_TRUE(add(c));
  c = base;
  c.leak_rate = 0.5;
  EXPECT_TRUE(add(c));
  c = base;
  c.washout_steps = 6;
  EXPECT_TRUE(add(c));
  c = base;
  c.input_scale = Eigen::VectorXd::Constant(10, 0.5);
  EXPECT_TRUE(add(c));
  c = base;
  c.input_offset = Eigen::VectorXd::Constant(10, 0.5);
  EXPECT_TRUE(add(c));
}

TEST(ReservoirFingerprint, PinnedValueForATinyReservoir) {
  // N_u = 1, N_r = 1, N_l = 2: every weight is a single U[-1, 1] draw (the recurrent
  // ones rescaled to |w| = 0.9 by one division and one product), so the value depends
  // only on mt19937_64, our 53-bit mapping and the hash format, none of which may
  // change without breaking learner/controller compatibility. Update deliberately.
  ReservoirConfig c;
  c.input_count = 1;
  c.units_per_layer = 1;
  c.layer_count = 2;
  c.seed = 42;
  const DeepReservoir r(c);
  EXPECT_NEAR(std::abs(r.recurrent_weights(0)(0, 0)), 0.9, 1e-15);
  EXPECT_EQ(r.fingerprint(), 0x71bbbacda50633c1ULL) << std::hex << r.fingerprint();
}

}  // namespace
}  // namespace tf::esn
