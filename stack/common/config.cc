#include "stack/common/config.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace sws {

ConfigReader::ConfigReader(YAML::Node node, std::shared_ptr<const std::string> source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}

ConfigReader ConfigReader::Open(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw InputError(fmt::format("{}: cannot read file ({})", file.string(),
                                 std::filesystem::exists(file) ? "permission denied" : "no such file"));
  }
  std::stringstream text;
  text << in.rdbuf();
  return Parse(text.str(), file.string());
}

namespace {

void Emit(YAML::Emitter& out, const nlohmann::ordered_json& j) {
  if (j.is_object()) {
    out << YAML::BeginMap;
    for (const auto& [key, value] : j.items()) {
      out << YAML::Key << key << YAML::Value;
      Emit(out, value);
    }
    out << YAML::EndMap;
  } else if (j.is_array()) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& v : j) Emit(out, v);
    out << YAML::EndSeq;
  } else if (j.is_boolean()) {
    out << j.get<bool>();
  } else if (j.is_number_integer()) {
    out << j.get<int64_t>();
  } else if (j.is_number()) {
    out << fmt::format("{}", j.get<double>());  // shortest form that reads back exactly
  } else if (j.is_string()) {
    out << YAML::DoubleQuoted << j.get<std::string>();
  } else {
    out << YAML::Null;
  }
}

}  // namespace

std::string ToYaml(const nlohmann::ordered_json& value, const std::string& comment) {
  YAML::Emitter out;
  Emit(out, value);
  std::string text;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) text += "# " + line + "\n";
  return text + out.c_str() + "\n";
}

ConfigReader ConfigReader::Parse(std::string_view text, std::string source) {
  auto name = std::make_shared<const std::string>(std::move(source));
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: {}", *name, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  if (!root.IsMap()) throw InputError(fmt::format("{}: expected a YAML mapping at the top level", *name));
  return ConfigReader(root, name, "");
}

std::string ConfigReader::Where(const YAML::Node& node) const {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return *source_;
  return fmt::format("{}:{}:{}", *source_, m.line + 1, m.column + 1);
}

void ConfigReader::Fail(const YAML::Node& node, const std::string& key, const std::string& message) const {
  throw InputError(fmt::format("{}: {}: {}", Where(node), key, message));
}

void ConfigReader::FailMissing(std::string_view key) const {
  throw InputError(fmt::format("{}: missing required key '{}'", Where(node_), Join(key)));
}

std::string ConfigReader::Join(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::optional<YAML::Node> ConfigReader::Take(std::string_view key) {
  SWS_CHECK(!used_.contains(key), "config field read twice: " + std::string(key));
  used_.emplace(key);
  YAML::Node child = node_[std::string(key)];
  if (!child || child.IsNull()) return std::nullopt;
  return child;
}

void ConfigReader::Finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (used_.contains(key)) continue;
    std::string known;
    for (const std::string& k : used_) known += (known.empty() ? "" : ", ") + k;
    throw InputError(fmt::format("{}: unknown key '{}' (known keys here: {})", Where(kv.first), Join(key), known));
  }
}

void ConfigReader::ReadScalar(const YAML::Node& node, const std::string& key, double& value,
                              const Range& r) const {
  if (!node.IsScalar()) Fail(node, key, "expected a number");
  double v;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(node, key, fmt::format("expected a number, got '{}'", node.Scalar()));
  }
  if (!std::isfinite(v)) Fail(node, key, "expected a finite number");
  if (v < r.min || v > r.max) Fail(node, key, fmt::format("{} is out of range [{}, {}]", node.Scalar(), r.min, r.max));
  value = v;
}

void ConfigReader::ReadScalar(const YAML::Node& node, const std::string& key, int64_t& value,
                              const Range& r) const {
  if (!node.IsScalar()) Fail(node, key, "expected an integer");
  int64_t v;
  try {
    v = node.as<int64_t>();
  } catch (const YAML::Exception&) {
    Fail(node, key, fmt::format("expected an integer, got '{}'", node.Scalar()));
  }
  if (static_cast<double>(v) < r.min || static_cast<double>(v) > r.max) {
    Fail(node, key, fmt::format("{} is out of range [{}, {}]", v, r.min, r.max));
  }
  value = v;
}

void ConfigReader::ReadScalar(const YAML::Node& node, const std::string& key, bool& value) const {
  if (!node.IsScalar()) Fail(node, key, "expected true or false");
  try {
    value = node.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(node, key, fmt::format("expected true or false, got '{}'", node.Scalar()));
  }
}

void ConfigReader::ReadScalar(const YAML::Node& node, const std::string& key, std::string& value,
                              const OneOf* one_of) const {
  if (!node.IsScalar()) Fail(node, key, "expected a string");
  const std::string v = node.Scalar();
  if (one_of) {
    bool ok = false;
    std::string allowed;
    for (const std::string& a : one_of->values) {
      ok = ok || a == v;
      allowed += (allowed.empty() ? "" : ", ") + a;
    }
    if (!ok) Fail(node, key, fmt::format("'{}' is not one of: {}", v, allowed));
  }
  value = v;
}

void CheckConfig(bool ok, const std::string& source, const std::string& key, const std::string& message) {
  if (!ok) throw InputError(fmt::format("{}: {}: {}", source, key, message));
}

}  // namespace sws
