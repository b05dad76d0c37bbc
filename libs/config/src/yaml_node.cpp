#include "tf/config/yaml_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace tf::config {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a sequence";
  return "nothing";
}

template <class T>
const char* type_name();
template <> const char* type_name<double>() { return "a number"; }
template <> const char* type_name<int>() { return "an integer"; }
template <> const char* type_name<std::uint64_t>() { return "a non-negative integer"; }
template <> const char* type_name<bool>() { return "true or false"; }
template <> const char* type_name<std::string>() { return "a string"; }

/// Throws when a mapping at or below `node` holds a key twice. yaml-cpp keeps both
/// entries and a lookup finds only the first, so the second would be ignored silently.
void expect_unique_keys(const YAML::Node& node, const std::string& file, const std::string& path, int depth) {
  // Aliases may share subtrees; any real configuration is far shallower than this.
  constexpr int kMaxDepth = 64;
  if (depth > kMaxDepth) return;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      expect_unique_keys(node[i], file, path + "[" + std::to_string(i) + "]", depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Mark> seen;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) continue;
    const std::string key = entry.first.Scalar();
    const YAML::Mark mark = entry.first.Mark();
    const auto [first, inserted] = seen.emplace(key, mark);
    if (!inserted) {
      throw ConfigError(file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) +
                        ": duplicate key '" + key + "' in '" + (path.empty() ? "(top level)" : path) +
                        "': first at line " + std::to_string(first->second.line + 1) + ", again at line " +
                        std::to_string(mark.line + 1));
    }
    expect_unique_keys(entry.second, file, path.empty() ? key : path + "." + key, depth + 1);
  }
}

}  // namespace

Node::Node(YAML::Node node, std::shared_ptr<const std::string> file, std::string path, YAML::Mark parent_mark)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)),
      mark_(node_.IsDefined() && node_.Mark().line >= 0 ? node_.Mark() : parent_mark) {}

Node Node::load_string(const std::string& text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(text);
    expect_unique_keys(root, name, "", 0);
    return Node(std::move(root), std::make_shared<const std::string>(name), "", YAML::Mark());
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": YAML syntax error: " + e.msg);
  }
}

Node Node::load_file(const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw ConfigError(path + ": is a directory, expected a YAML file");
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  Node root = load_string(buffer.str(), path);
  if (!root.is_map()) throw ConfigError(path + ": expected a YAML mapping at the top level");
  return root;
}

std::string Node::where() const {
  if (mark_.line < 0) return *file_;
  return *file_ + ":" + std::to_string(mark_.line + 1) + ":" + std::to_string(mark_.column + 1);
}

void Node::fail(std::string_view message) const {
  throw ConfigError(where() + ": '" + (path_.empty() ? std::string("(top level)") : path_) + "': " + std::string(message));
}

