// Buchner's impact dam break (scenes/dam_break_impact.toml) through both codes at coarse resolution (MPS H/20,
// interFoam 30 mm cells): the wall pressure pipeline end to end. interFoam meets P1's targets here; MPS at H/20
// does not (its plateau is low and its first impact late, docs/results.md), so the comparison fails, and the test
// asserts that verdict with the numbers behind it.
#include <gtest/gtest.h>

#include "browser_check.hpp"
#include "foam_test_util.hpp"

using namespace mpsv::foamtest;

namespace {

const nlohmann::json& metric(const nlohmann::json& metrics, const std::string& name, const std::string& code,
                             const std::string& probe = "") {
  for (const auto& m : metrics["metrics"])
    if (m["name"] == name && m["code"] == code && m.value("probe", "") == probe) return m;
  throw std::runtime_error(fmt::format("no metric {} {} {}", name, code, probe));
}

int dataRows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  int n = -1;  // the header
  while (std::getline(in, line)) ++n;
  return n;
}

}  // namespace

TEST(Impact, CoarseRunOfBothCodesMeasuresTheWallPressure) {
  MPSV_REQUIRE_OPENFOAM();
  const auto dir = outputDir("impact_coarse");
  const auto r = shell(fmt::format("'{}' verify '{}' --out '{}' --force --quiet --np 2 --set mps.l0=0.03 "
                                   "--set foam.cell=0.03",
                                   MPSV_BINARY, sceneFile("dam_break_impact.toml").string(), dir.string()),
                       fs::path(dir.string() + ".out"));
  const auto m = readJson(dir / "report" / "metrics.json");
  for (const auto& x : m["metrics"])
    if (x.value("probe", "") == "P1")
      std::printf("  %-26s %-18s %8.4g  tolerance %s\n", x["name"].get<std::string>().c_str(),
                  x["code"].get<std::string>().c_str(), x["value"].is_number() ? x["value"].get<double>() : NAN,
                  x["tolerance"].dump().c_str());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_FALSE(m["passed"].get<bool>());

  // interFoam meets P1's targets at 30 mm.
  EXPECT_TRUE(metric(m, "pressure_impact_time", "interFoam", "P1")["pass"].get<bool>());
  EXPECT_TRUE(metric(m, "pressure_plateau_relative", "interFoam", "P1")["pass"].get<bool>());
  // MPS at H/20: the impact is there, late, and the plateau is below interFoam's; the raw signal is far noisier.
  const auto& mps_impact = metric(m, "pressure_impact_time", "mps", "P1");
  ASSERT_TRUE(mps_impact["value"].is_number());
  EXPECT_LT(mps_impact["value"].get<double>(), 1.0);
  EXPECT_GT(metric(m, "pressure_noise", "mps", "P1")["value"].get<double>(),
            3.0 * metric(m, "pressure_noise", "interFoam", "P1")["value"].get<double>());
  for (const char* code : {"mps", "interFoam"}) EXPECT_TRUE(metric(m, "volume_balance", code)["pass"].get<bool>());
  // The informative sensors carry no verdict.
  EXPECT_TRUE(metric(m, "pressure_plateau_relative", "mps", "P2")["tolerance"].is_null());

  // Both codes sampled the sensors at every output time (interFoam from its first step on: p does not exist at 0).
  const int rows = dataRows(dir / "mps" / "series.csv");
  EXPECT_EQ(dataRows(dir / "mps" / "pressure.csv"), rows);
  EXPECT_EQ(dataRows(dir / "foam" / "pressure.csv"), rows - 1);
  const auto foam_run = readJson(dir / "foam" / "run.json");
  EXPECT_LT(foam_run["crosscheck"]["wall_pressure"]["max_abs_difference_whole_faces_pa"].get<double>(), 1.0);
  for (const char* f : {"pressure_P1.png", "pressure_P2.png", "pressure.csv", "report.html"})
    EXPECT_TRUE(fs::exists(dir / "report" / f)) << f;
  // The report as a reader sees it: every figure loads, no error, readable at a phone's width.
  expectReadsInABrowser(dir / "report" / "report.html", "report_impact", 5);
}
