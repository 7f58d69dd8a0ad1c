#include "scene/scene.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "scene/table_reader.hpp"

namespace mpsv {
namespace {

using detail::TableReader;
using detail::where;

// Applies "a.b.c = value" onto the parsed document, creating tables on the way.
void applyOverride(toml::table& doc, const Override& o, const std::filesystem::path& file) {
  toml::table parsed;
  const std::string setting = fmt::format("--set {}={}", o.path, o.value);
  const std::string source = fmt::format("{} ({})", file.string(), setting);
  try {
    parsed = toml::parse("v = " + o.value, setting);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
  }
  // A bare word (or anything else that is not one TOML value) is a string.
  if (parsed.size() != 1 || !parsed.contains("v")) parsed = toml::table{{"v", o.value}};
  std::vector<std::string> parts;
  std::stringstream ss(o.path);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw SceneError(fmt::format("{}: empty component in key '{}'", source, o.path));
    parts.push_back(part);
  }
  if (parts.empty()) throw SceneError(fmt::format("{}: empty key", source));
  toml::table* t = &doc;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* next = t->get(parts[i]);
    if (next == nullptr) {
      t->insert(parts[i], toml::table{});
      next = t->get(parts[i]);
    }
    if (!next->is_table())
      throw SceneError(fmt::format("{}: key '{}' is not a table, cannot set '{}'", source, parts[i], o.path));
    t = next->as_table();
  }
  toml::node* value = parsed.get("v");
  t->insert_or_assign(parts.back(), std::move(*value));
}

const TableDeclaration& layout(const std::string& table) {
  for (const TableDeclaration& t : layoutTables())
    if (t.table == table) return t;
  throw std::logic_error("no layout table " + table);
}

Box readBox(TableReader& r, const std::string& table) {
  const SettingValues v = r.read(layout(table));
  Box b{v.point("min"), v.point("max")};
  if (b.max.x <= b.min.x || b.max.y <= b.min.y)
    r.fail("max", fmt::format("a corner above and right of min = [{}, {}]", b.min.x, b.min.y), r.find("max"));
  r.finish();
  return b;
}

Material readMaterial(TableReader r, const std::string& table) {
  const SettingValues v = r.read(layout(table));
  r.finish();
  Material m;
  m.density = v.number("density");
  if (v.has("viscosity")) m.viscosity = v.number("viscosity");
  if (v.has("grain_diameter")) m.grain_diameter = v.number("grain_diameter");
  return m;
}

// True when the segment a-b passes through the open interior of the box (touching its edges is fine: a column
// stands against the walls it touches).
bool segmentEntersBox(Vec2 a, Vec2 b, const Box& box) {
  // Liang-Barsky clipping against the box shrunk by a relative tolerance.
  const double tol =
      1e-9 * std::max({1.0, std::abs(box.min.x), std::abs(box.max.x), std::abs(box.min.y), std::abs(box.max.y)});
  const double lo_x = box.min.x + tol, hi_x = box.max.x - tol, lo_y = box.min.y + tol, hi_y = box.max.y - tol;
  if (lo_x >= hi_x || lo_y >= hi_y) return false;
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - lo_x, hi_x - a.x, a.y - lo_y, hi_y - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] <= 0.0) return false;  // parallel and outside (or on the edge)
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return true;
}

