// The scene parser: the shipped scenes load, and every malformed input is rejected with a message that names
// the file (and line where there is one), the key and what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scene/scene.hpp"

using namespace mpsv;

namespace {

const std::filesystem::path kFile = std::filesystem::path(MPSV_SOURCE_DIR) / "scenes" / "test.toml";

std::string base() {
  return R"([scene]
name = "t"
effects = ["gravity", "pressure"]
[physics]
gravity = [0.0, -9.81]
[materials.water]
density = 1000.0
viscosity = 1.0e-6
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
[[walls]]
name = "tank"
points = [[0.0, 0.5], [0.0, 0.0], [1.0, 0.0], [1.0, 0.5]]
[column]
x = 0.0
y = 0.0
width = 0.2
height = 0.4
[mps]
l0 = 0.01
[foam]
cell = 0.01
[time]
end = 1.0
output = 0.01
[probes]
bed = [[0.0, 0.0], [1.0, 0.0]]
)";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("test: '" + from + "' not in the base scene");
  return s.replace(at, from.size(), to);
}

// The error message of parsing `text`, or "" when it parses.
std::string errorOf(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    parseScene(text, kFile, overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_ERROR(text, ...)                                                                                 \
  do {                                                                                                          \
    const std::string message = errorOf(text);                                                                  \
    ASSERT_FALSE(message.empty()) << "accepted";                                                                \
    for (const char* part : {__VA_ARGS__})                                                                      \
      EXPECT_NE(message.find(part), std::string::npos) << "message '" << message << "' lacks '" << part << "'"; \
  } while (0)

}  // namespace

TEST(Scene, BaseSceneParsesWithDefaults) {
  const Scene s = parseScene(base(), kFile);
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.mps.l0, 0.01);
  EXPECT_DOUBLE_EQ(s.mps.courant, 0.2);
  EXPECT_DOUBLE_EQ(s.mps.re_laplacian, 3.1);
  EXPECT_EQ(s.mps.wall_layers, 4);  // enough layers to cover re_laplacian behind the wall
  EXPECT_DOUBLE_EQ(s.time.snapshot_interval, 0.01);
  ASSERT_TRUE(s.column.has_value());
  EXPECT_DOUBLE_EQ(s.column->sand_fraction, 0.0);
  EXPECT_EQ(s.walls[0].pressure_layers, 1);
}

TEST(Scene, ShippedScenesLoad) {
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(MPSV_SOURCE_DIR) / "scenes")) {
    if (entry.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(loadScene(entry.path())) << entry.path();
  }
}

TEST(Scene, SyntaxErrorNamesFileAndLine) {
  EXPECT_ERROR(replace(base(), "l0 = 0.01", "l0 = = 0.01"), "test.toml:21", "syntax");
}

TEST(Scene, UnknownKeysAreRejected) {
  EXPECT_ERROR(replace(base(), "l0 = 0.01", "l0 = 0.01\nspacing = 2"), "test.toml:22", "unknown key 'mps.spacing'");
  EXPECT_ERROR(base() + "[extra]\na = 1\n", "unknown key 'extra'");
  EXPECT_ERROR(replace(base(), "name = \"tank\"", "name = \"tank\"\ncolour = \"red\""),
               "unknown key 'walls[0].colour'");
}

TEST(Scene, MissingKeysAreRejected) {
  EXPECT_ERROR(replace(base(), "l0 = 0.01\n", ""), "test.toml", "missing key 'mps.l0'", "particle spacing");
  EXPECT_ERROR(replace(base(), "[time]\nend = 1.0\n", "[time]\n"), "missing key 'time.end'");
  EXPECT_ERROR(replace(base(), "[foam]\ncell = 0.01\n", ""), "missing key 'foam'");
  EXPECT_ERROR(replace(base(), "density = 1000.0\n", ""), "missing key 'materials.water.density'");
}

TEST(Scene, WrongTypesAreRejected) {
  EXPECT_ERROR(replace(base(), "l0 = 0.01", "l0 = \"fine\""), "key 'mps.l0'", "expected a particle spacing",
               "\"fine\"");
  EXPECT_ERROR(replace(base(), "gravity = [0.0, -9.81]", "gravity = -9.81"), "key 'physics.gravity'", "[gx, gy]");
  EXPECT_ERROR(replace(base(), "effects = [\"gravity\", \"pressure\"]", "effects = \"gravity\""),
               "key 'scene.effects'");
  EXPECT_ERROR(replace(base(), "[mps]\nl0 = 0.01", "[mps.l0]\nvalue = 0.01"), "key 'mps.l0'", "got a table");
}

