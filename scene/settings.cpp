#include "scene/settings.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <stdexcept>

namespace mpsv {

const char* settingTypeName(SettingType t) {
  switch (t) {
    case SettingType::Number:
      return "number";
    case SettingType::Integer:
      return "integer";
    case SettingType::Text:
      return "string";
    case SettingType::Flag:
      return "boolean";
    case SettingType::Point:
      return "[x, y]";
    case SettingType::Polyline:
      return "[[x, y], ...]";
    case SettingType::TextList:
      return "[string, ...]";
    case SettingType::NumberList:
      return "[number, ...]";
  }
  return "?";
}

namespace {
SettingSpec make(std::string key, SettingType type, std::string meaning, std::string unit) {
  SettingSpec s;
  s.key = std::move(key);
  s.type = type;
  s.meaning = std::move(meaning);
  s.unit = std::move(unit);
  return s;
}

std::string formatNumber(double v) { return fmt::format("{:g}", v); }

std::string valueText(const SettingValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>) return formatNumber(x);
        if constexpr (std::is_same_v<T, std::int64_t>) return std::to_string(x);
        if constexpr (std::is_same_v<T, std::string>) return "\"" + x + "\"";
        if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        if constexpr (std::is_same_v<T, Vec2>) return fmt::format("[{:g}, {:g}]", x.x, x.y);
        if constexpr (std::is_same_v<T, std::vector<Vec2>>) {
          std::vector<std::string> parts;
          for (const Vec2& p : x) parts.push_back(fmt::format("[{:g}, {:g}]", p.x, p.y));
          return fmt::format("[{}]", fmt::join(parts, ", "));
        }
        if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          std::vector<std::string> parts;
          for (const auto& s : x) parts.push_back("\"" + s + "\"");
          return fmt::format("[{}]", fmt::join(parts, ", "));
        }
        if constexpr (std::is_same_v<T, std::vector<double>>) {
          std::vector<std::string> parts;
          for (double d : x) parts.push_back(formatNumber(d));
          return fmt::format("[{}]", fmt::join(parts, ", "));
        }
      },
      v);
}
}  // namespace

SettingSpec SettingSpec::number(std::string key, std::string meaning, std::string unit) {
  return make(std::move(key), SettingType::Number, std::move(meaning), std::move(unit));
}
SettingSpec SettingSpec::integer(std::string key, std::string meaning) {
  return make(std::move(key), SettingType::Integer, std::move(meaning), "");
}
SettingSpec SettingSpec::text(std::string key, std::string meaning) {
  return make(std::move(key), SettingType::Text, std::move(meaning), "");
}
SettingSpec SettingSpec::flag(std::string key, std::string meaning) {
  return make(std::move(key), SettingType::Flag, std::move(meaning), "");
}
SettingSpec SettingSpec::point(std::string key, std::string meaning, std::string unit) {
  return make(std::move(key), SettingType::Point, std::move(meaning), std::move(unit));
}
SettingSpec SettingSpec::polyline(std::string key, std::string meaning, std::size_t min_points) {
  SettingSpec s = make(std::move(key), SettingType::Polyline, std::move(meaning), "m");
  s.min_points = min_points;
  return s;
}
SettingSpec SettingSpec::textList(std::string key, std::string meaning) {
  return make(std::move(key), SettingType::TextList, std::move(meaning), "");
}
SettingSpec SettingSpec::numberList(std::string key, std::string meaning, std::string unit) {
  return make(std::move(key), SettingType::NumberList, std::move(meaning), std::move(unit));
}

SettingSpec& SettingSpec::range(double lo_, double hi_) {
  lo = lo_;
  hi = hi_;
  return *this;
}
SettingSpec& SettingSpec::above(double lo_) {
  lo = lo_;
  lo_open = true;
  return *this;
}
SettingSpec& SettingSpec::below(double hi_) {
  hi = hi_;
  hi_open = true;
  return *this;
}
SettingSpec& SettingSpec::oneOf(std::vector<std::string> values) {
  choices = std::move(values);
  return *this;
}
SettingSpec& SettingSpec::byDefault(SettingValue value) {
  fallback = std::move(value);
  return *this;
}
SettingSpec& SettingSpec::optionalKey(std::string note) {
  optional = true;
  default_note = std::move(note);
  return *this;
}

bool SettingSpec::inRange(double v) const {
  if (!std::isfinite(v)) return false;
  if (v < lo || (lo_open && v == lo)) return false;
  if (v > hi || (hi_open && v == hi)) return false;
  return true;
}

std::string SettingSpec::rangeText() const {
  if (!choices.empty()) return fmt::format("{}", fmt::join(choices, ", "));
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (!has_lo && !has_hi) return "";
  if (has_lo && !has_hi) return fmt::format("{} {}", lo_open ? ">" : ">=", formatNumber(lo));
  if (!has_lo) return fmt::format("{} {}", hi_open ? "<" : "<=", formatNumber(hi));
  return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", formatNumber(lo), formatNumber(hi), hi_open ? ")" : "]");
}