void validateGeometry(const Scene& s) {
  const std::string file = s.file.string();
  const auto inDomain = [&](Vec2 p) {
    const double tol = 1e-12;
    return p.x >= s.domain.min.x - tol && p.x <= s.domain.max.x + tol && p.y >= s.domain.min.y - tol &&
           p.y <= s.domain.max.y + tol;
  };
  const double l0 = s.mps.l0;
  const double domain_w = s.domain.max.x - s.domain.min.x, domain_h = s.domain.max.y - s.domain.min.y;
  if (l0 > std::min(domain_w, domain_h) / 4)
    throw SceneError(
        fmt::format("{}: key 'mps.l0': expected a particle spacing at most a quarter of the domain's "
                    "smallest side ({} m), got {}",
                    file, std::min(domain_w, domain_h) / 4, l0));
  if (domain_w / l0 * (domain_h / l0) > kMaxDomainCells)
    throw SceneError(
        fmt::format("{}: key 'mps.l0': the domain spans {:.3g} l0^2 at l0 = {} m; expected at most "
                    "{:.3g} (a larger l0 or a smaller domain)",
                    file, domain_w / l0 * (domain_h / l0), l0, kMaxDomainCells));
  if (domain_w / s.foam.cell * (domain_h / s.foam.cell) > kMaxFoamCells)
    throw SceneError(
        fmt::format("{}: key 'foam.cell': the domain spans {:.3g} cells at cell = {} m; expected at "
                    "most {:.3g}",
                    file, domain_w / s.foam.cell * (domain_h / s.foam.cell), s.foam.cell, kMaxFoamCells));
  if (s.column) {
    const Column& c = *s.column;
    if (!inDomain({c.x, c.y}) || !inDomain({c.x + c.width, c.y + c.height}))
      throw SceneError(fmt::format("{}: key 'column': the column [{}, {}] x [{}, {}] lies outside the domain", file,
                                   c.x, c.x + c.width, c.y, c.y + c.height));
    const double smallest = std::min(c.width, c.height);
    if (l0 > smallest / 4)
      throw SceneError(fmt::format(
          "{}: key 'mps.l0': expected a particle spacing at most a quarter of the column's smallest side ({} m), "
          "got {}",
          file, smallest / 4, l0));
    if (s.foam.cell > smallest / 4)
      throw SceneError(fmt::format(
          "{}: key 'foam.cell': expected a cell size at most a quarter of the column's smallest side ({} m), got {}",
          file, smallest / 4, s.foam.cell));
    const Box box{{c.x, c.y}, {c.x + c.width, c.y + c.height}};
    for (const Wall& w : s.walls)
      for (std::size_t i = 0; i + 1 < w.points.size(); ++i)
        if (segmentEntersBox(w.points[i], w.points[i + 1], box))
          throw SceneError(fmt::format(
              "{}: key 'column': expected fluid clear of the walls, but wall '{}' (segment [{}, {}] - [{}, {}]) "
              "passes through the column [{}, {}] x [{}, {}]",
              file, w.name, w.points[i].x, w.points[i].y, w.points[i + 1].x, w.points[i + 1].y, c.x, c.x + c.width, c.y,
              c.y + c.height));
  }
  for (std::size_t k = 0; k < s.pools.size(); ++k) {
    const Pool& pool = s.pools[k];
    const double w = std::min(pool.x_max, s.domain.max.x) - std::max(pool.x_min, s.domain.min.x);
    if (w < 4 * l0)
      throw SceneError(
          fmt::format("{}: key 'pools[{}]' ({}): expected a pool at least 4 l0 = {} m wide inside the "
                      "domain, got [{}, {}] (domain x in [{}, {}])",
                      file, k, pool.name, 4 * l0, pool.x_min, pool.x_max, s.domain.min.x, s.domain.max.x));
    if (pool.level <= s.domain.min.y || pool.level > s.domain.max.y)
      throw SceneError(
          fmt::format("{}: key 'pools[{}].level' ({}): expected a level inside the domain's y range "
                      "({}, {}], got {}",
                      file, k, pool.name, s.domain.min.y, s.domain.max.y, pool.level));
  }
  if (s.probes.reservoir) {
    const Box& r = *s.probes.reservoir;
    if (!inDomain(r.min) || !inDomain(r.max))
      throw SceneError(
          fmt::format("{}: key 'probes.reservoir': expected a region inside the domain, got [{}, {}] x "
                      "[{}, {}]",
                      file, r.min.x, r.max.x, r.min.y, r.max.y));
  }
  for (const Vec2& p : s.probes.bed)
    if (!inDomain(p))
      throw SceneError(
          fmt::format("{}: key 'probes.bed': expected points inside the domain, got [{}, {}]", file, p.x, p.y));
  if (s.probes.height_x && (*s.probes.height_x < s.domain.min.x || *s.probes.height_x > s.domain.max.x))
    throw SceneError(fmt::format("{}: key 'probes.height_x': expected an x inside the domain [{}, {}], got {}", file,
                                 s.domain.min.x, s.domain.max.x, *s.probes.height_x));
  for (const Wall& w : s.walls)
    for (const Vec2& p : w.points)
      if (!inDomain(p))
        throw SceneError(
            fmt::format("{}: key 'walls' ({}): point [{}, {}] lies outside the domain", file, w.name, p.x, p.y));
  const double particles = estimatedParticles(s);
  if (particles > kMaxParticles)
    throw SceneError(
        fmt::format("{}: key 'mps.l0': the scene needs about {:.3g} particles at l0 = {} m; expected "
                    "at most {:.3g} (a larger l0)",
                    file, particles, l0, kMaxParticles));
}

