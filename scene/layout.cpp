// The layout tables of a scene and their keys: what the parser itself reads. Effects and schemes declare their
// own tables (scene/settings.hpp).
#include <map>

#include "scene/scene.hpp"

namespace mpsv {

namespace {
using S = SettingSpec;

std::vector<TableDeclaration> makeLayout() {
  const std::string parser = "scene parser";
  return {
      {"scene",
       parser,
       "the scene's name and the MPS effects it calls for",
       {S::text("name", "the scene's name, a string"),
        S::text("description", "a one-line description, a string").byDefault(std::string()),
        S::textList("effects", "a list of effect names, e.g. [\"gravity\", \"viscosity\", \"pressure\"]")}},
      {"physics",
       parser,
       "body force and the walls' friction (both codes)",
       {S::point("gravity", "[gx, gy] in m/s2", "m/s2"),
        S::number("wall_slip_length",
                  "a Navier slip length b of every wall, u_t = b du_t/dn (0: no slip; MPS needs "
                  "mps.viscosity.wall_velocity = \"mirrored\" for b > 0)",
                  "m")
            .range(0.0, 1.0)
            .byDefault(0.0)}},
      {"materials.water",
       parser,
       "the fluid (both codes)",
       {S::number("density", "a density", "kg/m3").range(0.0, 1e5).above(0.0),
        S::number("viscosity", "a kinematic viscosity", "m2/s").range(0.0, 1.0)}},
      {"materials.sand",
       parser,
       "the sand (MPS sand particles; interFoam's mixture); it has the water's viscosity",
       {S::number("density", "a density", "kg/m3").range(0.0, 1e5).above(0.0),
        S::number("grain_diameter", "a grain diameter (read by the sand_drag and sand_drift effects)", "m")
            .range(0.0, 0.1)
            .above(0.0)
            .optionalKey("none (needed by sand_drag and sand_drift)")}},
      {"domain",
       parser,
       "particles that leave this box are lost (counted, never dropped silently)",
       {S::point("min", "[x, y] in m, the lower-left corner"), S::point("max", "[x, y] in m, the upper-right corner")}},
      {"walls",
       parser,
       "one [[walls]] table per polyline; the fluid lies to the left of the direction of travel",
       {S::text("name", "the wall's name, a string"),
        S::polyline("points", "a polyline [[x, y], ...] of at least 2 points in m (fluid on its left)", 2),
        S::integer("pressure_layers", "pressure-carrying MPS wall layers").range(1, 8).byDefault(std::int64_t{1})},
       true},
      {"column",
       parser,
       "the collapsing column of water (and sand)",
       {S::number("x", "the column's left edge", "m").range(-1e3, 1e3),
        S::number("y", "the column's base", "m").range(-1e3, 1e3),
        S::number("width", "a width", "m").range(0.0, 1e3).above(0.0),
        S::number("height", "a height", "m").range(0.0, 1e3).above(0.0),
        S::number("sand_fraction", "a sand fraction of the column's particles").range(0.0, 1.0).byDefault(0.0),
        S::integer("seed", "a random seed for the sand's placement").range(0.0, 9.2e18).byDefault(std::int64_t{1}),
        S::text("sand_carrier", "how MPS carries the sand: solid sand particles, or a grain fraction per particle")
            .oneOf({"particles", "fraction"})
            .byDefault(std::string("particles"))}},
      {"pools",
       parser,
       "water at rest: the fluid side of the walls with x_min <= x <= x_max and y <= level; one [[pools]] each",
       {S::text("name", "the pool's name, a string"), S::number("x_min", "the pool's left end", "m").range(-1e3, 1e3),
        S::number("x_max", "the pool's right end", "m").range(-1e3, 1e3),
        S::number("level", "the pool's still-water level", "m").range(-1e3, 1e3)},
       true},
      {"mps",
       parser,
       "the MPS numerics every part shares; effects and schemes read their own sub-tables",
       {S::number("l0", "a particle spacing", "m").range(0.0, 1e3).above(0.0),
        S::number("courant", "a Courant number, dt <= courant l0 / max speed")
            .range(0.0, kMaxCourant)
            .above(0.0)
            .byDefault(0.2),
        S::number("dt_max", "a time-step cap", "s").range(0.0, 1.0).above(0.0).byDefault(1e-3),
        S::number("pair_courant",
                  "a fraction of a pair's gap that no approaching pair closes in one step (0: no pair limit)")
            .range(0.0, 0.999)
            .byDefault(0.0),
        S::number("re_density", "the number-density and gradient radius", "l0").range(1.5, 4.0).byDefault(2.1),
        S::number("re_laplacian", "the Laplacian radius", "l0").range(2.0, 5.0).byDefault(3.1),
        S::integer("wall_layers", "wall layers (pressure-carrying + dummy) behind each wall")
            .range(2, 8)
            .optionalKey("ceil(re_laplacian - 0.5) + 1"),
        S::number("max_speed_factor",
                  "a factor on the free-fall speed sqrt(2 |g| H_domain); faster fluid stops the run")
            .range(0.0, 1e3)
            .above(0.0)
            .byDefault(3.0),
        S::number("initial_jitter",
                  "a random shift of every fluid particle's start, uniform in [-a, a] in x and y, to measure how far "
                  "a run moves under a perturbation of round-off size (0: none)",
                  "l0")
            .range(0.0, 0.1)
            .byDefault(0.0),
        S::integer("jitter_seed", "a random seed for the initial jitter").range(0.0, 9.2e18).byDefault(std::int64_t{1})}},
      {"foam",
       parser,
       "the interFoam case",
       {S::number("cell", "a cell size", "m").range(0.0, 1e3).above(0.0),
        S::number("max_co", "a Courant number (maxCo)").range(0.0, 5.0).above(0.0).byDefault(0.5),
        S::number("max_alpha_co", "an interface Courant number (maxAlphaCo)").range(0.0, 5.0).above(0.0).byDefault(0.5),
        S::number("max_delta_t", "a time-step cap (maxDeltaT)", "s").range(0.0, 1.0).above(0.0).byDefault(1e-3),
        S::number("air_density", "the air's density (interFoam's second phase)", "kg/m3")
            .range(0.0, 1e3)
            .above(0.0)
            .byDefault(1.0),
        S::number("air_viscosity", "the air's kinematic viscosity", "m2/s").range(0.0, 1.0).byDefault(1.48e-5),
        S::number("surface_tension", "a surface tension (0: none, as MPS models none)", "N/m")
            .range(0.0, 10.0)
            .byDefault(0.0),
        S::text("solver", "the OpenFOAM solver: interFoam (MULES) or interIsoFoam (isoAdvector, a sharp interface)")
            .oneOf({"interFoam", "interIsoFoam"})
            .byDefault(std::string("interFoam")),
        S::polyline("grid_along",
                    "two points [[x, y], [x, y]] in m: the cell grid is turned so that a grid line runs through both "
                    "(a sloping wall segment then is exact, the other walls staircases)",
                    2)
            .optionalKey("none: the grid's axes are the scene's")}},
      {"time",
       parser,
       "end time and output intervals of both codes",
       {S::number("end", "an end time", "s").range(0.0, 1e6).above(0.0),
        S::number("output", "an output interval (one series row each)", "s").range(0.0, 1e6).above(0.0),
        S::number("snapshot", "a snapshot interval, a whole multiple of time.output", "s")
            .range(0.0, 1e6)
            .above(0.0)
            .optionalKey("time.output")}},
      {"probes",
       parser,
       "where the comparator measures (docs/architecture.md, measurement definitions)",
       {S::polyline("bed", "a polyline [[x, y], ...] along the bed, at least 2 points in m (front_x)", 2),
        S::number("height_x", "the x of the wall at which the residual column height is measured", "m")
            .range(-1e3, 1e3)
            .optionalKey(),
        S::number("pressure_band", "the particle pressure sensor's band in front of its face, in l0")
            .range(0.5, 10.0)
            .byDefault(2.0)}},
      {"probes.pressure",
       parser,
       "one [[probes.pressure]] table per wall pressure sensor (compare/pressure_sensors.hpp)",
       {S::text("name", "the sensor's name: letters, digits and _"),
        S::point("from", "[x, y] in m, one end of the sensor's face, on a wall"),
        S::point("to", "[x, y] in m, the other end, on the same wall segment"),
        S::text("reference", "a path to the experiment's table T, P (relative to the scene file)").optionalKey("none"),
        S::flag("judged", "whether the [tolerances] apply to the sensor's metrics (false: informative)")
            .byDefault(true)},
       true},
      {"probes.reservoir",
       parser,
       "the region whose fluid volume is the overflow",
       {S::point("min", "[x, y] in m, the lower-left corner"), S::point("max", "[x, y] in m, the upper-right corner")}},
      {"reference",
       parser,
       "experimental reference of the dam break (Martin & Moyce 1952)",
       {S::text("front", "a path to the front table T, Z (relative to the scene file)"),
        S::text("height", "a path to the height table tau, H (relative to the scene file)").optionalKey(),
        S::number("length", "the column width a that makes the tables dimensionless", "m").range(0.0, 1e3).above(0.0),
        S::number("aspect", "the column's height/width n^2").range(0.0, 100.0).above(0.0).byDefault(2.0)}},
      {"comparison",
       parser,
       "how the codes are compared",
       {S::point("front_window", "a time range [t0, t1] in s with 0 <= t0 < t1 for the front_x comparison", "s")
            .optionalKey("the whole run"),
        S::numberList("snapshot_times",
                      "a list [t, ...] of the report's side-by-side snapshot times (each drawn at the written "
                      "snapshot nearest to it)",
                      "s")
            .range(0.0, 1e6)
            .optionalKey("spread evenly over the run")}},
      {"comparison.pressure",
       parser,
       "how wall pressures are compared, in T = t sqrt(g/H) and P = p / (rho g H)",
       {S::number("height", "the scale H", "m").range(0.0, 1e3).above(0.0),
        S::number("filter_width", "the low-pass filter's Gaussian standard deviation, in T")
            .range(0.0, 10.0)
            .above(0.0)
            .byDefault(0.05),
        S::number("impact_level", "the filtered P that marks the first impact")
            .range(0.0, 10.0)
            .above(0.0)
            .byDefault(0.1),
        S::point("plateau", "a window [T0, T1] of the quasi-steady mean", "").byDefault(Vec2{3.0, 5.5}),
        S::point("window", "a window [T0, T1] of the RMS differences and the noise", "").byDefault(Vec2{2.0, 7.0})}},
      {"drift", parser, "how far a run may move from a stored baseline (compare --baseline)",
       [] {
         std::vector<SettingSpec> keys = {
             S::number("relative",
                       "the allowed change of any quantity without its own key, relative to the "
                       "baseline's value")
                 .range(0.0, 1.0)
                 .byDefault(1e-3)};
         for (const auto& k : knownToleranceKeys())
           keys.push_back(S::number(k, "an allowed absolute change of the metric, in its units")
                              .range(0.0, 1e6)
                              .optionalKey("drift.relative"));
         return keys;
       }()},
      {"tolerances", parser, "pass/fail tolerances of the comparator's metrics",
       [] {
         std::vector<SettingSpec> keys;
         for (const auto& k : knownToleranceKeys())
           keys.push_back(S::number(k, "a tolerance > 0 (see docs/architecture.md, metrics)")
                              .range(0.0, 1e6)
                              .above(0.0)
                              .optionalKey("not checked"));
         return keys;
       }()},
  };
}
}  // namespace

const std::vector<TableDeclaration>& layoutTables() {
  static const std::vector<TableDeclaration> tables = makeLayout();
  return tables;
}

}  // namespace mpsv