TEST(Scene, OutOfRangeValuesAreRejected) {
  EXPECT_ERROR(replace(base(), "density = 1000.0", "density = -1000.0"), "test.toml:7", "key 'materials.water.density'",
               "(0, 100000] kg/m3");
  EXPECT_ERROR(replace(base(), "l0 = 0.01", "l0 = 0.0"), "key 'mps.l0'", "(0, 1000] m");
  EXPECT_ERROR(replace(base(), "l0 = 0.01", "l0 = 0.01\ncourant = 0.9"), "key 'mps.courant'", "(0, 0.3]", "0.9");
  EXPECT_ERROR(replace(base(), "height = 0.4", "height = 0.4\nsand_fraction = 1.5"), "key 'column.sand_fraction'",
               "[0, 1]");
  EXPECT_ERROR(replace(base(), "output = 0.01", "output = 2.0"), "key 'time.output'", "<= time.end");
  EXPECT_ERROR(replace(base(), "output = 0.01", "output = 0.01\nsnapshot = 0.015"), "key 'time.snapshot'",
               "whole multiple");
  EXPECT_ERROR(replace(base(), "max = [1.0, 1.0]", "max = [-1.0, 1.0]"), "key 'domain.max'");
  EXPECT_ERROR(replace(base(), "\"pressure\"]", "\"surface_pnd\", \"pressure\"]") + "[mps.surface_pnd]\nbeta = 1.0\n",
               "key 'mps.surface_pnd.beta'", "(0.5, 1)");
}

TEST(Scene, GeometryIsChecked) {
  EXPECT_ERROR(replace(base(), "l0 = 0.01", "l0 = 0.1"), "key 'mps.l0'", "quarter of the column");
  EXPECT_ERROR(replace(base(), "cell = 0.01", "cell = 0.1"), "key 'foam.cell'");
  EXPECT_ERROR(replace(base(), "width = 0.2", "width = 2.0"), "key 'column'", "outside the domain");
  EXPECT_ERROR(base() + "[probes.reservoir]\nmin = [0.5, 0.0]\nmax = [1.5, 0.5]\n", "key 'probes.reservoir'",
               "inside the domain");
  EXPECT_ERROR(replace(base(), "[1.0, 0.5]]", "[1.0, 0.5], [1.0, 0.5]]"), "key 'walls[0].points'",
               "consecutive points that differ");
  EXPECT_ERROR(replace(base(), "[1.0, 0.5]]", "[3.0, 0.5]]"), "key 'walls'", "outside the domain");
  EXPECT_ERROR(replace(base(), "height = 0.4", "height = 0.4\nsand_fraction = 0.3"), "[materials.sand] is missing");
}

TEST(Scene, NegativeDensityIsRejected) {
  EXPECT_ERROR(replace(base(), "density = 1000.0", "density = -1.0"), "test.toml:7", "key 'materials.water.density'",
               "a density in (0, 100000] kg/m3", "-1");
  EXPECT_ERROR(base() + "[materials.sand]\ndensity = -2650.0\n", "key 'materials.sand.density'", "(0, 100000]");
}

TEST(Scene, SpacingLargerThanTheGeometryIsRejected) {
  // Larger than the column allows.
  EXPECT_ERROR(replace(base(), "l0 = 0.01", "l0 = 0.06"), "test.toml", "key 'mps.l0'", "quarter of the column", "0.06");
  // Larger than the domain allows (a pool scene has no column to compare with).
  const std::string pool = replace(base(), "[column]\nx = 0.0\ny = 0.0\nwidth = 0.2\nheight = 0.4\n",
                                   "[[pools]]\nname = \"p\"\nx_min = 0.0\nx_max = 1.0\nlevel = 0.3\n");
  EXPECT_NO_THROW(parseScene(pool, kFile));
  EXPECT_ERROR(replace(pool, "l0 = 0.01", "l0 = 0.3"), "key 'mps.l0'", "quarter of the domain", "0.3");
  // A pool narrower than four spacings.
  EXPECT_ERROR(replace(pool, "x_max = 1.0", "x_max = 0.03"), "key 'pools[0]' (p)", "at least 4 l0");
  EXPECT_ERROR(replace(pool, "level = 0.3", "level = 2.0"), "key 'pools[0].level' (p)", "inside the domain");
}

TEST(Scene, FluidOverlappingAWallIsRejected) {
  // A wall through the column.
  EXPECT_ERROR(base() + "[[walls]]\nname = \"gate\"\npoints = [[0.1, 0.6], [0.1, 0.2]]\n", "test.toml", "key 'column'",
               "wall 'gate'", "passes through the column");
  // A floor above the column's base.
  EXPECT_ERROR(replace(base(), "[[0.0, 0.5], [0.0, 0.0], [1.0, 0.0], [1.0, 0.5]]",
                       "[[0.0, 0.5], [0.0, 0.1], [1.0, 0.1], [1.0, 0.5]]"),
               "key 'column'", "wall 'tank'");
  // Standing against the walls it touches is fine.
  EXPECT_NO_THROW(parseScene(replace(base(), "width = 0.2", "width = 1.0"), kFile));
}

TEST(Scene, ProbesOutsideTheDomainAreRejected) {
  EXPECT_ERROR(base() + "[probes.reservoir]\nmin = [0.5, -0.5]\nmax = [1.0, 0.5]\n", "test.toml",
               "key 'probes.reservoir'", "inside the domain");
  EXPECT_ERROR(replace(base(), "bed = [[0.0, 0.0], [1.0, 0.0]]", "bed = [[0.5, 0.0], [0.2, 0.0]]"), "key 'probes.bed'",
               "whose x increases");
  EXPECT_ERROR(replace(base(), "bed = [[0.0, 0.0], [1.0, 0.0]]", "bed = [[0.0, 0.0], [2.0, 0.0]]"), "key 'probes.bed'",
               "inside the domain", "[2, 0]");
  EXPECT_ERROR(base() + "height_x = -0.5\n", "key 'probes.height_x'", "inside the domain");
}