void readSceneTable(TableReader& root, Scene& s) {
  auto r = root.table("scene");
  const SettingValues v = r.read(layout("scene"));
  s.name = v.text("name");
  s.description = v.text("description");
  s.effects = v.textList("effects");
  std::set<std::string> seen;
  for (const auto& e : s.effects) {
    if (!seen.insert(e).second)
      throw SceneError(
          fmt::format("{}: key 'scene.effects': effect '{}' is named twice", where(s.file, r.find("effects")), e));
    if (!PartRegistry::instance().hasEffect(e))
      throw SceneError(fmt::format("{}: key 'scene.effects': unknown effect '{}'; expected one of: {}",
                                   where(s.file, r.find("effects")), e,
                                   fmt::join(PartRegistry::instance().effectNames(), ", ")));
  }
  r.finish();
}

void readWalls(TableReader& root, Scene& s) {
  for (auto& r : root.tables("walls")) {
    const SettingValues v = r.read(layout("walls"));
    Wall w;
    w.name = v.text("name");
    w.points = v.polyline("points");
    w.pressure_layers = static_cast<int>(v.integer("pressure_layers"));
    for (std::size_t i = 0; i + 1 < w.points.size(); ++i) {
      const double len = std::hypot(w.points[i + 1].x - w.points[i].x, w.points[i + 1].y - w.points[i].y);
      if (len <= 0.0) r.fail("points", "consecutive points that differ", r.raw().get("points"));
    }
    r.finish();
    s.walls.push_back(std::move(w));
  }
  if (s.walls.empty())
    throw SceneError(fmt::format("{}: missing key 'walls': expected at least one [[walls]] polyline", s.file.string()));
}

void readFluid(TableReader& root, Scene& s) {
  if (root.has("column")) {
    auto r = root.table("column");
    const SettingValues v = r.read(layout("column"));
    Column c;
    c.x = v.number("x");
    c.y = v.number("y");
    c.width = v.number("width");
    c.height = v.number("height");
    c.sand_fraction = v.number("sand_fraction");
    c.seed = static_cast<std::uint64_t>(v.integer("seed"));
    c.sand_as_fraction = v.text("sand_carrier") == "fraction";
    r.finish();
    s.column = c;
  }
  for (auto& r : root.tables("pools")) {
    const SettingValues v = r.read(layout("pools"));
    Pool p{v.text("name"), v.number("x_min"), v.number("x_max"), v.number("level")};
    if (p.x_max <= p.x_min) r.fail("x_max", fmt::format("a value > x_min = {}", p.x_min), r.find("x_max"));
    r.finish();
    s.pools.push_back(p);
  }
  const std::string file = s.file.string();
  if (!s.column && s.pools.empty())
    throw SceneError(
        fmt::format("{}: missing key 'column': expected a [column] or at least one [[pools]] region", file));
  if (s.column && s.column->sand_fraction > 0.0 && !root.raw().at_path("materials.sand"))
    throw SceneError(fmt::format("{}: key 'column.sand_fraction' is {} but [materials.sand] is missing", file,
                                 s.column->sand_fraction));
  // Sand needs per-particle density in the pressure projection, which only the multi_density effect supplies (a
  // pure-water scene runs no multi-density code).
  if (s.column && s.column->sand_as_fraction && s.column->sand_fraction > 0.0 && !s.hasEffect("sand_drift"))
    throw SceneError(
        fmt::format("{}: key 'column.sand_carrier': the column carries its sand as a fraction, so the "
                    "effects must name \"sand_drift\" (without it the sand would never leave its particles)",
                    file));
  if (s.column && s.column->sand_fraction > 0.0 && !s.hasEffect("multi_density"))
    throw SceneError(
        fmt::format("{}: key 'scene.effects': the column holds sand (column.sand_fraction = {}), so the "
                    "effects must name \"multi_density\" (per-particle density in the pressure projection)",
                    file, s.column->sand_fraction));
}

