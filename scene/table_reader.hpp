// Reads one TOML table of a scene against declared keys, remembering which keys were consumed so that unknown
// keys can be rejected with the file, line and key. Internal to the scene parser.
#pragma once

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "scene/settings.hpp"

namespace mpsv::detail {

inline std::string where(const std::filesystem::path& file, const toml::node* node) {
  if (node != nullptr) {
    const auto& src = node->source();
    if (src.path && !src.path->empty() && src.path->rfind("--set", 0) == 0)
      return fmt::format("{} ({})", file.string(), *src.path);
    if (src.begin.line > 0) return fmt::format("{}:{}", file.string(), src.begin.line);
  }
  return file.string();
}

inline std::string describe(const toml::node& node) {
  std::ostringstream out;
  switch (node.type()) {
    case toml::node_type::string:
      out << '"' << *node.value<std::string>() << '"';
      break;
    case toml::node_type::table:
      out << "a table";
      break;
    case toml::node_type::array:
      out << "an array";
      break;
    default:
      node.visit([&](auto&& v) { out << v; });
  }
  return out.str();
}

// Reads one TOML table, remembering which keys were consumed so that unknown keys can be rejected.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, const std::filesystem::path& file)
      : table_(table), path_(std::move(path)), file_(file) {}

  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  [[noreturn]] void fail(const std::string& k, const std::string& expected, const toml::node* node) const {
    if (node == nullptr)
      throw SceneError(fmt::format("{}: missing key '{}': expected {}", where(file_, &table_), key(k), expected));
    throw SceneError(
        fmt::format("{}: key '{}': expected {}, got {}", where(file_, node), key(k), expected, describe(*node)));
  }

  const toml::node* find(const std::string& k) {
    used_.insert(k);
    return table_.get(k);
  }
  bool has(const std::string& k) const { return table_.contains(k); }

  std::string text(const std::string& k, const std::string& expected, std::optional<std::string> fallback = {}) {
    const toml::node* node = find(k);
    if (node == nullptr) {
      if (fallback) return *fallback;
      fail(k, expected, nullptr);
    }
    if (!node->is_string()) fail(k, expected, node);
    return node->as_string()->get();
  }

