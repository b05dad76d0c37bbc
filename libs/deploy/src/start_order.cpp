#include "tf/deploy/start_order.hpp"

#include <map>
#include <string>

#include "tf/config/yaml_node.hpp"

namespace tf::deploy {
namespace {

[[noreturn]] void fail_at(const ServiceSpec& s, const std::string& message) {
  throw config::ConfigError(s.after_where + ": '" + s.name + ".after': " + message);
}

// Depth-first search from `at`; on reaching a service already on the path, returns the
// cycle spelled from it, e.g. "a -> b -> a".
bool find_cycle(const Manifest& m, const std::map<std::string, std::size_t>& index, std::size_t at,
                std::vector<int>& mark, std::vector<std::size_t>& path, std::string& cycle) {
  mark[at] = 1;  // on the current path
  path.push_back(at);
  for (const auto& dep : m.services[at].after) {
    const std::size_t next = index.at(dep);
    if (mark[next] == 1) {
      std::size_t first = 0;
      while (path[first] != next) ++first;
      for (std::size_t i = first; i < path.size(); ++i) cycle += m.services[path[i]].name + " -> ";
      cycle += m.services[next].name;
      return true;
    }
    if (mark[next] == 0 && find_cycle(m, index, next, mark, path, cycle)) return true;
  }
  path.pop_back();
  mark[at] = 2;  // done, no cycle through it
  return false;
}

}  // namespace

std::vector<std::size_t> start_order(const Manifest& m) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < m.services.size(); ++i) index[m.services[i].name] = i;
  for (const auto& s : m.services) {
    for (const auto& dep : s.after) {
      if (dep == s.name) fail_at(s, "a service cannot start after itself");
      if (!index.count(dep)) {
        std::string known;
        for (const auto& other : m.services) known += (known.empty() ? "" : ", ") + other.name;
        fail_at(s, "unknown service '" + dep + "'; the manifest's services are: " + known);
      }
    }
  }
  std::vector<int> mark(m.services.size(), 0);
  for (std::size_t i = 0; i < m.services.size(); ++i) {
    std::vector<std::size_t> path;
    std::string cycle;
    if (mark[i] == 0 && find_cycle(m, index, i, mark, path, cycle)) {
      fail_at(m.services[index.at(cycle.substr(0, cycle.find(' ')))], "start-order cycle: " + cycle);
    }
  }
  // Kahn's algorithm, always taking the earliest ready service in manifest order.
  std::vector<std::size_t> order;
  std::vector<bool> placed(m.services.size(), false);
  while (order.size() < m.services.size()) {
    for (std::size_t i = 0; i < m.services.size(); ++i) {
      if (placed[i]) continue;
      bool deps_placed = true;
      for (const auto& dep : m.services[i].after) deps_placed = deps_placed && placed[index.at(dep)];
      if (!deps_placed) continue;
      placed[i] = true;
      order.push_back(i);
      break;
    }
  }
  return order;
}

}  // namespace tf::deploy
