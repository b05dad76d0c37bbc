#include <gtest/gtest.h>

#include "tf/config/yaml_node.hpp"
#include "tf/deploy/start_order.hpp"

namespace {

tf::deploy::Manifest manifest(const std::vector<std::pair<std::string, std::vector<std::string>>>& services) {
  tf::deploy::Manifest m;
  for (const auto& [name, after] : services) {
    tf::deploy::ServiceSpec s;
    s.name = name;
    s.executable = "trustfly-controller";
    s.after = after;
    s.where = s.after_where = "t.yaml:1:1";
    m.services.push_back(s);
  }
  return m;
}

std::vector<std::string> names(const tf::deploy::Manifest& m) {
  std::vector<std::string> out;
  for (auto i : tf::deploy::start_order(m)) out.push_back(m.services[i].name);
  return out;
}

TEST(StartOrder, DependenciesFirstOtherwiseManifestOrder) {
  EXPECT_EQ(names(manifest({{"plant", {"controller", "disturbance"}}, {"controller", {}}, {"disturbance", {}}})),
            (std::vector<std::string>{"controller", "disturbance", "plant"}));
  EXPECT_EQ(names(manifest({{"a", {}}, {"b", {}}, {"c", {}}})), (std::vector<std::string>{"a", "b", "c"}));
  // A chain written backwards, and a diamond.
  EXPECT_EQ(names(manifest({{"c", {"b"}}, {"b", {"a"}}, {"a", {}}})), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(names(manifest({{"d", {"b", "c"}}, {"c", {"a"}}, {"b", {"a"}}, {"a", {}}})),
            (std::vector<std::string>{"a", "c", "b", "d"}));
}

TEST(StartOrder, EveryServiceAfterItsDependencies) {
  const auto m = manifest({{"e", {"d"}}, {"a", {}}, {"d", {"b", "c"}}, {"c", {"a"}}, {"b", {}}, {"f", {"a", "e"}}});
  const auto order = tf::deploy::start_order(m);
  ASSERT_EQ(order.size(), m.services.size());
  std::vector<std::size_t> position(order.size());
  for (std::size_t p = 0; p < order.size(); ++p) position[order[p]] = p;
  for (std::size_t i = 0; i < m.services.size(); ++i)
    for (const auto& dep : m.services[i].after)
      EXPECT_LT(position[m.find(dep) - m.services.data()], position[i]) << dep << " before " << m.services[i].name;
}

TEST(StartOrder, TwoCycleIsAnError) {
  try {
    names(manifest({{"a", {"b"}}, {"b", {"a"}}}));
    FAIL() << "expected a cycle error";
  } catch (const tf::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("start-order cycle: a -> b -> a"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t.yaml:1:1"), std::string::npos) << e.what();
  }
}

}  // namespace
