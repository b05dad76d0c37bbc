// Parameter declarations (tf/params/fields.hpp) read by the YAML loader
// (tf/config/fields.hpp) and checked by validate(): one range, two messages.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "../support/config_error.hpp"
#include "tf/config/fields.hpp"
#include "tf/params/fields.hpp"

namespace {

using tf::config::Node;
using tf::testing::config_error_of;
namespace params = tf::params;

struct Rotor {
  double speed_radps = 100.0;
  double radius_m = 0.1;
  Eigen::Vector3d offset_m{0.0, 0.0, 0.0};
  std::uint32_t count = 4;
  std::uint64_t seed = 1;
  bool reversed = false;
  void validate() const;
};
constexpr params::Field<Rotor> kRotorFields[] = {
    {"speed_radps", "rad/s", &Rotor::speed_radps, params::closed(0, 1000), "rotor speed"},
    {"radius_m", "m", &Rotor::radius_m, params::positive(), "blade radius", true},
    {"offset_m", "m", &Rotor::offset_m, params::closed(-1, 1), "hub offset"},
    {"count", "", &Rotor::count, params::closed(1, 8), "rotors"},
    {"seed", "", &Rotor::seed, params::non_negative(), "seed"},
    {"reversed", "", &Rotor::reversed, {}, "spin direction"},
};
void Rotor::validate() const { params::check_fields<Rotor>(*this, kRotorFields, "rotor."); }

std::string invalid_argument_of(const Rotor& r) {
  try {
    r.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

Rotor load(const std::string& text) {
  const Node root = Node::load_string(text, "r.yaml");
  root.expect_keys(tf::config::field_keys<Rotor>(kRotorFields));
  Rotor r;
  tf::config::read_fields<Rotor>(root, kRotorFields, r);
  return r;
}

TEST(Fields, PresentKeysReplaceDefaultsAbsentOnesKeepThem) {
  const Rotor r = load("radius_m: 0.2\noffset_m: [0.1, -0.1, 0]\ncount: 6\nseed: 18446744073709551615\nreversed: true\n");
  EXPECT_EQ(r.radius_m, 0.2);
  EXPECT_EQ(r.speed_radps, 100.0);  // the initialiser
  EXPECT_EQ(r.offset_m, Eigen::Vector3d(0.1, -0.1, 0.0));
  EXPECT_EQ(r.count, 6u);
  EXPECT_EQ(r.seed, 18446744073709551615ULL);
  EXPECT_TRUE(r.reversed);
  EXPECT_EQ(invalid_argument_of(r), "");
}

TEST(Fields, LoaderNamesFileKeyAndDeclaredRange) {
  EXPECT_NE(config_error_of([] { load("radius_m: 0.1\nspeed_radps: 2000\n"); })
                .find("r.yaml:2:14: 'speed_radps': expected a number in [0, 1000], got 2000"),
            std::string::npos);
  EXPECT_NE(config_error_of([] { load("radius_m: 0\n"); }).find("'radius_m': expected a number > 0, got 0"),
            std::string::npos);
  EXPECT_NE(config_error_of([] { load("speed_radps: 1\n"); }).find("'radius_m': required key is missing"),
            std::string::npos);
  EXPECT_NE(config_error_of([] { load("radius_m: 1\noffset_m: [0, 2, 0]\n"); })
                .find("'offset_m[1]': expected a number in [-1, 1], got 2"),
            std::string::npos);
  EXPECT_NE(config_error_of([] { load("radius_m: 1\noffset_m: [0, 0]\n"); }).find("expected 3 numbers, got 2"),
            std::string::npos);
  EXPECT_NE(config_error_of([] { load("radius_m: 1\ncount: 2.5\n"); })
                .find("'count': expected an integer in [1, 8], got 2.5"),
            std::string::npos);
  EXPECT_NE(config_error_of([] { load("radius_m: 1\ncount: 9\n"); }).find("expected an integer in [1, 8], got 9"),
            std::string::npos);
  EXPECT_NE(config_error_of([] { load("radius_m: 1\nreversed: maybe\n"); }).find("expected true or false"),
            std::string::npos);
  EXPECT_NE(config_error_of([] { load("radius_m: 1\nradious_m: 1\n"); }).find("did you mean 'radius_m'"),
            std::string::npos);
  // The value as written: with 6 digits 1000.0000001 read "got 1000", inside [0, 1000].
  const std::string e = config_error_of([] { load("radius_m: 1\nspeed_radps: 1000.0000001\n"); });
  EXPECT_NE(e.find("expected a number in [0, 1000], got 1000.0000001"), std::string::npos) << e;
}

TEST(Fields, ValidateChecksTheSameRangeInTheSharedWords) {
  Rotor r;
  r.speed_radps = 2000;
  EXPECT_EQ(invalid_argument_of(r), "rotor.speed_radps: expected a finite value in [0, 1000], got 2000");
  r = Rotor{};
  r.radius_m = std::nan("");
  EXPECT_EQ(invalid_argument_of(r), "rotor.radius_m: expected finite and > 0, got nan");
  r = Rotor{};
  r.offset_m.y() = -3;
  EXPECT_EQ(invalid_argument_of(r), "rotor.offset_m[1]: expected a finite value in [-1, 1], got -3");
  r = Rotor{};
  r.count = 0;
  EXPECT_EQ(invalid_argument_of(r), "rotor.count: expected an integer in [1, 8], got 0");
}

TEST(Fields, RangeWords) {
  EXPECT_EQ(params::open_closed(0, 1).expected_value(), "a finite value in (0, 1]");
  EXPECT_EQ(params::at_least(2).expected_number(), "a number >= 2");
  EXPECT_EQ(params::finite().expected_value(), "a finite value");
  EXPECT_FALSE(params::finite().contains(std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(params::closed(0, 1).contains(1.0));
  EXPECT_FALSE(params::open_closed(0, 1).contains(0.0));
}

}  // namespace