  Vec2 point(const toml::node* node, const std::string& k, const std::string& expected) const {
    const auto* arr = node ? node->as_array() : nullptr;
    if (arr == nullptr || arr->size() != 2) fail(k, expected, node);
    double xy[2];
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& e = (*arr)[i];
      if (e.is_floating_point())
        xy[i] = e.as_floating_point()->get();
      else if (e.is_integer())
        xy[i] = static_cast<double>(e.as_integer()->get());
      else
        fail(k, expected, node);
      if (!std::isfinite(xy[i])) fail(k, expected, node);
    }
    return {xy[0], xy[1]};
  }

  TableReader table(const std::string& k, bool required = true) {
    const toml::node* node = find(k);
    if (node == nullptr && !required) return TableReader(empty_, key(k), file_);
    if (node == nullptr || !node->is_table()) fail(k, "a table", node);
    return TableReader(*node->as_table(), key(k), file_);
  }

  // Array of tables ([[k]]); each element is handed to a reader.
  std::vector<TableReader> tables(const std::string& k) {
    std::vector<TableReader> out;
    const toml::node* node = find(k);
    if (node == nullptr) return out;
    const auto* arr = node->as_array();
    if (arr == nullptr) fail(k, "an array of tables ([[" + key(k) + "]])", node);
    std::size_t i = 0;
    for (const auto& e : *arr) {
      if (!e.is_table()) fail(k, "an array of tables ([[" + key(k) + "]])", node);
      out.emplace_back(*e.as_table(), fmt::format("{}[{}]", key(k), i++), file_);
    }
    return out;
  }

  // What a message says the key expects: its meaning, its range and unit.
  static std::string expected(const SettingSpec& spec) {
    std::string out = spec.meaning;
    const std::string range = spec.rangeText();
    if (!spec.choices.empty())
      out += " (one of: " + range + ")";
    else if (!range.empty())
      out += std::string(spec.type == SettingType::NumberList ? ", each" : "") +
             ((std::isfinite(spec.lo) && std::isfinite(spec.hi)) ? " in " + range : " " + range);
    if (!spec.unit.empty() && (spec.type == SettingType::Number || spec.type == SettingType::NumberList))
      out += " " + spec.unit;
    return out;
  }

  // Reads every declared key of the table (defaults where absent) and validates type and range; the caller
  // checks the relations between keys and calls finish().
  SettingValues read(const TableDeclaration& decl) {
    SettingValues values(decl.table, decl.settings);
    for (const SettingSpec& spec : decl.settings) {
      const toml::node* node = find(spec.key);
      if (node == nullptr) {
        if (spec.fallback)
          values.set(spec.key, *spec.fallback);
        else if (!spec.optional)
          fail(spec.key, expected(spec), nullptr);
        continue;
      }
      values.set(spec.key, value(spec, node));
    }
    return values;
  }

  // The keys of the table that hold tables (sub-tables), in file order.
  std::vector<std::string> subTables() const {
    std::vector<std::string> out;
    for (const auto& [k, node] : table_)
      if (node.is_table()) out.emplace_back(k.str());
    return out;
  }

  // Every key of the table must have been read.
  void finish() const {
    for (const auto& [k, node] : table_) {
      const std::string name(k.str());
      if (!used_.count(name)) throw SceneError(fmt::format("{}: unknown key '{}'", where(file_, &node), key(name)));
    }
  }

  const std::filesystem::path& file() const { return file_; }
  const toml::table& raw() const { return table_; }

 private:
  SettingValue value(const SettingSpec& spec, const toml::node* node) const {
    const std::string exp = expected(spec);
    switch (spec.type) {
      case SettingType::Number: {
        std::optional<double> v;
        if (node->is_floating_point()) v = node->as_floating_point()->get();
        if (node->is_integer()) v = static_cast<double>(node->as_integer()->get());
        if (!v || !spec.inRange(*v)) fail(spec.key, exp, node);
        return *v;
      }
      case SettingType::Integer: {
        if (!node->is_integer()) fail(spec.key, exp, node);
        const auto v = node->as_integer()->get();
        if (!spec.inRange(static_cast<double>(v))) fail(spec.key, exp, node);
        return static_cast<std::int64_t>(v);
      }
      case SettingType::Text: {
        if (!node->is_string()) fail(spec.key, exp, node);
        std::string v = node->as_string()->get();
        if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), v) == spec.choices.end())
          fail(spec.key, exp, node);
        return v;
      }
      case SettingType::Flag:
        if (!node->is_boolean()) fail(spec.key, exp, node);
        return node->as_boolean()->get();
      case SettingType::Point:
        return point(node, spec.key, exp);
      case SettingType::Polyline: {
        const auto* arr = node->as_array();
        if (arr == nullptr || arr->size() < spec.min_points) fail(spec.key, exp, node);
        std::vector<Vec2> out;
        for (const auto& e : *arr) out.push_back(point(&e, spec.key, exp));
        return out;
      }
      case SettingType::TextList: {
        const auto* arr = node->as_array();
        if (arr == nullptr) fail(spec.key, exp, node);
        std::vector<std::string> out;
        for (const auto& e : *arr) {
          if (!e.is_string()) fail(spec.key, exp, node);
          out.push_back(e.as_string()->get());
        }
        return out;
      }
      case SettingType::NumberList: {
        const auto* arr = node->as_array();
        if (arr == nullptr) fail(spec.key, exp, node);
        std::vector<double> out;
        for (const auto& e : *arr) {
          std::optional<double> v;
          if (e.is_floating_point()) v = e.as_floating_point()->get();
          if (e.is_integer()) v = static_cast<double>(e.as_integer()->get());
          if (!v || !spec.inRange(*v)) fail(spec.key, exp, node);
          out.push_back(*v);
        }
        return out;
      }
    }
    fail(spec.key, exp, node);
  }

  inline static const toml::table empty_{};
  const toml::table& table_;
  std::string path_;
  const std::filesystem::path& file_;
  std::set<std::string> used_;
};

}  // namespace mpsv::detail