// [mps.<kind>]: scheme = "<name>", and a coefficient table [mps.<kind>.<name>] per scheme the file configures.
void readSchemeKind(TableReader& mps, const SchemeKindDeclaration& kind, Scene& s) {
  const auto& registry = PartRegistry::instance();
  const std::string key = kind.table.substr(std::string("mps.").size());
  const std::vector<std::string> names = registry.schemeNames(kind.table);
  const toml::node* node = mps.find(key);
  if (node != nullptr && !node->is_table())
    mps.fail(key,
             fmt::format("a table [{}] with scheme = one of: {} (the {} and its settings)", kind.table,
                         fmt::join(names, ", "), kind.what),
             node);
  auto r = mps.table(key, false);
  const std::string name =
      r.text("scheme", fmt::format("a {} name, one of: {}", kind.what, fmt::join(names, ", ")), kind.fallback);
  if (registry.scheme(kind.table, name) == nullptr)
    r.fail("scheme", fmt::format("a {} name, one of: {}", kind.what, fmt::join(names, ", ")), r.find("scheme"));
  s.schemes[kind.table] = name;
  for (const std::string& sub : r.subTables()) {
    const TableDeclaration* decl = registry.scheme(kind.table, sub);
    if (decl == nullptr)
      throw SceneError(fmt::format("{}: unknown key '{}.{}': expected the settings of a {}, one of: {}",
                                   where(s.file, r.raw().get(sub)), kind.table, sub, kind.what,
                                   fmt::join(names, ", ")));
    auto t = r.table(sub);
    s.parts[decl->table] = t.read(*decl);
    t.finish();
  }
  const TableDeclaration& chosen = *registry.scheme(kind.table, name);
  if (!s.parts.count(chosen.table)) s.parts[chosen.table] = SettingValues::defaults(chosen.table, chosen.settings);
  r.finish();
}

// [mps] (the shared numerics), one table per scheme kind, and [mps.<effect>] for each named effect.
void readMps(TableReader& root, Scene& s) {
  auto r = root.table("mps");
  const SettingValues v = r.read(layout("mps"));
  MpsNumerics& m = s.mps;
  m.l0 = v.number("l0");
  m.courant = v.number("courant");
  m.dt_max = v.number("dt_max");
  m.pair_courant = v.number("pair_courant");
  m.re_density = v.number("re_density");
  m.re_laplacian = v.number("re_laplacian");
  m.max_speed_factor = v.number("max_speed_factor");
  m.initial_jitter = v.number("initial_jitter");
  m.jitter_seed = static_cast<std::uint64_t>(v.integer("jitter_seed"));
  m.wall_layers = v.has("wall_layers") ? static_cast<int>(v.integer("wall_layers"))
                                       : static_cast<int>(std::ceil(m.re_laplacian - 0.5)) + 1;
  const auto& registry = PartRegistry::instance();
  for (const auto& [table, kind] : registry.kinds()) readSchemeKind(r, kind, s);
  for (const std::string& sub : r.subTables()) {
    if (registry.kinds().count("mps." + sub)) continue;
    if (!registry.hasEffect(sub))
      throw SceneError(
          fmt::format("{}: unknown key 'mps.{}': expected an effect's or scheme kind's settings, one of: "
                      "{}",
                      where(s.file, r.raw().get(sub)), sub, fmt::join(registry.effectNames(), ", ")));
    if (!s.hasEffect(sub))
      throw SceneError(fmt::format("{}: key 'mps.{}': settings of the effect '{}', which scene.effects does not name",
                                   where(s.file, r.raw().get(sub)), sub, sub));
  }
  for (const std::string& effect : s.effects) {
    const TableDeclaration& decl = registry.effect(effect);
    if (r.has(effect)) {
      auto t = r.table(effect);
      s.parts[decl.table] = t.read(decl);
      t.finish();
    } else {
      s.parts[decl.table] = SettingValues::defaults(decl.table, decl.settings);
    }
  }
  r.finish();
}

