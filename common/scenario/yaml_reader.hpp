#pragma once
// Strict YAML field reading with "file:line: key: reason" errors (tcf::InputError).
// Used by every config reader so messages look the same everywhere.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace tcf {

/// A YAML node with the file it came from and its key path (e.g. "tasks[3]").
struct YamlField {
  YAML::Node node;
  std::string file;
  std::string key;
  int fallback_line = 0;  ///< line() of a node without a mark (a key that is missing)

  /// 1-based line of the node (0 if unknown).
  int line() const;
  /// Throws InputError "file:line: key: reason".
  [[noreturn]] void fail(const std::string& reason) const;
  /// Child of a map; the key path grows by ".name".
  YamlField child(const std::string& name) const;
  /// Element of a sequence; the key path grows by "[index]".
  YamlField element(std::size_t index) const;
  bool has(const std::string& name) const;
  /// The name of a map key of this node; fails unless it is a scalar.
  std::string key_name(const YAML::Node& key_node) const;

  /// Requires a map holding only `allowed` keys and every `required` one.
  void expect_map(std::initializer_list<const char*> required,
                  std::initializer_list<const char*> allowed) const;
  void expect_sequence() const;

  double as_number() const;                         ///< finite number
  double as_non_negative() const;                   ///< finite, >= 0
  double as_number_in(double lo, double hi) const;  ///< finite, in [lo, hi]
  double as_capacity() const;                       ///< >= 0 or inf/.inf/Infinity
  int as_int(int lo = 0) const;                     ///< integer >= lo, |value| <= 1e9
  long long as_int64(long long lo = 0) const;       ///< integer >= lo, |value| <= 2^53
  bool as_bool() const;
  std::string as_string() const;
  Eigen::Vector3d as_point() const;  ///< [x, y] or [x, y, z]
  std::vector<double> as_numbers(std::size_t count) const;
  std::vector<int> as_int_list() const;
};

/// "file:line: key: reason"; without a file just "key: reason" (text not read from a file).
std::string input_error_text(const std::string& file, int line, const std::string& key,
                             const std::string& reason);

/// Parses YAML text; syntax errors become "file:line: reason".
YAML::Node parse_yaml_text(const std::string& text, const std::string& file);

/// Larger text inputs are refused rather than read (the largest shipped one is ~20 kB).
inline constexpr std::uintmax_t kMaxTextFileBytes = 64u << 20;

/// Reads a whole regular file of at most kMaxTextFileBytes; throws InputError
/// "file: cannot read ..." if it can't.
std::string read_text_file(const std::string& path);

}  // namespace tcf
