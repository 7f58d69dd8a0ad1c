// Wall pressure sensors in interFoam: still water in the tank of scenes/hydrostatic_tank.toml (10 mm cells, 0.5 s)
// with a sensor on the left wall under water, one on the right wall above it and one on the bed. pressure.csv
// against rho g d and 0, against OpenFOAM's own areaAverage of p on the sensors' face zones, and the decomposed case
// (processor*/) read like the reconstructed one. The case runs on 2 processes, so that both readings come from one run.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "compare/series.hpp"
#include "foam_cases/case_writer.hpp"
#include "foam_cases/pressure_series.hpp"
#include "foam_cases/runner.hpp"
#include "scene/output_contract.hpp"
#include "tests/foam/foam_test_util.hpp"

namespace {
using namespace mpsv;
using namespace mpsv::foamtest;
namespace fs = std::filesystem;

// The wet sensor covers two whole wall faces, centred 0.06 m below the level (0.1 m); the dry one four faces
// in the air; the bed sensor two whole faces and two in part, and none of the side walls'.
constexpr const char* kSensors = R"(
[[probes.pressure]]
name = "wet"
from = [0.0, 0.03]
to = [0.0, 0.05]

[[probes.pressure]]
name = "dry"
from = [0.2, 0.15]
to = [0.2, 0.19]

[[probes.pressure]]
name = "bed"
from = [0.052, 0.0]
to = [0.087, 0.0]
)";
constexpr double kWetDepth = 0.06;

// The tank scene with the two sensors, written beside the case.
Scene sensorScene(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path file = dir.string() + ".toml";
  std::ofstream(file) << slurp(sceneFile("hydrostatic_tank.toml")) << kSensors;
  return loadScene(file,
                   {parseOverride("foam.cell=0.01"), parseOverride("time.end=0.5"), parseOverride("time.output=0.05")});
}

// The face count in the header of a surfaceFieldValue output ("# Faces : N").
int zoneFaces(const fs::path& case_dir, const std::string& object) {
  const std::string text = slurp(case_dir / "postProcessing" / object / "0" / "surfaceFieldValue.dat");
  std::smatch m;
  static const std::regex faces(R"(# Faces\s*:\s*([0-9]+))");
  return std::regex_search(text, m, faces) ? std::stoi(m[1]) : -1;
}

TEST(FoamPressureSensors, CaseHasTheZonesAndTheFunctionObjects) {
  const fs::path dir = outputDir("pressure_sensors_case");
  fs::remove_all(dir);
  const Scene s = sensorScene(dir);
  foam::writeCase(s, dir);
  const std::string control = slurp(dir / "system/controlDict");
  EXPECT_NE(control.find("objects         (alpha.water U p);"), std::string::npos) << control;
  EXPECT_NE(control.find("pressure_wet"), std::string::npos);
  EXPECT_NE(control.find("name            sensor_dry;"), std::string::npos);
  EXPECT_NE(control.find("regionType      faceZone;"), std::string::npos);
  EXPECT_NE(control.find(foam::kAtmospherePressure), std::string::npos);
  const std::string zones = slurp(dir / "system/topoSetDict.sensors");
  EXPECT_NE(zones.find("Sensor wet: from (0 0.03) to (0 0.05), 2 wall faces."), std::string::npos) << zones;
  EXPECT_NE(zones.find("Sensor dry: from (0.2 0.15) to (0.2 0.19), 4 wall faces."), std::string::npos) << zones;
  // One box of half a cell around each face centre: (0, 0.035) is the wet sensor's lower face.
  EXPECT_NE(zones.find("(-0.0025 0.0325 0.0025) (0.0025 0.0375 0.0075)"), std::string::npos) << zones;
  EXPECT_NE(zones.find("source  setToFaceZone;"), std::string::npos);
}

TEST(FoamPressureSensors, ASensorThatCoversNoWallFaceNamesTheKey) {
  const fs::path dir = outputDir("pressure_sensors_off_wall");
  fs::remove_all(dir);
  Scene s = sensorScene(dir);
  PressureSensor inside;  // in the middle of the tank: the parser refuses it, the mesh check is the last guard
  inside.name = "inside";
  inside.from = {0.1, 0.05};
  inside.to = {0.1, 0.07};
  s.probes.pressure.push_back(inside);
  try {
    foam::planMesh(s);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(s.file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("key 'probes.pressure' (sensor 'inside'"), std::string::npos) << what;
    EXPECT_NE(what.find("at least one wall face of the interFoam mesh"), std::string::npos) << what;
  }
}

