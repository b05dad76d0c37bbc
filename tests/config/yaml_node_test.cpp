#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/config_error.hpp"
#include "../support/paths.hpp"
#include "tf/config/yaml_node.hpp"

using tf::config::ConfigError;
using tf::config::Node;
using tf::testing::config_error_of;

namespace {
const char* kText =
    "vehicle: quad\n"
    "duration_s: 20\n"
    "wind:\n"
    "  speed_mps: fast\n"
    "  gust: [1, 2]\n"
    "contrlr: nominal\n";
}  // namespace

TEST(YamlNode, UnknownKeyNamesFileLineAndSuggests) {
  const Node root = Node::load_string(kText, "s.yaml");
  const std::string e = config_error_of([&] { root.expect_keys({"vehicle", "duration_s", "wind", "controller"}); });
  EXPECT_NE(e.find("s.yaml:6:1"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'contrlr'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'controller'"), std::string::npos) << e;
}

TEST(YamlNode, WrongTypeNamesPathAndExpectation) {
  const Node root = Node::load_string(kText, "s.yaml");
  const std::string e = config_error_of([&] { (void)root.child("wind").number("speed_mps", 0, 60); });
  EXPECT_NE(e.find("s.yaml:4:14"), std::string::npos) << e;
  EXPECT_NE(e.find("'wind.speed_mps'"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number, got 'fast'"), std::string::npos) << e;
}

TEST(YamlNode, OutOfRangeAndWrongLength) {
  const Node root = Node::load_string(kText, "s.yaml");
  EXPECT_NE(config_error_of([&] { (void)root.number("duration_s", 0, 10); })
                .find("expected a number in [0, 10], got 20"),
            std::string::npos);
  EXPECT_NE(config_error_of([&] { (void)root.child("wind").numbers("gust", 3); }).find("expected 3 numbers, got 2"),
            std::string::npos);
  EXPECT_EQ(root.number("duration_s", 0, 100), 20.0);
  EXPECT_EQ(root.child("wind").numbers("gust"), (std::vector<double>{1, 2}));
}

TEST(YamlNode, MissingKeyAndChoices) {
  const Node root = Node::load_string(kText, "s.yaml");
  EXPECT_NE(config_error_of([&] { (void)root.get<std::string>("seed"); }).find("'seed': required key is missing"),
            std::string::npos);
  EXPECT_NE(config_error_of([&] { (void)root.choice("vehicle", {"airsim-quad", "parrot-mini"}); })
                .find("expected one of airsim-quad, parrot-mini, got 'quad'"),
            std::string::npos);
  EXPECT_EQ(root.get_or<int>("seed", 7), 7);
}

TEST(YamlNode, SyntaxErrorsAndMissingFiles) {
  EXPECT_NE(config_error_of([] { (void)Node::load_string("a: [1, 2\nb: 3\n", "bad.yaml"); }).find("bad.yaml:"),
            std::string::npos);
  EXPECT_NE(config_error_of([] { (void)Node::load_file("/nonexistent/x.yaml"); })
                .find("/nonexistent/x.yaml: cannot open"),
            std::string::npos);
  // A directory opens as an empty stream: say what it is, not "expected a YAML mapping".
  const std::string dir = std::filesystem::temp_directory_path().string();
  EXPECT_NE(config_error_of([&] { (void)Node::load_file(dir); }).find(dir + ": is a directory, expected a YAML file"),
            std::string::npos);
}

TEST(YamlNode, ADuplicatedKeyIsAnErrorNamingBothLines) {
  const std::string e = config_error_of([] {
    (void)Node::load_string("vehicle: quad\nwind:\n  speed_mps: 3\n  gust: [1, 2]\n  speed_mps: 5\n", "d.yaml");
  });
  EXPECT_NE(e.find("d.yaml:5:3: duplicate key 'speed_mps' in 'wind'"), std::string::npos) << e;
  EXPECT_NE(e.find("first at line 3, again at line 5"), std::string::npos) << e;
  // At the top level and inside a sequence's mappings too; the same key in two sibling
  // mappings is fine.
  EXPECT_NE(config_error_of([] { (void)Node::load_string("a: 1\nb: 2\na: 3\n", "t.yaml"); })
                .find("t.yaml:3:1: duplicate key 'a' in '(top level)': first at line 1"),
            std::string::npos);
  EXPECT_NE(config_error_of([] { (void)Node::load_string("s:\n  - {x: 1, x: 2}\n", "q.yaml"); })
                .find("duplicate key 'x' in 's[0]'"),
            std::string::npos);
  EXPECT_NO_THROW((void)Node::load_string("s:\n  - {x: 1}\n  - {x: 2}\nt: {x: 3}\n", "ok.yaml"));
}

TEST(YamlNode, EveryShippedYamlFileHasUniqueKeys) {
  std::size_t files = 0;
  for (const char* dir : {"configs", "deploy"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(tf::testing::source_path(dir))) {
      if (entry.path().extension() != ".yaml" && entry.path().extension() != ".yml") continue;
      EXPECT_NO_THROW((void)Node::load_file(entry.path().string())) << entry.path();
      ++files;
    }
  }
  EXPECT_GT(files, 10u);
}

TEST(YamlNode, AKeyThatIsAMappingIsAConfigErrorNotAYamlException) {
  // Found by config_loader_fuzz: "{a: 1} : x" makes a mapping the key.
  const Node root = Node::load_string("pulses:\n  - {amplitude_N: 35, mean_s: 3} : 1\n", "s.yaml");
  const Node pulse = root.child("pulses").elements().front();
  const std::string e = config_error_of([&] { pulse.expect_keys({"amplitude_N", "mean_s"}); });
  EXPECT_NE(e.find("s.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("plain key names"), std::string::npos) << e;
}
