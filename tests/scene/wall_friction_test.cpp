// The MPS no-slip wall against Stokes' first problem: a layer sliding at U over a floor at rest, the viscosity
// effect alone (no gravity, no pressure), slows near the floor as u(y, t) = U erf(y / (2 sqrt(nu t))) with y measured
// from the wall line. A no-slip plane displaced by half a spacing changes the momentum the wall has taken, the
// displacement thickness delta* = 2 sqrt(nu t / pi), by about l0 / 2 (9 % here) and the first row's velocity by
// about 0.05 U. The mirrored wall velocity meets both; wall particles at rest put the plane behind the wall line
// (docs/results.md, 12.13), which the second test measures. With a Navier slip length b (u = b du/dy on the wall
// line) the exact profile is the heat equation's under a radiation condition (Carslaw & Jaeger 1959, section 2.7):
// u / U = erf(eta) + exp(y / b + nu t / b^2) erfc(eta + sqrt(nu t) / b), eta = y / (2 sqrt(nu t)).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mps/simulation.hpp"
#include "scene/scene.hpp"

using namespace mpsv;

namespace {

constexpr double kL0 = 0.002, kNu = 1e-4, kU = 1e-3, kEnd = 1.0;
constexpr double kLength = 0.2, kDepth = 0.08;  // 100 x 40 particles; the diffusion length 2 sqrt(nu t) is 10 l0
constexpr double kOverhang = 0.02;              // the floor reaches past both ends of the layer, beyond the kernel

Scene slidingLayer(const std::string& wall_velocity, double slip) {
  return parseScene(fmt::format(R"([scene]
name = "sliding_layer"
effects = ["viscosity"]
[mps.viscosity]
wall_velocity = "{wall}"
[physics]
gravity = [0.0, 0.0]
wall_slip_length = {slip}
[materials.water]
density = 1000.0
viscosity = {nu}
[domain]
min = [-0.1, -0.1]
max = [{domain_end}, 0.2]
[[walls]]
name = "floor"
points = [[-{overhang}, 0.0], [{floor_end}, 0.0]]
[column]
x = 0.0
y = 0.0
width = {length}
height = {depth}
[mps]
l0 = {l0}
courant = 0.2
dt_max = 4.0e-3
[foam]
cell = {l0}
[time]
end = {end}
output = 0.1
[probes]
bed = [[0.0, 0.0], [{length}, 0.0]]
)",
                                fmt::arg("nu", kNu), fmt::arg("length", kLength), fmt::arg("depth", kDepth),
                                fmt::arg("l0", kL0), fmt::arg("end", kEnd), fmt::arg("wall", wall_velocity),
                                fmt::arg("slip", slip), fmt::arg("overhang", kOverhang),
                                fmt::arg("floor_end", kLength + kOverhang), fmt::arg("domain_end", kLength + 0.1)),
                    "sliding_layer_test.toml");
}

// The exact u / U at height y above the wall line after time t, no slip for b = 0.
double exactProfile(double y, double t, double b) {
  const double diffusion = 2.0 * std::sqrt(kNu * t), eta = y / diffusion;
  if (b <= 0.0) return std::erf(eta);
  const double s = std::sqrt(kNu * t) / b;
  return std::erf(eta) + std::exp(y / b + s * s) * std::erfc(eta + s);
}

// The exact displacement thickness, the integral of 1 - u / U over y > 0 (midpoint rule, 1e-3 l0 steps).
double exactThickness(double t, double b) {
  const double dy = 1e-3 * kL0;
  double sum = 0.0;
  for (double y = 0.5 * dy; y < 10.0 * std::sqrt(kNu * t); y += dy) sum += (1.0 - exactProfile(y, t, b)) * dy;
  return sum;
}

struct Profile {
  double worst = 0.0;      // max over the rows of |u - exact|
  double thickness = 0.0;  // displacement thickness, sum over the rows of (1 - u / U) l0
  double exact_thickness = 0.0;
};