TEST(FoamPressureSensors, StillWaterReadsHydrostaticAndAgreesWithTheFunctionObjects) {
  MPSV_REQUIRE_OPENFOAM();
  if (!onPath("mpirun") || !onPath("decomposePar")) GTEST_SKIP() << "mpirun or decomposePar is not installed";
  const fs::path dir = outputDir("pressure_sensors_tank");
  fs::remove_all(dir);
  const Scene s = sensorScene(dir);
  const auto plan = foam::writeCase(s, dir, {2});
  foam::runCase(dir, s, plan, {2, false});

  const auto cc = foam::writePressureSeries(dir, s);
  const auto csv = compare::readCsv(dir / contract::kPressureFile).columns;
  for (const char* name : {"t", "wet", "dry", "bed"}) ASSERT_EQ(csv.count(name), 1u) << name;
  const double rho = s.water.density, g = std::hypot(s.gravity.x, s.gravity.y), depth = s.pools.at(0).level;
  const double wet = csv.at("wet").back(), dry = csv.at("dry").back(), bed = csv.at("bed").back();
  const double hydrostatic = rho * g * kWetDepth, rho_g_h = rho * g * depth;
  const auto& bed_check = cc["sensors"]["bed"];
  std::printf(
      "wet sensor %.3f Pa against rho g d = %.3f Pa (%+.3e); bed sensor %.3f Pa against rho g H = %.3f Pa (%+.3e); "
      "dry sensor %.4f Pa (%.2e rho g H)\nfunction objects against pressure.csv: %.3e Pa at %d times (bed, %d of %d "
      "faces partly covered: %.3e Pa, whole faces %.3e Pa)\n",
      wet, hydrostatic, wet / hydrostatic - 1.0, bed, rho_g_h, bed / rho_g_h - 1.0, dry, dry / rho_g_h,
      cc["max_abs_difference_pa"].get<double>(), cc["times_matched"].get<int>(),
      bed_check["partly_covered_faces"].get<int>(), bed_check["faces"].get<int>(),
      bed_check["max_abs_difference_pa"].get<double>(), bed_check["max_abs_difference_whole_faces_pa"].get<double>());
  EXPECT_NEAR(csv.at("t").back(), s.time.end, 1e-9);
  EXPECT_EQ(csv.at("t").size(), 10u);  // every output time after the start
  EXPECT_NEAR(wet, hydrostatic, 0.02 * hydrostatic);
  EXPECT_NEAR(bed, rho_g_h, 0.02 * rho_g_h);
  EXPECT_NEAR(dry, 0.0, 0.005 * rho_g_h);

  // OpenFOAM's areaAverage over the face zones (exactly the covered faces) against pressure.csv.
  EXPECT_EQ(zoneFaces(dir, "pressure_wet"), 2);
  EXPECT_EQ(zoneFaces(dir, "pressure_dry"), 4);
  EXPECT_EQ(zoneFaces(dir, "pressure_bed"), 4);
  EXPECT_EQ(bed_check["faces"].get<int>(), 4);
  EXPECT_EQ(bed_check["partly_covered_faces"].get<int>(), 2);
  EXPECT_EQ(cc["times_matched"].get<int>(), 10);
  EXPECT_LT(cc["max_abs_difference_pa"].get<double>(), 1e-5 * rho_g_h) << cc.dump(2);
  EXPECT_LT(cc["max_abs_difference_whole_faces_pa"].get<double>(), 1e-5 * rho_g_h) << cc.dump(2);

  // The processor directories alone give the same readings.
  const fs::path parts = outputDir("pressure_sensors_tank_processors");
  fs::remove_all(parts);
  fs::create_directories(parts);
  static const std::regex time_dir(R"([0-9.eE+-]+)");
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, time_dir) && name != "0") continue;
    fs::copy(e.path(), parts / name, fs::copy_options::recursive);
  }
  const auto a = foam::extractPressureSeries(dir, s).rows;
  const auto b = foam::extractPressureSeries(parts, s).rows;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_DOUBLE_EQ(a[k].t, b[k].t);
    for (std::size_t i = 0; i < a[k].gauge.size(); ++i)
      EXPECT_NEAR(a[k].gauge[i], b[k].gauge[i], 1e-9 * rho_g_h) << "t = " << a[k].t << ", sensor " << i;
  }
}

}  // namespace