void readFoam(TableReader& root, Scene& s) {
  auto r = root.table("foam");
  const SettingValues v = r.read(layout("foam"));
  FoamNumerics& f = s.foam;
  f.cell = v.number("cell");
  f.max_co = v.number("max_co");
  f.max_alpha_co = v.number("max_alpha_co");
  f.max_delta_t = v.number("max_delta_t");
  f.air_density = v.number("air_density");
  f.air_viscosity = v.number("air_viscosity");
  f.surface_tension = v.number("surface_tension");
  f.solver = v.text("solver");
  if (v.has("grid_along")) {
    f.grid_along = v.polyline("grid_along");
    if (f.grid_along.size() != 2)
      r.fail("grid_along", fmt::format("exactly two points [[x, y], [x, y]] (this array has {})", f.grid_along.size()),
             r.find("grid_along"));
    const Vec2 a = f.grid_along[0], b = f.grid_along[1];
    if (!(std::hypot(b.x - a.x, b.y - a.y) > 1e-9))
      r.fail("grid_along", fmt::format("two distinct points (both are ({}, {}))", a.x, a.y), r.find("grid_along"));
  }
  r.finish();
}

void readTime(TableReader& root, Scene& s) {
  auto r = root.table("time");
  const SettingValues v = r.read(layout("time"));
  s.time.end = v.number("end");
  s.time.output_interval = v.number("output");
  if (s.time.output_interval > s.time.end)
    r.fail("output", fmt::format("an interval <= time.end = {}", s.time.end), r.find("output"));
  if (s.time.end / s.time.output_interval > kMaxOutputRows)
    r.fail("output",
           fmt::format("an interval >= time.end / {:.0f} = {} (at most {:.0f} series rows)", kMaxOutputRows,
                       s.time.end / kMaxOutputRows, kMaxOutputRows),
           r.find("output"));
  s.time.snapshot_interval = v.has("snapshot") ? v.number("snapshot") : s.time.output_interval;
  const double ratio = s.time.snapshot_interval / s.time.output_interval;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio)
    r.fail("snapshot", fmt::format("a whole multiple of time.output = {}", s.time.output_interval), r.find("snapshot"));
  r.finish();
}

// A sensor's face lies on one wall segment: both ends within 1e-6 of the segment's length of it.
bool onOneWallSegment(const Scene& s, Vec2 a, Vec2 b) {
  for (const Wall& w : s.walls)
    for (std::size_t i = 0; i + 1 < w.points.size(); ++i) {
      const Vec2 p = w.points[i], q = w.points[i + 1];
      const double dx = q.x - p.x, dy = q.y - p.y, len = std::hypot(dx, dy);
      auto near = [&](Vec2 c) {
        const double along = ((c.x - p.x) * dx + (c.y - p.y) * dy) / len;
        const double across = std::abs((c.x - p.x) * dy - (c.y - p.y) * dx) / len;
        return across <= 1e-6 * len && along >= -1e-6 * len && along <= len * (1.0 + 1e-6);
      };
      if (near(a) && near(b)) return true;
    }
  return false;
}

