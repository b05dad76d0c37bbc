// configs/foxglove/trustfly-layout.json names only topics of the topic table and fields
// of their IDL types, so a renamed topic or field cannot leave the shipped layout empty.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <set>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../support/paths.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/idl/idl_text.hpp"

namespace {

/// The member names of `struct Name { ... };` in the IDL text.
std::set<std::string> members_of(std::string_view scoped_type) {
  const std::string name(scoped_type.substr(scoped_type.rfind(':') + 1));
  const std::string idl(tf::idl::trustfly_idl_text());
  std::smatch body;
  EXPECT_TRUE(std::regex_search(idl, body, std::regex("struct " + name + " \\{([^}]*)\\}"))) << name;
  std::set<std::string> out;
  const std::string text = body[1].str();
  const std::regex member(R"(([A-Za-z_][A-Za-z0-9_]*)\s*(\[[0-9]+\])?\s*;)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), member); it != std::sregex_iterator(); ++it)
    out.insert((*it)[1].str());
  return out;
}

/// Checks a message path `"topic".field[...]...` (or a bare quoted topic).
void check_path(const std::string& path) {
  SCOPED_TRACE(path);
  std::smatch m;
  ASSERT_TRUE(std::regex_match(path, m, std::regex(R"x("([^"]+)"(?:\.([A-Za-z_][A-Za-z0-9_]*).*)?)x")));
  const auto* spec = tf::dds::find_topic_by_name(m[1].str());
  ASSERT_NE(spec, nullptr) << "not a trustfly topic";
  if (m[2].matched) EXPECT_EQ(members_of(spec->type_name).count(m[2].str()), 1u) << "no such field in " << spec->type_name;
}

void walk(const nlohmann::json& j, std::size_t& paths) {
  if (j.is_object()) {
    for (const auto& [key, v] : j.items()) {
      if ((key == "value" || key == "topicPath") && v.is_string() && !v.get<std::string>().empty() &&
          v.get<std::string>()[0] == '"') {
        check_path(v.get<std::string>());
        ++paths;
      } else if (key == "topicName") {
        EXPECT_NE(tf::dds::find_topic_by_name(v.get<std::string>()), nullptr) << v;
      } else {
        walk(v, paths);
      }
    }
  } else if (j.is_array()) {
    for (const auto& v : j) walk(v, paths);
  }
}

}  // namespace

TEST(FoxgloveLayout, NamesOnlyOurTopicsAndFields) {
  std::ifstream in(tf::testing::source_path("configs/foxglove/trustfly-layout.json"));
  ASSERT_TRUE(in) << "configs/foxglove/trustfly-layout.json";
  const auto layout = nlohmann::json::parse(in);
  ASSERT_TRUE(layout.contains("configById") && layout.contains("layout"));
  std::size_t paths = 0;
  walk(layout["configById"], paths);
  EXPECT_GE(paths, 15u);
  // Every panel the mosaic names is configured.
  std::function<void(const nlohmann::json&)> panels = [&](const nlohmann::json& node) {
    if (node.is_string()) {
      EXPECT_TRUE(layout["configById"].contains(node.get<std::string>())) << node;
    } else {
      panels(node["first"]);
      panels(node["second"]);
    }
  };
  panels(layout["layout"]);
}
