// The fast subset of interFoam's hard cases (tests/hard/foam_hard_test.cpp), in the default suite: the same
// checks (alpha.water in [0, 1] within 1e-6 and the water balance within 0.5 % at every step, the outflow over
// the top counted) on coarse, short versions of the cases.
#include "tests/hard/foam_hard_case.hpp"
#include "tests/hard/foam_still_water.hpp"

using namespace mpsv;
using foamhard::FoamHardCase;

TEST(FoamHardSubset, DamBreakCoarseAtTheCourantExtremes) {
  foamhard::runAndExpect({"subset_foam_dam_break_10", "dam_break.toml", {"foam.cell=0.0146"}});
  foamhard::runAndExpect({"subset_foam_dam_break_10_co0.05",
                          "dam_break.toml",
                          {"foam.cell=0.0146", "foam.max_co=0.05", "foam.max_alpha_co=0.05"}});
  foamhard::runAndExpect({"subset_foam_dam_break_10_co5",
                          "dam_break.toml",
                          {"foam.cell=0.0146", "foam.max_co=5", "foam.max_alpha_co=5", "foam.max_delta_t=1"}});
}

// Impact on the right wall at 0.26 s, the jet up the wall and its fall, to 1 s, in the tall tank.
TEST(FoamHardSubset, DamBreakCoarseImpactAndSloshing) {
  foamhard::runAndExpect({"subset_foam_dam_break_10_slosh_1s",
                          "dam_break.toml",
                          {"foam.cell=0.0146", "time.end=1.0", "time.snapshot=0.1", hard::kTallDamBreakTank}});
}

TEST(FoamHardSubset, StillWaterCoarse) {
  MPSV_REQUIRE_OPENFOAM();
  const FoamHardCase c{"subset_foam_still_water_10mm_2s", "hydrostatic_tank.toml", {"foam.cell=0.01", "time.end=2.0"}};
  const auto r = foamhard::runFoamHardCase(c);
  ASSERT_TRUE(r.ok()) << r.output;
  const Scene scene = foamhard::loadCase(c);
  const auto bed = foamhard::bedPressure(r.dir, scene, scene.time.end - 1.0);
  const double speed = foamhard::maxWaterSpeed(r.dir);
  std::printf(
      "%s: bed pressure %+.2e relative to hydrostatic (%d cells x %d snapshots); max |U| in the water %.3g m/s\n",
      c.name.c_str(), bed.relative_error, bed.cells, bed.times, speed);
  foamhard::record(c, r);
  foamhard::expectBoundedAndConserved(c, r);
  EXPECT_GE(bed.times, 10);
  EXPECT_LT(std::abs(bed.relative_error), 0.02);
  EXPECT_LT(speed, 0.01);
}

// The violent run-up over the crest, coarse (20 mm) and short (to 1.5 s: the overflow into the reservoir has
// begun, and splashes leave over the top of the walls).
TEST(FoamHardSubset, RunupOverTheCrestH020Coarse) {
  foamhard::runAndExpect(
      {"subset_foam_runup_crest_H0.20_20mm", "runup.toml", {"column.height=0.2", "foam.cell=0.02", "time.end=1.5"}});
}

// Still water over the staircase slope and in the pit, short (the hard case runs 10 s).
TEST(FoamHardSubset, StillWaterOverTheSlopeShort) {
  MPSV_REQUIRE_OPENFOAM();
  const FoamHardCase c{"subset_foam_still_water_slope_0.5s", "still_water_slope.toml", {"time.end=0.5"}};
  const auto r = foamhard::runFoamHardCase(c);
  const double speed = r.ok() ? foamhard::maxWaterSpeed(r.dir) : NAN;
  std::printf("%s: max |U| in the water %.3g m/s\n", c.name.c_str(), speed);
  foamhard::record(c, r);
  foamhard::expectBoundedAndConserved(c, r);
  EXPECT_LT(speed, 0.01);
}