void readPressureSensors(TableReader& probes, Scene& s) {
  if (!probes.has("pressure")) return;
  const auto base = s.file.has_parent_path() ? s.file.parent_path() : std::filesystem::path(".");
  std::set<std::string> names;
  for (auto& r : probes.tables("pressure")) {
    const SettingValues v = r.read(layout("probes.pressure"));
    PressureSensor sensor;
    sensor.name = v.text("name");
    const bool word = !sensor.name.empty() && std::all_of(sensor.name.begin(), sensor.name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
    if (!word) r.fail("name", "a name of letters, digits and _ (a column of pressure.csv)", r.find("name"));
    if (!names.insert(sensor.name).second) r.fail("name", "a name no other sensor has", r.find("name"));
    sensor.judged = v.flag("judged");
    sensor.from = v.point("from");
    sensor.to = v.point("to");
    if (std::hypot(sensor.to.x - sensor.from.x, sensor.to.y - sensor.from.y) <= 0.0)
      r.fail("to", "a point other than 'from' (the sensor's face has a length)", r.find("to"));
    if (!onOneWallSegment(s, sensor.from, sensor.to))
      r.fail("from", "a face [from, to] that lies on one segment of one of the scene's walls", r.find("from"));
    if (v.has("reference")) {
      sensor.reference_csv = base / v.text("reference");
      if (!std::filesystem::exists(sensor.reference_csv))
        r.fail("reference", fmt::format("an existing file (not found: {})", sensor.reference_csv.string()),
               r.find("reference"));
    }
    r.finish();
    s.probes.pressure.push_back(std::move(sensor));
  }
}

void readProbes(TableReader& root, Scene& s) {
  auto r = root.table("probes");
  const SettingValues v = r.read(layout("probes"));
  s.probes.bed = v.polyline("bed");
  for (std::size_t k = 0; k + 1 < s.probes.bed.size(); ++k)
    if (!(s.probes.bed[k + 1].x > s.probes.bed[k].x))
      r.fail("bed", "a polyline whose x increases point by point (front_x is measured along x)", r.find("bed"));
  if (v.has("height_x")) s.probes.height_x = v.number("height_x");
  if (r.has("reservoir")) {
    auto rr = r.table("reservoir");
    s.probes.reservoir = readBox(rr, "probes.reservoir");
  }
  s.probes.pressure_band = v.number("pressure_band");
  readPressureSensors(r, s);
  r.finish();
}

void readReference(TableReader& root, Scene& s) {
  if (!root.has("reference")) return;
  auto r = root.table("reference");
  const SettingValues v = r.read(layout("reference"));
  Reference ref;
  const auto base = s.file.has_parent_path() ? s.file.parent_path() : std::filesystem::path(".");
  ref.front_csv = base / v.text("front");
  if (v.has("height")) ref.height_csv = base / v.text("height");
  ref.length = v.number("length");
  ref.aspect = v.number("aspect");
  r.finish();
  if (!std::filesystem::exists(ref.front_csv))
    throw SceneError(
        fmt::format("{}: key 'reference.front': file {} does not exist", s.file.string(), ref.front_csv.string()));
  if (!ref.height_csv.empty() && !std::filesystem::exists(ref.height_csv))
    throw SceneError(
        fmt::format("{}: key 'reference.height': file {} does not exist", s.file.string(), ref.height_csv.string()));
  s.reference = ref;
}

// A [start, end] pair of a table: 0 <= start < end.
std::pair<double, double> readWindow(TableReader& r, const SettingValues& v, const char* key, const char* expected) {
  const Vec2 w = v.point(key);
  if (w.x < 0.0 || w.y <= w.x) r.fail(key, expected, r.find(key));
  return {w.x, w.y};
}

void readComparison(TableReader& root, Scene& s) {
  auto r = root.table("comparison", false);
  const SettingValues v = r.read(layout("comparison"));
  if (v.has("front_window"))
    s.comparison.front_window = readWindow(r, v, "front_window", "a time range [t0, t1] in s with 0 <= t0 < t1");
  if (v.has("snapshot_times")) s.comparison.snapshot_times = v.numberList("snapshot_times");
  if (r.has("pressure")) {
    auto rp = r.table("pressure");
    const SettingValues p = rp.read(layout("comparison.pressure"));
    PressureComparison c;
    c.height = p.number("height");
    c.filter_width = p.number("filter_width");
    c.impact_level = p.number("impact_level");
    c.plateau = readWindow(rp, p, "plateau", "a window [T0, T1] with 0 <= T0 < T1");
    c.window = readWindow(rp, p, "window", "a window [T0, T1] with 0 <= T0 < T1");
    rp.finish();
    s.comparison.pressure = c;
  }
  r.finish();
}

void readDrift(TableReader& root, Scene& s) {
  auto r = root.table("drift", false);
  const SettingValues v = r.read(layout("drift"));
  s.drift.relative = v.number("relative");
  for (const auto& k : knownToleranceKeys())
    if (v.has(k)) s.drift.absolute[k] = v.number(k);
  r.finish();
}

void readTolerances(TableReader& root, Scene& s) {
  auto r = root.table("tolerances", false);
  const SettingValues v = r.read(layout("tolerances"));
  for (const auto& k : knownToleranceKeys())
    if (v.has(k)) s.tolerances[k] = v.number(k);
  r.finish();
}

}  // namespace

std::string Scene::scheme(const std::string& kind_table) const {
  auto it = schemes.find(kind_table);
  if (it != schemes.end()) return it->second;
  const auto& kinds = PartRegistry::instance().kinds();
  auto kt = kinds.find(kind_table);
  if (kt == kinds.end()) throw std::logic_error("unknown scheme kind " + kind_table);
  return kt->second.fallback;
}

SettingValues Scene::partSettings(const TableDeclaration& declaration) const {
  auto it = parts.find(declaration.table);
  if (it != parts.end()) return it->second;
  return SettingValues::defaults(declaration.table, declaration.settings);
}

bool Scene::hasEffect(const std::string& effect) const {
  return std::find(effects.begin(), effects.end(), effect) != effects.end();
}

