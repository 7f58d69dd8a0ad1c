// The sand_drag effect alone (mps/effects/sand_drag.cpp): one sand particle in a lattice of still water, the water
// reset to rest before every call (the far field of a single grain), with the submerged weight of the grain added
// before every call as the pressure projection adds it in a run. Its velocity relative to the local water (the
// effect's weighted neighbour mean) must reach the Ferguson & Church (2004) settling velocity,
// computed here from the formula, for fine to coarse sand and for time steps far beyond the drag's relaxation
// time (implicit: no time-step limit). Momentum goes to the water neighbours.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "compare/definitions.hpp"
#include "mps/effect.hpp"
#include "mps/geometry.hpp"
#include "mps/kernel.hpp"
#include "mps/neighbours.hpp"
#include "test_lattice.hpp"
#include "unit_scene.hpp"

using namespace mpsv;
using namespace mpsv::mps;

namespace {

Scene sandScene(double grain_diameter) {
  const std::string grain = grain_diameter > 0.0 ? fmt::format("grain_diameter = {}", grain_diameter) : "";
  return test::unitScene("sand_drag", R"("multi_density", "gravity", "pressure", "sand_drag")",
                         "[materials.sand]\ndensity = 2650.0\n" + grain);
}

double fergusonChurch(double d) {
  const double r = 1.65, g = 9.81, nu = 1.0e-6, c1 = 18.0, c2 = 1.0;  // natural sand, sieve diameters
  return r * g * d * d / (c1 * nu + std::sqrt(0.75 * c2 * r * g * d * d * d));
}

struct Settled {
  double relative_vy = 0.0;     // sand velocity less the local water velocity (the effect's weighted neighbour mean)
  double momentum_error = 0.0;  // |sum m v| after one exchange, relative to the sand's momentum change
};

Settled settle(double d, double dt, int steps) {
  const Scene scene = sandScene(d);
  auto drag = EffectRegistry::instance().create("sand_drag", scene);
  const KernelSet kernel = KernelSet::make(0.005, 2.1, 3.1);
  const WallGeometry walls(scene.walls);
  Particles p = test::lattice(4, 0.005);
  const std::size_t grain = test::centreIndex(4);
  p.material[grain] = kSand;
  p.rho[grain] = 2650.0;
  NeighbourList nl;
  buildNeighbours(p, kernel.re_lap, nl);
  std::vector<double> ax(p.size()), ay(p.size());
  StepStats stats;
  StepContext ctx{scene, kernel, walls, p, nl, ax, ay, dt, 0.0, stats};
  ctx.particle_density = &p.rho;
  const double submerged = (1.0 - 1000.0 / 2650.0) * 9.81;  // gravity less buoyancy, per unit sand mass
  Settled out;
  for (int k = 0; k < steps; ++k) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (i != grain) p.vx[i] = p.vy[i] = 0.0;  // the far field of a single grain stays still
    p.vy[grain] -= submerged * dt;
    const double before = p.vy[grain];
    drag->apply(ctx);
    if (k == steps - 1) {
      double momentum = 0.0;  // the exchange alone (the water started this step at rest)
      for (std::size_t i = 0; i < p.size(); ++i) momentum += p.rho[i] * (i == grain ? p.vy[i] - before : p.vy[i]);
      out.momentum_error = std::abs(momentum) / (2650.0 * std::abs(p.vy[grain] - before));
    }
  }
  double wsum = 0.0, uw = 0.0;
  for (const Neighbour& nb : nl.row(grain))
    if (nb.r < kernel.re_n) {
      wsum += weight(nb.r, kernel.re_n);
      uw += weight(nb.r, kernel.re_n) * p.vy[nb.j];
    }
  out.relative_vy = p.vy[grain] - uw / wsum;
  return out;
}

}  // namespace

TEST(SandDrag, ReachesTheFergusonChurchSettlingVelocity) {
  double worst = 0.0;
  for (double d : {0.1e-3, 0.2e-3, 0.5e-3, 1.0e-3, 2.0e-3})
    for (double dt : {1e-4, 1e-3, 1e-2}) {
      const Settled s = settle(d, dt, static_cast<int>(std::ceil(2.0 / dt)));
      const double w = fergusonChurch(d);
      EXPECT_NEAR(-s.relative_vy, w, 1e-3 * w) << "d = " << d << " m, dt = " << dt << " s";
      EXPECT_LT(s.momentum_error, 1e-9) << "d = " << d << " m, dt = " << dt << " s";
      worst = std::max(worst, std::abs(-s.relative_vy / w - 1.0));
    }
  std::printf(
      "sand_drag: worst relative error of the settling velocity over d = 0.1 .. 2 mm, dt = 1e-4 .. 1e-2 s: "
      "%.2e\n",
      worst);
}

TEST(SandDrag, NeedsAGrainDiameter) {
  EXPECT_THROW(EffectRegistry::instance().create("sand_drag", sandScene(0.0)), SceneError);
}
