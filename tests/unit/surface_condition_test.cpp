// Free-surface conditions of the PPE (mps/surface_condition.hpp): the standard one leaves the PPE as it was; the
// half-spacing one extrapolates a linear field through a flat surface row to zero l0/2 above it, keeps the matrix
// symmetric, and hands the surface particles the values their neighbours' rows assumed.
#include <gtest/gtest.h>

#include <cmath>

#include "mps/kernel.hpp"
#include "mps/neighbours.hpp"
#include "mps/operators.hpp"
#include "mps/ppe.hpp"
#include "mps/surface_condition.hpp"
#include "test_lattice.hpp"
#include "unit_scene.hpp"

using namespace mpsv::mps;

namespace {
constexpr double kL0 = 0.005;  // the unit scene's l0
constexpr int kHalf = 8;

// A block of water whose top row is the free surface, with a slight compression for a non-trivial source.
struct FlatSurface {
  mpsv::Scene scene = mpsv::test::unitScene("surface_condition", "\"pressure\"");
  Particles p = mpsv::test::lattice(kHalf, kL0);
  KernelSet k = KernelSet::make(kL0, 2.1, 3.1);
  NeighbourList nl;
  FlatSurface() {
    buildNeighbours(p, k.re_lap, nl);
    numberDensity(p, nl, k.re_n, p.n);
    for (std::size_t i = 0; i < p.size(); ++i) p.surface[i] = p.y[i] > (kHalf - 0.5) * kL0;
  }
  std::unique_ptr<SurfaceCondition> condition(const char* name) {
    auto c = SurfaceConditionRegistry::instance().create(name, scene);
    c->prepare(p, nl, k);
    return c;
  }
  // The hydrostatic-like linear field that vanishes l0/2 above the top row.
  static double linear(double y) { return (kHalf + 0.5) * kL0 - y; }
};
}  // namespace

TEST(SurfaceCondition, ParticleCentresIsTheStandardDirichletCondition) {
  FlatSurface f;
  auto c = f.condition("particle_centres");
  EXPECT_FALSE(c->extrapolates());
  std::vector<double> source(f.p.size(), 1e6);
  PpeSettings standard, named;
  named.surface = c.get();
  PressurePoisson a, b;
  a.solve(f.p, f.nl, f.k, 1e-3, source, standard);
  const std::vector<double> pa = f.p.p;
  b.solve(f.p, f.nl, f.k, 1e-3, source, named);
  EXPECT_EQ(pa, f.p.p);  // bitwise: the same system
  for (std::size_t i = 0; i < f.p.size(); ++i) {
    if (f.p.surface[i]) {
      EXPECT_EQ(f.p.p[i], 0.0);
    }
  }
}

TEST(SurfaceCondition, HalfSpacingOutExtrapolatesALinearFieldToZeroHalfASpacingAboveAFlatSurface) {
  FlatSurface f;
  auto c = f.condition("half_spacing_out");
  EXPECT_TRUE(c->extrapolates());
  int pairs = 0;
  for (std::size_t i = 0; i < f.p.size(); ++i) {
    if (f.p.surface[i]) continue;
    for (const Neighbour& nb : f.nl.row(i)) {
      const int j = nb.j;
      // Surface particles away from the block's sides (their normal is straight up), pairs steeper than 60 deg
      // from the surface (below that the distance to the surface is capped at l0).
      if (!f.p.surface[j] || nb.r >= f.k.re_lap || std::abs(f.p.x[j]) > (kHalf - 3) * kL0) continue;
      const double ex = nb.dx / nb.r, ey = nb.dy / nb.r;
      if (ey < 0.5) continue;
      const double share = c->share(f.p, j, ex, ey, nb.r);
      // p_j as the row of i assumes it: exactly the linear field's value at j.
      EXPECT_NEAR((1.0 - share) * FlatSurface::linear(f.p.y[i]), FlatSurface::linear(f.p.y[j]), 1e-12)
          << "pair " << i << " -> " << j;
      ++pairs;
    }
  }
  EXPECT_GT(pairs, 50);  // 99 on this block
  // Straight up: the zero l0/2 above j, l0 + l0/2 from i.
  const std::size_t top_middle = f.p.size() - kHalf - 1;
  ASSERT_TRUE(f.p.surface[top_middle]);
  EXPECT_NEAR(c->share(f.p, static_cast<int>(top_middle), 0.0, 1.0, kL0), 2.0 / 3.0, 1e-12);
}

