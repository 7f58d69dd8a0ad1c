// mps.initial_jitter: every fluid particle starts within a * l0 of its lattice site in x and y, the seed alone
// decides where, and walls do not move; 0 leaves the lattice as it is.
#include <gtest/gtest.h>

#include <cmath>

#include "mps/simulation.hpp"
#include "scene/scene.hpp"

using namespace mpsv;

namespace {

mps::Simulation damBreak(const std::string& jitter, const std::string& seed = "1") {
  return mps::Simulation(loadScene(std::filesystem::path(MPSV_SOURCE_DIR) / "scenes" / "dam_break.toml",
                                   {parseOverride("mps.l0=0.0146"), parseOverride("mps.initial_jitter=" + jitter),
                                    parseOverride("mps.jitter_seed=" + seed)}));
}

}  // namespace

TEST(InitialJitter, ShiftsEveryFluidParticleWithinItsAmplitudeAndTheSeedAloneDecides) {
  const auto lattice = damBreak("0"), jittered = damBreak("0.01"), again = damBreak("0.01"), other = damBreak("0.01", "2");
  const auto &p = lattice.particles(), &q = jittered.particles();
  ASSERT_EQ(p.size(), q.size());
  const double bound = 0.01 * 0.0146;
  double largest = 0.0, mean = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = q.x[i] - p.x[i], dy = q.y[i] - p.y[i];
    if (i < p.firstFluid()) {
      EXPECT_EQ(dx, 0.0) << "wall particle " << i;
      EXPECT_EQ(dy, 0.0) << "wall particle " << i;
      continue;
    }
    EXPECT_LE(std::abs(dx), bound);
    EXPECT_LE(std::abs(dy), bound);
    largest = std::max({largest, std::abs(dx), std::abs(dy)});
    mean += dx + dy;
  }
  const double fluid = static_cast<double>(p.size() - p.firstFluid());
  // Uniform in [-a, a]: the largest of 2N draws comes close to a, and their mean is near 0 (sd a / sqrt(6 N)).
  EXPECT_GT(largest, 0.99 * bound);
  EXPECT_LT(std::abs(mean / (2 * fluid)), 5 * bound / std::sqrt(6 * fluid));
  EXPECT_EQ(again.particles().x, q.x);
  EXPECT_EQ(again.particles().y, q.y);
  EXPECT_NE(other.particles().x, q.x);
  EXPECT_EQ(jittered.settings()["initial_jitter"], 0.01);
  EXPECT_EQ(other.settings()["jitter_seed"], 2);
}
