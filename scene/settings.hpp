// Declared settings. Every key a scene may hold is declared once, with its type, unit, default and range, by the
// part that reads it: the scene parser for the layout tables ([mps], [foam], [time], ...), each MPS effect and each
// scheme for its own table (OpenFOAM's <type>Coeffs idea). The parser validates every table against these
// declarations before any work starts; `mpsverify scene-keys` prints them (docs/scene-reference.md).
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "scene/vec2.hpp"

namespace mpsv {

enum class SettingType { Number, Integer, Text, Flag, Point, Polyline, TextList, NumberList };
const char* settingTypeName(SettingType t);

using SettingValue =
    std::variant<double, std::int64_t, std::string, bool, Vec2, std::vector<Vec2>, std::vector<std::string>,
                 std::vector<double>>;

// One key of one table. Built with the named constructors and chained setters:
//   SettingSpec::number("restitution", "a coefficient of restitution").range(0.0, 1.0).byDefault(0.2)
struct SettingSpec {
  std::string key;
  SettingType type = SettingType::Number;
  std::string meaning;  // what the value is; messages say "expected <meaning>"
  std::string unit;     // SI unit, "l0" for multiples of the particle spacing, empty when dimensionless
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  std::vector<std::string> choices;      // allowed values of a Text key (empty: any)
  std::optional<SettingValue> fallback;  // the default; none and !optional: the key is required
  bool optional = false;                 // may be absent (with no value, or a default derived by the reader)
  std::string default_note;              // a default in words, where it is derived from other keys
  std::size_t min_points = 0;            // Polyline: the fewest points

  static SettingSpec number(std::string key, std::string meaning, std::string unit = "");
  static SettingSpec integer(std::string key, std::string meaning);
  static SettingSpec text(std::string key, std::string meaning);
  static SettingSpec flag(std::string key, std::string meaning);
  static SettingSpec point(std::string key, std::string meaning, std::string unit = "m");
  static SettingSpec polyline(std::string key, std::string meaning, std::size_t min_points);
  static SettingSpec textList(std::string key, std::string meaning);
  // A list of numbers, each within the spec's range.
  static SettingSpec numberList(std::string key, std::string meaning, std::string unit = "");

  SettingSpec& range(double lo_, double hi_);
  SettingSpec& above(double lo_);  // lo < value (open below)
  SettingSpec& below(double hi_);  // value < hi (open above)
  SettingSpec& oneOf(std::vector<std::string> values);
  SettingSpec& byDefault(SettingValue value);
  SettingSpec& optionalKey(std::string note = "");

  bool inRange(double v) const;
  std::string rangeText() const;    // "(0, 0.3]", "" when unbounded
  std::string defaultText() const;  // "0.2", the note, "required" or "none"
};

// The values of one table, after validation: every declared key with a value or a default.
class SettingValues {
 public:
  SettingValues() = default;
  SettingValues(std::string table, std::vector<SettingSpec> specs)
      : table_(std::move(table)), specs_(std::move(specs)) {}
  // Only the declared defaults (a part created without a scene table).
  static SettingValues defaults(std::string table, const std::vector<SettingSpec>& specs);

  void set(const std::string& key, SettingValue v) { values_[key] = std::move(v); }
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  // Typed reads of a declared key; a key that was never declared is a programming error (std::logic_error).
  double number(const std::string& key) const;  // Number, or Integer widened
  std::int64_t integer(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  bool flag(const std::string& key) const;
  Vec2 point(const std::string& key) const;
  const std::vector<Vec2>& polyline(const std::string& key) const;
  const std::vector<std::string>& textList(const std::string& key) const;
  const std::vector<double>& numberList(const std::string& key) const;

  const std::string& table() const { return table_; }
  const std::vector<SettingSpec>& specs() const { return specs_; }
  // "key = value unit" for each key with a value, in declaration order (for `explain` and run.json).
  std::vector<std::pair<std::string, std::string>> listing() const;

 private:
  const SettingValue& at(const std::string& key) const;
  std::string table_;
  std::vector<SettingSpec> specs_;
  std::map<std::string, SettingValue> values_;
};

// A table of settings and who reads it: a layout table of the parser, an effect or a scheme.
struct TableDeclaration {
  std::string table;    // dotted path: "mps", "mps.collision", "mps.pressure_source.pnd"
  std::string reader;   // "scene parser", "effect collision", "pressure_source scheme pnd"
  std::string summary;  // one line
  std::vector<SettingSpec> settings;
  bool repeated = false;  // an array of tables ([[walls]])
};

// A kind of interchangeable scheme: [mps.<kind>] scheme = "<name>", coefficients in [mps.<kind>.<name>].
struct SchemeKindDeclaration {
  std::string table;     // "mps.pressure_source"
  std::string what;      // "source term", for messages
  std::string fallback;  // the scheme used when the scene names none
};

// Declarations of the parts that own settings: MPS effects and schemes register here at static initialisation
// (mps/effect.hpp, mps/scheme_registry.hpp), so the parser can validate their tables without knowing them.
class PartRegistry {
 public:
  static PartRegistry& instance();
  void addEffect(const std::string& name, const std::string& summary, std::vector<SettingSpec> settings);
  void addSchemeKind(const SchemeKindDeclaration& kind);
  void addScheme(const std::string& kind_table, const std::string& name, const std::string& summary,
                 std::vector<SettingSpec> settings);

  // "mps." + name for an effect, kind_table + "." + name for a scheme.
  static std::string effectTable(const std::string& name) { return "mps." + name; }
  static std::string schemeTable(const std::string& kind_table, const std::string& name) {
    return kind_table + "." + name;
  }

  bool hasEffect(const std::string& name) const { return effects_.count(name) > 0; }
  std::vector<std::string> effectNames() const;
  const TableDeclaration& effect(const std::string& name) const { return effects_.at(name); }
  const std::map<std::string, SchemeKindDeclaration>& kinds() const { return kinds_; }
  std::vector<std::string> schemeNames(const std::string& kind_table) const;
  const TableDeclaration* scheme(const std::string& kind_table, const std::string& name) const;
  // Every effect's and scheme's table, sorted by table path (for the key reference).
  std::vector<TableDeclaration> allTables() const;

 private:
  std::map<std::string, TableDeclaration> effects_;                         // by effect name
  std::map<std::string, SchemeKindDeclaration> kinds_;                      // by kind table
  std::map<std::string, std::map<std::string, TableDeclaration>> schemes_;  // kind table -> name -> table
};

}  // namespace mpsv
