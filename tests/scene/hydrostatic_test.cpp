// Water at rest for 1 s: hydrostatic pressure at the bottom, particles that stay put, mass conserved.
// The largest displacement of any particle at any step is what is asserted (< 0.1 l0). What moves is the top
// particle row, mostly next to the side walls, and the rows next to the bed:
// - the side-wall particles one row above the water are on the free surface (p = 0), while the linear hydrostatic
//   field whose zero sits at the top fluid row is -rho g l0 there; with them as gradient partners the corrective
//   matrix pushes the corner particle down and away from the wall;
// - with the wall row as a gradient partner the rows next to the bed slide. The scene's "corrected_ds_fluid"
//   (mps/schemes/gradient_own_ds.cpp) takes the fluid alone as pressure partners, and keeps the drift within
//   0.1 l0 over 10 s too (tests/hard, StillWaterTenSeconds); the drift of each scheme is in docs/results.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "../scene/scene_test_util.hpp"
#include "compare/definitions.hpp"
#include "mps/simulation.hpp"
#include "scene/output_contract.hpp"

using namespace mpsv;

TEST(HydrostaticMps, PressureAtTheBottomIsRhoGHAndParticlesStayPut) {
  const Scene scene = loadScene(test::sceneFile("hydrostatic_tank.toml"));
  mps::Simulation sim(scene);
  const mps::Particles& p = sim.particles();
  const std::size_t first = p.firstFluid(), n = p.size();
  const std::vector<double> x0(p.x.begin(), p.x.end()), y0(p.y.begin(), p.y.end());
  const double l0 = scene.mps.l0, h = scene.pools.at(0).level, rho = scene.water.density, g = -scene.gravity.y;

  // The pressure at the bottom: the bottom fluid row away from the side walls, time-averaged over the last 0.2 s
  // (the PPE's pressure oscillates step to step), against rho g times its depth below the pool level (the
  // scene's surface condition puts p = 0 there, l0/2 above the top row's centres).
  std::vector<std::size_t> bed;
  for (std::size_t i = first; i < n; ++i)
    if (p.y[i] < l0 && p.x[i] > 2 * l0 && p.x[i] < 0.2 - 2 * l0) bed.push_back(i);
  ASSERT_FALSE(bed.empty());
  const double bed_depth = h - p.y[bed.front()];
  double sum_p = 0.0;
  long samples = 0;
  double drift = 0.0;  // largest displacement of any particle at any step
  while (sim.time() < scene.time.end - 1e-12) {
    sim.step(scene.time.end - sim.time());
    for (std::size_t i = first; i < n; ++i) drift = std::max(drift, std::hypot(p.x[i] - x0[i], p.y[i] - y0[i]));
    if (sim.time() < scene.time.end - 0.2) continue;
    for (std::size_t i : bed) {
      sum_p += p.p[i];
      ++samples;
    }
  }
  ASSERT_GT(samples, 0);
  const double bottom = sum_p / samples;
  const double expected = rho * g * bed_depth;
  std::printf(
      "hydrostatic tank: %zu fluid particles, %ld steps; bottom row pressure %.1f Pa, rho g depth = %.1f Pa "
      "(%.2f %%); largest displacement over the run %.4f l0; max speed %.2e m/s\n",
      n - first, sim.totals().steps, bottom, expected, 100.0 * (bottom - expected) / expected, drift / l0,
      sim.maxSpeed());
  EXPECT_NEAR(bottom, expected, 0.02 * expected);
  EXPECT_LT(drift, 0.1 * l0);
  EXPECT_EQ(p.size(), n);  // nothing lost
  EXPECT_EQ(sim.totals().wall_crossings, 0);
}

// Wall pressure sensors on the still water (compare/pressure_sensors.hpp): a sensor whose face is centred at depth
// d on the right wall reads rho g d (time-averaged over the last 0.2 s), one above the water reads 0.
TEST(HydrostaticMps, WallSensorsReadRhoGTheirDepth) {
  Scene scene = loadScene(test::sceneFile("hydrostatic_tank.toml"));
  const double level = scene.pools.at(0).level, rho = scene.water.density, g = -scene.gravity.y;
  const double wall_x = 0.2;
  scene.probes.pressure = {{"mid", {wall_x, 0.04}, {wall_x, 0.06}, {}},
                           {"low", {wall_x, 0.0}, {wall_x, 0.02}, {}},
                           {"dry", {wall_x, 0.15}, {wall_x, 0.19}, {}}};
  const auto out = std::filesystem::path(MPSV_TEST_OUTPUT) / "mps" / "hydrostatic_sensors";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  mps::runMps(scene, out, {.progress = false});

  std::ifstream in(out / contract::kPressureFile);
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "t,mid,low,dry");
  double sum[3] = {0, 0, 0};
  int rows = 0;
  while (std::getline(in, line)) {
    double t = 0, v[3] = {0, 0, 0};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &v[0], &v[1], &v[2]), 4) << line;
    if (t < scene.time.end - 0.2 - 1e-9) continue;
    for (int k = 0; k < 3; ++k) sum[k] += v[k];
    ++rows;
  }
  ASSERT_GT(rows, 0);
  const double mid = sum[0] / rows, low = sum[1] / rows, dry = sum[2] / rows;
  const double mid_expected = rho * g * (level - 0.05), low_expected = rho * g * (level - 0.01);
  std::printf("hydrostatic sensors: mid %.1f Pa (rho g d = %.1f), low %.1f Pa (%.1f), dry %.3g Pa\n", mid, mid_expected,
              low, low_expected, dry);
  EXPECT_NEAR(mid, mid_expected, 0.02 * mid_expected);
  EXPECT_NEAR(low, low_expected, 0.02 * low_expected);
  EXPECT_EQ(dry, 0.0);
}