void Node::fail_at_named_key(std::string_view message) const {
  const std::size_t end = message.find_first_not_of(
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.");
  const std::string_view field = message.substr(0, end == std::string_view::npos ? message.size() : end);
  Node at = *this;
  std::size_t begin = 0;
  bool whole = !field.empty();
  while (begin < field.size()) {
    const std::size_t dot = std::min(field.find('.', begin), field.size());
    const std::string_view key = field.substr(begin, dot - begin);
    const std::optional<Node> next = at.is_map() && !key.empty() ? at.optional_child(key) : std::nullopt;
    if (!next) {
      whole = false;
      break;
    }
    at = *next;
    begin = dot + 1;
  }
  if (at.mark_.line < 0) at = *this;  // a key without a position (cannot happen for parsed files)
  // "rotor.max_speed_radps: expected ..." at 'rotor.max_speed_radps' reads without the repeat.
  const std::string_view rest = message.substr(field.size());
  if (whole && rest.rfind(": ", 0) == 0) at.fail(rest.substr(2));
  at.fail(message);
}

bool Node::has(std::string_view key) const {
  return node_.IsMap() && node_[std::string(key)].IsDefined() && !node_[std::string(key)].IsNull();
}

void Node::expect_keys(std::initializer_list<std::string_view> allowed) const {
  expect_keys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void Node::expect_keys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail("expected a mapping, got " + scalar_text(node_));
  for (const auto& entry : node_) {
    // A key must be a plain name; YAML also allows a mapping or a list as a key.
    if (!entry.first.IsScalar()) fail("expected plain key names, got a key that is a " +
                                      std::string(entry.first.IsMap() ? "mapping" : "list"));
    const std::string key = entry.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string best;
    // Suggest only close matches: about one edit per three characters.
    std::size_t best_distance = 2 + key.size() / 3;
    std::string list;
    for (const auto& a : allowed) {
      list += (list.empty() ? "" : ", ") + a;
      const std::size_t d = edit_distance(key, a);
      if (d < best_distance) {
        best_distance = d;
        best = a;
      }
    }
    const std::string where_key = *file_ + ":" + std::to_string(entry.first.Mark().line + 1) + ":" +
                                  std::to_string(entry.first.Mark().column + 1);
    throw ConfigError(where_key + ": unknown key '" + key + "' in '" + (path_.empty() ? "(top level)" : path_) +
                      "'" + (best.empty() ? "" : "; did you mean '" + best + "'?") + " Expected one of: " + list);
  }
}

Node Node::child(std::string_view key) const {
  if (!node_.IsMap()) fail("expected a mapping with key '" + std::string(key) + "', got " + scalar_text(node_));
  const std::string child_path = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  YAML::Node c = node_[std::string(key)];
  if (!c.IsDefined() || c.IsNull()) {
    throw ConfigError(where() + ": '" + child_path + "': required key is missing");
  }
  return Node(c, file_, child_path, mark_);
}

std::optional<Node> Node::optional_child(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<Node> Node::elements() const {
  if (!node_.IsSequence()) fail("expected a sequence, got " + scalar_text(node_));
  std::vector<Node> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.push_back(Node(node_[i], file_, path_ + "[" + std::to_string(i) + "]", mark_));
  }
  return out;
}

template <class T>
T Node::as() const {
  if (!node_.IsScalar()) fail(std::string("expected ") + type_name<T>() + ", got " + scalar_text(node_));
  try {
    if constexpr (std::is_same_v<T, double>) {
      const double v = node_.as<double>();
      if (!std::isfinite(v)) fail("expected a finite number, got " + scalar_text(node_));
      return v;
    } else {
      return node_.as<T>();
    }
  } catch (const YAML::BadConversion&) {
    fail(std::string("expected ") + type_name<T>() + ", got " + scalar_text(node_));
  }
}
template double Node::as<double>() const;
template int Node::as<int>() const;
template std::uint64_t Node::as<std::uint64_t>() const;
template bool Node::as<bool>() const;
template std::string Node::as<std::string>() const;

double Node::number(std::string_view key, double min, double max) const {
  const Node c = child(key);
  const double v = c.as<double>();
  if (v < min || v > max) {
    std::ostringstream msg;
    msg << "expected a number in [" << min << ", " << max << "], got " << v;
    c.fail(msg.str());
  }
  return v;
}

double Node::number_or(std::string_view key, double fallback, double min, double max) const {
  return has(key) ? number(key, min, max) : fallback;
}

std::vector<double> Node::numbers(std::string_view key, std::size_t n) const {
  const Node c = child(key);
  if (!c.is_sequence()) c.fail("expected a sequence of numbers, got " + scalar_text(c.yaml()));
  std::vector<double> out;
  for (const Node& e : c.elements()) out.push_back(e.as<double>());
  if (n != 0 && out.size() != n) {
    c.fail("expected " + std::to_string(n) + " numbers, got " + std::to_string(out.size()));
  }
  return out;
}

std::string Node::choice(std::string_view key, std::initializer_list<std::string_view> choices) const {
  return choice(key, std::span<const std::string_view>(choices.begin(), choices.size()));
}

std::string Node::choice_or(std::string_view key, std::string_view fallback,
                            std::span<const std::string_view> choices) const {
  return has(key) ? choice(key, choices) : std::string(fallback);
}

std::string Node::choice(std::string_view key, std::span<const std::string_view> choices) const {
  const Node c = child(key);
  const std::string v = c.as<std::string>();
  std::string list;
  for (auto ch : choices) {
    if (ch == v) return v;
    list += (list.empty() ? "" : ", ") + std::string(ch);
  }
  c.fail("expected one of " + list + ", got '" + v + "'");
}

std::string Node::choice_or(std::string_view key, std::string_view fallback,
                            std::initializer_list<std::string_view> choices) const {
  return has(key) ? choice(key, choices) : std::string(fallback);
}

}  // namespace tf::config
