// The scene: one physical case for both codes (docs/architecture.md, "One scene, two codes").
// This is the only scene parser in the project; the MPS solver, the OpenFOAM generator and the comparator
// all read scenes through loadScene().
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/settings.hpp"
#include "scene/vec2.hpp"

namespace mpsv {

// A wall is a polyline of straight segments; the fluid lies to the LEFT of the direction of travel.
struct Wall {
  std::string name;
  std::vector<Vec2> points;
  int pressure_layers = 1;  // MPS: wall-particle layers that carry pressure (2 on the slope, as in the study)
};

// The collapsing column (the scenes that have one): water, with a random fraction of sand particles.
struct Column {
  double x = 0.0;  // left edge [m]
  double y = 0.0;  // base [m]
  double width = 0.0;
  double height = 0.0;
  double sand_fraction = 0.0;  // 0..1, fraction of the column's particles (MPS) that are sand
  std::uint64_t seed = 1;      // random placement of the sand
  // sand_carrier = "fraction": every column particle carries the sand as a grain volume fraction c = sand_fraction
  // (density (1 - c) rho_water + c rho_sand, material water; the sand_drift effect settles it through the
  // particles) instead of round(gamma N) particles of solid sand ("particles", the source study's model).
  bool sand_as_fraction = false;
};

// Water at rest: everything on the fluid side of the walls with x_min <= x <= x_max and y <= level.
struct Pool {
  std::string name;
  double x_min = 0.0;
  double x_max = 0.0;
  double level = 0.0;
};

// What a fluid particle is made of (the MPS particles' material index; both codes' series report sand by it).
enum MaterialId : int { kWater = 0, kSand = 1 };

// The properties of one material.
struct Material {
  double density = 0.0;         // kg/m3
  double viscosity = 0.0;       // kinematic, m2/s
  double grain_diameter = 0.0;  // m, sand only: the grain size of the sand_drag effect (0: not given)
};

// The largest Courant number a scene may ask for: the largest at which the dam break completes at every tested
// resolution and output interval (docs/results.md; tests/hard DamBreakLargestCourant runs it).
constexpr double kMaxCourant = 0.3;

// The MPS numerics every part shares (kernel radii, time step, wall layers, divergence bound). The settings of
// one effect or scheme live in its own table ([mps.<effect>], [mps.<kind>.<scheme>]) and reach it as SettingValues.
struct MpsNumerics {
  double l0 = 0.0;            // particle spacing [m]
  double courant = 0.2;       // dt <= courant * l0 / max speed
  double pair_courant = 0.0;  // dt <= pair_courant * r_ij / approach speed over approaching pairs; 0: off
  double dt_max = 1e-3;       // cap on the time step [s]
  double re_density = 2.1;    // radius for number density and gradient, in l0
  double re_laplacian = 3.1;  // radius for the Laplacian, in l0
  int wall_layers = 4;        // total wall layers (pressure-carrying + dummy) behind each wall
  // A fluid speed above max_speed_factor * sqrt(2 |g| H), H the domain's height (free fall over the whole
  // domain), stops the run as diverged.
  double max_speed_factor = 3.0;
  // Each fluid particle starts shifted by up to initial_jitter * l0 in x and y (mt19937_64 from jitter_seed): runs
  // that differ only in the seed show the spread that round-off alone gives a chaotic flow.
  double initial_jitter = 0.0;
  std::uint64_t jitter_seed = 1;
};

struct FoamNumerics {
  double cell = 0.0;               // cell size [m]
  double max_co = 0.5;             // maxCo
  double max_alpha_co = 0.5;       // maxAlphaCo
  double max_delta_t = 1e-3;       // maxDeltaT [s]
  double air_density = 1.0;        // kg/m3, the second phase (interFoam is two-phase; MPS has no air)
  double air_viscosity = 1.48e-5;  // kinematic, m2/s
  // sigma [N/m]. 0 by default: no scene's effects name surface tension and MPS models none, so both codes
  // run the same physics (Bond number ~3000 at these scales); 0.07 is real water against air.
  double surface_tension = 0.0;
  // "interFoam" (MULES, algebraic compression) or "interIsoFoam" (isoAdvector, geometric; needs no compression).
  std::string solver = "interFoam";
  // Two points [m] the grid's lines follow (a grid line through both, cells of exactly `cell`); empty: the grid's
  // axes are the scene's. Laid along a sloping wall segment, it makes that segment exact instead of a staircase.
  std::vector<Vec2> grid_along;
};

struct TimeControl {
  double end = 0.0;                // s
  double output_interval = 0.0;    // s: one series row each
  double snapshot_interval = 0.0;  // s: one snapshot (VTU / OpenFOAM time directory) each
};

// Where the comparator measures (docs/architecture.md, output contract).
// A wall pressure sensor: a segment of a wall, the sensor's face (compare/pressure_sensors.hpp defines what each
// code reads there).
struct PressureSensor {
  std::string name;
  Vec2 from, to;
  std::filesystem::path reference_csv;  // the experiment's T, P table; empty: none
  bool judged = true;                   // the [tolerances] apply to its metrics; false: they are informative
};

struct Probes {
  std::vector<Vec2> bed;           // polyline along the bed for front_x
  std::optional<double> height_x;  // the wall at which the residual column height is measured
  std::optional<Box> reservoir;    // region whose fluid volume is the overflow
  std::vector<PressureSensor> pressure;
  double pressure_band = 2.0;  // in l0: the particle sensor's band in front of the face
};

// Experimental reference (dam break): Martin & Moyce tables, made dimensionless with length.
struct Reference {
  std::filesystem::path front_csv;   // T = t sqrt(2g/a), Z = x/a
  std::filesystem::path height_csv;  // tau = t sqrt(g/a), H = h/(n^2 a)
  double length = 0.0;               // a: the column width [m]
  double aspect = 2.0;               // n^2: column height / width
};

// How the comparator compares the two codes.
// How wall pressures are compared, in T = t sqrt(g/H) and P = p / (rho g H).
struct PressureComparison {
  double height = 0.0;                          // H [m]
  double filter_width = 0.05;                   // the low-pass filter's Gaussian standard deviation, in T
  double impact_level = 0.1;                    // the first impact is the first time the filtered P reaches this
  std::pair<double, double> plateau{3.0, 5.5};  // T window of the quasi-steady mean
  std::pair<double, double> window{2.0, 7.0};   // T window of the RMS differences and the noise
};

struct Comparison {
  std::optional<std::pair<double, double>> front_window;  // time range [s] of the front_x comparison
  std::vector<double> snapshot_times;                      // s: the report's snapshots; empty: spread over the run
  std::optional<PressureComparison> pressure;
};

// How far a run may move from a stored baseline (compare/baseline.hpp): a metric's own absolute change where
// [drift] names it, otherwise `relative` times the baseline's value.
struct DriftTolerances {
  double relative = 1e-3;
  std::map<std::string, double> absolute;  // metric name -> allowed |change|, in the metric's units
};

struct Scene {
  std::filesystem::path file;  // the file it was read from
  std::string name;
  std::string description;
  std::vector<std::string> effects;  // the effects the scene calls for, by registered name
  Vec2 gravity;
  // Navier slip length of every wall [m]: the tangential velocity at the wall is b times its normal derivative.
  // 0 is no slip. A moving contact line has no resolution-independent solution under no slip (Huh & Scriven 1971).
  double wall_slip_length = 0.0;
  Material water;
  Material sand;
  std::vector<Wall> walls;
  Box domain;  // particles that leave it are lost (counted, never dropped silently)
  std::optional<Column> column;
  std::vector<Pool> pools;
  MpsNumerics mps;
  FoamNumerics foam;
  TimeControl time;
  Probes probes;
  std::optional<Reference> reference;
  std::map<std::string, double> tolerances;  // metric name -> tolerance
  DriftTolerances drift;
  Comparison comparison;
  // The scheme of each kind, by kind table ("mps.pressure_source" -> "pnd"), and the settings of every named
  // effect and every scheme table, by table ("mps.collision", "mps.pressure_source.pnd").
  std::map<std::string, std::string> schemes;
  std::map<std::string, SettingValues> parts;

