// Khayyer & Gotoh's improved schemes on the square lattice, against what each is built to do:
// - the higher-order Laplacian ("hl") is exact for a quadratic field, like the standard one;
// - the higher-order source ("hs") is zero for a rigid translation and positive for a compression, and with
//   ECS ("hs_ecs") adds a term that pulls a compressed particle back;
// - the CMPS gradient ("cmps") conserves momentum pair by pair: the pressure forces of a cloud sum to zero.
#include <gtest/gtest.h>

#include <cmath>

#include "mps/geometry.hpp"
#include "mps/laplacian_model.hpp"
#include "mps/neighbours.hpp"
#include "mps/operators.hpp"
#include "mps/pressure_gradient.hpp"
#include "mps/pressure_source.hpp"
#include "test_lattice.hpp"

using namespace mpsv;
using namespace mpsv::mps;

namespace {

constexpr double kL0 = 0.01;

struct Cloud {
  Scene scene;
  KernelSet k = KernelSet::make(kL0, 2.1, 3.1);
  WallGeometry walls{std::vector<Wall>{}};
  Particles p;
  NeighbourList nl;
  std::vector<double> ax, ay;
  StepStats stats;
  std::size_t c = test::centreIndex(6);

  explicit Cloud(double jitter = 0.0) : p(test::lattice(6, kL0, jitter)) {
    scene.mps.l0 = kL0;
    scene.water.density = 1000.0;
    buildNeighbours(p, k.re_lap, nl);
    numberDensity(p, nl, k.re_n, p.n);
  }
  StepContext context() { return StepContext{scene, k, walls, p, nl, ax, ay, 1e-3, 0.0, stats}; }
};

}  // namespace

TEST(LaplacianModels, QuadraticFieldIsExactOnTheLatticeForEveryModel) {
  Cloud s;
  for (const std::string& name : LaplacianModelRegistry::instance().names()) {
    const auto model = LaplacianModelRegistry::instance().create(name, s.scene);
    double lap = 0.0;
    auto phi = [](double x, double y) { return 2.0 * x * x + 0.5 * y * y + x * y + x; };  // lap = 5
    for (const Neighbour& nb : s.nl.row(s.c))
      lap += model->coefficient(nb.r) * (phi(s.p.x[nb.j], s.p.y[nb.j]) - phi(s.p.x[s.c], s.p.y[s.c]));
    EXPECT_NEAR(lap, 5.0, 1e-9) << name;
    EXPECT_EQ(model->coefficient(model->radius()), 0.0) << name;
  }
}

TEST(LaplacianModels, HigherOrderWeighsCloseNeighboursMore) {
  Cloud s;
  const auto standard = LaplacianModelRegistry::instance().create("standard", s.scene);
  const auto hl = LaplacianModelRegistry::instance().create("hl", s.scene);
  EXPECT_GT(hl->coefficient(kL0) / hl->coefficient(2.0 * kL0),
            standard->coefficient(kL0) / standard->coefficient(2.0 * kL0));
}

TEST(HigherOrderSource, ZeroForATranslationPositiveForACompression) {
  for (const std::string name : {"hs", "hs_ecs"}) {
    Cloud s;
    for (std::size_t i = 0; i < s.p.size(); ++i) s.p.vx[i] = 0.3, s.p.vy[i] = -0.2;
    std::vector<double> b;
    const auto source = PressureSourceRegistry::instance().create(name, s.scene);
    auto ctx = s.context();
    source->compute(ctx, b);
    EXPECT_NEAR(b[s.c], 0.0, 1e-6) << name;
    // Uniform compression u = -a r: div u = -2a, so (1/n0) Dn/Dt = 2a, and b = rho 2a / dt.
    const double a = 0.5;
    for (std::size_t i = 0; i < s.p.size(); ++i) s.p.vx[i] = -a * s.p.x[i], s.p.vy[i] = -a * s.p.y[i];
    source->compute(ctx, b);
    EXPECT_GT(b[s.c], 0.0) << name;
    if (name == "hs") {
      // With Khayyer & Gotoh's 1/n0 the rate is (sum_j re/r_j / n0) / d times -div u on the lattice: 1.42 at
      // re = 2.1 l0 (a property of the published scheme, kept).
      double sum = 0.0;
      for (const Neighbour& nb : s.nl.row(s.c))
        if (nb.r < s.k.re_n) sum += s.k.re_n / nb.r;
      const double expected = 1000.0 * 2.0 * a / 1e-3 * (sum / s.k.n0) / kDim;
      EXPECT_NEAR(b[s.c] / expected, 1.0, 1e-9);
      EXPECT_NEAR((sum / s.k.n0) / kDim, 1.42, 0.01);
    }
  }
}