TEST(Scene, AbsurdWorkIsRejectedBeforeAnyWork) {
  // 1.0 m x 0.9 m of fluid at 0.5 mm: 3.6e6 particles, above kMaxParticles.
  EXPECT_ERROR(replace(replace(replace(base(), "l0 = 0.01", "l0 = 0.0005"), "width = 0.2", "width = 1.0"),
                       "height = 0.4", "height = 0.9"),
               "key 'mps.l0'", "particles", "at most 2e+06");
  EXPECT_ERROR(replace(base(), "l0 = 0.01", "l0 = 0.00001"), "key 'mps.l0'", "l0^2");
  EXPECT_ERROR(replace(base(), "cell = 0.01", "cell = 0.0001"), "key 'foam.cell'", "at most 5e+07");
  EXPECT_ERROR(replace(base(), "output = 0.01", "output = 1e-7"), "key 'time.output'", "series rows");
}

TEST(Scene, SpeedBoundFactorIsRead) {
  EXPECT_DOUBLE_EQ(parseScene(base(), kFile).mps.max_speed_factor, 3.0);
  EXPECT_ERROR(replace(base(), "l0 = 0.01", "l0 = 0.01\nmax_speed_factor = 0.0"), "key 'mps.max_speed_factor'",
               "a factor on the free-fall speed", "(0, 1000]");
}

TEST(Scene, EffectsAreNamedOnce) {
  EXPECT_ERROR(replace(base(), "[\"gravity\", \"pressure\"]", "[\"gravity\", \"gravity\"]"), "named twice");
}

TEST(Scene, OverridesSetAnyValueByItsDottedPath) {
  const Scene s = parseScene(base(), kFile,
                             {parseOverride("mps.l0=0.005"), parseOverride("column.height = 0.3"),
                              parseOverride("mps.courant=0.1"), parseOverride("scene.name=renamed")});
  EXPECT_DOUBLE_EQ(s.mps.l0, 0.005);
  EXPECT_DOUBLE_EQ(s.column->height, 0.3);
  EXPECT_DOUBLE_EQ(s.mps.courant, 0.1);  // a key the file leaves at its default
  EXPECT_EQ(s.name, "renamed");          // a bare word is a string
}

TEST(Scene, BadOverridesAreRejected) {
  EXPECT_NE(errorOf(base(), {parseOverride("mps.spacing=1")}).find("unknown key 'mps.spacing'"), std::string::npos);
  EXPECT_NE(errorOf(base(), {parseOverride("mps.l0=-1")}).find("test.toml (--set mps.l0=-1)"), std::string::npos);
  EXPECT_NE(errorOf(base(), {parseOverride("scene.name.x=1")}).find("is not a table"), std::string::npos);
  EXPECT_THROW(parseOverride("mps.l0"), SceneError);
  EXPECT_THROW(parseOverride("=3"), SceneError);
}

TEST(Scene, AnUnknownFoamSolverNamesTheFileKeyAndChoices) {
  const std::string message = errorOf(base(), {{"foam.solver", "'simpleFoam'"}});
  ASSERT_FALSE(message.empty()) << "accepted";
  for (const std::string& part : {kFile.string(), std::string("foam.solver"), std::string("interFoam, interIsoFoam")})
    EXPECT_NE(message.find(part), std::string::npos) << "message '" << message << "' lacks '" << part << "'";
  EXPECT_EQ(parseScene(base(), kFile).foam.solver, "interFoam");
  EXPECT_EQ(parseScene(base(), kFile, {{"foam.solver", "interIsoFoam"}}).foam.solver, "interIsoFoam");
}

TEST(Scene, SnapshotTimesAreAListOfTimesAndAnythingElseNamesTheKey) {
  const Scene s = parseScene(base() + "[comparison]\nsnapshot_times = [0.5, 1, 0.25]\n", kFile);
  EXPECT_EQ(s.comparison.snapshot_times, (std::vector<double>{0.5, 1.0, 0.25}));
  EXPECT_TRUE(parseScene(base(), kFile).comparison.snapshot_times.empty());
  EXPECT_ERROR(base() + "[comparison]\nsnapshot_times = [0.5, \"late\"]\n", "key 'comparison.snapshot_times'",
               "each in [0, 1e+06] s");
  EXPECT_ERROR(base() + "[comparison]\nsnapshot_times = [-0.5]\n", "key 'comparison.snapshot_times'");
  EXPECT_ERROR(base() + "[comparison]\nsnapshot_times = 0.5\n", "key 'comparison.snapshot_times'", "a list [t, ...]");
}

TEST(Scene, MissingFileIsAnError) { EXPECT_THROW(loadScene("/nonexistent/scene.toml"), SceneError); }