  bool hasEffect(const std::string& effect) const;
  // The chosen scheme of a kind; the kind's default where the scene names none (or was built in code).
  std::string scheme(const std::string& kind_table) const;
  // The settings of a part's table; its declared defaults where the scene has none.
  SettingValues partSettings(const TableDeclaration& declaration) const;
};

// Bad scene input. The message names the file (and line), the key and what was expected.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A --set override: dotted TOML path and a value written as in TOML ("0.005", "true", "[0, -9.81]", "'text'").
// A bare word that is not a TOML value is taken as a string.
struct Override {
  std::string path;
  std::string value;
};
Override parseOverride(const std::string& assignment);  // "key=value"

// Reads, overrides and validates a scene. Throws SceneError.
Scene loadScene(const std::filesystem::path& file, const std::vector<Override>& overrides = {});
Scene parseScene(const std::string& toml_text, const std::filesystem::path& file,
                 const std::vector<Override>& overrides = {});

// Limits that keep a valid-looking scene from asking for absurd work or memory (a typo in l0, a domain in km).
// Memory grows about 1.5 kB per particle with its neighbour list, so the particle cap is about 3 GB; the finest
// shipped case (dam break at L/160) has about 60 000.
inline constexpr double kMaxParticles = 2.0e6;    // estimated fluid + wall particles of the MPS run
inline constexpr double kMaxDomainCells = 2.0e7;  // domain area / l0^2 (the neighbour grid spans the domain)
inline constexpr double kMaxFoamCells = 5.0e7;    // domain area / cell^2
inline constexpr double kMaxOutputRows = 1.0e6;   // time.end / time.output

// The MPS particle count a scene asks for, estimated from its column, pools and walls (what kMaxParticles caps).
double estimatedParticles(const Scene& scene);

// The tolerance keys a scene may set (the comparator's metrics).
const std::vector<std::string>& knownToleranceKeys();

// The tables the parser itself reads (the layout), with their keys: the other half of the key reference.
const std::vector<TableDeclaration>& layoutTables();

// The scene-key reference (docs/scene-reference.md) in Markdown: the layout tables, then every registered effect
// and scheme.
std::string sceneKeyReference();

}  // namespace mpsv