// The lattice-normalised variants ("hs_lattice", "hs_ecs_lattice") give exactly rho (-div u) / dt for a linear
// velocity field on the lattice (ECS adds nothing at n = n0), where Khayyer & Gotoh's 1/n0 gives 1.42 times that.
TEST(HigherOrderSource, LatticeNormalisedRateIsMinusTheDivergence) {
  for (const std::string name : {"hs_lattice", "hs_ecs_lattice"}) {
    Cloud s;
    for (std::size_t i = 0; i < s.p.size(); ++i) s.p.n[i] = s.k.n0;
    const auto source = PressureSourceRegistry::instance().create(name, s.scene);
    auto ctx = s.context();
    std::vector<double> b;
    struct Field {
      double axx, axy, ayx, ayy;
    };
    for (const Field f : {Field{-0.5, 0.0, 0.0, -0.5}, Field{0.7, 0.0, 0.0, 0.0}, Field{0.2, 0.3, -0.1, -0.6}}) {
      for (std::size_t i = 0; i < s.p.size(); ++i) {
        s.p.vx[i] = f.axx * s.p.x[i] + f.axy * s.p.y[i];
        s.p.vy[i] = f.ayx * s.p.x[i] + f.ayy * s.p.y[i];
      }
      source->compute(ctx, b);
      const double expected = 1000.0 * -(f.axx + f.ayy) / 1e-3;
      EXPECT_NEAR(b[s.c], expected, 1e-9 * std::abs(expected) + 1e-6) << name;
    }
  }
}

TEST(HigherOrderSource, ErrorCompensationPushesACompressedParticleApart) {
  Cloud s;
  // A particle at rest whose density is 2 % above n0: HS alone sees no rate of change (zero), ECS adds nothing
  // either while Dn/Dt = 0; moving the neighbours inwards makes both terms positive.
  for (std::size_t i = 0; i < s.p.size(); ++i) s.p.vx[i] = -0.1 * s.p.x[i], s.p.vy[i] = -0.1 * s.p.y[i];
  s.p.n[s.c] = 1.02 * s.k.n0;
  std::vector<double> hs, ecs;
  auto ctx = s.context();
  PressureSourceRegistry::instance().create("hs", s.scene)->compute(ctx, hs);
  PressureSourceRegistry::instance().create("hs_ecs", s.scene)->compute(ctx, ecs);
  EXPECT_GT(ecs[s.c], hs[s.c]);
}

TEST(CmpsGradient, PressureForcesOfACloudSumToZero) {
  Cloud s(0.2);  // jittered: the standard gradient's forces do not cancel there
  for (std::size_t i = 0; i < s.p.size(); ++i) s.p.p[i] = 1000.0 + 3000.0 * s.p.x[i] - 5000.0 * s.p.y[i] * s.p.y[i];
  auto ctx = s.context();
  auto total = [&](const std::string& model) {
    std::vector<double> gx, gy;
    PressureGradientRegistry::instance().create(model, s.scene)->compute(ctx, gx, gy);
    double fx = 0.0, fy = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < s.p.size(); ++i) fx += gx[i], fy += gy[i], scale += std::hypot(gx[i], gy[i]);
    return std::hypot(fx, fy) / scale;
  };
  EXPECT_LT(total("cmps"), 1e-12);
  EXPECT_GT(total("min"), 1e-3);
}
