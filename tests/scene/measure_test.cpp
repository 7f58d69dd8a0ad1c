// `mpsverify measure`: another code's particles measured with this suite's definitions. The MPS solver's own
// snapshots of a coarse dam break, handed over as a particle CSV, give the series that the solver wrote itself;
// bad input is refused naming the file and what was expected, and an existing output is kept without --force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "compare/series.hpp"
#include "tests/fresh_test_dir.hpp"
#include "scene_test_util.hpp"

namespace fs = std::filesystem;
using namespace mpsv;

namespace {

struct Result {
  int status;
  std::string output;
};

Result run(const std::string& args) {
  const std::string command = std::string(MPSV_BINARY) + " " + args + " 2>&1";
  Result r{0, ""};
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  return r;
}

// The x, y of every point of one of the solver's ASCII VTU snapshots (fluid particles only).
std::vector<std::pair<double, double>> vtuPoints(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const auto begin = s.find('>', s.find("<DataArray", s.find("<Points>"))) + 1;
  const auto end = s.find("</DataArray>", begin);
  std::istringstream points(s.substr(begin, end - begin));
  std::vector<std::pair<double, double>> out;
  double x, y, z;
  while (points >> x >> y >> z) out.emplace_back(x, y);
  return out;
}

}  // namespace

TEST(Measure, TheSolversOwnSnapshotsGiveItsOwnSeries) {
  const fs::path out_dir = mpsv::testing::freshTestDir();
  // One snapshot per series row, so that every row can be measured again from the particles.
  const fs::path mps = out_dir / "mps";
  const auto r = run("mps " + test::sceneFile("dam_break.toml").string() + " --out " + mps.string() +
                     " --set mps.l0=0.0146 --set time.end=0.1 --set time.output=0.01 --set time.snapshot=0.01 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;

  const fs::path csv = out_dir / "particles.csv";
  {
    std::ofstream out(csv);
    out << "t,x,y\n";
    std::ifstream pvd(mps / "particles.pvd");
    std::string line;
    const std::regex entry(R"re(timestep="([^"]+)".*file="([^"]+)")re");
    std::smatch m;
    while (std::getline(pvd, line))
      if (std::regex_search(line, m, entry))
        for (const auto& [x, y] : vtuPoints(mps / m[2].str())) out << m[1].str() << ',' << x << ',' << y << '\n';
  }
  const fs::path measured = out_dir / "measured";
  const auto m = run("measure " + test::sceneFile("dam_break.toml").string() + " --particles " + csv.string() +
                     " --l0 0.0146 --code other --wall-seconds 1.5 --out " + measured.string());
  ASSERT_EQ(m.status, 0) << m.output;

  const auto own = compare::readCsv(mps / "series.csv");
  const auto again = compare::readCsv(measured / "series.csv");
  ASSERT_EQ(again.rows(), own.rows());
  ASSERT_EQ(again.rows(), 11u);  // t = 0, 0.01, ..., 0.1
  for (std::size_t k = 0; k < own.rows(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(again.at("t")[k], own.at("t")[k], 1e-9);
    // Both written to six digits from the same positions (the snapshot's to nine).
    EXPECT_NEAR(again.at("front_x")[k], own.at("front_x")[k], 1e-5);
    EXPECT_NEAR(again.at("height_left")[k], own.at("height_left")[k], 1e-5);
    EXPECT_NEAR(again.at("fluid_volume")[k], own.at("fluid_volume")[k], 1e-9);
  }
  EXPECT_GT(again.at("front_x").back(), again.at("front_x").front());  // the front has moved

  std::ifstream run_file(measured / "run.json");
  const auto run_json = nlohmann::json::parse(run_file);
  EXPECT_EQ(run_json["code"], "other");
  EXPECT_EQ(run_json["status"], "completed");
  EXPECT_DOUBLE_EQ(run_json["wall_seconds"].get<double>(), 1.5);
  EXPECT_EQ(run_json["outputs"], 11);

  // `metrics` reads the measured run like any other: the front against Martin & Moyce.
  const auto metrics =
      run("metrics --scene " + test::sceneFile("dam_break.toml").string() + " --run " + measured.string());
  ASSERT_EQ(metrics.status, 0) << metrics.output;
  EXPECT_NE(metrics.output.find("front_arrival"), std::string::npos) << metrics.output;

  // An existing output directory is kept without --force.
  const auto again_without_force = run("measure " + test::sceneFile("dam_break.toml").string() + " --particles " +
                                       csv.string() + " --l0 0.0146 --out " + measured.string());
  EXPECT_NE(again_without_force.status, 0);
  EXPECT_NE(again_without_force.output.find("--force"), std::string::npos) << again_without_force.output;
  EXPECT_TRUE(fs::exists(measured / "series.csv"));
}

TEST(Measure, BadInputNamesTheFileAndWhatWasExpected) {
  const fs::path out_dir = mpsv::testing::freshTestDir();
  const fs::path no_y = out_dir / "no_y.csv";
  std::ofstream(no_y) << "t,x\n0,0.1\n";
  const auto missing = run("measure " + test::sceneFile("dam_break.toml").string() + " --particles " + no_y.string() +
                           " --l0 0.01 --out " + (out_dir / "bad1").string());
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.output.find(no_y.string()), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("'y'"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(out_dir / "bad1"));

  const fs::path backwards = out_dir / "backwards.csv";
  std::ofstream(backwards) << "t,x,y\n0.1,0.1,0.1\n0.0,0.1,0.1\n";
  const auto order = run("measure " + test::sceneFile("dam_break.toml").string() + " --particles " +
                         backwards.string() + " --l0 0.01 --out " + (out_dir / "bad2").string());
  EXPECT_NE(order.status, 0);
  EXPECT_NE(order.output.find("non-decreasing"), std::string::npos) << order.output;
  EXPECT_FALSE(fs::exists(out_dir / "bad2"));

  const auto spacing = run("measure " + test::sceneFile("dam_break.toml").string() + " --particles " +
                           backwards.string() + " --l0 0 --out " + (out_dir / "bad3").string());
  EXPECT_NE(spacing.status, 0);
  EXPECT_NE(spacing.output.find("--l0"), std::string::npos) << spacing.output;
}
