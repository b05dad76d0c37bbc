// core::json_text, the writer of every --json output: whatever a string holds (quotes,
// backslashes, each control character, bytes that are not UTF-8) the text parses back
// to the same value; keys stay in the order written; a non-finite number is null.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "tf/core/json_text.hpp"

namespace tf::core {
namespace {

TEST(JsonText, EveryControlCharacterRoundTrips) {
  std::string nasty = "quote \" backslash \\ slash / ";
  for (int c = 1; c < 0x20; ++c) nasty += static_cast<char>(c);
  nasty += '\x7f';
  nasty += "\xc3\xa9 end";  // UTF-8 e-acute
  const std::string text = json_text({{"name", nasty}, {"list", {nasty, "plain"}}});
  // No raw control character reaches the text (a newline only as the indent's).
  for (char c : text) {
    if (c != '\n') EXPECT_GE(static_cast<unsigned char>(c), 0x20u) << "raw control character in:\n" << text;
  }
  const auto back = nlohmann::json::parse(text);
  EXPECT_EQ(back.at("name").get<std::string>(), nasty);
  EXPECT_EQ(back.at("list").at(0).get<std::string>(), nasty);
}

TEST(JsonText, BytesThatAreNotUtf8BecomeTheReplacementCharacter) {
  const std::string text = json_text({{"file", std::string("run-\xff\xfe.mcap")}});
  EXPECT_EQ(nlohmann::json::parse(text).at("file").get<std::string>(), "run-\xef\xbf\xbd\xef\xbf\xbd.mcap");
}

TEST(JsonText, KeysKeepTheirOrderAndNonFiniteNumbersAreNull) {
  const std::string text = json_text({{"z", 1},
                                      {"a", std::numeric_limits<double>::quiet_NaN()},
                                      {"m", std::numeric_limits<double>::infinity()},
                                      {"x", 0.1}});
  EXPECT_LT(text.find("\"z\""), text.find("\"a\""));
  EXPECT_LT(text.find("\"a\""), text.find("\"m\""));
  const auto back = nlohmann::json::parse(text);
  EXPECT_TRUE(back.at("a").is_null());
  EXPECT_TRUE(back.at("m").is_null());
  EXPECT_EQ(back.at("x").get<double>(), 0.1);  // shortest text that reads back the same double
  EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace tf::core
