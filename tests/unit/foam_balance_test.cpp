// The alpha bounds and the water balance (foam_cases/balance.hpp) on function-object files written by hand in
// OpenFOAM v1912's layout: the outflow is integrated with each step's own deltaT, and a loss that the outflow
// does not explain shows in the balance.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "foam_cases/balance.hpp"
#include "tests/fresh_test_dir.hpp"

namespace fs = std::filesystem;
using namespace mpsv;

namespace {

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// A case with three steps (t = 0.1, 0.3, 0.4: deltaT 0.1, 0.2, 0.1) on a mesh 0.5 m deep; V0 = 2 m2 per unit
// width (1 m3). 0.05 m3/s leaves during the second step (0.01 m3) and the mesh holds 0.99 m3 after it.
fs::path syntheticCase(const std::string& name, double last_volume,
                       const std::string& outflow_rows = "0.1\t0.0\n0.3\t0.05\n0.4\t0.0\n") {
  const fs::path dir = mpsv::testing::freshTestDir(name);
  write(dir / "postProcessing/alphaBounds/0/fieldMinMax.dat",
        "# Field minima and maxima\n# Time          \tmin(alpha.water)\tmax(alpha.water)\n"
        "0.1\t0.00000000e+00\t1.00000000e+00\n0.3\t-2.5e-07\t1.00000001e+00\n0.4\t-1e-09\t1.0000004e+00\n");
  write(dir / "postProcessing/waterVolume/0/volFieldValue.dat",
        "# Region        : all region0\n# Time          \tvolIntegrate(alpha.water)\n"
        "0.1\t1.0\n0.3\t0.99\n0.4\t" +
            std::to_string(last_volume) + "\n");
  write(dir / "postProcessing/atmosphereOutflow/0/surfaceFieldValue.dat",
        "# Region type : patch atmosphere\n# Time          \tsum(alphaPhi0.water)\n" + outflow_rows);
  return dir;
}

}  // namespace

TEST(FoamBalance, AlphaBoundsAreTheExtremesOverAllSteps) {
  const auto b = foam::readAlphaBounds(syntheticCase("bounds", 0.99));
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->steps, 3);
  EXPECT_DOUBLE_EQ(b->min, -2.5e-7);
  EXPECT_DOUBLE_EQ(b->min_time, 0.3);
  EXPECT_DOUBLE_EQ(b->max, 1.0000004);
  EXPECT_DOUBLE_EQ(b->max_time, 0.4);
  EXPECT_NEAR(b->overshoot(), 4e-7, 1e-15);
}

TEST(FoamBalance, OutflowOverTheTopClosesTheBalance) {
  const auto w = foam::readWaterBalance(syntheticCase("closed", 0.99), 2.0, 0.5);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->steps, 3);
  EXPECT_NEAR(w->outflow, 0.02, 1e-15);  // 0.05 m3/s x 0.2 s / 0.5 m
  EXPECT_NEAR(w->outflow_fraction, 0.01, 1e-15);
  EXPECT_NEAR(w->max_change, 0.01, 1e-15);  // the mesh alone lost 1 %
  EXPECT_NEAR(w->max_error, 0.0, 1e-15);    // all of it over the top
  EXPECT_DOUBLE_EQ(w->inflow, 0.0);
}

// isoAdvector's flux is the volume that crossed each face in the step (dVf_): summed as it is.
TEST(FoamBalance, OutflowAsVolumePerStepIsSummedWithoutTheStep) {
  const auto w = foam::readWaterBalance(syntheticCase("per_step", 0.99, "0.1\t0.0\n0.3\t0.01\n0.4\t0.0\n"), 2.0, 0.5,
                                        /*flux_is_volume_per_step=*/true);
  ASSERT_TRUE(w.has_value());
  EXPECT_NEAR(w->outflow, 0.02, 1e-15);  // 0.01 m3 / 0.5 m
  EXPECT_NEAR(w->max_error, 0.0, 1e-15);
}

TEST(FoamBalance, ALossTheOutflowDoesNotExplainShows) {
  const auto w = foam::readWaterBalance(syntheticCase("leak", 0.985), 2.0, 0.5);
  ASSERT_TRUE(w.has_value());
  EXPECT_NEAR(w->final_error, -0.005, 1e-12);  // 0.005 m3 of 1 m3 gone at the last step
  EXPECT_NEAR(w->max_error, 0.005, 1e-12);
}

TEST(FoamBalance, MissingFunctionObjectsGiveNothing) {
  const fs::path dir = mpsv::testing::freshTestDir();
  EXPECT_FALSE(foam::readAlphaBounds(dir).has_value());
  EXPECT_FALSE(foam::readWaterBalance(dir, 1.0, 0.1).has_value());
}
