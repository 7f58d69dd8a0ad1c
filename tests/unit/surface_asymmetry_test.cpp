// The free surface by number density and the neighbours' arrangement (mps/effects/surface_asymmetry.cpp) against
// the number density alone (surface_pnd): both take the edge of a block of fluid and a lone particle; only the
// number density alone takes an inner particle whose neighbourhood has thinned evenly.
#include <gtest/gtest.h>

#include <cmath>

#include "mps/effect.hpp"
#include "mps/geometry.hpp"
#include "mps/kernel.hpp"
#include "mps/neighbours.hpp"
#include "mps/operators.hpp"
#include "scene/scene.hpp"
#include "test_lattice.hpp"
#include "unit_scene.hpp"

using namespace mpsv;
using namespace mpsv::mps;

namespace {
constexpr double kL0 = 0.005;
constexpr int kHalf = 6;

// The surface flags one effect sets on the particles p (number density from their positions).
std::vector<std::uint8_t> surfaceBy(const char* effect, Particles p) {
  const Scene scene = test::unitScene("surface", fmt::format(R"("pressure", "{}")", effect));
  const KernelSet kernel = KernelSet::make(kL0, 2.1, 3.1);
  const WallGeometry walls{scene.walls};
  NeighbourList nl;
  buildNeighbours(p, kernel.re_lap, nl);
  numberDensity(p, nl, kernel.re_n, p.n);
  std::vector<double> ax(p.size()), ay(p.size());
  StepStats stats;
  StepContext ctx{scene, kernel, walls, p, nl, ax, ay, 1e-3, 0.0, stats};
  EffectRegistry::instance().create(effect, scene)->apply(ctx);
  return p.surface;
}

std::size_t at(int i, int j) { return static_cast<std::size_t>((j + kHalf) * (2 * kHalf + 1) + (i + kHalf)); }
}  // namespace

TEST(SurfaceAsymmetry, TakesTheEdgeOfABlockAndNotItsInside) {
  for (const char* effect : {"surface_pnd", "surface_asymmetry"}) {
    const auto surface = surfaceBy(effect, test::lattice(kHalf, kL0));
    for (int i = -kHalf; i <= kHalf; ++i) {
      EXPECT_TRUE(surface[at(i, kHalf)]) << effect << ": top row, column " << i;
      EXPECT_TRUE(surface[at(kHalf, i)]) << effect << ": right column, row " << i;
    }
    for (int j = -kHalf + 2; j <= kHalf - 2; ++j)
      for (int i = -kHalf + 2; i <= kHalf - 2; ++i) {
        EXPECT_FALSE(surface[at(i, j)]) << effect << " at " << i << "," << j;
      }
  }
}

TEST(SurfaceAsymmetry, AnInnerParticleInAnEvenlyThinnedNeighbourhoodKeepsItsUnknown) {
  // Every particle 3 % further from the centre: the centre's number density falls to 0.92 n0, below beta = 0.97,
  // while its neighbours stay symmetric about it.
  Particles p = test::lattice(kHalf, kL0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.x[k] *= 1.03;
    p.y[k] *= 1.03;
  }
  const std::size_t c = test::centreIndex(kHalf);
  EXPECT_TRUE(surfaceBy("surface_pnd", p)[c]);
  EXPECT_FALSE(surfaceBy("surface_asymmetry", p)[c]);
}

TEST(SurfaceAsymmetry, TakesALoneParticleAndAThinSheetEdge) {
  Particles p = test::lattice(kHalf, kL0);
  p.add(Kind::Fluid, 0.0, (kHalf + 4) * kL0, 1000.0, 0);  // a drop three spacings above the block
  const auto surface = surfaceBy("surface_asymmetry", p);
  EXPECT_TRUE(surface[p.size() - 1]);
  // A particle one spacing under the top row, its row above it removed, is on the new surface.
  Particles cut;
  for (std::size_t k = 0; k < p.size() - 1; ++k)
    if (p.y[k] < (kHalf - 0.5) * kL0) cut.add(Kind::Fluid, p.x[k], p.y[k], 1000.0, 0);
  const auto cut_surface = surfaceBy("surface_asymmetry", cut);
  for (std::size_t k = 0; k < cut.size(); ++k) {
    if (std::abs(cut.y[k] - (kHalf - 1) * kL0) < 1e-9) {
      EXPECT_TRUE(cut_surface[k]) << "x = " << cut.x[k];
    }
  }
}

TEST(SurfaceAsymmetry, ADefiniteThresholdAboveBetaIsRefused) {
  Scene scene = test::unitScene("surface", R"("pressure", "surface_asymmetry")");
  try {
    scene = test::unitScene("surface", R"("pressure", "surface_asymmetry")",
                            "[mps.surface_asymmetry]\nbeta = 0.9\ndefinite = 0.95\n");
    EffectRegistry::instance().create("surface_asymmetry", scene);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("mps.surface_asymmetry.definite"), std::string::npos) << e.what();
  }
}
