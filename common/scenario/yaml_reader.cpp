#include "common/scenario/yaml_reader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/core/error.hpp"

namespace tcf {

std::string input_error_text(const std::string& file, int line, const std::string& key,
                             const std::string& reason) {
  const std::string where = key.empty() ? "" : key + ": ";
  // Text without a file (parse_task_text) has no line worth naming either.
  if (file.empty()) return where + reason;
  return fmt::format("{}:{}: {}{}", file, line, where, reason);
}

int YamlField::line() const { return node.Mark().line >= 0 ? node.Mark().line + 1 : fallback_line; }

void YamlField::fail(const std::string& reason) const {
  throw InputError(input_error_text(file, line(), key, reason));
}

YamlField YamlField::child(const std::string& name) const {
  const std::string path = key.empty() ? name : key + "." + name;
  // A missing key gives an invalid node that throws on use (even on assignment): hand out
  // a null one instead, whose messages name the parent's line.
  if (!node.IsMap() || !node[name].IsDefined()) return {YAML::Node(), file, path, line()};
  return {node[name], file, path};
}

std::string YamlField::key_name(const YAML::Node& key_node) const {
  // A key such as `[-4.95, 3.92]` in `{id: 9,[-4.95, 3.92]}` is a sequence, not a name.
  if (!key_node.IsScalar()) YamlField{key_node, file, key}.fail("expected a key name");
  return key_node.Scalar();
}

YamlField YamlField::element(std::size_t index) const {
  return {node[index], file, fmt::format("{}[{}]", key, index)};
}

bool YamlField::has(const std::string& name) const {
  return node.IsMap() && node[name].IsDefined() && !node[name].IsNull();
}

void YamlField::expect_map(std::initializer_list<const char*> required,
                           std::initializer_list<const char*> allowed) const {
  if (!node.IsMap()) fail("expected a mapping");
  for (const auto& entry : node) {
    const std::string name = key_name(entry.first);
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return name == a; }) ||
        std::any_of(required.begin(), required.end(), [&](const char* a) { return name == a; });
    if (!known) {
      YamlField{entry.first, file, key.empty() ? name : key + "." + name}.fail("unknown key");
    }
  }
  for (const char* name : required) {
    if (!has(name)) {
      throw InputError(
          input_error_text(file, line(), key.empty() ? name : key + "." + name, "missing key"));
    }
  }
}

void YamlField::expect_sequence() const {
  if (!node.IsSequence()) fail("expected a list");
}

double YamlField::as_number() const {
  if (!node.IsScalar()) fail("expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(fmt::format("expected a number, got '{}'", node.Scalar()));
  }
  if (!std::isfinite(value)) fail("must be finite");
  return value;
}

double YamlField::as_non_negative() const {
  const double value = as_number();
  if (value < 0.0) fail(fmt::format("must be >= 0, got {}", value));
  return value;
}

double YamlField::as_number_in(double lo, double hi) const {
  const double value = as_number();
  if (value < lo || value > hi) fail(fmt::format("must be in [{}, {}], got {}", lo, hi, value));
  return value;
}

double YamlField::as_capacity() const {
  if (node.IsScalar()) {
    const std::string text = node.Scalar();
    if (text == "inf" || text == ".inf" || text == "Infinity" || text == "infinity") {
      return std::numeric_limits<double>::infinity();
    }
  }
  return as_non_negative();
}

long long YamlField::as_int64(long long lo) const {
  const double value = as_number();
  // 2^53: every integer below it is exact in a double, so no two inputs read the same.
  if (value != std::floor(value) || std::fabs(value) > 9007199254740992.0) {
    fail("expected an integer");
  }
  if (value < static_cast<double>(lo)) fail(fmt::format("must be >= {}, got {}", lo, value));
  return static_cast<long long>(value);
}

int YamlField::as_int(int lo) const {
  const double value = as_number();
  if (value != std::floor(value) || std::fabs(value) > 1e9) fail("expected an integer");
  if (value < lo) fail(fmt::format("must be >= {}, got {}", lo, value));
  return static_cast<int>(value);
}

bool YamlField::as_bool() const {
  if (!node.IsScalar()) fail("expected true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail(fmt::format("expected true or false, got '{}'", node.Scalar()));
  }
}

std::string YamlField::as_string() const {
  if (!node.IsScalar()) fail("expected a string");
  return node.Scalar();
}

Eigen::Vector3d YamlField::as_point() const {
  if (!node.IsSequence() || (node.size() != 2 && node.size() != 3)) {
    fail("expected [x, y] or [x, y, z]");
  }
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < node.size(); ++i) point[static_cast<int>(i)] = element(i).as_number();
  return point;
}

std::vector<double> YamlField::as_numbers(std::size_t count) const {
  if (!node.IsSequence() || node.size() != count) fail(fmt::format("expected {} numbers", count));
  std::vector<double> values;
  for (std::size_t i = 0; i < count; ++i) values.push_back(element(i).as_number());
  return values;
}

std::vector<int> YamlField::as_int_list() const {
  if (!node.IsSequence()) fail("expected a list of integers");
  std::vector<int> values;
  for (std::size_t i = 0; i < node.size(); ++i) values.push_back(element(i).as_int());
  return values;
}

YAML::Node parse_yaml_text(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp's message for it is "bad file"
    throw InputError(
        input_error_text(file, e.mark.line + 1, "", "nested more than 2000 levels deep"));
  } catch (const YAML::Exception& e) {
    // yaml-cpp quotes the offending byte raw; a terminal shows binary as garbage.
    std::string message;
    for (const char c : e.msg) {
      const auto byte = static_cast<unsigned char>(c);
      message += byte < 0x20 || byte >= 0x7f ? fmt::format("\\x{:02x}", byte) : std::string(1, c);
    }
    throw InputError(input_error_text(file, e.mark.line + 1, "", message));
  }
}

std::string read_text_file(const std::string& path) {
  std::error_code error;
  // Not a regular file (a folder, /dev/zero, a FIFO) would read as empty or never end.
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(fmt::format("{}: cannot read file (no such regular file)", path));
  }
  const auto size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxTextFileBytes) {
    throw InputError(fmt::format("{}: {} bytes, more than the {} a text input may have", path, size,
                                 kMaxTextFileBytes));
  }
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot read file", path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace tcf
