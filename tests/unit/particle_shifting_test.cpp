// Particle shifting (mps/effects/particle_shifting.cpp): nothing moves on a regular lattice or at rest, a
// particle pushed off its site is moved back towards it by D |grad C|, a particle at or next to the surface stays,
// so does a thinned one whatever the surface flags say, and a uniform flow keeps its velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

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
// Shifting guarded by the surface flags alone, not by the number density.
const std::string kFlagsOnly = "[mps.particle_shifting]\nthin = 0.0";

// Applies one shifting step with every particle moving at (u, 0) and the outermost ring on the surface (none with
// ring = false), the number density from the positions; `settings` are TOML lines of the scene.
struct Shifted {
  Scene scene;
  KernelSet kernel = KernelSet::make(kL0, 2.1, 3.1);
  WallGeometry walls{scene.walls};
  Particles p;
  std::vector<double> x0, y0;
  explicit Shifted(Particles lattice, double u, double dt, bool ring = true, const std::string& settings = "")
      : scene(test::unitScene("shifting", R"("pressure", "surface_pnd", "particle_shifting")", settings)),
        p(std::move(lattice)) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.vx[i] = u;
      p.surface[i] = ring && std::max(std::abs(p.x[i]), std::abs(p.y[i])) > (kHalf - 0.5) * kL0;
    }
    x0 = p.x;
    y0 = p.y;
    NeighbourList nl;
    buildNeighbours(p, kernel.re_lap, nl);
    numberDensity(p, nl, kernel.re_n, p.n);
    std::vector<double> ax(p.size()), ay(p.size());
    StepStats stats;
    StepContext ctx{scene, kernel, walls, p, nl, ax, ay, dt, 0.0, stats};
    EffectRegistry::instance().create("particle_shifting", scene)->apply(ctx);
  }
  double shiftX(std::size_t i) const { return p.x[i] - x0[i]; }
  double shiftY(std::size_t i) const { return p.y[i] - y0[i]; }
};
}  // namespace

TEST(ParticleShifting, LeavesARegularLatticeAndAFluidAtRestInPlace) {
  const Shifted moving(test::lattice(kHalf, kL0), 1.0, 1e-3);
  const std::size_t c = test::centreIndex(kHalf);
  EXPECT_NEAR(moving.shiftX(c), 0.0, 1e-15);
  EXPECT_NEAR(moving.shiftY(c), 0.0, 1e-15);
  const Shifted resting(test::lattice(kHalf, kL0, 0.1), 0.0, 1e-3);
  for (std::size_t i = 0; i < resting.p.size(); ++i) {
    EXPECT_EQ(resting.shiftX(i), 0.0);
    EXPECT_EQ(resting.shiftY(i), 0.0);
  }
}

TEST(ParticleShifting, MovesADisplacedParticleBackBy_D_TimesTheConcentrationGradient) {
  Particles lattice = test::lattice(kHalf, kL0);
  const std::size_t c = test::centreIndex(kHalf);
  const double e = 0.05 * kL0;
  lattice.x[c] += e;
  const double u = 1.0, dt = 1e-3;
  const Shifted s(lattice, u, dt);
  // grad C from the neighbours of the displaced particle, by hand: (1/n0) sum_j re (r_j - r_i) / r^3.
  const double re = s.kernel.re_n;
  double gx = 0.0;
  for (std::size_t j = 0; j < lattice.size(); ++j) {
    const double dx = lattice.x[j] - lattice.x[c], dy = lattice.y[j] - lattice.y[c];
    const double r = std::hypot(dx, dy);
    if (j != c && r < re) gx += re * dx / (r * r * r);
  }
  gx /= s.kernel.n0;
  ASSERT_GT(gx, 0.0);  // nearer its right neighbour: C rises to the right
  const double expected = std::min(2.0 * kL0 * u * dt * gx, 0.2 * kL0);
  EXPECT_LT(s.shiftX(c), 0.0);  // back towards the site
  EXPECT_NEAR(-s.shiftX(c), expected, 1e-12 * kL0);
  EXPECT_NEAR(s.shiftY(c), 0.0, 1e-15);
}

TEST(ParticleShifting, NeverMovesAParticleAtOrNextToTheSurface) {
  // Jittered particles, the outer ring on the surface: a particle within re_n of a surface particle stays, the
  // disordered interior moves (thin = 0: the surface flags alone, as the jitter thins some interior particles).
  const Shifted s(test::lattice(kHalf, kL0, 0.08), 2.0, 1e-3, true, kFlagsOnly);
  int near = 0, moved_inside = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    bool next_to_surface = s.p.surface[i] != 0;
    for (std::size_t k = 0; k < s.p.size(); ++k)
      next_to_surface |= s.p.surface[k] && std::hypot(s.x0[k] - s.x0[i], s.y0[k] - s.y0[i]) < s.kernel.re_n;
    const bool moved = s.shiftX(i) != 0.0 || s.shiftY(i) != 0.0;
    if (next_to_surface) {
      EXPECT_FALSE(moved) << i;
      ++near;
    } else {
      moved_inside += moved;
    }
  }
  EXPECT_GT(near, 4 * 12 * 2);  // the ring and the two rows inside it
  EXPECT_GT(moved_inside, 10);
}

TEST(ParticleShifting, NeverMovesAThinnedParticleWhateverTheSurfaceFlags) {
  // A disordered block spread to 1.1 l0 (n about 0.8 n0) with no particle flagged, as a criterion by the neighbours'
  // arrangement leaves a rarefied interior: shifting it would spread it further. With thin = 0 it moves.
  const Particles spread = test::lattice(kHalf, 1.1 * kL0, 0.08);
  const Shifted kept(spread, 2.0, 1e-3, false);
  const Shifted unguarded(spread, 2.0, 1e-3, false, kFlagsOnly);
  int moved = 0;
  for (std::size_t i = 0; i < spread.size(); ++i) {
    ASSERT_LT(kept.p.n[i], 0.97 * kept.kernel.n0) << i;
    EXPECT_EQ(kept.shiftX(i), 0.0) << i;
    EXPECT_EQ(kept.shiftY(i), 0.0) << i;
    moved += unguarded.shiftX(i) != 0.0 || unguarded.shiftY(i) != 0.0;
  }
  EXPECT_GT(moved, 100);
}

TEST(ParticleShifting, AUniformFlowKeepsItsVelocityAndShiftsAreCapped) {
  const Shifted s(test::lattice(kHalf, kL0, 0.1), 3.0, 5e-3, true, kFlagsOnly);
  const double cap = 0.2 * kL0;
  int capped = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    EXPECT_NEAR(s.p.vx[i], 3.0, 1e-12) << i;  // grad u = 0: the Taylor correction adds nothing
    EXPECT_NEAR(s.p.vy[i], 0.0, 1e-12) << i;
    const double shift = std::hypot(s.shiftX(i), s.shiftY(i));
    EXPECT_LE(shift, cap * (1.0 + 1e-12)) << i;
    capped += shift > 0.999 * cap;
  }
  EXPECT_GT(capped, 0);  // D = 2 l0 u dt = 0.15 l0^2 with 0.1 l0 of disorder: some shifts reach the cap
}
