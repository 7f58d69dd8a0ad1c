// The run-up convergence check of tests/long and tests/open: `mpsverify study-cost` on the pure-water run-up at
// one column height, MPS over the given spacings (each rung `replicas` times, the later ones from a jittered start)
// and the cell code at 10, 7 and 5 mm; each code's final overflow must have a grid-convergence estimate (Celik et
// al. 2008) and the two extrapolated overflows must lie within 5 % of each other. Prints both codes' order,
// extrapolated q/q0 (with the replicas' bootstrap range) and GCI. `sets` adds scene overrides (--set KEY=VALUE ...),
// `tag` names their study directory.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/foam/foam_test_util.hpp"

namespace mpsv::foamtest {

inline void expectRunupConvergedAndAgreeing(double height, const std::string& mps_levels, int replicas,
                                            const std::string& sets = "", const std::string& tag = "") {
  namespace fs = std::filesystem;
  const fs::path dir = outputDir(fmt::format("runup_convergence_H{}{}", height, tag));
  const auto r = shell(
      fmt::format("'{}' study-cost '{}' --set column.height={} {} --mps-levels {} --mps-replicas {} "
                  "--foam-levels 0.01,0.007,0.005 --threads 2 --np 2 --out '{}'",
                  MPSV_BINARY, sceneFile("runup.toml").string(), height, sets, mps_levels, replicas, dir.string()),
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
    const nlohmann::json& range = g["extrapolated_range"];
    std::cout << fmt::format(
        "H = {} m, {}: {}, p = {}, extrapolated q/q0 = {}{}, GCI_fine = {}\n", height, code,
        g["convergence"].get<std::string>(), g["order"].dump(),
        g["phi_ext21"].is_number() ? fmt::format("{:.4f}", g["phi_ext21"].get<double>() / q0) : std::string("none"),
        range.is_object() ? fmt::format(" (replicas' 95 % range {:.4f} to {:.4f})", range["low_2.5"].get<double>() / q0,
                                        range["high_97.5"].get<double>() / q0)
                          : std::string(),
        g["gci_fine21"].dump());
    EXPECT_TRUE(g["has_estimate"].get<bool>()) << code << ": " << g["message"].get<std::string>();
    if (g["phi_ext21"].is_number()) extrapolated[k] = g["phi_ext21"].get<double>();
    ++k;
  }
  ASSERT_TRUE(std::isfinite(extrapolated[0]) && std::isfinite(extrapolated[1]));
  EXPECT_LE(std::abs(extrapolated[0] - extrapolated[1]) / extrapolated[1], 0.05)
      << "extrapolated overflow: MPS " << extrapolated[0] << " m2, cell code " << extrapolated[1] << " m2";
}

}  // namespace mpsv::foamtest
