// The comparator's definitions for particle data (compare/definitions.hpp): front, residual height, overflow and
// its sand, on hand-made samples whose answers are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "compare/definitions.hpp"

namespace mpsv::compare {
namespace {

constexpr double kL0 = 0.01;

// A block of nx x ny particles on the lattice, centres at (x0 + (i + 1/2) l0, y0 + (j + 1/2) l0), all water.
void addBlock(ParticleSample& s, double x0, double y0, int nx, int ny, double share = 0.0) {
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      s.position.push_back({x0 + (i + 0.5) * kL0, y0 + (j + 0.5) * kL0});
      s.sand_share.push_back(share);
    }
}

Probes flatBed() {
  Probes p;
  p.bed = {{0.0, 0.0}, {1.0, 0.0}};
  p.height_x = 0.0;
  return p;
}

TEST(ParticleMeasures, FrontIsHalfASpacingBeyondTheLastBedParticleOfTheMainBody) {
  ParticleSample s;
  s.spacing = kL0;
  addBlock(s, 0.0, 0.0, 20, 10);  // the body: x in [0, 0.2], y in [0, 0.1]
  const SampleMeasures m = measureParticles(s, flatBed());
  EXPECT_NEAR(m.front_x, 0.2, 1e-12);
  EXPECT_NEAR(m.height_left, 0.1, 1e-12);
  EXPECT_NEAR(m.fluid_volume, 200 * kL0 * kL0, 1e-15);
  EXPECT_DOUBLE_EQ(m.main_body_fraction, 1.0);
}

TEST(ParticleMeasures, ADetachedDropletOnTheBedDoesNotMoveTheFront) {
  ParticleSample s;
  s.spacing = kL0;
  addBlock(s, 0.0, 0.0, 20, 10);
  addBlock(s, 0.3, 0.0, 2, 1);  // 0.1 m ahead, further than the 2 l0 link: not the main body
  const SampleMeasures m = measureParticles(s, flatBed());
  EXPECT_NEAR(m.front_x, 0.2, 1e-12);
  EXPECT_NEAR(m.main_body_fraction, 200.0 / 202.0, 1e-12);
}

TEST(ParticleMeasures, ASplashFarAwayLeavesTheMainBodyWhole) {
  // One particle a kilometre off makes the cloud's box a million times its count in link-sized cells: the cells
  // widen, and the body's links must all still be found. A particle that is not finite links to nothing.
  ParticleSample s;
  s.spacing = kL0;
  addBlock(s, 0.0, 0.0, 20, 10);
  s.position.push_back({1000.0, 1000.0});
  s.sand_share.push_back(0.0);
  s.position.push_back({std::nan(""), 0.05});
  s.sand_share.push_back(0.0);
  const SampleMeasures m = measureParticles(s, flatBed());
  EXPECT_NEAR(m.front_x, 0.2, 1e-12);
  EXPECT_NEAR(m.main_body_fraction, 200.0 / 202.0, 1e-12);
}

TEST(ParticleMeasures, TwoBodiesLinkedByAChainOfParticlesAreOne) {
  // A body, a diagonal chain of particles 1.7 l0 apart (within the 2 l0 link) and a second body: one cluster. The
  // chain runs up to the right and, mirrored, up to the left, its points numbered up the chain and down it, so that
  // every link between cells is found from each of its ends and in each diagonal direction.
  for (const bool mirrored : {false, true})
    for (const bool upwards : {true, false}) {
      ParticleSample s;
      s.spacing = kL0;
      std::vector<Vec2> chain;
      for (int k = 1; k <= 13; ++k) chain.push_back({0.045 + 1.2 * kL0 * k, 0.045 + 1.2 * kL0 * k});
      if (!upwards) std::reverse(chain.begin(), chain.end());
      addBlock(s, upwards ? 0.0 : 0.2, upwards ? 0.0 : 0.2, 5, 5);
      for (const Vec2& c : chain) {
        s.position.push_back(c);
        s.sand_share.push_back(0.0);
      }
      addBlock(s, upwards ? 0.2 : 0.0, upwards ? 0.2 : 0.0, 5, 5);
      if (mirrored)
        for (Vec2& q : s.position) q.x = 0.25 - q.x;
      const SampleMeasures m = measureParticles(s, flatBed());
      EXPECT_DOUBLE_EQ(m.main_body_fraction, 1.0)
          << (mirrored ? "up to the left, " : "up to the right, ") << (upwards ? "numbered up" : "numbered down");
    }
}

TEST(ParticleMeasures, TheOverflowedWaterDoesNotTakeTheMainBodysPlace) {
  ParticleSample s;
  s.spacing = kL0;
  addBlock(s, 0.0, 0.0, 30, 1);   // a thin layer on the bed up to x = 0.3
  addBlock(s, 0.6, 0.0, 20, 10);  // more water, in the reservoir
  Probes p = flatBed();
  p.bed = {{0.0, 0.0}, {0.5, 0.0}};
  p.reservoir = Box{{0.55, 0.0}, {1.0, 0.5}};
  const SampleMeasures m = measureParticles(s, p);
  EXPECT_NEAR(m.front_x, 0.3, 1e-12);  // the layer is the main body: the tip stays on the bed
  EXPECT_NEAR(m.overflow_volume, 200 * kL0 * kL0, 1e-15);
  EXPECT_NEAR(m.main_body_fraction, 30.0 / 230.0, 1e-12);
}

TEST(ParticleMeasures, ParticlesAboveTheBedDoNotCountForTheFront) {
  ParticleSample s;
  s.spacing = kL0;
  addBlock(s, 0.0, 0.0, 20, 10);
  addBlock(s, 0.2, 0.05, 5, 5);  // an overhang joined to the body, its lowest centre 1.5 l0 above the bed
  const SampleMeasures m = measureParticles(s, flatBed());
  EXPECT_NEAR(m.front_x, 0.2, 1e-12);
}

TEST(ParticleMeasures, OverflowCountsTheReservoirAndTheSandEachParticleHolds) {
  ParticleSample s;
  s.spacing = kL0;
  Probes probes = flatBed();
  probes.reservoir = Box{{0.5, -0.2}, {1.0, 0.8}};
  addBlock(s, 0.0, 0.0, 10, 10);       // water, outside the reservoir
  addBlock(s, 0.6, 0.0, 4, 5, 0.0);    // 20 water particles inside
  addBlock(s, 0.6, 0.05, 4, 2, 1.0);   // 8 particles of solid sand inside
  addBlock(s, 0.6, 0.07, 4, 2, 0.25);  // 8 mixture particles holding a quarter sand each
  addBlock(s, 0.1, 0.1, 2, 2, 1.0);    // sand outside the reservoir: not overflow
  const SampleMeasures m = measureParticles(s, probes);
  const double area = kL0 * kL0;
  EXPECT_NEAR(m.overflow_volume, 36 * area, 1e-15);
  EXPECT_NEAR(m.overflow_sand_volume, (8 + 8 * 0.25) * area, 1e-15);
  EXPECT_NEAR(m.sand_volume, (8 + 8 * 0.25 + 4) * area, 1e-15);
}

TEST(ParticleMeasures, HeightIsMeasuredAboveASlopedBed) {
  ParticleSample s;
  s.spacing = kL0;
  Probes probes;
  probes.bed = {{0.0, 0.0}, {0.5, 0.05}};  // 1/10 slope
  probes.height_x = 0.25;                  // bed at y = 0.025 there
  addBlock(s, 0.2, 0.02, 10, 8);           // top row centre 0.02 + 7.5 l0 = 0.095
  const SampleMeasures m = measureParticles(s, probes);
  EXPECT_NEAR(m.height_left, 0.095 + 0.005 - 0.025, 1e-12);
}

TEST(ParticleMeasures, AnEmptySampleHasNoFront) {
  ParticleSample s;
  s.spacing = kL0;
  const SampleMeasures m = measureParticles(s, flatBed());
  EXPECT_EQ(m.front_x, 0.0);
  EXPECT_EQ(m.fluid_volume, 0.0);
}

}  // namespace
}  // namespace mpsv::compare
