// Coarse interFoam runs through `mpsverify foam`: the dam break against Martin & Moyce, still water over the
// staircase slope, the run-up's volume balance, --np 2 against serial, and the failure messages.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

#include "compare/foam_case.hpp"
#include "foam_cases/case_writer.hpp"
#include "foam_cases/runner.hpp"
#include "scene/scene.hpp"
#include "tests/foam/foam_test_util.hpp"

namespace {
using namespace mpsv;
using namespace mpsv::foamtest;
namespace fs = std::filesystem;

// The dam break at 10 cells per column width L (about 3 s). Each test runs its own copy: ctest runs every
// test in its own process, possibly in parallel.
fs::path serialDamBreak(const std::string& name) {
  const fs::path d = outputDir(name);
  const auto r = runFoam(sceneFile("dam_break.toml"), d, "--set foam.cell=0.0146");
  EXPECT_EQ(r.status, 0) << r.output;
  return d;
}

TEST(FoamRun, DamBreakFrontAgainstMartinMoyce) {
  MPSV_REQUIRE_OPENFOAM();
  const fs::path dir = serialDamBreak("dam_break_10");
  ASSERT_TRUE(fs::exists(dir / "series.csv"));
  const Scene s = loadScene(sceneFile("dam_break.toml"));
  const auto run = readJson(dir / "run.json");
  EXPECT_EQ(run["code"], "interFoam");
  EXPECT_EQ(run["status"], "completed");  // the one status word of a finished run, for both codes
  EXPECT_EQ(run["elements"], 40 * 40);
  EXPECT_GT(run["steps"].get<int>(), 100);
  EXPECT_GT(run["wall_seconds"].get<double>(), 0.0);

  const double g = std::hypot(s.gravity.x, s.gravity.y);
  const auto e = frontErrors(dir / "series.csv", s.reference->front_csv, s.reference->length, g);
  std::cout << "dam break, 10 cells per L, raw arrival-time errors (wall " << run["wall_seconds"].get<double>()
            << " s):\n"
            << e.table();
  // Every mark inside the tank (Z < 4) is reached.
  int inside = 0;
  for (double z : e.z) inside += z * s.reference->length < 0.584 ? 1 : 0;
  EXPECT_EQ(e.reached, inside);
  EXPECT_LE(e.mean_abs, s.tolerances.at("front_arrival_mean"));
  EXPECT_LE(e.rms, s.tolerances.at("front_arrival_rms"));
  // The column starts at rest: the front begins at x = L.
  auto series = readCsv(dir / "series.csv");
  EXPECT_NEAR(series["front_x"].front(), 0.146, 1e-9);
  EXPECT_NEAR(series["height_left"].front(), 0.292, 1e-9);
  EXPECT_LE(run["volume_balance_max"].get<double>(), 1e-3);
}

TEST(FoamRun, DamBreakSeriesAgreesWithOpenFoamsOwnFunctionObjects) {
  MPSV_REQUIRE_OPENFOAM();
  const auto run = readJson(serialDamBreak("dam_break_10_crosscheck") / "run.json");
  const auto& cc = run["crosscheck"];
  EXPECT_GT(cc["water_volume"]["times_matched"].get<int>(), 100);
  EXPECT_LT(cc["water_volume"]["max_relative_difference"].get<double>(), 1e-6);
  // fieldExtents' x max on the wall faces is the face centre of the last wet bed cell: within one cell of
  // front_x while the front has not reached the far wall.
  int compared = 0;
  for (const auto& row : cc["front_x_vs_wall_extents"]) {
    const double front = row[1].get<double>(), extent = row[2].get<double>();
    if (front > 0.5) continue;
    EXPECT_NEAR(front, extent + 0.5 * 0.0146, 0.0146) << "t = " << row[0];
    ++compared;
  }
  EXPECT_GT(compared, 50);
}

TEST(FoamRun, ParallelFrontWithinOnePercentOfSerial) {
  MPSV_REQUIRE_OPENFOAM();
  if (!onPath("mpirun") || !onPath("decomposePar")) GTEST_SKIP() << "no mpirun/decomposePar";
  const fs::path serial = serialDamBreak("dam_break_10_serial");
  const fs::path par = outputDir("dam_break_10_np2");
  const auto r = runFoam(sceneFile("dam_break.toml"), par, "--set foam.cell=0.0146 --np 2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(par / "processor0") && fs::exists(par / "processor1"));
  EXPECT_TRUE(fs::exists(par / "log.decomposePar") && fs::exists(par / "log.reconstructPar"));
  auto a = readCsv(serial / "series.csv");
  auto b = readCsv(par / "series.csv");
  ASSERT_EQ(a["t"].size(), b["t"].size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a["t"].size(); ++k) {
    ASSERT_NEAR(a["t"][k], b["t"][k], 1e-9);
    worst = std::max(worst, std::abs(b["front_x"][k] - a["front_x"][k]) / a["front_x"][k]);
  }
  std::cout << "--np 2 vs serial: max relative front_x difference " << worst << "\n";
  EXPECT_LE(worst, 0.01);
}

TEST(FoamRun, StillWaterOverTheStaircaseSlopeStaysAtRest) {
  MPSV_REQUIRE_OPENFOAM();
  const fs::path dir = outputDir("still_water_slope");
  const auto r = runFoam(sceneFile("still_water_slope.toml"), dir, "--set time.end=1.0");
  ASSERT_EQ(r.status, 0) << r.output;
  auto s = readCsv(dir / "series.csv");
  ASSERT_GE(s["t"].size(), 10u);
  EXPECT_NEAR(s["t"].back(), 1.0, 1e-9);
  double vmax = 0.0, worst = 0.0;
  const double v0 = s["fluid_volume"].front();
  for (std::size_t k = 0; k < s["t"].size(); ++k) {
    vmax = std::max(vmax, s["max_speed_water"][k]);
    worst = std::max(worst, std::abs(s["fluid_volume"][k] - v0) / v0);
  }
  std::cout << "still water: max |U| in the water " << vmax << " m/s, max volume change " << worst << "\n";
  EXPECT_LT(vmax, 0.01);
  EXPECT_LT(worst, 0.001);
  // The pools as the scene has them: 0.02 m over the floor and the staircase up to x = 1.0, and the pit
  // filled 0.1 m deep (0.4 m wide); the reservoir holds the latter.
  EXPECT_NEAR(s["overflow_volume"].front(), 0.4 * 0.1, 1e-9);
  EXPECT_GT(v0, 0.4 * 0.1 + 0.8 * 0.02);
}

TEST(FoamRun, RunupCoarseVolumeBalanceAndOverflow) {
  MPSV_REQUIRE_OPENFOAM();
  const fs::path dir = outputDir("runup_10mm");
  const auto r = runFoam(sceneFile("runup.toml"), dir, "--set foam.cell=0.01");
  ASSERT_EQ(r.status, 0) << r.output;
  auto s = readCsv(dir / "series.csv");
  const auto run = readJson(dir / "run.json");
  const double v0 = s["fluid_volume"].front();
  EXPECT_NEAR(v0, 0.4 * 0.10, 1e-9);  // the column, cell-aligned
  double worst = 0.0;
  for (double v : s["fluid_volume"]) worst = std::max(worst, std::abs(v - v0) / v0);
  const double overflow = s["overflow_volume"].back();
  std::cout << "run-up H = 0.10 m at 10 mm: final overflow " << overflow << " m2 per unit width, volume balance "
            << worst << ", wall " << run["wall_seconds"].get<double>() << " s\n";
  EXPECT_LE(worst, 0.005);
  // Water reaches the reservoir and the reservoir never holds more than there is.
  EXPECT_GT(overflow, 0.05 * v0);
  EXPECT_LT(overflow, v0);
  // The overflow agrees with OpenFOAM's own volFieldValue over the reservoir cell zone.
  EXPECT_GT(run["crosscheck"]["overflow_volume"]["times_matched"].get<int>(), 100);
  EXPECT_LT(run["crosscheck"]["overflow_volume"]["max_abs_difference_m2"].get<double>(), 1e-6 * v0);
  // The front climbs the slope to the crest.
  double front = 0.0;
  for (double x : s["front_x"]) front = std::max(front, x);
  EXPECT_NEAR(front, 1.1, 0.011);
}

// A Navier slip length is partialSlip on every wall face, the staircase's faces that subsetMesh exposes included: a
// vanishing slip length gives the no-slip run's front and overflow (with the staircase's faces at the valueFraction
// that subsetMesh leaves them, 0 or uninitialised, the front lies up to 6 % behind).
TEST(FoamRun, VanishingSlipLengthOnTheStaircaseIsNoSlip) {
  MPSV_REQUIRE_OPENFOAM();
  const std::string args = "--set column.height=0.05 --set foam.cell=0.0125 --set time.end=1.2";
  const fs::path no_slip = outputDir("runup_no_slip"), slip = outputDir("runup_slip_1e-7");
  ASSERT_EQ(runFoam(sceneFile("runup.toml"), no_slip, args).status, 0);
  const auto r = runFoam(sceneFile("runup.toml"), slip, args + " --set physics.wall_slip_length=1e-7");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string u = slurp(slip / "0/U");
  EXPECT_NE(u.find("valueFraction   uniform 0.99998"), std::string::npos) << u;
  const auto a = readCsv(no_slip / "series.csv"), b = readCsv(slip / "series.csv");
  ASSERT_EQ(a.at("front_x").size(), b.at("front_x").size());
  for (std::size_t k = 0; k < a.at("front_x").size(); ++k)
    EXPECT_NEAR(b.at("front_x")[k], a.at("front_x")[k], 0.005 * a.at("front_x")[k]) << "row " << k;
}

// foam.grid_along lays the grid along the slope: the mesh the solver runs on has the slope as a grid line (the first
// cells above it have their centres half a cell from it), the floor is the staircase instead, and the run keeps its
// water and climbs to the crest (the 12.5 mm run-up at H = 0.05 m to t = 1.2 s).
TEST(FoamRun, GridAlongTheSlopeRunsOnAnExactSlope) {
  MPSV_REQUIRE_OPENFOAM();
  const fs::path dir = outputDir("runup_grid_along");
  const double h = 0.0125;
  const auto r = runFoam(sceneFile("runup.toml"), dir,
                         "--set column.height=0.05 --set foam.cell=0.0125 --set time.end=1.2 "
                         "--set 'foam.grid_along=[[0.8, 0.0], [1.1, 0.03]]'");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto run = readJson(dir / "run.json");
  EXPECT_NEAR(run["mesh"]["grid_angle_degrees"].get<double>(), std::atan(0.1) * 180.0 / std::acos(-1.0), 1e-9);
  const compare::foam::CaseReader reader(dir);
  const auto& cells = reader.geometry();
  // Over the slope's inner part, the centres nearest the slope lie h/2 above it: the bed is a grid line.
  const double slope_normal = 1.0 / std::sqrt(1.01);
  int near_slope = 0;
  for (const Vec2& c : cells.centre) {
    if (c.x < 0.82 || c.x > 1.08) continue;
    const double d = (c.y - 0.1 * (c.x - 0.8)) * slope_normal;  // signed distance from the slope line
    EXPECT_GT(d, 0.5 * h - 1e-9) << "a cell centre below the slope's first row at x = " << c.x;
    if (d < 0.5 * h + 1e-9) ++near_slope;
  }
  EXPECT_GE(near_slope, 20);
  auto s = readCsv(dir / "series.csv");
  const double v0 = s["fluid_volume"].front();
  double worst = 0.0, front = 0.0;
  for (double v : s["fluid_volume"]) worst = std::max(worst, std::abs(v - v0) / v0);
  for (double x : s["front_x"]) front = std::max(front, x);
  std::cout << "grid along the slope: volume balance " << worst << ", furthest front " << front << " m, " << near_slope
            << " cells half a cell above the slope\n";
  EXPECT_LE(worst, 0.005);
  EXPECT_GT(front, 1.0);
  EXPECT_NEAR(s["height_left"].front(), 0.05, 0.5 * h);
}

// The run-up scene runs interIsoFoam; interFoam stays a scene choice (foam.solver). At 20 mm each completes,
// keeps the water volume and writes the reservoir's mixture columns (compare/reservoir_mixture.hpp).
TEST(FoamRun, RunupWithEitherSolverCompletesBalancedWithTheReservoirColumns) {
  MPSV_REQUIRE_OPENFOAM();
  for (const std::string solver : {"interIsoFoam", "interFoam"}) {
    if (!onPath(solver)) GTEST_SKIP() << solver << " is not installed";
    const fs::path dir = outputDir("runup_20mm_" + solver);
    const auto r = runFoam(sceneFile("runup.toml"), dir, "--set foam.cell=0.02 --set foam.solver=" + solver);
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_TRUE(fs::exists(dir / ("log." + solver)));
    const auto run = readJson(dir / "run.json");
    EXPECT_EQ(run["status"], "completed");
    auto s = readCsv(dir / "series.csv");
    for (const char* column : {"reservoir_mixed_share", "reservoir_level_volume", "reservoir_level_interface"})
      ASSERT_EQ(s.count(column), 1u) << column;
    const double v0 = s["fluid_volume"].front();
    double worst = 0.0;
    for (double v : s["fluid_volume"]) worst = std::max(worst, std::abs(v - v0) / v0);
    EXPECT_LE(worst, 0.005) << solver;
    EXPECT_GT(s["overflow_volume"].back(), 0.05 * v0) << solver;
    for (double share : s["reservoir_mixed_share"]) {
      EXPECT_GE(share, 0.0);
      EXPECT_LE(share, 1.0);
    }
  }
}

TEST(FoamRun, ExistingOutputNeedsForce) {
  const fs::path dir = outputDir("existing");
  fs::create_directories(dir);
  std::ofstream(dir / "keep.txt") << "mine";
  const auto r = shell(fmt::format("'{}' foam '{}' --out '{}' --case-only", MPSV_BINARY,
                                   sceneFile("dam_break.toml").string(), dir.string()),
                       outputDir("existing.out"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "keep.txt"));
}

TEST(FoamRun, MissingOpenFoamIsNamed) {
  // No OpenFOAM on PATH: the message says which executable is missing, nothing is written.
  const fs::path dir = outputDir("no_openfoam");
  fs::remove_all(dir);
  const auto r = shell(fmt::format("env PATH=/nonexistent '{}' foam '{}' --out '{}'", MPSV_BINARY,
                                   sceneFile("dam_break.toml").string(), dir.string()),
                       outputDir("no_openfoam.out"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("OpenFOAM not found"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("blockMesh"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(FoamRun, BrokenMeshDictNamesStageAndLog) {
  MPSV_REQUIRE_OPENFOAM();
  const Scene s = loadScene(sceneFile("dam_break.toml"), {{"foam.cell", "0.0146"}});
  const fs::path dir = outputDir("broken_mesh");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto plan = foam::writeCase(s, dir);
  std::ofstream(dir / "system/blockMeshDict", std::ios::app) << "\nblocks ( hex (0 1 2 3 4 5 6 7) );\n";
  try {
    foam::runCase(dir, s, plan, {1, false});
    FAIL() << "expected a StageError";
  } catch (const foam::StageError& e) {
    const std::string msg = e.what();
    std::cout << msg << "\n";
    EXPECT_EQ(e.stage(), "blockMesh");
    EXPECT_NE(msg.find("blockMesh failed"), std::string::npos) << msg;
    EXPECT_NE(msg.find((dir / "log.blockMesh").string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("simulated time 0 s"), std::string::npos) << msg;
    EXPECT_TRUE(fs::exists(dir / "log.blockMesh"));
  }
  EXPECT_TRUE(fs::exists(dir / "system/controlDict"));  // the partial case stays
}

// Writes the coarse dam-break case, lets `edit` break it, runs it and returns the error.
std::optional<foam::StageError> runBroken(const std::string& name, const std::function<void(const fs::path&)>& edit) {
  const Scene s = loadScene(sceneFile("dam_break.toml"), {{"foam.cell", "0.0146"}});
  const fs::path dir = outputDir(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto plan = foam::writeCase(s, dir);
  edit(dir);
  try {
    foam::runCase(dir, s, plan, {1, false});
  } catch (const foam::StageError& e) {
    return e;
  }
  return std::nullopt;
}

void replaceInFile(const fs::path& file, const std::string& pattern, const std::string& by) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  in.close();
  const std::string text = std::regex_replace(ss.str(), std::regex(pattern), by);
  ASSERT_NE(text, ss.str()) << file << ": " << pattern;
  std::ofstream(file) << text;
}

TEST(FoamRun, NonOrthogonalMeshDivergesWithAClearMessage) {
  MPSV_REQUIRE_OPENFOAM();
  // The known defect of this OpenFOAM build (foam_cases/README.md): one skewed block corner makes every cell
  // non-orthogonal, and interFoam collapses within a few steps.
  const auto e = runBroken("diverging_skewed", [](const fs::path& dir) {
    replaceInFile(dir / "system/blockMeshDict", R"(\(0\.584 0\.584 )", "(0.65 0.584 ");
  });
  ASSERT_TRUE(e.has_value()) << "the skewed mesh ran to the end";
  const std::string msg = e->what();
  std::cout << msg << "\n";
  EXPECT_EQ(e->stage(), "interFoam");
  EXPECT_NE(msg.find("diverged"), std::string::npos) << msg;
  EXPECT_NE(msg.find((outputDir("diverging_skewed") / "log.interFoam").string()), std::string::npos) << msg;
  EXPECT_GT(e->timeReached(), 0.0);
  EXPECT_LT(e->timeReached(), 0.32);
  EXPECT_NE(msg.find(fmt::format("at simulated time {} s", e->timeReached())), std::string::npos) << msg;
}

TEST(FoamRun, CourantBlowUpIsCaughtEvenWhenTheSolverCarriesOn) {
  MPSV_REQUIRE_OPENFOAM();
  // A fixed time step 50 times the scene's: interFoam finishes, at Courant numbers above 100, with garbage.
  const auto e = runBroken("diverging_courant", [](const fs::path& dir) {
    replaceInFile(dir / "system/controlDict", "adjustTimeStep  yes;", "adjustTimeStep  no;");
    replaceInFile(dir / "system/controlDict", "deltaT          [0-9.e-]+;", "deltaT          0.05;");
  });
  ASSERT_TRUE(e.has_value()) << "a Courant number above 100 went unnoticed";
  const std::string msg = e->what();
  EXPECT_EQ(e->stage(), "interFoam");
  EXPECT_NE(msg.find("Courant number blow-up"), std::string::npos) << msg;
  EXPECT_NE(msg.find("log.interFoam"), std::string::npos) << msg;
}

TEST(FoamRun, SigtermStopsTheSolverToo) {
  MPSV_REQUIRE_OPENFOAM();
  // SIGTERM to mpsverify while the scene's solver runs: it passes the signal on, reports the interruption with the
  // simulated time and the log, exits non-zero, and leaves no solver process behind.
  const std::string solver_name = mpsv::loadScene(sceneFile("runup.toml")).foam.solver;
  const fs::path dir = outputDir("interrupted");
  fs::remove_all(dir);
  const fs::path out = outputDir("interrupted.out");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(MPSV_BINARY, MPSV_BINARY, "foam", sceneFile("runup.toml").c_str(), "--out", dir.c_str(), "--set",
          "foam.cell=0.01", "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the solver has taken steps.
  const auto log = dir / ("log." + solver_name);
  for (int k = 0; k < 600; ++k) {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    if (ss.str().find("\nTime = 0.0") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 0);
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string msg = ss.str();
  EXPECT_NE(msg.find("interrupted by signal 15"), std::string::npos) << msg;
  EXPECT_NE(msg.find("log." + solver_name), std::string::npos) << msg;
  // The solver's PID from its log: gone.
  std::ifstream lin(log);
  std::string line;
  long solver = 0;
  while (std::getline(lin, line))
    if (line.rfind("PID", 0) == 0) solver = std::strtol(line.substr(line.find(':') + 1).c_str(), nullptr, 10);
  ASSERT_GT(solver, 0);
  bool gone = false;
  for (int k = 0; k < 50 && !gone; ++k) {
    gone = kill(static_cast<pid_t>(solver), 0) != 0;
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(gone) << solver_name << " (pid " << solver << ") still runs";
  EXPECT_EQ(readJson(dir / "run.json")["status"], "failed");
}

}  // namespace
