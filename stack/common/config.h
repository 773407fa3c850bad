// Strict YAML configuration. A config struct lists its fields once, in a Visit method:
//
//   struct GridSpec {
//     int blocks_x = 3;
//     double sidewalk_width_m = 3.0;
//     template <class Archive> void Visit(Archive& a) {
//       a("blocks_x", blocks_x, Range{1, 50});
//       a("sidewalk_width_m", sidewalk_width_m, Range{0.5, 10.0});
//     }
//   };
//
// ConfigReader fills it from YAML: a key left out keeps the in-class default (unless the field is
// read with Required), while an unknown key, a wrong type or an out-of-range value throws
// InputError naming file, line, column and the dotted key. JsonArchive writes the same fields to
// JSON, so every effective configuration can be recorded beside the results it produced.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "stack/common/error.h"

namespace sws {

// Inclusive bounds on a numeric field.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

// Allowed values of a string field.
struct OneOf {
  std::vector<std::string> values;
};

class ConfigReader;

template <class T>
concept Visitable = requires(T& t, ConfigReader& r) { t.Visit(r); };

class ConfigReader {
 public:
  // Parses a YAML file whose top level is a mapping. Throws InputError on a missing or unreadable
  // file, a syntax error (with its line) or a top level that is not a mapping.
  static ConfigReader Open(const std::filesystem::path& file);
  // Parses YAML text; `source` names it in error messages.
  static ConfigReader Parse(std::string_view text, std::string source);

  // Reads a whole struct from this mapping and checks that no key is left over.
  template <Visitable T>
  void ReadInto(T& value) {
    value.Visit(*this);
    Finish();
  }

  // Optional fields: absent keys keep the current value.
  template <class T>
  void operator()(std::string_view key, T& value) {
    if (auto node = Take(key)) Read(*node, Join(key), value, Range{}, nullptr);
  }
  template <class T>
  void operator()(std::string_view key, T& value, const Range& range) {
    if (auto node = Take(key)) Read(*node, Join(key), value, range, nullptr);
  }
  void operator()(std::string_view key, std::string& value, const OneOf& one_of) {
    if (auto node = Take(key)) Read(*node, Join(key), value, Range{}, &one_of);
  }
  void operator()(std::string_view key, std::vector<std::string>& value, const OneOf& one_of) {
    if (auto node = Take(key)) Read(*node, Join(key), value, Range{}, &one_of);
  }

  // Required fields: an absent key is an error naming the mapping that lacks it.
  template <class T>
  void Required(std::string_view key, T& value, const Range& range = Range{}) {
    auto node = Take(key);
    if (!node) FailMissing(key);
    Read(*node, Join(key), value, range, nullptr);
  }

  // Throws InputError for every key of this mapping that no field consumed.
  void Finish() const;

  // "file:line:column" of a node of this file, for messages.
  std::string Where(const YAML::Node& node) const;
  // Throws InputError "file:line:col: key: message" about a value read from this mapping.
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key, const std::string& message) const;

 private:
  ConfigReader(YAML::Node node, std::shared_ptr<const std::string> source, std::string path);
  std::optional<YAML::Node> Take(std::string_view key);
  std::string Join(std::string_view key) const;
  [[noreturn]] void FailMissing(std::string_view key) const;

  void ReadScalar(const YAML::Node& node, const std::string& key, double& value, const Range& r) const;
  void ReadScalar(const YAML::Node& node, const std::string& key, int64_t& value, const Range& r) const;
  void ReadScalar(const YAML::Node& node, const std::string& key, bool& value) const;
  void ReadScalar(const YAML::Node& node, const std::string& key, std::string& value,
                  const OneOf* one_of) const;

  template <class T>
  void Read(const YAML::Node& node, const std::string& key, T& value, const Range& range,
            const OneOf* one_of) {
    if constexpr (std::is_same_v<T, bool>) {
      ReadScalar(node, key, value);
    } else if constexpr (std::is_integral_v<T>) {
      int64_t v = 0;
      Range r = range;
      r.min = std::max(r.min, static_cast<double>(std::numeric_limits<T>::lowest()));
      r.max = std::min(r.max, static_cast<double>(std::numeric_limits<T>::max()));
      ReadScalar(node, key, v, r);
      value = static_cast<T>(v);
    } else if constexpr (std::is_floating_point_v<T>) {
      double v = 0;
      ReadScalar(node, key, v, range);
      value = static_cast<T>(v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      ReadScalar(node, key, value, one_of);
    } else if constexpr (Visitable<T>) {
      if (!node.IsMap()) Fail(node, key, "expected a mapping");
      ConfigReader child(node, source_, key);
      child.ReadInto(value);
    } else {
      ReadVector(node, key, value, range, one_of);
    }
  }

  template <class T>
  void ReadVector(const YAML::Node& node, const std::string& key, std::vector<T>& value,
                  const Range& range, const OneOf* one_of) {
    if (!node.IsSequence()) Fail(node, key, "expected a sequence");
    std::vector<T> out(node.size());
    for (size_t i = 0; i < node.size(); ++i) {
      Read(node[i], key + "[" + std::to_string(i) + "]", out[i], range, one_of);
    }
    value = std::move(out);
  }

  YAML::Node node_;
  std::shared_ptr<const std::string> source_;
  std::string path_;
  std::set<std::string, std::less<>> used_;
};

// Reads a whole config file into a default-constructed T (strictly, as ReadInto).
template <Visitable T>
T LoadConfigFile(const std::filesystem::path& file) {
  ConfigReader reader = ConfigReader::Open(file);
  T value;
  reader.ReadInto(value);
  return value;
}

// For checks across fields after loading: throws InputError "source: key: message" unless ok.
void CheckConfig(bool ok, const std::string& source, const std::string& key, const std::string& message);

// Writes a Visit-able struct as JSON, field for field.
class JsonArchive {
 public:
  template <class T>
  void operator()(std::string_view key, const T& value, const Range& = Range{}) {
    json_[std::string(key)] = ToJson(value);
  }
  void operator()(std::string_view key, const std::string& value, const OneOf&) {
    json_[std::string(key)] = value;
  }
  void operator()(std::string_view key, const std::vector<std::string>& value, const OneOf&) {
    json_[std::string(key)] = ToJson(value);
  }
  template <class T>
  void Required(std::string_view key, const T& value, const Range& = Range{}) {
    json_[std::string(key)] = ToJson(value);
  }
  template <Visitable T>
  static nlohmann::ordered_json ToJson(const T& value) {
    JsonArchive a;
    const_cast<T&>(value).Visit(a);  // Visit only reads through a JsonArchive.
    return a.json_;
  }
  template <class T>
  static nlohmann::ordered_json ToJson(const std::vector<T>& values) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const T& v : values) out.push_back(ToJson(v));
    return out;
  }
  template <class T>
    requires std::is_arithmetic_v<T> || std::is_same_v<T, std::string>
  static nlohmann::ordered_json ToJson(const T& value) {
    return value;
  }

 private:
  nlohmann::ordered_json json_ = nlohmann::ordered_json::object();
};

// A JSON object (a JsonArchive's) as block YAML, readable back by ConfigReader; `comment`, when
// given, opens it as # lines.
std::string ToYaml(const nlohmann::ordered_json& value, const std::string& comment = "");

}  // namespace sws
