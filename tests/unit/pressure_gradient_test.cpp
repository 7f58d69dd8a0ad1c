// The pressure-gradient models ([mps] pressure_gradient) at the centre of a square lattice: exact for a linear
// pressure field, zero for a uniform one, and the dynamic stabilisation of "own_ds"/"corrected_ds" silent on
// the perfect lattice but repulsive for a pair closer than l0. The corrective matrix of "corrected_ds" keeps
// a linear field exact where the neighbourhood is one-sided (a free-surface row).
#include <gtest/gtest.h>

#include <cmath>

#include "mps/geometry.hpp"
#include "mps/neighbours.hpp"
#include "mps/pressure_gradient.hpp"
#include "test_lattice.hpp"

using namespace mpsv;
using namespace mpsv::mps;

namespace {

constexpr double kL0 = 0.01;

struct Lattice {
  Scene scene;
  KernelSet k = KernelSet::make(kL0, 2.1, 3.1);
  WallGeometry walls{std::vector<Wall>{}};
  Particles p;
  NeighbourList nl;
  std::vector<double> ax, ay;
  StepStats stats;
  std::size_t c = 0;

  // With `dry_wall`, a wall particle on the free surface (p = 0) one row above and one column left of the centre.
  explicit Lattice(double (*f)(double, double), bool upper_half_removed = false, bool dry_wall = false) {
    scene.mps.l0 = kL0;
    scene.water.density = 1000.0;  // the stabilisation's pair density in a single-density scene
    if (dry_wall) p.add(Kind::Wall, -kL0, kL0, 1000.0, 0);  // fixed particles come first
    const Particles full = test::lattice(6, kL0);
    for (std::size_t i = 0; i < full.size(); ++i) {
      if (upper_half_removed && full.y[i] > 1e-9) continue;
      if (std::abs(full.x[i]) < 1e-12 && std::abs(full.y[i]) < 1e-12) c = p.size();
      p.add(Kind::Fluid, full.x[i], full.y[i], 1000.0, 0);
    }
    for (std::size_t i = 0; i < p.size(); ++i) p.p[i] = f(p.x[i], p.y[i]);
    if (dry_wall) p.p[0] = 0.0, p.surface[0] = 1;
    buildNeighbours(p, k.re_lap, nl);
  }
  void gradient(const std::string& model, double& gx, double& gy) {
    StepContext ctx{scene, k, walls, p, nl, ax, ay, 1e-3, 0.0, stats};
    std::vector<double> x, y;
    PressureGradientRegistry::instance().create(model, scene)->compute(ctx, x, y);
    gx = x[c];
    gy = y[c];
  }
};

double linear(double x, double y) { return 1000.0 + 3000.0 * x - 2000.0 * y; }
double uniform(double, double) { return 500.0; }

}  // namespace

TEST(PressureGradient, LinearFieldIsExactAndUniformFieldGivesZeroOnTheLattice) {
  for (const std::string model : {"own_ds", "corrected_ds"}) {
    Lattice lin(linear);
    double gx, gy;
    lin.gradient(model, gx, gy);
    EXPECT_NEAR(gx, 3000.0, 1e-8) << model;
    EXPECT_NEAR(gy, -2000.0, 1e-8) << model;
    Lattice uni(uniform);
    uni.gradient(model, gx, gy);
    EXPECT_NEAR(gx, 0.0, 1e-8) << model;
    EXPECT_NEAR(gy, 0.0, 1e-8) << model;
  }
  // The standard minimum-reference gradient is exact here too: its background repulsion cancels on the
  // symmetric lattice (it shows only once the lattice is sheared).
  Lattice lin(linear);
  double gx, gy;
  lin.gradient("min", gx, gy);
  EXPECT_NEAR(gx, 3000.0, 1e-8);
  EXPECT_NEAR(gy, -2000.0, 1e-8);
}

TEST(PressureGradient, StabilisationRepelsAPairCloserThanL0) {
  Lattice s(uniform);
  // Move the right neighbour of the centre to 0.7 l0: the centre is pushed left (gradient points right).
  for (std::size_t i = 0; i < s.p.size(); ++i)
    if (std::abs(s.p.x[i] - kL0) < 1e-12 && std::abs(s.p.y[i]) < 1e-12) s.p.x[i] = 0.7 * kL0;
  buildNeighbours(s.p, s.k.re_lap, s.nl);
  double gx, gy;
  s.gradient("own_ds", gx, gy);
  EXPECT_GT(gx, 0.0);
  EXPECT_NEAR(gy, 0.0, 1e-8);
}

TEST(PressureGradient, CorrectiveMatrixIsExactOnAOneSidedNeighbourhood) {
  Lattice s(linear, true);  // nothing above the centre row: a free-surface particle
  double gx, gy;
  s.gradient("corrected_ds", gx, gy);
  EXPECT_NEAR(gx, 3000.0, 1e-6);
  EXPECT_NEAR(gy, -2000.0, 1e-6);
}

// A corner of still water: the centre is a top-row particle (nothing above it) and a side-wall particle one row
// higher is dry (on the free surface, p = 0, off the linear field). "corrected_ds" takes it as a partner and
// errs; "corrected_ds_wet" leaves it out and stays exact.
TEST(PressureGradient, DryWallParticlesAreNoPartnersOfTheWetVariant) {
  Lattice s(linear, true, true);
  double gx, gy;
  s.gradient("corrected_ds_wet", gx, gy);
  EXPECT_NEAR(gx, 3000.0, 1e-6);
  EXPECT_NEAR(gy, -2000.0, 1e-6);
  s.gradient("corrected_ds", gx, gy);
  EXPECT_GT(std::hypot(gx - 3000.0, gy + 2000.0), 100.0);  // its p = 0 is 950 Pa off the field
}

TEST(PressureGradient, UnknownNameIsASceneError) {
  Scene scene;
  EXPECT_THROW(PressureGradientRegistry::instance().create("no_such_model", scene), SceneError);
}