std::string SettingSpec::defaultText() const {
  if (fallback) return valueText(*fallback);
  if (!default_note.empty()) return default_note;
  return optional ? "none" : "required";
}

SettingValues SettingValues::defaults(std::string table, const std::vector<SettingSpec>& specs) {
  SettingValues v(std::move(table), specs);
  for (const SettingSpec& s : specs)
    if (s.fallback) v.set(s.key, *s.fallback);
  return v;
}

const SettingValue& SettingValues::at(const std::string& key) const {
  auto it = values_.find(key);
  if (it != values_.end()) return it->second;
  for (const SettingSpec& s : specs_)
    if (s.key == key) throw std::logic_error(fmt::format("setting '{}.{}' has no value", table_, key));
  throw std::logic_error(fmt::format("setting '{}.{}' is not declared", table_, key));
}

double SettingValues::number(const std::string& key) const {
  const SettingValue& v = at(key);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return std::get<double>(v);
}
std::int64_t SettingValues::integer(const std::string& key) const { return std::get<std::int64_t>(at(key)); }
const std::string& SettingValues::text(const std::string& key) const { return std::get<std::string>(at(key)); }
bool SettingValues::flag(const std::string& key) const { return std::get<bool>(at(key)); }
Vec2 SettingValues::point(const std::string& key) const { return std::get<Vec2>(at(key)); }
const std::vector<Vec2>& SettingValues::polyline(const std::string& key) const {
  return std::get<std::vector<Vec2>>(at(key));
}
const std::vector<std::string>& SettingValues::textList(const std::string& key) const {
  return std::get<std::vector<std::string>>(at(key));
}
const std::vector<double>& SettingValues::numberList(const std::string& key) const {
  return std::get<std::vector<double>>(at(key));
}

std::vector<std::pair<std::string, std::string>> SettingValues::listing() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const SettingSpec& s : specs_) {
    auto it = values_.find(s.key);
    if (it == values_.end()) continue;
    out.emplace_back(s.key, s.unit.empty() ? valueText(it->second) : valueText(it->second) + " " + s.unit);
  }
  return out;
}

PartRegistry& PartRegistry::instance() {
  static PartRegistry registry;
  return registry;
}

void PartRegistry::addEffect(const std::string& name, const std::string& summary, std::vector<SettingSpec> settings) {
  TableDeclaration t{effectTable(name), "effect " + name, summary, std::move(settings)};
  if (!effects_.emplace(name, std::move(t)).second) throw std::logic_error("effect declared twice: " + name);
}

void PartRegistry::addSchemeKind(const SchemeKindDeclaration& kind) {
  auto [it, inserted] = kinds_.emplace(kind.table, kind);
  if (!inserted && (it->second.fallback != kind.fallback || it->second.what != kind.what))
    throw std::logic_error("scheme kind declared twice with different settings: " + kind.table);
}

void PartRegistry::addScheme(const std::string& kind_table, const std::string& name, const std::string& summary,
                             std::vector<SettingSpec> settings) {
  if (!kinds_.count(kind_table)) throw std::logic_error("scheme of an undeclared kind: " + kind_table);
  if (name == "scheme") throw std::logic_error("a scheme may not be called 'scheme': " + kind_table);
  const std::string kind_name = kind_table.substr(kind_table.rfind('.') + 1);
  TableDeclaration t{schemeTable(kind_table, name), kind_name + " scheme " + name, summary, std::move(settings)};
  if (!schemes_[kind_table].emplace(name, std::move(t)).second)
    throw std::logic_error(fmt::format("{} scheme declared twice: {}", kind_table, name));
}

std::vector<std::string> PartRegistry::effectNames() const {
  std::vector<std::string> out;
  for (const auto& [name, t] : effects_) out.push_back(name);
  return out;
}

std::vector<std::string> PartRegistry::schemeNames(const std::string& kind_table) const {
  std::vector<std::string> out;
  auto it = schemes_.find(kind_table);
  if (it != schemes_.end())
    for (const auto& [name, t] : it->second) out.push_back(name);
  return out;
}

const TableDeclaration* PartRegistry::scheme(const std::string& kind_table, const std::string& name) const {
  auto it = schemes_.find(kind_table);
  if (it == schemes_.end()) return nullptr;
  auto jt = it->second.find(name);
  return jt == it->second.end() ? nullptr : &jt->second;
}

std::vector<TableDeclaration> PartRegistry::allTables() const {
  std::map<std::string, TableDeclaration> sorted;
  for (const auto& [name, t] : effects_) sorted.emplace(t.table, t);
  for (const auto& [kind, names] : schemes_)
    for (const auto& [name, t] : names) sorted.emplace(t.table, t);
  std::vector<TableDeclaration> out;
  for (auto& [table, t] : sorted) out.push_back(std::move(t));
  return out;
}

}  // namespace mpsv
