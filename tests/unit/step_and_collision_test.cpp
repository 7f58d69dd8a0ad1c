// What the sand-water run-up at H = 0.20 m, gamma = 0.4 needs: the time step towards an output time
// (Simulation::step, mps::stepTowards) and the collision's passes (mps/effects/collision.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "mps/effect.hpp"
#include "mps/geometry.hpp"
#include "mps/kernel.hpp"
#include "mps/neighbours.hpp"
#include "mps/simulation.hpp"
#include "scene/scene.hpp"
#include "unit_scene.hpp"

using namespace mpsv;
using namespace mpsv::mps;

// No short remainder step before an output time: the interval is split into equal steps, none longer than allowed.
TEST(StepTowards, SplitsTheIntervalIntoEqualStepsNoLongerThanAllowed) {
  EXPECT_DOUBLE_EQ(stepTowards(2e-4, 3e-4), 2e-4);  // fits: one step
  EXPECT_DOUBLE_EQ(stepTowards(3e-4, 3e-4), 3e-4);
  EXPECT_DOUBLE_EQ(stepTowards(6e-4, 3e-4), 3e-4);
  // Clipping would take 3e-4 and leave a 6e-6 step, short enough to diverge; two equal steps instead.
  EXPECT_DOUBLE_EQ(stepTowards(3.06e-4, 3e-4), 1.53e-4);
  for (const double remaining : {1e-5, 3.0001e-4, 7.7e-4, 0.02, 0.0199999}) {
    const double allowed = 3e-4;
    double left = remaining;
    int steps = 0;
    double shortest = 1.0;
    while (left > 1e-15 && steps < 1000) {
      const double dt = stepTowards(left, allowed);
      EXPECT_LE(dt, allowed * (1.0 + 1e-9));
      shortest = std::min(shortest, dt);
      left -= dt;
      ++steps;
    }
    EXPECT_NEAR(left, 0.0, 1e-15);
    EXPECT_EQ(steps, static_cast<int>(std::ceil(remaining / allowed * (1.0 - 1e-12)))) << remaining;
    if (remaining > allowed) {
      EXPECT_GE(shortest, 0.5 * allowed) << remaining;
    }
  }
}

// A collision moves its particles by dt dv; one that is moved onto a third particle collides with it in the same
// step, so no pair within the collision distance is left approaching (and momentum is conserved).
TEST(Collision, ResolvesTheContactItsOwnDisplacementCreates) {
  const Scene scene = test::unitScene("collision", R"("collision")");
  auto collision = EffectRegistry::instance().create("collision", scene);
  const double l0 = 0.005, u = 2.0, dt = l0 / (3.0 * u);
  const KernelSet kernel = KernelSet::make(l0, 2.1, 3.1);
  const WallGeometry walls(scene.walls);
  // A hits B (0.4 l0 apart); B, sent at 0.6 u and moved 0.2 l0, comes 0.35 l0 from C, which it did not touch.
  Particles p;
  p.add(Kind::Fluid, 0.0, 0.0, 1000.0, 0);
  p.add(Kind::Fluid, 0.4 * l0, 0.0, 1000.0, 0);
  p.add(Kind::Fluid, 0.95 * l0, 0.0, 1000.0, 0);
  p.vx[0] = u;
  NeighbourList nl;
  buildNeighbours(p, kernel.re_lap, nl);
  std::vector<double> ax(p.size()), ay(p.size());
  StepStats stats;
  StepContext ctx{scene, kernel, walls, p, nl, ax, ay, dt, 0.0, stats};
  collision->apply(ctx);
  refreshGeometry(p, nl);
  const double distance = scene.parts.at("mps.collision").number("distance") * l0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const Neighbour& nb : nl.row(i)) {
      if (nb.r >= distance) continue;
      const double approach = ((p.vx[i] - p.vx[nb.j]) * nb.dx + (p.vy[i] - p.vy[nb.j]) * nb.dy) / nb.r;
      EXPECT_LE(approach, 1e-12) << "pair " << i << "-" << nb.j << " " << nb.r / l0 << " l0 apart still closes";
    }
  EXPECT_GT(p.vx[2], 0.0);  // C was hit in the same step
  EXPECT_NEAR(p.vx[0] + p.vx[1] + p.vx[2], u, 1e-12);
}