// Column and pools on the l0 lattice, wall_layers rows behind every wall segment (extended past its ends).
double estimatedParticles(const Scene& s) {
  const double l0 = s.mps.l0;
  double fluid_area = 0.0;
  if (s.column) fluid_area += s.column->width * s.column->height;
  for (const Pool& pool : s.pools) {
    const double w = std::min(pool.x_max, s.domain.max.x) - std::max(pool.x_min, s.domain.min.x);
    const double h = std::min(pool.level, s.domain.max.y) - s.domain.min.y;
    if (w > 0.0 && h > 0.0) fluid_area += w * h;
  }
  double wall_length = 0.0;
  for (const Wall& w : s.walls)
    for (std::size_t i = 0; i + 1 < w.points.size(); ++i)
      wall_length += std::hypot(w.points[i + 1].x - w.points[i].x, w.points[i + 1].y - w.points[i].y) +
                     2.0 * s.mps.wall_layers * l0;
  return fluid_area / (l0 * l0) + wall_length / l0 * s.mps.wall_layers;
}

const std::vector<std::string>& knownToleranceKeys() {
  static const std::vector<std::string> keys = {
      "front_arrival_mean",         // mean |T_sim - T_exp| over the reached marks, per code
      "front_arrival_rms",          // RMS of the same
      "front_rms_relative",         // RMS relative difference of front_x between codes
      "front_max_relative",         // max relative difference of front_x between codes
      "overflow_final_relative",    // relative difference of the final overflow volume between codes
      "overflow_rms_relative",      // RMS difference of the overflow history, relative to its final value
      "volume_balance",             // |V(t) - V(0)| / V(0), per code
      "reservoir_mixed_share",      // share of the reservoir's water in cells with 0.1 < alpha < 0.9, per interFoam run
      "reservoir_level_gap",        // |alpha = 0.5 level - water volume / width| in the reservoir [m], per interFoam run
      "pressure_impact_time",       // |T_code - T_exp| of the first impact, per sensor and code
      "pressure_plateau_relative",  // |mean P_code - mean P_exp| / mean P_exp over the plateau window
      "pressure_rms",               // RMS of filtered P_code - filtered P_exp over the window, per sensor and code
      "pressure_noise",             // RMS of raw P - filtered P over the window, per sensor and code
      "pressure_rms_between",       // RMS of filtered P_mps - filtered P_interFoam over the window, per sensor
  };
  return keys;
}

Override parseOverride(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
    throw SceneError(fmt::format("--set {}: expected key=value", assignment));
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  return {trim(assignment.substr(0, eq)), trim(assignment.substr(eq + 1))};
}

Scene loadScene(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  std::ifstream in(file);
  if (!in) throw SceneError(fmt::format("{}: cannot read the scene file", file.string()));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseScene(buffer.str(), file, overrides);
}

Scene parseScene(const std::string& toml_text, const std::filesystem::path& file,
                 const std::vector<Override>& overrides) {
  toml::table doc;
  try {
    doc = toml::parse(toml_text, file.string());
  } catch (const toml::parse_error& e) {
    throw SceneError(fmt::format("{}:{}:{}: TOML syntax error: {}", file.string(), e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  for (const auto& o : overrides) applyOverride(doc, o, file);

  Scene s;
  s.file = file;
  TableReader root(doc, "", s.file);
  readSceneTable(root, s);
  {
    auto r = root.table("physics");
    const SettingValues v = r.read(layout("physics"));
    s.gravity = v.point("gravity");
    s.wall_slip_length = v.number("wall_slip_length");
    r.finish();
  }
  {
    auto r = root.table("materials");
    s.water = readMaterial(r.table("water"), "materials.water");
    if (r.has("sand")) {
      s.sand = readMaterial(r.table("sand"), "materials.sand");
      s.sand.viscosity = s.water.viscosity;  // sand differs from water only in density (source study)
    }
    r.finish();
  }
  {
    auto r = root.table("domain");
    s.domain = readBox(r, "domain");
  }
  readWalls(root, s);
  readFluid(root, s);
  readMps(root, s);
  readFoam(root, s);
  readTime(root, s);
  readProbes(root, s);
  readReference(root, s);
  readComparison(root, s);
  readTolerances(root, s);
  readDrift(root, s);
  root.finish();
  validateGeometry(s);
  return s;
}

}  // namespace mpsv
