#pragma once
// Checked access to YAML configuration. Every error names the file, line and column,
// the key path, and what was expected, e.g.
//   configs/scenarios/x.yaml:12:5: 'disturbance.wind.speed_mps': expected a number in
//   [0, 60], got 'fast'
// Mappings declare the keys they accept, so a typo is an error with a suggestion; a key
// given twice in one mapping is an error naming both lines.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tf::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Node {
 public:
  /// Parses a file; syntax errors, duplicated keys and unreadable files throw ConfigError
  /// naming it.
  static Node load_file(const std::string& path);
  /// Parses text (tests, embedded defaults); `name` stands in for the file name.
  static Node load_string(const std::string& text, const std::string& name);

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool has(std::string_view key) const;

  /// Throws unless every key of this mapping is in `allowed` (and it is a mapping).
  void expect_keys(std::initializer_list<std::string_view> allowed) const;
  void expect_keys(const std::vector<std::string>& allowed) const;

  Node child(std::string_view key) const;             ///< required
  std::optional<Node> optional_child(std::string_view key) const;
  std::vector<Node> elements() const;                 ///< a sequence's items

  /// Scalars of the required type; `key` must exist.
  template <class T>
  T get(std::string_view key) const { return child(key).as<T>(); }
  /// Scalars with a default when the key is absent.
  template <class T>
  T get_or(std::string_view key, T fallback) const {
    return has(key) ? child(key).as<T>() : fallback;
  }
  /// A number within [min, max].
  double number(std::string_view key, double min, double max) const;
  double number_or(std::string_view key, double fallback, double min, double max) const;
  /// A sequence of exactly n numbers (n == 0: any length).
  std::vector<double> numbers(std::string_view key, std::size_t n = 0) const;
  /// A string from a fixed set of choices.
  std::string choice(std::string_view key, std::initializer_list<std::string_view> choices) const;
  std::string choice_or(std::string_view key, std::string_view fallback,
                        std::initializer_list<std::string_view> choices) const;
  /// The same with the choices declared once elsewhere (e.g. sim::kControllerNames).
  std::string choice(std::string_view key, std::span<const std::string_view> choices) const;
  std::string choice_or(std::string_view key, std::string_view fallback,
                        std::span<const std::string_view> choices) const;

  /// This node converted to T (double, int, std::uint64_t, bool, std::string).
  template <class T>
  T as() const;

  /// "file:line:col" of this node.
  std::string where() const;
  /// Dotted key path of this node, e.g. "disturbance.sources[1].speed_mps".
  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  /// Throws ConfigError "<where>: '<path>': <message>".
  [[noreturn]] void fail(std::string_view message) const;
  /// fail(), but at the key the message starts with when this mapping has it: a
  /// validate() names its field ("rotor.max_speed_radps: expected ...", "inertia_kgm2
  /// (asymmetry ...)"), and the error should point at that key's line, not at the section.
  [[noreturn]] void fail_at_named_key(std::string_view message) const;

  const YAML::Node& yaml() const { return node_; }

 private:
  Node(YAML::Node node, std::shared_ptr<const std::string> file, std::string path, YAML::Mark parent_mark);
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  YAML::Mark mark_;
};

}  // namespace tf::config
