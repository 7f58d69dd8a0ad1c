// Run-up convergence of both codes (label long; CI excludes it; hours): `mpsverify study-cost` on the pure-water
// run-up at H = 0.05 and 0.10 m, MPS over three spacings and the cell code at 10, 7 and 5 mm. Each code's final
// overflow must have a grid-convergence estimate (Celik et al. 2008), and the two extrapolated overflows must lie
// within 5 % of each other. At H = 0.10 m MPS runs 5, 2.5 and 1.25 mm: its 10-5-2.5 mm ladder converges too slowly
// for an estimate (docs/results.md 12.3). The tables are in docs/results.md, section 12.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/foam/foam_test_util.hpp"

namespace {
using namespace mpsv::foamtest;
namespace fs = std::filesystem;

void expectConvergedAndAgreeing(double height, const std::string& mps_levels) {
  const fs::path dir = outputDir(fmt::format("runup_convergence_H{}", height));
  const auto r = shell(fmt::format("'{}' study-cost '{}' --set column.height={} --mps-levels {} "
                                   "--foam-levels 0.01,0.007,0.005 --threads 2 --np 2 --out '{}'",
                                   MPSV_BINARY, sceneFile("runup.toml").string(), height, mps_levels, dir.string()),
                       fs::path(dir.string() + ".out"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::cout << r.output;
  const auto cost = readJson(dir / "cost.json");
  const auto& per_code = cost["uncertainty"]["per_code"];
  const double q0 = 0.4 * height;
  double extrapolated[2] = {NAN, NAN};
  int k = 0;
  for (const std::string code : {"mps", "interFoam"}) {
    const auto& g = per_code[code]["overflow_final"];
    std::cout << fmt::format("H = {} m, {}: {}, p = {}, extrapolated q/q0 = {}, GCI_fine = {}\n", height, code,
                             g["convergence"].get<std::string>(), g["order"].dump(),
                             g["phi_ext21"].is_number() ? fmt::format("{:.4f}", g["phi_ext21"].get<double>() / q0)
                                                        : std::string("none"),
                             g["gci_fine21"].dump());
    EXPECT_TRUE(g["has_estimate"].get<bool>()) << code << ": " << g["message"].get<std::string>();
    if (g["phi_ext21"].is_number()) extrapolated[k] = g["phi_ext21"].get<double>();
    ++k;
  }
  ASSERT_TRUE(std::isfinite(extrapolated[0]) && std::isfinite(extrapolated[1]));
  EXPECT_LE(std::abs(extrapolated[0] - extrapolated[1]) / extrapolated[1], 0.05)
      << "extrapolated overflow: MPS " << extrapolated[0] << " m2, cell code " << extrapolated[1] << " m2";
}

TEST(RunupConvergence, ExtrapolatedOverflowsAgreeWithinFivePercentAtH005) {
  MPSV_REQUIRE_OPENFOAM();
  expectConvergedAndAgreeing(0.05, "0.01,0.005,0.0025");
}

TEST(RunupConvergence, ExtrapolatedOverflowsAgreeWithinFivePercentAtH010) {
  MPSV_REQUIRE_OPENFOAM();
  expectConvergedAndAgreeing(0.10, "0.005,0.0025,0.00125");
}

}  // namespace
