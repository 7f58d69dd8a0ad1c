// Drift against a baseline (compare/baseline.hpp): the relative rule, a metric's own absolute tolerance, quantities
// missing from the run or added to it, and the baseline file's round trip.
#include <gtest/gtest.h>

#include "compare/baseline.hpp"

using namespace mpsv;
using namespace mpsv::compare;

namespace {

Baseline baseline() {
  Baseline b;
  b.scene = "dam_break";
  b.mps_l0 = 0.0073;
  b.foam_cell = 0.0073;
  b.quantities = {{"front_arrival_mean", "mps", "", 0.20},
                  {"front_rms_relative", "mps vs interFoam", "", 0.010},
                  {"pressure_rms", "mps", "P1", 0.15}};
  return b;
}

const DriftEntry& entry(const DriftReport& r, const std::string& name) {
  for (const auto& e : r.entries)
    if (e.baseline.name == name) return e;
  throw std::logic_error("no entry " + name);
}

}  // namespace

TEST(Drift, RelativeRuleAndAbsoluteOverride) {
  DriftTolerances tol;
  tol.relative = 0.01;
  tol.absolute["front_rms_relative"] = 0.005;
  const std::vector<Quantity> now = {{"front_arrival_mean", "mps", "", 0.2019},              // +0.95 %: within 1 %
                                     {"front_rms_relative", "mps vs interFoam", "", 0.014},  // +0.004 < 0.005
                                     {"pressure_rms", "mps", "P1", 0.1520}};                 // +1.3 %: drift
  const DriftReport r = checkDrift(baseline(), now, tol);
  EXPECT_TRUE(entry(r, "front_arrival_mean").pass());
  EXPECT_NEAR(entry(r, "front_arrival_mean").allowed, 0.002, 1e-15);
  EXPECT_TRUE(entry(r, "front_rms_relative").pass());
  EXPECT_DOUBLE_EQ(entry(r, "front_rms_relative").allowed, 0.005);
  EXPECT_FALSE(entry(r, "pressure_rms").pass());
  EXPECT_EQ(r.failures(), 1);
  EXPECT_FALSE(r.passed());
}

TEST(Drift, AQuantityMissingFromTheRunIsDriftOneAddedIsNot) {
  const std::vector<Quantity> now = {{"front_arrival_mean", "mps", "", 0.20},
                                     {"front_rms_relative", "mps vs interFoam", "", 0.010},
                                     {"pressure_rms", "mps", "P2", 0.15}};  // P1 gone, P2 new
  const DriftReport r = checkDrift(baseline(), now, DriftTolerances{});
  EXPECT_EQ(r.failures(), 1);
  int added = 0, missing = 0;
  for (const auto& e : r.entries) {
    added += e.added;
    missing += e.missing;
  }
  EXPECT_EQ(added, 1);
  EXPECT_EQ(missing, 1);
  const auto json = r.toJson();
  EXPECT_EQ(json["failures"], 1);
}

TEST(Drift, TheBaselineFileRoundTripsAndAForeignFileIsRefused) {
  const Baseline b = baseline();
  const Baseline back = Baseline::fromJson(b.toJson(), "b.json");
  EXPECT_EQ(back.scene, b.scene);
  ASSERT_EQ(back.quantities.size(), b.quantities.size());
  EXPECT_EQ(back.quantities[2].probe, "P1");
  EXPECT_EQ(back.quantities[2].value, 0.15);
  try {
    Baseline::fromJson(nlohmann::json{{"metrics", nlohmann::json::array()}}, "metrics.json");
    FAIL() << "a metrics file was taken for a baseline";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("metrics.json: not a baseline"), std::string::npos) << e.what();
  }
}