// Runs the layer to kEnd and compares the rows of its middle third, away from the layer's ends, where the flow is the
// one-dimensional problem.
Profile slideAndMeasure(const std::string& wall_velocity, double slip = 0.0) {
  mps::Simulation sim(slidingLayer(wall_velocity, slip));
  mps::Particles& p = sim.particles();
  for (std::size_t i = p.firstFluid(); i < p.size(); ++i) p.vx[i] = kU;
  while (sim.time() < kEnd - 1e-12) sim.step(kEnd - sim.time());
  const int rows = static_cast<int>(std::lround(kDepth / kL0));
  std::vector<double> sum(rows, 0.0);
  std::vector<int> count(rows, 0);
  for (std::size_t i = p.firstFluid(); i < p.size(); ++i) {
    if (p.x[i] < kLength / 3 || p.x[i] > 2 * kLength / 3) continue;
    const int row = std::clamp(static_cast<int>(p.y[i] / kL0), 0, rows - 1);
    sum[row] += p.vx[i];
    ++count[row];
  }
  Profile out;
  for (int row = 0; row < rows; ++row) {
    EXPECT_GT(count[row], 0) << "row " << row;
    const double u = count[row] > 0 ? sum[row] / count[row] : 0.0;
    const double exact = kU * exactProfile((row + 0.5) * kL0, sim.time(), slip);
    out.worst = std::max(out.worst, std::abs(u - exact));
    out.thickness += (1.0 - u / kU) * kL0;
    if (row < 3) std::printf("%s, row %d: u/U = %.4f, exact %.4f\n", wall_velocity.c_str(), row, u / kU, exact / kU);
  }
  out.exact_thickness = exactThickness(sim.time(), slip);
  std::printf("%s: displacement thickness %.4f mm, exact %.4f mm; max |u - exact| = %.4f U\n", wall_velocity.c_str(),
              1e3 * out.thickness, 1e3 * out.exact_thickness, out.worst / kU);
  return out;
}

}  // namespace

TEST(WallFriction, MirroredWallVelocityGivesStokesFirstProblem) {
  const Profile m = slideAndMeasure("mirrored");
  EXPECT_LE(m.worst, 0.02 * kU);
  EXPECT_NEAR(m.thickness, m.exact_thickness, 0.03 * m.exact_thickness);
}

// The wall at rest takes less momentum than the exact solution: its no-slip plane lies behind the wall line.
TEST(WallFriction, WallAtRestPutsTheNoSlipPlaneBehindTheWallLine) {
  const Profile r = slideAndMeasure("at_rest");
  EXPECT_LT(r.thickness, 0.95 * r.exact_thickness);
  EXPECT_GT(r.worst, 0.05 * kU);
}

// A slip length of two spacings: the wall line's velocity is b du/dy (0.21 U at the end), the momentum taken as the
// exact profile gives.
TEST(WallFriction, SlipLengthGivesTheNavierSlipProfile) {
  const double slip = 2.0 * kL0;
  EXPECT_NEAR(exactThickness(kEnd, 0.0), 2.0 * std::sqrt(kNu * kEnd / M_PI), 1e-6 * kL0);  // the integral itself
  const Profile m = slideAndMeasure("mirrored", slip);
  EXPECT_LT(m.exact_thickness, 0.75 * exactThickness(kEnd, 0.0));  // the slip is large enough to be seen
  EXPECT_LE(m.worst, 0.02 * kU);
  EXPECT_NEAR(m.thickness, m.exact_thickness, 0.03 * m.exact_thickness);
}

TEST(WallFriction, SlipLengthNeedsTheMirroredWall) {
  try {
    mps::Simulation sim(slidingLayer("at_rest", 0.004));
    FAIL() << "a slip length with the wall at rest was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("physics.wall_slip_length"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mirrored"), std::string::npos) << e.what();
  }
}
