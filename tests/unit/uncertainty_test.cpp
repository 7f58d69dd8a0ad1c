// A between-code difference beside the combined numerical uncertainty of a convergence study: a verdict only where
// the study estimates both codes' uncertainty at the resolutions of the compared runs.
#include <gtest/gtest.h>

#include "compare/uncertainty.hpp"

using namespace mpsv::compare;
using nlohmann::json;

namespace {

// A study whose finest runs are MPS l0 = 2.5 mm and interFoam cell = 5 mm, with the given combined uncertainty of
// the final overflow (m2); q_foam = 0.02 m2.
json study(json combined) {
  json ladder_mps = json::array(
      {{{"h", 0.01}, {"value", 0.018}}, {{"h", 0.005}, {"value", 0.019}}, {{"h", 0.0025}, {"value", 0.0195}}});
  json ladder_foam = json::array(
      {{{"h", 0.01}, {"value", 0.021}}, {{"h", 0.007}, {"value", 0.0205}}, {{"h", 0.005}, {"value", 0.02}}});
  return {{"scene", "runup"},
          {"uncertainty",
           {{"per_code",
             {{"mps", {{"overflow_final", {{"ladder", ladder_mps}}}}},
              {"interFoam", {{"overflow_final", {{"ladder", ladder_foam}}}}}}},
            {"between_codes",
             {{"overflow_final",
               {{"mps_finest", 0.0195},
                {"interFoam_finest", 0.02},
                {"difference", -0.0005},
                {"combined_uncertainty", combined},
                {"verdict", "x"}}}}}}}};
}

RunData run(const char* code, const char* key, double size) {
  RunData r;
  r.code = code;
  r.run = {{key, size}};
  return r;
}

Comparison overflowOnly(double relative_difference) {
  Comparison c;
  c.metrics.emplace_back("overflow_final_relative", "mps vs interFoam", relative_difference, 0.05, "test");
  c.metrics.emplace_back("front_rms_relative", "mps vs interFoam", 0.01, 0.015, "no study scalar");
  return c;
}

}  // namespace

TEST(Uncertainty, TheDifferenceIsWithinOrOutsideTheCombinedUncertaintyInTheMetricsUnits) {
  const RunData mps = run("mps", "l0", 0.0025), foam = run("interFoam", "cell", 0.005);
  Comparison within = overflowOnly(0.025);
  attachUncertainty(within, study(0.0006), mps, foam);
  ASSERT_TRUE(within.metrics[0].uncertainty.has_value());
  EXPECT_NEAR(*within.metrics[0].uncertainty, 0.0006 / 0.02, 1e-12);  // relative to q_foam, as the metric is
  EXPECT_EQ(within.metrics[0].withinUncertainty(), true);
  EXPECT_FALSE(within.metrics[1].uncertainty.has_value());  // no study scalar behind it

  Comparison outside = overflowOnly(0.025);
  attachUncertainty(outside, study(0.0002), mps, foam);
  EXPECT_EQ(outside.metrics[0].withinUncertainty(), false);
  const json j = outside.toJson();
  EXPECT_EQ(j["metrics"][0]["within_numerical_uncertainty"], "outside");
  EXPECT_TRUE(j["metrics"][1]["numerical_uncertainty"].is_null());
}

TEST(Uncertainty, NoVerdictForOtherResolutionsOrWithoutAnEstimate) {
  Comparison other = overflowOnly(0.025);
  attachUncertainty(other, study(0.0006), run("mps", "l0", 0.005), run("interFoam", "cell", 0.005));
  EXPECT_FALSE(other.metrics[0].uncertainty.has_value());
  EXPECT_NE(other.metrics[0].uncertainty_note.find("not of these runs"), std::string::npos);

  Comparison none = overflowOnly(0.025);
  attachUncertainty(none, study(nullptr), run("mps", "l0", 0.0025), run("interFoam", "cell", 0.005));
  EXPECT_FALSE(none.metrics[0].uncertainty.has_value());
  EXPECT_NE(none.metrics[0].uncertainty_note.find("no estimate"), std::string::npos);

  Comparison c = overflowOnly(0.025);
  EXPECT_THROW(
      attachUncertainty(c, json{{"scene", "runup"}}, run("mps", "l0", 0.0025), run("interFoam", "cell", 0.005)),
      std::runtime_error);
}

TEST(Uncertainty, WithReplicasASingleRunIsHeldAgainstTheSpreadOfOneRun) {
  // A study with five MPS replicas per rung: the compared runs are single runs, so the one-run uncertainty applies
  // (0.0006 m2 here: within), not that of the finest rung's mean (0.0004 m2: outside).
  json s = study(0.0004);
  auto& b = s["uncertainty"]["between_codes"]["overflow_final"];
  b["combined_uncertainty_one_run"] = 0.0006;
  b["mps_replicas"] = 5;
  Comparison c = overflowOnly(0.025);
  attachUncertainty(c, s, run("mps", "l0", 0.0025), run("interFoam", "cell", 0.005));
  ASSERT_TRUE(c.metrics[0].uncertainty.has_value());
  EXPECT_NEAR(*c.metrics[0].uncertainty, 0.0006 / 0.02, 1e-12);
  EXPECT_EQ(c.metrics[0].withinUncertainty(), true);
  EXPECT_NE(c.metrics[0].uncertainty_note.find("5 MPS replicas"), std::string::npos) << c.metrics[0].uncertainty_note;
}
