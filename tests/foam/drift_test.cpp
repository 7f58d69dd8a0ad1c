// Baselines and drift (compare/baseline.hpp) end to end: a verify run with its JUnit file, a baseline saved from
// it, a rerun on one thread that is not drift, 2 % more gravity in MPS that is drift while it still passes the
// fixed tolerances, and baselines of another scene or resolution refused before anything is written.
#include <gtest/gtest.h>

#include <algorithm>

#include "foam_test_util.hpp"

using namespace mpsv::foamtest;

namespace {

constexpr const char* kCoarse = "--set mps.l0=0.0073 --set foam.cell=0.0073 --set mps.pressure_source.scheme=pnd";

CommandResult mpsverify(const std::string& args, const fs::path& capture) {
  return shell(fmt::format("'{}' {}", MPSV_BINARY, args), capture);
}

std::string compareArgs(const fs::path& mps, const fs::path& foam, const fs::path& out, const std::string& extra) {
  return fmt::format("compare --scene '{}' {} --mps '{}' --foam '{}' --out '{}' --force {}",
                     sceneFile("dam_break.toml").string(), kCoarse, mps.string(), foam.string(), out.string(), extra);
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

const nlohmann::json* findDrift(const nlohmann::json& metrics, const std::string& name, const std::string& code) {
  for (const auto& q : metrics["baseline"]["quantities"])
    if (q["name"] == name && q["code"] == code) return &q;
  return nullptr;
}

}  // namespace

TEST(Drift, TwoPercentGravityIsDriftAndAnotherThreadCountIsNot) {
  MPSV_REQUIRE_OPENFOAM();
  const auto dir = outputDir("drift");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto verify = mpsverify(
      fmt::format("verify '{}' {} --out '{}' --force --quiet --junit '{}'", sceneFile("dam_break.toml").string(),
                  kCoarse, (dir / "verify").string(), (dir / "verify.xml").string()),
      dir / "verify.out");
  ASSERT_EQ(verify.status, 0) << verify.output;
  const std::string junit = slurp(dir / "verify.xml");
  const auto metrics = readJson(dir / "verify" / "report" / "metrics.json")["metrics"];
  EXPECT_EQ(count(junit, "<testcase "), static_cast<int>(metrics.size()));
  EXPECT_EQ(count(junit, "<failure "), 0);

  const auto save = mpsverify(
      fmt::format("baseline save '{}' --to '{}'", (dir / "verify").string(), (dir / "baseline.json").string()),
      dir / "save.out");
  ASSERT_EQ(save.status, 0) << save.output;
  const fs::path foam = dir / "verify" / "foam", baseline = dir / "baseline.json";

  // One thread instead of all: MPS results do not depend on the thread count, so nothing moves.
  const auto one = shell(fmt::format("OMP_NUM_THREADS=1 '{}' mps '{}' {} --out '{}' --force --quiet", MPSV_BINARY,
                                     sceneFile("dam_break.toml").string(), kCoarse, (dir / "mps_one_thread").string()),
                         dir / "mps_one_thread.out");
  ASSERT_EQ(one.status, 0) << one.output;
  const auto same =
      mpsverify(compareArgs(dir / "mps_one_thread", foam, dir / "same", "--baseline '" + baseline.string() + "'"),
                dir / "same.out");
  EXPECT_EQ(same.status, 0) << same.output;
  EXPECT_EQ(readJson(dir / "same" / "metrics.json")["baseline"]["failures"], 0);

  // 2 % more gravity in MPS alone (a defect in one code): every fixed tolerance still passes, the baseline sees it.
  const auto heavy =
      mpsverify(fmt::format("mps '{}' {} --set 'physics.gravity=[0.0, -10.0062]' --out '{}' --force --quiet",
                            sceneFile("dam_break.toml").string(), kCoarse, (dir / "mps_heavy").string()),
                dir / "mps_heavy.out");
  ASSERT_EQ(heavy.status, 0) << heavy.output;
  const auto drifted = mpsverify(
      compareArgs(dir / "mps_heavy", foam, dir / "heavy",
                  fmt::format("--baseline '{}' --junit '{}' --force", baseline.string(), (dir / "heavy.xml").string())),
      dir / "heavy.out");
  EXPECT_EQ(drifted.status, 1) << drifted.output;
  const auto m = readJson(dir / "heavy" / "metrics.json");
  EXPECT_TRUE(m["passed"].get<bool>()) << "the fixed tolerances should still pass";
  const auto* arrival = findDrift(m, "front_arrival_mean", "mps");
  ASSERT_NE(arrival, nullptr);
  EXPECT_EQ((*arrival)["state"], "drift");
  std::printf("2 %% gravity: front_arrival_mean (mps) %.4f -> %.4f, allowed change %.2g; %d quantities drifted\n",
              (*arrival)["baseline"].get<double>(), (*arrival)["now"].get<double>(),
              (*arrival)["allowed"].get<double>(), m["baseline"]["failures"].get<int>());
  const auto* foam_arrival = findDrift(m, "front_arrival_mean", "interFoam");
  ASSERT_NE(foam_arrival, nullptr);
  EXPECT_EQ((*foam_arrival)["state"], "unchanged");
  EXPECT_GE(count(slurp(dir / "heavy.xml"), "type=\"drift\""), 1);
  EXPECT_NE(drifted.output.find("DRIFT front_arrival_mean (mps)"), std::string::npos) << drifted.output;

  // The history of the three points: the baseline, the rerun and the heavier run, oldest first.
  const auto history =
      mpsverify(fmt::format("history '{}' '{}' '{}' --out '{}' --force", baseline.string(), (dir / "same").string(),
                            (dir / "heavy").string(), (dir / "history").string()),
                dir / "history.out");
  ASSERT_EQ(history.status, 0) << history.output;
  const std::string table = slurp(dir / "history" / "history.csv");
  const auto row = table.find("\"front_arrival_mean\",\"mps\"");
  ASSERT_NE(row, std::string::npos) << table;
  EXPECT_EQ(
      std::count(table.begin() + static_cast<long>(row), table.begin() + static_cast<long>(table.find('\n', row)), ','),
      5);  // name, code, probe and three points
  EXPECT_TRUE(fs::exists(dir / "history" / "history_front_arrival_mean.png"));

  // A baseline of another resolution, or of another scene, is refused and nothing is written.
  auto doctored = readJson(baseline);
  doctored["mps_l0"] = 0.00365;
  std::ofstream(dir / "other_l0.json") << doctored.dump();
  const auto other_l0 = mpsverify(compareArgs(dir / "mps_one_thread", foam, dir / "refused_l0",
                                              "--baseline '" + (dir / "other_l0.json").string() + "'"),
                                  dir / "refused_l0.out");
  EXPECT_NE(other_l0.status, 0);
  EXPECT_NE(other_l0.output.find("a baseline at mps.l0 = 0.00365"), std::string::npos) << other_l0.output;
  EXPECT_FALSE(fs::exists(dir / "refused_l0"));
  doctored = readJson(baseline);
  doctored["scene"] = "runup";
  std::ofstream(dir / "other_scene.json") << doctored.dump();
  const auto other_scene = mpsverify(compareArgs(dir / "mps_one_thread", foam, dir / "refused_scene",
                                                 "--baseline '" + (dir / "other_scene.json").string() + "'"),
                                     dir / "refused_scene.out");
  EXPECT_NE(other_scene.status, 0);
  EXPECT_NE(other_scene.output.find("a baseline of scene 'runup', not of 'dam_break'"), std::string::npos)
      << other_scene.output;
  EXPECT_FALSE(fs::exists(dir / "refused_scene"));
}