TEST(SurfaceCondition, HalfSpacingOutKeepsThePpeSymmetricAndFillsTheSurfaceFromItsNeighbours) {
  FlatSurface f;
  auto c = f.condition("half_spacing_out");
  std::vector<double> source(f.p.size(), 1e6);
  PpeSettings s;
  s.tolerance = 1e-12;
  s.surface = c.get();
  PressurePoisson ppe;
  const PpeResult r = ppe.solve(f.p, f.nl, f.k, 1e-3, source, s);
  ASSERT_TRUE(r.converged);
  const Eigen::SparseMatrix<double> a = ppe.matrix();
  EXPECT_LT((Eigen::SparseMatrix<double>(a.transpose()) - a).norm(), 1e-12 * a.norm());
  // The standard condition's matrix differs only on the diagonal of rows next to the surface, where it is
  // larger (p = 0 closer to the row).
  PressurePoisson standard_ppe;
  Particles q = f.p;
  standard_ppe.solve(q, f.nl, f.k, 1e-3, source, PpeSettings{});
  const Eigen::SparseMatrix<double> d = standard_ppe.matrix() - a;
  int changed = 0;
  for (int col = 0; col < d.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(d, col); it; ++it) {
      if (it.value() == 0.0) continue;
      EXPECT_EQ(it.row(), it.col());
      EXPECT_GT(it.value(), 0.0);
      ++changed;
    }
  EXPECT_GT(changed, 0);
  // Surface particles: positive, below the rows under them, and each the share-weighted extrapolation.
  for (std::size_t j = 0; j < f.p.size(); ++j) {
    if (!f.p.surface[j]) continue;
    double sum = 0.0, weights = 0.0;
    for (const Neighbour& nb : f.nl.row(j)) {
      if (nb.r >= f.k.re_lap || f.p.surface[nb.j]) continue;
      const double w = weight(nb.r, f.k.re_lap);
      sum += w * (1.0 - c->share(f.p, static_cast<int>(j), -nb.dx / nb.r, -nb.dy / nb.r, nb.r)) * f.p.p[nb.j];
      weights += w;
    }
    EXPECT_NEAR(f.p.p[j], sum / weights, 1e-9 * std::abs(sum / weights));
    EXPECT_GT(f.p.p[j], 0.0);
  }
}

TEST(SurfaceCondition,
     HalfSpacingOutCapsFlatPairsAndFallsBackToTheStandardConditionWhereThePairDoesNotRunTowardsTheSurface) {
  FlatSurface f;
  auto c = f.condition("half_spacing_out");
  const int j = static_cast<int>(f.p.size() - kHalf - 1);  // the top row's middle: normal straight up
  ASSERT_TRUE(f.p.surface[j]);
  const double r = kL0;
  auto at = [&](double cosine) { return c->share(f.p, j, std::sqrt(1.0 - cosine * cosine), cosine, r); };
  EXPECT_NEAR(at(0.8), r / (r + 0.5 * kL0 / 0.8), 1e-12);  // the planar distance (l0/2) / cos ...
  EXPECT_NEAR(at(0.25), r / (r + kL0), 1e-12);             // ... capped at l0
  EXPECT_EQ(at(0.0), 1.0);                                 // along the surface: p = 0 at j
  EXPECT_EQ(c->share(f.p, j, 0.0, -1.0, r), 1.0);          // from outside
  // A lone surface particle (no clear normal) keeps p = 0 at its centre.
  Particles lone;
  lone.add(Kind::Fluid, 0.0, 0.0, 1000.0, 0);
  lone.surface[0] = 1;
  lone.n[0] = 0.0;
  NeighbourList none;
  buildNeighbours(lone, f.k.re_lap, none);
  c->prepare(lone, none, f.k);
  EXPECT_EQ(c->share(lone, 0, 0.0, 1.0, r), 1.0);
}

TEST(SurfaceCondition, HalfSpacingOutKeepsTheStandardConditionForAParticleSurroundedBySurface) {
  // A compressed particle in a splash: its neighbours are all on the surface, so no line l0/2 beyond them bounds
  // the water; its row keeps p = 0 at their centres and they keep p = 0.
  const mpsv::Scene scene = mpsv::test::unitScene("splash", "\"pressure\"");
  Particles p = mpsv::test::lattice(2, 0.9 * kL0);
  const KernelSet k = KernelSet::make(kL0, 2.1, 3.1);
  NeighbourList nl;
  buildNeighbours(p, k.re_lap, nl);
  numberDensity(p, nl, k.re_n, p.n);
  const std::size_t centre = mpsv::test::centreIndex(2);
  for (std::size_t i = 0; i < p.size(); ++i) p.surface[i] = i != centre;
  auto c = SurfaceConditionRegistry::instance().create("half_spacing_out", scene);
  c->prepare(p, nl, k);
  std::vector<double> source(p.size(), 1e6);
  PpeSettings with_condition, standard;
  with_condition.surface = c.get();
  PressurePoisson a, b;
  Particles q = p;
  a.solve(p, nl, k, 1e-3, source, with_condition);
  b.solve(q, nl, k, 1e-3, source, standard);
  EXPECT_EQ(a.matrix().coeff(0, 0), b.matrix().coeff(0, 0));
  EXPECT_EQ(p.p[centre], q.p[centre]);
  EXPECT_GT(p.p[centre], 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i != centre) {
      EXPECT_EQ(p.p[i], 0.0);
    }
  }
}
